"""The warp's horizon rule: nothing from behind the camera

A ground plane (a checkerboard) seen by a camera that looks at the
horizon, the red line: the image of the plane's line at infinity,
H^-T (0, 0, 1).  A pixel above it has a preimage with w < 0, a point
behind the camera.  Dividing by w whatever its sign (left) draws the
ground behind the camera there, upside down, in the sky.  `warp` (right)
is oriented: it draws a pixel only if its preimage has w > 0, and leaves
the sky at the fill colour (as it does just below the horizon, where the
ground in front is beyond the board's far edge).
"""
import sys

import numpy as np

import draw
import p2geom

OUT_W, OUT_H = 480, 300
SKY = (200, 220, 250)
# destination pixel (u, v) -> ground (board) pixel: w = 0.01 v - 1.2, the
# horizon is the row v = 120
G = np.array([[0.5, 4.0, -640.0], [0.0, 3.0, -420.0], [0.0, 0.01, -1.2]])
G[0, 2] += 0.5 * 80  # centre the board on the narrower picture


def naive_warp(board, Ginv_of_dest):
    """Nearest-neighbour resampling that divides by w whatever its sign."""
    vv, uu = np.mgrid[0:OUT_H, 0:OUT_W]
    p = np.einsum("ij,jhw->ihw", Ginv_of_dest, np.stack([uu, vv, np.ones_like(uu)]).astype(float))
    with np.errstate(divide="ignore", invalid="ignore"):
        x, y = np.rint(p[0] / p[2]), np.rint(p[1] / p[2])
    inside = (p[2] != 0) & (x >= 0) & (x < board.shape[1]) & (y >= 0) & (y < board.shape[0])
    out = draw.canvas(OUT_W, OUT_H, SKY)
    out[inside] = board[y[inside].astype(int), x[inside].astype(int)]
    return out


def make():
    board = draw.checkerboard(800, 800, 40)
    H = p2geom.mat3_inverse(G)          # ground to picture
    horizon = p2geom.map_line(H, [0, 0, 1])   # H^-T l_inf
    naive = naive_warp(board, G)
    oriented = p2geom.warp(board, H, (OUT_H, OUT_W), interpolation="nearest", fill=SKY)
    for img in (naive, oriented):
        # the horizon a x + b y + c = 0 across the picture
        a, b, c = horizon
        draw.polyline(img, [[0, -c / b], [OUT_W - 1, -(a * (OUT_W - 1) + c) / b]], draw.RED)
    facts = {"G": G.tolist(), "horizon": (np.asarray(horizon) / np.abs(horizon).max()).tolist(),
             "sky": list(SKY), "size": [OUT_W, OUT_H], "gap": 8}
    return draw.side_by_side(naive, oriented), facts


def main(outdir):
    draw.save(outdir, "horizon", make)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
