"""Per-call cost of p2geom.homography(src, dst, method="4pt") from Python,
against cv2.getPerspectiveTransform in the same process (PyPI's
opencv-python-headless, when installed).  cv2 takes float32 points; it is
timed both on float32 arrays prepared beforehand and on the float64 arrays
p2geom takes (converted in the call).

    PYTHONPATH=build/bindings/python:bindings/python \
        OPENBLAS_NUM_THREADS=1 python3 bench/bench_estimate.py
"""
import timeit

import numpy as np

import p2geom as p2


def per_call(f, number=100000):
    return min(timeit.repeat(f, number=number, repeat=7)) / number


def main():
    rng = np.random.default_rng(5)
    src = np.array([[0.0, 0], [640, 0], [640, 480], [0, 480]])
    dst = src + rng.uniform(-30, 30, (4, 2))
    t_p2 = per_call(lambda: p2.homography(src, dst, method="4pt"))
    print(f"p2geom.homography(method='4pt')          {1e6 * t_p2:7.3f} us")
    try:
        import cv2
    except ImportError:
        print("cv2 not installed: no comparison")
        return
    s32, d32 = src.astype(np.float32), dst.astype(np.float32)
    t_cv = per_call(lambda: cv2.getPerspectiveTransform(s32, d32))
    t_cv64 = per_call(lambda: cv2.getPerspectiveTransform(src.astype(np.float32),
                                                          dst.astype(np.float32)))
    print(f"cv2.getPerspectiveTransform (float32)    {1e6 * t_cv:7.3f} us   "
          f"p2geom / cv2 = {t_p2 / t_cv:.2f}")
    print(f"cv2.getPerspectiveTransform (from f64)   {1e6 * t_cv64:7.3f} us   "
          f"p2geom / cv2 = {t_p2 / t_cv64:.2f}")
    h, _ = p2.homography(src, dst, method="4pt")
    c = cv2.getPerspectiveTransform(s32, d32)
    print(f"same H (up to scale): {np.allclose(h / h[2, 2], c / c[2, 2], rtol=1e-5)}")


if __name__ == "__main__":
    main()
