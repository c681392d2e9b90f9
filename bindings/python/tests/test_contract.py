"""The contract every wrapper keeps, checked over the whole package: a NaN
or an infinity anywhere in an input array raises p2geom.NonFinite, and a
tolerance that is NaN, infinite or negative raises p2geom.InvalidArgument
(P2_ENONFINITE and P2_EINVAL of the C functions, checked before any work).
"""
import math

import numpy as np
import pytest

import p2geom as p2

H = np.array([[2.0, 0.1, 1.0], [0.2, 3.0, -1.0], [0.01, 0.02, 1.0]])
X = np.array([1.0, 2.0, 1.0])
ELLIPSE = np.diag([1.0, 2.0, -1.0])
P2D = np.array([[2.0, 1.0], [0.5, 3.0]])
SIX = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.0, 1.0, 1.0],
                [2.0, 0.0, 1.0], [0.0, 3.0, 1.0], [1.0, 1.0, 1.0]])
t = np.linspace(0.0, 2.0 * math.pi, 12, endpoint=False)
ELLIPSE_XY = np.stack([3.0 + 2.0 * np.cos(t), -1.0 + np.sin(t)], axis=1)
rng = np.random.default_rng(20261212)
SRC = rng.uniform(-1.0, 1.0, (10, 2))
DST = p2.map_points(H, SRC)
P1X = np.array([[1.0, 1.0], [2.0, 1.0], [3.0, 1.0]])

# (name, callable, array arguments, the position of tol among them or None)
# each callable takes its array arguments positionally, then tol if any; the
# functions of the table (p2geom._table) are tested from it, in test_table.py
CASES = [
    ("map_point", lambda h, x, tol=1e-12: p2.map_point(h, x, tol), [H, X], True),
    ("map_points", lambda h, xy, tol=1e-12: p2.map_points(h, xy, tol), [H, SRC], True),
    ("map_points_h", lambda h, xyw: p2.map_points_h(h, xyw), [H, SIX], False),
    ("affine_compose", lambda t: p2.affine_compose(0.1, 0.2, 2.0, 0.5, t),
     [np.array([1.0, 2.0])], False),
    ("decompose SAP", lambda h, tol=1e-12: p2.decompose(h, "SAP", tol), [H], True),
    ("decompose PAS", lambda h, tol=1e-12: p2.decompose(h, "PAS", tol), [H], True),
    ("p1_map", lambda h, x: p2.p1_map(h, x), [P2D, P1X], False),
    ("conic_fit", lambda xy, tol=1e-12: p2.conic_fit(xy, tol), [ELLIPSE_XY], True),
    ("conic_fit_ellipse", lambda xy, tol=1e-12: p2.conic_fit_ellipse(xy, tol), [ELLIPSE_XY], True),
    ("residuals", lambda h, s, d: p2.residuals(h, s, d), [H, SRC, DST], False),
    ("homography_refine", lambda h, s, d: p2.homography_refine(h, s, d), [H, SRC, DST], False),
    ("homography_estimate", lambda s, d, tol=1e-12: p2.homography_estimate(s, d, tol=tol),
     [SRC, DST], True),
    # images (image.py)
    ("warp", lambda h: p2.warp(np.zeros((6, 7), np.uint8), h), [H], False),
    ("warp fill", lambda f: p2.warp(np.zeros((6, 7, 2), np.uint8), np.eye(3), fill=f),
     [np.array([1.0, 2.0])], False),
    ("warp_bounds", lambda h: p2.warp_bounds(h, 10, 20), [np.eye(3)], False),
    ("warp_fit", lambda h: p2.warp_fit(h, 10, 20, 30, 40), [np.eye(3)], False),
    ("rectify_corners", lambda c, tol=1e-12: p2.rectify_corners(c, tol=tol),
     [np.array([[0.0, 0.0], [10.0, 1.0], [11.0, 9.0], [-1.0, 8.0]])], True),
    ("rectify_affine", lambda l, x, tol=1e-12: p2.rectify_affine(l, x, tol),
     [np.array([1e-3, 2e-3, -1.0]), np.array([5.0, 7.0])], True),
    ("rectify_metric", lambda c, x, tol=1e-9: p2.rectify_metric(c, x, tol),
     [np.diag([1.0, 2.0, 0.0]), np.array([5.0, 7.0])], True),
    ("dual_conic_from_orthogonal_lines",
     lambda p, tol=1e-12: p2.dual_conic_from_orthogonal_lines(p, tol),
     [np.array([[[1.0, 0.2, -3.0], [-0.2, 1.0, 1.0]], [[0.3, 1.0, 2.0], [1.0, -0.3, -5.0]],
                [[1.0, 1.0, -1.0], [1.0, -1.1, 4.0]], [[0.5, -1.0, 7.0], [1.0, 0.45, -2.0]],
                [[1.0, 3.0, 0.5], [3.1, -1.0, 1.5]], [[2.0, 0.1, -8.0], [-0.1, 2.05, 3.0]]])],
     True),
    ("dual_conic_from_orthogonal_lines_affine",
     lambda p, tol=1e-12: p2.dual_conic_from_orthogonal_lines_affine(p, tol),
     [np.array([[[1.0, 0.0, -3.0], [0.0, 1.0, 1.0]], [[1.0, 1.0, 2.0], [1.0, -1.0, -5.0]]])],
     True),
]
IDS = [c[0] for c in CASES]


@pytest.mark.parametrize("name,fn,args,has_tol", CASES, ids=IDS)
def test_valid_arguments_pass(name, fn, args, has_tol):
    """The arguments of the table are valid: what the other tests change is
    the only thing wrong."""
    fn(*[np.array(a) for a in args])


@pytest.mark.parametrize("name,fn,args,has_tol", CASES, ids=IDS)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_nonfinite_in_any_element(name, fn, args, has_tol, bad):
    for k, a in enumerate(args):
        for idx in np.ndindex(np.shape(a)):
            given = [np.array(b, dtype=float) for b in args]
            given[k][idx] = bad
            keep = [g.copy() for g in given]
            with pytest.raises(p2.NonFinite):
                fn(*given)
            for g, c in zip(given, keep):  # inputs are never written
                np.testing.assert_array_equal(g, c)


@pytest.mark.parametrize("name,fn,args,has_tol", [c for c in CASES if c[3]],
                         ids=[c[0] for c in CASES if c[3]])
@pytest.mark.parametrize("tol", [math.nan, math.inf, -math.inf, -1e-12])
def test_bad_tolerance(name, fn, args, has_tol, tol):
    with pytest.raises(p2.InvalidArgument):
        fn(*[np.array(a) for a in args], tol=tol)
