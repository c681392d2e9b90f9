"""Rectification from four corners (HZ example 2.12)

A board photographed at an angle (left), its four imaged corners marked;
`rectify_corners` gives the homography that takes them to a rectangle
whose sides are the mean imaged side lengths, and `warp` resamples the
photograph under it (right).  The board's squares come back square up to
one scale per axis (four points fix H, not the board's aspect ratio), the
red disc in the top-left square where it was: nothing is mirrored.
"""
import sys

import numpy as np

import draw
import p2geom

BOARD_W, BOARD_H, SQUARE = 400, 300, 50
CORNERS = [[150, 60], [560, 120], [520, 420], [90, 380]]  # TL, TR, BR, BL in the photo


def make():
    board = draw.checkerboard(BOARD_W, BOARD_H, SQUARE)
    # the photograph: the board's corners to CORNERS, on a grey table
    src = [[0, 0], [BOARD_W - 1, 0], [BOARD_W - 1, BOARD_H - 1], [0, BOARD_H - 1]]
    H_photo, _ = p2geom.homography(src, CORNERS, method="4pt")
    photo = p2geom.warp(board, H_photo, (480, 640), interpolation="bicubic", fill=(170, 170, 170))
    # HZ example 2.12: the four imaged corners give H, warp gives the frontal view
    H, (w, h) = p2geom.rectify_corners(CORNERS)
    frontal = p2geom.warp(photo, H, (h, w), interpolation="bicubic")

    marked = photo.copy()
    draw.polyline(marked, CORNERS, draw.GREEN, width=2, closed=True)
    for x, y in CORNERS:
        draw.dot(marked, x, y, 6, draw.GREEN)
    facts = {"H": H.tolist(), "size": [w, h], "H_photo": H_photo.tolist(),
             "board": [BOARD_W, BOARD_H, SQUARE], "left_width": marked.shape[1], "gap": 8}
    return draw.side_by_side(marked, frontal), facts


def main(outdir):
    draw.save(outdir, "rectification", make)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
