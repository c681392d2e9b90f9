"""3×3 algebra (mat3.c): products, determinant, adjugate, inverse, scale."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _fast
from ._core import DEFAULT_TOL, Degenerate, check, ffi, lib, mat3_in, mat3_out, vec3_in, vec3_out
from ._fast import MAT3


__all__ = ["mat3_identity", "mat3_mul", "mat3_transpose", "mat3_det", "mat3_adjugate",
           "mat3_inverse", "mat3_normalize", "mat3_normalize_h33", "mat3_proportional",
           "mat3_mul_vec"]


@_fast.direct_first(lib.p2_mat3_identity, 0, tol=False)
def mat3_identity() -> NDArray[np.float64]:
    """The 3×3 identity (p2_mat3_identity)."""
    out, po = mat3_out()
    check(lib.p2_mat3_identity(po))
    return out


@_fast.binary(lib.p2_mat3_mul, lib.p2py_mat3_mul_stack, MAT3, MAT3, MAT3, tol=False)
def mat3_mul(a: ArrayLike, b: ArrayLike) -> NDArray[np.float64]:
    """The product a·b of (..., 3, 3) stacks, broadcast as numpy.matmul
    does (p2_mat3_mul)."""


@_fast.direct_first(lib.p2_mat3_transpose, 1, tol=False)
def mat3_transpose(a: ArrayLike) -> NDArray[np.float64]:
    """aᵀ (p2_mat3_transpose)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_transpose(po, pa))
    return out


@_fast.direct_first(lib.p2_mat3_det, 1, tol=False)
def mat3_det(a: ArrayLike) -> float:
    """det a (p2_mat3_det)."""
    a_, pa = mat3_in(a, "a")
    det = ffi.new("double *")
    check(lib.p2_mat3_det(det, pa))
    return det[0]


@_fast.direct_first(lib.p2_mat3_adjugate, 1, tol=False)
def mat3_adjugate(a: ArrayLike) -> NDArray[np.float64]:
    """adj a, with a·adj(a) = det(a)·I; defined for singular a too (p2_mat3_adjugate)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_adjugate(po, pa))
    return out


@_fast.unary(lib.p2_mat3_inverse, lib.p2py_mat3_inverse_stack, MAT3, MAT3,
             {Degenerate: "a is singular: 3^(3/2)·|det a|/‖a‖_F³ <= tol"})
def mat3_inverse(a: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """a⁻¹ of a (..., 3, 3) stack; raises Degenerate when
    3^(3/2)·|det a|/‖a‖_F³ ≤ tol, a ratio in [0, 1] that behaves like
    1/cond(a) and does not depend on the scale of a (p2_mat3_inverse)."""


@_fast.direct_first(lib.p2_mat3_normalize, 1, tol=False)
def mat3_normalize(a: ArrayLike) -> NDArray[np.float64]:
    """a/‖a‖_F with its largest-magnitude entry positive: the same array for a
    and every k·a, k ≠ 0; never divides by h33 (p2_mat3_normalize)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_normalize(po, pa))
    return out


@_fast.direct_first(lib.p2_mat3_normalize_h33, 1)
def mat3_normalize_h33(a: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """The h33 = 1 view of a; raises IdealPoint when |h33| ≤ tol·‖a‖_F
    (the origin maps to infinity) (p2_mat3_normalize_h33)."""
    a_, pa = mat3_in(a, "a")
    out, po = mat3_out()
    check(lib.p2_mat3_normalize_h33(po, pa, tol))
    return out


@_fast.direct_first(lib.p2_mat3_proportional, 2)
def mat3_proportional(a: ArrayLike, b: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether a and b are equal up to a non-zero scale, to a relative
    tolerance on the Frobenius distance of a/‖a‖ and ±b/‖b‖ (p2_mat3_proportional)."""
    a_, pa = mat3_in(a, "a")
    b_, pb = mat3_in(b, "b")
    eq = ffi.new("int *")
    check(lib.p2_mat3_proportional(eq, pa, pb, tol))
    return bool(eq[0])


@_fast.direct_first(lib.p2_mat3_mul_vec, 2, tol=False)
def mat3_mul_vec(a: ArrayLike, x: ArrayLike) -> NDArray[np.float64]:
    """The product a·x of a 3×3 matrix and a 3-vector (p2_mat3_mul_vec)."""
    a_, pa = mat3_in(a, "a")
    x_, px = vec3_in(x, "x")
    out, po = vec3_out()
    check(lib.p2_mat3_mul_vec(po, pa, px))
    return out
