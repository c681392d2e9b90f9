"""The command-line tool and the binding print one H: the same sign and the
same scale (the natural form of p2_homography_natural(3)), on the same ten
points, for the DLT, the maximum-likelihood fits and the robust fit.

The tool is the one meson built beside the module (P2GEOM_BUILD_ROOT, set
by `meson test`; P2GEOM_CLI names another).  Its plain output has 10
significant digits (%.10g), so each entry agrees to half a unit of the
10th digit, 5e-10 of itself, plus the rounding of the two decimal
conversions; its JSON output has 17 (%.17g), a double's round trip, so
the two agree there to the ulps of the last normalisation.
"""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import p2geom


def _cli():
    path = os.environ.get("P2GEOM_CLI")
    if path:
        return pathlib.Path(path)
    root = os.environ.get("P2GEOM_BUILD_ROOT")
    if not root:
        pytest.skip("not run by meson test: P2GEOM_BUILD_ROOT (or P2GEOM_CLI) names no build")
    cli = pathlib.Path(root) / "tools" / "p2geom"
    # under meson the tool must be there: a missing one is a failure, not a skip
    assert cli.is_file(), f"{cli}: the p2geom tool was not built"
    return cli


# the plain output's digits: |printed - exact| <= 5e-10 |exact|, and the
# comparison of two such numbers with one exact double
PLAIN_REL = 5e-10 + 4 * np.finfo(float).eps
# the JSON output's round trip, and the ulps of the natural form's division
JSON_REL = 8 * np.finfo(float).eps


@pytest.fixture
def ten(rng):
    """Ten points of the right part of a 640 x 480 picture and their images
    under a view whose natural form has h33 = -1 (the origin behind, the
    points in front), with 0.3 px of noise."""
    src = np.column_stack([rng.uniform(200, 640, 10), rng.uniform(0, 480, 10)])
    h = np.array([[0.9, 0.1, 30.0], [0.05, 1.1, 20.0], [4e-3, 1e-4, -0.5]])
    # w = h3 . (x, y, 1) = 4e-3 x + 1e-4 y - 0.5 > 0 for x > 125: the points
    # in front, the origin behind
    xyw = np.column_stack([src, np.ones(10)]) @ h.T
    assert np.all(xyw[:, 2] > 0)
    dst = xyw[:, :2] / xyw[:, 2:] + rng.normal(0, 0.3, (10, 2))
    return src, dst


def _run(cli, args, src, dst, tmp_path):
    f = tmp_path / "matches.txt"
    np.savetxt(f, np.column_stack([src, dst]), fmt="%.17g")
    out = subprocess.run([str(cli), "estimate", *args, str(f)], capture_output=True,
                         text=True, check=True).stdout
    return out


def _plain_h(out):
    lines = out.splitlines()
    i = lines.index("H")
    return np.array([[float(v) for v in lines[i + 1 + r].split()] for r in range(3)])


def _agree(h_cli, h_py, rel):
    h_py = np.asarray(h_py)
    # the same sign: every entry on the same side of 0 (none is near 0 here)
    assert np.all(np.sign(h_cli) == np.sign(h_py)), (h_cli, h_py)
    # the same scale, entry by entry
    assert np.all(np.abs(h_cli - h_py) <= rel * np.abs(h_py)), (h_cli, h_py)


CASES = [
    # the CLI's --refine (and --robust), the binding's method and options
    (["--refine", "none"], dict(method="dlt")),
    (["--refine", "transfer"], dict(method="ml", noise="second")),
    (["--refine", "second"], dict(method="ml", noise="second")),
    (["--refine", "sampson"], dict(method="ml", noise="both")),
    (["--refine", "both"], dict(method="ml", noise="both")),
    (["--refine", "gold"], dict(method="ml", noise="gold")),
    (["--robust", "2"], dict(method="robust", threshold=2.0)),
    (["--robust", "2", "--refine", "both"], dict(method="robust", threshold=2.0,
                                                 refine="both")),
]


@pytest.mark.parametrize("args,kw", CASES, ids=[" ".join(a) for a, _ in CASES])
def test_cli_and_python_print_one_h(ten, tmp_path, args, kw):
    cli = _cli()
    src, dst = ten
    h_py, _ = p2geom.homography(src, dst, **kw)
    h_py = np.asarray(h_py)
    # the natural form: the points in front, h33 = -1 for this view
    w = np.column_stack([src, np.ones(10)]) @ h_py[2]
    assert np.all(w > 0) and h_py[2, 2] == -1.0
    _agree(_plain_h(_run(cli, args, src, dst, tmp_path)), h_py, PLAIN_REL)
    d = json.loads(_run(cli, [*args, "--json"], src, dst, tmp_path))
    _agree(np.array(d["H"]), h_py, JSON_REL)


def test_cli_robust_finds_the_outlier(ten, tmp_path):
    """With a gross outlier the robust fits agree too, and on the mask."""
    cli = _cli()
    src, dst = ten
    dst = dst.copy()
    dst[3] += (80.0, -60.0)
    h_py, info = p2geom.homography(src, dst, method="robust", threshold=2.0)
    d = json.loads(_run(cli, ["--robust", "2", "--json"], src, dst, tmp_path))
    _agree(np.array(d["H"]), h_py, JSON_REL)
    assert d["inliers"] == info.inliers == 9
    assert d["mask"] == list(np.asarray(info.mask))
