import numpy as np
import pytest

import p2geom as p2
from conftest import assert_natural


def random_h(rng):
    return np.eye(3) + 0.3 * rng.uniform(-1, 1, (3, 3))


def apply(h, x):
    y = np.c_[x, np.ones(len(x))] @ h.T
    return y[:, :2] / y[:, 2:]


def data(rng, n=50, sigma=0.0, both=False):
    h = random_h(rng)
    x = rng.uniform(-1, 1, (n, 2))
    xp = apply(h, x) + sigma * rng.standard_normal((n, 2))
    xs = x + (sigma * rng.standard_normal((n, 2)) if both else 0)
    return h, x, xs, xp


def proj_dist(a, b):
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    return min(np.linalg.norm(a - b), np.linalg.norm(a + b))


def test_residuals_closed_forms():
    h = np.array([[2.0, 0, 1], [0, 2, 0], [0, 0, 1]])
    src = np.array([[0.0, 0], [1, 0], [0, 1], [1, 1]])
    dst = apply(h, src)
    dst[0] += [0.3, 0.4]
    rms, r = p2.residuals(h, src, dst, "transfer")
    np.testing.assert_allclose(r, [0.5, 0, 0, 0], atol=1e-15)
    assert rms == pytest.approx(0.25, abs=1e-15)
    # Sampson is exact for an affine map: |d| / sqrt(1 + 2^2)
    _, r = p2.residuals(h, src, dst, "sampson")
    assert r[0] == pytest.approx(0.5 / np.sqrt(5), abs=1e-15)
    _, r = p2.residuals(h, src, dst, "symmetric")
    assert r[0] == pytest.approx(np.sqrt(0.3125), abs=1e-15)
    _, r = p2.residuals(h, src, dst, "algebraic")
    assert r[0] == pytest.approx(0.5 / np.sqrt(10), abs=1e-15)
    _, r = p2.residuals(h, src, dst, "reprojection", src_hat=src)
    assert r[0] == pytest.approx(0.5, abs=1e-15)
    # scale invariance, integer enum values accepted
    rms2, _ = p2.residuals(-1e5 * h, src, dst, p2.METRICS["transfer"])
    assert p2.NOISE_MODELS["second"] == p2.NOISE_MODELS["transfer"]
    assert rms2 == pytest.approx(rms, rel=1e-14)


def test_residuals_errors():
    h = np.eye(3)
    src = np.zeros((4, 2)) + np.arange(4)[:, None] * [1, 0.5]
    with pytest.raises(p2.InvalidArgument):
        p2.residuals(h, src, src, "reprojection")       # src_hat missing
    with pytest.raises(p2.InvalidArgument):
        p2.residuals(h, src, src, "nearest")
    with pytest.raises(p2.InvalidArgument):
        p2.residuals(h, src, src[:3])
    with pytest.raises(p2.InvalidArgument):
        p2.residuals(h, src, src, 9)
    with pytest.raises(p2.NonFinite):
        p2.residuals(np.full((3, 3), np.nan), src, src)
    with pytest.raises(p2.Degenerate):
        p2.residuals(np.zeros((3, 3)), src, src)
    h0 = np.array([[1.0, 0, 1], [0, 1, 0], [1, 0, 0]])   # the origin -> infinity
    with pytest.raises(p2.IdealPoint):
        p2.residuals(h0, [[0.0, 0]], [[1.0, 1]])
    # S H S^-1, S = diag(k, k, 1): the residuals scale by k while H / |H|_F
    # holds h31 / k; at k = 2^520 it would lose them below DBL_MIN
    hm = np.array([[1.0, 0.1, 0.3], [0.2, 1.0, 0.1], [0.1, 0.2, 1.0]])
    dst = apply(hm, src) + 0.01
    rms1, _ = p2.residuals(hm, src, dst)
    for k, ok in ((2.0 ** 480, True), (2.0 ** -480, True), (2.0 ** 520, False)):
        s = np.diag([k, k, 1.0])
        hs = s @ hm @ np.diag([1 / k, 1 / k, 1.0])
        for scale in (1.0, 2.0 ** -40):            # H and c H: the same answer
            if ok:
                rms, _ = p2.residuals(scale * hs, src * k, dst * k)
                assert rms / k == pytest.approx(rms1, rel=1e-12)
            else:
                with pytest.raises(p2.OutOfRange):
                    p2.residuals(scale * hs, src * k, dst * k)


def test_estimate_exact_and_h33_zero(rng):
    h, x, _, xp = data(rng)
    for noise in ("none", "second", "both", "gold"):
        he, info = p2.homography_estimate(x, xp, noise=noise)
        assert proj_dist(he, h) < 1e-9
        assert info.final_rms < 1e-9 and info.converged
    hz = np.array([[1.0, 0.2, 0.5], [0.1, 1, -0.3], [0.4, 0.6, 0]])
    x = rng.uniform(1, 3, (40, 2))
    he, _ = p2.homography_estimate(x, apply(hz, x), noise="gold")
    assert proj_dist(he, hz) < 1e-9 and abs(he[2, 2]) < 1e-9


def test_ml_bound(rng):
    # noise in the second image only: the RMS distance to the truth over the
    # points reaches sigma sqrt(8/n); 300 trials give a spread of about
    # 0.25 / sqrt(300) = 1.4%, so 6% is 4 standard deviations
    n, sigma, acc = 50, 1e-3, 0.0
    for _ in range(300):
        h, x, _, xp = data(rng, n, sigma)
        he, info = p2.homography_estimate(x, xp, noise="second")
        assert info.final_rms <= info.initial_rms
        acc += np.mean(np.sum((apply(he, x) - apply(h, x)) ** 2, axis=1))
    assert np.sqrt(acc / 300) == pytest.approx(sigma * np.sqrt(8 / n), rel=0.06)


def test_both_images_gold_beats_transfer(rng):
    err = {"second": 0.0, "both": 0.0, "gold": 0.0}
    for _ in range(100):
        h, x, xs, xp = data(rng, 200, 0.05, both=True)
        for noise in err:
            he, _ = p2.homography_estimate(xs, xp, noise=noise)
            err[noise] += np.sum((apply(he, x) - apply(h, x)) ** 2)
    assert err["gold"] < err["second"] and err["both"] < err["second"]


def test_refine_info_and_cap(rng):
    h, x, xs, xp = data(rng, 60, 0.01, both=True)
    h0 = h + 0.2 * rng.uniform(-1, 1, (3, 3))
    he, info = p2.homography_refine(h0, xs, xp, noise="gold", max_iter=1)
    assert isinstance(info, p2.RefineInfo)
    assert info.iterations == 1 and info.stop == "maxiter" and not info.converged
    he, info = p2.homography_refine(h0, xs, xp, noise="gold")
    assert info.converged and info.stop in ("ftol", "xtol", "stalled")
    assert info.metric == "reprojection" and info.src_hat.shape == (60, 2)
    rms, _ = p2.residuals(he, xs, xp, "reprojection", src_hat=info.src_hat)
    assert rms == pytest.approx(info.final_rms, rel=1e-9)
    assert p2.homography_refine_work_size(60, "gold") == 4 * 60 * 8
    assert p2.homography_refine_work_size(60, "second") == 0


def test_refine_errors(rng):
    h, x, _, xp = data(rng, 10)
    with pytest.raises(p2.InvalidArgument):
        p2.homography_refine(h, x[:3], xp[:3])
    with pytest.raises(p2.InvalidArgument):
        p2.homography_refine(h, x, xp, noise="none")
    with pytest.raises(p2.InvalidArgument):
        p2.homography_refine(h, x, xp, noise="loud")
    with pytest.raises(p2.InvalidArgument):
        p2.homography_refine(h, x, xp, max_iter=-1)
    with pytest.raises(p2.InvalidArgument):
        p2.homography_refine_work_size(3)
    with pytest.raises(p2.NonFinite):
        p2.homography_refine(h, np.where(np.arange(20).reshape(10, 2) == 3, np.inf, x), xp)
    with pytest.raises(p2.Degenerate):
        p2.homography_refine(h, np.ones((10, 2)), xp)
    hi = np.array([[1.0, 0, 0], [0, 1, 0], [-x[0, 1], x[0, 0], 0]])
    with pytest.raises(p2.IdealPoint):
        p2.homography_refine(hi, x, xp)
    with pytest.raises(p2.Degenerate):
        p2.homography_estimate(np.c_[np.arange(10.0), 2 * np.arange(10.0)], xp)
    with pytest.raises(p2.NonFinite):
        p2.homography_estimate(np.full((10, 2), np.nan), xp)


def test_homography_method_ml(rng):
    h, x, xs, xp = data(rng, 80, 0.01, both=True)
    for noise, metric in (("second", "transfer"), ("both", "sampson"), ("gold", "reprojection")):
        he, info = p2.homography(xs, xp, method="ml", noise=noise)
        assert isinstance(info, p2.RefineInfo) and info.method == "ml" and info.n == 80
        assert info.noise == noise and info.metric == metric and info.converged
        # the same as the C call behind it
        he2, info2 = p2.homography_estimate(xs, xp, noise=noise)
        np.testing.assert_array_equal(he, he2)
        assert info.final_rms == info2.final_rms <= info.initial_rms
    he, info = p2.homography(xs, xp, method="ml")          # noise="second" by default
    assert info.noise == "second"
    he, info = p2.homography(xs, xp, method="ml", noise="none")
    assert info.iterations == 0 and info.stop == "none"
    he, info = p2.homography(xs, xp, method="ml", noise="gold", max_iter=1)
    assert not info.converged and info.stop == "maxiter"
    with pytest.raises(p2.InvalidArgument):
        p2.homography(xs, xp, method="ml", weights=np.ones(80))
    with pytest.raises(p2.InvalidArgument):
        p2.homography(xs, xp, method="ml", noise="pink")
    with pytest.raises(TypeError):
        p2.homography(xs, xp, method="dlt", noise="gold")
    with pytest.raises(p2.Degenerate):
        p2.homography(np.c_[np.arange(10.0), np.arange(10.0)], xp[:10], method="ml")


def test_4pt_lean_path_agrees_with_the_general_one(rng):
    # the fast path takes (4, 2) float64 C-contiguous arrays; every other
    # input goes the general way, with the same result or the same error
    h = random_h(rng)
    src = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])
    dst = apply(h, src)
    ref, info = p2.homography(src, dst, method="4pt")
    assert info.method == "4pt" and info.n == 4
    assert proj_dist(ref, h) < 1e-12
    assert_natural(ref, src)
    variants = [src.tolist(), src.astype(np.float32), np.asfortranarray(src),
                np.c_[src, src][:, :2]]  # a strided view
    for v in variants:
        e, _ = p2.homography(v, dst, method="4pt")
        assert proj_dist(e, ref) < 1e-6 if np.asarray(v).dtype == np.float32 else \
            np.array_equal(e, ref)
    ref2, _ = p2.homography(src, dst, method="4pt", tol=1e-10)
    np.testing.assert_array_equal(ref2, ref)
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src, dst, method="4pt", tol=-1.0)
    with pytest.raises(p2.InvalidArgument):
        p2.homography(np.r_[src, src[:1]], np.r_[dst, dst[:1]], method="4pt")
    with pytest.raises(p2.InvalidArgument):
        p2.homography(src.reshape(2, 4), dst.reshape(2, 4), method="4pt")
    with pytest.raises(p2.Degenerate):
        p2.homography(np.array([[0.0, 0], [1, 1], [2, 2], [0, 1]]), dst, method="4pt")
    with pytest.raises(p2.NonFinite):
        p2.homography(np.where(src == 1, np.nan, src), dst, method="4pt")
