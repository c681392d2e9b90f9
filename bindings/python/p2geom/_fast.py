"""The machinery of the wrappers: strict arguments, stacks, one crossing
into C per call, and errors that name the function, the argument and the
rule.  Private; every wrapper module may use it.

How a wrapper uses it
---------------------
A function of fixed-size arguments (3-vectors, 3×3 matrices) that the C
library computes one at a time is declared once, with its scalar C function
and the stack loop of ``_binding.c`` that calls it k times::

    _JOIN = _fast.Binary("join", lib.p2_join, lib.p2py_join_stack,
                         ("x", VEC3), ("y", VEC3), VEC3,
                         rules={Degenerate: "x and y coincide"})

    def join(x: ArrayLike, y: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
        return _JOIN(x, y, tol)

``_JOIN(x, y, tol)`` then

* takes the *fast path* when both are float64 ndarrays of exactly the core
  shapes: one output allocation, one C call, nothing else (about 1.5 µs);
* otherwise converts each argument with :func:`real_array` (refusing
  complex, bool, object and string data with a TypeError naming it),
  broadcasts the leading dimensions as ``numpy.linalg`` does, and makes one
  call of the stack loop for the whole stack;
* on a status other than P2_OK raises :func:`error`'s exception: the
  function's name, the rule of the code (``rules``, or the generic ones
  below), the index of the failing element of a stack, and for NaN/Inf the
  argument that holds it.

Functions of their own shape (point sets, estimators) call
:func:`real_array`, :func:`check_tol`, :func:`integer`, :func:`out_array`
and :func:`error` directly; :func:`stack_operand` gives an operand its
place in a stack (stride 1, or 0 when broadcast).
"""
from __future__ import annotations

import math
import numbers
from typing import Any, Dict, Optional, Sequence, Tuple, Type

import numpy as np

from ._core import (Degenerate, Error, IdealPoint, InvalidArgument, NoConvergence, NonFinite,
                    OutOfMemory, ffi, lib, real)

F64 = np.dtype(np.float64)
VEC3 = ((3,), ffi.typeof("p2_vec3 *"))
MAT3 = ((3, 3), ffi.typeof("p2_mat3 *"))
DOUBLES = ffi.typeof("double[]")
_ndarray = np.ndarray
_empty = np.empty
_from_buffer = ffi.from_buffer

_BY_CODE: Dict[int, Type[Error]] = {
    cls.code: cls for cls in (InvalidArgument, NonFinite, Degenerate, IdealPoint, NoConvergence,
                              OutOfMemory)}
_GENERIC = {
    NonFinite: "NaN or infinity in an input",
    InvalidArgument: "invalid argument",
    Degenerate: "the configuration does not determine the answer",
    IdealPoint: "a point at infinity where a finite one is needed",
    NoConvergence: "the iteration did not converge",
    OutOfMemory: "out of memory",
}

def real_array(x: Any, fn: str, name: str) -> np.ndarray:
    """x as a C-contiguous float64 array, refusing what is not real numbers
    with a TypeError naming fn and the argument (_core.real)."""
    return real(x, name, fn)


def check_tol(tol: Any, fn: str, name: str = "tol") -> float:
    """A tolerance: a real number, finite and >= 0."""
    if isinstance(tol, (bool, np.bool_)) or not isinstance(tol, numbers.Real):
        raise TypeError(f"{fn}: {name} must be a real number, not {type(tol).__name__}")
    t = float(tol)
    if not (math.isfinite(t) and t >= 0.0):
        raise InvalidArgument(f"{fn}: {name} must be finite and >= 0, not {tol!r}")
    return t


def integer(v: Any, fn: str, name: str, lo: int, hi: int) -> int:
    """An integer argument (a size or an enum value) in [lo, hi]: never
    truncated.  2.7, "4" and True are refused (TypeError), 2.0 is 2 only
    when it is an integral number of a real type; out of range is
    InvalidArgument."""
    if isinstance(v, (bool, np.bool_)):
        raise TypeError(f"{fn}: {name} must be an integer, not a bool")
    if isinstance(v, numbers.Integral):
        i = int(v)
    elif isinstance(v, numbers.Real) and float(v).is_integer():
        i = int(v)
    elif isinstance(v, numbers.Real):
        raise InvalidArgument(f"{fn}: {name} must be an integer, not {v!r}")
    else:
        raise TypeError(f"{fn}: {name} must be an integer, not {type(v).__name__}")
    if not lo <= i <= hi:
        raise InvalidArgument(f"{fn}: {name} must be in [{lo}, {hi}], not {i}")
    return i


def core(a: np.ndarray, shape: Tuple[int, ...], fn: str, name: str) -> Tuple[int, ...]:
    """The leading (stack) dimensions of a, whose last dimensions must be
    shape."""
    c = len(shape)
    if a.ndim < c or a.shape[a.ndim - c:] != shape:
        want = "(..., " + ", ".join(map(str, shape)) + ")"
        raise InvalidArgument(f"{fn}: {name} must have shape {want}, not {a.shape}")
    return a.shape[:a.ndim - c]


def broadcast(fn: str, named: Sequence[Tuple[str, Tuple[int, ...]]]) -> Tuple[int, ...]:
    """The broadcast of the stack shapes of the named operands."""
    try:
        return np.broadcast_shapes(*[s for _, s in named])
    except ValueError:
        shapes = ", ".join(f"{n} {s}" for n, s in named)
        raise InvalidArgument(f"{fn}: the stacks of {shapes} do not broadcast") from None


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


def out_array(out: Any, shape: Tuple[int, ...], fn: str, inputs: Dict[str, np.ndarray],
              same_ok: Optional[np.ndarray] = None) -> np.ndarray:
    """The output array: a new one, or ``out`` checked (a writeable
    C-contiguous float64 ndarray of the shape).  ``out`` may not overlap an
    input, except for being ``same_ok`` itself (the same buffer, shape and
    strides): a partial overlap would read images as points."""
    if out is None:
        return _empty(shape)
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


def error(fn: str, rc: int, rules: Optional[Dict[type, str]] = None,
          index: Optional[Tuple[int, ...]] = None,
          arrays: Optional[Dict[str, Any]] = None) -> Error:
    """The exception of status rc from fn: "fn: <rule>", the rule of the
    code from ``rules`` (or a generic one), with the index of the failing
    element of a stack, and for NaN/Inf the argument that holds it."""
    cls = _BY_CODE.get(rc, Error)
    rule = (rules or {}).get(cls) or _GENERIC.get(cls, f"status {rc}")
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


def _index(batch: Tuple[int, ...], flat: int) -> Optional[Tuple[int, ...]]:
    return tuple(int(i) for i in np.unravel_index(flat, batch)) if batch else None


class Binary:
    """out = f(a, b, tol) over stacks, for a scalar C function
    f(out*, a*, b*, tol) and its stack loop (k, out*, a*, sa, b*, sb, tol,
    failed*) of _binding.c.  See the module docstring."""

    def __init__(self, fn: str, single: Any, stack: Any, a: Tuple[str, Tuple], b: Tuple[str, Tuple],
                 out: Tuple, rules: Optional[Dict[type, str]] = None, tol: bool = True):
        self.fn, self.single, self.stack, self.rules, self.has_tol = fn, single, stack, rules, tol
        (self.an, (self.ashape, self.atype)), (self.bn, (self.bshape, self.btype)) = a, b
        self.oshape, self.otype = out

    def __call__(self, a: Any, b: Any, tol: float = 0.0) -> np.ndarray:
        # the fast path: exact float64 arrays of the core shapes, one C call
        if (type(a) is _ndarray and type(b) is _ndarray and a.dtype is F64 and b.dtype is F64
                and a.shape == self.ashape and b.shape == self.bshape):
            out = _empty(self.oshape)
            try:
                if self.has_tol:
                    rc = self.single(_from_buffer(self.otype, out), _from_buffer(self.atype, a),
                                     _from_buffer(self.btype, b), tol)
                else:
                    rc = self.single(_from_buffer(self.otype, out), _from_buffer(self.atype, a),
                                     _from_buffer(self.btype, b))
                if rc == 0:
                    return out
            except (TypeError, ValueError, OverflowError):  # not contiguous, a bad tol
                pass
        return self.general(a, b, tol)

    def general(self, a: Any, b: Any, tol: float) -> np.ndarray:
        fn = self.fn
        A, B = real_array(a, fn, self.an), real_array(b, fn, self.bn)
        la, lb = core(A, self.ashape, fn, self.an), core(B, self.bshape, fn, self.bn)
        t = check_tol(tol, fn) if self.has_tol else 0.0
        batch = broadcast(fn, ((self.an, la), (self.bn, lb)))
        A2, sa = stack_operand(A, la, batch, self.ashape)
        B2, sb = stack_operand(B, lb, batch, self.bshape)
        out = _empty(batch + self.oshape)
        failed = ffi.new("size_t *")
        rc = self.stack(out.size // math.prod(self.oshape), _from_buffer(self.otype, out),
                        _from_buffer(self.atype, A2), sa, _from_buffer(self.btype, B2), sb, t,
                        failed)
        if rc:
            raise error(fn, rc, self.rules, _index(batch, failed[0]), {self.an: A, self.bn: B})
        return out


class Unary:
    """out = f(a, tol) over stacks: a C function f(out*, a*, tol) and its
    loop (k, out*, a*, sa, tol, failed*)."""

    def __init__(self, fn: str, single: Any, stack: Any, a: Tuple[str, Tuple], out: Tuple,
                 rules: Optional[Dict[type, str]] = None):
        self.fn, self.single, self.stack, self.rules = fn, single, stack, rules
        self.an, (self.ashape, self.atype) = a
        self.oshape, self.otype = out

    def __call__(self, a: Any, tol: float) -> np.ndarray:
        if type(a) is _ndarray and a.dtype is F64 and a.shape == self.ashape:
            out = _empty(self.oshape)
            try:
                if self.single(_from_buffer(self.otype, out), _from_buffer(self.atype, a), tol) == 0:
                    return out
            except (TypeError, ValueError, OverflowError):
                pass
        fn = self.fn
        A = real_array(a, fn, self.an)
        la = core(A, self.ashape, fn, self.an)
        t = check_tol(tol, fn)
        A2, sa = stack_operand(A, la, la, self.ashape)
        out = _empty(la + self.oshape)
        failed = ffi.new("size_t *")
        rc = self.stack(math.prod(la), _from_buffer(self.otype, out),
                        _from_buffer(self.atype, A2), sa, t, failed)
        if rc:
            raise error(fn, rc, self.rules, _index(la, failed[0]), {self.an: A})
        return out


def mat3_stack(h: Any, fn: str, name: str, tol: float) -> Tuple[np.ndarray, Tuple[int, ...], float]:
    """A (..., 3, 3) operand of a unary stack function with a struct or
    several outputs: the (k, 3, 3) array, its stack shape, the tolerance."""
    A = real_array(h, fn, name)
    lead = core(A, (3, 3), fn, name)
    return A.reshape((-1, 3, 3)), lead, check_tol(tol, fn)


def index_of(batch: Tuple[int, ...], flat: int) -> Optional[Tuple[int, ...]]:
    """The index into a stack of shape batch of its flat element flat."""
    return _index(batch, flat)


def lib_has(name: str) -> bool:
    """Whether the compiled module has a helper (for optional features)."""
    return hasattr(lib, name)
