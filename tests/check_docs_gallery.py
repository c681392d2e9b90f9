"""The gallery's pictures (docs/gallery/*.py) show what their captions say.

Each script is run twice (the pictures are reproducible: seeded data, no
anti-aliasing), its PNG written, read back with the decoder of
check_docs_images.py, and its pixels checked against the geometry:

- rectification: the rectified board is the board scaled per axis (HZ
  example 2.12: H maps the board's corners to a rectangle, so H H_photo is
  diagonal), each square's centre has the square's colour, the red disc is
  in the top-left square;
- robust_matches: the inlier mask is the truth (an outlier that landed
  within the threshold of its true image counts as an inlier), each match
  is drawn in its colour;
- conic_fit: the geometric fit's RMS distance is that of the noise (the
  residuals of n points and 5 parameters: sigma sqrt((n - 5)/n), to 3
  standard errors), it is no farther from the points than the direct fit,
  and the points and the fit are where the picture draws them;
- horizon: every pixel of the oriented warp whose preimage has w <= 0 is the
  sky, the pixels in front are the board's, and the naive warp beside it
  does draw the mirrored ground there (so the rule is visible).
"""
import argparse
import importlib
import pathlib
import sys
import tempfile

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from check_docs_images import png_pixels  # noqa: E402

problems = []


def expect(ok, what):
    if not ok:
        problems.append(what)
    return ok


def picture(mod, tmp):
    img, facts = mod.make()
    again, facts2 = mod.make()
    expect(np.array_equal(img, again) and facts == facts2, f"{mod.__name__}: not reproducible")
    mod.main(tmp)
    w, h, c, data = png_pixels(pathlib.Path(tmp) / f"{mod.__name__}.png")
    png = np.frombuffer(data, np.uint8).reshape(h, w, c)
    expect(np.array_equal(png, img), f"{mod.__name__}: the PNG is not the picture made")
    return png, facts


def check_rectification(mod, tmp):
    png, f = picture(mod, tmp)
    M = np.array(f["H"]) @ np.array(f["H_photo"])
    M /= M[2, 2]
    off = max(abs(M[0, 1]), abs(M[1, 0])) / abs(M[0, 0]) + max(abs(M[2, 0]), abs(M[2, 1])) * 1e3
    expect(off < 1e-9, f"rectification: H H_photo is not a scaling per axis: {M.tolist()}")
    bw, bh, sq = f["board"]
    x0 = f["left_width"] + f["gap"]
    wrong = []
    for i in range(bh // sq):
        for j in range(bw // sq):
            p = M @ [(j + 0.5) * sq, (i + 0.5) * sq, 1]
            u, v = int(round(p[0] / p[2])), int(round(p[1] / p[2]))
            px = png[v, x0 + u].astype(int)
            if (i, j) == (0, 0):
                ok = px[0] > 180 and px[1] < 80  # the red disc
            else:
                ok = (px.mean() < 110) if (i + j) % 2 else (px.mean() > 200)
            if not ok:
                wrong.append((i, j, px.tolist()))
    expect(not wrong, f"rectification: squares of the wrong colour: {wrong[:4]}")
    print(f"rectification: {bw // sq * (bh // sq)} squares checked, H H_photo diagonal to {off:.1e}")


def check_robust(mod, tmp):
    png, f = picture(mod, tmp)
    src, dst = np.array(f["src"]), np.array(f["dst"])
    inl, wrong = np.array(f["inliers"]), np.array(f["wrong"])
    err = np.linalg.norm(mod.p2geom.map_points(mod.H_TRUE, src) - dst, axis=1)
    truth = ~wrong | (err < f["threshold"])
    expect(np.array_equal(inl, truth), f"robust_matches: the mask differs from the truth at "
           f"{np.flatnonzero(inl != truth).tolist()}")
    expect(f["n_inliers"] == inl.sum(), "robust_matches: n_inliers is not the mask's count")
    green = red = 0
    for k in range(len(src)):
        x, y = np.rint(src[k]).astype(int)
        px = tuple(png[y, x])
        green += inl[k] and px == mod.draw.GREEN
        red += (not inl[k]) and px == mod.draw.RED
    expect(green == inl.sum(), f"robust_matches: {inl.sum() - green} inliers not drawn green")
    expect(red >= 0.8 * (~inl).sum(), f"robust_matches: only {red} of {(~inl).sum()} outliers red")
    print(f"robust_matches: {inl.sum()} inliers, {(~inl).sum()} outliers, as the truth")


def distances(xy, e, m=7200):
    x0, y0, a, b, th = e
    t = np.linspace(0, 2 * np.pi, m, endpoint=False)
    c, s = np.cos(th), np.sin(th)
    curve = np.stack([x0 + a * np.cos(t) * c - b * np.sin(t) * s,
                      y0 + a * np.cos(t) * s + b * np.sin(t) * c], axis=1)
    return np.sqrt(((xy[:, None, :] - curve[None]) ** 2).sum(-1).min(1)), curve


def check_conic(mod, tmp):
    png, f = picture(mod, tmp)
    xy, sigma, n = np.array(f["points"]), f["sigma"], f["n"]
    d_geo, curve = distances(xy, f["geometric"])
    d_dir, _ = distances(xy, f["direct"])
    rms_geo, rms_dir = np.sqrt((d_geo ** 2).mean()), np.sqrt((d_dir ** 2).mean())
    mean, se = sigma * np.sqrt((n - 5) / n), sigma / np.sqrt(2 * n)
    expect(abs(f["rms"] - rms_geo) < 0.02 * sigma, f"conic_fit: rms {f['rms']} is not {rms_geo}")
    expect(abs(rms_geo - mean) < 3 * se, f"conic_fit: rms {rms_geo:.3f}, noise gives {mean:.3f} ± {3 * se:.3f}")
    expect(rms_geo <= rms_dir * (1 + 1e-9), f"conic_fit: geometric {rms_geo} farther than direct {rms_dir}")
    dots = sum(tuple(png[y, x]) == mod.draw.BLACK for x, y in np.rint(xy).astype(int))
    expect(dots == n, f"conic_fit: {n - dots} points not drawn")
    on = [tuple(png[y, x]) in (mod.draw.GREEN, mod.draw.BLACK)
          for x, y in np.rint(curve[::200]).astype(int)]
    expect(np.mean(on) >= 0.9, f"conic_fit: the geometric fit is drawn at {np.mean(on):.0%} of its samples")
    print(f"conic_fit: rms {rms_geo:.3f} (noise {mean:.3f} ± {3 * se:.3f}), direct {rms_dir:.3f}")


def check_horizon(mod, tmp):
    png, f = picture(mod, tmp)
    G, sky = np.array(f["G"]), np.array(f["sky"])
    w_out, h_out = f["size"]
    vv, uu = np.mgrid[0:h_out, 0:w_out]
    p = np.einsum("ij,jhw->ihw", G, np.stack([uu, vv, np.ones_like(uu)]).astype(float))
    # away from the drawn line: w beyond a pixel's worth of its gradient
    grad = np.hypot(G[2, 0], G[2, 1])
    behind, front = p[2] < -1.5 * grad, p[2] > 1.5 * grad
    naive, oriented = png[:, :w_out], png[:, w_out + f["gap"]:]
    is_sky = (oriented == sky).all(-1)
    expect(is_sky[behind].all(), f"horizon: {int((~is_sky[behind]).sum())} pixels from behind the camera drawn")
    mirrored = (~(naive == sky).all(-1))[behind].mean()
    expect(mirrored > 0.3, f"horizon: the naive warp draws only {mirrored:.0%} behind the horizon")
    board = mod.draw.checkerboard(800, 800, 40)
    with np.errstate(divide="ignore", invalid="ignore"):
        x, y = p[0] / p[2], p[1] / p[2]
    on_board = front & (x > 1) & (x < 798) & (y > 1) & (y < 798)
    same = (oriented[on_board] == board[np.rint(y[on_board]).astype(int),
                                        np.rint(x[on_board]).astype(int)]).all(-1).mean()
    expect(on_board.sum() > 0.3 * h_out * w_out and same > 0.98,
           f"horizon: the ground in front is the board's at {same:.1%} of {on_board.sum()} pixels")
    print(f"horizon: {behind.sum()} pixels behind the camera all sky; the naive warp draws "
          f"{mirrored:.0%} of them; the ground matches at {same:.2%}")


CHECKS = {"rectification": check_rectification, "robust_matches": check_robust,
          "conic_fit": check_conic, "horizon": check_horizon}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gallery", required=True, type=pathlib.Path)
    gallery = ap.parse_args().gallery
    sys.path.insert(0, str(gallery))
    scripts = sorted(p.stem for p in gallery.glob("*.py") if p.stem != "draw")
    for name in scripts:
        expect(name in CHECKS, f"{name}: a gallery picture without a check here")
    with tempfile.TemporaryDirectory() as tmp:
        for name, check in CHECKS.items():
            if expect(name in scripts, f"{name}.py missing from {gallery}"):
                check(importlib.import_module(name), tmp)
    for p in problems:
        print(p)
    print(f"gallery: {len(CHECKS) - len({p.split(':')[0] for p in problems})} passed, "
          f"{len({p.split(':')[0] for p in problems})} failed")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
