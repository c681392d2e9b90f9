"""Every result type pickles, copies and deep-copies; the long C calls
release the GIL (shown without timing: bench/bench_python.py prints the
speed of 2 threads against 1)."""
import copy
import pickle
import threading

import numpy as np
import pytest

import p2geom as p2
from p2geom._p2geom import ffi, lib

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


# a long C call: 2e5 4-point solves (p2_homography_4pt_batch)
K = 200_000
_rng = np.random.default_rng(11)
QS, QD = _rng.uniform(-1, 1, (K, 4, 2)), _rng.uniform(-1, 1, (K, 4, 2))


def _solve():
    try:
        p2.homography(QS, QD, method="4pt")
    except p2.Degenerate:  # random quadruples may be; the work is done all the same
        pass


def test_a_call_through_cffi_releases_the_gil():
    # thread A enters C (p2py_gate, called through cffi like every long
    # call of the binding) and waits there for thread B; B sees A inside C,
    # runs Python (counted) and opens the gate.  With the GIL held by A, B
    # could not run a bytecode until A returned: A would give 0 at its
    # 60 s guard instead of 1.  Nothing here depends on the speed of the
    # machine.
    entered, gate = ffi.new("int *"), ffi.new("int *")
    result = []
    a = threading.Thread(target=lambda: result.append(lib.p2py_gate(entered, gate, 60.0)))
    a.start()
    while not entered[0] and a.is_alive():
        pass
    steps = 0
    for _ in range(1000):  # Python progress while A is inside C
        steps += 1
    gate[0] = 1
    a.join()
    assert steps == 1000 and result == [1]


def test_long_calls_cross_into_c_through_cffi(monkeypatch):
    # the work of a long call is one call of a cffi function, which
    # releases the GIL as the gate above shows (every call of the binding
    # crosses into C through cffi)
    from p2geom import _estimate, _geometry
    seen = []
    for mod, name in ((_geometry, "_map_points"), (_estimate, "_4pt_stack")):
        f = getattr(mod, name)
        monkeypatch.setattr(mod, name, lambda *a, f=f, name=name: (seen.append(name), f(*a))[1])
    p2.map_points(H, _rng.uniform(-1, 1, (100_000, 2)))
    _solve()
    assert seen == ["_map_points", "_4pt_stack"]
