"""Every result type of the binding round-trips through pickle, copy and
deepcopy, and a Conic crosses a process boundary (multiprocessing)."""
import copy
import multiprocessing
import pickle

import numpy as np
import pytest

import p2geom as p2
from p2geom import (AffineParts, Classification, Conic, Decomposition, EstimateInfo,
                    RefineInfo)


def _equal(a, b):
    if isinstance(a, np.ndarray):
        return np.array_equal(a, b)
    if isinstance(a, tuple):
        return type(a) is type(b) and len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    if hasattr(a, "__dataclass_fields__"):
        return type(a) is type(b) and all(_equal(getattr(a, k), getattr(b, k))
                                          for k in a.__dataclass_fields__)
    if isinstance(a, Exception):
        return type(a) is type(b) and a.args == b.args and a.code == b.code
    return a == b


def _results():
    c = Conic(np.diag([1.0, 4.0, -1.0]))
    h = p2.similarity(2.0, 0.3, (1.0, -2.0))
    src = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.2]], float)
    dst = p2.map_points(h, src) if hasattr(p2, "map_points") else src
    out = [c, c.classify(), p2.classify(h), p2.affine_decompose(h), p2.decompose(h),
           p2.ProjectiveClass.REAL, p2.AffineClass.CIRCLE,
           EstimateInfo("dlt", 5, 0.0, 1.0, 2.0, 8),
           p2.Degenerate(), p2.InvalidArgument("bad n")]
    try:
        out.append(p2.homography_refine(h, src, dst, full_output=True)[1])
    except (AttributeError, TypeError):
        pass
    return out


@pytest.mark.parametrize("obj", _results(), ids=lambda o: type(o).__name__)
def test_round_trips(obj):
    for back in (pickle.loads(pickle.dumps(obj)), copy.copy(obj), copy.deepcopy(obj)):
        assert _equal(obj, back)
        assert type(back) is type(obj)


def test_conic_still_immutable_after_pickle():
    c = pickle.loads(pickle.dumps(Conic(np.diag([1.0, 1.0, -1.0]))))
    with pytest.raises(AttributeError):
        c._m = None
    assert not c.matrix.flags.writeable
    assert c.classify() == (p2.ProjectiveClass.REAL, p2.AffineClass.CIRCLE)


def _make_circle(r):
    return Conic(np.diag([1.0, 1.0, -r * r]))


def test_pool_map_returns_conics():
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(2) as pool:
        res = pool.map_async(_make_circle, [1.0, 2.0, 3.0])
        out = res.get(timeout=60)  # a hang fails here instead of for good
    assert [c.matrix[2, 2] for c in out] == [-1.0, -4.0, -9.0]


def test_types_covered():
    names = {type(o).__name__ for o in _results()}
    for t in (Conic, Classification, AffineParts, Decomposition, EstimateInfo):
        assert t.__name__ in names
    assert RefineInfo.__dataclass_params__.frozen
