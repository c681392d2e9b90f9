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
from typing import Any, Dict, NamedTuple, Optional, Sequence, Tuple, Type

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
#
# One converter of each kind, the same for every function:
#
# * an array is real numbers: complex, bool, object, string, bytes, void
#   and date data, and masked arrays, are a TypeError (a cast would drop an
#   imaginary part, read True as 1 or unmask the masked values silently);
# * a point set is (n, c), one point (c,), or OpenCV's (n, 1, c) layout
#   (``cv2.findContours``, ``cv2.goodFeaturesToTrack``, ``cv2.HoughLinesP``);
# * an H for mapping or warping is 3 × 3, or a 2 × 3 affinity
#   (``cv2.warpAffine``'s), which is [[A], [0, 0, 1]];
# * a number is a real number (int, float, numpy's, a 0-d array), never a
#   bool, a string or a complex; an int beyond the doubles is refused;
# * an integer (a size, a count, an index) is never truncated: 2.0 is 2,
#   2.5, "2" and True are refused;
# * a flag is a bool (or the integer 0 or 1).

_REAL_KINDS = frozenset("fiu")  # float, signed and unsigned integers
F64 = _F64 = np.dtype(np.float64)
_ndarray, _MASKED = np.ndarray, np.ma.MaskedArray
#: the largest side of an image the C library takes (p2_warp, p2_rectify_*)
SIDE_MAX = 1 << 30


class Size(NamedTuple):
    """The size of a picture, (width, height) in pixels: what the
    rectifications return (``rectify_corners``, ``rectify_auto``).  It
    unpacks as 1.1's (width, height); ``size.shape`` is numpy's
    (height, width).  :func:`p2geom.warp` takes it as the output's size, so
    ``warp(photo, H, size)`` draws the whole picture, where a plain tuple
    keeps meaning a numpy shape (height, width)."""

    width: int
    height: int

    @property
    def shape(self) -> Tuple[int, int]:
        """(height, width): numpy's order, the shape of the picture."""
        return (self.height, self.width)


def refuse_masked(x: Any, fn: str, name: str) -> None:
    if type(x) is not _ndarray and isinstance(x, _MASKED):
        raise TypeError(f"{fn}: {name} is a masked array: fill or compress it first "
                        "(the mask would be dropped)")


def real(x: Any, fn: str, name: str) -> np.ndarray:
    """x as a C-contiguous float64 array of real numbers (no copy when it
    already is one)."""
    if type(x) is _ndarray:  # the common case first: one test of the dtype
        if x.dtype is _F64 and x.flags.c_contiguous:
            return x
        if x.dtype.kind in _REAL_KINDS:
            return x.astype(_F64, order="C")
    refuse_masked(x, fn, name)
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as e:  # ragged lists, unconvertible objects
        raise TypeError(f"{fn}: {name} must be an array of real numbers ({e})") from None
    if a.dtype.kind not in _REAL_KINDS:
        raise TypeError(f"{fn}: {name} must be real numbers (float or int), not {a.dtype} data")
    if a.dtype is _F64 and a.flags.c_contiguous:
        return a
    return a.astype(_F64, order="C")


def array(x: Any, fn: str, name: str, shape: Tuple[int, ...]) -> np.ndarray:
    """x as a C-contiguous float64 array of the given shape (real())."""
    a = real(x, fn, name)
    if a.shape != shape:
        raise InvalidArgument(f"{fn}: {name} must have shape {shape}, not {a.shape}")
    return a


def weights(w: Any, fn: str, n: int) -> Tuple[Optional[np.ndarray], Any]:
    """Optional weights of n points: None (NULL), or n real numbers, none
    negative (NaN and Inf are the C function's P2_ENONFINITE), and the
    pointer to them."""
    if w is None:
        return None, ffi.NULL
    a = array(w, fn, "weights", (n,))
    if (a < 0).any():
        raise InvalidArgument(f"{fn}: a weight is negative")
    return a, ptr("double *", a)


def samples(x: Any, fn: str, name: str = "image",
            kinds: str = "uint8, uint16, int16, float32 or float64") -> np.ndarray:
    """A picture as a numpy array of real samples in the native byte order,
    not yet checked for a shape or a sample type the library takes."""
    refuse_masked(x, fn, name)
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as e:  # ragged lists
        raise TypeError(f"{fn}: {name} must be an array of samples ({e})") from None
    if a.dtype.kind not in _REAL_KINDS:
        raise TypeError(f"{fn}: {name} must be real samples ({kinds}), not {a.dtype} data")
    return a.astype(a.dtype.newbyteorder("="), copy=False)


def points(x: Any, fn: str, name: str, cols: int = 2) -> np.ndarray:
    """An (n, cols) point set, C-contiguous float64: (n, cols), one point
    (cols,) or OpenCV's (n, 1, cols)."""
    a = real(x, fn, name)
    if a.ndim == 1 and a.shape[0] == cols:
        return a.reshape(1, cols)
    if a.ndim == 3 and a.shape[1:] == (1, cols):
        return a.reshape(a.shape[0], cols)
    if a.ndim != 2 or a.shape[1] != cols:
        raise InvalidArgument(f"{fn}: {name} must have shape (n, {cols}) or (n, 1, {cols}), "
                              f"not {a.shape}")
    return a


def pair(src: Any, dst: Any, fn: str, least: int = 0, cols: int = 2,
         names: Tuple[str, str] = ("src", "dst")) -> Tuple[np.ndarray, np.ndarray]:
    """Two point sets of one length n >= least."""
    s, d = points(src, fn, names[0], cols), points(dst, fn, names[1], cols)
    if s.shape != d.shape:
        raise InvalidArgument(f"{fn}: {names[0]} and {names[1]} differ in shape: {s.shape} "
                              f"and {d.shape}")
    if s.shape[0] < least:
        raise InvalidArgument(f"{fn}: {s.shape[0]} correspondences, at least {least} needed")
    return s, d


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


def homography(h: Any, fn: str, name: str = "H", stack: bool = False) -> np.ndarray:
    """A 3 × 3 H (or, with stack, a (..., 3, 3) stack), C-contiguous
    float64, a 2 × 3 affinity (..., 2, 3) completed (affine_as_h)."""
    a = real(h, fn, name)
    if stack or a.ndim == 2:
        a = affine_as_h(a)
    if a.shape[-2:] != (3, 3) or (a.ndim != 2 and not stack) or a.ndim < 2:
        want = "(..., 3, 3) or (..., 2, 3)" if stack else "(3, 3) or (2, 3)"
        raise InvalidArgument(f"{fn}: {name} must have shape {want}, not {a.shape}")
    return a


def number(v: Any, fn: str, name: str, lo: float = -math.inf, hi: float = math.inf,
           open_lo: bool = False, finite: bool = True) -> float:
    """A real number in [lo, hi] ((lo, hi] with open_lo); NaN and the
    infinities refused unless finite=False (then the C function says
    P2_ENONFINITE of them); an int beyond the doubles is refused."""
    if type(v) is float and not finite:
        return v
    if isinstance(v, _ndarray) and v.ndim == 0 and v.dtype.kind in _REAL_KINDS:
        v = v[()]
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
        raise TypeError(f"{fn}: {name} must be a real number, not {type(v).__name__}")
    try:
        t = float(v)
    except OverflowError:  # an int beyond the doubles
        raise InvalidArgument(f"{fn}: {name} = an integer of {int(v).bit_length()} bits, "
                              "beyond the range of a double") from None
    if not math.isfinite(t) and not finite:
        return t
    if not (math.isfinite(t) and (lo < t if open_lo else lo <= t) and t <= hi):
        if hi == math.inf:
            rng = "" if lo == -math.inf else f" > {lo:g}" if open_lo else f" >= {lo:g}"
        else:
            rng = f" in {'(' if open_lo else '['}{lo:g}, {hi:g}]"
        raise InvalidArgument(f"{fn}: {name} must be a finite number{rng}, not {v!r}")
    return t


def check_tol(tol: Any, fn: str, name: str = "tol") -> float:
    """A tolerance: a finite real number >= 0 (number())."""
    if isinstance(tol, float):  # float and numpy.float64
        t = float(tol)
        if 0.0 <= t < math.inf:
            return t
    return number(tol, fn, name, 0.0)


def integer(v: Any, fn: str, name: str, lo: int, hi: int) -> int:
    """An integer argument (a size or an enum value) in [lo, hi]: never
    truncated.  2.7, "4" and True are refused (TypeError), 2.0 is 2 only
    when it is an integral number of a real type; a 0-d array is its
    value; out of range is InvalidArgument."""
    if isinstance(v, _ndarray) and v.ndim == 0 and v.dtype.kind in _REAL_KINDS:
        v = v[()]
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


def flag(v: Any, fn: str, name: str) -> bool:
    """A bool (or the integer 0 or 1): never the truth of a string or an
    array."""
    if isinstance(v, (bool, np.bool_)) or (isinstance(v, numbers.Integral) and v in (0, 1)):
        return bool(v)
    raise TypeError(f"{fn}: {name} must be True or False, not {v!r}")


def choice(v: Any, table: Dict[str, int], fn: str, name: str, values: Any = None) -> int:
    """The value of one of the names of table; with ``values``, also an
    integer among them (a C enum value, never truncated: integer())."""
    if isinstance(v, str) or values is None:
        if isinstance(v, str) and v in table:
            return table[v]
        raise InvalidArgument(f"{fn}: {name} must be one of {sorted(table)}, not {v!r}")
    i = integer(v, fn, name, _INT_MIN, _INT_MAX)
    if i not in values:
        raise InvalidArgument(f"{fn}: {name} must be one of {sorted(table)} or its enum value, "
                              f"not {v!r}")
    return i


def sizes(v: Any, fn: str, name: str, lo: int = 0, hi: int = SIDE_MAX,
          what: str = "(width, height)") -> Tuple[int, int]:
    """Two integers (a size, a row range) in [lo, hi]; a Size is its
    (width, height)."""
    try:
        two = not isinstance(v, (str, bytes)) and len(v) == 2
    except TypeError:  # no length: a number, a 0-d array
        two = False
    if not two:
        raise InvalidArgument(f"{fn}: {name} must be {what}, two integers, not {v!r}")
    return (integer(v[0], fn, f"{name}[0]", lo, hi), integer(v[1], fn, f"{name}[1]", lo, hi))


def shape2(v: Any, fn: str, name: str = "shape") -> Tuple[int, int]:
    """The (height, width) of an output picture: a :class:`Size` (width,
    height) taken by its names, a plain pair as numpy's shape (height,
    width), as in 1.1."""
    if isinstance(v, Size):
        w, h = sizes(v, fn, name, 1)
        return (h, w)
    return sizes(v, fn, name, 1, SIDE_MAX, "a Size or a numpy shape (height, width)")


def c_enum(kind: Any, name: str, doc: str, prefix: str, names: str, module: str) -> Any:
    """The enum (kind: enum.IntEnum or IntFlag) of the C constants
    prefix + each of names, in that order; picklable as module.name."""
    e = kind(name, [(n, getattr(lib, prefix + n)) for n in names.split()], module=module,
             qualname=name)
    e.__doc__ = doc
    return e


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

def error(fn: str, rc: int, arrays: Optional[Dict[str, Any]] = None,
          index: Optional[Tuple[int, ...]] = None, cname: Optional[str] = None,
          invalid: Optional[str] = None) -> Error:
    """The exception of status rc from fn: "fn: <rule>", the rule the C
    library's man page gives that code for cname (default "p2_" + fn;
    p2_status_rule), else the code's words (p2_strerror); with the index
    of the failing element of a stack, and for NaN/Inf the argument that
    holds it.
    ``invalid`` is the wrapper's words for P2_EINVAL, where it has checked
    all but one of the man page's causes and so can name the argument."""
    cls = _BY_CODE.get(rc, Error)
    rule = (invalid if cls is InvalidArgument else None) or status_rule(cname or "p2_" + fn, rc) \
        or strerror(rc)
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
    A = real(H, fn, "H")
    lead = core(A, (3, 3), fn, "H")
    h = np.array(A, dtype=F64, order="C").reshape(-1, 3, 3)
    a = None if src is None else points(src, fn, "src")
    t = check_tol(tol, fn)
    n, ps = (0, ffi.NULL) if a is None else (a.shape[0], ffi.from_buffer(_DOUBLES, a))
    for j in range(h.shape[0]):
        rc = lib.p2_homography_natural(ffi.from_buffer(_MAT3_P, h[j]), n, ps, t)
        if rc:
            raise error(fn, rc, {"H": A, "src": a}, index=index_of(lead, j))
    return h.reshape(lead + (3, 3))
