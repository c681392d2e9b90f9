"""Synthetic photos for the vanishing-point and rectification benches: a
facade, a brick wall and a checkerboard, drawn frontally and photographed
through a pinhole camera of square pixels centred on the photo (tilt 20 to
55 degrees, f 0.8 to 1.5 times the width), as the C tests do
(tests/test_rectify_auto.c, tests/vanishing_testutil.h).

    views(w, h, per_tilt, seed) -> [(name, image u8, H photo<-texture, K, (tw, th))]
"""
import math

import numpy as np

TEXTURES = {"facade": (600, 800), "brick": (720, 480), "checker": (480, 480)}
TILTS = (20, 32, 44, 55)


def camera_view(f, tilt, phi, roll, w, h, tw, th, fill=0.55):
    m = np.array([math.sin(tilt) * math.cos(phi), math.sin(tilt) * math.sin(phi), math.cos(tilt)])
    e1 = np.array([1.0, 0, 0]) - m[0] * m
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(m, e1)
    c, s = math.cos(roll), math.sin(roll)
    a, b = c * e1 + s * e2, -s * e1 + c * e2
    d = f * tw / (fill * w)
    t = np.array([0, 0, d]) - 0.5 * tw * a - 0.5 * th * b
    k = np.array([[f, 0, 0.5 * (w - 1)], [0, f, 0.5 * (h - 1)], [0, 0, 1]])
    return k @ np.column_stack([a, b, t]), k


def texture(kind, x, y):
    """The texture's grey (0..1) at (x, y), 0.45 outside."""
    tw, th = TEXTURES[kind]
    if kind == "facade":
        v = np.full(x.shape, 0.6)
        for fl in range(6):
            y0 = 40 + fl * 125
            for k in range(4):
                x0 = 45 + k * 140
                v[(x >= x0) & (x < x0 + 80) & (y >= y0) & (y < y0 + 100)] = 0.2
            v[(y >= y0 + 114) & (y < y0 + 122)] = 0.85
    elif kind == "brick":
        xo = np.where(np.floor(y / 40) % 2 == 1, x + 45, x)
        v = np.where(((y % 40) < 4) | ((xo % 90) < 4), 0.35, 0.7)
    else:
        v = np.where(((np.floor(x / 60) + np.floor(y / 60)) % 2) == 0, 0.15, 0.85)
    return np.where((x < 0) | (x >= tw) | (y < 0) | (y >= th), 0.45, v)


def render(hp, kind, w, h, rng, ss=3, noise=0.01):
    hi = np.linalg.inv(hp)
    ys, xs = np.mgrid[0:h, 0:w].astype(float)
    acc = np.zeros((h, w))
    for a in range(ss):
        for b in range(ss):
            x, y = xs - 0.5 + (a + 0.5) / ss, ys - 0.5 + (b + 0.5) / ss
            q = hi[:, 0, None, None] * x + hi[:, 1, None, None] * y + hi[:, 2, None, None]
            acc += texture(kind, q[0] / q[2], q[1] / q[2])
    img = acc / (ss * ss) + noise * rng.standard_normal((h, w))
    return np.clip(np.rint(img * 255), 0, 255).astype(np.uint8)


def views(w=1280, h=960, per_tilt=2, seed=1):
    rng = np.random.default_rng(seed)
    out = []
    for tilt in TILTS:
        for kind, (tw, th) in TEXTURES.items():
            for _ in range(per_tilt):
                f = rng.uniform(0.8, 1.5) * w
                hp, k = camera_view(f, math.radians(tilt), rng.uniform(-math.pi, math.pi),
                                    math.radians(rng.uniform(-8, 8)), w, h, tw, th)
                out.append((f"{kind}@{tilt}", render(hp, kind, w, h, rng), hp, k, (tw, th)))
    return out
