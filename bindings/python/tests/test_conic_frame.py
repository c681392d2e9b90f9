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


def _ellipse_points(p, n, t0=0.0, span=2 * np.pi):
    t = t0 + span * np.arange(n) / n
    u, v = p[2] * np.cos(t), p[3] * np.sin(t)
    c, s = np.cos(p[4]), np.sin(p[4])
    return np.stack([p[0] + c * u - s * v, p[1] + s * u + c * v], axis=1)


def test_fits_far_shifted():
    p = np.array([1e6, 2e6, 0.5, 0.1, 0.3])
    xy = _ellipse_points(p, 24, 0.1)
    for q in (p2.ellipse_fit(xy), p2.ellipse_fit(xy, method="geometric")[0],
              p2.ellipse_fit(xy[::5])):
        np.testing.assert_allclose(q[:2], p[:2], rtol=0, atol=1e-7 * p[3])
        np.testing.assert_allclose(q[2:4], p[2:4], rtol=1e-7)
    c = Conic.ellipse(p2.ellipse_fit(xy[:8] - p[:2]))
    assert c.classify() == (P.REAL, A.ELLIPSE)
    with pytest.raises(p2.InvalidArgument):
        p2.ellipse_fit(xy, method="ams?")


def test_circle_fits(rng):
    c0 = np.array([3e5, -1e5, 2.0])
    t = rng.uniform(0, 1.5, 40)
    xy = c0[:2] + c0[2] * np.stack([np.cos(t), np.sin(t)], 1) + 1e-3 * rng.normal(size=(40, 2))
    k = p2.circle_fit(xy)
    g, rms = p2.circle_fit_geometric(xy)
    d = np.hypot(*(xy - k[:2]).T) - k[2]
    assert rms <= np.sqrt(np.mean(d ** 2)) * (1 + 1e-12)
    np.testing.assert_allclose(g, c0, atol=0.05)
    exact = p2.circle_fit([[1, 0], [0, 1], [-1, 0]])
    np.testing.assert_allclose(exact, [0, 0, 1], atol=1e-15)
    with pytest.raises(p2.Degenerate):
        p2.circle_fit([[0, 0], [1, 1], [2, 2]])
    with pytest.raises(p2.InvalidArgument):
        p2.circle_fit(xy, method="x")
    assert Conic.circle(g).classify()[1] == A.CIRCLE


def test_distances_and_class_method():
    p = np.array([0, 0, 2, 1, 0])
    d, foot = p2.ellipse_distances(p, [[0, 3], [0, 0], [5, 0]])
    np.testing.assert_allclose(d, [2, -1, 3], atol=1e-15)
    np.testing.assert_allclose(foot, [[0, 1], [0, 1], [2, 0]], atol=1e-15)
    e = Conic.ellipse(p)
    dd, ff = e.distance([0, 3])
    assert abs(dd - 2) < 1e-14
    # x^2 - y^2 = 1 from (0, 3): the foot (cosh u, sinh u), sinh u = 3/2
    dh, fh = Conic(np.diag([1.0, -1.0, -1.0])).distance([0, 3])
    assert abs(dh - np.sqrt(5.5)) < 1e-14
    np.testing.assert_allclose(np.abs(fh), [np.sqrt(3.25), 1.5], rtol=1e-15)
    with pytest.raises(p2.Degenerate):
        Conic(np.diag([1.0, -1.0, 0.0])).distance([0, 3])


def test_plain_functions():
    p = np.array([3.0, -1.0, 2.0, 1.0, 0.2])
    xy = _ellipse_points(p, 12)
    q, rms = p2.ellipse_fit_geometric(xy)
    np.testing.assert_allclose(q, p, atol=1e-9)
    assert rms < 1e-9
    d, foot = p2.conic_distance(p2.conic_from_axes(A.ELLIPSE, p), xy[0] + [0.0, 0.0])
    assert abs(d) < 1e-12
    np.testing.assert_allclose(foot, xy[0], atol=1e-12)


def test_small_tools():
    e = np.array([1.0, 2.0, 2.0, 1.0, 0.0])
    np.testing.assert_allclose(p2.ellipse_bbox(e), [-1, 1, 3, 3], atol=1e-15)
    c = Conic.ellipse(e)
    assert abs(c.curvature([3, 2]) - 2.0) < 1e-12           # a / b^2
    assert abs(p2.conic_curvature(c.matrix, [1, 3]) - 0.25) < 1e-12  # b / a^2
    with pytest.raises(p2.Degenerate):
        c.curvature([1, 2])
    d = p2.harmonic_conjugate([0, 0, 1], [2, 0, 1], [1, 0, 1])
    np.testing.assert_allclose(np.abs(d), [1, 0, 0], atol=1e-15)
    with pytest.raises(p2.Degenerate):
        p2.harmonic_conjugate([0, 0, 1], [2, 0, 1], [1, 1, 1])
    np.testing.assert_allclose(p2.p1_harmonic_conjugate([0, 1], [2, 1], [1, 3]),
                               np.array([-1, 2]) / np.sqrt(5), atol=1e-15)
    # imaginary circle and imaginary ellipse are told apart
    assert Conic(np.diag([1.0, 1.0, 1.0])).classify()[1] == A.IMAGINARY_CIRCLE
    assert Conic(np.diag([1.0, 4.0, 1.0])).classify()[1] == A.IMAGINARY


def _similarity(rng):
    """x = s R u + t: scale 10^U(-100, 100), any rotation, translation up
    to 1e3 sizes (where the matrix holds the conic far below tol)."""
    s = 10.0 ** rng.uniform(-100, 100)
    th = rng.uniform(-np.pi, np.pi)
    t = s * 10.0 ** rng.uniform(0, 3) * np.array([np.cos(th * 3), np.sin(th * 3)])
    c, n = np.cos(th), np.sin(th)
    return np.array([[s * c, -s * n, t[0]], [s * n, s * c, t[1]], [0, 0, 1.0]])


def _line_back(h, l):
    v = h.T @ l
    return v / np.linalg.norm(v)


def _proj_close(a, b, tol):
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    return min(np.linalg.norm(a - b), np.linalg.norm(a + b)) < tol


def test_point_and_line_calls_every_frame():
    """contains, tangent, polar, pole, intersect_line, is_tangent_line and
    tangents_from_point of the moved conic are the moved answers."""
    rng = np.random.default_rng(1304)
    a, b = 2.0, 1.0
    for _ in range(100):
        h = _similarity(rng)
        s = abs(np.linalg.det(h[:2, :2])) ** 0.5
        th = np.arctan2(h[1, 0], h[0, 0])
        c = Conic.ellipse([h[0, 2], h[1, 2], s * a, s * b, th])
        t = rng.uniform(-3, 3)
        u = np.array([a * np.cos(t), b * np.sin(t), 1.0])
        x = h @ u
        assert c.contains(x, 1e-9)
        tan = np.array([u[0] / a**2, u[1] / b**2, -1.0])
        assert _proj_close(_line_back(h, c.tangent(x, 1e-9)), tan, 1e-9)
        off = h @ (u + [1e-3 * tan[0], 1e-3 * tan[1], 0])
        assert not c.contains(off, 1e-9)
        with pytest.raises(p2.Degenerate):
            c.tangent(off, 1e-9)
        v = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), 1.0])
        pol = np.array([v[0] / a**2, v[1] / b**2, -1.0])
        assert _proj_close(_line_back(h, c.polar(h @ v, 1e-9)), pol, 1e-9)
        lt = np.linalg.inv(h).T @ tan           # the tangent moved
        assert p2.conic_is_tangent_line(c.matrix, lt, 1e-9)
        assert len(p2.conic_intersect_line(c.matrix, lt, 1e-9)) == 1
        p = c.pole(lt, 1e-9)
        pb = np.linalg.solve(h, p)
        np.testing.assert_allclose(pb[:2] / pb[2], u[:2], atol=1e-9)
        out = h @ np.array([3 * a, 0, 1.0])
        assert len(p2.conic_tangents_from_point(c.matrix, out, 1e-9)) == 2


def test_distance_hyperbola_parabola_every_frame():
    """the distance to a hyperbola and a parabola scales with the frame"""
    rng = np.random.default_rng(1305)
    for _ in range(50):
        h = _similarity(rng)
        s = abs(np.linalg.det(h[:2, :2])) ** 0.5
        th = np.arctan2(h[1, 0], h[0, 0])
        hyp = Conic.from_axes(A.HYPERBOLA, [h[0, 2], h[1, 2], s * 1.0, s * 1.0, th])
        x = h @ [0.0, 3.0, 1.0]
        d, foot = hyp.distance(x[:2] / x[2])
        assert abs(d / s - np.sqrt(5.5)) < 1e-9
        v = h @ [0.0, 0.0, 1.0]
        ax = h[:2, :2] @ [1.0, 0.0]
        par = Conic.parabola(v[:2], ax, s * 0.25)           # y^2 = x
        y = h @ [0.0, 1.0, 1.0]                            # from (0, 1)
        d, foot = par.distance(y[:2])
        fb = np.linalg.solve(h, [foot[0], foot[1], 1.0])
        assert abs(fb[1] ** 2 - fb[0]) < 1e-9               # on y^2 = x
        assert d > 0                                        # outside: no focus side


def test_ellipse_arc_bbox():
    e = np.array([1.0, 2.0, 2.0, 1.0, 0.0])
    np.testing.assert_allclose(p2.ellipse_arc_bbox(e, 0.0, np.pi), [-1, 2, 3, 3], atol=1e-15)
    np.testing.assert_allclose(p2.ellipse_arc_bbox(e, 0.0, 7.0), p2.ellipse_bbox(e))
    # against a dense sampling of a rotated arc
    r = np.array([0.5, -1.0, 3.0, 1.0, 0.7])
    t = np.linspace(-0.4, 2.2, 200001)
    c, s = np.cos(r[4]), np.sin(r[4])
    x = r[0] + c * r[2] * np.cos(t) - s * r[3] * np.sin(t)
    y = r[1] + s * r[2] * np.cos(t) + c * r[3] * np.sin(t)
    np.testing.assert_allclose(p2.ellipse_arc_bbox(r, -0.4, 2.2),
                               [x.min(), y.min(), x.max(), y.max()], atol=1e-9)
    with pytest.raises(p2.InvalidArgument):
        p2.ellipse_arc_bbox(e, 1.0, 0.0)
    with pytest.raises(p2.NonFinite):
        p2.ellipse_arc_bbox(e, 0.0, np.inf)
