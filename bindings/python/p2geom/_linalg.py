"""3×3 algebra (mat3.c): products, determinant, adjugate, inverse, scale.

Every function is an entry of the table (_table.py): (..., 3, 3) stacks
broadcast as numpy.linalg does, one call into C for the whole stack."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._core import DEFAULT_TOL
from ._table import entry

__all__ = ["mat3_identity", "mat3_mul", "mat3_transpose", "mat3_det", "mat3_adjugate",
           "mat3_inverse", "mat3_normalize", "mat3_normalize_h33", "mat3_proportional",
           "mat3_mul_vec"]


@entry("p2_mat3_identity")
def mat3_identity() -> NDArray[np.float64]:
    """The 3×3 identity (p2_mat3_identity)."""


@entry("p2_mat3_mul")
def mat3_mul(a: ArrayLike, b: ArrayLike) -> NDArray[np.float64]:
    """The product a·b of (..., 3, 3) stacks, broadcast as numpy.matmul
    does (p2_mat3_mul)."""


@entry("p2_mat3_transpose")
def mat3_transpose(a: ArrayLike) -> NDArray[np.float64]:
    """aᵀ (p2_mat3_transpose)."""


@entry("p2_mat3_det")
def mat3_det(a: ArrayLike) -> float:
    """det a (p2_mat3_det)."""


@entry("p2_mat3_adjugate")
def mat3_adjugate(a: ArrayLike) -> NDArray[np.float64]:
    """adj a, with a·adj(a) = det(a)·I; defined for singular a too (p2_mat3_adjugate)."""


@entry("p2_mat3_inverse")
def mat3_inverse(a: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """a⁻¹ of a (..., 3, 3) stack; raises Degenerate when
    3^(3/2)·|det a|/‖a‖_F³ ≤ tol, a ratio in [0, 1] that behaves like
    1/cond(a) and does not depend on the scale of a (p2_mat3_inverse)."""


@entry("p2_mat3_normalize")
def mat3_normalize(a: ArrayLike) -> NDArray[np.float64]:
    """a/‖a‖_F with its largest-magnitude entry positive: the same array for a
    and every k·a, k ≠ 0; never divides by h33 (p2_mat3_normalize)."""


@entry("p2_mat3_normalize_h33")
def mat3_normalize_h33(a: ArrayLike, tol: float = DEFAULT_TOL) -> NDArray[np.float64]:
    """The h33 = 1 view of a; raises IdealPoint when |h33| ≤ tol·‖a‖_F
    (the origin maps to infinity) (p2_mat3_normalize_h33)."""


@entry("p2_mat3_proportional", forms=(bool,))
def mat3_proportional(a: ArrayLike, b: ArrayLike, tol: float = DEFAULT_TOL) -> bool:
    """Whether a and b are equal up to a non-zero scale, to a relative
    tolerance on the Frobenius distance of a/‖a‖ and ±b/‖b‖ (p2_mat3_proportional)."""


@entry("p2_mat3_mul_vec")
def mat3_mul_vec(a: ArrayLike, x: ArrayLike) -> NDArray[np.float64]:
    """The product a·x of a 3×3 matrix and a 3-vector (p2_mat3_mul_vec)."""
