"""The table of the functions of fixed-size arguments, and the one call
path that interprets it.  Private.

Every such function is one entry, declared where the function is
documented: a stub carrying the public signature and docstring, and the
decorator :func:`entry` naming its C function and what the stub's
signature cannot say (the shapes of ``double *`` arguments, the form of
its result; the words of its failures are the man page's, p2_status_rule)::

    @entry("p2_join")
    def join(x: ArrayLike, y: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
        \"\"\"The line x × y …\"\"\"

The C prototype (``ffi.typeof(lib.p2_join)``) says the rest: its leading
pointers are the outputs (the library's convention: outputs first), and
the other parameters are the stub's, in order: a pointer is an array
argument of core shape (3,) for a p2_vec3, (3, 3) for a p2_mat3, (2, 2)
for a p2_mat2, () for a double, int or struct, unless ``shapes`` says
otherwise; a by-value double is a tolerance (``tol``) or a real number, a
by-value int an integer in ``ranges`` (default: the C int's).

One call of the function, whatever the input form:

1. each array argument through :func:`_core.real` (refusing complex, bool,
   object, string, bytes and masked data, a TypeError naming function and
   argument), the core shape checked, its leading dimensions the stack;
2. the scalars checked (:func:`_core.check_tol`, :func:`_core.integer`,
   :func:`_core.number`);
3. the stacks broadcast as numpy.linalg broadcasts them (an operand of one
   element has stride 0, no copy);
4. one call of the C stack loop ``p2py_loop_NAME`` that p2geom_build.py
   generated from the prototype, which calls the C function on each
   element: a scalar call is a stack of one;
5. a status other than P2_OK raises :func:`_core.error`'s exception: the
   function, the C library's rule of the code (p2_status_rule), the index of
   the failing element of a stack, the argument that holds a NaN;
6. the outputs in their natural form: a scalar for a scalar call (float,
   int, bool, or the entry's enum), arrays for a stack, then the entry's
   ``result``.

Why this path and not a numpy gufunc
------------------------------------
Measured (the figures: bench/README.md, "The one call path"): a gufunc
(np.linalg.det, np.matmul) costs 0.8–1.8 µs a call before any checking of
its own, refuses nothing that numpy casts safely (bool is a "safe" cast to
float64), can report a C status only through a Python error set inside
its loop, and needs numpy's headers at build time (numpy >= 2 for the
limited API of the one abi3 wheel).  The generic cffi call is as fast on
float64 and lists; its slow cases were the conversions and
np.broadcast_shapes, which this path avoids (no broadcast_shapes for
equal or single-element stacks, one astype).  So the path is cffi: one
crossing per call, the stack loop generated in C, the rules here.
_direct.c's hand copy of numpy's array struct (0.19 µs on float64, 5–10 µs
on every other form), the hand-written loops and the exec-generated
wrappers are gone.  The floor is the cffi crossing itself (0.6–0.8 µs);
lists, stacks of one and entries of two outputs stay above 2 µs.
"""
from __future__ import annotations

import math
import types
from typing import Any, Callable, Dict, List, NamedTuple, Optional, Tuple

import numpy as np

from ._core import (F64, _INT_MAX, _INT_MIN, broadcast, check_tol, core, error,
                    ffi, index_of, integer, lib, real, number)

#: The table: every entry by its Python name.
TABLE: Dict[str, "Entry"] = {}

_CORE = {"p2_vec3": ((3,), 3), "p2_mat3": ((3, 3), 9), "p2_mat2": ((2, 2), 4),
         "double": ((), 1), "int": ((), 1), "unsigned int": ((), 1)}
_DTYPE = {"double": np.dtype(np.float64), "int": np.dtype(np.intc),
          "unsigned int": np.dtype(np.uintc)}
_ndarray, _empty, _from_buffer, _NULL = np.ndarray, np.empty, ffi.from_buffer, ffi.NULL
_SIZE_T = ffi.typeof("size_t *")
_INF = math.inf


def struct_dtype(cname: str) -> np.dtype:
    """The numpy dtype of a struct of numbers, from cffi's offsets."""
    t = ffi.typeof(cname)

    def fmt(ft: Any) -> Any:
        if ft.kind == "array":
            inner = fmt(ft.item)
            base, shape = inner if isinstance(inner, tuple) else (inner, ())
            return (base, (ft.length,) + shape)
        if ft.kind == "struct" and len(ft.fields) == 1:  # p2_vec3, p2_mat3: their array
            return fmt(ft.fields[0][1].type)
        if ft.kind == "struct":
            return struct_dtype(ft.cname)
        return np.dtype({"double": np.float64, "int": np.intc, "size_t": np.uintp,
                         "unsigned int": np.uintc}[ft.cname])

    names, formats, offsets = [], [], []
    for n, f in t.fields:
        names.append(n)
        formats.append(fmt(f.type))
        offsets.append(f.offset)
    return np.dtype({"names": names, "formats": formats, "offsets": offsets,
                     "itemsize": ffi.sizeof(t)})


class Arg(NamedTuple):
    """A parameter of the stub and the C function: kind "array", "tol",
    "real" or "int"."""
    name: str
    kind: str
    shape: Tuple[int, ...] = ()
    ptype: Any = None       # the cffi pointer type of an array
    unit: int = 0           # its stride per stack element, in pointees
    lo: int = _INT_MIN
    hi: int = _INT_MAX
    convert: Optional[Callable[[np.ndarray], np.ndarray]] = None
    default_to: Optional[int] = None  # None given: the array of that argument


class Out(NamedTuple):
    """An output of the C function: its shape, dtype, pointer type, stride
    unit and its form as a scalar (float, int, bool or an enum class)."""
    shape: Tuple[int, ...]
    dtype: np.dtype
    ptype: Any
    unit: int
    form: Any
    size: int  # a size-first struct: its size member, set before the call


class Entry:
    """One function of the table (see the module docstring)."""

    def __init__(self, stub: Callable, cname: str, shapes: dict,
                 outs: Tuple, forms: Tuple, ranges: dict, result: Optional[Callable],
                 convert: dict, defaults_to: dict, name: Optional[str], labels: dict,
                 reroute: Optional[Tuple] = None):
        import inspect
        self.name = name or stub.__name__
        self.cname, self.result = cname, result
        self.loop = getattr(lib, "p2py_loop_" + cname[3:], None)
        cargs = ffi.typeof(getattr(lib, cname)).args
        params = list(inspect.signature(stub).parameters.values())
        n_out = len(cargs) - len(params)
        if self.loop is None or n_out < 1 or any(c.kind != "pointer" for c in cargs[:n_out]):
            raise TypeError(f"{stub.__name__}: {cname} has no stack loop, or its prototype "
                            f"is not outputs first then the stub's {len(params)} parameters")
        self.outs: List[Out] = []
        for i, ct in enumerate(cargs[:n_out]):
            item = ct.item.cname.replace("struct ", "")
            shape, unit = self._shape(item, outs[i] if i < len(outs) else None)
            form = forms[i] if i < len(forms) else None
            struct = ct.item.kind == "struct" and item not in _CORE
            dtype = struct_dtype(ct.item.cname) if struct else _DTYPE.get(item, F64)
            size = ffi.sizeof(item) if struct and ct.item.fields[0][0] == "size" else 0
            self.outs.append(Out(shape, dtype, ct, unit, form, size))
        self.args: List[Arg] = []
        names = [p.name for p in params]
        for p, ct in zip(params, cargs[n_out:]):
            label = labels.get(p.name, "H" if p.name == "h" else p.name)
            if ct.kind == "pointer":
                shape, unit = self._shape(ct.item.cname.replace("struct ", ""), shapes.get(p.name))
                to = defaults_to.get(p.name)
                self.args.append(Arg(label, "array", shape, ct, unit,
                                     convert=convert.get(p.name),
                                     default_to=None if to is None else names.index(to)))
            elif ct.cname == "double":
                self.args.append(Arg(p.name, "tol" if p.name == "tol" else "real"))
            else:
                lo, hi = ranges.get(p.name, (_INT_MIN, _INT_MAX))
                self.args.append(Arg(p.name, "int", lo=lo, hi=hi))
        self.arrays = [i for i, a in enumerate(self.args) if a.kind == "array"]
        self.stub, self.reroute = stub, reroute
        self._plan()

    @staticmethod
    def _shape(item: str, given: Optional[Tuple[int, ...]]) -> Tuple[Tuple[int, ...], int]:
        shape, per = _CORE.get(item, ((), 1))
        if given is not None:
            shape = given
        return shape, math.prod(shape) // per

    def _plan(self) -> None:
        """The steps of a call, as flat tuples (the call reads them in one
        pass): per argument (kind, name, core shape, pointer type, converter,
        index of its default, lo, hi); per output (shape, dtype or None for
        float64, pointer type, size member); per output its scalar form."""
        kinds = {"array": 0, "tol": 1, "real": 2, "int": 3}
        self._steps = tuple((kinds[a.kind], a.name, a.shape, a.ptype, a.convert, a.default_to,
                             a.lo, a.hi) for a in self.args)
        self._outplan = tuple((o.shape, None if o.dtype == F64 else o.dtype, o.ptype, o.size)
                              for o in self.outs)
        forms = []
        for o in self.outs:
            if o.form is bool:
                forms.append(bool)
            elif o.shape == () and o.dtype.names is None:
                num = float if o.dtype == F64 else int
                if o.form is None:
                    forms.append(num)
                else:  # an enum: its members by value (Enum's call is slow), else the call
                    members = {int(m): m for m in o.form}
                    forms.append(lambda a, f=o.form, m=members:
                                 m[int(a)] if int(a) in m else f(int(a)))
            else:
                forms.append(None)
        self._forms = tuple(forms)
        self._single = len(self.outs) == 1 and self.result is None

    def __call__(self, *args: Any) -> Any:
        fn = self.name
        cargs: List[Any] = [1, _NULL]
        outs = []
        for shape, dtype, ptype, size in self._outplan:
            o = _empty(shape) if dtype is None else _empty(shape, dtype)
            if size:
                o["size"] = size
            outs.append(o)
            cargs.append(_from_buffer(ptype, o))
            cargs.append(0)
        i = 0
        for kind, name, shape, ptype, convert, default_to, lo, hi in self._steps:
            v = args[i]
            i += 1
            if kind == 0:
                if v is None and default_to is not None:
                    v = args[default_to]
                if type(v) is not _ndarray or v.dtype is not F64 or not v.flags.c_contiguous:
                    v = real(v, fn, name)
                if convert is not None:
                    v = convert(v)
                if v.shape != shape:  # a stack, or a wrong shape
                    return self._stack(args)
                cargs.append(_from_buffer(ptype, v))
                cargs.append(0)
            elif kind == 1:
                cargs.append(v if type(v) is float and 0.0 <= v < _INF else check_tol(v, fn, name))
            elif kind == 2:
                cargs.append(number(v, fn, name, finite=False))
            else:
                cargs.append(integer(v, fn, name, lo, hi))
        rc = self.loop(*cargs)
        if rc:
            raise self._error(rc, None, self._arrays(args))
        if self._single:
            f = self._forms[0]
            return outs[0] if f is None else f(outs[0])
        res = [o if f is None else f(o) for o, f in zip(outs, self._forms)]
        return tuple(res) if self.result is None else self.result(*res)

    def _arrays(self, args: Tuple[Any, ...]) -> Dict[str, Any]:
        """The array arguments by name, for the NaN check of an error."""
        named = {}
        for a, v in zip(self.args, args):
            if a.kind == "array":
                try:
                    named[a.name] = real(v, self.name, a.name)
                except (TypeError, ValueError):
                    pass
        return named

    def outputs(self, *args: Any) -> List[np.ndarray]:
        """The C outputs of a call (stacked arrays), before their natural
        form: what the tests compare with a direct call of the C function."""
        return self._stack(args, raw=True)

    def _stack(self, args: Tuple[Any, ...], raw: bool = False) -> Any:
        """The call on stacks: the arguments checked and converted, the
        arrays' leading dimensions broadcast (an operand of one element at
        stride 0, no copy), one call of the loop."""
        fn, vals, leads, batch, same = self.name, list(args), [], None, True
        for i, (kind, name, shape, ptype, convert, default_to, lo, hi) in enumerate(self._steps):
            v = vals[i]
            if kind == 0:
                if v is None and default_to is not None:
                    v = vals[default_to]
                v = real(v, fn, name)
                if convert is not None:
                    v = convert(v)
                if self.reroute and name == self.reroute[0] and v.shape[-1:] == self.reroute[1]:
                    return self.reroute[2](*args)  # the argument's other form
                lead = core(v, shape, fn, name)
                if batch is None:
                    batch = lead
                elif lead != batch:
                    same = False
                leads.append(lead)
            elif kind == 1:
                v = check_tol(v, fn, name)
            elif kind == 2:
                v = number(v, fn, name, finite=False)
            else:
                v = integer(v, fn, name, lo, hi)
            vals[i] = v
        if not same:
            batch = broadcast(fn, [(self.args[i].name, l) for i, l in zip(self.arrays, leads)])
        batch = batch or ()
        k = math.prod(batch)
        failed = ffi.new(_SIZE_T) if k > 1 else _NULL
        cargs: List[Any] = [k, failed]
        outs = []
        for o in self.outs:
            a = np.zeros(batch + o.shape, o.dtype)  # rows C leaves (a count below 2) are 0
            if o.size:
                a["size"] = o.size
            outs.append(a)
            cargs += (_from_buffer(o.ptype, a), o.unit)
        j = 0
        for (kind, _, shape, ptype, *_rest), s, v in zip(self._steps, self.args, vals):
            if kind:
                cargs.append(v)
                continue
            lead = leads[j]
            j += 1
            if lead == batch:
                cargs += (_from_buffer(ptype, v), s.unit if k > 1 else 0)
            elif math.prod(lead) == 1:
                cargs += (_from_buffer(ptype, v), 0)
            else:
                b = np.ascontiguousarray(np.broadcast_to(v, batch + shape))
                cargs += (_from_buffer(ptype, b), s.unit)
        if k:
            rc = self.loop(*cargs)
            if rc:
                raise self._error(rc, index_of(batch, failed[0] if k > 1 else 0), vals)
        return outs if raw else self._form(outs)

    def _error(self, rc: int, index: Any, vals: Any) -> Exception:
        arrays = vals if isinstance(vals, dict) else {
            self.args[i].name: vals[i] for i in self.arrays}
        return error(self.name, int(rc), arrays, index=index, cname=self.cname)

    def _form(self, outs: List[np.ndarray]) -> Any:
        """The natural form of a stack's outputs: bool arrays for the
        entry's bool outputs, then its result."""
        res = [a.astype(bool) if o.form is bool else a for o, a in zip(self.outs, outs)]
        if self.result is not None:
            return self.result(*res)
        return res[0] if len(res) == 1 else tuple(res)


def _templates(run: Callable) -> Tuple[Callable, ...]:
    """Functions of 0 to 4 parameters that pass them on to run (the
    general interpreter): their code is given the stub's parameter names
    (so keywords work) by entry()."""
    def f0():
        return run()

    def f1(a):
        return run(a)

    def f2(a, b):
        return run(a, b)

    def f3(a, b, c):
        return run(a, b, c)

    def f4(a, b, c, d):
        return run(a, b, c, d)

    return f0, f1, f2, f3, f4


def _unrolled(e: Entry) -> Optional[Callable]:
    """The call of an entry of the common kind — up to three array
    arguments, then a tolerance or nothing — with the steps of
    Entry.__call__ written out for that number of arguments (a loop over
    the steps costs as much as the C call); None for the other entries.
    An argument of its core shape is never converted (a converter takes
    its other forms: a (2, 3) affine H, (5, 2) points).  The same checks,
    conversions and errors: another stack, a wrong shape or a bad
    tolerance goes on to the entry's own path."""
    arrays = [a for a in e.args if a.kind == "array"]
    T = len(e.args) == len(arrays) + 1 and e.args[-1].kind == "tol"
    if (len(e.args) != len(arrays) + T or len(arrays) > 3
            or any(a.default_to is not None for a in arrays)):
        return None
    fn, loop, (oshape, odt, po, _) = e.name, e.loop, e._outplan[0]
    form, forms, result = e._forms[0], e._forms, e.result
    single = len(e.outs) == 1 and e.result is None and not e.outs[0].size
    (n0, s0, p0), (n1, s1, p1), (n2, s2, p2) = (
        [(a.name, a.shape, a.ptype) for a in arrays] + [(None, None, None)] * 3)[:3]
    units, shapes = [a.unit for a in arrays], [a.shape for a in arrays]
    converts = [a.convert for a in arrays]
    any_convert, ncores = any(converts), [len(a.shape) for a in arrays]
    reroute = None if e.reroute is None else (
        [a.name for a in arrays].index(e.reroute[0]),) + tuple(e.reroute[1:])

    def outputs(batch, k):
        """The output arrays of a stack of shape batch (k elements) and the
        head of the loop's arguments: k, failed, each output and its stride."""
        outs, head = [], [k, ffi.new(_SIZE_T) if k > 1 else _NULL]
        for o in e.outs:  # a stack's unused rows (a count below 2) are 0; one call's are cut
            a = np.zeros(batch + o.shape, o.dtype) if batch else _empty(o.shape, o.dtype)
            if o.size:
                a["size"] = o.size
            outs.append(a)
            head += (_from_buffer(o.ptype, a), o.unit if k > 1 else 0)
        return outs, head

    def stack(given, tol):
        """A stack whose operands are all one element or of one shape; the
        other stacks, wrong shapes and tolerances go to the entry's path."""
        if reroute is not None and given[reroute[0]].shape[-1:] == reroute[1]:
            return reroute[2](*(given + ((tol,) if T else ())))  # the argument's other form
        batch, leads = (), []
        if any_convert:
            given = tuple(a if f is None else f(a) for a, f in zip(given, converts))
        for a, s, m in zip(given, shapes, ncores):
            n = a.ndim - m
            if n < 0 or a.shape[n:] != s:
                return e._stack(given + ((tol,) if T else ()))
            lead = a.shape[:n]
            if lead and lead != batch:
                if batch:
                    return e._stack(given + ((tol,) if T else ()))
                batch = lead
            leads.append(lead)
        if T and (type(tol) is not float or not 0.0 <= tol < _INF):
            tol = check_tol(tol, fn)
        k = math.prod(batch)
        if single:  # every element written by C: no need to clear
            o = _empty(batch + oshape) if odt is None else _empty(batch + oshape, odt)
            outs, c = [o], [k, ffi.new(_SIZE_T) if k > 1 else _NULL, _from_buffer(po, o),
                            e.outs[0].unit if k > 1 else 0]
        else:
            outs, c = outputs(batch, k)
        for a, lead, p, u in zip(given, leads, (p0, p1, p2), units):
            c += (_from_buffer(p, a), u if lead and k > 1 else 0)
        if k:
            rc = loop(*c, tol) if T else loop(*c)
            if rc:
                raise e._error(rc, index_of(batch, c[1][0] if k > 1 else 0),
                               dict(zip((n0, n1, n2), given)))
        if single:
            return outs[0].astype(bool) if form is bool else outs[0]
        return e._form(outs)

    def call(c, tol, o, named):
        """The loop on one element, the error, the result's form."""
        rc = loop(*c, tol) if T else loop(*c)
        if rc:
            raise e._error(rc, None, named)
        if single:
            return o if form is None else form(o)
        res = [x if f is None else f(x) for x, f in zip(o, forms)]
        return tuple(res) if result is None else result(*res)

    def t0():
        if single:
            _o = _empty(oshape) if odt is None else _empty(oshape, odt)
            return call((1, _NULL, _from_buffer(po, _o), 0), 0.0, _o, {})
        _o, _c = outputs((), 1)
        return call(_c, 0.0, _o, {})

    def t1(a, tol=0.0):
        if type(a) is not _ndarray or a.dtype is not F64 or not a.flags.c_contiguous:
            a = real(a, fn, n0)
        if a.shape != s0:
            return stack((a,), tol if T else 0.0)
        if T and (type(tol) is not float or not 0.0 <= tol < _INF):
            tol = check_tol(tol, fn)
        if single:
            _o = _empty(oshape) if odt is None else _empty(oshape, odt)
            _c = (1, _NULL, _from_buffer(po, _o), 0, _from_buffer(p0, a), 0)
            _rc = loop(*_c, tol) if T else loop(*_c)
            if _rc:
                raise e._error(_rc, None, {n0: a})
            return _o if form is None else form(_o)
        else:
            _o, _c = outputs((), 1)
            _c += (_from_buffer(p0, a), 0)
        return call(_c, tol if T else 0.0, _o, {n0: a})

    def t2(a, b, tol=0.0):
        if type(a) is not _ndarray or a.dtype is not F64 or not a.flags.c_contiguous:
            a = real(a, fn, n0)
        if type(b) is not _ndarray or b.dtype is not F64 or not b.flags.c_contiguous:
            b = real(b, fn, n1)
        if a.shape != s0 or b.shape != s1:
            return stack((a, b), tol if T else 0.0)
        if T and (type(tol) is not float or not 0.0 <= tol < _INF):
            tol = check_tol(tol, fn)
        if single:
            _o = _empty(oshape) if odt is None else _empty(oshape, odt)
            _c = (1, _NULL, _from_buffer(po, _o), 0, _from_buffer(p0, a), 0, _from_buffer(p1, b), 0)
            _rc = loop(*_c, tol) if T else loop(*_c)
            if _rc:
                raise e._error(_rc, None, {n0: a, n1: b})
            return _o if form is None else form(_o)
        else:
            _o, _c = outputs((), 1)
            _c += (_from_buffer(p0, a), 0, _from_buffer(p1, b), 0)
        return call(_c, tol if T else 0.0, _o, {n0: a, n1: b})

    def t3(a, b, c, tol=0.0):
        if type(a) is not _ndarray or a.dtype is not F64 or not a.flags.c_contiguous:
            a = real(a, fn, n0)
        if type(b) is not _ndarray or b.dtype is not F64 or not b.flags.c_contiguous:
            b = real(b, fn, n1)
        if type(c) is not _ndarray or c.dtype is not F64 or not c.flags.c_contiguous:
            c = real(c, fn, n2)
        if a.shape != s0 or b.shape != s1 or c.shape != s2:
            return stack((a, b, c), tol if T else 0.0)
        if T and (type(tol) is not float or not 0.0 <= tol < _INF):
            tol = check_tol(tol, fn)
        if single:
            _o = _empty(oshape) if odt is None else _empty(oshape, odt)
            _c = (1, _NULL, _from_buffer(po, _o), 0)
        else:
            _o, _c = outputs((), 1)
        _c += (_from_buffer(p0, a), 0, _from_buffer(p1, b), 0, _from_buffer(p2, c), 0)
        return call(_c, tol if T else 0.0, _o, {n0: a, n1: b, n2: c})

    return (t0, t1, t2, t3)[len(arrays)]


def entry(cname: str, shapes: Optional[dict] = None,
          outs: Tuple = (), forms: Tuple = (), ranges: Optional[dict] = None,
          result: Optional[Callable] = None, convert: Optional[dict] = None,
          defaults_to: Optional[dict] = None, name: Optional[str] = None,
          labels: Optional[dict] = None, reroute: Optional[Tuple] = None) -> Callable:
    """The decorator of a table function (see the module docstring):
    ``shapes`` the core shapes of array arguments by name, ``outs`` those
    of the outputs in order (None: the default), ``forms`` the scalar form
    of each output (bool, an enum class), ``ranges`` the (lo, hi) of int
    arguments, ``result`` a function of the outputs giving the result,
    ``convert`` a function of an argument's float64 array (after the
    checks of real()), ``defaults_to`` the argument whose array an
    argument given as None takes, ``name`` the name errors use, ``labels``
    the names errors give arguments (default: the parameter's, "H" for h),
    ``reroute`` (name, last dimension, function): the function that takes
    the call when that argument's last dimension is that one instead of its
    core shape's (map_point's inhomogeneous points)."""
    def make(stub: Callable) -> Callable:
        e = Entry(stub, cname, shapes or {}, outs, forms, ranges or {}, result,
                  convert or {}, defaults_to or {}, name, labels or {}, reroute)
        code = stub.__code__
        t = _unrolled(e) or _templates(e.__call__)[code.co_argcount]
        n = code.co_argcount
        names = dict(co_varnames=code.co_varnames[:n] + t.__code__.co_varnames[n:],
                     co_name=code.co_name, co_argcount=n, co_nlocals=t.__code__.co_nlocals)
        if hasattr(code, "co_qualname"):  # CPython >= 3.11
            names["co_qualname"] = code.co_qualname
        f = types.FunctionType(t.__code__.replace(**names), t.__globals__, stub.__name__,
                               stub.__defaults__, t.__closure__)
        for attr in ("__doc__", "__module__", "__qualname__", "__annotations__"):
            setattr(f, attr, getattr(stub, attr))
        f.__wrapped__ = stub  # inspect.signature and typing.get_type_hints read the stub
        assert len(set(f.__code__.co_varnames)) == len(f.__code__.co_varnames), stub.__name__
        f.entry, e.function = e, f
        TABLE[stub.__name__] = e
        return f
    return make


def homogeneous(n: int) -> Callable[[np.ndarray], np.ndarray]:
    """The converter of n points given (n, 2) or homogeneous (n, 3)."""
    def h(a: np.ndarray) -> np.ndarray:
        if a.ndim >= 2 and a.shape[-2:] == (n, 2):
            return np.concatenate([a, np.ones(a.shape[:-1] + (1,))], axis=-1)
        return a
    return h

