"""p2geom from Python against OpenCV's Python binding, in the same process.

    PYTHONPATH=build/bindings/python:bindings/python python3 bench/bench_python.py [--forms]

(--forms: only the table of input forms and the import time, which need
no cv2.)  Needs opencv-python-headless (pip install opencv-python-headless); it is
for this bench only, not for the tests or CI.  Prints the time per call,
with the goal of issue 14 beside it, of

  - join (no cv2 peer: numpy.cross beside it) and map_point (one point;
    cv2.perspectiveTransform of a (1, 1, 2) array): goal under 2 us;
  - map_points at n = 4, 10^3 and 10^6 against cv2.perspectiveTransform;
  - homography at 4 points (method "4pt") against cv2.getPerspectiveTransform
    (float32, which is all it takes), and the DLT and method "ml" at n = 10
    against cv2.findHomography(..., 0) (its DLT with its refinement): goal
    at most 1.2 times cv2's time for every small batch;
  - the other scalar calls (meet, map_line, map_conic, mat3_mul,
    mat3_inverse, mat3_det, mat3_transpose, point_normalize, incident):
    goal under 2 us each, numpy's own call beside them where it has one;
  - a stack of 10^4 4-point solves, one call of homography(..., "4pt") on a
    (10^4, 4, 2) stack, against a loop of cv2.getPerspectiveTransform and,
    where kornia is installed (optional), kornia's batched
    get_perspective_transform on the CPU;
  - homography at n = 1000 (DLT, ml) against cv2.findHomography(..., 0),
    with the RMS error to the truth;
  - homography_robust at n = 1000 with 50 % outliers against
    cv2.findHomography with RANSAC, USAC_MAGSAC and USAC_ACCURATE, the same
    threshold (3 px), confidence (0.999) and cap (10000): median time over
    seeds, RMS to the truth over the true inliers, inlier precision and
    recall;
  - the per-call cost of every input form — float64, float32, int, lists,
    a stack of one (1, 3), a 0-d array and a numpy scalar as tol,
    non-contiguous views — for join, map_point, incident, mat3_inverse and
    the conic_* calls of fixed-size arguments: goal under 2 us each;
  - the time to import p2geom (in a fresh interpreter, numpy already
    imported there: the binding's own cost);
  - threads: the wall time of 2 threads each making one long call (2e5
    4-point solves; map_points of 10^6 points) against the same two calls
    one after the other in one thread, and the ratio (below 1: the C calls
    release the GIL and the threads overlap; about 0.5 on 2 idle cores).

The per-call figures are the best of several rounds of the calling
thread's CPU time (time.thread_time), so that a shared machine does not
charge one peer for the other's waits; the ratios are p2geom / peer, both
measured in this run.
"""
import subprocess
import sys
import time
import timeit

import numpy as np

import p2geom

FORMS_ONLY = "--forms" in sys.argv[1:]
try:
    import cv2
except ImportError:
    if not FORMS_ONLY:
        sys.exit("bench_python.py needs cv2: pip install opencv-python-headless")
else:
    cv2.setNumThreads(1)


def best(f, number=None, repeat=7):
    """The best of repeat rounds of number calls, in CPU seconds per call;
    number=None: as many calls as take about 0.05 s."""
    if number is None:
        once = timeit.timeit(f, number=10, timer=time.thread_time) / 10
        number = max(10, int(0.05 / max(once, 1e-9)))
    return min(timeit.repeat(f, number=number, repeat=repeat, timer=time.thread_time)) / number


def apply(h, x):
    y = np.c_[x, np.ones(len(x))] @ np.asarray(h).T
    return y[:, :2] / y[:, 2:]


def row(label, t_p2, peer, t_peer, goal):
    """One line: p2geom's time, the peer's, the ratio, the goal and whether
    it is met."""
    ratio = t_p2 / t_peer
    if goal.startswith("<="):
        met = ratio <= float(goal[2:].rstrip("x"))
    else:
        met = 1e6 * t_p2 < float(goal[1:].split()[0])
    print(f"{label:34s} {1e6 * t_p2:10.3f} us   {peer:34s} {1e6 * t_peer:10.3f} us   "
          f"ratio {ratio:5.2f}   goal {goal:9s} {'met' if met else 'NOT met'}")


def per_call(rng):
    h = np.array([[1.05, 0.04, 12.0], [-0.03, 0.97, -8.0], [1.5e-4, -1e-4, 1.0]])
    x, y = np.array([1.0, 2.0, 1.0]), np.array([3.0, 1.0, 1.0])
    row("p2geom.join", best(lambda: p2geom.join(x, y), 100000), "numpy.cross",
        best(lambda: np.cross(x, y)), "< 2 us")
    p1 = np.array([100.0, 200.0])
    p1cv = p1.reshape(1, 1, 2)
    row("p2geom.map_point (x, y)", best(lambda: p2geom.map_point(h, p1), 100000),
        "cv2.perspectiveTransform 1 point", best(lambda: cv2.perspectiveTransform(p1cv, h), 100000),
        "< 2 us")
    xh = np.array([100.0, 200.0, 1.0])
    row("p2geom.map_point (x, y, w)", best(lambda: p2geom.map_point(h, xh), 100000),
        "cv2.perspectiveTransform 1 point", best(lambda: cv2.perspectiveTransform(p1cv, h), 100000),
        "< 2 us")
    scalar_calls(h, x, y)
    for n, number in ((4, 100000), (1000, 3000), (1000000, 5)):
        xy = rng.uniform(0, 640, (n, 2))
        xcv = xy.reshape(1, n, 2)
        assert np.allclose(p2geom.map_points(h, xy), cv2.perspectiveTransform(xcv, h)[0])
        row(f"p2geom.map_points n = {n}", best(lambda: p2geom.map_points(h, xy), number),
            "cv2.perspectiveTransform", best(lambda: cv2.perspectiveTransform(xcv, h), number),
            "<= 1.2x")
    src = np.array([[0.0, 0], [640, 0], [640, 480], [0, 480]])
    dst = src + rng.uniform(-40, 40, (4, 2))
    s32, d32 = src.astype(np.float32), dst.astype(np.float32)
    h4, _ = p2geom.homography(src, dst, method="4pt")
    assert np.allclose(h4 / h4[2, 2], cv2.getPerspectiveTransform(s32, d32), rtol=1e-4, atol=1e-4)
    row("p2geom.homography 4pt", best(lambda: p2geom.homography(src, dst, method="4pt"), 100000),
        "cv2.getPerspectiveTransform", best(lambda: cv2.getPerspectiveTransform(s32, d32), 100000),
        "<= 1.2x")
    m = 10
    x10 = rng.uniform(0, [640, 480], (m, 2))
    xp10 = apply(h, x10) + rng.standard_normal((m, 2))
    t_cv = best(lambda: cv2.findHomography(x10, xp10, 0), 2000)
    for method, kw in (("dlt", {}), ("ml", {"noise": "second"})):
        row(f"p2geom.homography {method} n = {m}",
            best(lambda: p2geom.homography(x10, xp10, method=method, **kw), 2000),
            "cv2.findHomography(..., 0)", t_cv, "<= 1.2x")
    k = 10000
    S = rng.uniform(0, 640, (k, 4, 2))
    D = S + rng.uniform(-40, 40, (k, 4, 2))
    S32, D32 = S.astype(np.float32), D.astype(np.float32)
    t_stack = best(lambda: p2geom.homography(S, D, method="4pt"), 5)
    t_loop = best(lambda: [cv2.getPerspectiveTransform(a, b) for a, b in zip(S32, D32)], 3)
    row(f"p2geom.homography 4pt, stack {k}", t_stack, f"cv2.getPerspectiveTransform x {k}",
        t_loop, "<= 1.2x")
    try:
        import torch
        from kornia.geometry.transform import get_perspective_transform
    except ImportError:
        print(f"{'kornia':34s} not installed (optional): no batched peer for the stack")
    else:
        torch.set_num_threads(1)
        St, Dt = torch.from_numpy(S), torch.from_numpy(D)
        row(f"p2geom.homography 4pt, stack {k}", t_stack, "kornia get_perspective_transform",
            best(lambda: get_perspective_transform(St, Dt), 5), "<= 1.2x")


def scalar_calls(h, x, y):
    """The other calls of fixed-size arguments, next to numpy's."""
    c = h @ np.diag([1.0, 2.0, -3.0]) @ h.T
    calls = [
        ("meet", lambda: p2geom.meet(x, y), "numpy.cross", lambda: np.cross(x, y)),
        ("map_line", lambda: p2geom.map_line(h, x), "numpy.linalg.solve(H.T, l)",
         lambda: np.linalg.solve(h.T, x)),
        ("map_conic", lambda: p2geom.map_conic(h, c), "numpy.linalg.inv + 2 matmul",
         lambda: (lambda g: g.T @ c @ g)(np.linalg.inv(h))),
        ("mat3_mul", lambda: p2geom.mat3_mul(h, h), "numpy.matmul", lambda: np.matmul(h, h)),
        ("mat3_inverse", lambda: p2geom.mat3_inverse(h), "numpy.linalg.inv",
         lambda: np.linalg.inv(h)),
        ("mat3_det", lambda: p2geom.mat3_det(h), "numpy.linalg.det", lambda: np.linalg.det(h)),
        ("mat3_transpose", lambda: p2geom.mat3_transpose(h), "numpy.ascontiguousarray(H.T)",
         lambda: np.ascontiguousarray(h.T)),
        ("point_normalize", lambda: p2geom.point_normalize(x), "x / x[2]", lambda: x / x[2]),
        ("incident", lambda: p2geom.incident(x, y), "abs(x @ l) <= ...",
         lambda: abs(x @ y) <= 1e-12 * np.linalg.norm(x) * np.linalg.norm(y)),
    ]
    for name, f, peer, g in calls:
        row(f"p2geom.{name}", best(f, 100000), peer, best(g), "< 2 us")


def forms():
    """The cost of one call for every input form of the arguments, in us
    (best of 7 rounds of the thread's CPU time), against the goal of 2 us."""
    h = np.array([[1.05, 0.04, 12.0], [-0.03, 0.97, -8.0], [1.5e-4, -1e-4, 1.0]])
    c = np.diag([1.0, 2.0, -3.0])
    x, y = np.array([1.0, 2.0, 1.0]), np.array([3.0, 1.0, 1.0])
    as_forms = {  # the form of an array argument
        "float64": lambda a: a,
        "float32": lambda a: a.astype(np.float32),
        "int": lambda a: np.round(a).astype(np.int64),
        "list": lambda a: a.tolist(),
        "(1, ...)": lambda a: a[None],
        "non-contig": lambda a: np.repeat(a.ravel(), 2)[::2].reshape(a.shape)
        if a.ndim == 1 else np.asfortranarray(a),
    }
    calls = {
        "join": (p2geom.join, (x, y)),
        "map_point": (p2geom.map_point, (h, x)),
        "incident": (p2geom.incident, (x, y)),
        "mat3_inverse": (p2geom.mat3_inverse, (h,)),
        "conic_eval": (p2geom.conic_eval, (c, x)),
        "conic_polar": (p2geom.conic_polar, (c, x)),
        "conic_contains": (p2geom.conic_contains, (c, x)),
        "conic_classify": (p2geom.conic_classify, (c,)),
    }
    names = list(as_forms) + ["tol 0-d", "tol np.f64"]
    print(f"{'per call, us':16s}" + "".join(f"{n:>11s}" for n in names) + "   goal < 2 us")
    worst = 0.0
    for label, (f, args) in calls.items():
        ts = []
        for g in as_forms.values():
            given = [g(a) for a in args]
            ts.append(best(lambda: f(*given), 20000))
        tol_kw = "tol" in f.__code__.co_varnames[:f.__code__.co_argcount]
        for t in (np.array(1e-12), np.float64(1e-12)):
            ts.append(best(lambda: f(*args, tol=t), 20000) if tol_kw else float("nan"))
        worst = max([worst] + [t for t in ts if t == t])
        print(f"{label:16s}" + "".join(f"{1e6 * t:11.2f}" for t in ts))
    print(f"{'worst':16s}{1e6 * worst:11.2f}   goal {'met' if worst < 2e-6 else 'NOT met'}")


def import_time(rounds=5):
    """The wall time of `import p2geom` in a fresh interpreter whose numpy
    is already imported: the best of rounds runs."""
    code = ("import time, numpy; t = time.perf_counter(); import p2geom; "
            "print(time.perf_counter() - t)")
    t = min(float(subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                                 text=True).stdout) for _ in range(rounds))
    print(f"import p2geom (numpy already imported) {1e3 * t:8.1f} ms")


def threads():
    """2 threads each making one long call against the same two calls in one
    thread: the wall times and their ratio (the machine's other load is in
    the figure; it is printed, never asserted)."""
    import threading
    rng = np.random.default_rng(11)
    qs, qd = rng.uniform(0, 640, (200000, 4, 2)), rng.uniform(0, 640, (200000, 4, 2))
    qd = qs + rng.uniform(-40, 40, qs.shape)
    xy = rng.uniform(0, 640, (1000000, 2))
    h = np.array([[1.05, 0.04, 12.0], [-0.03, 0.97, -8.0], [1.5e-4, -1e-4, 1.0]])
    for label, work in (("homography 4pt, stack 2e5", lambda: p2geom.homography(qs, qd, method="4pt")),
                        ("map_points 10^6", lambda: p2geom.map_points(h, xy))):
        def wall(nthreads):
            ts = [threading.Thread(target=work) for _ in range(nthreads)]
            t0 = time.perf_counter()
            for t in ts:
                t.start()
            for t in ts:
                t.join()
            return time.perf_counter() - t0
        serial = min(2 * wall(1) for _ in range(5))
        parallel = min(wall(2) for _ in range(5))
        print(f"threads: {label:28s} 2 calls in 1 thread {1e3 * serial:8.1f} ms   "
              f"in 2 threads {1e3 * parallel:8.1f} ms   ratio {parallel / serial:5.2f}")


def main():
    forms()
    import_time()
    if FORMS_ONLY:
        return
    rng = np.random.default_rng(20261212)
    per_call(rng)
    threads()
    m = 1000
    h = np.array([[1.05, 0.04, 12.0], [-0.03, 0.97, -8.0], [1.5e-4, -1e-4, 1.0]])
    x = rng.uniform(0, [640, 480], (m, 2))
    xp = apply(h, x) + rng.standard_normal((m, 2))
    reps = 300
    t_cv = best(lambda: cv2.findHomography(x, xp, 0), reps)
    e_cv = np.sqrt(np.mean(np.sum((apply(cv2.findHomography(x, xp, 0)[0], x) - apply(h, x)) ** 2, 1)))
    print(f"n = {m}   cv2.findHomography(..., 0) {1e6 * t_cv:8.1f} us/call   error to truth {e_cv:.5f} px")
    for method, kw in (("dlt", {}), ("ml", {"noise": "second"})):
        t = best(lambda: p2geom.homography(x, xp, method=method, **kw), reps)
        he, _ = p2geom.homography(x, xp, method=method, **kw)
        e = np.sqrt(np.mean(np.sum((apply(he, x) - apply(h, x)) ** 2, 1)))
        print(f"n = {m}   p2geom.homography(method='{method}') {1e6 * t:8.1f} us/call   "
              f"error to truth {e:.5f} px   ratio {t / t_cv:.2f}")
    robust(rng)


def robust(rng, n=1000, outliers=0.5, seeds=20):
    """Robust estimation at n = 1000, 50 % outliers, sigma = 1 px."""
    methods = [("p2geom.homography_robust", None)] + [
        (f"cv2 {name}", getattr(cv2, name)) for name in ("RANSAC", "USAC_MAGSAC", "USAC_ACCURATE")
        if hasattr(cv2, name)]
    rows = {name: ([], [], [], []) for name, _ in methods}
    for seed in range(seeds):
        r = np.random.default_rng(seed)
        h = np.eye(3) + np.diag([0.05, -0.04, 0.0])
        h[:2, 2] = r.uniform(-50, 50, 2)
        h[2, :2] = r.uniform(-2e-4, 2e-4, 2)
        x = r.uniform(0, 1000, (n, 2))
        truth = r.uniform(0, 1, n) >= outliers
        xp = apply(h, x) + r.standard_normal((n, 2))
        xp[~truth] = r.uniform(0, 1000, ((~truth).sum(), 2))
        for name, code in methods:
            if code is None:
                f = lambda: p2geom.homography_robust(x, xp, 3.0, seed=seed)  # noqa: E731
            else:
                f = lambda: cv2.findHomography(x, xp, code, 3.0, maxIters=10000,  # noqa: E731
                                               confidence=0.999)
            t = best(f, 1, repeat=3)
            he, info = f()
            mask = info.mask if code is None else info.ravel().astype(bool)
            err = np.sqrt(np.mean(np.sum((apply(he, x[truth]) - apply(h, x[truth])) ** 2, 1)))
            tp = (mask & truth).sum()
            for lst, v in zip(rows[name], (t, err, tp / max(mask.sum(), 1), tp / truth.sum())):
                lst.append(v)
    t_ref = np.median(rows["cv2 RANSAC"][0]) if "cv2 RANSAC" in rows else 1.0
    bound = np.sqrt(8.0 / (n * (1 - outliers)))
    print(f"n = {n}, {100 * outliers:.0f} % outliers, sigma 1 px, {seeds} seeds "
          f"(ML bound sigma sqrt(8 / n_in) = {bound:.4f} px)")
    for name, (t, e, p, rc) in rows.items():
        print(f"  {name:28s} median {1e3 * np.median(t):7.2f} ms  x RANSAC {np.median(t) / t_ref:5.2f}"
              f"  RMS {np.median(e):.4f} px  precision {np.mean(p):.4f}  recall {np.mean(rc):.4f}")


if __name__ == "__main__":
    main()
