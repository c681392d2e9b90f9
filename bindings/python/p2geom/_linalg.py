"""3×3 algebra (mat3.c): products, determinant, adjugate, inverse, scale."""
from __future__ import annotations

from typing import Any

import numpy as np

from ._core import DEFAULT_TOL, check, ffi, lib, mat3_in, mat3_out, vec3_in, vec3_out

__all__ = ["mat3_identity", "mat3_mul", "mat3_transpose", "mat3_det", "mat3_adjugate",
           "mat3_inverse", "mat3_normalize", "mat3_normalize_h33", "mat3_proportional",
           "mat3_mul_vec"]


def mat3_identity() -> np.ndarray:
    """The 3×3 identity (p2_mat3_identity)."""
    out, po = mat3_out()
    check(lib.p2_mat3_identity(po))
    return out


def mat3_mul(a: Any, b: Any) -> np.ndarray:
    """The product a·b (p2_mat3_mul)."""
    a_, pa = mat3_in(a, "a")
    b_, pb = mat3_in(b, "b")
    out, po = mat3_out()
    check(lib.p2_mat3_mul(po, pa, pb))
    return out


def mat3_transpose(a: Any) -> np.ndarray:
    """aᵀ (p2_mat3_transpose)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_transpose(po, pa))
    return out


def mat3_det(a: Any) -> float:
    """det a (p2_mat3_det)."""
    a_, pa = mat3_in(a, "a")
    det = ffi.new("double *")
    check(lib.p2_mat3_det(det, pa))
    return det[0]


def mat3_adjugate(a: Any) -> np.ndarray:
    """adj a, with a·adj(a) = det(a)·I; defined for singular a too (p2_mat3_adjugate)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_adjugate(po, pa))
    return out


def mat3_inverse(a: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """a⁻¹; raises Degenerate when 3^(3/2)·|det a|/‖a‖_F³ ≤ tol, a ratio in
    [0, 1] that behaves like 1/cond(a) and does not depend on the scale of a
    (p2_mat3_inverse)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_inverse(po, pa, tol))
    return out


def mat3_normalize(a: Any) -> np.ndarray:
    """a/‖a‖_F with its largest-magnitude entry positive: the same array for a
    and every k·a, k ≠ 0; never divides by h33 (p2_mat3_normalize)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_normalize(po, pa))
    return out


def mat3_normalize_h33(a: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The h33 = 1 view of a; raises IdealPoint when |h33| ≤ tol·‖a‖_F
    (the origin maps to infinity) (p2_mat3_normalize_h33)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_normalize_h33(po, pa, tol))
    return out


def mat3_proportional(a: Any, b: Any, tol: float = DEFAULT_TOL) -> bool:
    """Whether a and b are equal up to a non-zero scale, to a relative
    tolerance on the Frobenius distance of a/‖a‖ and ±b/‖b‖ (p2_mat3_proportional)."""
    a_, pa = mat3_in(a, "a")
    b_, pb = mat3_in(b, "b")
    eq = ffi.new("int *")
    check(lib.p2_mat3_proportional(eq, pa, pb, tol))
    return bool(eq[0])


def mat3_mul_vec(a: Any, x: Any) -> np.ndarray:
    """The product a·x of a 3×3 matrix and a 3-vector (p2_mat3_mul_vec)."""
    a_, pa = mat3_in(a, "a")
    x_, px = vec3_in(x, "x")
    out, po = vec3_out()
    check(lib.p2_mat3_mul_vec(po, pa, px))
    return out
