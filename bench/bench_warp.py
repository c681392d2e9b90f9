"""p2geom.warp against cv2.warpPerspective on the same H, in one process,
single thread: 1920 x 1080, u8 with 1 and 3 channels and f32 with 1;
nearest, bilinear, bicubic.  The fastest of `runs` calls of each, the two
taken in turns, and their ratio (what a Python caller pays, the crossing
into C and the allocation of the output included).  The times are the
process's CPU time (every thread's), so that neither side can hide work in
a worker thread and other jobs on a shared machine do not count; cv2 runs
with cv2.setNumThreads(1), and the last line checks that it then runs on
one thread (its CPU time over its wall time, 1 for one thread) and what
it gets from its default thread count.

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_warp.py [runs]
"""
import sys
import time

import numpy as np

import p2geom as p2

try:
    import cv2
except ImportError:  # pragma: no cover
    sys.exit("bench_warp.py needs cv2 (opencv-python-headless, or Debian's python3-opencv)")


def pair_times(f, g, runs, clock):
    """The fastest of runs calls of f and of g, taken in turns."""
    f()
    g()
    tf = tg = float("inf")
    for _ in range(runs):
        t0 = clock()
        f()
        t1 = clock()
        g()
        t2 = clock()
        tf, tg = min(tf, t1 - t0), min(tg, t2 - t1)
    return tf, tg


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    default_threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    h, w = 1080, 1920
    H = np.array([[0.93, 0.08, 40.0], [-0.05, 0.97, 30.0], [4e-5, 6e-5, 1.0]])
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    base = 0.5 + 0.25 * np.sin(x / 9) * np.cos(y / 13) + 0.2 * np.sin((x + 0.7 * y) / 31)
    images = {"u8 1ch": np.round(base * 255).astype(np.uint8),
              "u8 3ch": np.round(np.stack([base, base[::-1], base[:, ::-1]], -1) * 255).astype(np.uint8),
              "f32 1ch": base.astype(np.float32)}
    flags = {"nearest": cv2.INTER_NEAREST, "bilinear": cv2.INTER_LINEAR, "bicubic": cv2.INTER_CUBIC}
    print(f"p2geom {p2.version()}, cv2 {cv2.__version__} (threads {cv2.getNumThreads()}), "
          f"{w}x{h}, {runs} runs, fastest, process CPU ms")
    print(f"{'image':8} {'interp':9} {'p2geom':>8} {'cv2':>8} {'ratio':>6}")
    for name, img in images.items():
        for interp, flag in flags.items():
            tp, tc = pair_times(lambda: p2.warp(img, H, interpolation=interp),
                                lambda: cv2.warpPerspective(img, H, (w, h), flags=flag),
                                runs, time.process_time)
            print(f"{name:8} {interp:9} {1e3 * tp:8.2f} {1e3 * tc:8.2f} {tp / tc:6.2f}")
    img = images["u8 1ch"]
    call = lambda: cv2.warpPerspective(img, H, (w, h), flags=cv2.INTER_LINEAR)
    cpu, wall = pair_times(call, call, runs, time.process_time)[0], \
        pair_times(call, call, runs, time.perf_counter)[0]
    cv2.setNumThreads(default_threads)
    wall_default = pair_times(call, call, runs, time.perf_counter)[0]
    cv2.setNumThreads(1)
    print(f"cv2 u8 1ch bilinear with setNumThreads(1): CPU / wall {cpu / wall:.2f} (<= 1: one thread); "
          f"with its default {default_threads} threads, wall {1e3 * wall_default:.2f} ms "
          f"against {1e3 * wall:.2f} ms")


if __name__ == "__main__":
    main()
