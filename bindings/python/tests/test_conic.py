import numpy as np
import pytest

import p2geom as p2
from p2geom import AffineClass as A, Conic, ProjectiveClass as P

CIRCLE = np.diag([1.0, 1.0, -1.0])


def random_h(rng):
    return np.eye(3) + 0.3 * rng.uniform(-1, 1, (3, 3))


def ellipse_points(rng, n):
    p = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2),
         rng.uniform(-1.5, 1.5)]
    t = np.linspace(0, 2 * np.pi, n, endpoint=False) + rng.uniform(0, 1)
    u, v = p[2] * np.cos(t), p[3] * np.sin(t)
    c, s = np.cos(p[4]), np.sin(p[4])
    return p, np.stack([p[0] + c * u - s * v, p[1] + s * u + c * v], axis=1)


def rel_res(c, x):
    x = np.atleast_2d(x)
    return np.abs(np.einsum("ni,ij,nj->n", x, c, x)) / (np.linalg.norm(c) * (x * x).sum(1))


def proj_dist(a, b):
    a = np.ravel(a) / np.linalg.norm(a)
    b = np.ravel(b) / np.linalg.norm(b)
    return min(np.linalg.norm(a - b), np.linalg.norm(a + b))


def test_coeffs_round_trip():
    c = p2.conic_from_coeffs([1, 2, 3, 4, 5, 6])
    assert np.array_equal(c, [[1, 1, 2], [1, 3, 2.5], [2, 2.5, 6]])
    assert np.array_equal(p2.conic_to_coeffs(c), [1, 2, 3, 4, 5, 6])
    a = np.array([[1.0, 3, 0], [-1, 3, 5], [4, 0, 6]])
    assert np.array_equal(p2.conic_symmetrize(a), c)
    assert Conic(a) == Conic.from_coeffs([1, 2, 3, 4, 5, 6])


def test_through_five_points(rng):
    for _ in range(200):
        x = rng.uniform(-1, 1, (5, 2)) * 1000 + 500
        c = p2.conic_through_points(x)
        h = np.hstack([x, np.ones((5, 1))])
        assert rel_res(c, h).max() < 1e-12
    with pytest.raises(p2.Degenerate):
        p2.conic_through_points([[0, 0], [1, 1], [2, 2], [3, 3], [1, 0]])
    with pytest.raises(p2.InvalidArgument):
        p2.conic_through_points(np.zeros((4, 2)))


def test_tangent_polar_pole_dual(rng):
    for _ in range(100):
        p, xy = ellipse_points(rng, 7)
        k = Conic.fit(xy)
        x = np.append(xy[0], 1.0)
        t = k.tangent(x, tol=1e-10)
        assert k.is_tangent_line(t, tol=1e-10)
        pts = k.intersect_line(t, tol=1e-10)
        assert pts.shape == (1, 3) and proj_dist(pts[0], x) < 1e-9
        y = rng.uniform(-1, 1, 3)
        assert proj_dist(k.pole(k.polar(y)), y) < 1e-11
        # C* ~ adj C and tangent lines are on it
        d = k.dual()
        assert rel_res(d, t)[0] < 1e-12
        # under H: C' = H^-T C H^-1 and C*' = H C* H^T ~ adj(C')
        h = random_h(rng)
        k2 = k.map(h)
        assert proj_dist(k2.matrix, np.linalg.inv(h).T @ k.matrix @ np.linalg.inv(h)) < 1e-13
        assert proj_dist(k2.dual(), h @ d @ h.T) < 1e-11
        assert proj_dist(k2.dual(), k.map_dual(h)) < 1e-11
        assert k2.contains(h @ x, tol=1e-12)


def test_polar_exact():
    # the polar of the centre of a circle is the line at infinity, and back
    c = p2.conic_from_coeffs([1, 0, 1, -2, 0, -3])  # (x - 1)^2 + y^2 = 4
    assert proj_dist(p2.conic_polar(c, [1, 0, 1]), [0, 0, 1]) < 1e-15
    assert proj_dist(p2.conic_pole(c, [0, 0, 1]), [1, 0, 1]) < 1e-15
    with pytest.raises(p2.Degenerate):  # the vertex of a line pair has no polar
        p2.conic_polar(p2.conic_from_lines([1, 0, 0], [0, 1, 0]), [0, 0, 1])


def test_tangents_from_point():
    ls = p2.conic_tangents_from_point(CIRCLE, [2, 0, 1])
    assert ls.shape == (2, 3)
    for l in ls:
        assert p2.conic_is_tangent_line(CIRCLE, l)
    assert p2.conic_tangents_from_point(CIRCLE, [1, 0, 1]).shape == (1, 3)
    assert p2.conic_tangents_from_point(CIRCLE, [0, 0, 1]).shape == (0, 3)


def test_intersect_line_counts():
    k = Conic(CIRCLE)
    assert k.intersect_line([0, 1, 0]).shape == (2, 3)
    assert k.intersect_line([0, 1, -1]).shape == (1, 3)
    assert k.intersect_line([0, 1, -2]).shape == (0, 3)
    pair = p2.conic_from_lines([1, 0, 0], [0, 1, 0])
    with pytest.raises(p2.Degenerate):
        p2.conic_intersect_line(pair, [1, 0, 0])


CLASSES = [
    ([0.25, 0, 1, 0, 0, -1], P.REAL, A.ELLIPSE),
    ([1, 0, 1, 0, 0, -1], P.REAL, A.CIRCLE),
    ([1, 0, 0, 0, -1, 0], P.REAL, A.PARABOLA),
    ([1, 0, -1, 0, 0, -1], P.REAL, A.HYPERBOLA),
    ([1, 0, 1, 0, 0, 1], P.IMAGINARY, A.IMAGINARY),
    ([0, 1, 0, -2, -1, 2], P.LINE_PAIR, A.LINES_CROSSING),  # (x - 1)(y - 2)
    ([1, 0, 0, 0, 0, -1], P.LINE_PAIR, A.LINES_PARALLEL),
    ([0, 0, 0, 1, 0, 0], P.LINE_PAIR, A.LINE_AND_INFINITY),  # x * w
    ([1, 0, 2, 0, 0, 0], P.COMPLEX_PAIR, A.COMPLEX_LINES_CROSSING),
    ([1, 0, 0, 0, 0, 1], P.COMPLEX_PAIR, A.COMPLEX_LINES_PARALLEL),
    ([1, 2, 1, 0, 0, 0], P.REPEATED_LINE, A.REPEATED_LINE),  # (x + y)^2
    ([0, 0, 0, 0, 0, 1], P.REPEATED_LINE, A.REPEATED_INFINITY),
]


@pytest.mark.parametrize("coef,proj,aff", CLASSES)
def test_classes_exact_and_perturbed(coef, proj, aff, rng):
    c = p2.conic_from_coeffs(coef)
    c = c / np.linalg.norm(c)
    for k in (1.0, -1e100, 1e-100):
        assert Conic(k * c).classify() == (proj, aff)
    # tol decides the boundaries of shape (conic_frame): those classes keep
    # under a perturbation below tol; the exact facts (a singular block, a
    # vanishing centred constant, l_inf a component) under rounding of
    # each entry
    tol = 1e-8
    by_tol = aff in (A.ELLIPSE, A.CIRCLE, A.HYPERBOLA, A.IMAGINARY, A.LINES_PARALLEL,
                     A.COMPLEX_LINES_PARALLEL)
    for _ in range(50):
        e = rng.normal(size=(3, 3))
        e = (e + e.T) / np.linalg.norm(e + e.T)
        d = 0.4 * tol * e if by_tol else 4 * np.finfo(float).eps * e * np.abs(c)
        assert p2.conic_classify(c + d, tol) == (proj, aff)
    # and the class is the same in every frame: H^T C H, H a similarity
    for _ in range(20):
        s = 10.0 ** rng.uniform(-100, 100)
        # x = s R x' + t: the conic scaled by 1/s, its centre moved by ~|t|/s,
        # 1e3 times its size
        h = p2.similarity(s, rng.uniform(-np.pi, np.pi), rng.uniform(-1e3, 1e3, 2))
        assert p2.conic_classify(h.T @ c @ h, tol) == (proj, aff)


def test_split_round_trip(rng):
    for _ in range(100):
        l, m = rng.uniform(-1, 1, (2, 3))
        kind, a, b = Conic.from_lines(l, m).split()
        assert kind == P.LINE_PAIR
        assert proj_dist(p2.conic_from_lines(a, b), p2.conic_from_lines(l, m)) < 1e-12
        assert proj_dist(p2.conic_vertex(p2.conic_from_lines(l, m)), np.cross(l, m)) < 1e-10
        kind, a, b = p2.conic_split(np.outer(l, l) + np.outer(m, m))
        assert kind == P.COMPLEX_PAIR
        assert proj_dist(np.cross(a, b), np.cross(l, m)) < 1e-10
    assert p2.conic_split(np.outer([1, 2, 3], [1, 2, 3]))[0] == P.REPEATED_LINE
    with pytest.raises(p2.Degenerate):
        p2.conic_split(CIRCLE)


def test_axes_and_center(rng):
    params = [1.0, -2.0, 3.0, 1.0, 0.4]
    k = Conic.from_axes(A.ELLIPSE, params)
    kind, q = k.axes()
    assert kind == A.ELLIPSE
    np.testing.assert_allclose(q, params, atol=1e-13)
    assert proj_dist(k.center(), [1, -2, 1]) < 1e-14
    kind, q = Conic.from_axes(A.HYPERBOLA, params).axes()
    assert kind == A.HYPERBOLA
    np.testing.assert_allclose(q, params, atol=1e-13)
    par = Conic.from_coeffs([1, 0, 0, 0, -1, 0])
    assert par.center()[2] == 0.0
    with pytest.raises(p2.IdealPoint):
        par.axes()
    with pytest.raises(p2.InvalidArgument):
        p2.conic_from_axes(A.PARABOLA, params)


def test_fits(rng):
    for _ in range(50):
        p, xy = ellipse_points(rng, 20)
        c = p2.conic_from_axes(A.ELLIPSE, p)
        assert proj_dist(p2.conic_fit(xy), c) < 1e-10
        assert proj_dist(p2.conic_fit_ellipse(xy), c) < 1e-9
        noisy = rng.uniform(-1, 1, (30, 2)) * [5, 1]
        assert Conic.fit_ellipse(noisy).classify(1e-14)[1] in (A.ELLIPSE, A.CIRCLE)
    line = np.stack([np.arange(10.0), 2 * np.arange(10.0)], axis=1)
    with pytest.raises(p2.Degenerate):
        p2.conic_fit(line)
    with pytest.raises(p2.Degenerate):
        p2.conic_fit_ellipse(line)
    with pytest.raises(p2.InvalidArgument):
        p2.conic_fit_ellipse(line[:4])


def test_dual_constructions():
    assert np.array_equal(p2.dual_conic_circular_points(), np.diag([1.0, 1, 0]))
    d = p2.dual_conic_from_points([1, 2, 1], [-1, 0, 1])
    assert p2.conic_rank(d) == 2
    assert p2.conic_rank(p2.dual_conic_from_points([1, 2, 1])) == 1
    lines = [p2.conic_tangent(CIRCLE, [np.cos(t), np.sin(t), 1]) for t in (0, 1, 2, 3, 4)]
    assert proj_dist(p2.dual_conic_through_lines(lines), p2.conic_dual(CIRCLE)) < 1e-13


def test_conic_conic():
    assert p2.INTERSECT_TOL == 1e-9
    a = p2.conic_from_coeffs([1, 0, 1, 0, 0, -4])
    b = p2.conic_from_coeffs([1 / 9, 0, 1, 0, 0, -1])
    x, mult = p2.conic_intersect(a, b)
    assert x.shape == (4, 3) and list(mult) == [1, 1, 1, 1]
    assert max(rel_res(a, x).max(), rel_res(b, x).max()) < 1e-15
    x, mult = Conic(CIRCLE).intersect(p2.conic_from_coeffs([1, 0, 1, -4, 0, 3]))
    assert x.shape == (1, 3) and list(mult) == [2]
    x, mult = p2.conic_intersect(CIRCLE, 4 * CIRCLE + np.diag([0, 0, -12.0]))
    assert x.shape == (0, 3)
    with pytest.raises(p2.Degenerate):
        p2.conic_intersect(CIRCLE, -2 * CIRCLE)


def test_immutable():
    k = Conic(CIRCLE)
    with pytest.raises(p2.Degenerate):  # a singular H
        k.map(np.zeros((3, 3)))
    with pytest.raises(AttributeError):
        k.foo = 1
    with pytest.raises(ValueError):
        k.matrix[0, 0] = 5.0


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_nonfinite(bad):
    c = CIRCLE.copy()
    c[0, 1] = bad
    for f in (p2.conic_to_coeffs, p2.conic_dual, p2.conic_rank, p2.conic_classify,
              p2.conic_center, p2.conic_axes, p2.conic_vertex, p2.conic_split):
        with pytest.raises(p2.NonFinite):
            f(c)
    with pytest.raises(p2.NonFinite):
        p2.conic_intersect(CIRCLE, c)
    with pytest.raises(p2.NonFinite):
        p2.conic_fit([[0, 0], [1, bad], [2, 0], [3, 1], [4, 4], [5, 0]])
    with pytest.raises(p2.NonFinite):
        p2.conic_eval(CIRCLE, [1, bad, 1])


def test_bad_tolerance_and_shapes():
    with pytest.raises(p2.InvalidArgument):
        p2.conic_rank(CIRCLE, tol=-1)
    with pytest.raises(p2.InvalidArgument):
        p2.conic_contains(CIRCLE, [1, 0, 1], tol=np.nan)
    with pytest.raises(p2.InvalidArgument):
        p2.conic_from_coeffs([1, 2, 3])
    with pytest.raises(p2.Degenerate):
        p2.conic_tangent(CIRCLE, [0, 0, 1])
    with pytest.raises(p2.Degenerate):
        p2.conic_pole(p2.conic_from_lines([1, 0, 0], [0, 1, 0]), [1, 1, 1])
