"""p2geom from Python against OpenCV's Python binding, in the same process.

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_python.py

Needs opencv-python-headless (pip install opencv-python-headless); it is
for this bench only, not for the tests or CI.  Prints the time per call of

  - p2geom.homography(src, dst, method="4pt") against
    cv2.getPerspectiveTransform (4 points; float64 for p2geom, float32 for
    OpenCV, which takes nothing else);
  - p2geom.homography(..., method="dlt") and method="ml" at n = 1000
    against cv2.findHomography(..., 0), with the RMS error to the truth
    |H x - H_true x| over the true points (noise of 1 pixel in the second
    image);
  - p2geom.homography_robust at n = 1000 with 50 % outliers against
    cv2.findHomography with RANSAC, USAC_MAGSAC and USAC_ACCURATE, the same
    threshold (3 px), confidence (0.999) and cap (10000): median time over
    seeds, RMS to the truth over the true inliers, inlier precision and
    recall.

Each figure is the best of several rounds; the ratios are p2geom / OpenCV.
"""
import sys
import timeit

import numpy as np

try:
    import cv2
except ImportError:
    sys.exit("bench_python.py needs cv2: pip install opencv-python-headless")

import p2geom

cv2.setNumThreads(1)


def best(f, number, repeat=7):
    return min(timeit.repeat(f, number=number, repeat=repeat)) / number


def apply(h, x):
    y = np.c_[x, np.ones(len(x))] @ np.asarray(h).T
    return y[:, :2] / y[:, 2:]


def main():
    rng = np.random.default_rng(20261212)
    src = np.array([[0.0, 0], [640, 0], [640, 480], [0, 480]])
    dst = src + rng.uniform(-40, 40, (4, 2))
    s32, d32 = src.astype(np.float32), dst.astype(np.float32)
    h4, _ = p2geom.homography(src, dst, method="4pt")
    hc = cv2.getPerspectiveTransform(s32, d32)
    assert np.allclose(h4 / h4[2, 2], hc, rtol=1e-4, atol=1e-4)
    n = 100000
    t_p2 = best(lambda: p2geom.homography(src, dst, method="4pt"), n)
    t_cv = best(lambda: cv2.getPerspectiveTransform(s32, d32), n)
    print(f"4 points  p2geom.homography(method='4pt') {1e6 * t_p2:7.3f} us/call   "
          f"cv2.getPerspectiveTransform {1e6 * t_cv:7.3f} us/call   ratio {t_p2 / t_cv:.2f}")
    # the same float64 arrays given to both: OpenCV needs them as float32
    t_cv64 = best(lambda: cv2.getPerspectiveTransform(src.astype(np.float32),
                                                      dst.astype(np.float32)), n)
    print(f"4 points  cv2.getPerspectiveTransform from float64 arrays {1e6 * t_cv64:7.3f} us/call"
          f"   ratio {t_p2 / t_cv64:.2f}")

    m = 1000
    h = np.array([[1.05, 0.04, 12.0], [-0.03, 0.97, -8.0], [1.5e-4, -1e-4, 1.0]])
    x = rng.uniform(0, [640, 480], (m, 2))
    xp = apply(h, x) + rng.standard_normal((m, 2))
    reps = 300
    t_cv = best(lambda: cv2.findHomography(x, xp, 0), reps)
    e_cv = np.sqrt(np.mean(np.sum((apply(cv2.findHomography(x, xp, 0)[0], x) - apply(h, x)) ** 2, 1)))
    print(f"n = {m}   cv2.findHomography(..., 0) {1e6 * t_cv:8.1f} us/call   error to truth {e_cv:.5f} px")
    for method, kw in (("dlt", {}), ("ml", {"noise": "second"})):
        t = best(lambda: p2geom.homography(x, xp, method=method, **kw), reps)
        he, _ = p2geom.homography(x, xp, method=method, **kw)
        e = np.sqrt(np.mean(np.sum((apply(he, x) - apply(h, x)) ** 2, 1)))
        print(f"n = {m}   p2geom.homography(method='{method}') {1e6 * t:8.1f} us/call   "
              f"error to truth {e:.5f} px   ratio {t / t_cv:.2f}")

    robust(rng)


def robust(rng, n=1000, outliers=0.5, seeds=20):
    """Robust estimation at n = 1000, 50 % outliers, sigma = 1 px."""
    methods = [("p2geom.homography_robust", None)] + [
        (f"cv2 {name}", getattr(cv2, name)) for name in ("RANSAC", "USAC_MAGSAC", "USAC_ACCURATE")
        if hasattr(cv2, name)]
    rows = {name: ([], [], [], []) for name, _ in methods}
    for seed in range(seeds):
        r = np.random.default_rng(seed)
        h = np.eye(3) + np.diag([0.05, -0.04, 0.0])
        h[:2, 2] = r.uniform(-50, 50, 2)
        h[2, :2] = r.uniform(-2e-4, 2e-4, 2)
        x = r.uniform(0, 1000, (n, 2))
        truth = r.uniform(0, 1, n) >= outliers
        xp = apply(h, x) + r.standard_normal((n, 2))
        xp[~truth] = r.uniform(0, 1000, ((~truth).sum(), 2))
        for name, code in methods:
            if code is None:
                f = lambda: p2geom.homography_robust(x, xp, 3.0, seed=seed)  # noqa: E731
            else:
                f = lambda: cv2.findHomography(x, xp, code, 3.0, maxIters=10000,  # noqa: E731
                                               confidence=0.999)
            t = best(f, 1, repeat=3)
            he, info = f()
            mask = info.inliers if code is None else info.ravel().astype(bool)
            err = np.sqrt(np.mean(np.sum((apply(he, x[truth]) - apply(h, x[truth])) ** 2, 1)))
            tp = (mask & truth).sum()
            for lst, v in zip(rows[name], (t, err, tp / max(mask.sum(), 1), tp / truth.sum())):
                lst.append(v)
    t_ref = np.median(rows["cv2 RANSAC"][0]) if "cv2 RANSAC" in rows else 1.0
    bound = np.sqrt(8.0 / (n * (1 - outliers)))
    print(f"n = {n}, {100 * outliers:.0f} % outliers, sigma 1 px, {seeds} seeds "
          f"(ML bound sigma sqrt(8 / n_in) = {bound:.4f} px)")
    for name, (t, e, p, rc) in rows.items():
        print(f"  {name:28s} median {1e3 * np.median(t):7.2f} ms  x RANSAC {np.median(t) / t_ref:5.2f}"
              f"  RMS {np.median(e):.4f} px  precision {np.mean(p):.4f}  recall {np.mean(rc):.4f}")


if __name__ == "__main__":
    main()
