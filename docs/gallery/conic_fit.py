"""An ellipse fitted to a noisy arc

Forty points on 140 degrees of an ellipse, with Gaussian noise of 2
pixels (black): a short arc, where the fits part.  The direct ellipse fit (`ellipse_fit`, blue) is one
eigenproblem and always an ellipse; the geometric fit
(`ellipse_fit_geometric`, green) minimises the orthogonal distances of
the points to it, the maximum-likelihood fit for this noise; on a short
arc the direct fit shrinks the ellipse.  The true ellipse is grey.
"""
import sys

import numpy as np

import draw
import p2geom

TRUE = (320.0, 230.0, 210.0, 120.0, 0.45)  # x0, y0, a, b, theta
SIGMA, N = 2.0, 40


def arc_points(seed=5):
    rng = np.random.default_rng(seed)
    x0, y0, a, b, th = TRUE
    t = np.sort(rng.uniform(np.radians(-10), np.radians(130), N))
    c, s = np.cos(th), np.sin(th)
    xy = np.stack([x0 + a * np.cos(t) * c - b * np.sin(t) * s,
                   y0 + a * np.cos(t) * s + b * np.sin(t) * c], axis=1)
    return xy + rng.normal(0, SIGMA, xy.shape)


def make():
    xy = arc_points()
    direct = p2geom.ellipse_fit(xy)
    geometric, rms = p2geom.ellipse_fit_geometric(xy)

    img = draw.canvas(640, 480)
    draw.ellipse(img, *TRUE, draw.GREY, width=3)
    draw.ellipse(img, *direct, draw.BLUE, width=2)
    draw.ellipse(img, *geometric, draw.GREEN, width=2)
    for x, y in xy:
        draw.dot(img, x, y, 3, draw.BLACK)
    facts = {"true": list(TRUE), "direct": direct.tolist(), "geometric": geometric.tolist(),
             "rms": float(rms), "sigma": SIGMA, "n": N, "points": xy.tolist()}
    return img, facts


def main(outdir):
    draw.save(outdir, "conic_fit", make)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
