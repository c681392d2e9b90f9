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

from . import _fast
from ._core import (DEFAULT_TOL, Degenerate, InvalidArgument, array, check, ffi, lib, mat2_in,
                    mat2_out, mat3_in, mat3_out, points, ptr, vec3_in)

__all__ = ["Class", "Orientation", "Invariant", "P1Fixed", "Classification", "AffineParts",
           "Decomposition", "classify", "class_dof", "class_name", "invariants_preserved",
           "isometry", "isometry_params", "similarity", "similarity_params", "affine",
           "affine_params", "affine_compose", "affine_decompose", "projective",
           "projective_blocks", "elation", "elation_params", "decompose", "cross_ratio",
           "cross_ratio_lines", "length_ratio", "area_ratio", "angle", "p1_cross_ratio",
           "p1_map", "p1_from_3pt", "p1_fixed_points"]


class Class(enum.IntEnum):
    """The groups of HZ table 2.1, smallest first (enum p2_class)."""
    EUCLIDEAN = lib.P2_CLASS_EUCLIDEAN
    ISOMETRY = lib.P2_CLASS_ISOMETRY
    SIMILARITY = lib.P2_CLASS_SIMILARITY
    AFFINE = lib.P2_CLASS_AFFINE
    PROJECTIVE = lib.P2_CLASS_PROJECTIVE


class Orientation(enum.IntEnum):
    """Sign of det A for an affine map; UNDEFINED for a projectivity (HZ §2.4.4)."""
    REVERSING = lib.P2_ORIENTATION_REVERSING
    UNDEFINED = lib.P2_ORIENTATION_UNDEFINED
    PRESERVING = lib.P2_ORIENTATION_PRESERVING


class Invariant(enum.IntFlag):
    """The invariant properties of HZ table 2.1 (enum p2_invariant)."""
    CONCURRENCY = lib.P2_INV_CONCURRENCY
    COLLINEARITY = lib.P2_INV_COLLINEARITY
    ORDER_OF_CONTACT = lib.P2_INV_ORDER_OF_CONTACT
    CROSS_RATIO = lib.P2_INV_CROSS_RATIO
    PARALLELISM = lib.P2_INV_PARALLELISM
    AREA_RATIO = lib.P2_INV_AREA_RATIO
    PARALLEL_LENGTH_RATIO = lib.P2_INV_PARALLEL_LENGTH_RATIO
    CENTROID = lib.P2_INV_CENTROID
    LINE_AT_INFINITY = lib.P2_INV_LINE_AT_INFINITY
    LENGTH_RATIO = lib.P2_INV_LENGTH_RATIO
    ANGLE = lib.P2_INV_ANGLE
    CIRCULAR_POINTS = lib.P2_INV_CIRCULAR_POINTS
    LENGTH = lib.P2_INV_LENGTH
    AREA = lib.P2_INV_AREA


class P1Fixed(enum.IntEnum):
    """What the fixed points of a projectivity of P¹ are (enum p2_p1_fixed)."""
    REAL = lib.P2_P1_FIXED_REAL
    DOUBLE = lib.P2_P1_FIXED_DOUBLE
    COMPLEX = lib.P2_P1_FIXED_COMPLEX
    ALL = lib.P2_P1_FIXED_ALL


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


def _vec2(x: ArrayLike, name: str):
    a = array(x, (2,), name)
    return a, ptr("double *", a)


def _copy(cdata, shape) -> np.ndarray:
    n = int(np.prod(shape))
    return np.frombuffer(ffi.buffer(cdata, 8 * n), dtype=np.float64).reshape(shape).copy()


# ---- classification -------------------------------------------------------

_RULES_SINGULAR = {Degenerate: "H is singular to tol"}
_INT_MAX = 2 ** (8 * ffi.sizeof("int") - 1) - 1
_INT_MIN = -_INT_MAX - 1


def classify(h: ArrayLike, tol: float = DEFAULT_TOL) -> Classification:
    """The smallest group of HZ table 2.1 containing H, with its orientation,
    dof and preserved invariants; the same for H and k·H, k ≠ 0; raises
    Degenerate for a singular H (p2_classify).

    A (..., 3, 3) stack gives a Classification of arrays of the stack's
    shape (int codes of Class, Orientation and Invariant), in one call.
    """
    fn = "classify"
    if not (type(h) is np.ndarray and h.shape == (3, 3) and h.dtype == np.float64):
        A, lead, t = _fast.mat3_stack(h, fn, "H", tol)
        if lead:
            k = A.shape[0]
            cls, orient = np.empty(lead, np.intc), np.empty(lead, np.intc)
            failed = ffi.new("size_t *")
            rc = lib.p2py_classify_stack(k, ffi.from_buffer("int[]", cls),
                                         ffi.from_buffer("int[]", orient),
                                         ffi.from_buffer("p2_mat3 *", A), 1, t, failed)
            if rc:
                raise _fast.error(fn, rc, _RULES_SINGULAR, _fast.index_of(lead, failed[0]),
                                  {"H": A})
            dof, inv = _class_tables()
            return Classification(cls.astype(int), orient.astype(int), dof[cls], inv[cls])
        h = A.reshape(3, 3)
        tol = t
    _, ph = mat3_in(h)
    c, o = ffi.new("int *"), ffi.new("int *")
    rc = lib.p2_classify(c, o, ph, tol)
    if rc:
        raise _fast.error(fn, rc, _RULES_SINGULAR, None, {"H": h})
    cls = Class(c[0])
    return Classification(cls, Orientation(o[0]), class_dof(cls), invariants_preserved(cls))


def _class_tables() -> Tuple[np.ndarray, np.ndarray]:
    """dof and invariants of each class code, as arrays indexed by it."""
    top = max(int(c) for c in Class) + 1
    dof, inv = np.zeros(top, int), np.zeros(top, int)
    for c in Class:
        dof[c], inv[c] = class_dof(c), int(invariants_preserved(c))
    return dof, inv


def class_dof(cls: int) -> int:
    """Degrees of freedom of a class: 3, 3, 4, 6, 8 (p2_class_dof)."""
    d = ffi.new("int *")
    check(lib.p2_class_dof(d, _fast.integer(cls, "class_dof", "cls", _INT_MIN, _INT_MAX)))
    return d[0]


def class_name(cls: int) -> str:
    """The name of a class, e.g. "similarity" (p2_class_name)."""
    s = lib.p2_class_name(_fast.integer(cls, "class_name", "cls", _INT_MIN, _INT_MAX))
    if s == ffi.NULL:
        raise InvalidArgument(f"no class {cls}")
    return ffi.string(s).decode()


def invariants_preserved(cls: int) -> Invariant:
    """The invariant properties HZ table 2.1 gives a class (p2_invariants_preserved)."""
    f = ffi.new("unsigned *")
    check(lib.p2_invariants_preserved(f, _fast.integer(cls, "invariants_preserved", "cls",
                                                       _INT_MIN, _INT_MAX)))
    return Invariant(f[0])


# ---- constructors and parameters -----------------------------------------------

def isometry(theta: float, t: Any = (0.0, 0.0), eps: int = 1) -> np.ndarray:
    """[ε cos θ, −sin θ, tx; ε sin θ, cos θ, ty; 0 0 1] (HZ §2.4.1) (p2_isometry_make)."""
    _, pt = _vec2(t, "t")
    out, po = mat3_out()
    check(lib.p2_isometry_make(po, theta, pt, _fast.integer(eps, "isometry", "eps", -1, 1)))
    return out


def isometry_params(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[float, np.ndarray, int]:
    """(θ, t, ε) of an isometry H, any scale; raises InvalidArgument when H
    is not one (p2_isometry_params)."""
    _, ph = mat3_in(h)
    th, eps = ffi.new("double *"), ffi.new("int *")
    t = np.empty(2)
    check(lib.p2_isometry_params(th, ptr("double *", t), eps, ph, tol))
    return th[0], t, eps[0]


def similarity(s: float, theta: float, t: Any = (0.0, 0.0), eps: int = 1) -> np.ndarray:
    """[s R(θ) diag(ε, 1), t; 0 1] HZ (2.8), s > 0 (p2_similarity_make)."""
    _, pt = _vec2(t, "t")
    out, po = mat3_out()
    check(lib.p2_similarity_make(po, s, theta, pt, _fast.integer(eps, "similarity", "eps", -1, 1)))
    return out


def similarity_params(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[float, float, np.ndarray, int]:
    """(s, θ, t, ε) of a similarity H, any scale (p2_similarity_params)."""
    _, ph = mat3_in(h)
    s, th, eps = ffi.new("double *"), ffi.new("double *"), ffi.new("int *")
    t = np.empty(2)
    check(lib.p2_similarity_params(s, th, ptr("double *", t), eps, ph, tol))
    return s[0], th[0], t, eps[0]


def affine(a: ArrayLike, t: Any = (0.0, 0.0)) -> np.ndarray:
    """[A t; 0 1] HZ (2.10) (p2_affine_make)."""
    _, pa = mat2_in(a, "A")
    _, pt = _vec2(t, "t")
    out, po = mat3_out()
    check(lib.p2_affine_make(po, pa, pt))
    return out


def affine_params(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, np.ndarray]:
    """(A, t) of an affine H scaled to h33 = 1 (p2_affine_params)."""
    _, ph = mat3_in(h)
    a, pa = mat2_out()
    t = np.empty(2)
    check(lib.p2_affine_params(pa, ptr("double *", t), ph, tol))
    return a, t


def affine_compose(theta: float, phi: float, lambda1: float, lambda2: float,
                   t: Any = (0.0, 0.0)) -> np.ndarray:
    """[R(θ) R(−φ) diag(λ₁, λ₂) R(φ), t; 0 1] HZ (2.12) (p2_affine_compose)."""
    p = ffi.new("p2_affine_parts *")
    p.size = ffi.sizeof("p2_affine_parts")
    p.theta, p.phi, p.lambda1, p.lambda2 = theta, phi, lambda1, lambda2
    tt = array(t, (2,), "t")
    p.t[0], p.t[1] = tt
    out, po = mat3_out()
    check(lib.p2_affine_compose(po, p))
    return out


def affine_decompose(h: ArrayLike, tol: float = DEFAULT_TOL) -> AffineParts:
    """The parameters of 2.12 by a closed-form SVD, under the convention of
    :class:`AffineParts` (p2_affine_decompose)."""
    _, ph = mat3_in(h)
    p = ffi.new("p2_affine_parts *")
    p.size = ffi.sizeof("p2_affine_parts")
    check(lib.p2_affine_decompose(p, ph, tol))
    return AffineParts(p.theta, p.phi, p.lambda1, p.lambda2, np.array([p.t[0], p.t[1]]))


def projective(a: ArrayLike, t: ArrayLike, v: ArrayLike, v33: float) -> np.ndarray:
    """[A t; vᵀ v33] HZ (2.13); raises Degenerate when singular (p2_projective_make)."""
    _, pa = mat2_in(a, "A")
    _, pt = _vec2(t, "t")
    _, pv = _vec2(v, "v")
    out, po = mat3_out()
    check(lib.p2_projective_make(po, pa, pt, pv, v33))
    return out


def projective_blocks(h: ArrayLike) -> Tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(A, t, v, v33) of H as given, no scale chosen (p2_projective_blocks)."""
    _, ph = mat3_in(h)
    a, pa = mat2_out()
    t, v, v33 = np.empty(2), np.empty(2), ffi.new("double *")
    check(lib.p2_projective_blocks(pa, ptr("double *", t), ptr("double *", v), v33, ph))
    return a, t, v, v33[0]


def elation(v: ArrayLike, v33: float = 1.0) -> np.ndarray:
    """H_P = [I 0; vᵀ v33] of 2.16 (p2_elation_make)."""
    _, pv = _vec2(v, "v")
    out, po = mat3_out()
    check(lib.p2_elation_make(po, pv, v33))
    return out


def elation_params(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, float]:
    """(v, v33) of H ∝ [I 0; vᵀ v33], scaled so the I block is I (p2_elation_params)."""
    _, ph = mat3_in(h)
    v, v33 = np.empty(2), ffi.new("double *")
    check(lib.p2_elation_params(ptr("double *", v), v33, ph, tol))
    return v, v33[0]


# ---- decompositions ---------------------------------------------------------

def _decomposition_dtype() -> np.dtype:
    """The numpy dtype of struct p2_decomposition, from cffi's offsets."""
    f = [("size", np.uintp, ()), ("scale", np.float64, ()), ("hs", np.float64, (3, 3)),
         ("ha", np.float64, (3, 3)), ("hp", np.float64, (3, 3)), ("s", np.float64, ()),
         ("theta", np.float64, ()), ("eps", np.intc, ()), ("t", np.float64, (2,)),
         ("k", np.float64, (2, 2)), ("v", np.float64, (2,)), ("v33", np.float64, ())]
    return np.dtype({"names": [n for n, _, _ in f], "formats": [(t, s) for _, t, s in f],
                     "offsets": [ffi.offsetof("p2_decomposition", n) for n, _, _ in f],
                     "itemsize": ffi.sizeof("p2_decomposition")})


_DECOMPOSITION = _decomposition_dtype()
_ORDERS = {"SAP": 0, "PAS": 1}


def decompose(h: ArrayLike, order: str = "SAP", tol: float = DEFAULT_TOL) -> Decomposition:
    """H = H_S H_A H_P (order "SAP", 2.16; p2_decompose_sap) or
    H = scale · H_P H_A H_S (order "PAS", 2.17; p2_decompose_pas).

    A (..., 3, 3) stack gives a Decomposition whose fields are stacked
    arrays (scale of shape (...), hs of shape (..., 3, 3), …), in one call.
    """
    fn = "decompose"
    if not isinstance(order, str) or order not in _ORDERS:
        raise InvalidArgument(f'{fn}: order must be "SAP" or "PAS", not {order!r}')
    A, lead, t = _fast.mat3_stack(h, fn, "H", tol)
    d = np.zeros(lead, dtype=_DECOMPOSITION)
    failed = ffi.new("size_t *")
    rc = lib.p2py_decompose_stack(A.shape[0], ffi.cast("p2_decomposition *", ffi.from_buffer(d)),
                                  _ORDERS[order], ffi.from_buffer("p2_mat3 *", A), 1, t, failed)
    if rc:
        raise _fast.error(fn, rc, {Degenerate: "H is singular, or its affine part is, to tol"},
                          _fast.index_of(lead, failed[0]), {"H": A})
    def get(f: str) -> Any:  # a Python scalar for one H, an array for a stack
        return d[f].copy() if lead else d[f].item()

    def arr(f: str) -> np.ndarray:
        return d[f].copy()

    return Decomposition(order, get("scale"), arr("hs"), arr("ha"), arr("hp"), get("s"),
                         get("theta"), get("eps"), arr("t"), arr("k"), arr("v"), get("v33"))


# ---- invariants ---------------------------------------------------------------

def _vec3s(x: ArrayLike, n: int, name: str):
    a = array(x, (n, 3), name)
    return a, ptr("p2_vec3 *", a)


def cross_ratio(x: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """Cross(x1, x2; x3, x4) = |x1x2||x3x4| / (|x1x3||x2x4|) of four
    collinear homogeneous points, shape (4, 3); ideal points are fine
    (p2_cross_ratio)."""
    _, px = _vec3s(x, 4, "x")
    cr = ffi.new("double *")
    check(lib.p2_cross_ratio(cr, px, tol))
    return cr[0]


def cross_ratio_lines(lines: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The cross ratio of four concurrent lines, shape (4, 3) (p2_cross_ratio_lines)."""
    _, pl = _vec3s(lines, 4, "lines")
    cr = ffi.new("double *")
    check(lib.p2_cross_ratio_lines(cr, pl, tol))
    return cr[0]


def length_ratio(x: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """|x1 x2| / |x3 x4| for four finite homogeneous points (p2_length_ratio)."""
    _, px = _vec3s(x, 4, "x")
    r = ffi.new("double *")
    check(lib.p2_length_ratio(r, px, tol))
    return r[0]


def area_ratio(x: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """Signed area of triangle x1 x2 x3 over that of x4 x5 x6, shape (6, 3)
    (p2_area_ratio)."""
    _, px = _vec3s(x, 6, "x")
    r = ffi.new("double *")
    check(lib.p2_area_ratio(r, px, tol))
    return r[0]


def angle(l: ArrayLike, m: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The angle in [0, π/2] between two lines (p2_angle)."""
    _, pl = vec3_in(l, "l")
    _, pm = vec3_in(m, "m")
    r = ffi.new("double *")
    check(lib.p2_angle(r, pl, pm, tol))
    return r[0]


# ---- the projective line --------------------------------------------------------

def p1_cross_ratio(x: ArrayLike, tol: float = DEFAULT_TOL) -> float:
    """The cross ratio of four points of P¹, shape (4, 2) (p2_p1_cross_ratio)."""
    a = array(x, (4, 2), "x")
    cr = ffi.new("double *")
    check(lib.p2_p1_cross_ratio(cr, ptr("double *", a), tol))
    return cr[0]


def p1_map(h: ArrayLike, x: ArrayLike) -> np.ndarray:
    """H x for homogeneous points of P¹, shape (n, 2) (p2_p1_map)."""
    _, ph = mat2_in(h)
    a = points(x, 2, "x")
    out = np.empty_like(a)
    check(lib.p2_p1_map(ptr("double *", out), ph, a.shape[0], ptr("double *", a)))
    return out


def p1_from_3pt(x: ArrayLike, y: ArrayLike, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The projectivity of P¹ with H x_i ∝ y_i, shapes (3, 2); unit Frobenius
    norm, largest entry positive (p2_p1_from_3pt)."""
    a, b = array(x, (3, 2), "x"), array(y, (3, 2), "y")
    out, po = mat2_out()
    check(lib.p2_p1_from_3pt(po, ptr("double *", a), ptr("double *", b), tol))
    return out


def p1_fixed_points(h: ArrayLike, tol: float = DEFAULT_TOL) -> Tuple[P1Fixed, np.ndarray]:
    """(kind, points): the fixed points of H as the rows of a (2, 2) array —
    real (the larger |eigenvalue| first), a double point twice, a complex
    conjugate pair (complex array), or for ALL the basis (1, 0), (0, 1)
    (p2_p1_fixed_points)."""
    _, ph = mat2_in(h)
    kind = ffi.new("int *")
    f = np.empty(4)
    check(lib.p2_p1_fixed_points(kind, ptr("double *", f), ph, tol))
    k = P1Fixed(kind[0])
    if k == P1Fixed.COMPLEX:
        z = f[:2] + 1j * f[2:]
        return k, np.array([z, np.conj(z)])
    return k, f.reshape(2, 2)
