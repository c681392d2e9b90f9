import numpy as np
import pytest


@pytest.fixture
def rng():
    """A seeded generator: every test's random data is reproducible."""
    return np.random.default_rng(20261212)


def assert_natural(h, src, tol=1e-12):
    """H in the natural form of the README (p2_homography_natural): the
    images of src at w > 0 (for most of them), and |h33| = 1 unless h33 is
    negligible beside the w of the points (|h33| <= tol max_i (|h31 x_i| +
    |h32 y_i| + |h33|)), then |H|_F = 1."""
    h = np.asarray(h)
    src = np.asarray(src).reshape(-1, 2)
    w = src @ h[2, :2] + h[2, 2]
    assert np.sum(w > 0) >= np.sum(w < 0)
    big = np.max(np.abs(src) @ np.abs(h[2, :2]) + abs(h[2, 2]), initial=abs(h[2, 2]))
    if abs(h[2, 2]) > tol * big:
        assert abs(abs(h[2, 2]) - 1.0) <= 2 * np.finfo(float).eps
    else:
        assert abs(np.linalg.norm(h) - 1.0) <= 8 * np.finfo(float).eps


def c_rule(fn, cname, cls):
    """The regular expression of the message of a failure of fn whose words
    are the C library's: "fn: " and the rule of cls's code in cname's man
    page (p2_status_rule)."""
    import re

    import p2geom
    rule = p2geom.status_rule(cname, cls.code)
    assert rule, f"{cname} documents no rule for {cls.__name__}"
    return "^" + re.escape(f"{fn}: {rule}")
