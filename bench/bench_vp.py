"""The vanishing points of p2geom (p2geom.vanishing_points on
p2geom.line_segments) against lu-vp-detect (PyPI: lu_vp_detect.VPDetection,
OpenCV's LSD and a Manhattan search over three orthogonal directions), on
the same synthetic photos (bench/synthetic_views.py: a facade, a brick wall
and a checkerboard through a pinhole camera, tilt 20-55 degrees, f 0.8-1.5
times the width, 1280 x 960).

The error of a detector on a view: for each of the plane's two true
vanishing points (the photo H's first two columns), the angle between its
ray K^-1 v and the nearest detected one's (degrees; 90 when nothing is
found).  lu-vp-detect is given the true focal length and principal point,
which it needs; p2geom knows no camera.  Prints the median, the 90th
percentile and the share within 0.1 degree, per tilt and over all views,
and the time per view of each (process CPU time, one thread).

    pip install lu-vp-detect opencv-python-headless   # the bench only
    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_vp.py [per_tilt]
"""
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import synthetic_views as sv  # noqa: E402

import p2geom as p2  # noqa: E402

try:
    import cv2
    from lu_vp_detect import VPDetection
except ImportError:  # pragma: no cover
    sys.exit("bench_vp.py needs lu-vp-detect and cv2 (pip install lu-vp-detect "
             "opencv-python-headless)")


class _LSD:
    """cv2's LSD with its lines as (N, 1, 4), the shape lu-vp-detect reads
    (OpenCV 5 returns (N, 4))."""

    def __init__(self, *a):
        self.d = _create(*a)

    def detect(self, img):
        out = list(self.d.detect(img))
        if out[0] is not None and out[0].ndim == 2:
            out[0] = out[0][:, None, :]
        return tuple(out)


_create = cv2.createLineSegmentDetector
cv2.createLineSegmentDetector = _LSD


def rays(vps, k):
    r = (np.linalg.inv(k) @ np.asarray(vps, float).T).T
    return r / np.linalg.norm(r, axis=1)[:, None]


def errors(found, truth):
    if len(found) == 0:
        return [90.0] * len(truth)
    return [math.degrees(math.acos(min(1.0, float(np.max(np.abs(found @ t)))))) for t in truth]


def main():
    per_tilt = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    cv2.setNumThreads(1)
    res = {"p2geom": {}, "lu-vp-detect": {}}
    times = {"p2geom": 0.0, "lu-vp-detect": 0.0}
    n = 0
    for name, img, hp, k, _ in sv.views(1280, 960, per_tilt, seed=11):
        tilt = int(name.split("@")[1])
        truth = rays(hp[:, :2].T, k)
        t0 = time.process_time()
        vps, _ = p2.vanishing_points(p2.line_segments(img), k=3)
        times["p2geom"] += time.process_time() - t0
        mine = rays(vps, k) if len(vps) else np.zeros((0, 3))
        t0 = time.process_time()
        det = VPDetection(length_thresh=30, principal_point=(k[0, 2], k[1, 2]),
                          focal_length=k[0, 0], seed=1)
        theirs = det.find_vps(cv2.cvtColor(img, cv2.COLOR_GRAY2BGR))
        times["lu-vp-detect"] += time.process_time() - t0
        theirs = np.asarray(theirs, float)
        theirs = theirs / np.linalg.norm(theirs, axis=1)[:, None]
        res["p2geom"].setdefault(tilt, []).extend(errors(mine, truth))
        res["lu-vp-detect"].setdefault(tilt, []).extend(errors(theirs, truth))
        n += 1
    print(f"{n} views of 1280 x 960, two true vanishing points each: angular error, degrees")
    print(f"{'':14} {'tilt':>5} {'median':>8} {'p90':>8} {'<0.1 deg':>9}")
    for who, by in res.items():
        every = []
        for tilt in sorted(by):
            e = np.array(by[tilt])
            every += list(e)
            print(f"{who:14} {tilt:5d} {np.median(e):8.4f} {np.percentile(e, 90):8.4f} "
                  f"{np.mean(e < 0.1):9.2f}")
        e = np.array(every)
        print(f"{who:14} {'all':>5} {np.median(e):8.4f} {np.percentile(e, 90):8.4f} "
              f"{np.mean(e < 0.1):9.2f}   {1000 * times[who] / n:.1f} ms a view")
    print(f"time ratio p2geom / lu-vp-detect: {times['p2geom'] / times['lu-vp-detect']:.3f}")


if __name__ == "__main__":
    main()
