"""The machinery of the wrappers: strict arguments, stacks, one crossing
into C per call, and errors that name the function, the argument and the
rule.  Private; every wrapper module may use it.

How a wrapper uses it
---------------------
A function of fixed-size arguments (3-vectors, 3×3 matrices) that the C
library computes one at a time is declared by its signature and docstring,
with its scalar C function and the stack loop of ``_binding.c`` that calls
it k times::

    @_fast.binary(lib.p2_join, lib.p2py_join_stack, VEC3, VEC3, VEC3,
                  rules={Degenerate: "x and y coincide"})
    def join(x: ArrayLike, y: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
        # the docstring, in triple quotes, is the function's

The decorator returns a function of that same signature and docstring
(the stub's body is never run) which

* first makes the *direct call* of ``p2geom._direct`` (_direct.c): when
  the arrays are float64 C-contiguous ndarrays of exactly the core shapes
  and tol a float, one CPython call allocates the output and calls the C
  function, with no cffi crossing and no ``ffi.from_buffer``;
* otherwise, or when that C call fails, takes the general path: converts
  each argument with :func:`real_array` (refusing complex, bool, object
  and string data with a TypeError naming it), broadcasts the leading
  dimensions as ``numpy.linalg`` does, and makes one call of the stack
  loop for the whole stack;
* on a status other than P2_OK raises :func:`error`'s exception: the
  function's name, the rule of the code (``rules``, or the generic ones
  below), the index of the failing element of a stack, and for NaN/Inf the
  argument that holds it.

The function is generated from one template (:func:`_compile`), with the
parameter names of the stub, so that keywords still work.  :func:`unary`
is the same for f(out, a, tol); :func:`direct_first` puts the direct call
in front of a hand-written function of one element (its body is the
general path).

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
                    OutOfMemory, OutOfRange, ffi, lib, real)

F64 = np.dtype(np.float64)
VEC3 = ((3,), ffi.typeof("p2_vec3 *"))
MAT3 = ((3, 3), ffi.typeof("p2_mat3 *"))
DOUBLES = ffi.typeof("double[]")
_empty = np.empty
_from_buffer = ffi.from_buffer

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

def real_array(x: Any, fn: str, name: str) -> np.ndarray:
    """x as a C-contiguous float64 array, refusing what is not real numbers
    with a TypeError naming fn and the argument (_core.real)."""
    return real(x, name, fn)


def check_tol(tol: Any, fn: str, name: str = "tol") -> float:
    """A tolerance: a real number, finite and >= 0."""
    if isinstance(tol, (bool, np.bool_)) or not isinstance(tol, numbers.Real):
        raise TypeError(f"{fn}: {name} must be a real number, not {type(tol).__name__}")
    try:
        t = float(tol)
    except OverflowError:  # an int beyond the doubles
        t = math.inf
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


def _install_direct() -> Any:
    """The module p2geom._direct (_direct.c), enabled when its mirror of
    numpy's array struct reads what numpy says of a few probe arrays; None
    when it cannot be used (then every wrapper takes its general path)."""
    import sys
    if lib.p2py_direct_install() != 0:
        return None
    d = sys.modules.pop("p2geom._direct")
    base = np.arange(12.0).reshape(3, 4)
    for a in (np.arange(3.0), base, base[:, 1], base.T, np.empty(0)):
        if d.probe(a) != (a.ctypes.data, a.ndim, a.shape[0] if a.ndim else 0,
                          a.flags.num):
            return None
    d.setup(np.ndarray, F64, np.empty)
    return d


_DIRECT = _install_direct()


def direct(cname: str) -> Any:
    """The _direct.c function of the C function cname: f(*arrays[, tol])
    returns the result, or None when the arguments are not of the direct
    kind (exact float64 C-contiguous ndarrays of the core shapes, a float
    tol) or the C call failed; the caller then takes its general path."""
    f = getattr(_DIRECT, cname, None)
    return f if f is not None else (lambda *args: None)


def _index(batch: Tuple[int, ...], flat: int) -> Optional[Tuple[int, ...]]:
    return tuple(int(i) for i in np.unravel_index(flat, batch)) if batch else None


_TEMPLATE = """
def {name}({params}):
    r = _direct({args})
    if r is not None:
        return r
    return _general({args})
"""


def _compile(stub: Any, single: Any, general: Any, specs: Sequence[Tuple[Tuple, Any]],
             out: Tuple, has_tol: bool) -> Any:
    """The fast function of the stub's signature: the template above with
    its parameter names, its constants bound as the function's globals."""
    import inspect
    sig = inspect.signature(stub)
    names = list(sig.parameters)
    arrays = names[:len(specs)]
    ns: Dict[str, Any] = {"_direct": direct(single.__name__), "_general": general}
    params = ", ".join(arrays + ([f"{names[len(specs)]}=_tol_default"] if has_tol else []))
    if has_tol:
        ns["_tol_default"] = sig.parameters[names[len(specs)]].default
    src = _TEMPLATE.format(name=stub.__name__, params=params,
                           args=", ".join(arrays + ([names[len(specs)]] if has_tol else [])))
    exec(compile(src, f"<p2geom fast path of {stub.__name__}>", "exec"), ns)
    f = ns[stub.__name__]
    for attr in ("__doc__", "__module__", "__qualname__", "__annotations__"):
        setattr(f, attr, getattr(stub, attr))
    f.__wrapped__ = stub  # typing.get_type_hints resolves the hints in the stub's module
    return f


def binary(single: Any, stack: Any, a: Tuple, b: Tuple, out: Tuple,
           rules: Optional[Dict[type, str]] = None, tol: bool = True,
           name: Optional[str] = None) -> Any:
    """The decorator of a function f(a, b[, tol]) over stacks (see the
    module docstring); a, b and out are (core shape, cffi pointer type);
    name is the function the errors name (the stub's name by default)."""
    def make(stub: Any) -> Any:
        import inspect
        names = list(inspect.signature(stub).parameters)
        op = Binary(name or stub.__name__, single, stack, (names[0], a), (names[1], b), out,
                    rules, tol)
        general = op.general if tol else (lambda x, y: op.general(x, y, 0.0))
        return _compile(stub, single, general, (a, b), out, tol)
    return make


def unary(single: Any, stack: Any, a: Tuple, out: Tuple,
          rules: Optional[Dict[type, str]] = None) -> Any:
    """The decorator of a function f(a, tol) over stacks."""
    def make(stub: Any) -> Any:
        import inspect
        names = list(inspect.signature(stub).parameters)
        op = Unary(stub.__name__, single, stack, (names[0], a), out, rules)
        return _compile(stub, single, op.general, (a,), out, True)
    return make


def direct_first(single: Any, arrays: int, tol: bool = True) -> Any:
    """The decorator of a function f(a[, b][, tol]) of fixed-size
    arguments that the C library computes one at a time: the _direct.c call
    of single first, the stub's own body (its checks and errors) when that
    returns None."""
    def make(stub: Any) -> Any:
        return _compile(stub, single, stub, (None,) * arrays, None, tol)
    return make


class Binary:
    """The general path of out = f(a, b, tol) over stacks, for a scalar C
    function f(out*, a*, b*, tol) and its stack loop (k, out*, a*, sa, b*,
    sb, tol, failed*) of _binding.c."""

    def __init__(self, fn: str, single: Any, stack: Any, a: Tuple[str, Tuple], b: Tuple[str, Tuple],
                 out: Tuple, rules: Optional[Dict[type, str]] = None, tol: bool = True):
        self.fn, self.single, self.stack, self.rules, self.has_tol = fn, single, stack, rules, tol
        (self.an, (self.ashape, self.atype)), (self.bn, (self.bshape, self.btype)) = a, b
        self.oshape, self.otype = out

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
    """The general path of out = f(a, tol) over stacks: a C function
    f(out*, a*, tol) and its loop (k, out*, a*, sa, tol, failed*)."""

    def __init__(self, fn: str, single: Any, stack: Any, a: Tuple[str, Tuple], out: Tuple,
                 rules: Optional[Dict[type, str]] = None):
        self.fn, self.single, self.stack, self.rules = fn, single, stack, rules
        self.an, (self.ashape, self.atype) = a
        self.oshape, self.otype = out

    def general(self, a: Any, tol: float) -> np.ndarray:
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


def natural(h: np.ndarray, src: Optional[np.ndarray], tol: float) -> np.ndarray:
    """H, a C-contiguous float64 (3, 3) array, in place in its natural form
    (README, "Semantics"; p2py_natural of _binding.c): turned to the sign
    under which most images of the (n, 2) points src have w > 0 (src None,
    or a tie: the sign the library oriented it with), then scaled to
    |h33| = 1, or to |H|_F = 1 when |h33| <= tol·max|h_ij|.  The one
    normalisation of every estimator's H."""
    if src is None:
        lib.p2py_natural(_from_buffer(MAT3[1], h), 0, ffi.NULL, tol)
    else:
        lib.p2py_natural(_from_buffer(MAT3[1], h), src.shape[0], _from_buffer(DOUBLES, src), tol)
    return h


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
