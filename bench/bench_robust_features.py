"""Robust homographies on real feature matches: p2geom against PoseLib, OpenCV
and the inlier oracle.

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_robust_features.py

Needs cv2 (pip install opencv-python-headless), scikit-image and poselib
(pip install poselib), for this bench only.  Each of scikit-image's sample
photographs is warped by two known homographies H (a perspective tilt,
rotation and scale), the second with a blur and noise; SIFT and ORB
keypoints are matched between the photo and each warp with a loose ratio
test (0.9), which leaves 10-90 % wrong matches, and every estimator gets
the same matches and threshold (3 px).  The error of an H is the largest
corner error max |H^ c - H c| over the image's four corners; the oracle is
the maximum-likelihood fit (transfer error) to the true inliers alone
(|H x - x'| < 3 px), what a Gaussian fit reaches when the outliers are
known.  Printed per pair: the matches, the true outlier share, the
oracle's error, and per method its error / the oracle's and its time /
PoseLib's; then per feature type the medians over the pairs of both
ratios, the worst error / oracle and the failures (no H).  Options:
--refine NAME runs p2 with that final fit only (several may be given);
--quick: the first three photos.
"""
import argparse
import sys
import time

import numpy as np

try:
    import cv2
    import poselib
    import skimage.data
except ImportError:
    sys.exit("bench_robust_features.py needs cv2, skimage and poselib: "
             "pip install opencv-python-headless scikit-image poselib")

import p2geom

cv2.setNumThreads(1)
PHOTOS = ("camera", "astronaut", "coffee", "chelsea", "rocket", "brick",
          "immunohistochemistry", "coins", "page", "moon")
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
    ap = argparse.ArgumentParser()
    ap.add_argument("--refine", action="append", help="p2's final fit(s) (default: robust)")
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    rng = np.random.default_rng(2026)
    refines = args.refine or ["robust"]
    methods = [(f"p2 {r}", ("p2", r)) for r in refines] + [("poselib", ("poselib", None))] + \
        [(f"cv {n}", ("cv", getattr(cv2, n))) for n in ("USAC_MAGSAC", "USAC_ACCURATE")]
    detectors = [("SIFT", cv2.SIFT_create(), cv2.NORM_L2),
                 ("ORB", cv2.ORB_create(3000), cv2.NORM_HAMMING)]
    ratio = {(m, d): [] for m, _ in methods for d, _, _ in detectors}
    tratio = {(m, d): [] for m, _ in methods for d, _, _ in detectors}
    fails = {(m, d): 0 for m, _ in methods for d, _, _ in detectors}
    print(f"{'photo':22s} {'det':4s} {'n':>5s} {'outl%':>6s} {'oracle':>8s}  " +
          "  ".join(f"{m:>22s}" for m, _ in methods))
    print(f"{'':49s}" + "  ".join(f"{'err/oracle  t/poselib':>22s}" for _ in methods))
    for name in PHOTOS[:3] if args.quick else PHOTOS:
        img = gray(name)
        hh, ww = img.shape
        corners = np.array([[0, 0], [ww, 0], [ww, hh], [0, hh]], dtype=np.float64)
        for variant in range(2):
            H = known_h(rng, ww, hh)
            warped = cv2.warpPerspective(img, H, (ww, hh))
            if variant:  # a blur and sensor noise
                warped = cv2.GaussianBlur(warped, (0, 0), 1.2)
                noise = rng.normal(0, 4, warped.shape)
                warped = np.clip(warped + noise, 0, 255).astype(np.uint8)
            for dname, det, norm in detectors:
                src, dst = matches(det, norm, img, warped)
                n = len(src)
                if n < 8:
                    continue
                true_err = np.linalg.norm(apply(H, src) - dst, axis=1)
                truth = true_err < THRESHOLD
                if truth.sum() < 8:
                    continue
                ho, _ = p2geom.homography(src[truth], dst[truth], method="ml", noise="second")
                oracle = np.max(np.linalg.norm(apply(ho, corners) - apply(H, corners), axis=1))
                results = {}
                for m, (kind, code) in methods:
                    if kind == "p2":
                        f = lambda: p2geom.homography_robust(src, dst, THRESHOLD,  # noqa: E731
                                                             refine=code)[0]
                    elif kind == "poselib":
                        f = lambda: poselib.estimate_homography(  # noqa: E731
                            src, dst, {"max_reproj_error": THRESHOLD}, {})[0]
                    else:
                        f = lambda: cv2.findHomography(src, dst, code, THRESHOLD,  # noqa: E731
                                                       maxIters=100000, confidence=0.999)[0]
                    try:
                        t, he = timed(f)
                    except p2geom.Error:
                        t, he = np.nan, None
                    results[m] = (t, he)
                t_pl = results["poselib"][0]
                cells = []
                for m, _ in methods:
                    t, he = results[m]
                    if he is None:
                        fails[(m, dname)] += 1
                        cells.append(f"{'fail':>22s}")
                        continue
                    e = np.max(np.linalg.norm(apply(he, corners) - apply(H, corners), axis=1))
                    ratio[(m, dname)].append(e / oracle)
                    tratio[(m, dname)].append(t / t_pl)
                    cells.append(f"{e / oracle:10.3f} {t / t_pl:11.3f}")
                print(f"{name[:16] + ('/blur' if variant else ''):22s} {dname:4s} {n:5d} "
                      f"{100 * (1 - truth.mean()):6.1f} {oracle:8.3f}  " + "  ".join(cells))
                sys.stdout.flush()
    for dname, _, _ in detectors:
        print(f"{dname}: median error / oracle, worst error / oracle, median time / PoseLib, "
              f"failures ({len(ratio[('poselib', dname)])} pairs)")
        for m, _ in methods:
            r, tr = ratio[(m, dname)], tratio[(m, dname)]
            print(f"  {m:18s} {np.median(r):7.3f} {np.max(r):8.3f} {np.median(tr):9.3f}"
                  f"  {fails[(m, dname)]} failed")


if __name__ == "__main__":
    main()
