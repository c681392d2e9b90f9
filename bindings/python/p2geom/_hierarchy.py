"""The hierarchy of transformations (hierarchy.c, invariant.c, p1.c, decompose.c).

Classification into the groups of HZ table 2.1, their constructors and the
extraction of their parameters, the invariants of the table, the affine
decomposition HZ (2.12), the projective decompositions HZ (2.16) and (2.17), and
the projective line P¹ (HZ §2.5).
"""
from __future__ import annotations

import enum
from typing import Any, NamedTuple, Tuple

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._core import (DEFAULT_TOL, InvalidArgument, array, c_enum, c_int, error, ffi, lib,
                    mat3_out, number, points, ptr)
from ._table import entry, struct_dtype

__all__ = ["Class", "Orientation", "Invariant", "P1Fixed", "Classification", "AffineParts",
           "Decomposition", "classify", "class_dof", "class_name", "invariants_preserved",
           "isometry", "isometry_params", "similarity", "similarity_params", "affine",
           "affine_params", "affine_compose", "affine_decompose", "projective",
           "projective_blocks", "elation", "elation_params", "decompose", "cross_ratio",
           "cross_ratio_lines", "length_ratio", "area_ratio", "angle", "p1_cross_ratio",
           "p1_map", "p1_from_3pt", "p1_fixed_points"]


Class = c_enum(enum.IntEnum, "Class",
               """The groups of HZ table 2.1, smallest first (enum p2_class).""",
               "P2_CLASS_", "EUCLIDEAN ISOMETRY SIMILARITY AFFINE PROJECTIVE", __name__)


Orientation = c_enum(
    enum.IntEnum, "Orientation",
    """Sign of det A for an affine map; UNDEFINED for a projectivity (HZ §2.4.4).""",
    "P2_ORIENTATION_", "REVERSING UNDEFINED PRESERVING", __name__)


Invariant = c_enum(enum.IntFlag, "Invariant",
                   """The invariant properties of HZ table 2.1 (enum p2_invariant).""",
                   "P2_INV_", "CONCURRENCY COLLINEARITY ORDER_OF_CONTACT CROSS_RATIO PARALLELISM "
                   "AREA_RATIO PARALLEL_LENGTH_RATIO CENTROID LINE_AT_INFINITY LENGTH_RATIO "
                   "ANGLE CIRCULAR_POINTS LENGTH AREA", __name__)


P1Fixed = c_enum(enum.IntEnum, "P1Fixed",
                 """What the fixed points of a projectivity of P¹ are (enum p2_p1_fixed).""",
                 "P2_P1_FIXED_", "REAL DOUBLE COMPLEX ALL", __name__)


class Classification(NamedTuple):
    """The result of :func:`classify`."""
    cls: Class
    orientation: Orientation
    dof: int
    invariants: Invariant


class AffineParts(NamedTuple):
    """A = R(θ) R(−φ) diag(λ₁, λ₂) R(φ) and t HZ (2.12): θ in (−π, π], φ in
    [0, π), λ₁ ≥ |λ₂| > 0, λ₂ < 0 exactly when det A < 0."""
    theta: float
    phi: float
    lambda1: float
    lambda2: float
    t: np.ndarray


class Decomposition(NamedTuple):
    """H = scale · hs · ha · hp (order "SAP", 2.16) or scale · hp · ha · hs
    (order "PAS", 2.17); hs = [s R t; 0 1] with R = R(θ) diag(ε, 1),
    ha = [K 0; 0 1], hp = [I 0; vᵀ v33]."""
    order: str
    scale: float
    hs: np.ndarray
    ha: np.ndarray
    hp: np.ndarray
    s: float
    theta: float
    eps: int
    t: np.ndarray
    K: np.ndarray
    v: np.ndarray
    v33: float


# ---- classification -------------------------------------------------------



def _classification(cls: Any, orient: Any) -> Classification:
    if isinstance(cls, np.ndarray):  # a stack: int codes, dof and invariants by table
        dof, inv = _class_tables()
        return Classification(cls.astype(int), orient.astype(int), dof[cls], inv[cls])
    c = Class(cls)
    return Classification(c, Orientation(orient), class_dof(c), invariants_preserved(c))


@entry("p2_classify", result=_classification)
def classify(h: ArrayLike, tol: float = DEFAULT_TOL) -> Classification:
    """The smallest group of HZ table 2.1 containing H, with its orientation,
    dof and preserved invariants; the same for H and k·H, k ≠ 0; raises
    Degenerate for a singular H (p2_classify).

    A (..., 3, 3) stack gives a Classification of arrays of the stack's
    shape (int codes of Class, Orientation and Invariant), in one call.
    """


def _class_tables() -> Tuple[np.ndarray, np.ndarray]:
    """dof and invariants of each class code, as arrays indexed by it."""
    top = max(int(c) for c in Class) + 1
    dof, inv = np.zeros(top, int), np.zeros(top, int)
    for c in Class:
        dof[c], inv[c] = class_dof(c), int(invariants_preserved(c))
    return dof, inv


@entry("p2_class_dof")
def class_dof(cls: int) -> int:
    """Degrees of freedom of a class: 3, 3, 4, 6, 8 (p2_class_dof)."""


def class_name(cls: int) -> str:
    """The name of a class, e.g. "similarity" (p2_class_name)."""
    s = lib.p2_class_name(c_int(cls, "class_name", "cls"))
    if s == ffi.NULL:
        raise InvalidArgument(f"class_name: no class {cls}")
    return ffi.string(s).decode()


@entry("p2_invariants_preserved", forms=(Invariant,))
def invariants_preserved(cls: int) -> Invariant:
    """The invariant properties HZ table 2.1 gives a class (p2_invariants_preserved)."""


# ---- constructors and parameters -----------------------------------------------

_T2 = {"t": (2,)}


@entry("p2_isometry_make", shapes=_T2, ranges={"eps": (-1, 1)}, name="isometry")
def isometry(theta: float, t: Any = (0.0, 0.0), eps: int = 1) -> np.ndarray:
    """[ε cos θ, −sin θ, tx; ε sin θ, cos θ, ty; 0 0 1] (HZ §2.4.1), stacks
    of t broadcast (p2_isometry_make)."""


@entry("p2_isometry_params", outs=(None, (2,)))
def isometry_params(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[float, np.ndarray, int]:
    """(θ, t, ε) of an isometry H, any scale; raises InvalidArgument when H
    is not one (p2_isometry_params)."""


@entry("p2_similarity_make", shapes=_T2, ranges={"eps": (-1, 1)}, name="similarity")
def similarity(s: float, theta: float, t: Any = (0.0, 0.0), eps: int = 1) -> np.ndarray:
    """[s R(θ) diag(ε, 1), t; 0 1] HZ (2.8), s > 0 (p2_similarity_make)."""


@entry("p2_similarity_params", outs=(None, None, (2,)))
def similarity_params(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[float, float, np.ndarray, int]:
    """(s, θ, t, ε) of a similarity H, any scale (p2_similarity_params)."""


@entry("p2_affine_make", shapes=_T2, labels={"a": "A"}, name="affine")
def affine(a: ArrayLike, t: Any = (0.0, 0.0)) -> np.ndarray:
    """[A t; 0 1] HZ (2.10) (p2_affine_make)."""


@entry("p2_affine_params", outs=(None, (2,)))
def affine_params(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, np.ndarray]:
    """(A, t) of an affine H scaled to h33 = 1 (p2_affine_params)."""


def affine_compose(theta: float, phi: float, lambda1: float, lambda2: float,
                   t: Any = (0.0, 0.0)) -> np.ndarray:
    """[R(θ) R(−φ) diag(λ₁, λ₂) R(φ), t; 0 1] HZ (2.12) (p2_affine_compose)."""
    fn = "affine_compose"
    p = _core.new_sized("p2_affine_parts *")
    p.theta, p.phi, p.lambda1, p.lambda2 = (
        number(v, fn, n, finite=False) for v, n in ((theta, "theta"), (phi, "phi"),
                                           (lambda1, "lambda1"), (lambda2, "lambda2")))
    tt = array(t, fn, "t", (2,))
    p.t[0], p.t[1] = tt
    out, po = mat3_out()
    rc = lib.p2_affine_compose(po, p)
    if rc:
        raise error(fn, rc, {"t": tt, "theta, phi, lambda1, lambda2": np.array(
            [p.theta, p.phi, p.lambda1, p.lambda2])})
    return out


def _affine_parts(p: np.ndarray) -> AffineParts:
    one = p.ndim == 0
    f = (lambda n: p[n].item()) if one else (lambda n: p[n].copy())
    return AffineParts(f("theta"), f("phi"), f("lambda1"), f("lambda2"), p["t"].copy())


@entry("p2_affine_decompose", result=_affine_parts)
def affine_decompose(h: ArrayLike, tol: float = DEFAULT_TOL) -> AffineParts:
    """The parameters of 2.12 by a closed-form SVD, under the convention of
    :class:`AffineParts` (p2_affine_decompose)."""


@entry("p2_projective_make", shapes={"t": (2,), "v": (2,)}, labels={"a": "A"},
       name="projective")
def projective(a: ArrayLike, t: ArrayLike, v: ArrayLike, v33: float) -> np.ndarray:
    """[A t; vᵀ v33] HZ (2.13); raises Degenerate when singular (p2_projective_make)."""


@entry("p2_projective_blocks", outs=(None, (2,), (2,)))
def projective_blocks(h: ArrayLike) -> Tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(A, t, v, v33) of H as given, no scale chosen (p2_projective_blocks)."""


@entry("p2_elation_make", shapes={"v": (2,)}, name="elation")
def elation(v: ArrayLike, v33: float = 1.0) -> np.ndarray:
    """H_P = [I 0; vᵀ v33] of 2.16 (p2_elation_make)."""


@entry("p2_elation_params", outs=((2,),))
def elation_params(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, float]:
    """(v, v33) of H ∝ [I 0; vᵀ v33], scaled so the I block is I (p2_elation_params)."""


# ---- decompositions ---------------------------------------------------------

_DECOMPOSITION = struct_dtype("p2_decomposition")


def _decomposition(order: str) -> Any:
    def make(d: np.ndarray) -> Decomposition:
        one = d.ndim == 0
        get = (lambda f: d[f].item()) if one else (lambda f: d[f].copy())
        arr = lambda f: d[f].copy()  # noqa: E731
        return Decomposition(order, get("scale"), arr("hs"), arr("ha"), arr("hp"), get("s"),
                             get("theta"), get("eps"), arr("t"), arr("k"), arr("v"), get("v33"))
    return make


@entry("p2_decompose_sap", result=_decomposition("SAP"), name="decompose")
def _decompose_sap(H: ArrayLike, tol: float = DEFAULT_TOL) -> Decomposition:
    """H = H_S H_A H_P, HZ (2.16)."""


@entry("p2_decompose_pas", result=_decomposition("PAS"), name="decompose")
def _decompose_pas(H: ArrayLike, tol: float = DEFAULT_TOL) -> Decomposition:
    """H = scale · H_P H_A H_S, HZ (2.17)."""


_ORDERS = {"SAP": _decompose_sap, "PAS": _decompose_pas}


def decompose(h: ArrayLike, order: str = "SAP", tol: float = DEFAULT_TOL) -> Decomposition:
    """H = H_S H_A H_P (order "SAP", 2.16; p2_decompose_sap) or
    H = scale · H_P H_A H_S (order "PAS", 2.17; p2_decompose_pas).

    A (..., 3, 3) stack gives a Decomposition whose fields are stacked
    arrays (scale of shape (...), hs of shape (..., 3, 3), …), in one call.
    """
    f = _ORDERS.get(order) if isinstance(order, str) else None
    if f is None:
        raise InvalidArgument(f'decompose: order must be "SAP" or "PAS", not {order!r}')
    return f(h, tol)


# ---- invariants ---------------------------------------------------------------

@entry("p2_cross_ratio", shapes={"x": (4, 3)})
def cross_ratio(x: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """Cross(x1, x2; x3, x4) = |x1x2||x3x4| / (|x1x3||x2x4|) of four
    collinear homogeneous points, shape (..., 4, 3); ideal points are fine
    (p2_cross_ratio)."""


@entry("p2_cross_ratio_lines", shapes={"lines": (4, 3)})
def cross_ratio_lines(lines: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The cross ratio of four concurrent lines, shape (..., 4, 3) (p2_cross_ratio_lines)."""


@entry("p2_length_ratio", shapes={"x": (4, 3)})
def length_ratio(x: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """|x1 x2| / |x3 x4| for four finite homogeneous points (p2_length_ratio)."""


@entry("p2_area_ratio", shapes={"x": (6, 3)})
def area_ratio(x: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """Signed area of triangle x1 x2 x3 over that of x4 x5 x6, shape (..., 6, 3)
    (p2_area_ratio)."""


@entry("p2_angle")
def angle(l: ArrayLike, m: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The angle in [0, π/2] between two lines (p2_angle)."""


# ---- the projective line --------------------------------------------------------

@entry("p2_p1_cross_ratio", shapes={"x": (4, 2)})
def p1_cross_ratio(x: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The cross ratio of four points of P¹, shape (..., 4, 2) (p2_p1_cross_ratio)."""


def p1_map(h: ArrayLike, x: ArrayLike) -> np.ndarray:
    """H x for homogeneous points of P¹, shape (n, 2) (p2_p1_map)."""
    fn = "p1_map"
    m = array(h, fn, "H", (2, 2))
    a = points(x, fn, "x", 2)
    out = np.empty_like(a)
    rc = lib.p2_p1_map(ptr("double *", out), ptr("p2_mat2 *", m), a.shape[0], ptr("double *", a))
    if rc:
        raise error(fn, rc, {"H": m, "x": a})
    return out


@entry("p2_p1_from_3pt", shapes={"x": (3, 2), "y": (3, 2)})
def p1_from_3pt(x: ArrayLike, y: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The projectivity of P¹ with H x_i ∝ y_i, shapes (3, 2); unit Frobenius
    norm, largest entry positive (p2_p1_from_3pt)."""


def _fixed(kind: Any, f: np.ndarray) -> Tuple[Any, np.ndarray]:
    if isinstance(kind, np.ndarray):  # a stack: the codes and the raw rows
        return kind.astype(int), f.reshape(f.shape[:-1] + (2, 2))
    k = P1Fixed(kind)
    if k == P1Fixed.COMPLEX:
        z = f[:2] + 1j * f[2:]
        return k, np.array([z, np.conj(z)])
    return k, f.reshape(2, 2)


@entry("p2_p1_fixed_points", outs=(None, (4,)), result=_fixed)
def p1_fixed_points(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[P1Fixed, np.ndarray]:
    """(kind, points): the fixed points of H as the rows of a (2, 2) array —
    real (the larger |eigenvalue| first), a double point twice, a complex
    conjugate pair (complex array), or for ALL the basis (1, 0), (0, 1)
    (p2_p1_fixed_points).  A (..., 2, 2) stack gives the int codes and the
    (..., 2, 2) rows as C writes them (for COMPLEX: the real parts, then the
    imaginary parts)."""
