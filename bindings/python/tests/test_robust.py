"""Robust estimation from Python: homography_robust, affine_robust,
similarity_robust and homography(method="robust")."""
import numpy as np
import pytest

import p2geom


def _matches(rng, h, n, outliers, sigma=0.0):
    src = rng.uniform(0, 1000, (n, 2))
    x = np.c_[src, np.ones(n)] @ h.T
    dst = x[:, :2] / x[:, 2:]
    truth = rng.uniform(0, 1, n) >= outliers
    dst[truth] += sigma * rng.standard_normal((truth.sum(), 2))
    bad = ~truth
    dst[bad] = dst[bad] + rng.uniform(30, 300, (bad.sum(), 2)) * rng.choice([-1, 1], (bad.sum(), 2))
    return src, dst, truth


def _h(rng):
    h = np.eye(3) + np.diag([0.05, -0.05, 0])
    h[:2, 2] = rng.uniform(-50, 50, 2)
    h[2, :2] = rng.uniform(-2e-4, 2e-4, 2)
    return h


def _same(a, b):
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    return min(np.abs(a - b).max(), np.abs(a + b).max())


@pytest.mark.parametrize("outliers", [0.3, 0.5, 0.8])
@pytest.mark.parametrize("scoring", ["msac", "count", "magsac"])
def test_exact(outliers, scoring):
    rng = np.random.default_rng(7)
    h = _h(rng)
    src, dst, truth = _matches(rng, h, 300, outliers)
    est, info = p2geom.homography_robust(src, dst, 2.0, scoring=scoring, seed=3)
    assert _same(est, h) < 1e-10
    assert info.mask.dtype == bool and info.mask.shape == (300,)
    assert (info.mask == truth).all()
    assert info.inliers == truth.sum()
    assert info.stop == "confidence"
    # the orientation rule: the inliers' images in front
    w = np.c_[src, np.ones(300)][truth] @ est[2]
    assert (w > 0).all()


def test_registry_and_determinism():
    rng = np.random.default_rng(8)
    h = _h(rng)
    src, dst, truth = _matches(rng, h, 500, 0.5, sigma=1.0)
    a, ia = p2geom.homography(src, dst, method="robust", threshold=3.0, seed=11)
    b, ib = p2geom.homography_robust(src, dst, 3.0, seed=11)
    assert np.array_equal(a, b) and np.array_equal(ia.mask, ib.mask)
    assert ia.rms < 1.6
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography(src, dst, method="robust")
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography(src, dst, method="robust", threshold=3.0, weights=np.ones(500))


def test_prosac_and_refine_choices():
    rng = np.random.default_rng(9)
    h = _h(rng)
    src, dst, truth = _matches(rng, h, 400, 0.7)
    q = truth + rng.uniform(0, 1.5, 400)
    for refine in ("none", "second", "both", "gold"):
        est, info = p2geom.homography_robust(src, dst, 1.0, quality=q, refine=refine)
        assert _same(est, h) < 1e-9 and (info.mask == truth).all()
    assert p2geom.robust_work_size(400, refine="gold", quality=True) > \
        p2geom.robust_work_size(400, refine="none")


def test_subgroups():
    rng = np.random.default_rng(10)
    th, s = 0.4, 1.3
    h = np.array([[s * np.cos(th), -s * np.sin(th), 20], [s * np.sin(th), s * np.cos(th), -7],
                  [0, 0, 1]])
    src, dst, truth = _matches(rng, h, 300, 0.6)
    for fn in (p2geom.similarity_robust, p2geom.affine_robust):
        est, info = fn(src, dst, 1.0)
        assert _same(est, h) < 1e-10 and (info.mask == truth).all()
        assert est[2, 2] > 0


def test_errors():
    rng = np.random.default_rng(11)
    src = rng.uniform(0, 1000, (50, 2))
    dst = rng.uniform(0, 1000, (50, 2))
    with pytest.raises(p2geom.Degenerate):
        p2geom.homography_robust(src, dst, 0.5)
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography_robust(src, dst, 0.0)
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography_robust(src, dst, 1.0, confidence=1.5)
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography_robust(src, dst, 1.0, scoring="best")
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography_robust(src, dst, 1.0, quality=np.ones(3))
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography_robust(src[:3], dst[:3], 1.0)
    bad = src.copy()
    bad[4, 1] = np.nan
    with pytest.raises(p2geom.NonFinite):
        p2geom.homography_robust(bad, dst, 1.0)
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.affine_robust(src, dst[:10], 1.0)


def test_info_and_tables():
    rng = np.random.default_rng(12)
    h = _h(rng)
    src, dst, truth = _matches(rng, h, 200, 0.4)
    for name in p2geom.SCORINGS:
        est, info = p2geom.homography_robust(src, dst, 2.0, scoring=name)
        assert isinstance(info, p2geom.RobustInfo)
        assert info.threshold == 2.0 and info.n == 200 and info.iterations >= 1
    # the cap reached with a model found is not an error
    _, info = p2geom.homography_robust(src, dst, 2.0, max_iter=2, min_iter=2, seed=5)
    assert info.stop == "maxiter" and info.iterations == 2
    assert p2geom.RobustInfo(**{**info.__dict__}).inliers == info.inliers


def test_six_matches_and_square():
    # six exact matches, three of them nearly collinear: the geometry determines H
    src = np.array([[0, 0], [100, 0], [50, 2], [0, 100], [100, 100], [30, 75]], float)
    h = np.array([[1.1, 0.05, 10], [-0.04, 0.95, 20], [1e-4, 2e-4, 1]])
    dst = p2geom.map_points(h, src)
    for t in (1.0, 3.0):
        est, info = p2geom.homography_robust(src, dst, t)
        assert _same(est, h) < 1e-10 and info.inliers == 6 and info.mask.all()
        assert not info.minimal
    # the 4 exact corners of a square under an affinity
    sq = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    a = np.array([[2, 0.5, 3], [-0.25, 1.5, 4], [0, 0, 1]])
    est, info = p2geom.affine_robust(sq, p2geom.map_points(a, sq), 0.1)
    assert _same(est, a) < 1e-10 and info.inliers == 4


@pytest.mark.parametrize("fn,m", [(p2geom.homography_robust, 4), (p2geom.affine_robust, 3),
                                  (p2geom.similarity_robust, 2),
                                  (p2geom.euclidean_robust, 2)])
def test_minimal(fn, m):
    rng = np.random.default_rng(13)
    th = 0.7
    h = np.array([[np.cos(th), -np.sin(th), 20], [np.sin(th), np.cos(th), -7], [0, 0, 1]])
    src = rng.uniform(0, 1000, (m, 2))
    est, info = fn(src, p2geom.map_points(h, src), 1.0)
    assert _same(est, h) < 1e-10
    assert info.minimal and info.stop == "minimal" and info.inliers == m and info.mask.all()
    with pytest.raises(ValueError):
        info.mask[0] = False  # read-only


def test_refusals_say_why():
    rng = np.random.default_rng(14)
    line = np.array([[0, 0], [1, 1], [3, 3], [0, 5]], float)
    square = np.array([[0, 0], [10, 0], [10, 10], [0, 10]], float)
    with pytest.raises(p2geom.Degenerate, match="collinear in the first image"):
        p2geom.homography_robust(line, square, 1.0)
    with pytest.raises(p2geom.Degenerate, match="collinear in the second image"):
        p2geom.homography_robust(square, line, 1.0)
    src = rng.uniform(0, 1000, (50, 2))
    dst = rng.uniform(0, 1000, (50, 2))
    with pytest.raises(p2geom.Degenerate, match=r"no model supported beyond its sample in \d+"):
        p2geom.homography_robust(src, dst, 0.5)
    same = np.tile([[3.0, -4.0]], (20, 1))
    with pytest.raises(p2geom.Degenerate, match="points of the first image all coincide"):
        p2geom.similarity_robust(same, dst[:20], 1.0)


def test_lmeds_and_refines():
    rng = np.random.default_rng(15)
    h = _h(rng)
    src, dst, truth = _matches(rng, h, 400, 0.3, sigma=1.0)
    est, info = p2geom.homography_robust(src, dst, 0.0, scoring="lmeds", seed=2)
    assert 2.0 < info.threshold < 5.0 and 1.0 < info.score < 2.0
    assert (info.mask[truth]).mean() > 0.95
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography_robust(src, dst, 0.0)  # a threshold of 0 is LMedS's alone
    for refine in p2geom.REFINES:
        est, info = p2geom.homography_robust(src, dst, 3.0, refine=refine, seed=2)
        x = np.c_[src, np.ones(400)][truth] @ est.T
        err = np.linalg.norm(x[:, :2] / x[:, 2:] - p2geom.map_points(h, src[truth]), axis=1)
        assert np.sqrt(np.mean(err ** 2)) < 0.3
    est, info = p2geom.euclidean_robust(src, p2geom.map_points(np.eye(3), src) + 5, 1.0)
    assert abs(est[0, 2] / est[2, 2] - 5) < 1e-9


@pytest.mark.parametrize("n", [4, 5, 6])
def test_small_n_opencv_accuracy(n):
    # OpenCV's accuracy setting: random points, a random H, exact images
    rng = np.random.default_rng(100 + n)
    for trial in range(20):
        h = _h(rng)
        src = rng.uniform(0, 100, (n, 2))
        est, info = p2geom.homography_robust(src, p2geom.map_points(h, src), 3.0, seed=trial)
        assert _same(est, h) < 1e-10 and info.inliers == n
        assert info.minimal == (n == 4)


def test_range_offsets():
    # 900-pixel data far from the origin: the right H or OutOfRange, never a wrong H
    rng = np.random.default_rng(16)
    g = np.array([[1.05, 0.03, 20], [-0.02, 0.97, -10], [2e-4, -1e-4, 1.0]])
    loc = rng.uniform(0, 900, (40, 2))
    img = p2geom.map_points(g, loc)
    for e in range(6, 16):
        src, dst = loc + 10.0 ** e, img + 10.0 ** e
        for fit in (lambda: p2geom.homography(src, dst)[0],
                    lambda: p2geom.homography_robust(src, dst, 1.0)[0]):
            try:
                h = fit()
            except p2geom.OutOfRange:
                assert e >= 7
                continue
            x = np.c_[src, np.ones(40)].astype(np.longdouble) @ h.astype(np.longdouble).T
            err = np.abs(x[:, :2] / x[:, 2:] - dst).max()
            assert err < 2e-6 * 900


def test_high_outliers_defaults():
    # 94 % outliers, half of them near misses as in real matches: solved with the defaults
    rng = np.random.default_rng(17)
    h = _h(rng)
    n = 1500
    src = rng.uniform(0, 1000, (n, 2))
    dst = p2geom.map_points(h, src)
    truth = rng.uniform(0, 1, n) >= 0.94
    dst[truth] += rng.normal(0, 0.7, (truth.sum(), 2))
    bad = ~truth
    near = bad & (rng.uniform(0, 1, n) < 0.5)
    a = rng.uniform(0, 2 * np.pi, near.sum())
    d = rng.uniform(5, 40, near.sum())
    dst[near] += np.c_[d * np.cos(a), d * np.sin(a)]
    far = bad & ~near
    dst[far] = rng.uniform(0, 1000, (far.sum(), 2))
    est, info = p2geom.homography_robust(src, dst, 3.0)
    err = np.linalg.norm(p2geom.map_points(est, src[truth]) - p2geom.map_points(h, src[truth]),
                         axis=1)
    assert np.sqrt(np.mean(err ** 2)) < 2.0
