"""Points and lines (incidence.c) and applying a homography (map.c).

Points and lines are homogeneous 3-vectors; ``tol`` is the relative,
scale-invariant tolerance of the C function named in each docstring (see its
man page).  A point is ideal, and a line is the line at infinity, when
``|x3| <= tol·max(|x1|, |x2|)``, resp. ``max(|a|, |b|) <= tol·|c|``.
"""
from __future__ import annotations

import math
from typing import Any, Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _fast
from ._core import (DEFAULT_TOL, Degenerate, check, ffi, lib, mat3_in, mat3_out,
                    points, ptr, vec3_in, vec3_out)
from ._fast import MAT3, VEC3

__all__ = ["join", "meet", "point_normalize", "line_normalize", "point_is_ideal",
           "line_at_infinity", "incident", "collinear", "concurrent", "point_line_distance",
           "line_angle", "line_direction", "line_parallel_through",
           "line_perpendicular_through", "map_point", "map_line", "map_conic",
           "map_dual_conic", "map_points", "map_points_h"]


def _vec_op(fn, *vectors: ArrayLike, names: Tuple[str, ...], tol: Optional[float] = None) -> np.ndarray:
    keep = [vec3_in(v, n) for v, n in zip(vectors, names)]
    out, po = vec3_out()
    args = [po] + [p for _, p in keep]
    if tol is not None:
        args.append(tol)
    check(fn(*args))
    return out


def _flag_op(fn, *vectors: ArrayLike, names: Tuple[str, ...], tol: float) -> bool:
    keep = [vec3_in(v, n) for v, n in zip(vectors, names)]
    flag = ffi.new("int *")
    check(fn(flag, *[p for _, p in keep], tol))
    return bool(flag[0])


def _scalar_op(fn, *vectors: ArrayLike, names: Tuple[str, ...], tol: float) -> float:
    keep = [vec3_in(v, n) for v, n in zip(vectors, names)]
    r = ffi.new("double *")
    check(fn(r, *[p for _, p in keep], tol))
    return r[0]


@_fast.binary(lib.p2_join, lib.p2py_join_stack, VEC3, VEC3, VEC3,
              {Degenerate: "x and y coincide (|x × y| <= tol·|x|·|y|)"})
def join(x: ArrayLike, y: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """The line x × y through two points, (..., 3) stacks broadcast; raises
    Degenerate when |x × y| <= tol·|x|·|y| (the points coincide) (p2_join)."""


@_fast.binary(lib.p2_meet, lib.p2py_meet_stack, VEC3, VEC3, VEC3,
              {Degenerate: "l and m coincide (|l × m| <= tol·|l|·|m|)"})
def meet(l: ArrayLike, m: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """The point l × m where two lines meet (ideal for parallel lines),
    (..., 3) stacks broadcast; raises Degenerate when the lines coincide
    (p2_meet)."""


@_fast.direct_first(lib.p2_point_normalize, 1)
def point_normalize(x: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """(x1/x3, x2/x3, 1); raises IdealPoint for an ideal x
    (p2_point_normalize)."""
    return _vec_op(lib.p2_point_normalize, x, names=("x",), tol=tol)


@_fast.direct_first(lib.p2_line_normalize, 1)
def line_normalize(l: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """l/√(a² + b²), the orientation kept; raises IdealPoint for the line at
    infinity (p2_line_normalize)."""
    return _vec_op(lib.p2_line_normalize, l, names=("l",), tol=tol)


@_fast.direct_first(lib.p2_point_is_ideal, 1)
def point_is_ideal(x: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether |x3| <= tol·max(|x1|, |x2|) (p2_point_is_ideal)."""
    return _flag_op(lib.p2_point_is_ideal, x, names=("x",), tol=tol)


@_fast.direct_first(lib.p2_line_at_infinity, 0, tol=False)
def line_at_infinity() -> np.ndarray:
    """The line at infinity (0, 0, 1) (p2_line_at_infinity)."""
    out, po = vec3_out()
    check(lib.p2_line_at_infinity(po))
    return out


@_fast.direct_first(lib.p2_incident, 2)
def incident(x: ArrayLike, l: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether the point x lies on the line l: |x·l| <= tol·|x|·|l|
    (p2_incident)."""
    return _flag_op(lib.p2_incident, x, l, names=("x", "l"), tol=tol)


@_fast.direct_first(lib.p2_collinear, 3)
def collinear(x: ArrayLike, y: ArrayLike, z: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether three points lie on one line: |det[x y z]| <= tol·|x|·|y|·|z|
    (p2_collinear)."""
    return _flag_op(lib.p2_collinear, x, y, z, names=("x", "y", "z"), tol=tol)


@_fast.direct_first(lib.p2_concurrent, 3)
def concurrent(l: ArrayLike, m: ArrayLike, n: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether three lines pass through one point (p2_concurrent)."""
    return _flag_op(lib.p2_concurrent, l, m, n, names=("l", "m", "n"), tol=tol)


@_fast.direct_first(lib.p2_point_line_distance, 2)
def point_line_distance(x: ArrayLike, l: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The signed distance from a finite point to a finite line, positive on
    the side (a, b) points to (p2_point_line_distance)."""
    return _scalar_op(lib.p2_point_line_distance, x, l, names=("x", "l"), tol=tol)


@_fast.direct_first(lib.p2_line_angle, 2)
def line_angle(l: ArrayLike, m: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The angle in [0, π/2] between two finite lines (p2_line_angle)."""
    return _scalar_op(lib.p2_line_angle, l, m, names=("l", "m"), tol=tol)


@_fast.direct_first(lib.p2_line_direction, 1)
def line_direction(l: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The point at infinity (b, -a, 0) of a finite line (p2_line_direction)."""
    return _vec_op(lib.p2_line_direction, l, names=("l",), tol=tol)


@_fast.direct_first(lib.p2_line_parallel_through, 2)
def line_parallel_through(l: ArrayLike, x: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The line through the finite point x parallel to l, with the normal of l
    (p2_line_parallel_through)."""
    return _vec_op(lib.p2_line_parallel_through, l, x, names=("l", "x"), tol=tol)


@_fast.direct_first(lib.p2_line_perpendicular_through, 2)
def line_perpendicular_through(l: ArrayLike, x: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The line through the finite point x perpendicular to l
    (p2_line_perpendicular_through)."""
    return _vec_op(lib.p2_line_perpendicular_through, l, x, names=("l", "x"), tol=tol)


@_fast.binary(lib.p2_map_point, lib.p2py_map_point_stack, MAT3, VEC3, VEC3,
              {Degenerate: "H·x vanishes: x is in the null space of H"}, name="map_point")
def _map_point_h(H: ArrayLike, x: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """x' = H·x of homogeneous points."""


_MAP_POINT = _map_point_h
_from_buffer = ffi.from_buffer
_MAT3_P, _DOUBLES, _BYTES = ffi.typeof("p2_mat3 *"), ffi.typeof("double[]"), ffi.typeof("unsigned char[]")
_map_points = lib.p2py_map_points
_direct_map_point, _direct_map_points = _fast.direct("p2_map_point"), _fast.direct("p2_map_points")


def map_point(H: ArrayLike, x: ArrayLike, tol: float = DEFAULT_TOL,
              return_ideal: bool = False) -> Any:
    """The image of a point, or of a stack of points, by H or a stack of H's
    (broadcast as numpy.linalg does).

    A homogeneous point, shape (..., 3), gives x' = H·x HZ (2.5), homogeneous,
    as it is computed (no scale chosen); raises Degenerate when H·x
    vanishes, to tol (p2_map_point).  An inhomogeneous point, shape
    (..., 2), gives the inhomogeneous image (x'/w', y'/w') as
    :func:`map_points` does: NaN where the image is at infinity, and
    ``(images, ideal)`` with ``return_ideal=True``.
    """
    if not return_ideal:  # one H and one point, float64 arrays: one C call
        r = _direct_map_point(H, x, tol)
        if r is not None:
            return r
    X = _fast.real_array(x, "map_point", "x")
    if X.ndim >= 1 and X.shape[-1] == 2:
        return _map_points_as_one(H, X, tol, return_ideal)
    y = _MAP_POINT(H, X, tol)
    return (y, _ideal3(y, tol)) if return_ideal else y


def _map_points_as_one(H: ArrayLike, X: np.ndarray, tol: float, return_ideal: bool) -> Any:
    r = map_points(H, X[..., None, :], tol, return_ideal=return_ideal, _fn="map_point")
    if return_ideal:
        return r[0][..., 0, :], r[1][..., 0]
    return r[..., 0, :]


def _ideal3(y: np.ndarray, tol: float) -> np.ndarray:
    """|w| <= tol·max(|u|, |v|): the ideal test of p2_point_is_ideal."""
    return ~(np.abs(y[..., 2]) > tol * np.maximum(np.abs(y[..., 0]), np.abs(y[..., 1])))


@_fast.binary(lib.p2_map_line, lib.p2py_map_line_stack, MAT3, VEC3, VEC3,
              {Degenerate: "H is singular to tol"})
def map_line(H: ArrayLike, l: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """l' = H⁻ᵀ·l HZ (2.6), through the adjugate, (..., 3, 3) and (..., 3)
    stacks broadcast; raises Degenerate for a singular H (p2_map_line)."""


@_fast.binary(lib.p2_map_conic, lib.p2py_map_conic_stack, MAT3, MAT3, MAT3,
              {Degenerate: "H is singular to tol"})
def map_conic(H: ArrayLike, C: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """C' = H⁻ᵀ·C·H⁻¹ (HZ result 2.13), (..., 3, 3) stacks broadcast; raises
    Degenerate for a singular H (p2_map_conic)."""


@_fast.direct_first(lib.p2_map_dual_conic, 2, tol=False)
def map_dual_conic(H: ArrayLike, Cs: ArrayLike) -> np.ndarray:
    """C*' = H·C*·Hᵀ (HZ result 2.14) (p2_map_dual_conic)."""
    h_, ph = mat3_in(H)
    c_, pc = mat3_in(Cs, "Cs")
    out, po = mat3_out()
    check(lib.p2_map_dual_conic(po, ph, pc))
    return out




def map_points(H: ArrayLike, xy: ArrayLike, tol: float = DEFAULT_TOL,
               out: Optional[np.ndarray] = None, return_ideal: bool = False,
               _fn: str = "map_points") -> Any:
    """Map inhomogeneous points, an (..., n, 2) array, by H, an (..., 3, 3)
    array; the stacks broadcast as in numpy.linalg, one call into C for all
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
    if out is None and not return_ideal:  # one H, an (n, 2) float64 array: one C call
        r = _direct_map_points(H, xy, tol)
        if r is not None:
            return r
    fn = _fn
    h = _fast.real_array(H, fn, "H")
    a = _fast.real_array(xy, fn, "xy")
    lh = _fast.core(h, (3, 3), fn, "H")
    la = _fast.core(a, (2,), fn, "xy")
    if not la:  # one point, shape (2,): n = 1
        a, la = a.reshape(1, 2), (1,)
    n, la = la[-1], la[:-1]
    t = _fast.check_tol(tol, fn)
    batch = _fast.broadcast(fn, (("H", lh), ("xy", la)))
    k = math.prod(batch)
    res = _fast.out_array(out, batch + (n, 2), fn, {"xy": a, "H": h}, same_ok=a)
    h2, sh = _fast.stack_operand(h, lh, batch, (3, 3))
    # one H for all (sh = 0): the points of every set are one array; else
    # k sets by k H's; either way the points are there for every set
    a2 = a if la == batch else np.ascontiguousarray(np.broadcast_to(a, batch + (n, 2)))
    flags = np.empty(batch + (n,), dtype=np.bool_) if return_ideal else None
    rc = _map_points(_from_buffer(_DOUBLES, res, require_writable=True),
                     _from_buffer(_BYTES, flags) if flags is not None else ffi.NULL, k,
                     _from_buffer(_MAT3_P, h2), sh, n, _from_buffer(_DOUBLES, a2), t)
    if rc < 0:
        raise _fast.error(fn, int(rc), {Degenerate: "H is zero"}, None, {"H": h, "xy": a})
    return (res, flags) if return_ideal else res


def map_points_h(H: ArrayLike, xyw: ArrayLike,
                 out: Optional[np.ndarray] = None) -> NDArray[np.float64]:
    """Map n homogeneous points, an (n, 3) array, by H: each row x to H·x
    (p2_map_points_h).  Zero-copy for C-contiguous float64 input; ``out``
    receives the images: it may be ``xyw`` itself, but no other array that
    overlaps ``xyw`` or ``H``."""
    h_, ph = mat3_in(H)
    a = points(xyw, 3, "xyw")
    n = a.shape[0]
    res = _fast.out_array(out, (n, 3), "map_points_h", {"xyw": a, "H": h_}, same_ok=a)
    rc = lib.p2_map_points_h(ptr("double *", res), ph, n, ptr("double *", a))
    if rc:
        raise _fast.error("map_points_h", rc, {Degenerate: "H is zero"}, None, {"H": h_, "xyw": a})
    return res
