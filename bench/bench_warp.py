"""p2geom.warp against cv2.warpPerspective on the same H, in one process:
1920 x 1080, u8 with 1, 3 and 4 channels, bilinear and bicubic, at one
thread (p2geom threads=1, cv2.setNumThreads(1)) and at both libraries'
default threads (p2geom threads=None: the processors the process may use;
cv2's own default).  The fastest of `runs` calls of each, the two taken in
turns, and their ratio p2geom / cv2 (what a Python caller pays, the
crossing into C and the allocation of the output included).  One-thread
points are the process's CPU time (every thread's: neither side can hide
work in a worker thread, and other jobs on a shared machine do not count);
default-thread points are wall time.

Then the borders and sample types that 1.2 adds, against cv2 on a
perspective H: the largest difference |p2geom - cv2| over the pixels, and
over the pixels 2 or more from the picture's edge in the source (for the
floats, relative to the range of the image), with the time ratio.

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_warp.py [runs]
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
    sys.exit("bench_warp.py needs cv2 (pip install opencv-python-headless)")


H = np.array([[0.93, 0.08, 40.0], [-0.05, 0.97, 30.0], [4e-5, 6e-5, 1.0]])


def pattern(h, w):
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    return 0.5 + 0.25 * np.sin(x / 9) * np.cos(y / 13) + 0.2 * np.sin((x + 0.7 * y) / 31)


def speed_table(runs):
    h, w = 1080, 1920
    base = pattern(h, w)
    planes = [base, base[::-1], base[:, ::-1], base[::-1, ::-1]]
    images = {c: np.ascontiguousarray(np.round(np.stack(planes[:c], -1) * 255).astype(np.uint8)
                                      if c > 1 else np.round(base * 255).astype(np.uint8))
              for c in (1, 3, 4)}
    flags = {"bilinear": cv2.INTER_LINEAR, "bicubic": cv2.INTER_CUBIC}
    cv_default = cv2.getNumThreads()
    print(f"p2geom {p2.version()}, cv2 {cv2.__version__}, {w}x{h} u8, {runs} runs, fastest; "
          f"default threads: p2geom {len(os.sched_getaffinity(0))}, cv2 {cv_default}")
    print(f"{'ch':>2} {'interp':9} | {'1 thread (CPU ms)':^26} | {'default threads (wall ms)':^26}")
    print(f"{'':2} {'':9} | {'p2geom':>8} {'cv2':>8} {'ratio':>6}  | {'p2geom':>8} {'cv2':>8} {'ratio':>6}")
    worst = 0.0
    for c, img in images.items():
        for interp, flag in flags.items():
            cv2.setNumThreads(1)
            t1p, t1c = pair_times(lambda: p2.warp(img, H, interpolation=interp, threads=1),
                                  lambda: cv2.warpPerspective(img, H, (w, h), flags=flag),
                                  runs, time.process_time)
            cv2.setNumThreads(cv_default)
            tdp, tdc = pair_times(lambda: p2.warp(img, H, interpolation=interp),
                                  lambda: cv2.warpPerspective(img, H, (w, h), flags=flag),
                                  runs, time.perf_counter)
            worst = max(worst, t1p / t1c, tdp / tdc)
            print(f"{c:2d} {interp:9} | {1e3 * t1p:8.2f} {1e3 * t1c:8.2f} {t1p / t1c:6.2f}  | "
                  f"{1e3 * tdp:8.2f} {1e3 * tdc:8.2f} {tdp / tdc:6.2f}")
    print(f"largest ratio: {worst:.2f} (goal <= 0.70)")
    cv2.setNumThreads(cv_default)


def new_options(runs):
    h, w = 480, 640
    base = pattern(h, w)
    g = np.stack([base, base[::-1], base[:, ::-1]], -1)
    Hn = np.array([[0.6, 0.1, 120.0], [-0.08, 0.65, 90.0], [6e-4, 3e-4, 1.0]])
    cases = [("reflect", "u8", cv2.BORDER_REFLECT), ("reflect101", "u8", cv2.BORDER_REFLECT_101),
             ("wrap", "u8", cv2.BORDER_WRAP), ("constant", "s16", cv2.BORDER_CONSTANT),
             ("constant", "f64", cv2.BORDER_CONSTANT), ("reflect101", "f64", cv2.BORDER_REFLECT_101)]
    kinds = {"u8": lambda a: np.round(a * 255).astype(np.uint8),
             "s16": lambda a: np.round(a * 65535 - 32768).astype(np.int16),
             "f64": lambda a: a.astype(np.float64)}
    print(f"\nnew borders and types, {w}x{h} 3 channels, H with perspective reading beyond the "
          f"source; max |p2geom - cv2| (floats: / range); time ratio at one thread")
    print(f"{'border':10} {'type':4} {'interp':9} {'all':>9} {'inner':>9} {'ratio':>6}")
    cv2.setNumThreads(1)
    for border, kind, flag in cases:
        img = kinds[kind](g)
        span = float(img.max()) - float(img.min()) if kind == "f64" else 1.0
        for interp, iflag in (("bilinear", cv2.INTER_LINEAR), ("bicubic", cv2.INTER_CUBIC)):
            ours = p2.warp(img, Hn, interpolation=interp, border=border, threads=1)
            theirs = cv2.warpPerspective(img, Hn, (w, h), flags=iflag, borderMode=flag)
            d = np.abs(ours.astype(np.float64) - theirs.astype(np.float64)) / span
            # the pixels whose preimage lies 2 or more inside the source
            gi = np.linalg.inv(Hn)
            yy, xx = np.mgrid[0:h, 0:w].astype(np.float64)
            W = gi[2, 0] * xx + gi[2, 1] * yy + gi[2, 2]
            u = (gi[0, 0] * xx + gi[0, 1] * yy + gi[0, 2]) / W
            v = (gi[1, 0] * xx + gi[1, 1] * yy + gi[1, 2]) / W
            inner = (u >= 2) & (v >= 2) & (u <= w - 3) & (v <= h - 3)
            tp, tc = pair_times(lambda: p2.warp(img, Hn, interpolation=interp, border=border,
                                                threads=1),
                                lambda: cv2.warpPerspective(img, Hn, (w, h), flags=iflag,
                                                            borderMode=flag),
                                runs, time.process_time)
            print(f"{border:10} {kind:4} {interp:9} {d.max():9.3g} {d[inner].max():9.3g} "
                  f"{tp / tc:6.2f}")


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    speed_table(runs)
    new_options(max(3, runs // 2))


if __name__ == "__main__":
    main()
