#!/usr/bin/env python3
"""Ellipse fits on noisy arcs: p2geom's direct fit, its geometric fit (LM on
orthogonal distances), and, in the same run, cv2.fitEllipse,
cv2.fitEllipseDirect, cv2.fitEllipseAMS and skimage.measure.EllipseModel.

For arcs of 30, 90 and 360 degrees (n points, Gaussian noise sigma, seeded
trials), prints the RMS error of the centre (Euclidean) and of the semi-axes
(a, b sorted), in pixels, the failures, and the time per fit.  Accuracy, not
speed, is the point: the noise and the arc decide which fit wins.

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_conic.py [trials]
"""
import sys
import time
import warnings

import numpy as np

import p2geom as p2

try:
    import cv2
except ImportError:  # pragma: no cover
    cv2 = None
try:
    from skimage.measure import EllipseModel
except ImportError:  # pragma: no cover
    EllipseModel = None

TRUTH = dict(cx=640.0, cy=360.0, a=120.0, b=60.0)
N, SIGMA = 60, 1.0


def arc(rng, span_deg):
    th = rng.uniform(-np.pi, np.pi)
    t0 = rng.uniform(0, 2 * np.pi)
    t = t0 + np.radians(span_deg) * np.arange(N) / (N - (span_deg < 360))
    u, v = TRUTH["a"] * np.cos(t), TRUTH["b"] * np.sin(t)
    x = TRUTH["cx"] + np.cos(th) * u - np.sin(th) * v
    y = TRUTH["cy"] + np.sin(th) * u + np.cos(th) * v
    return np.stack([x, y], 1) + SIGMA * rng.normal(size=(N, 2))


def p2_direct(xy):
    return p2.ellipse_fit(xy)


def p2_geometric(xy):
    return p2.ellipse_fit(xy, method="geometric")[0]


def _cv(fn):
    def fit(xy):
        (cx, cy), (w, h), _ = fn(xy.astype(np.float32))
        return np.array([cx, cy, w / 2, h / 2])
    return fit


def sk(xy):
    with warnings.catch_warnings():  # the 0.26 API deprecations
        warnings.simplefilter("ignore")
        m = EllipseModel()
        ok = m.estimate(xy)
        if not ok or m.params is None:
            raise RuntimeError("skimage failed")
        xc, yc, a, b, _ = m.params
    return np.array([xc, yc, a, b])


def methods():
    out = [("p2geom direct", p2_direct), ("p2geom geometric", p2_geometric)]
    if cv2 is not None:
        out += [("cv2.fitEllipse", _cv(cv2.fitEllipse)),
                ("cv2.fitEllipseDirect", _cv(cv2.fitEllipseDirect)),
                ("cv2.fitEllipseAMS", _cv(cv2.fitEllipseAMS))]
    if EllipseModel is not None:
        out.append(("skimage EllipseModel", sk))
    return out


def main():
    trials = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    print(f"ellipse a={TRUTH['a']:g} b={TRUTH['b']:g} at ({TRUTH['cx']:g}, {TRUTH['cy']:g}), "
          f"n={N}, sigma={SIGMA:g} px, {trials} seeded trials per arc")
    print(f"{'arc':>5} {'method':<22} {'centre RMS':>11} {'a RMS':>9} {'b RMS':>9} "
          f"{'fail':>5} {'us/fit':>8}")
    for span in (30, 90, 360):
        data = [arc(np.random.default_rng(1000 * span + k), span) for k in range(trials)]
        for name, fit in methods():
            ec, ea, eb, fail, t = [], [], [], 0, 0.0
            for xy in data:
                t0 = time.perf_counter()
                try:
                    q = np.asarray(fit(xy), float)
                except Exception:
                    fail += 1
                    continue
                finally:
                    t += time.perf_counter() - t0
                if not np.all(np.isfinite(q[:4])):
                    fail += 1
                    continue
                a, b = max(q[2], q[3]), min(q[2], q[3])
                ec.append(np.hypot(q[0] - TRUTH["cx"], q[1] - TRUTH["cy"]))
                ea.append(a - TRUTH["a"])
                eb.append(b - TRUTH["b"])
            rms = (lambda e: float(np.sqrt(np.mean(np.square(e)))) if e else float("nan"))
            print(f"{span:>4}d {name:<22} {rms(ec):>11.3f} {rms(ea):>9.3f} {rms(eb):>9.3f} "
                  f"{fail:>5d} {1e6 * t / trials:>8.1f}")


if __name__ == "__main__":
    main()
