"""p2geom.line_segments against cv2.createLineSegmentDetector (OpenCV's LSD,
scale 0.8) on the same grey 1280 x 960 pictures, in one process, one
thread: the fastest of `runs` calls of each, taken in turns, as process
CPU time (every thread's), and their ratio; then the agreement of the
segment sets.  OpenCV runs twice: with its default refinement
(LSD_REFINE_STD, which skips the NFA validation and so detects segments in
noise, counted at the end) and with LSD_REFINE_ADV (the paper's method,
with the NFA test and the rectangle improvement, as p2geom).

The pictures: real photos (docs/photo.png and, when scikit-image is
installed, its data images camera, astronaut, coffee, chelsea, brick,
rocket), resized to 1280 x 960, and synthetic ones drawn here (bright
rectangles on a dark ground, a checkerboard under a perspective map, both
with Gaussian noise of 3 grey levels).  Both detectors read the same u8
grey (cv2.cvtColor's).

Agreement, for each picture: a segment of one set is matched when a
segment of the other has both ends within 1 pixel of its ends (either
order; "ends"), or when both its ends lie within 1 pixel of the other's
segment and they overlap by half of the shorter ("on"); precision is the
share of p2geom's segments matched in OpenCV's (LSD_REFINE_ADV) set,
recall the share of OpenCV's matched in p2geom's.  "P on1", "R on1": the same at scale 1 for both (no resampling: the
detectors' own steps alone; at 0.8 OpenCV smooths by its GaussianBlur and
then a bilinear resize, p2geom by the paper's Gaussian sampled at the new
pixels, and the pictures they see differ).  Segments shorter than 10
pixels are left
out of the agreement (both detectors' smallest detections, where a
one-pixel difference of a region changes everything).

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_segments.py [runs]
"""
import os
import sys
import time

import numpy as np

import p2geom as p2

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_timing import pair_times  # noqa: E402

try:
    import cv2
except ImportError:  # pragma: no cover
    sys.exit("bench_segments.py needs cv2 (pip install opencv-python-headless)")

W, H = 1280, 960
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def grey(rgb):
    a = np.asarray(rgb)
    if a.dtype != np.uint8:
        a = np.clip(np.round(a * 255.0 if a.max() <= 1.0 else a), 0, 255).astype(np.uint8)
    if a.ndim == 3:
        a = cv2.cvtColor(a[:, :, :3], cv2.COLOR_RGB2GRAY)
    return cv2.resize(a, (W, H), interpolation=cv2.INTER_AREA if a.shape[1] > W else cv2.INTER_CUBIC)


def photos():
    out = []
    im = cv2.imread(os.path.join(ROOT, "docs", "photo.png"), cv2.IMREAD_COLOR)
    if im is not None:
        out.append(("docs/photo.png", grey(im[:, :, ::-1])))
    try:
        from skimage import data
    except ImportError:
        print("(scikit-image not installed: its data images left out)")
        return out
    for name in ("camera", "astronaut", "coffee", "chelsea", "brick", "rocket"):
        out.append(("skimage " + name, grey(getattr(data, name)())))
    return out


def synthetic(seed=12):
    rng = np.random.default_rng(seed)
    ys, xs = np.mgrid[0:H, 0:W].astype(np.float64)
    out = []
    # rectangles: 12 bright boxes of random sizes, anti-aliased by coverage
    g = np.full((H, W), 40.0)
    for _ in range(12):
        x0, y0 = rng.uniform(20, W - 300), rng.uniform(20, H - 240)
        x1, y1 = x0 + rng.uniform(60, 280), y0 + rng.uniform(60, 220)
        cx = np.clip(np.minimum(xs + 0.5, x1) - np.maximum(xs - 0.5, x0), 0, 1)
        cy = np.clip(np.minimum(ys + 0.5, y1) - np.maximum(ys - 0.5, y0), 0, 1)
        g = g * (1 - cx * cy) + rng.uniform(120, 230) * cx * cy
    g += rng.normal(0, 3, g.shape)
    out.append(("synthetic rectangles", np.clip(np.round(g), 0, 255).astype(np.uint8)))
    # a checkerboard of 40-pixel squares under a perspective map
    board = ((np.arange(800)[:, None] // 40 + np.arange(800)[None, :] // 40) % 2 * 150 + 50)
    src = np.array([[0, 0], [800, 0], [800, 800], [0, 800]], float)
    dst = np.array([[250, 120], [1050, 60], [1180, 900], [120, 820]], float)
    h, _ = p2.homography(src, dst)
    warped = p2.warp(board.astype(np.float32), h, (H, W), interpolation="bicubic", fill=128)
    warped = warped + rng.normal(0, 3, warped.shape)
    out.append(("synthetic checkerboard", np.clip(np.round(warped), 0, 255).astype(np.uint8)))
    return out


def seg_point_dist(p, a, b):
    """Distance of points p (n, 2) to segments a-b (m, 2): (n, m)."""
    d = b - a
    L2 = np.maximum((d ** 2).sum(1), 1e-12)
    t = ((p[:, None, :] - a[None]) * d[None]).sum(2) / L2[None]
    t = np.clip(t, 0, 1)
    q = a[None] + t[..., None] * d[None]
    return np.sqrt(((p[:, None, :] - q) ** 2).sum(2))


def matched(s, r, tol=1.0):
    """For each segment of s (n, 4), 'ends' and 'on' matches in r (m, 4)."""
    if len(s) == 0 or len(r) == 0:
        return np.zeros(len(s), bool), np.zeros(len(s), bool)
    a1, a2, b1, b2 = s[:, None, :2], s[:, None, 2:4], r[None, :, :2], r[None, :, 2:4]
    d = lambda u, v: np.sqrt(((u - v) ** 2).sum(2))
    ends = ((d(a1, b1) <= tol) & (d(a2, b2) <= tol)) | ((d(a1, b2) <= tol) & (d(a2, b1) <= tol))
    da = seg_point_dist(s[:, :2], r[:, :2], r[:, 2:4])
    db = seg_point_dist(s[:, 2:4], r[:, :2], r[:, 2:4])
    # overlap along r's direction
    u = r[:, 2:4] - r[:, :2]
    lr = np.linalg.norm(u, axis=1)
    u = u / np.maximum(lr, 1e-12)[:, None]
    t1 = ((s[:, None, :2] - r[None, :, :2]) * u[None]).sum(2)
    t2 = ((s[:, None, 2:4] - r[None, :, :2]) * u[None]).sum(2)
    lo, hi = np.maximum(np.minimum(t1, t2), 0), np.minimum(np.maximum(t1, t2), lr[None])
    ls = np.linalg.norm(s[:, 2:4] - s[:, :2], axis=1)
    overlap = (hi - lo) >= 0.5 * np.minimum(ls[:, None], lr[None])
    on = ((da <= tol) & (db <= tol) & overlap) | ends
    return ends.any(1), on.any(1)


def long_enough(s, n=10.0):
    return s[np.hypot(s[:, 2] - s[:, 0], s[:, 3] - s[:, 1]) >= n]


def triple_times(fs, runs, clock=time.process_time):
    """The fastest of runs calls of each of fs, taken in turns."""
    for f in fs:
        f()
    best = [float("inf")] * len(fs)
    for _ in range(runs):
        for i, f in enumerate(fs):
            t0 = clock()
            f()
            best[i] = min(best[i], clock() - t0)
    return best


def cv_segments(lsd, g):
    found = lsd.detect(g)[0]
    return found.reshape(-1, 4).astype(np.float64) if found is not None else np.zeros((0, 4))


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    cv2.setNumThreads(1)
    std = cv2.createLineSegmentDetector()                     # OpenCV's default
    adv = cv2.createLineSegmentDetector(cv2.LSD_REFINE_ADV)  # with the NFA test
    pics = photos() + synthetic()
    print("times: the fastest of %d calls, process CPU time; ratio = p2geom / OpenCV" % runs)
    print("OpenCV std: createLineSegmentDetector() (its default, LSD_REFINE_STD: no NFA test);")
    print("OpenCV adv: LSD_REFINE_ADV (the paper's method with its NFA validation and rectangle")
    print("improvement, what p2geom does); P/R: precision / recall of p2geom against OpenCV adv")
    print(f"{'picture (1280 x 960 u8 grey)':30s} {'p2geom':>8s} {'cv std':>8s} {'cv adv':>8s} "
          f"{'r std':>6s} {'r adv':>6s} {'n p2':>5s} {'n adv':>5s} {'n std':>5s} "
          f"{'P ends':>6s} {'R ends':>6s} {'P on':>6s} {'R on':>6s} {'P on1':>6s} {'R on1':>6s}")
    adv1 = cv2.createLineSegmentDetector(cv2.LSD_REFINE_ADV, 1.0)
    rs, ra, acc = [], [], []
    for name, g in pics:
        g = np.ascontiguousarray(g)
        tp, ts, ta = triple_times([lambda: p2.line_segments(g), lambda: std.detect(g),
                                   lambda: adv.detect(g)], runs)
        ours = p2.line_segments(g)[:, :4]
        ta_seg, ts_seg = cv_segments(adv, g), cv_segments(std, g)
        o, t = long_enough(ours), long_enough(ta_seg)
        e1, n1 = matched(o, t)
        e2, n2 = matched(t, o)
        # at scale 1: no resampling, the detectors' own steps alone
        o1, t1 = long_enough(p2.line_segments(g, scale=1.0)[:, :4]), long_enough(cv_segments(adv1, g))
        row = [e1.mean(), e2.mean(), n1.mean(), n2.mean(), matched(o1, t1)[1].mean(),
               matched(t1, o1)[1].mean()]
        rs.append(tp / ts)
        ra.append(tp / ta)
        acc.append(row)
        print(f"{name:30s} {tp * 1e3:6.1f}ms {ts * 1e3:6.1f}ms {ta * 1e3:6.1f}ms {tp / ts:6.2f} "
              f"{tp / ta:6.2f} {len(ours):5d} {len(ta_seg):5d} {len(ts_seg):5d} "
              f"{row[0]:6.3f} {row[1]:6.3f} {row[2]:6.3f} {row[3]:6.3f} {row[4]:6.3f} {row[5]:6.3f}")
    gm = lambda r: float(np.exp(np.mean(np.log(r))))
    a = np.mean(acc, axis=0)
    print(f"time ratio p2geom / OpenCV std: geometric mean {gm(rs):.2f}, worst {max(rs):.2f}; "
          f"p2geom / OpenCV adv: geometric mean {gm(ra):.2f}, worst {max(ra):.2f} (< 1: p2geom faster)")
    print(f"agreement with OpenCV adv, mean over the pictures: ends P {a[0]:.3f} R {a[1]:.3f}; "
          f"on P {a[2]:.3f} R {a[3]:.3f}; on at scale 1 P {a[4]:.3f} R {a[5]:.3f}")
    # the a-contrario promise: pure noise, 5 pictures of N(128, 40^2) grey
    rng = np.random.default_rng(5)
    noise = [np.clip(rng.normal(128, 40, (H, W)), 0, 255).astype(np.uint8) for _ in range(5)]
    counts = [sum(len(f(z)) for z in noise) for f in
              (p2.line_segments, lambda z: cv_segments(std, z), lambda z: cv_segments(adv, z))]
    print(f"segments in 5 noise pictures: p2geom {counts[0]}, OpenCV std {counts[1]}, "
          f"OpenCV adv {counts[2]}")
    # where each puts the edges of a box at (100.3, 80.7) - (300.6, 220.2),
    # anti-aliased, at scale 0.8: the signed offsets from the true edges
    xs, ys = np.arange(400.0), np.arange(300.0)
    x0, y0, x1, y1 = 100.3, 80.7, 300.6, 220.2
    cx = np.clip(np.minimum(xs + 0.5, x1) - np.maximum(xs - 0.5, x0), 0, 1)
    cy = np.clip(np.minimum(ys + 0.5, y1) - np.maximum(ys - 0.5, y0), 0, 1)
    box = np.round(40 + 160 * np.outer(cy, cx)).astype(np.uint8)
    for name, seg in (("p2geom", p2.line_segments(box)[:, :4]), ("OpenCV adv", cv_segments(adv, box))):
        off = []
        for r in seg:
            if abs(r[0] - r[2]) < 0.5 * abs(r[1] - r[3]):
                m = (r[0] + r[2]) / 2
                off.append(m - (x0 if abs(m - x0) < 3 else x1))
            elif abs(r[1] - r[3]) < 0.5 * abs(r[0] - r[2]):
                m = (r[1] + r[3]) / 2
                off.append(m - (y0 if abs(m - y0) < 3 else y1))
        print(f"edges of a box at scale 0.8, {name}: offsets from the true edges "
              + " ".join(f"{v:+.3f}" for v in off))
    # cv2's thread count check: CPU time over wall time of one call, 1 for one thread
    w0, c0 = time.perf_counter(), time.process_time()
    adv.detect(pics[0][1])
    print(f"OpenCV CPU / wall time: {(time.process_time() - c0) / (time.perf_counter() - w0):.2f}")


if __name__ == "__main__":
    main()
