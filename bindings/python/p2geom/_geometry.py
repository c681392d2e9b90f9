"""Points and lines (incidence.c) and applying a homography (map.c).

Points and lines are homogeneous 3-vectors; ``tol`` is the relative,
scale-invariant tolerance of the C function named in each docstring (see its
man page).  A point is ideal, and a line is the line at infinity, when
``|x3| <= tol·max(|x1|, |x2|)``, resp. ``max(|a|, |b|) <= tol·|c|``.
"""
from __future__ import annotations

import math
from typing import Any, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._core import DEFAULT_TOL, F64, affine_as_h, ffi, lib, points, ptr
from ._table import entry

__all__ = ["join", "meet", "point_normalize", "line_normalize", "point_is_ideal",
           "line_at_infinity", "incident", "collinear", "concurrent", "point_line_distance",
           "line_angle", "line_direction", "line_parallel_through",
           "line_perpendicular_through", "map_point", "map_line", "map_conic",
           "map_dual_conic", "map_points", "map_points_h", "map_points_flagged",
           "POINT_FINITE", "POINT_IDEAL", "POINT_NONFINITE"]

_AFFINE_OK = {"H": affine_as_h}  # a (2, 3) affine [A t] is H = [A t; 0 0 1]


@entry("p2_join")
def join(x: ArrayLike, y: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """The line x × y through two points, (..., 3) stacks broadcast; raises
    Degenerate when |x × y| <= tol·|x|·|y| (the points coincide) (p2_join)."""


@entry("p2_meet")
def meet(l: ArrayLike, m: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """The point l × m where two lines meet (ideal for parallel lines),
    (..., 3) stacks broadcast; raises Degenerate when the lines coincide
    (p2_meet)."""


@entry("p2_point_normalize")
def point_normalize(x: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """(x1/x3, x2/x3, 1); raises IdealPoint for an ideal x
    (p2_point_normalize)."""


@entry("p2_line_normalize")
def line_normalize(l: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """l/√(a² + b²), the orientation kept; raises IdealPoint for the line at
    infinity (p2_line_normalize)."""


@entry("p2_point_is_ideal", forms=(bool,))
def point_is_ideal(x: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether |x3| <= tol·max(|x1|, |x2|) (p2_point_is_ideal)."""


@entry("p2_line_at_infinity")
def line_at_infinity() -> np.ndarray:
    """The line at infinity (0, 0, 1) (p2_line_at_infinity)."""


@entry("p2_incident", forms=(bool,))
def incident(x: ArrayLike, l: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether the point x lies on the line l: |x·l| <= tol·|x|·|l|
    (p2_incident)."""


@entry("p2_collinear", forms=(bool,))
def collinear(x: ArrayLike, y: ArrayLike, z: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether three points lie on one line: |det[x y z]| <= tol·|x|·|y|·|z|
    (p2_collinear)."""


@entry("p2_concurrent", forms=(bool,))
def concurrent(l: ArrayLike, m: ArrayLike, n: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether three lines pass through one point (p2_concurrent)."""


@entry("p2_point_line_distance")
def point_line_distance(x: ArrayLike, l: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The signed distance from a finite point to a finite line, positive on
    the side (a, b) points to (p2_point_line_distance)."""


@entry("p2_line_angle")
def line_angle(l: ArrayLike, m: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The angle in [0, π/2] between two finite lines (p2_line_angle)."""


@entry("p2_line_direction")
def line_direction(l: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The point at infinity (b, -a, 0) of a finite line (p2_line_direction)."""


@entry("p2_line_parallel_through")
def line_parallel_through(l: ArrayLike, x: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The line through the finite point x parallel to l, with the normal of l
    (p2_line_parallel_through)."""


@entry("p2_line_perpendicular_through")
def line_perpendicular_through(l: ArrayLike, x: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The line through the finite point x perpendicular to l
    (p2_line_perpendicular_through)."""


def _inhomogeneous(H: ArrayLike, x: ArrayLike, tol: float) -> np.ndarray:
    """map_point of (..., 2) points: map_points of one point each."""
    X = _core.real(x, "map_point", "x")
    return map_points(H, X.reshape(X.shape[:-1] + (1, 2)), tol, _fn="map_point")[..., 0, :]


@entry("p2_map_point",
       convert=_AFFINE_OK, name="map_point", reroute=("x", (2,), _inhomogeneous))
def _map_point_h(H: ArrayLike, x: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """x' = H·x of homogeneous points."""


_from_buffer = ffi.from_buffer
_MAT3_P, _DOUBLES, _BYTES = ffi.typeof("p2_mat3 *"), ffi.typeof("double[]"), ffi.typeof("unsigned char[]")
_map_points = lib.p2py_map_points
_NULL, _INF, _empty, _ndarray, _M3 = ffi.NULL, math.inf, np.empty, np.ndarray, (3, 3)
_V2, _ONE = (2,), (1, 2)


def map_point(H: ArrayLike, x: ArrayLike, tol: float = DEFAULT_TOL,
              return_ideal: bool = False) -> Any:
    """The image of a point, or of a stack of points, by H or a stack of H's
    (broadcast as numpy.linalg does); H may be a (2, 3) affine matrix
    [A t], taken as [A t; 0 0 1].

    A homogeneous point, shape (..., 3), gives x' = H·x HZ (2.5), homogeneous,
    as it is computed (no scale chosen); raises Degenerate when H·x
    vanishes, to tol (p2_map_point).  An inhomogeneous point, shape
    (..., 2), gives the inhomogeneous image (x'/w', y'/w') as
    :func:`map_points` does: NaN where the image is at infinity, and
    ``(images, ideal)`` with ``return_ideal=True``.
    """
    if return_ideal is False:  # x (..., 2) goes on to _inhomogeneous
        if type(x) is _ndarray and x.shape == _V2:  # one (x, y): one call of map_points
            return map_points(H, x.reshape(_ONE), tol, _fn="map_point")[..., 0, :]
        return _map_point_h(H, x, tol)
    X = _core.real(x, "map_point", "x")
    if X.ndim and X.shape[-1] == 2:
        return _map_points_as_one(H, X, tol, True)
    y = _map_point_h(H, X, tol)
    return y, _ideal3(y, tol)


def _map_points_as_one(H: ArrayLike, X: np.ndarray, tol: float, return_ideal: bool) -> Any:
    r = map_points(H, X[..., None, :], tol, return_ideal=return_ideal, _fn="map_point")
    if return_ideal:
        return r[0][..., 0, :], r[1][..., 0]
    return r[..., 0, :]


def _ideal3(y: np.ndarray, tol: float) -> np.ndarray:
    """|w| <= tol·max(|u|, |v|): the ideal test of p2_point_is_ideal."""
    return ~(np.abs(y[..., 2]) > tol * np.maximum(np.abs(y[..., 0]), np.abs(y[..., 1])))


@entry("p2_map_line", convert=_AFFINE_OK)
def map_line(H: ArrayLike, l: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """l' = H⁻ᵀ·l HZ (2.6), through the adjugate, (..., 3, 3) and (..., 3)
    stacks broadcast, H (3, 3) or a (2, 3) affine; raises Degenerate for a
    singular H (p2_map_line)."""


@entry("p2_map_conic", convert=_AFFINE_OK)
def map_conic(H: ArrayLike, C: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """C' = H⁻ᵀ·C·H⁻¹ (HZ result 2.13), (..., 3, 3) stacks broadcast, H
    (3, 3) or a (2, 3) affine; raises Degenerate for a singular H
    (p2_map_conic)."""


@entry("p2_map_dual_conic", convert=_AFFINE_OK)
def map_dual_conic(H: ArrayLike, Cs: ArrayLike) -> np.ndarray:
    """C*' = H·C*·Hᵀ (HZ result 2.14), stacks broadcast, H (3, 3) or a
    (2, 3) affine (p2_map_dual_conic)."""


def map_points(H: ArrayLike, xy: ArrayLike, tol: float = DEFAULT_TOL,
               out: Optional[np.ndarray] = None, return_ideal: bool = False,
               _fn: str = "map_points") -> Any:
    """Map inhomogeneous points, an (..., n, 2) array, by H, an (..., 3, 3)
    array or a (..., 2, 3) affine [A t] (taken as [A t; 0 0 1]); the stacks broadcast as in numpy.linalg, one call into C for all
    of them (p2_map_points, p2_map_points_stack).

    Returns the (..., n, 2) float64 images (x'/w', y'/w'), the shape of
    ``cv2.perspectiveTransform``'s answer.  An image at infinity
    (|w'| <= tol·max(|x'|, |y'|)) is a row of NaN, never a huge number;
    ``return_ideal=True`` returns ``(images, ideal)`` with the (..., n) bool
    flags, and :func:`map_points_h` gives the directions.  ``xy`` is read in
    place when it is a C-contiguous float64 array; ``out`` receives the
    images without an allocation: it may be ``xy`` itself, but no other
    array that overlaps ``xy`` or ``H``.  Raises NonFinite for NaN or
    infinity anywhere in ``H`` or ``xy``, before anything is written.
    """
    if (type(H) is _ndarray and type(xy) is _ndarray and out is None and return_ideal is False
            and H.dtype is F64 and xy.dtype is F64 and H.shape == _M3 and xy.ndim == 2
            and xy.shape[1] == 2 and H.flags.c_contiguous and xy.flags.c_contiguous
            and type(tol) is float and 0.0 <= tol < _INF):
        # one H and one set of points of float64, the common call: no checks left
        res = _empty(xy.shape)
        if _map_points(_from_buffer(_DOUBLES, res), _NULL, 1, _from_buffer(_MAT3_P, H), 0,
                       xy.shape[0], _from_buffer(_DOUBLES, xy), tol) >= 0:
            return res
    fn = _fn  # the general path, and the error of a failed call
    h = affine_as_h(_core.real(H, fn, "H"))
    a = _core.real(xy, fn, "xy")
    lh = _core.core(h, (3, 3), fn, "H")
    la = _core.core(a, (2,), fn, "xy")
    if not la:  # one point, shape (2,): n = 1
        a, la = a.reshape(1, 2), (1,)
    n, la = la[-1], la[:-1]
    t = _core.check_tol(tol, fn)
    batch = _core.broadcast(fn, (("H", lh), ("xy", la)))
    k = math.prod(batch)
    res = _core.out_array(out, batch + (n, 2), fn, {"xy": a, "H": h}, same_ok=a)
    h2, sh = _core.stack_operand(h, lh, batch, (3, 3))
    # one H for all (sh = 0): the points of every set are one array; else
    # k sets by k H's; either way the points are there for every set
    a2 = a if la == batch else np.ascontiguousarray(np.broadcast_to(a, batch + (n, 2)))
    flags = np.empty(batch + (n,), dtype=np.bool_) if return_ideal else None
    rc = _map_points(_from_buffer(_DOUBLES, res, require_writable=True),
                     _from_buffer(_BYTES, flags) if flags is not None else ffi.NULL, k,
                     _from_buffer(_MAT3_P, h2), sh, n, _from_buffer(_DOUBLES, a2), t)
    if rc < 0:
        raise _core.error(fn, int(rc), {"H": h, "xy": a}, cname="p2_map_points")
    return (res, flags) if return_ideal else res


def map_points_h(H: ArrayLike, xyw: ArrayLike,
                 out: Optional[np.ndarray] = None) -> NDArray[np.float64]:
    """Map n homogeneous points, an (n, 3) array, by H: each row x to H·x
    (p2_map_points_h); H may be a (2, 3) affine [A t], taken as
    [A t; 0 0 1], and xyw cv2's (n, 1, 3).  Zero-copy for C-contiguous float64 input; ``out``
    receives the images: it may be ``xyw`` itself, but no other array that
    overlaps ``xyw`` or ``H``."""
    h_ = _core.homography(H, "map_points_h")
    ph = ptr("p2_mat3 *", h_)
    a = points(xyw, "map_points_h", "xyw", 3)
    n = a.shape[0]
    res = _core.out_array(out, (n, 3), "map_points_h", {"xyw": a, "H": h_}, same_ok=a)
    rc = lib.p2_map_points_h(ptr("double *", res), ph, n, ptr("double *", a))
    if rc:
        raise _core.error("map_points_h", rc, {"H": h_, "xyw": a})
    return res


#: What :func:`map_points_flagged` says of a point (p2_map_points_flagged).
POINT_FINITE, POINT_IDEAL, POINT_NONFINITE = (
    int(lib.P2_POINT_FINITE), int(lib.P2_POINT_IDEAL), int(lib.P2_POINT_NONFINITE))


def map_points_flagged(H: ArrayLike, xy: ArrayLike, tol: float = DEFAULT_TOL,
                       out: Optional[np.ndarray] = None) -> Tuple[np.ndarray, np.ndarray]:
    """:func:`map_points` in one pass over the points
    (p2_map_points_flagged): a point with a NaN or an infinite coordinate
    is not an error but flagged.  H is (..., 3, 3) or a (..., 2, 3) affine,
    xy (..., n, 2) or cv2's (n, 1, 2); the stacks broadcast.  Returns
    ``(images, flags)``: the (..., n, 2) images, NaN where not finite, and
    (..., n) uint8 flags, :data:`POINT_FINITE` (0), :data:`POINT_IDEAL` (1)
    or :data:`POINT_NONFINITE` (2).  The finite points' images and ideal
    flags are map_points' bit for bit.  Only H is checked first (NonFinite,
    Degenerate when zero), before anything is written."""
    fn = "map_points_flagged"
    h = affine_as_h(_core.real(H, fn, "H"))
    a = _core.real(xy, fn, "xy")
    if a.ndim == 3 and a.shape[1] == 1 and a.shape[2] == 2 and h.ndim == 2:
        a = a.reshape(-1, 2)  # cv2's (n, 1, 2)
    lh = _core.core(h, (3, 3), fn, "H")
    la = _core.core(a, (2,), fn, "xy")
    if not la:
        a, la = a.reshape(1, 2), (1,)
    n, la = la[-1], la[:-1]
    t = _core.check_tol(tol, fn)
    batch = _core.broadcast(fn, (("H", lh), ("xy", la)))
    h2 = np.ascontiguousarray(np.broadcast_to(h, batch + (3, 3))).reshape(-1, 3, 3)
    bad = ~np.isfinite(h2).all(axis=(1, 2)) | ~h2.any(axis=(1, 2))
    if bad.any():  # every H checked before anything is written
        j = int(np.flatnonzero(bad)[0])
        rc = lib.P2_ENONFINITE if not np.isfinite(h2[j]).all() else lib.P2_EDEGENERATE
        raise _core.error(fn, int(rc), {"H": h}, _core.index_of(batch, j))
    res = _core.out_array(out, batch + (n, 2), fn, {"xy": a, "H": h}, same_ok=a)
    a2 = a if la == batch else np.ascontiguousarray(np.broadcast_to(a, batch + (n, 2)))
    r3, a3 = res.reshape(-1, n, 2), a2.reshape(-1, n, 2)
    flags = np.empty(batch + (n,), dtype=np.uint8)
    f2, count = flags.reshape(-1, n), ffi.new("size_t *")
    for j in range(h2.shape[0]):
        rc = lib.p2_map_points_flagged(ptr("double *", r3[j]), count, ptr("unsigned char *", f2[j]),
                                       ptr("p2_mat3 *", h2[j]), n, ptr("double *", a3[j]), t)
        if rc:
            raise _core.error(fn, rc, {"H": h, "xy": a}, _core.index_of(batch, j))
    return res, flags
