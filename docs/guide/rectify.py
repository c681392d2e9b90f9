"""HZ example 2.12 in Python: the frontal view of a rectangle from its four
imaged corners.  numpy reads and writes binary PPM (P6, maxval 255) here;
any image library's (h, w, 3) uint8 array works the same.

    python3 rectify.py photo.ppm frontal.ppm 118,52,566,118,548,402,92,446
"""
import sys

import numpy as np

import p2geom


def read_ppm(path):
    data = open(path, "rb").read()
    magic, w, h, maxval = data.split(maxsplit=4)[:4]
    if magic != b"P6" or maxval != b"255":
        raise ValueError(f"{path}: not a binary PPM of maxval 255")
    w, h = int(w), int(h)
    return np.frombuffer(data[len(data) - w * h * 3:], np.uint8).reshape(h, w, 3)


def write_ppm(path, img):
    h, w = img.shape[:2]
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h) + np.ascontiguousarray(img).tobytes())


def main(src, dst, corners):
    photo = read_ppm(src)
    corners = np.array(corners.split(","), float).reshape(4, 2)  # TL, TR, BR, BL
    H, (w, h) = p2geom.rectify_corners(corners)       # size: the mean side lengths
    frontal = p2geom.warp(photo, H, (h, w), interpolation="bicubic")
    write_ppm(dst, frontal)
    print(f"{w}x{h}")


if __name__ == "__main__":
    main(*sys.argv[1:4])
