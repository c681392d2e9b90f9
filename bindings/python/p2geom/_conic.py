"""Conics and dual conics (conic*.c): representation, polarity, duality,
degenerate conics, classification, metric properties, fits, intersections.

A conic is a symmetric 3×3 array C of xᵀCx = 0; only its symmetric part
matters.  Homogeneous results are unit vectors, points with x3 ≥ 0.  The
immutable :class:`Conic` wraps a matrix with all the operations as methods.
"""
from __future__ import annotations

import enum
from typing import Any, Optional, Tuple

import numpy as np

from . import _fast
from ._core import (DEFAULT_TOL, InvalidArgument, array, check, ffi, lib, mat3_in,
                    mat3_out, points, ptr, vec3_in, vec3_out)

__all__ = ["ProjectiveClass", "AffineClass", "Conic",
           "conic_from_coeffs", "conic_to_coeffs", "conic_symmetrize", "conic_eval",
           "conic_contains", "conic_polar", "conic_tangent", "conic_pole", "conic_dual",
           "dual_conic_from_points", "dual_conic_circular_points",
           "conic_through_points", "dual_conic_through_lines", "conic_fit",
           "conic_fit_ellipse", "conic_from_lines", "conic_rank", "conic_split",
           "conic_vertex", "conic_classify", "conic_center", "conic_axes",
           "conic_from_axes", "conic_intersect_line", "conic_is_tangent_line",
           "conic_tangents_from_point", "conic_intersect", "INTERSECT_TOL",
           "conic_parabola", "ellipse_fit", "ellipse_fit_geometric", "circle_fit",
           "circle_fit_geometric", "ellipse_distances", "conic_distance",
           "conic_curvature", "ellipse_bbox", "ellipse_arc_bbox", "harmonic_conjugate", "p1_harmonic_conjugate"]

#: The default tolerance of :func:`conic_intersect`: the degenerate members
#: of the pencil come from the roots of a cubic, and a double root (a
#: tangency) is known to about sqrt(eps) only.
INTERSECT_TOL = 1e-9


class ProjectiveClass(enum.IntEnum):
    """The projective class of a real conic (enum p2_conic_projective_class)."""
    REAL = lib.P2_CONIC_PROJ_REAL
    IMAGINARY = lib.P2_CONIC_PROJ_IMAGINARY
    LINE_PAIR = lib.P2_CONIC_PROJ_LINE_PAIR
    COMPLEX_PAIR = lib.P2_CONIC_PROJ_COMPLEX_PAIR
    REPEATED_LINE = lib.P2_CONIC_PROJ_REPEATED_LINE


class AffineClass(enum.IntEnum):
    """The affine class of a real conic (enum p2_conic_affine_class)."""
    ELLIPSE = lib.P2_CONIC_ELLIPSE
    CIRCLE = lib.P2_CONIC_CIRCLE
    PARABOLA = lib.P2_CONIC_PARABOLA
    HYPERBOLA = lib.P2_CONIC_HYPERBOLA
    IMAGINARY = lib.P2_CONIC_IMAGINARY
    LINES_CROSSING = lib.P2_CONIC_LINES_CROSSING
    LINES_PARALLEL = lib.P2_CONIC_LINES_PARALLEL
    LINE_AND_INFINITY = lib.P2_CONIC_LINE_AND_INFINITY
    COMPLEX_LINES_CROSSING = lib.P2_CONIC_COMPLEX_LINES_CROSSING
    COMPLEX_LINES_PARALLEL = lib.P2_CONIC_COMPLEX_LINES_PARALLEL
    REPEATED_LINE = lib.P2_CONIC_REPEATED_LINE
    REPEATED_INFINITY = lib.P2_CONIC_REPEATED_INFINITY
    IMAGINARY_CIRCLE = lib.P2_CONIC_IMAGINARY_CIRCLE


def _int() -> Any:
    return ffi.new("int *")


def _homogeneous5(x: Any, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.shape == (5, 2):
        a = np.hstack([a, np.ones((5, 1))])
    return array(a, (5, 3), name)


# ---- representation, evaluation, polarity (conic.c) ----------------------

def conic_from_coeffs(coef: Any) -> np.ndarray:
    """C of ax² + bxy + cy² + dx + ey + f = 0 from (a, b, c, d, e, f)
    (p2_conic_from_coeffs)."""
    k = array(coef, (6,), "coef")
    out, po = mat3_out()
    check(lib.p2_conic_from_coeffs(po, ptr("double *", k)))
    return out


def conic_to_coeffs(c: Any) -> np.ndarray:
    """(a, b, c, d, e, f) of a conic matrix, read from its symmetric part
    (p2_conic_to_coeffs)."""
    c_, pc = mat3_in(c, "C")
    out = np.empty(6)
    check(lib.p2_conic_to_coeffs(ptr("double *", out), pc))
    return out


def conic_symmetrize(a: Any) -> np.ndarray:
    """(A + Aᵀ)/2 (p2_conic_symmetrize)."""
    a_, pa = mat3_in(a, "A")
    out, po = mat3_out()
    check(lib.p2_conic_symmetrize(po, pa))
    return out


def conic_eval(c: Any, x: Any) -> float:
    """xᵀCx, unnormalised (p2_conic_eval)."""
    c_, pc = mat3_in(c, "C")
    x_, px = vec3_in(x, "x")
    v = ffi.new("double *")
    check(lib.p2_conic_eval(v, pc, px))
    return v[0]


def conic_contains(c: Any, x: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether |x̂ᵀĈx̂| ≤ tol for the unit representatives of C and x
    (p2_conic_contains)."""
    c_, pc = mat3_in(c, "C")
    x_, px = vec3_in(x, "x")
    on = _int()
    check(lib.p2_conic_contains(on, pc, px, tol))
    return bool(on[0])


def conic_polar(c: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The polar line Cx of a point; Degenerate at a singular point
    (p2_conic_polar)."""
    c_, pc = mat3_in(c, "C")
    x_, px = vec3_in(x, "x")
    out, po = vec3_out()
    check(lib.p2_conic_polar(po, pc, px, tol))
    return out


def conic_tangent(c: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The tangent l = Cx at a point x of C; Degenerate when x is not on C
    (p2_conic_tangent)."""
    c_, pc = mat3_in(c, "C")
    x_, px = vec3_in(x, "x")
    out, po = vec3_out()
    check(lib.p2_conic_tangent(po, pc, px, tol))
    return out


def conic_pole(c: Any, l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The pole C⁻¹l of a line; Degenerate for a degenerate C (p2_conic_pole)."""
    c_, pc = mat3_in(c, "C")
    l_, pl = vec3_in(l, "l")
    out, po = vec3_out()
    check(lib.p2_conic_pole(po, pc, pl, tol))
    return out


def conic_dual(c: Any) -> np.ndarray:
    """The dual conic C* = adj(C), a positive multiple of it (p2_conic_dual)."""
    c_, pc = mat3_in(c, "C")
    out, po = mat3_out()
    check(lib.p2_conic_dual(po, pc))
    return out


def dual_conic_from_points(x: Any, y: Optional[Any] = None) -> np.ndarray:
    """The degenerate dual conic xyᵀ + yxᵀ (2xxᵀ when y is omitted)
    (p2_dual_conic_from_points)."""
    x_, px = vec3_in(x, "x")
    y_, py = vec3_in(x if y is None else y, "y")
    out, po = mat3_out()
    check(lib.p2_dual_conic_from_points(po, px, py))
    return out


def dual_conic_circular_points() -> np.ndarray:
    """C*∞ = diag(1, 1, 0) (p2_dual_conic_circular_points)."""
    out, po = mat3_out()
    check(lib.p2_dual_conic_circular_points(po))
    return out


# ---- through points (conic_fit.c) -----------------------------------------

def conic_through_points(x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The conic through 5 points, (5, 2) or homogeneous (5, 3)
    (p2_conic_through_points)."""
    a = _homogeneous5(x, "x")
    out, po = mat3_out()
    check(lib.p2_conic_through_points(po, ptr("p2_vec3 *", a), tol))
    return out


def dual_conic_through_lines(lines: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The dual conic tangent to 5 lines, (5, 3) (p2_dual_conic_through_lines)."""
    a = array(lines, (5, 3), "lines")
    out, po = mat3_out()
    check(lib.p2_dual_conic_through_lines(po, ptr("p2_vec3 *", a), tol))
    return out


def conic_fit(xy: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The algebraic least-squares conic through n ≥ 5 points (n, 2), with
    Hartley conditioning (p2_conic_fit)."""
    a = points(xy, 2, "xy")
    out, po = mat3_out()
    check(lib.p2_conic_fit(po, a.shape[0], ptr("double *", a), tol))
    return out


def conic_fit_ellipse(xy: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The direct ellipse-specific fit through n ≥ 6 points (n, 2); for n = 5
    the ellipse through them
    (p2_conic_fit_ellipse)."""
    a = points(xy, 2, "xy")
    out, po = mat3_out()
    check(lib.p2_conic_fit_ellipse(po, a.shape[0], ptr("double *", a), tol))
    return out


# ---- degenerate conics (conic_degenerate.c) -------------------------------

def conic_from_lines(l: Any, m: Optional[Any] = None) -> np.ndarray:
    """The line pair lmᵀ + mlᵀ (2llᵀ when m is omitted) (p2_conic_from_lines)."""
    l_, pl = vec3_in(l, "l")
    m_, pm = vec3_in(l if m is None else m, "m")
    out, po = mat3_out()
    check(lib.p2_conic_from_lines(po, pl, pm))
    return out


def conic_rank(c: Any, tol: float = DEFAULT_TOL) -> int:
    """The rank: eigenvalues |λ| ≤ tol·‖C‖_F count as zero (p2_conic_rank)."""
    c_, pc = mat3_in(c, "C")
    r = _int()
    check(lib.p2_conic_rank(r, pc, tol))
    return r[0]


def conic_split(c: Any, tol: float = DEFAULT_TOL) -> Tuple[ProjectiveClass, np.ndarray, np.ndarray]:
    """Split a degenerate conic: (LINE_PAIR, l, m), (COMPLEX_PAIR, a, b) for the
    lines a ± ib, or (REPEATED_LINE, l, l); Degenerate for rank 3
    (p2_conic_split)."""
    c_, pc = mat3_in(c, "C")
    kind = _int()
    l, pl = vec3_out()
    m, pm = vec3_out()
    check(lib.p2_conic_split(kind, pl, pm, pc, tol))
    return ProjectiveClass(kind[0]), l, m


def conic_vertex(c: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The null vector of a rank-2 conic, the meet of its lines (p2_conic_vertex)."""
    c_, pc = mat3_in(c, "C")
    out, po = vec3_out()
    check(lib.p2_conic_vertex(po, pc, tol))
    return out


# ---- classification and metric properties (conic_classify.c) --------------

def conic_classify(c: Any, tol: float = DEFAULT_TOL) -> Tuple[ProjectiveClass, AffineClass]:
    """The projective and affine classes (p2_conic_classify)."""
    c_, pc = mat3_in(c, "C")
    p, a = _int(), _int()
    check(lib.p2_conic_classify(p, a, pc, tol))
    return ProjectiveClass(p[0]), AffineClass(a[0])


def conic_center(c: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The centre, pole of the line at infinity; ideal for a parabola
    (p2_conic_center)."""
    c_, pc = mat3_in(c, "C")
    out, po = vec3_out()
    check(lib.p2_conic_center(po, pc, tol))
    return out


def conic_axes(c: Any, tol: float = DEFAULT_TOL) -> Tuple[AffineClass, np.ndarray]:
    """(kind, [x0, y0, a, b, theta]) of an ellipse, circle or hyperbola;
    IdealPoint for a parabola (p2_conic_axes)."""
    c_, pc = mat3_in(c, "C")
    kind = _int()
    out = np.empty(5)
    check(lib.p2_conic_axes(kind, ptr("double *", out), pc, tol))
    return AffineClass(kind[0]), out


def conic_from_axes(kind: int, params: Any) -> np.ndarray:
    """The conic of [x0, y0, a, b, theta] for kind ELLIPSE, CIRCLE or
    HYPERBOLA (p2_conic_from_axes)."""
    p = array(params, (5,), "params")
    out, po = mat3_out()
    k = _fast.integer(kind, "conic_from_axes", "kind", -2 ** 31, 2 ** 31 - 1)  # not truncated
    check(lib.p2_conic_from_axes(po, k, ptr("double *", p)))
    return out


# ---- intersections (conic_intersect.c) -------------------------------------

def conic_intersect_line(c: Any, l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The 0, 1 (tangency) or 2 real points of C on l, shape (k, 3);
    Degenerate when l is a component of C (p2_conic_intersect_line)."""
    c_, pc = mat3_in(c, "C")
    l_, pl = vec3_in(l, "l")
    out = np.empty((2, 3))
    n = _int()
    check(lib.p2_conic_intersect_line(n, ptr("p2_vec3 *", out), pc, pl, tol))
    return out[:n[0]].copy()


def conic_is_tangent_line(c: Any, l: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether lᵀC*l = 0 to tol (p2_conic_is_tangent_line)."""
    c_, pc = mat3_in(c, "C")
    l_, pl = vec3_in(l, "l")
    t = _int()
    check(lib.p2_conic_is_tangent_line(t, pc, pl, tol))
    return bool(t[0])


def conic_tangents_from_point(c: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The 2 (outside), 1 (on C) or 0 (inside) tangent lines through x,
    shape (k, 3) (p2_conic_tangents_from_point)."""
    c_, pc = mat3_in(c, "C")
    x_, px = vec3_in(x, "x")
    out = np.empty((2, 3))
    n = _int()
    check(lib.p2_conic_tangents_from_point(n, ptr("p2_vec3 *", out), pc, px, tol))
    return out[:n[0]].copy()


def conic_intersect(c1: Any, c2: Any, tol: float = INTERSECT_TOL) -> Tuple[np.ndarray, np.ndarray]:
    """The real intersection points of two conics, (k, 3), and their
    multiplicities, (k,); Degenerate for coincident conics or a common
    component (p2_conic_intersect)."""
    a_, pa = mat3_in(c1, "C1")
    b_, pb = mat3_in(c2, "C2")
    out = np.empty((4, 3))
    mult = ffi.new("int[4]")
    n = _int()
    check(lib.p2_conic_intersect(n, ptr("p2_vec3 *", out), mult, pa, pb, tol))
    k = n[0]
    return out[:k].copy(), np.array([mult[i] for i in range(k)], dtype=np.int64)


# ---- conics from geometry, fits in the data's frame, tools (since 1.1) --------

def _vec2(x: Any, name: str) -> np.ndarray:
    return array(x, (2,), name)


def conic_parabola(vertex: Any, axis: Any, focal: float) -> np.ndarray:
    """The parabola (n.(x - v))² = 4f d.(x - v) of vertex v, axis direction
    d (towards the focus) and focal length f > 0 (p2_conic_parabola)."""
    v = _vec2(vertex, "vertex")
    d = _vec2(axis, "axis")
    out, po = mat3_out()
    check(lib.p2_conic_parabola(po, ptr("double *", v), ptr("double *", d), float(focal)))
    return out


def ellipse_fit(xy: Any, tol: float = DEFAULT_TOL, method: str = "direct"):
    """(x0, y0, a, b, theta) of the ellipse fitted to (n, 2) points, n >= 5,
    computed in the data's conditioned frame (p2_ellipse_fit): ``method``
    "direct" (the direct fit; for n = 5 the ellipse through them) or
    "geometric" (refined on the orthogonal distances,
    p2_ellipse_fit_geometric; then (params, rms) is returned)."""
    a = points(xy, 2, "xy")
    out = np.empty(5)
    if method == "direct":
        check(lib.p2_ellipse_fit(ptr("double *", out), a.shape[0], ptr("double *", a), tol))
        return out
    if method != "geometric":
        raise InvalidArgument(f"method must be 'direct' or 'geometric', not {method!r}")
    rms = ffi.new("double *")
    check(lib.p2_ellipse_fit_geometric(ptr("double *", out), rms, a.shape[0],
                                       ptr("double *", a), tol))
    return out, rms[0]


def ellipse_fit_geometric(xy: Any, tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, float]:
    """The geometric ellipse fit and its rms distance
    (p2_ellipse_fit_geometric)."""
    return ellipse_fit(xy, tol, method="geometric")


def circle_fit(xy: Any, tol: float = DEFAULT_TOL, method: str = "kasa"):
    """(x0, y0, r) of the circle fitted to (n, 2) points, n >= 3: ``method``
    "kasa" (algebraic, p2_circle_fit) or "geometric" (least squares on the
    distances, p2_circle_fit_geometric; then (circle, rms) is returned)."""
    a = points(xy, 2, "xy")
    out = np.empty(3)
    if method == "kasa":
        check(lib.p2_circle_fit(ptr("double *", out), a.shape[0], ptr("double *", a), tol))
        return out
    if method != "geometric":
        raise InvalidArgument(f"method must be 'kasa' or 'geometric', not {method!r}")
    rms = ffi.new("double *")
    check(lib.p2_circle_fit_geometric(ptr("double *", out), rms, a.shape[0],
                                      ptr("double *", a), tol))
    return out, rms[0]


def circle_fit_geometric(xy: Any, tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, float]:
    """The geometric circle fit and its rms distance (p2_circle_fit_geometric)."""
    return circle_fit(xy, tol, method="geometric")


def ellipse_distances(params: Any, xy: Any) -> Tuple[np.ndarray, np.ndarray]:
    """Signed orthogonal distances (n,) of (n, 2) points to the ellipse
    (x0, y0, a, b, theta), negative inside, and the closest points (n, 2)
    (p2_ellipse_distances)."""
    p = array(params, (5,), "params")
    a = points(xy, 2, "xy")
    n = a.shape[0]
    d, foot = np.empty(n), np.empty((n, 2))
    check(lib.p2_ellipse_distances(ptr("double *", d), ptr("double *", foot), n,
                                   ptr("double *", a), ptr("double *", p)))
    return d, foot


def conic_distance(c: Any, xy: Any, tol: float = DEFAULT_TOL) -> Tuple[float, np.ndarray]:
    """The signed orthogonal distance of a point to an ellipse, circle,
    hyperbola or parabola given by its matrix (negative on the side of the
    foci), and the closest point (p2_conic_distance)."""
    c_, pc = mat3_in(c, "C")
    x = _vec2(xy, "xy")
    d = ffi.new("double *")
    foot = np.empty(2)
    check(lib.p2_conic_distance(d, ptr("double *", foot), pc, ptr("double *", x), tol))
    return d[0], foot


def conic_curvature(c: Any, xy: Any, tol: float = DEFAULT_TOL) -> float:
    """The curvature of the conic at a point (of the level set through it),
    measured from the conic's centre (p2_conic_curvature)."""
    c_, pc = mat3_in(c, "C")
    x = _vec2(xy, "xy")
    k = ffi.new("double *")
    check(lib.p2_conic_curvature(k, pc, ptr("double *", x), tol))
    return k[0]


def ellipse_bbox(params: Any) -> np.ndarray:
    """(xmin, ymin, xmax, ymax) of the ellipse (x0, y0, a, b, theta)
    (p2_ellipse_bbox)."""
    p = array(params, (5,), "params")
    out = np.empty(4)
    check(lib.p2_ellipse_bbox(ptr("double *", out), ptr("double *", p)))
    return out


def ellipse_arc_bbox(params: Any, t0: float, t1: float) -> np.ndarray:
    """(xmin, ymin, xmax, ymax) of the arc of the ellipse (x0, y0, a, b,
    theta) for the parameter t from t0 to t1 >= t0 counterclockwise, the
    point (x0, y0) + R(theta) (a cos t, b sin t) (p2_ellipse_arc_bbox)."""
    p = array(params, (5,), "params")
    out = np.empty(4)
    check(lib.p2_ellipse_arc_bbox(ptr("double *", out), ptr("double *", p), float(t0), float(t1)))
    return out


def harmonic_conjugate(a: Any, b: Any, c: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The point d of the line of a, b with (a, b; c, d) = -1, homogeneous
    (p2_harmonic_conjugate)."""
    a_, pa = vec3_in(a, "a")
    b_, pb = vec3_in(b, "b")
    c_, pc = vec3_in(c, "c")
    out, po = vec3_out()
    check(lib.p2_harmonic_conjugate(po, pa, pb, pc, tol))
    return out


def p1_harmonic_conjugate(a: Any, b: Any, c: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The point d of P¹, (x, w), with (a, b; c, d) = -1
    (p2_p1_harmonic_conjugate)."""
    a_, b_, c_ = (_vec2(v, n) for v, n in ((a, "a"), (b, "b"), (c, "c")))
    out = np.empty(2)
    check(lib.p2_p1_harmonic_conjugate(ptr("double *", out), ptr("double *", a_),
                                       ptr("double *", b_), ptr("double *", c_), tol))
    return out


# ---- the class -------------------------------------------------------------

class Conic:
    """An immutable conic xᵀCx = 0 holding its symmetric 3×3 matrix.

    ``Conic(m)`` takes any 3×3 array-like (its symmetric part is kept);
    the class methods build one from coefficients, points, lines or axes.
    """

    __slots__ = ("_m",)

    def __init__(self, matrix: Any):
        m = conic_symmetrize(matrix)
        m.setflags(write=False)
        object.__setattr__(self, "_m", m)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("Conic is immutable")

    # pickle, copy and deepcopy: with __slots__ and a refusing __setattr__
    # the default protocol would restore the state by setattr and fail, so a
    # Conic is rebuilt from its matrix instead.
    def __reduce__(self) -> Tuple[Any, Tuple[np.ndarray]]:
        return (Conic, (np.array(self._m),))

    def __copy__(self) -> "Conic":
        return self  # immutable: a copy is the same value

    def __deepcopy__(self, memo: Any) -> "Conic":
        return self

    # construction
    @classmethod
    def from_coeffs(cls, coef: Any) -> "Conic":
        return cls(conic_from_coeffs(coef))

    @classmethod
    def through_points(cls, x: Any, tol: float = DEFAULT_TOL) -> "Conic":
        return cls(conic_through_points(x, tol))

    @classmethod
    def fit(cls, xy: Any, tol: float = DEFAULT_TOL) -> "Conic":
        return cls(conic_fit(xy, tol))

    @classmethod
    def fit_ellipse(cls, xy: Any, tol: float = DEFAULT_TOL) -> "Conic":
        return cls(conic_fit_ellipse(xy, tol))

    @classmethod
    def from_lines(cls, l: Any, m: Optional[Any] = None) -> "Conic":
        return cls(conic_from_lines(l, m))

    @classmethod
    def from_axes(cls, kind: int, params: Any) -> "Conic":
        return cls(conic_from_axes(kind, params))

    @classmethod
    def parabola(cls, vertex: Any, axis: Any, focal: float) -> "Conic":
        return cls(conic_parabola(vertex, axis, focal))

    @classmethod
    def ellipse(cls, params: Any) -> "Conic":
        """The ellipse (x0, y0, a, b, theta), as from ellipse_fit."""
        p = array(params, (5,), "params")
        kind = AffineClass.CIRCLE if p[2] == p[3] else AffineClass.ELLIPSE
        return cls(conic_from_axes(kind, p))

    @classmethod
    def circle(cls, circle: Any) -> "Conic":
        """The circle (x0, y0, r), as from circle_fit."""
        c = array(circle, (3,), "circle")
        return cls(conic_from_axes(AffineClass.CIRCLE, [c[0], c[1], c[2], c[2], 0.0]))

    def distance(self, xy: Any, tol: float = DEFAULT_TOL) -> Tuple[float, np.ndarray]:
        return conic_distance(self._m, xy, tol)

    def curvature(self, xy: Any, tol: float = DEFAULT_TOL) -> float:
        return conic_curvature(self._m, xy, tol)

    # views
    @property
    def matrix(self) -> np.ndarray:
        """The symmetric matrix (read-only)."""
        return self._m

    @property
    def coeffs(self) -> np.ndarray:
        return conic_to_coeffs(self._m)

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        return np.array(self._m, dtype=dtype)

    def __repr__(self) -> str:
        return f"Conic({self._m.tolist()!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Conic) and bool(np.array_equal(self._m, other._m))

    def __hash__(self) -> int:
        return hash(self._m.tobytes())

    # operations
    def eval(self, x: Any) -> float:
        return conic_eval(self._m, x)

    def contains(self, x: Any, tol: float = DEFAULT_TOL) -> bool:
        return conic_contains(self._m, x, tol)

    def polar(self, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
        return conic_polar(self._m, x, tol)

    def tangent(self, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
        return conic_tangent(self._m, x, tol)

    def pole(self, l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
        return conic_pole(self._m, l, tol)

    def dual(self) -> np.ndarray:
        """C* = adj C, as a matrix (a dual conic is a conic of lines)."""
        return conic_dual(self._m)

    def rank(self, tol: float = DEFAULT_TOL) -> int:
        return conic_rank(self._m, tol)

    def split(self, tol: float = DEFAULT_TOL) -> Tuple[ProjectiveClass, np.ndarray, np.ndarray]:
        return conic_split(self._m, tol)

    def vertex(self, tol: float = DEFAULT_TOL) -> np.ndarray:
        return conic_vertex(self._m, tol)

    def classify(self, tol: float = DEFAULT_TOL) -> Tuple[ProjectiveClass, AffineClass]:
        return conic_classify(self._m, tol)

    def center(self, tol: float = DEFAULT_TOL) -> np.ndarray:
        return conic_center(self._m, tol)

    def axes(self, tol: float = DEFAULT_TOL) -> Tuple[AffineClass, np.ndarray]:
        return conic_axes(self._m, tol)

    def intersect_line(self, l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
        return conic_intersect_line(self._m, l, tol)

    def is_tangent_line(self, l: Any, tol: float = DEFAULT_TOL) -> bool:
        return conic_is_tangent_line(self._m, l, tol)

    def tangents_from_point(self, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
        return conic_tangents_from_point(self._m, x, tol)

    def intersect(self, other: Any, tol: float = INTERSECT_TOL) -> Tuple[np.ndarray, np.ndarray]:
        o = other._m if isinstance(other, Conic) else other
        return conic_intersect(self._m, o, tol)

    def map(self, h: Any, tol: float = DEFAULT_TOL) -> "Conic":
        """The image under x' = Hx: C' = H⁻ᵀ C H⁻¹ (HZ result 2.13); raises
        Degenerate for a singular H (p2_map_conic)."""
        h_, ph = mat3_in(h, "H")
        out, po = mat3_out()
        check(lib.p2_map_conic(po, ph, ptr("p2_mat3 *", self._m), tol))
        return Conic(out)

    def map_dual(self, h: Any) -> np.ndarray:
        """The dual conic of the image, C*' = H C* Hᵀ (HZ result 2.14)
        (p2_map_dual_conic)."""
        h_, ph = mat3_in(h, "H")
        d = conic_dual(self._m)
        out, po = mat3_out()
        check(lib.p2_map_dual_conic(po, ph, ptr("p2_mat3 *", d)))
        return out
