"""Every result type pickles, copies and deep-copies; the long C calls
release the GIL, so that two threads run faster than one."""
import copy
import os
import pickle
import threading
import time

import numpy as np
import pytest

import p2geom as p2

H = np.array([[2.0, 0.1, 1.0], [0.2, 3.0, -1.0], [0.01, 0.02, 1.0]])
SRC = np.random.default_rng(5).uniform(-1, 1, (20, 2))
DST = p2.map_points(H, SRC) + np.random.default_rng(6).normal(0, 1e-3, (20, 2))


def same(a, b):
    if isinstance(a, np.ndarray):
        return isinstance(b, np.ndarray) and np.array_equal(a, b, equal_nan=True)
    if isinstance(a, tuple):
        return type(a) is type(b) and len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, Exception):
        return (type(a) is type(b) and a.args == b.args and a.__dict__.keys() == b.__dict__.keys()
                and all(same(v, b.__dict__[k]) for k, v in a.__dict__.items()))
    return type(a) is type(b) and a == b


def error_of(f, *args, **kw):
    try:
        f(*args, **kw)
    except p2.Error as e:
        return e
    raise AssertionError("no error")


RESULTS = {
    "EstimateInfo": lambda: p2.homography(SRC, DST)[1],
    "EstimateInfo 4pt": lambda: p2.homography(SRC[:4], DST[:4], method="4pt")[1],
    "RefineInfo": lambda: p2.homography(SRC, DST, method="ml", noise="gold")[1],
    "(H, RefineInfo)": lambda: p2.homography_estimate(SRC, DST),
    "Classification": lambda: p2.classify(H),
    "Classification stack": lambda: p2.classify(np.stack([H, np.eye(3)])),
    "Class": lambda: p2.Class.AFFINE,
    "Orientation": lambda: p2.Orientation.PRESERVING,
    "Invariant": lambda: p2.Invariant.ANGLE | p2.Invariant.LENGTH,
    "P1Fixed": lambda: p2.p1_fixed_points(np.array([[2.0, 0.0], [0.0, 1.0]]))[0],
    "AffineParts": lambda: p2.affine_decompose(np.array([[2.0, 0.5, 3.0], [-0.4, 1.5, -1.0],
                                                         [0.0, 0.0, 1.0]])),
    "Decomposition": lambda: p2.decompose(H),
    "Decomposition stack": lambda: p2.decompose(np.stack([H, H]), order="PAS"),
    "map_points with flags": lambda: p2.map_points(H, SRC, return_ideal=True),
    "Degenerate": lambda: error_of(p2.join, [1.0, 0, 1], [2.0, 0, 2]),
    "Degenerate of a stack": lambda: error_of(p2.homography, np.zeros((3, 4, 2)),
                                              np.zeros((3, 4, 2)), method="4pt"),
    "NonFinite": lambda: error_of(p2.map_points, H, np.full((2, 2), np.nan)),
    "InvalidArgument": lambda: error_of(p2.homography, SRC[:3], DST[:3]),
    "Error": lambda: p2.Error("custom", code=-42),
}


@pytest.mark.parametrize("name", sorted(RESULTS))
def test_results_pickle_copy_deepcopy(name):
    r = RESULTS[name]()
    for proto in range(2, pickle.HIGHEST_PROTOCOL + 1):
        assert same(r, pickle.loads(pickle.dumps(r, protocol=proto)))
    assert same(r, copy.copy(r))
    d = copy.deepcopy(r)
    assert same(r, d)
    if isinstance(r, Exception):
        assert str(d) == str(r) and d.code == r.code


def test_refine_info_repr_is_abbreviated():
    _, info = p2.homography(np.random.default_rng(1).uniform(0, 100, (5000, 2)),
                            np.random.default_rng(2).uniform(0, 100, (5000, 2)), method="ml",
                            noise="gold", max_iter=2)
    text = repr(info)
    assert len(text) < 400 and "src_hat=<(5000, 2) float64>" in text
    assert text.startswith("RefineInfo(method='ml', n=5000, noise='gold'")


def _cpus():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


# a long C call: 2e5 4-point solves (p2_homography_4pt_batch)
K = 200_000
_rng = np.random.default_rng(11)
QS, QD = _rng.uniform(-1, 1, (K, 4, 2)), _rng.uniform(-1, 1, (K, 4, 2))


def _solve():
    try:
        p2.homography(QS, QD, method="4pt")
    except p2.Degenerate:  # random quadruples may be; the work is done all the same
        pass


def test_long_calls_release_the_gil():
    # while one thread is inside C the other keeps running Python: with the
    # GIL held it could not execute a bytecode until the call returned
    spins = 0
    t = threading.Thread(target=_solve)
    t.start()
    while t.is_alive():
        spins += 1
    t.join()
    assert spins > 10_000


@pytest.mark.skipif(_cpus() < 2, reason="one processor: two threads cannot overlap")
def test_two_threads_run_faster_than_one():
    def wall(threads):
        ts = [threading.Thread(target=_solve) for _ in range(threads)]
        t0 = time.perf_counter()
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        return time.perf_counter() - t0

    best = np.inf
    for _ in range(5):  # the best of a few tries: the machine may be shared
        serial = wall(1) + wall(1)  # the work of two threads, one after the other
        parallel = wall(2)
        best = min(best, parallel / serial)
        if best < 0.85:
            break
    assert best < 0.85, f"2 threads took {best:.2f} of the time of 1 thread doing the same work"
