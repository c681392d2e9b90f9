"""Robust homographies on real feature matches: p2geom against OpenCV.

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_robust_features.py

Needs cv2 (pip install opencv-python-headless) and scikit-image, for this
bench only.  Each of scikit-image's sample photographs is warped by a known
homography H (a perspective tilt, rotation and scale), SIFT and ORB
keypoints are matched between the photo and its warp with a loose ratio
test (0.9), which leaves 10-70 % wrong matches, and every estimator gets
the same matches and threshold (3 px).  Printed per photo and detector: the
matches and their true outlier share (|H x - x'| >= 3 px), and per method
the time and the error at the image corners, max over the four corners of
|H^ c - H c| in pixels (a failure when no H comes back).
"""
import sys
import time

import numpy as np

try:
    import cv2
    import skimage.data
except ImportError:
    sys.exit("bench_robust_features.py needs cv2 and skimage: "
             "pip install opencv-python-headless scikit-image")

import p2geom

cv2.setNumThreads(1)
PHOTOS = ("camera", "astronaut", "coffee", "chelsea", "rocket", "brick", "immunohistochemistry")
THRESHOLD = 3.0


def apply(h, x):
    y = np.c_[x, np.ones(len(x))] @ np.asarray(h).T
    return y[:, :2] / y[:, 2:]


def gray(name):
    im = getattr(skimage.data, name)()
    if im.ndim == 3:
        im = cv2.cvtColor(im[..., :3], cv2.COLOR_RGB2GRAY)
    return im


def known_h(rng, w, h):
    """A tilt of up to 2e-4 / px, a rotation of up to 20 degrees and a scale
    of 0.8-1.2 about the image centre."""
    c = np.array([[1, 0, -w / 2], [0, 1, -h / 2], [0, 0, 1.0]])
    a, s = np.radians(rng.uniform(-20, 20)), rng.uniform(0.8, 1.2)
    r = np.array([[s * np.cos(a), -s * np.sin(a), 0], [s * np.sin(a), s * np.cos(a), 0], [0, 0, 1]])
    p = np.eye(3)
    p[2, :2] = rng.uniform(-2e-4, 2e-4, 2) * (512 / max(w, h))
    return np.linalg.inv(c) @ p @ r @ c


def matches(detector, norm, a, b):
    ka, da = detector.detectAndCompute(a, None)
    kb, db = detector.detectAndCompute(b, None)
    if da is None or db is None:
        return np.empty((0, 2)), np.empty((0, 2))
    pairs = cv2.BFMatcher(norm).knnMatch(da, db, k=2)
    good = [m for m, n in (p for p in pairs if len(p) == 2) if m.distance < 0.9 * n.distance]
    src = np.array([ka[m.queryIdx].pt for m in good], dtype=np.float64).reshape(-1, 2)
    dst = np.array([kb[m.trainIdx].pt for m in good], dtype=np.float64).reshape(-1, 2)
    return src, dst


def timed(f, repeat=3):
    best, out = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main():
    rng = np.random.default_rng(2026)
    methods = [("p2 robust", None)] + [(f"cv {n}", getattr(cv2, n)) for n in
                                       ("RANSAC", "USAC_MAGSAC", "USAC_ACCURATE")]
    detectors = [("SIFT", cv2.SIFT_create(), cv2.NORM_L2), ("ORB", cv2.ORB_create(3000),
                                                            cv2.NORM_HAMMING)]
    totals = {m: [] for m, _ in methods}
    times = {m: [] for m, _ in methods}
    fails = {m: 0 for m, _ in methods}
    print(f"{'photo':22s} {'det':4s} {'n':>5s} {'outl%':>6s}  " +
          "  ".join(f"{m:>22s}" for m, _ in methods))
    for name in PHOTOS:
        img = gray(name)
        hh, ww = img.shape
        H = known_h(rng, ww, hh)
        warped = cv2.warpPerspective(img, H, (ww, hh))
        corners = np.array([[0, 0], [ww, 0], [ww, hh], [0, hh]], dtype=np.float64)
        for dname, det, norm in detectors:
            src, dst = matches(det, norm, img, warped)
            n = len(src)
            if n < 8:
                continue
            true_err = np.linalg.norm(apply(H, src) - dst, axis=1)
            outl = np.mean(true_err >= THRESHOLD)
            cells = []
            for m, code in methods:
                if code is None:
                    f = lambda: p2geom.homography_robust(src, dst, THRESHOLD)[0]  # noqa: E731
                else:
                    f = lambda: cv2.findHomography(src, dst, code, THRESHOLD,  # noqa: E731
                                                   maxIters=10000, confidence=0.999)[0]
                try:
                    t, he = timed(f)
                except p2geom.Error:
                    t, he = np.nan, None
                if he is None:
                    fails[m] += 1
                    cells.append(f"{'fail':>22s}")
                    continue
                e = np.max(np.linalg.norm(apply(he, corners) - apply(H, corners), axis=1))
                totals[m].append(e)
                times[m].append(t)
                cells.append(f"{e:9.3f} px {1e3 * t:7.2f} ms")
            print(f"{name:22s} {dname:4s} {n:5d} {100 * outl:6.1f}  " + "  ".join(cells))
    print("median corner error / median time / failures:")
    for m, _ in methods:
        print(f"  {m:18s} {np.median(totals[m]):8.3f} px  {1e3 * np.median(times[m]):7.2f} ms"
              f"  {fails[m]} failed")


if __name__ == "__main__":
    main()
