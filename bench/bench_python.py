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
    image).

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


if __name__ == "__main__":
    main()
