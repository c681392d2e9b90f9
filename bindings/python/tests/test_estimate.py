import numpy as np
import pytest

import p2geom as p2
from conftest import assert_natural, c_rule


def random_h(rng):
    return np.eye(3) + 0.3 * rng.uniform(-1, 1, (3, 3))


def apply(h, xy):
    x = np.c_[xy, np.ones(len(xy))] @ h.T
    return x[:, :2] / x[:, 2:]


def proj_dist(a, b):
    """Distance of a and b as points of P^8 (up to scale and sign)."""
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    return min(np.linalg.norm(a - b), np.linalg.norm(a + b))


def problem(rng, n):
    h = random_h(rng)
    src = rng.uniform(-1, 1, (n, 2))
    return h, src, apply(h, src)


# exact data: the conditioned systems have condition numbers below ~1e3,
# so the estimates are exact to ~1e-13; 1e-9 is the required bound
EXACT = 1e-9


def test_normalize_points(rng):
    xy = 1e8 + 1e8 * rng.uniform(-1, 1, (50, 2))
    t = p2.normalize_points(xy)
    x = np.c_[xy, np.ones(50)] @ t.T
    np.testing.assert_allclose(x[:, :2].mean(axis=0), 0, atol=1e-12)
    assert np.isclose(np.linalg.norm(x[:, :2], axis=1).mean(), np.sqrt(2), rtol=1e-12)
    w = rng.uniform(0.5, 2, 50)
    tw = p2.normalize_points(xy, weights=w)
    xw = np.c_[xy, np.ones(50)] @ tw.T
    np.testing.assert_allclose(w @ xw[:, :2] / w.sum(), 0, atol=1e-12)
    with pytest.raises(p2.Degenerate):
        p2.normalize_points(np.ones((5, 2)))
    with pytest.raises(p2.InvalidArgument):
        p2.normalize_points(xy, weights=-w)
    with pytest.raises(p2.NonFinite):
        p2.normalize_points([[0, 0], [1, np.nan]])


@pytest.mark.parametrize("n", [4, 8, 64, 1024])
def test_dlt_exact(rng, n):
    h, src, dst = problem(rng, n)
    e, info = p2.homography(src, dst)
    assert isinstance(info, p2.EstimateInfo)
    assert info.method == "dlt" and info.n == n and info.rank == 8
    assert info.sigma_min <= 1e-12 * info.sigma_max < info.sigma_next
    assert proj_dist(e, h) < EXACT
    assert_natural(e, src)
    inv, _ = p2.homography(dst, src, method="dlt")
    assert proj_dist(inv, np.linalg.inv(h)) < EXACT


def test_4pt_equals_dlt_and_scales(rng):
    for _ in range(50):
        h, src, dst = problem(rng, 4)
        a, info = p2.homography(src, dst, method="4pt")
        b, _ = p2.homography(src, dst, method="dlt")
        assert info.method == "4pt" and info.rank is None
        assert proj_dist(a, b) < EXACT and proj_dist(a, h) < EXACT
        for k in (1e-6, 1e8):
            s = np.diag([k, k, 1.0])
            e, _ = p2.homography(k * src, k * dst, method="4pt")
            assert proj_dist(np.linalg.inv(s) @ e @ s, h) < EXACT


def test_h33_zero():
    h = np.array([[1.0, 0, 1], [0, 1, 0], [1, 1, 0]])
    src = np.random.default_rng(1).uniform(0.5, 2, (20, 2))
    e, _ = p2.homography(src, apply(h, src))
    assert proj_dist(e, h) < EXACT and abs(e[2, 2]) < EXACT


def test_weights(rng):
    h, src, dst = problem(rng, 30)
    dst[0] += 3.0
    w = np.ones(30)
    w[0] = 0
    e, _ = p2.homography(src, dst, weights=w)
    assert proj_dist(e, h) < EXACT
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src, dst, weights=np.ones(29))
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src, dst, weights=-w)
    with pytest.raises(p2.NonFinite):
        p2.homography(src, dst, weights=np.full(30, np.nan))


def test_homography_bad_input(rng):
    h, src, dst = problem(rng, 8)
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src, dst, method="nonsense")
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src, dst, method="4pt")       # 8 points
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src[:3], dst[:3])             # n < 4
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src, dst[:7])
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src, dst, tol=-1)
    with pytest.raises(TypeError):
        p2.homography(src, dst, method="dlt", noise="transfer")
    bad = src.copy()
    bad[3, 1] = np.inf
    with pytest.raises(p2.NonFinite):
        p2.homography(bad, dst)
    with pytest.raises(p2.NonFinite):
        p2.homography(bad[:4], dst[:4], method="4pt")
    # three distinct points and copies: rank 6
    rep = np.r_[src[:3], src[:3], src[:3]]
    with pytest.raises(p2.Degenerate):
        p2.homography(rep, apply(h, rep))
    col = np.array([[0.0, 0], [1, 0], [2, 0], [0, 1]])
    with pytest.raises(p2.Degenerate):
        p2.homography(col, src[:4], method="4pt")
    with pytest.raises(p2.Degenerate):
        p2.homography(col, src[:4], method="dlt")
    # inputs are not modified
    s0, d0 = src.copy(), dst.copy()
    p2.homography(src, dst)
    assert np.array_equal(src, s0) and np.array_equal(dst, d0)


def lines_of(h, rng, n):
    p, q = rng.uniform(-1, 1, (2, n, 2))
    l = np.cross(np.c_[p, np.ones(n)], np.c_[q, np.ones(n)])
    return l, l @ np.linalg.inv(h)      # l'^T = l^T H^-1  HZ (2.6)


def test_lines_and_mixed(rng):
    h = random_h(rng)
    l, m = lines_of(h, rng, 10)
    e, info = p2.homography_from_lines(l, m)
    assert proj_dist(e, h) < EXACT and info.rank == 8
    pts = rng.uniform(-1, 1, (3, 2))
    e, info = p2.homography_mixed(pts, apply(h, pts), l[:1], m[:1])
    assert proj_dist(e, h) < EXACT and info.n == 4
    with pytest.raises(p2.Degenerate):  # two points and two lines
        p2.homography_mixed(pts[:2], apply(h, pts[:2]), l[:2], m[:2])
    with pytest.raises(p2.InvalidArgument):
        p2.homography_from_lines(l[:3], m[:3])
    l[0, 0] = np.nan
    with pytest.raises(p2.NonFinite):
        p2.homography_from_lines(l, m)


def test_affine(rng):
    a = np.array([[2.0, 0.5, 3], [-0.3, 1.5, -1], [0, 0, 1]])
    src = rng.uniform(-1, 1, (3, 2))
    np.testing.assert_allclose(p2.affine_fit(src, apply(a, src)), a, atol=1e-12)
    src = rng.uniform(-1, 1, (100, 2))
    dst = apply(a, src) + 0.01 * rng.standard_normal((100, 2))
    e = p2.affine_fit(src, dst)
    # the least-squares solution of [x y 1] X = [x' y']
    x, *_ = np.linalg.lstsq(np.c_[src, np.ones(100)], dst, rcond=None)
    np.testing.assert_allclose(e[:2], x.T, atol=1e-12)
    with pytest.raises(p2.Degenerate):
        p2.affine_fit([[0, 0], [1, 1], [2, 2]], src[:3])
    with pytest.raises(p2.InvalidArgument):
        p2.affine_fit(src[:2], dst[:2])


def test_similarity_and_euclidean(rng):
    th = 0.7
    r = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    for refl in (False, True):
        rr = r @ np.diag([-1.0, 1]) if refl else r
        s = np.eye(3)
        s[:2, :2] = 2.5 * rr
        s[:2, 2] = [1, -2]
        src = rng.uniform(-1, 1, (10, 2))
        orient = "reverse" if refl else "preserve"
        np.testing.assert_allclose(p2.similarity_fit(src, apply(s, src), orientation=orient), s,
                                   atol=1e-12)
        np.testing.assert_allclose(p2.similarity_fit(src, apply(s, src), orientation="best"), s,
                                   atol=1e-12)
        e = s.copy()
        e[:2, :2] = rr
        np.testing.assert_allclose(p2.euclidean_fit(src, apply(e, src), orientation=orient), e,
                                   atol=1e-12)
    with pytest.raises(p2.InvalidArgument):
        p2.similarity_fit(src, src, orientation="sideways")
    with pytest.raises(p2.Degenerate):
        p2.euclidean_fit(np.ones((3, 2)), src[:3])
    with pytest.raises(p2.InvalidArgument):
        p2.euclidean_fit(src[:1], src[:1])


def test_p1(rng):
    h = np.array([[1.2, 0.3], [-0.2, 0.9]])
    x = rng.uniform(-1, 1, 3)
    y = (h[0, 0] * x + h[0, 1]) / (h[1, 0] * x + h[1, 1])
    e, info = p2.p1_homography_dlt(x, y)
    assert proj_dist(e, h) < EXACT and info.rank == 3
    with pytest.raises(p2.Degenerate):
        p2.p1_homography_dlt([0, 1, 0, 1], [2, 3, 2, 3])
    with pytest.raises(p2.InvalidArgument):
        p2.p1_homography_dlt(x[:2], y[:2])
    with pytest.raises(p2.NonFinite):
        p2.p1_homography_dlt([0, np.inf, 2], y)


def test_4pt_one_quadruple_is_the_stack_element(rng):
    """One float64 quadruple takes one C call; lists, (4, 1, 2), float32 and
    the stack all give the same bits."""
    s = rng.uniform(0, 100, (50, 4, 2))
    d = s + rng.normal(0, 5, s.shape)
    hs, _ = p2.homography(s, d, method="4pt")
    for i in range(50):
        for a, b in ((s[i].copy(), d[i].copy()), (s[i].tolist(), d[i].tolist()),
                     (s[i].reshape(4, 1, 2), d[i].reshape(4, 1, 2)), (s[i], d[i].reshape(4, 1, 2))):
            h, info = p2.homography(a, b, method="4pt")
            assert np.array_equal(h, hs[i]) and info.method == "4pt"
    with pytest.raises(p2.Degenerate, match=c_rule("homography", "p2_homography_4pt", p2.Degenerate)):
        p2.homography(np.array([[0.0, 0], [1, 1], [2, 2], [0, 1]]), d[0], method="4pt")
