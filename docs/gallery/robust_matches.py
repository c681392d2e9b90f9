"""Robust matches: inliers and outliers

Sixty matches between two views of a plane, a third of them wrong.
`homography_robust` (MSAC scoring, a seeded sampler, then refinement on
the inliers) finds H and the inlier mask: each match is drawn from its
point in the first view (left) to its point in the second (right), green
if it is an inlier of H (within 3 pixels), red if not.
"""
import sys

import numpy as np

import draw
import p2geom

W, H_IMG, GAP = 420, 320, 16
H_TRUE = np.array([[0.85, 0.12, 40], [-0.08, 0.95, 20], [3e-4, 2e-4, 1]])
THRESHOLD = 3.0


def matches(seed=3):
    """(src, dst, outlier mask): noise of 0.7 pixel on the inliers, the
    outliers anywhere in the second view."""
    rng = np.random.default_rng(seed)
    src = rng.uniform([20, 20], [W - 20, H_IMG - 20], (60, 2))
    dst = p2geom.map_points(H_TRUE, src) + rng.normal(0, 0.7, (60, 2))
    wrong = np.zeros(60, bool)
    wrong[rng.choice(60, 20, replace=False)] = True
    dst[wrong] = rng.uniform([20, 20], [W - 20, H_IMG - 20], (20, 2))
    return src, dst, wrong


def make():
    src, dst, wrong = matches()
    H, info = p2geom.homography_robust(src, dst, THRESHOLD, seed=7)
    inlier = np.asarray(info.mask, bool)

    views = [draw.canvas(W, H_IMG, (245, 245, 245)) for _ in range(2)]
    for v in views:
        draw.polyline(v, [[0, 0], [W - 1, 0], [W - 1, H_IMG - 1], [0, H_IMG - 1]], draw.GREY,
                      closed=True)
    img = draw.side_by_side(*views, gap=GAP)
    shift = np.array([W + GAP, 0])
    # outliers first, so that the inliers are drawn over them
    for i in np.argsort(inlier, kind="stable"):
        color = draw.GREEN if inlier[i] else draw.RED
        draw.polyline(img, [src[i], dst[i] + shift], color)
        draw.dot(img, *src[i], 3, color)
        draw.dot(img, *(dst[i] + shift), 3, color)
    facts = {"H": H.tolist(), "n": len(src), "n_inliers": int(info.inliers),
             "inliers": inlier.tolist(), "wrong": wrong.tolist(), "rms": float(info.rms),
             "src": src.tolist(), "dst": dst.tolist(), "shift": shift.tolist(),
             "threshold": THRESHOLD}
    return img, facts


def main(outdir):
    draw.save(outdir, "robust_matches", make)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
