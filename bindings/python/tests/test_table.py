"""The functions of the table (p2geom._table.TABLE), tested from the table:
for every entry and every input form, the same bits as a direct call of
its C function through cffi; stacks equal to loops, broadcasting; the
documented failures (NaN, the zero array) raise the class of a code its
man page lists, with a message naming the function (and the argument
holding a NaN, and the index of the failing element of a stack); what is
not real numbers is refused with a TypeError naming function and
argument; keywords reach the same call."""
import inspect
import pathlib
import re

import numpy as np
import pytest

import p2geom as p2
from p2geom._p2geom import ffi, lib
from p2geom._table import TABLE

MAN3 = pathlib.Path(__file__).resolve().parents[3] / "man" / "man3"
BY_CODE = {c.code: c for c in (p2.InvalidArgument, p2.NonFinite, p2.Degenerate, p2.IdealPoint,
                               p2.NoConvergence, p2.OutOfMemory, p2.OutOfRange)}

# The arguments of the entries whose random arguments are not in their
# domain; every other entry takes seeded normal samples.
_LINES = p2.conic_from_lines([1.0, 0.0, -1.0], [0.0, 1.0, -2.0])
_AFF = p2.affine([[2.0, 0.3], [0.1, 1.5]], [1.0, 2.0])
_ELLIPSE = [1.0, 2.0, 3.0, 2.0, 0.3]
SAMPLES = {
    "conic_tangent": (np.diag([1.0, 1.0, -1.0]), [0.6, 0.8, 1.0]),
    "conic_split": (_LINES,),
    "conic_vertex": (_LINES,),
    "conic_from_axes": (int(p2.AffineClass.ELLIPSE), _ELLIPSE),
    "ellipse_bbox": (_ELLIPSE,),
    "ellipse_arc_bbox": (_ELLIPSE, 0.1, 2.0),
    "harmonic_conjugate": ([0.0, 0.0, 1.0], [4.0, 0.0, 1.0], [1.0, 0.0, 1.0]),
    "isometry_params": (p2.isometry(0.3, [1.0, 2.0]),),
    "similarity_params": (p2.similarity(2.0, 0.3, [1.0, 2.0]),),
    "affine_params": (_AFF,),
    "affine_decompose": (_AFF,),
    "elation_params": (p2.elation([0.1, 0.2], 1.0),),
    "cross_ratio": ([[0.0, 0, 1], [1, 0, 1], [3, 0, 1], [7, 0, 1]],),
    "cross_ratio_lines": ([[1.0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 2, 0]],),
}
NAMES = sorted(TABLE)


def sample(name):
    """Good arguments of the entry: all positional, arrays as float64."""
    e = TABLE[name]
    rng = np.random.default_rng(sum(map(ord, name)))
    given = SAMPLES.get(name, ())
    args = []
    for i, a in enumerate(e.args):
        if i < len(given):
            v = given[i]
        elif a.kind == "array":
            v = rng.normal(size=a.shape)
        elif a.kind == "tol":
            v = inspect.signature(e.function).parameters[e.stub.__code__.co_varnames[i]].default
        elif a.kind == "real":
            v = float(rng.uniform(0.5, 1.5))
        else:
            v = 1
        args.append(np.asarray(v, dtype=np.float64) if a.kind == "array" else v)
    return e, args


def flat(r):
    """A result as a list of float64 arrays (tuples, NamedTuples and enums
    flattened), for a comparison of bits."""
    if isinstance(r, tuple):
        return [x for v in r for x in flat(v)]
    if isinstance(r, np.ndarray) and r.dtype.names:  # a struct: its fields
        return [x for n in r.dtype.names for x in flat(r[n])]
    if isinstance(r, str):  # Decomposition.order
        return [np.frombuffer(r.encode(), np.uint8).astype(np.float64)]
    return [np.asarray(r).astype(np.float64) if np.asarray(r).dtype != complex
            else np.asarray(r).view(np.float64)]


def same(r, s):
    a, b = flat(r), flat(s)
    return len(a) == len(b) and all(x.shape == y.shape and np.array_equal(x, y, equal_nan=True)
                                    for x, y in zip(a, b))


def c_call(e, args):
    """The outputs of one direct call of the entry's C function (not its
    loop), through cffi, on float64 arguments: (status, [arrays])."""
    outs = [np.zeros(o.shape, o.dtype) for o in e.outs]
    for o, a in zip(e.outs, outs):
        if o.size:
            a["size"] = o.size
    cargs = [ffi.from_buffer(o.ptype, a) for o, a in zip(e.outs, outs)]
    for a, v in zip(e.args, args):
        if a.kind == "array":
            v = np.ascontiguousarray(a.convert(np.asarray(v, float)) if a.convert else v, float)
            cargs.append(ffi.from_buffer(a.ptype, v))
        else:
            cargs.append(v)
    return getattr(lib, e.cname)(*cargs), outs


def documented(e):
    """The status codes the C function's man page lists in ERRORS."""
    text = (MAN3 / f"{e.cname}.3").read_text()
    if text.startswith(".so "):  # a page shared with another function
        text = (MAN3.parent / text.split()[1]).read_text()
    errors = text.split(".Sh ERRORS", 1)[1].split(".Sh ", 1)[0]
    return {getattr(lib, c) for c in re.findall(r"\bP2_E[A-Z]+\b", errors)}


def arrays_of(e):
    return [i for i, a in enumerate(e.args) if a.kind == "array"]


# ---- the same bits as C, for every input form -----------------------------------

FORMS = {  # (the argument as given, the float64 values C sees)
    "float64": (lambda x: x, lambda x: x),
    "float32": (lambda x: x.astype(np.float32), lambda x: x.astype(np.float32).astype(float)),
    "int": (lambda x: np.round(4 * x).astype(np.int64), lambda x: np.round(4 * x)),
    "list": (lambda x: x.tolist(), lambda x: x),
    "non-contiguous": (lambda x: np.repeat(x.ravel(), 2)[::2].reshape(x.shape)
                       if x.ndim < 2 else np.asfortranarray(x), lambda x: x),
    "big-endian": (lambda x: x.astype(">f8"), lambda x: x),
}


@pytest.mark.parametrize("name", NAMES)
def test_the_same_bits_as_the_c_call(name):
    e, args = sample(name)
    rc, want = c_call(e, args)
    assert rc == lib.P2_OK
    got = e.outputs(*args)
    for g, w in zip(got, want):
        assert g.shape == w.shape and g.tobytes() == w.tobytes()


@pytest.mark.parametrize("form", sorted(FORMS))
@pytest.mark.parametrize("name", NAMES)
def test_every_input_form(name, form):
    e, args = sample(name)
    given, seen = FORMS[form]
    idx = arrays_of(e)
    a1 = [given(v) if i in idx else v for i, v in enumerate(args)]
    a2 = [seen(v) if i in idx else v for i, v in enumerate(args)]
    rc, _ = c_call(e, a2)
    if rc != lib.P2_OK:  # rounded to integers, a configuration may fail: the same failure
        with pytest.raises(BY_CODE[rc], match=rf"^{e.name}: "):
            e.function(*a1)
        return
    assert same(e.function(*a1), e.function(*a2))


@pytest.mark.parametrize("name", NAMES)
def test_scalars_as_numpy_scalars_and_0d_arrays(name):
    e, args = sample(name)
    want = e.function(*args)
    for wrap in (np.float64, np.array):
        a = [wrap(v) if s.kind in ("tol", "real") else v for s, v in zip(e.args, args)]
        assert same(e.function(*a), want)
    ints = [np.int32(v) if s.kind == "int" else v for s, v in zip(e.args, args)]
    assert same(e.function(*ints), want)


@pytest.mark.parametrize("name", NAMES)
def test_keywords_reach_the_same_call(name):
    e, args = sample(name)
    params = list(inspect.signature(e.function).parameters)
    assert same(e.function(**dict(zip(params, args))), e.function(*args))


# ---- stacks -------------------------------------------------------------------------

def element(e, args, j):
    """The j-th element of a stack: the sample's arrays scaled by (1 + j)
    (the first array) and 1/(1 + j) (the others), still in the domain of
    the homogeneous functions and different elements for the others."""
    out = list(args)
    for n, i in enumerate(arrays_of(e)):
        out[i] = args[i] * ((1.0 + j) if n == 0 else 1.0 / (1.0 + j))
    return out


def usable(e, args):
    return c_call(e, [np.asarray(v, float) if a.kind == "array" else v
                      for a, v in zip(e.args, args)])[0] == lib.P2_OK


@pytest.mark.parametrize("name", [n for n in NAMES if arrays_of(TABLE[n])])
def test_stacks_equal_loops(name):
    e, args = sample(name)
    elems = [element(e, args, j) for j in range(3)]
    elems = [x for x in elems if usable(e, x)] or [args]
    idx = arrays_of(e)
    stacked = [np.stack([x[i] for x in elems]).reshape((len(elems), 1) + np.shape(args[i]))
               if i in idx else v for i, v in enumerate(args)]
    # the C outputs, and the results when their form is the same for one
    # and for a stack (an entry's result may trim a count or build a tuple)
    calls = [e.outputs] + ([e.function] if e.result is None else [])
    for f in calls:
        got = f(*stacked)
        loop = [f(*x) for x in elems]
        for field, g in enumerate(flat(tuple(got) if isinstance(got, list) else got)):
            want = np.stack([flat(tuple(r) if isinstance(r, list) else r)[field] for r in loop])
            assert g.shape[:2] == (len(elems), 1)
            assert np.array_equal(g.reshape(want.shape), want, equal_nan=True)
    # a stack of one: the scalar call's values, with the stack's shape
    one = e.outputs(*[np.asarray(v)[None] if i in idx else v for i, v in enumerate(args)])
    assert all(np.array_equal(a.reshape(b.shape), b) and a.shape[:1] == (1,)
               for a, b in zip(one, e.outputs(*args)))


@pytest.mark.parametrize("name", [n for n in NAMES if len(arrays_of(TABLE[n])) >= 2])
def test_broadcasting(name):
    e, args = sample(name)
    i0, i1 = arrays_of(e)[:2]
    a = list(args)
    a[i0] = np.stack([args[i0], args[i0]])[:, None]  # (2, 1, ...)
    a[i1] = np.stack([args[i1]] * 3)                  # (3, ...)
    got = e.outputs(*a)
    one = e.outputs(*args)
    for g, w in zip(got, one):
        assert g.shape[:2] == (2, 3)
        assert all(np.array_equal(g[j, k], w) for j in range(2) for k in range(3))
    bad = list(args)
    bad[i0], bad[i1] = np.stack([args[i0]] * 2), np.stack([args[i1]] * 3)
    with pytest.raises(p2.InvalidArgument, match=rf"^{e.name}: the stacks of .* do not broadcast"):
        e.function(*bad)


# ---- failures -----------------------------------------------------------------------

@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("name", [n for n in NAMES if arrays_of(TABLE[n])])
def test_nonfinite_in_any_element_is_refused_and_named(name, bad):
    e, args = sample(name)
    assert lib.P2_ENONFINITE in documented(e)
    for i in arrays_of(e):
        for idx in np.ndindex(np.shape(args[i])):
            given = [np.array(v, dtype=float) if j in arrays_of(e) else v
                     for j, v in enumerate(args)]
            given[i][idx] = bad
            keep = [np.copy(g) for g in given]
            with pytest.raises(p2.NonFinite,
                               match=rf"^{e.name}: NaN or infinity in {e.args[i].name}$"):
                e.function(*given)
            assert all(np.array_equal(g, k, equal_nan=True) for g, k in zip(given, keep))
        # in a stack: the index of the failing element
        stack = [np.stack([args[j], given[j], args[j]]) if j in arrays_of(e) else v
                 for j, v in enumerate(args)]
        with pytest.raises(p2.NonFinite, match=r"\(at index \[1\]\)$"):
            e.function(*stack)


@pytest.mark.parametrize("name", [n for n in NAMES if arrays_of(TABLE[n])])
def test_zero_arrays_fail_with_a_documented_code(name):
    e, args = sample(name)
    codes = documented(e)
    for i in arrays_of(e):
        bad = list(args)
        bad[i] = np.zeros(np.shape(args[i]))
        rc, _ = c_call(e, bad)
        if rc == lib.P2_OK:
            e.function(*bad)  # no failure: none raised
            continue
        assert rc in codes, f"{e.cname} returns {rc}, not in its man page's ERRORS"
        with pytest.raises(BY_CODE[rc], match=rf"^{e.name}: \S"):
            e.function(*bad)


BAD = {
    "complex": lambda a: np.asarray(a) + 0j,
    "bool": lambda a: np.ones(np.shape(a), dtype=bool),
    "object": lambda a: np.asarray(a).astype(object),
    "string": lambda a: np.asarray(a).astype(str),
    "bytes": lambda a: np.asarray(a).astype("S8"),
    "masked": lambda a: np.ma.masked_array(a, mask=np.zeros(np.shape(a), bool)),
}


@pytest.mark.parametrize("kind", sorted(BAD))
@pytest.mark.parametrize("name", [n for n in NAMES if arrays_of(TABLE[n])])
def test_what_is_not_real_numbers_is_refused(name, kind):
    e, args = sample(name)
    for i in arrays_of(e):
        bad = list(args)
        bad[i] = BAD[kind](args[i])
        with pytest.raises(TypeError, match=rf"^{e.name}: {e.args[i].name}\b"):
            e.function(*bad)


@pytest.mark.parametrize("name", [n for n in NAMES if arrays_of(TABLE[n])])
def test_a_wrong_shape_is_named(name):
    e, args = sample(name)
    i = arrays_of(e)[0]
    bad = list(args)
    bad[i] = np.ones(np.shape(args[i])[:-1] + (7,)) if np.ndim(args[i]) else np.ones(7)
    with pytest.raises(p2.InvalidArgument, match=rf"^{e.name}: {e.args[i].name} must have shape"):
        e.function(*bad)


@pytest.mark.parametrize("name", [n for n in NAMES if any(a.kind == "tol" for a in TABLE[n].args)])
@pytest.mark.parametrize("tol,exc", [(-1.0, p2.InvalidArgument), (np.nan, p2.InvalidArgument),
                                     (2 ** 2000, p2.InvalidArgument), ("1e-9", TypeError),
                                     (True, TypeError), (1j, TypeError)])
def test_bad_tolerances(name, tol, exc):
    e, args = sample(name)
    i = next(i for i, a in enumerate(e.args) if a.kind == "tol")
    args[i] = tol
    with pytest.raises(exc, match=rf"^{e.name}: tol"):
        e.function(*args)


def test_the_table_covers_the_fixed_size_functions():
    """Every table entry has a generated loop and a man page; the table has
    the functions that 1.1 wrapped one element at a time."""
    for e in TABLE.values():
        assert hasattr(lib, "p2py_loop_" + e.cname[3:])
        assert (MAN3 / f"{e.cname}.3").is_file() and documented(e)
    for name in ("incident", "collinear", "conic_eval", "conic_polar", "mat3_det", "angle",
                 "point_normalize", "mat3_proportional", "classify", "isometry_params"):
        assert name in TABLE
