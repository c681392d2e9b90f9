"""Points and lines (incidence.c) and applying a homography (map.c).

Points and lines are homogeneous 3-vectors; ``tol`` is the relative,
scale-invariant tolerance of the C function named in each docstring (see its
man page).  A point is ideal, and a line is the line at infinity, when
``|x3| <= tol·max(|x1|, |x2|)``, resp. ``max(|a|, |b|) <= tol·|c|``.
"""
from __future__ import annotations

from typing import Any, Optional, Tuple

import numpy as np

from ._core import (DEFAULT_TOL, InvalidArgument, check, ffi, lib, mat3_in, mat3_out,
                    points, ptr, vec3_in, vec3_out)

__all__ = ["join", "meet", "point_normalize", "line_normalize", "point_is_ideal",
           "line_at_infinity", "incident", "collinear", "concurrent", "point_line_distance",
           "line_angle", "line_direction", "line_parallel_through",
           "line_perpendicular_through", "map_point", "map_line", "map_conic",
           "map_dual_conic", "map_points", "map_points_h"]


def _vec_op(fn, *vectors: Any, names: Tuple[str, ...], tol: Optional[float] = None) -> np.ndarray:
    keep = [vec3_in(v, n) for v, n in zip(vectors, names)]
    out, po = vec3_out()
    args = [po] + [p for _, p in keep]
    if tol is not None:
        args.append(tol)
    check(fn(*args))
    return out


def _flag_op(fn, *vectors: Any, names: Tuple[str, ...], tol: float) -> bool:
    keep = [vec3_in(v, n) for v, n in zip(vectors, names)]
    flag = ffi.new("int *")
    check(fn(flag, *[p for _, p in keep], tol))
    return bool(flag[0])


def _scalar_op(fn, *vectors: Any, names: Tuple[str, ...], tol: float) -> float:
    keep = [vec3_in(v, n) for v, n in zip(vectors, names)]
    r = ffi.new("double *")
    check(fn(r, *[p for _, p in keep], tol))
    return r[0]


def join(x: Any, y: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The line x × y through two points; raises Degenerate when
    |x × y| <= tol·|x|·|y| (the points coincide) (p2_join)."""
    return _vec_op(lib.p2_join, x, y, names=("x", "y"), tol=tol)


def meet(l: Any, m: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The point l × m where two lines meet (ideal for parallel lines);
    raises Degenerate when the lines coincide (p2_meet)."""
    return _vec_op(lib.p2_meet, l, m, names=("l", "m"), tol=tol)


def point_normalize(x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """(x1/x3, x2/x3, 1); raises IdealPoint for an ideal x
    (p2_point_normalize)."""
    return _vec_op(lib.p2_point_normalize, x, names=("x",), tol=tol)


def line_normalize(l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """l/√(a² + b²), the orientation kept; raises IdealPoint for the line at
    infinity (p2_line_normalize)."""
    return _vec_op(lib.p2_line_normalize, l, names=("l",), tol=tol)


def point_is_ideal(x: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether |x3| <= tol·max(|x1|, |x2|) (p2_point_is_ideal)."""
    return _flag_op(lib.p2_point_is_ideal, x, names=("x",), tol=tol)


def line_at_infinity() -> np.ndarray:
    """The line at infinity (0, 0, 1) (p2_line_at_infinity)."""
    out, po = vec3_out()
    check(lib.p2_line_at_infinity(po))
    return out


def incident(x: Any, l: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether the point x lies on the line l: |x·l| <= tol·|x|·|l|
    (p2_incident)."""
    return _flag_op(lib.p2_incident, x, l, names=("x", "l"), tol=tol)


def collinear(x: Any, y: Any, z: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether three points lie on one line: |det[x y z]| <= tol·|x|·|y|·|z|
    (p2_collinear)."""
    return _flag_op(lib.p2_collinear, x, y, z, names=("x", "y", "z"), tol=tol)


def concurrent(l: Any, m: Any, n: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether three lines pass through one point (p2_concurrent)."""
    return _flag_op(lib.p2_concurrent, l, m, n, names=("l", "m", "n"), tol=tol)


def point_line_distance(x: Any, l: Any, tol: float = DEFAULT_TOL) -> float:
    """The signed distance from a finite point to a finite line, positive on
    the side (a, b) points to (p2_point_line_distance)."""
    return _scalar_op(lib.p2_point_line_distance, x, l, names=("x", "l"), tol=tol)


def line_angle(l: Any, m: Any, tol: float = DEFAULT_TOL) -> float:
    """The angle in [0, π/2] between two finite lines (p2_line_angle)."""
    return _scalar_op(lib.p2_line_angle, l, m, names=("l", "m"), tol=tol)


def line_direction(l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The point at infinity (b, -a, 0) of a finite line (p2_line_direction)."""
    return _vec_op(lib.p2_line_direction, l, names=("l",), tol=tol)


def line_parallel_through(l: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The line through the finite point x parallel to l, with the normal of l
    (p2_line_parallel_through)."""
    return _vec_op(lib.p2_line_parallel_through, l, x, names=("l", "x"), tol=tol)


def line_perpendicular_through(l: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The line through the finite point x perpendicular to l
    (p2_line_perpendicular_through)."""
    return _vec_op(lib.p2_line_perpendicular_through, l, x, names=("l", "x"), tol=tol)


def map_point(H: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """x' = H·x (2.5); raises Degenerate when H·x vanishes, to tol
    (p2_map_point)."""
    h_, ph = mat3_in(H)
    x_, px = vec3_in(x, "x")
    out, po = vec3_out()
    check(lib.p2_map_point(po, ph, px, tol))
    return out


def map_line(H: Any, l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """l' = H⁻ᵀ·l (2.6), through the adjugate; raises Degenerate for a
    singular H (p2_map_line)."""
    h_, ph = mat3_in(H)
    l_, pl = vec3_in(l, "l")
    out, po = vec3_out()
    check(lib.p2_map_line(po, ph, pl, tol))
    return out


def map_conic(H: Any, C: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """C' = H⁻ᵀ·C·H⁻¹ (result 2.13); raises Degenerate for a singular H
    (p2_map_conic)."""
    h_, ph = mat3_in(H)
    c_, pc = mat3_in(C, "C")
    out, po = mat3_out()
    check(lib.p2_map_conic(po, ph, pc, tol))
    return out


def map_dual_conic(H: Any, Cs: Any) -> np.ndarray:
    """C*' = H·C*·Hᵀ (result 2.14) (p2_map_dual_conic)."""
    h_, ph = mat3_in(H)
    c_, pc = mat3_in(Cs, "Cs")
    out, po = mat3_out()
    check(lib.p2_map_dual_conic(po, ph, pc))
    return out


def _out_array(out: Optional[np.ndarray], shape: Tuple[int, int]) -> np.ndarray:
    if out is None:
        return np.empty(shape)
    if (not isinstance(out, np.ndarray) or out.dtype != np.float64 or out.shape != shape
            or not out.flags.c_contiguous or not out.flags.writeable):
        raise InvalidArgument(f"out must be a writeable C-contiguous float64 array of shape {shape}")
    return out


def map_points(H: Any, xy: Any, tol: float = DEFAULT_TOL,
               out: Optional[np.ndarray] = None) -> Tuple[np.ndarray, np.ndarray]:
    """Map n inhomogeneous points, an (n, 2) array, by H (p2_map_points).

    Returns ``(images, ideal)``: the (n, 2) float64 images (x'/w', y'/w'),
    and an (n,) bool array, True where the image is at infinity
    (|w'| <= tol·max(|x'|, |y'|)); those rows of ``images`` are NaN, and
    ``map_points_h`` gives their directions.  ``xy`` is read in place when it
    is a C-contiguous float64 array; ``out`` (which may be ``xy`` itself)
    receives the images without an allocation.  Raises NonFinite for NaN or
    infinity anywhere in ``H`` or ``xy``, before anything is written.
    """
    h_, ph = mat3_in(H)
    a = points(xy, 2, "xy")
    n = a.shape[0]
    res = _out_array(out, (n, 2))
    flags = np.empty(n, dtype=np.uint8)
    n_ideal = ffi.new("size_t *")
    check(lib.p2_map_points(ptr("double *", res), n_ideal, ptr("unsigned char *", flags),
                            ph, n, ptr("double *", a), tol))
    return res, flags.view(np.bool_)


def map_points_h(H: Any, xyw: Any, out: Optional[np.ndarray] = None) -> np.ndarray:
    """Map n homogeneous points, an (n, 3) array, by H: each row x to H·x
    (p2_map_points_h).  Zero-copy for C-contiguous float64 input; ``out``
    (which may be ``xyw`` itself) receives the images."""
    h_, ph = mat3_in(H)
    a = points(xyw, 3, "xyw")
    n = a.shape[0]
    res = _out_array(out, (n, 3))
    check(lib.p2_map_points_h(ptr("double *", res), ph, n, ptr("double *", a)))
    return res
