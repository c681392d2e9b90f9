"""What the gallery draws with: an RGB canvas of numpy, anti-aliasing
nothing (every picture is exact and reproducible), and a PNG writer of
zlib alone (8-bit RGB, unfiltered rows, as `p2geom` writes them); save
writes a script's picture and its facts."""
import json
import struct
import zlib

import numpy as np

WHITE, BLACK = (255, 255, 255), (0, 0, 0)
GREEN, RED, BLUE, GREY = (0, 160, 60), (220, 30, 30), (40, 90, 220), (150, 150, 150)


def canvas(w, h, color=WHITE):
    img = np.empty((h, w, 3), np.uint8)
    img[...] = color
    return img


def dot(img, x, y, r, color):
    """A filled disc of radius r at (x, y), pixel centres at integers."""
    h, w = img.shape[:2]
    x0, x1 = max(int(np.floor(x - r)), 0), min(int(np.ceil(x + r)) + 1, w)
    y0, y1 = max(int(np.floor(y - r)), 0), min(int(np.ceil(y + r)) + 1, h)
    if x0 >= x1 or y0 >= y1:
        return
    yy, xx = np.mgrid[y0:y1, x0:x1]
    img[y0:y1, x0:x1][(xx - x) ** 2 + (yy - y) ** 2 <= r * r] = color


def polyline(img, xy, color, width=1, closed=False):
    """Segments through the (n, 2) points, sampled at a third of a pixel."""
    xy = np.asarray(xy, float)
    if closed:
        xy = np.vstack([xy, xy[:1]])
    h, w = img.shape[:2]
    for (xa, ya), (xb, yb) in zip(xy[:-1], xy[1:]):
        n = int(np.ceil(3 * max(abs(xb - xa), abs(yb - ya)))) + 1
        t = np.linspace(0, 1, n)
        px, py = xa + t * (xb - xa), ya + t * (yb - ya)
        for dx in range(-(width // 2), width - width // 2):
            for dy in range(-(width // 2), width - width // 2):
                ix, iy = np.rint(px).astype(int) + dx, np.rint(py).astype(int) + dy
                keep = (ix >= 0) & (ix < w) & (iy >= 0) & (iy < h)
                img[iy[keep], ix[keep]] = color


def ellipse(img, x0, y0, a, b, theta, color, width=1):
    t = np.linspace(0, 2 * np.pi, 720)
    c, s = np.cos(theta), np.sin(theta)
    xy = np.stack([x0 + a * np.cos(t) * c - b * np.sin(t) * s,
                   y0 + a * np.cos(t) * s + b * np.sin(t) * c], axis=1)
    polyline(img, xy, color, width)


def checkerboard(w, h, square, colors=((235, 235, 235), (60, 60, 60))):
    """A w x h board of squares of `square` pixels, a blue frame around it,
    and a red disc in its top-left square: asymmetric, so a mirrored or
    rotated copy shows."""
    yy, xx = np.mgrid[0:h, 0:w]
    odd = ((xx // square) + (yy // square)) % 2 == 1
    img = np.empty((h, w, 3), np.uint8)
    img[~odd], img[odd] = colors
    img[:4], img[-4:], img[:, :4], img[:, -4:] = BLUE, BLUE, BLUE, BLUE
    dot(img, square / 2, square / 2, square / 3, RED)
    return img


def side_by_side(*imgs, gap=8, color=WHITE):
    h = max(i.shape[0] for i in imgs)
    out = canvas(sum(i.shape[1] for i in imgs) + gap * (len(imgs) - 1), h, color)
    x = 0
    for i in imgs:
        out[:i.shape[0], x:x + i.shape[1]] = i
        x += i.shape[1] + gap
    return out


def write_png(path, img):
    """img: (h, w, 3) uint8, written as an 8-bit RGB PNG."""
    img = np.ascontiguousarray(img, np.uint8)
    h, w = img.shape[:2]
    raw = b"".join(b"\0" + img[y].tobytes() for y in range(h))

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def save(outdir, name, make):
    """make()'s picture as OUTDIR/NAME.png and its facts as OUTDIR/NAME.json."""
    img, facts = make()
    write_png(f"{outdir}/{name}.png", img)
    with open(f"{outdir}/{name}.json", "w") as f:
        json.dump(facts, f, indent=1)
