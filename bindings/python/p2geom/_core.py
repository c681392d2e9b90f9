"""What every wrapper shares: the status codes as exceptions and their
messages, the strict converters of arguments (arrays, tolerances,
integers), stacks and their broadcasting, and numpy <-> C conversions.

The converters refuse what is not real numbers (complex, bool, object,
string, bytes data and masked arrays) with a TypeError naming the function
and the argument, never truncate an integer, and never let an
OverflowError or AttributeError out: a value out of range is
InvalidArgument.
"""
from __future__ import annotations

import math
import numbers
from typing import Any, Dict, Optional, Sequence, Tuple, Type

import numpy as np

from ._p2geom import ffi, lib


#: The tolerance the Python functions use when none is given: a relative,
#: scale-invariant threshold (see each C function's man page); the header's
#: P2_TOL_DEFAULT, as the CLI's.
DEFAULT_TOL = float(lib.P2_TOL_DEFAULT)
#: The header's P2_TOL_CLASSIFY (decisions that need a margin above
#: rounding: conic intersections, camera motions, rectifications) and
#: P2_TOL_SINGULAR (the singularity test of an inverse).
CLASSIFY_TOL = float(lib.P2_TOL_CLASSIFY)
SINGULAR_TOL = float(lib.P2_TOL_SINGULAR)


class Error(Exception):
    """A p2geom call failed; ``code`` is the C status (a negative P2_E*)."""

    code: int = 0

    def __init__(self, message: str | None = None, code: int | None = None):
        if code is not None:
            self.code = code
        super().__init__(message or strerror(self.code))


class InvalidArgument(Error, ValueError):
    """P2_EINVAL: a bad size, option or tolerance."""
    code = lib.P2_EINVAL


class NonFinite(Error, ValueError):
    """P2_ENONFINITE: NaN or infinity in an input."""
    code = lib.P2_ENONFINITE


class Degenerate(Error):
    """P2_EDEGENERATE: the configuration does not determine the answer."""
    code = lib.P2_EDEGENERATE


class IdealPoint(Error):
    """P2_EIDEAL: a point at infinity where a finite one is needed."""
    code = lib.P2_EIDEAL


class NoConvergence(Error):
    """P2_ENOCONV: an iteration or LAPACK did not converge."""
    code = lib.P2_ENOCONV


class OutOfMemory(Error, MemoryError):
    """P2_ENOMEM: memory could not be allocated."""
    code = lib.P2_ENOMEM


class OutOfRange(Error, OverflowError):
    """P2_ERANGE: a finite result lies outside the range of a double, or
    the answer is beyond what the input's doubles hold (e.g. a conic far
    from the origin whose centred constant cancelled)."""
    code = lib.P2_ERANGE


_BY_CODE: Dict[int, Type[Error]] = {
    cls.code: cls for cls in (InvalidArgument, NonFinite, Degenerate, IdealPoint, NoConvergence,
                              OutOfMemory, OutOfRange)}
_GENERIC = {
    NonFinite: "NaN or infinity in an input",
    InvalidArgument: "invalid argument",
    Degenerate: "the configuration does not determine the answer",
    IdealPoint: "a point at infinity where a finite one is needed",
    NoConvergence: "the iteration did not converge",
    OutOfMemory: "out of memory",
    OutOfRange: "a result outside the range of a double",
}
_INT_MIN, _INT_MAX = -2 ** (8 * ffi.sizeof("int") - 1), 2 ** (8 * ffi.sizeof("int") - 1) - 1
_ANY = 2 ** 4096  # the bound of an integer argument with no range of its own


def check(rc: int) -> None:
    """Raise the exception of a status code; do nothing for P2_OK."""
    if rc != lib.P2_OK:
        cls = _BY_CODE.get(rc)
        if cls is None:
            raise Error(code=rc)
        raise cls()


def strerror(code: int) -> str:
    """The words for a status code (p2_strerror); any integer, also one
    beyond the C int, is answered (an unknown code has the library's words
    for one)."""
    c = integer(code, "strerror", "code", -_ANY, _ANY)
    if not _INT_MIN <= c <= _INT_MAX:
        c = _INT_MIN  # no status code: the words of an unknown one
    return ffi.string(lib.p2_strerror(c)).decode()


def version() -> str:
    """The version of the C library loaded (p2_version)."""
    return ffi.string(lib.p2_version()).decode()


__version__ = version()


def status_rule(function: str, code: int) -> Optional[str]:
    """The rule of a C function's man page (its ERRORS section) that the
    status code means, as plain text; None when the library has no rule
    for that function and code (p2_status_rule)."""
    if not isinstance(function, str):
        raise TypeError(f"status_rule: function must be a str, not {type(function).__name__}")
    c = integer(code, "status_rule", "code", -_ANY, _ANY)
    if not _INT_MIN <= c <= _INT_MAX:
        return None
    s = lib.p2_status_rule(function.encode(), c)
    return None if s == ffi.NULL else ffi.string(s).decode()


# ---- arguments -----------------------------------------------------------

_REAL_KINDS = frozenset("fiu")  # float, signed and unsigned integers
F64 = _F64 = np.dtype(np.float64)
_ndarray, _MASKED = np.ndarray, np.ma.MaskedArray


def real(x: Any, name: str, fn: str = "") -> np.ndarray:
    """x as a C-contiguous float64 array (no copy when it already is one).
    Complex, bool, object, string, bytes, void and date data, and masked
    arrays, raise a TypeError naming the argument: they are not
    coordinates, and a cast would drop an imaginary part, read True as 1 or
    unmask the masked values silently."""
    if type(x) is _ndarray:  # the common case first: one test of the dtype
        if x.dtype is _F64 and x.flags.c_contiguous:
            return x
        if x.dtype.kind in _REAL_KINDS:
            return x.astype(_F64, order="C")
    where = fn and f"{fn}: "
    if isinstance(x, _MASKED):
        raise TypeError(f"{where}{name} is a masked array: fill or compress it first "
                        "(the mask would be dropped)")
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as e:  # ragged lists, unconvertible objects
        raise TypeError(f"{where}{name} must be an array of real numbers ({e})") from None
    if a.dtype.kind not in _REAL_KINDS:
        raise TypeError(f"{where}{name} must be real numbers (float or int), not {a.dtype} data")
    if a.dtype is _F64 and a.flags.c_contiguous:
        return a
    return a.astype(_F64, order="C")


def real_array(x: Any, fn: str, name: str) -> np.ndarray:
    """real() with the function first, as the wrappers call it."""
    return real(x, name, fn)


def array(x: Any, shape: Tuple[int, ...], name: str, fn: str = "") -> np.ndarray:
    """x as a C-contiguous float64 array of the given shape (no copy when it
    already is one); see real()."""
    a = real(x, name, fn)
    if a.shape != shape:
        where = f"{fn}: " if fn else ""
        raise InvalidArgument(f"{where}{name} must have shape {shape}, not {a.shape}")
    return a


def points(x: Any, cols: int, name: str, fn: str = "") -> np.ndarray:
    """x as a C-contiguous float64 (n, cols) array (no copy when it already
    is one); a single point of shape (cols,) is taken as n = 1, and cv2's
    layout (n, 1, cols) as (n, cols); see real()."""
    a = real(x, name, fn)
    if a.ndim == 1 and a.shape[0] == cols:
        a = a.reshape(1, cols)
    elif a.ndim == 3 and a.shape[1:] == (1, cols):
        a = a.reshape(a.shape[0], cols)
    if a.ndim != 2 or a.shape[1] != cols:
        where = f"{fn}: " if fn else ""
        raise InvalidArgument(f"{where}{name} must have shape (n, {cols}) or (n, 1, {cols}), "
                              f"not {a.shape}")
    return a


def affine_as_h(a: np.ndarray) -> np.ndarray:
    """A (..., 2, 3) stack of affine matrices [A t] as the (..., 3, 3)
    homographies [A t; 0 0 1], as cv2.warpAffine takes them; any other
    array as it is."""
    if a.ndim >= 2 and a.shape[-2:] == (2, 3):
        h = np.empty(a.shape[:-2] + (3, 3))
        h[..., :2, :] = a
        h[..., 2, :] = (0.0, 0.0, 1.0)
        return h
    return a


def check_tol(tol: Any, fn: str, name: str = "tol") -> float:
    """A tolerance: a real number (a Python or numpy scalar, or a 0-d real
    array), finite and >= 0."""
    if isinstance(tol, float):  # float and numpy.float64
        t = float(tol)
        if 0.0 <= t < math.inf:
            return t
    elif isinstance(tol, _ndarray) and tol.ndim == 0 and tol.dtype.kind in _REAL_KINDS:
        tol = tol[()]
    if isinstance(tol, (bool, np.bool_)) or not isinstance(tol, numbers.Real):
        raise TypeError(f"{fn}: {name} must be a real number, not {type(tol).__name__}")
    try:
        t = float(tol)
    except OverflowError:  # an int beyond the doubles
        t = math.inf
    if not (math.isfinite(t) and t >= 0.0):
        raise InvalidArgument(f"{fn}: {name} must be finite and >= 0, not {tol!r}")
    return t


def real_scalar(v: Any, fn: str, name: str) -> float:
    """A real number argument passed by value (an angle, a scale): a
    Python or numpy real, or a 0-d real array; an int beyond the doubles is
    InvalidArgument, not OverflowError.  Finiteness is the C function's
    check."""
    if type(v) is float:
        return v
    if isinstance(v, _ndarray) and v.ndim == 0 and v.dtype.kind in _REAL_KINDS:
        v = v[()]
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
        raise TypeError(f"{fn}: {name} must be a real number, not {type(v).__name__}")
    try:
        return float(v)
    except OverflowError:
        raise InvalidArgument(f"{fn}: {name} is beyond the range of a double") from None


def integer(v: Any, fn: str, name: str, lo: int, hi: int) -> int:
    """An integer argument (a size or an enum value) in [lo, hi]: never
    truncated.  2.7, "4" and True are refused (TypeError), 2.0 is 2 only
    when it is an integral number of a real type; out of range is
    InvalidArgument."""
    if isinstance(v, (bool, np.bool_)):
        raise TypeError(f"{fn}: {name} must be an integer, not a bool")
    if isinstance(v, numbers.Integral):
        i = int(v)
    elif isinstance(v, numbers.Real) and math.isfinite(v) and float(v).is_integer():
        i = int(v)
    elif isinstance(v, numbers.Real):
        raise InvalidArgument(f"{fn}: {name} must be an integer, not {v!r}")
    else:
        raise TypeError(f"{fn}: {name} must be an integer, not {type(v).__name__}")
    if not lo <= i <= hi:
        raise InvalidArgument(f"{fn}: {name} must be in [{lo}, {hi}], not {i}")
    return i


def c_int(v: Any, fn: str, name: str) -> int:
    """An integer argument of C type int (an enum code, a flag)."""
    return integer(v, fn, name, _INT_MIN, _INT_MAX)


# ---- stacks ----------------------------------------------------------------

def core(a: np.ndarray, shape: Tuple[int, ...], fn: str, name: str) -> Tuple[int, ...]:
    """The leading (stack) dimensions of a, whose last dimensions must be
    shape."""
    c = len(shape)
    if a.ndim < c or a.shape[a.ndim - c:] != shape:
        want = "(..., " + ", ".join(map(str, shape)) + ")" if shape else "()"
        raise InvalidArgument(f"{fn}: {name} must have shape {want}, not {a.shape}")
    return a.shape[:a.ndim - c]


def broadcast(fn: str, named: Sequence[Tuple[str, Tuple[int, ...]]]) -> Tuple[int, ...]:
    """The broadcast of the stack shapes of the named operands (as
    numpy.linalg broadcasts the leading dimensions)."""
    shapes = [s for _, s in named if s]
    if not shapes:
        return ()
    first = shapes[0]
    if all(s == first for s in shapes):
        return first
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError:
        listed = ", ".join(f"{n} {s}" for n, s in named)
        raise InvalidArgument(f"{fn}: the stacks of {listed} do not broadcast") from None


def stack_operand(a: np.ndarray, lead: Tuple[int, ...], batch: Tuple[int, ...],
                  shape: Tuple[int, ...]) -> Tuple[np.ndarray, int]:
    """a (stack shape lead, core shape shape) as a C-contiguous
    (prod(batch), *shape) array and its stride in elements: 0 when a is one
    element broadcast over the whole stack (no copy), 1 otherwise (a copy
    only when a is broadcast along some dimensions but not all)."""
    if math.prod(lead) == 1 and math.prod(batch) != 0:
        return a.reshape((1,) + shape), 0
    if lead == batch:
        return a.reshape((-1,) + shape), 1
    b = np.ascontiguousarray(np.broadcast_to(a, batch + shape))
    return b.reshape((math.prod(batch),) + shape), 1


def index_of(batch: Tuple[int, ...], flat: int) -> Optional[Tuple[int, ...]]:
    """The index into a stack of shape batch of its flat element flat."""
    return tuple(int(i) for i in np.unravel_index(flat, batch)) if batch else None


def mat3_stack(h: Any, fn: str, name: str, tol: float) -> Tuple[np.ndarray, Tuple[int, ...], float]:
    """A (..., 3, 3) operand of a unary stack function: the (k, 3, 3)
    array, its stack shape, the tolerance."""
    A = real_array(h, fn, name)
    lead = core(A, (3, 3), fn, name)
    return A.reshape((-1, 3, 3)), lead, check_tol(tol, fn)


def out_array(out: Any, shape: Tuple[int, ...], fn: str, inputs: Dict[str, np.ndarray],
              same_ok: Optional[np.ndarray] = None) -> np.ndarray:
    """The output array: a new one, or ``out`` checked (a writeable
    C-contiguous float64 ndarray of the shape).  ``out`` may not overlap an
    input, except for being ``same_ok`` itself (the same buffer, shape and
    strides): a partial overlap would read images as points."""
    if out is None:
        return np.empty(shape)
    if (not isinstance(out, np.ndarray) or out.dtype != F64 or out.shape != shape
            or not out.flags.c_contiguous or not out.flags.writeable):
        raise InvalidArgument(f"{fn}: out must be a writeable C-contiguous float64 array of "
                              f"shape {shape}")
    for name, a in inputs.items():
        if a is None or not np.may_share_memory(out, a):
            continue
        if (a is same_ok and a.ctypes.data == out.ctypes.data and a.shape == out.shape
                and a.strides == out.strides):
            continue
        if np.shares_memory(out, a):
            raise InvalidArgument(f"{fn}: out overlaps {name}; it may only be {name} itself")
    return out


# ---- errors ----------------------------------------------------------------

def error(fn: str, rc: int, rules: Optional[Dict[type, str]] = None,
          index: Optional[Tuple[int, ...]] = None,
          arrays: Optional[Dict[str, Any]] = None, cname: Optional[str] = None) -> Error:
    """The exception of status rc from fn: "fn: <rule>", the rule of the
    code from ``rules`` (the wrapper's words, naming its arguments), else
    the C library's rule of cname (default "p2_" + fn) for that code
    (p2_status_rule), else a generic one; with the index of the failing
    element of a stack, and for NaN/Inf the argument that holds it."""
    cls = _BY_CODE.get(rc, Error)
    rule = (rules or {}).get(cls) or status_rule(cname or "p2_" + fn, rc) \
        or _GENERIC.get(cls, f"status {rc}")
    if cls is NonFinite and arrays:
        bad = [n for n, a in arrays.items() if a is not None
               and not np.all(np.isfinite(np.asarray(a, dtype=F64)))]
        if bad:
            rule = f"NaN or infinity in {' and '.join(bad)}"
    where = "" if index is None else f" (at index {list(index)})"
    e = cls(f"{fn}: {rule}{where}") if cls is not Error else Error(f"{fn}: {rule}{where}", rc)
    e.function = fn
    e.index = index
    return e


# ---- numpy <-> C ---------------------------------------------------------------

_CTYPES: dict = {}


def ptr(ctype: str, a: np.ndarray):
    """A C pointer of the given type into the numpy array's own buffer (one
    from_buffer of the cached type, which keeps the array alive with it)."""
    t = _CTYPES.get(ctype)
    if t is None:
        t = _CTYPES[ctype] = ffi.typeof(ctype)
    return ffi.from_buffer(t, a)


def vec3_in(x: Any, name: str = "x"):
    a = array(x, (3,), name)
    return a, ptr("p2_vec3 *", a)


def mat3_in(h: Any, name: str = "H"):
    a = array(h, (3, 3), name)
    return a, ptr("p2_mat3 *", a)


def mat2_in(h: Any, name: str = "H"):
    a = array(h, (2, 2), name)
    return a, ptr("p2_mat2 *", a)


def vec3_out():
    a = np.empty(3)
    return a, ptr("p2_vec3 *", a)


def mat3_out():
    a = np.empty((3, 3))
    return a, ptr("p2_mat3 *", a)


def mat2_out():
    a = np.empty((2, 2))
    return a, ptr("p2_mat2 *", a)


def new_sized(ctype: str):
    """A new struct of a size-first type (p2_dlt_info, p2_refine_info …),
    its size member set."""
    t = _CTYPES.get(ctype)
    if t is None:
        t = _CTYPES[ctype] = ffi.typeof(ctype)
        _CTYPES[ctype + "#size"] = ffi.sizeof(t.item)
    s = ffi.new(t)
    s.size = _CTYPES[ctype + "#size"]
    return s


# ---- the natural form of an estimated H ------------------------------------------

_MAT3_P, _DOUBLES = ffi.typeof("p2_mat3 *"), ffi.typeof("double[]")
def homography_natural(H: Any, src: Any = None, tol: float = DEFAULT_TOL) -> np.ndarray:
    """H, a 3×3 homography (any scale and sign) or a (..., 3, 3) stack of
    them, in the natural form every estimator returns (README,
    "Semantics"; p2_homography_natural): the sign under which most images
    of the (n, 2) points src (or cv2's (n, 1, 2)), shared by the stack,
    have w > 0 (src None or a tie: the sign as given), scaled to
    |h33| = 1, or to |H|_F = 1 when h33 is negligible beside the w of the
    points (h33 = 0 without points)."""
    fn = "homography_natural"
    A = real_array(H, fn, "H")
    lead = core(A, (3, 3), fn, "H")
    h = np.array(A, dtype=F64, order="C").reshape(-1, 3, 3)
    a = None if src is None else points(src, 2, "src", fn)
    t = check_tol(tol, fn)
    n, ps = (0, ffi.NULL) if a is None else (a.shape[0], ffi.from_buffer(_DOUBLES, a))
    for j in range(h.shape[0]):
        rc = lib.p2_homography_natural(ffi.from_buffer(_MAT3_P, h[j]), n, ps, t)
        if rc:
            raise error(fn, rc, None, index_of(lead, j), {"H": A, "src": a},
                        "p2_homography_natural")
    return h.reshape(lead + (3, 3))


def lib_has(name: str) -> bool:
    """Whether the compiled module has a helper (for optional features)."""
    return hasattr(lib, name)
