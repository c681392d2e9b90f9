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
    assert info.inliers.dtype == bool and info.inliers.shape == (300,)
    assert (info.inliers == truth).all()
    assert info.n_inliers == truth.sum()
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
    assert np.array_equal(a, b) and np.array_equal(ia.inliers, ib.inliers)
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
        assert _same(est, h) < 1e-9 and (info.inliers == truth).all()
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
        assert _same(est, h) < 1e-10 and (info.inliers == truth).all()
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
    assert p2geom.RobustInfo(**{**info.__dict__}).n_inliers == info.n_inliers
