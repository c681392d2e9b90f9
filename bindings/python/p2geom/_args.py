"""The arguments of the point-set, estimation and image functions: sizes,
point sets, homographies, numbers, flags and names, each refused with a
message naming the function, the argument and the rule.  Private; the
public part is :class:`Size`.

The rules, the same for every function that uses them:

* a point set is (n, c), one point (c,), or OpenCV's (n, 1, c) layout
  (``cv2.findContours``, ``cv2.goodFeaturesToTrack``, ``cv2.HoughLinesP``);
  a masked array is refused (its mask would be dropped silently);
* an H for mapping or warping is 3 × 3, or a 2 × 3 affinity
  (``cv2.warpAffine``'s), which is [[A], [0, 0, 1]];
* a number is a real number (int, float, numpy's), never a bool, a string
  or a complex; an int beyond the doubles is infinite, then out of range;
* an integer (a size, a count, an index) is never truncated: 2.0 is 2,
  2.5, "2" and True are refused;
* a flag is a bool.
"""
from __future__ import annotations

import math
import numbers
from typing import Any, Dict, NamedTuple, Optional, Tuple

import numpy as np

from . import _core
from ._core import InvalidArgument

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


_MASKED = np.ma.MaskedArray
_NDARRAY = np.ndarray


def refuse_masked(x: Any, fn: str, name: str) -> None:
    if type(x) is not _NDARRAY and isinstance(x, _MASKED):
        raise TypeError(f"{fn}: {name} must not be a masked array (its mask would be "
                        "dropped); pass x[~x.mask] or x.filled(...)")


def array(x: Any, fn: str, name: str) -> np.ndarray:
    """x as a C-contiguous float64 array of real numbers (_core.real_array),
    masked arrays refused."""
    if type(x) is not _NDARRAY and isinstance(x, _MASKED):
        refuse_masked(x, fn, name)
    return _core.real_array(x, fn, name)


def points(x: Any, fn: str, name: str, cols: int = 2) -> np.ndarray:
    """An (n, cols) point set, C-contiguous float64: (n, cols), one point
    (cols,) or OpenCV's (n, 1, cols)."""
    a = array(x, fn, name)
    if a.ndim == 1 and a.shape[0] == cols:
        return a.reshape(1, cols)
    if a.ndim == 3 and a.shape[1] == 1 and a.shape[2] == cols:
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


_AFFINE_ROW = np.array([0.0, 0.0, 1.0])


def homography(h: Any, fn: str, name: str = "H", stack: bool = False) -> np.ndarray:
    """A 3 × 3 H (or, with stack, a (..., 3, 3) stack), C-contiguous
    float64; a 2 × 3 affinity (..., 2, 3) is completed with the row
    (0, 0, 1)."""
    a = array(h, fn, name)
    if a.ndim >= 2 and a.shape[-2:] == (2, 3) and (stack or a.ndim == 2):
        row = np.broadcast_to(_AFFINE_ROW, a.shape[:-2] + (1, 3))
        a = np.ascontiguousarray(np.concatenate((a, row), axis=-2))
    if a.shape[-2:] != (3, 3) or (a.ndim != 2 and not stack) or a.ndim < 2:
        want = "(..., 3, 3) or (..., 2, 3)" if stack else "(3, 3) or (2, 3)"
        raise InvalidArgument(f"{fn}: {name} must have shape {want}, not {a.shape}")
    return a


def number(v: Any, fn: str, name: str, lo: float = -math.inf, hi: float = math.inf,
           open_lo: bool = False, finite: bool = True) -> float:
    """A real number in [lo, hi] ((lo, hi] with open_lo); NaN and the
    infinities refused unless finite=False (then the C function says
    P2_ENONFINITE of them); an int beyond the doubles is refused."""
    if isinstance(v, np.ndarray) and v.ndim == 0 and v.dtype.kind in "fiu":
        v = v[()]
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
        raise TypeError(f"{fn}: {name} must be a real number, not {type(v).__name__}")
    try:
        t = float(v)
    except OverflowError:  # an int beyond the doubles
        raise InvalidArgument(f"{fn}: {name} = an integer of {int(v).bit_length()} bits, "
                              "beyond the range of a double") from None
    if not math.isfinite(t):
        if finite:
            raise InvalidArgument(f"{fn}: {name} must be a finite number, not {v!r}")
        return t
    if not ((lo < t if open_lo else lo <= t) and t <= hi):
        if hi == math.inf:
            rng = f"> {lo:g}" if open_lo else f">= {lo:g}"
        else:
            rng = f"in {'(' if open_lo else '['}{lo:g}, {hi:g}]"
        raise InvalidArgument(f"{fn}: {name} must be a finite number {rng}, not {v!r}")
    return t


def integer(v: Any, fn: str, name: str, lo: int, hi: int) -> int:
    """An integer in [lo, hi], never truncated (_core.integer); a 0-d
    integer array is its value."""
    if isinstance(v, np.ndarray) and v.ndim == 0 and v.dtype.kind in "fiu":
        v = v[()]
    return _core.integer(v, fn, name, lo, hi)


def flag(v: Any, fn: str, name: str) -> bool:
    """A bool (or the integer 0 or 1): never the truth of a string or an
    array."""
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, numbers.Integral) and v in (0, 1):
        return bool(v)
    raise TypeError(f"{fn}: {name} must be True or False, not {v!r}")


def choice(v: Any, table: Dict[str, int], fn: str, name: str) -> int:
    """The value of one of the names of table."""
    if isinstance(v, str) and v in table:
        return table[v]
    raise InvalidArgument(f"{fn}: {name} must be one of {sorted(table)}, not {v!r}")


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


def fail(fn: str, rc: int, rules: Optional[Dict[type, str]] = None,
         arrays: Optional[Dict[str, Any]] = None):
    """The exception of a C status, naming fn and the rule (_core.error)."""
    return _core.error(fn, rc, rules, None, arrays)
