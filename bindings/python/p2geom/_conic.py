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

from ._core import (CLASSIFY_TOL, DEFAULT_TOL, array, c_enum, choice, error, ffi, lib, points,
                    ptr)
from ._geometry import map_conic, map_dual_conic
from ._table import entry, homogeneous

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

#: The default tolerance of :func:`conic_intersect`, the header's
#: P2_TOL_CLASSIFY: the degenerate members of the pencil come from the roots
#: of a cubic, and a double root (a tangency) is known to about sqrt(eps)
#: only.
INTERSECT_TOL = CLASSIFY_TOL


ProjectiveClass = c_enum(
    enum.IntEnum, "ProjectiveClass",
    """The projective class of a real conic (enum p2_conic_projective_class).""",
    "P2_CONIC_PROJ_", "REAL IMAGINARY LINE_PAIR COMPLEX_PAIR REPEATED_LINE", __name__)


AffineClass = c_enum(enum.IntEnum, "AffineClass",
                     """The affine class of a real conic (enum p2_conic_affine_class).""",
                     "P2_CONIC_", "ELLIPSE CIRCLE PARABOLA HYPERBOLA IMAGINARY LINES_CROSSING "
                     "LINES_PARALLEL LINE_AND_INFINITY COMPLEX_LINES_CROSSING "
                     "COMPLEX_LINES_PARALLEL REPEATED_LINE REPEATED_INFINITY IMAGINARY_CIRCLE", __name__)


_C = {"c": "C"}  # the name errors give a conic matrix argument


def _found(n: Any, pts: np.ndarray, *more: np.ndarray) -> Any:
    """The n points found (of the 2 or 4 C has room for), for one call; for
    a stack, the padded arrays and the counts."""
    if isinstance(n, np.ndarray):
        return (pts,) + more + (n.astype(int),) if more else (pts, n.astype(int))
    if more:
        return (pts[:n].copy(),) + tuple(m[:n].astype(np.int64) for m in more)
    return pts[:n].copy()


# ---- representation, evaluation, polarity (conic.c) ----------------------

@entry("p2_conic_from_coeffs", shapes={"coef": (6,)})
def conic_from_coeffs(coef: Any) -> np.ndarray:
    """C of ax² + bxy + cy² + dx + ey + f = 0 from (a, b, c, d, e, f)
    (p2_conic_from_coeffs)."""


@entry("p2_conic_to_coeffs", outs=((6,),), labels=_C)
def conic_to_coeffs(c: Any) -> np.ndarray:
    """(a, b, c, d, e, f) of a conic matrix, read from its symmetric part
    (p2_conic_to_coeffs)."""


@entry("p2_conic_symmetrize", labels={"a": "A"})
def conic_symmetrize(a: Any) -> np.ndarray:
    """(A + Aᵀ)/2 (p2_conic_symmetrize)."""


@entry("p2_conic_eval", labels=_C)
def conic_eval(c: Any, x: Any) -> float:
    """xᵀCx, unnormalised (p2_conic_eval)."""


@entry("p2_conic_contains", forms=(bool,), labels=_C)
def conic_contains(c: Any, x: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether |x̂ᵀĈx̂| ≤ tol for the unit representatives of C and x
    (p2_conic_contains)."""


@entry("p2_conic_polar", labels=_C)
def conic_polar(c: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The polar line Cx of a point; Degenerate at a singular point
    (p2_conic_polar)."""


@entry("p2_conic_tangent", labels=_C)
def conic_tangent(c: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The tangent l = Cx at a point x of C; Degenerate when x is not on C
    (p2_conic_tangent)."""


@entry("p2_conic_pole", labels=_C)
def conic_pole(c: Any, l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The pole C⁻¹l of a line; Degenerate for a degenerate C (p2_conic_pole)."""


@entry("p2_conic_dual", labels=_C)
def conic_dual(c: Any) -> np.ndarray:
    """The dual conic C* = adj(C), a positive multiple of it (p2_conic_dual)."""


@entry("p2_dual_conic_from_points", defaults_to={"y": "x"})
def dual_conic_from_points(x: Any, y: Optional[Any] = None) -> np.ndarray:
    """The degenerate dual conic xyᵀ + yxᵀ (2xxᵀ when y is omitted)
    (p2_dual_conic_from_points)."""


@entry("p2_dual_conic_circular_points")
def dual_conic_circular_points() -> np.ndarray:
    """C*∞ = diag(1, 1, 0) (p2_dual_conic_circular_points)."""


# ---- through points (conic_fit.c) -----------------------------------------

@entry("p2_conic_through_points", shapes={"x": (5, 3)}, convert={"x": homogeneous(5)})
def conic_through_points(x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The conic through 5 points, (5, 2) or homogeneous (5, 3)
    (p2_conic_through_points)."""


@entry("p2_dual_conic_through_lines", shapes={"lines": (5, 3)})
def dual_conic_through_lines(lines: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The dual conic tangent to 5 lines, (5, 3) (p2_dual_conic_through_lines)."""


def conic_fit(xy: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The algebraic least-squares conic through n ≥ 5 points (n, 2) or
    cv2's (n, 1, 2), with Hartley conditioning (p2_conic_fit)."""
    return _fit_points("conic_fit", lib.p2_conic_fit, (3, 3), xy, tol)


def conic_fit_ellipse(xy: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The direct ellipse-specific fit through n ≥ 6 points (n, 2) or
    (n, 1, 2); for n = 5 the ellipse through them (p2_conic_fit_ellipse)."""
    return _fit_points("conic_fit_ellipse", lib.p2_conic_fit_ellipse, (3, 3), xy, tol)


def _fit_points(fn: str, f: Any, shape: Tuple[int, ...], xy: Any, tol: float, *more: Any) -> Any:
    """f(out, *more outputs, n, xy, tol) of a point set: the output array(s),
    or the exception that names fn, its rule and the argument holding a NaN."""
    from ._core import check_tol
    a = points(xy, fn, "xy", 2)
    t = check_tol(tol, fn)
    out = np.empty(shape)
    extra = [ffi.new("double *") for _ in more]
    rc = f(ffi.from_buffer(ffi.typeof(f).args[0], out, require_writable=True), *extra,
           a.shape[0], ptr("double *", a), t)
    if rc:
        raise error(fn, rc, {"xy": a}, cname=f.__name__)
    return (out, extra[0][0]) if more else out


# ---- degenerate conics (conic_degenerate.c) -------------------------------

@entry("p2_conic_from_lines", defaults_to={"m": "l"})
def conic_from_lines(l: Any, m: Optional[Any] = None) -> np.ndarray:
    """The line pair lmᵀ + mlᵀ (2llᵀ when m is omitted) (p2_conic_from_lines)."""


@entry("p2_conic_rank", labels=_C)
def conic_rank(c: Any, tol: float = DEFAULT_TOL) -> int:
    """The rank: eigenvalues |λ| ≤ tol·‖C‖_F count as zero (p2_conic_rank)."""


@entry("p2_conic_split", forms=(ProjectiveClass,), labels=_C)
def conic_split(c: Any, tol: float = DEFAULT_TOL) -> Tuple[ProjectiveClass, np.ndarray, np.ndarray]:
    """Split a degenerate conic: (LINE_PAIR, l, m), (COMPLEX_PAIR, a, b) for the
    lines a ± ib, or (REPEATED_LINE, l, l); Degenerate for rank 3
    (p2_conic_split)."""


@entry("p2_conic_vertex", labels=_C)
def conic_vertex(c: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The null vector of a rank-2 conic, the meet of its lines (p2_conic_vertex)."""


# ---- classification and metric properties (conic_classify.c) --------------

@entry("p2_conic_classify", forms=(ProjectiveClass, AffineClass), labels=_C)
def conic_classify(c: Any, tol: float = DEFAULT_TOL) -> Tuple[ProjectiveClass, AffineClass]:
    """The projective and affine classes (p2_conic_classify)."""


@entry("p2_conic_center", labels=_C)
def conic_center(c: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The centre, pole of the line at infinity; ideal for a parabola
    (p2_conic_center)."""


@entry("p2_conic_axes", outs=(None, (5,)), forms=(AffineClass,), labels=_C)
def conic_axes(c: Any, tol: float = DEFAULT_TOL) -> Tuple[AffineClass, np.ndarray]:
    """(kind, [x0, y0, a, b, theta]) of an ellipse, circle or hyperbola;
    IdealPoint for a parabola (p2_conic_axes)."""


@entry("p2_conic_from_axes", shapes={"params": (5,)})
def conic_from_axes(kind: int, params: Any) -> np.ndarray:
    """The conic of [x0, y0, a, b, theta] for kind ELLIPSE, CIRCLE or
    HYPERBOLA (p2_conic_from_axes)."""


# ---- intersections (conic_intersect.c) -------------------------------------

@entry("p2_conic_intersect_line", outs=(None, (2, 3)), labels=_C,
       result=lambda n, pts: _found(n, pts))
def conic_intersect_line(c: Any, l: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The 0, 1 (tangency) or 2 real points of C on l, shape (k, 3);
    Degenerate when l is a component of C (p2_conic_intersect_line).  A
    stack gives the (..., 2, 3) points, the unused rows unspecified, and the
    counts (...)."""


@entry("p2_conic_is_tangent_line", forms=(bool,), labels=_C)
def conic_is_tangent_line(c: Any, l: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether lᵀC*l = 0 to tol (p2_conic_is_tangent_line)."""


@entry("p2_conic_tangents_from_point", outs=(None, (2, 3)), labels=_C,
       result=lambda n, lines: _found(n, lines))
def conic_tangents_from_point(c: Any, x: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The 2 (outside), 1 (on C) or 0 (inside) tangent lines through x,
    shape (k, 3) (p2_conic_tangents_from_point).  A stack gives the
    (..., 2, 3) lines and the counts (...)."""


@entry("p2_conic_intersect", outs=(None, (4, 3), (4,)), labels={"c1": "C1", "c2": "C2"},
       result=lambda n, pts, mult: _found(n, pts, mult))
def conic_intersect(c1: Any, c2: Any, tol: float = INTERSECT_TOL) -> Tuple[np.ndarray, np.ndarray]:
    """The real intersection points of two conics, (k, 3), and their
    multiplicities, (k,); Degenerate for coincident conics or a common
    component (p2_conic_intersect).  A stack gives the (..., 4, 3) points,
    the (..., 4) multiplicities and the counts (...)."""


# ---- conics from geometry, fits in the data's frame, tools (since 1.1) --------

@entry("p2_conic_parabola", shapes={"vertex": (2,), "axis": (2,)})
def conic_parabola(vertex: Any, axis: Any, focal: float) -> np.ndarray:
    """The parabola (n.(x - v))² = 4f d.(x - v) of vertex v, axis direction
    d (towards the focus) and focal length f > 0 (p2_conic_parabola)."""


_ELLIPSE_FITS = {"direct": lib.p2_ellipse_fit, "geometric": lib.p2_ellipse_fit_geometric}
_CIRCLE_FITS = {"kasa": lib.p2_circle_fit, "geometric": lib.p2_circle_fit_geometric}


def ellipse_fit(xy: Any, tol: float = DEFAULT_TOL, method: str = "direct"):
    """(x0, y0, a, b, theta) of the ellipse fitted to (n, 2) points, n >= 5,
    computed in the data's conditioned frame (p2_ellipse_fit): ``method``
    "direct" (the direct fit; for n = 5 the ellipse through them) or
    "geometric" (refined on the orthogonal distances,
    p2_ellipse_fit_geometric; then (params, rms) is returned)."""
    f = choice(method, _ELLIPSE_FITS, "ellipse_fit", "method")
    return _fit_points("ellipse_fit", f, (5,), xy, tol, *(("rms",) if method != "direct" else ()))


def ellipse_fit_geometric(xy: Any, tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, float]:
    """The geometric ellipse fit and its rms distance
    (p2_ellipse_fit_geometric)."""
    return ellipse_fit(xy, tol, method="geometric")


def circle_fit(xy: Any, tol: float = DEFAULT_TOL, method: str = "kasa"):
    """(x0, y0, r) of the circle fitted to (n, 2) points, n >= 3: ``method``
    "kasa" (algebraic, p2_circle_fit) or "geometric" (least squares on the
    distances, p2_circle_fit_geometric; then (circle, rms) is returned)."""
    f = choice(method, _CIRCLE_FITS, "circle_fit", "method")
    return _fit_points("circle_fit", f, (3,), xy, tol, *(("rms",) if method != "kasa" else ()))


def circle_fit_geometric(xy: Any, tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, float]:
    """The geometric circle fit and its rms distance (p2_circle_fit_geometric)."""
    return circle_fit(xy, tol, method="geometric")


def ellipse_distances(params: Any, xy: Any) -> Tuple[np.ndarray, np.ndarray]:
    """Signed orthogonal distances (n,) of (n, 2) points to the ellipse
    (x0, y0, a, b, theta), negative inside, and the closest points (n, 2)
    (p2_ellipse_distances)."""
    p = array(params, "ellipse_distances", "params", (5,))
    a = points(xy, "ellipse_distances", "xy", 2)
    n = a.shape[0]
    d, foot = np.empty(n), np.empty((n, 2))
    rc = lib.p2_ellipse_distances(ptr("double *", d), ptr("double *", foot), n,
                                  ptr("double *", a), ptr("double *", p))
    if rc:
        raise error("ellipse_distances", rc, {"params": p, "xy": a})
    return d, foot


@entry("p2_conic_distance", shapes={"xy": (2,)}, outs=(None, (2,)), labels=_C)
def conic_distance(c: Any, xy: Any, tol: float = DEFAULT_TOL) -> Tuple[float, np.ndarray]:
    """The signed orthogonal distance of a point to an ellipse, circle,
    hyperbola or parabola given by its matrix (negative on the side of the
    foci), and the closest point (p2_conic_distance)."""


@entry("p2_conic_curvature", shapes={"xy": (2,)}, labels=_C)
def conic_curvature(c: Any, xy: Any, tol: float = DEFAULT_TOL) -> float:
    """The curvature of the conic at a point (of the level set through it),
    measured from the conic's centre (p2_conic_curvature)."""


@entry("p2_ellipse_bbox", shapes={"params": (5,)}, outs=((4,),))
def ellipse_bbox(params: Any) -> np.ndarray:
    """(xmin, ymin, xmax, ymax) of the ellipse (x0, y0, a, b, theta)
    (p2_ellipse_bbox)."""


@entry("p2_ellipse_arc_bbox", shapes={"params": (5,)}, outs=((4,),))
def ellipse_arc_bbox(params: Any, t0: float, t1: float) -> np.ndarray:
    """(xmin, ymin, xmax, ymax) of the arc of the ellipse (x0, y0, a, b,
    theta) for the parameter t from t0 to t1 >= t0 counterclockwise, the
    point (x0, y0) + R(theta) (a cos t, b sin t) (p2_ellipse_arc_bbox)."""


@entry("p2_harmonic_conjugate")
def harmonic_conjugate(a: Any, b: Any, c: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The point d of the line of a, b with (a, b; c, d) = -1, homogeneous
    (p2_harmonic_conjugate)."""


@entry("p2_p1_harmonic_conjugate", shapes={"a": (2,), "b": (2,), "c": (2,)}, outs=((2,),))
def p1_harmonic_conjugate(a: Any, b: Any, c: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The point d of P¹, (x, w), with (a, b; c, d) = -1
    (p2_p1_harmonic_conjugate)."""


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
        p = array(params, "Conic.ellipse", "params", (5,))
        kind = AffineClass.CIRCLE if p[2] == p[3] else AffineClass.ELLIPSE
        return cls(conic_from_axes(kind, p))

    @classmethod
    def circle(cls, circle: Any) -> "Conic":
        """The circle (x0, y0, r), as from circle_fit."""
        c = array(circle, "Conic.circle", "circle", (3,))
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
        return Conic(map_conic(h, self._m, tol))

    def map_dual(self, h: Any) -> np.ndarray:
        """The dual conic of the image, C*' = H C* Hᵀ (HZ result 2.14)
        (p2_map_dual_conic)."""
        return map_dual_conic(h, conic_dual(self._m))
