"""Conics that hold in every frame (conic_frame.c) and the 1.1 conic tools."""
import numpy as np
import pytest

import p2geom as p2
from p2geom import AffineClass as A, Conic, ProjectiveClass as P


def test_4k_blob():
    c = Conic.from_axes(A.ELLIPSE, [3000, 2000, 10, 5, 0])
    for tol in (0.0, 1e-12, 1e-8):
        assert c.classify(tol) == (P.REAL, A.ELLIPSE)
        assert c.rank(tol) == 3
        kind, q = c.axes(tol)
        assert kind == A.ELLIPSE
        np.testing.assert_allclose(q[:4], [3000, 2000, 10, 5], rtol=1e-8)
        x = c.center(tol)
        np.testing.assert_allclose(x[:2] / x[2], [3000, 2000], rtol=1e-14)


def test_far_shifted_ellipse_out_of_range():
    c = Conic.from_axes(A.ELLIPSE, [1e6, 2e6, 0.5, 0.1, 0.3])
    with pytest.raises(p2.OutOfRange):
        c.axes()
    assert issubclass(p2.OutOfRange, p2.Error)


def test_every_frame(rng):
    """The class, centre and axes of C and of H^T C H, H a random
    similarity of scale 10^U(-100, 100) and translation up to 1e3 sizes."""
    for _ in range(200):
        hyp = rng.integers(2)
        kind = A.HYPERBOLA if hyp else A.ELLIPSE
        a, b = rng.uniform(0.5, 2, 2)
        if not hyp and a < b:
            a, b = b, a
        p = np.array([rng.uniform(-2, 2), rng.uniform(-2, 2), a, b, rng.uniform(-1.5, 1.5)])
        c = p2.conic_from_axes(kind, p)
        s, th = 10.0 ** rng.uniform(-100, 100), rng.uniform(-np.pi, np.pi)
        t = rng.uniform(-1e3, 1e3, 2)
        h = p2.similarity(s, th, t)        # x = s R x' + t
        m = h.T @ c @ h                     # the conic in the primed frame
        assert p2.conic_classify(m, 1e-9) == (P.REAL, kind)
        k2, q = p2.conic_axes(m, 1e-9)
        assert k2 == kind
        # the centre moves by H^-1, the axes scale by 1/s
        c0 = np.linalg.solve(h, [p[0], p[1], 1.0])
        np.testing.assert_allclose(q[:2], c0[:2] / c0[2], rtol=1e-9, atol=1e-9 * (a / s))
        np.testing.assert_allclose(q[2:4], p[2:4] / s, rtol=1e-7)


def test_parabola():
    c = Conic.parabola([1, 2], [0, 3], 0.5)
    assert c.classify() == (P.REAL, A.PARABOLA)
    # the focus is at distance f from the vertex; (1 +- 2f, 2 + f) are on it
    for x in ([1 + 1.0, 2.5, 1.0], [1 - 1.0, 2.5, 1.0], [1, 2, 1.0]):
        assert abs(c.eval(x)) < 1e-14
    with pytest.raises(p2.InvalidArgument):
        p2.conic_parabola([0, 0], [0, 1], 0.0)
    with pytest.raises(p2.Degenerate):
        p2.conic_parabola([0, 0], [0, 0], 1.0)
    with pytest.raises(p2.NonFinite):
        p2.conic_parabola([np.nan, 0], [0, 1], 1.0)
    with pytest.raises(p2.OutOfRange):
        p2.conic_parabola([1e300, 1e300], [0, 1], 1.0)
