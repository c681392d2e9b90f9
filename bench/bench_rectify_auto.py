"""The automatic rectification end to end on 1280 x 960 photos against the
line segment detector alone, one thread, in one process: the fastest of
`runs` calls of each, taken in turns, as process CPU time.

    LSD:    p2geom.line_segments(image), and OpenCV's
            cv2.createLineSegmentDetector (LSD_REFINE_ADV, the paper's method)
    auto:   p2geom.rectify_auto(segments, image_size=...) (vanishing points,
            the plane's families, the camera, the output's box)
    total:  p2geom.rectify_auto(image) (the detector included)

and the ratios auto / LSD (the goal: <= 0.5, the rectification no more than
half the detector it runs on) and total / OpenCV's LSD.  The photos:
bench/synthetic_views.py's (a facade, a brick wall, a checkerboard through a
pinhole camera, tilt 20-55 degrees) and docs/auto_photo.png resized, as
grey u8.

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_rectify_auto.py [runs]
"""
import os
import sys
import time
import zlib
import struct

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import synthetic_views as sv  # noqa: E402

import p2geom as p2  # noqa: E402

try:
    import cv2
except ImportError:  # pragma: no cover
    cv2 = None


def best(f, runs):
    t = []
    for _ in range(runs):
        t0 = time.process_time()
        f()
        t.append(time.process_time() - t0)
    return min(t)


def demo_photo(path):
    """docs/auto_photo.png (unfiltered 8-bit RGB rows, as the tool writes) as grey."""
    data = open(path, "rb").read()
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = np.frombuffer(zlib.decompress(idat), np.uint8).reshape(h, 3 * w + 1)[:, 1:]
    rgb = raw.reshape(h, w, 3).astype(np.float32)
    return np.rint(rgb @ np.array([0.299, 0.587, 0.114], np.float32)).astype(np.uint8)


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    photos = [(name, img) for name, img, *_ in sv.views(1280, 960, 1, seed=21)]
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "auto_photo.png")
    if os.path.exists(root) and cv2 is not None:
        photos.append(("docs/auto_photo", cv2.resize(demo_photo(root), (1280, 960),
                                                      interpolation=cv2.INTER_CUBIC)))
    lsd = None
    if cv2 is not None:
        cv2.setNumThreads(1)
        lsd = cv2.createLineSegmentDetector(cv2.LSD_REFINE_ADV)
    print(f"{'photo':18} {'segs':>5} {'LSD ms':>8} {'cv2 ms':>8} {'auto ms':>8} {'total ms':>9} "
          f"{'auto/LSD':>9} {'total/cv2':>10} level")
    sums = np.zeros(4)
    for name, img in photos:
        seg = p2.line_segments(img)
        t_lsd = best(lambda: p2.line_segments(img), runs)
        t_cv = best(lambda: lsd.detect(img), runs) if lsd is not None else float("nan")
        t_auto = best(lambda: p2.rectify_auto(seg, image_size=(1280, 960)), runs)
        t_total = best(lambda: p2.rectify_auto(img), runs)
        level = p2.rectify_auto(seg, image_size=(1280, 960))[2].level
        sums += (t_lsd, t_cv, t_auto, t_total)
        print(f"{name:18} {len(seg):5d} {1e3 * t_lsd:8.2f} {1e3 * t_cv:8.2f} {1e3 * t_auto:8.2f} "
              f"{1e3 * t_total:9.2f} {t_auto / t_lsd:9.3f} {t_total / t_cv:10.3f} {level}")
    print(f"{'all':18} {'':5} {1e3 * sums[0]:8.2f} {1e3 * sums[1]:8.2f} {1e3 * sums[2]:8.2f} "
          f"{1e3 * sums[3]:9.2f} {sums[2] / sums[0]:9.3f} {sums[3] / sums[1]:10.3f}")


if __name__ == "__main__":
    main()
