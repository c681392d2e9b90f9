"""Status codes as exceptions, and numpy <-> C struct conversions."""
from __future__ import annotations

from typing import Any, Tuple

import numpy as np

from ._p2geom import ffi, lib

#: The tolerance the Python functions use when none is given: a relative,
#: scale-invariant threshold (see each C function's man page).
DEFAULT_TOL = 1e-12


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


class OutOfRange(Error):
    """P2_ERANGE: the answer is beyond what the input's doubles hold (e.g. a
    conic far from the origin whose centred constant cancelled)."""
    code = lib.P2_ERANGE


_BY_CODE = {cls.code: cls for cls in
            (InvalidArgument, NonFinite, Degenerate, IdealPoint, NoConvergence, OutOfMemory,
             OutOfRange)}


def check(rc: int) -> None:
    """Raise the exception of a status code; do nothing for P2_OK."""
    if rc != lib.P2_OK:
        cls = _BY_CODE.get(rc)
        if cls is None:
            raise Error(code=rc)
        raise cls()


def strerror(code: int) -> str:
    """The words for a status code (p2_strerror)."""
    return ffi.string(lib.p2_strerror(int(code))).decode()


def version() -> str:
    """The version of the C library loaded (p2_version)."""
    return ffi.string(lib.p2_version()).decode()


__version__ = version()


_REAL_KINDS = frozenset("fiu")  # float, signed and unsigned integers
_F64 = np.dtype(np.float64)


def real(x: Any, name: str, fn: str = "") -> np.ndarray:
    """x as a C-contiguous float64 array (no copy when it already is one).
    Complex, bool, object, string, bytes, void and date data raise a
    TypeError naming the argument: they are not coordinates, and a cast
    would drop an imaginary part or read True as 1 silently."""
    if type(x) is np.ndarray and x.dtype is _F64 and x.flags.c_contiguous:
        return x
    where = f"{fn}: " if fn else ""
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as e:  # ragged lists, unconvertible objects
        raise TypeError(f"{where}{name} must be an array of real numbers ({e})") from None
    if a.dtype.kind not in _REAL_KINDS:
        raise TypeError(f"{where}{name} must be real numbers (float or int), not {a.dtype} data")
    return np.ascontiguousarray(a, dtype=_F64)


def array(x: Any, shape: Tuple[int, ...], name: str) -> np.ndarray:
    """x as a C-contiguous float64 array of the given shape (no copy when it
    already is one); see real()."""
    a = real(x, name)
    if a.shape != shape:
        raise InvalidArgument(f"{name} must have shape {shape}, not {a.shape}")
    return a


def points(x: Any, cols: int, name: str) -> np.ndarray:
    """x as a C-contiguous float64 (n, cols) array (no copy when it already
    is one); a single point of shape (cols,) is taken as n = 1; see real()."""
    a = real(x, name)
    if a.ndim == 1 and a.shape[0] == cols:
        a = a.reshape(1, cols)
    if a.ndim != 2 or a.shape[1] != cols:
        raise InvalidArgument(f"{name} must have shape (n, {cols}), not {a.shape}")
    return a


def ptr(ctype: str, a: np.ndarray):
    """A C pointer of the given type into the numpy array's own buffer."""
    return ffi.cast(ctype, ffi.from_buffer(a))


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
