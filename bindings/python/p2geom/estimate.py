"""Estimation from correspondences (normalize.c, estimate*.c): conditioning,
homographies from points, lines or both, the affine, similarity and
Euclidean subgroups, and the homography of the projective line."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, Optional, Tuple

import numpy as np

from ._core import (DEFAULT_TOL, InvalidArgument, check, ffi, lib, mat2_out, mat3_out,
                    points, ptr)
from .refine import _homography_ml
from .robust import _homography_robust

__all__ = ["EstimateInfo", "normalize_points", "homography", "homography_from_lines",
           "homography_mixed", "affine_fit", "similarity_fit", "euclidean_fit", "p1_homography_dlt"]


@dataclass(frozen=True)
class EstimateInfo:
    """What an estimator says about its fit.

    ``method`` names the estimator and ``n`` the correspondences it used.
    For the linear (DLT) estimators, the singular values of the conditioned
    system: ``sigma_min`` (0 for exact data), ``sigma_next`` (their ratio
    says how well the data determine the estimate), ``sigma_max``, and
    ``rank``, the number above tol·sigma_max (the unknowns minus 1 for exact
    data, all of them with noise).  The exact 4-point solve has none (None).
    """

    method: str
    n: int
    sigma_min: Optional[float] = None
    sigma_next: Optional[float] = None
    sigma_max: Optional[float] = None
    rank: Optional[int] = None


def _weights(weights: Any, n: int):
    """The optional weights as a C-contiguous float64 (n,) array and its pointer."""
    if weights is None:
        return None, ffi.NULL
    w = np.ascontiguousarray(weights, dtype=np.float64)
    if w.shape != (n,):
        raise InvalidArgument(f"weights must have shape ({n},), not {w.shape}")
    return w, ptr("double *", w)


def _pair(src: Any, dst: Any, cols: int = 2):
    s = points(src, cols, "src")
    d = points(dst, cols, "dst")
    if s.shape != d.shape:
        raise InvalidArgument(f"src and dst differ in shape: {s.shape} and {d.shape}")
    return s, d


def _dlt_info():
    info = ffi.new("p2_dlt_info *")
    info.size = ffi.sizeof("p2_dlt_info")
    return info


def _info(method: str, n: int, info) -> EstimateInfo:
    return EstimateInfo(method, n, info.sigma_min, info.sigma_next, info.sigma_max, info.rank)


def normalize_points(xy: Any, weights: Any = None) -> np.ndarray:
    """The Hartley conditioning T = [s 0 -s·cx; 0 s -s·cy; 0 0 1] of an (n, 2)
    point set: its (weighted) centroid to the origin, its mean distance from
    it to √2 (p2_normalize_points)."""
    a = points(xy, 2, "xy")
    w, pw = _weights(weights, a.shape[0])
    out, po = mat3_out()
    check(lib.p2_normalize_points(po, a.shape[0], ptr("double *", a), pw))
    return out


_INFO_4PT = EstimateInfo("4pt", 4)

# bound once: the 4-point path is called in loops, where each lookup counts
_from_buffer = ffi.from_buffer
_empty = np.empty
_DOUBLES = ffi.typeof("double[]")
_MAT3_P = ffi.typeof("p2_mat3 *")
_4pt = lib.p2_homography_4pt
_normalize = lib.p2_mat3_normalize


def _homography_4pt(src: np.ndarray, dst: np.ndarray, weights: Any, tol: float,
                    **options: Any) -> Tuple[np.ndarray, EstimateInfo]:
    # the inner loop of robust estimation: kept to the fewest Python steps
    if options or weights is not None or src.shape != (4, 2):
        if options:
            raise TypeError(f"method '4pt' takes no option {sorted(options)}")
        if weights is not None:
            raise InvalidArgument("method '4pt' takes no weights")
        raise InvalidArgument(f"method '4pt' needs 4 points, not {src.shape[0]}")
    out = np.empty((3, 3))
    po = ffi.from_buffer("p2_mat3 *", out)
    rc = lib.p2_homography_4pt(po, ffi.from_buffer("double[]", src),
                               ffi.from_buffer("double[]", dst), tol)
    if rc:
        check(rc)
    lib.p2_mat3_normalize(po, po)  # H is finite and non-zero: cannot fail
    return out, _INFO_4PT


def _homography_dlt(src: np.ndarray, dst: np.ndarray, weights: Any, tol: float,
                    **options: Any) -> Tuple[np.ndarray, EstimateInfo]:
    if options:
        raise TypeError(f"method 'dlt' takes no option {sorted(options)}")
    n = src.shape[0]
    w, pw = _weights(weights, n)
    out, po = mat3_out()
    info = _dlt_info()
    check(lib.p2_homography_dlt(po, info, n, ptr("double *", src), ptr("double *", dst),
                                pw, tol))
    return out, _info("dlt", n, info)


#: The estimators behind homography(), by method name.  Each takes the
#: (n, 2) float64 arrays src and dst, the weights (or None), the tolerance
#: and the method's own keyword options, and returns (H, EstimateInfo).
_METHODS: Dict[str, Callable[..., Tuple[np.ndarray, Any]]] = {
    "4pt": _homography_4pt,
    "dlt": _homography_dlt,
    "ml": _homography_ml,
    "robust": _homography_robust,
}


# When the 4-point solve is given what it needs as it is (two (4, 2)
# float64 C-contiguous arrays, no weights, no options), homography() skips
# even the conversions and makes one C call, the solve and the
# normalisation together; anything else, a failure included, goes on to
# the general path, which converts and raises.
_F64 = np.dtype(np.float64)
_S42 = (4, 2)
_S33 = (3, 3)
_4pt_normalized = lib.p2py_homography_4pt_normalized  # p2_homography_4pt + p2_mat3_normalize


def homography(src: Any, dst: Any, method: str = "dlt", weights: Any = None,
               tol: float = DEFAULT_TOL, **options: Any) -> Tuple[np.ndarray, Any]:
    """The homography H with H·src ~ dst, from (n, 2) arrays of corresponding
    points; returns (H, info), H normalised to unit Frobenius norm with its
    largest entry positive (never divided by h33).

    method="4pt": the exact solve from 4 correspondences, no three points
    collinear on either side (p2_homography_4pt).
    method="dlt": the normalised DLT from n ≥ 4, with optional per-point
    weights on the squared residuals (p2_homography_dlt); info holds the
    singular values of the conditioned system.
    method="ml": the normalised DLT, then the maximum-likelihood refinement
    by Levenberg-Marquardt (p2_homography_estimate) for the noise model
    ``noise``: "second" (noise in dst only, the transfer error; the
    default), "both" (noise in both, the Sampson error), "gold" (noise in
    both, the gold standard, which also estimates the corrected src points)
    or "none" (the DLT alone); options max_iter, ftol, xtol as for
    homography_refine().  info is then a RefineInfo: steps, stop reason,
    converged (False when the iteration cap was reached: H is still the best
    estimate), RMS residual before and after, the corrected points src_hat.

    method="robust": from matches with outliers (p2_homography_robust),
    with the required option ``threshold`` (pixels of dst) and those of
    homography_robust(); info is then a RobustInfo with the inlier mask.

    Raises Degenerate when the configuration does not determine H.
    """
    if method == "4pt" and weights is None and not options:
        try:
            if (src.shape == _S42 and dst.shape == _S42 and src.dtype is _F64
                    and dst.dtype is _F64):
                out = _empty(_S33)
                # from_buffer refuses an array that is not C-contiguous
                if _4pt_normalized(_from_buffer(_MAT3_P, out), _from_buffer(_DOUBLES, src),
                                   _from_buffer(_DOUBLES, dst), tol) == 0:
                    return out, _INFO_4PT
        except (AttributeError, TypeError, ValueError, BufferError):
            pass
    s = np.ascontiguousarray(src, dtype=np.float64)
    d = np.ascontiguousarray(dst, dtype=np.float64)
    if method == "4pt" and s.shape == (4, 2) and d.shape == (4, 2) and weights is None \
            and not options:
        # the inner loop of robust estimation, inline: the fewest Python steps
        out = _empty((3, 3))
        po = _from_buffer(_MAT3_P, out)
        rc = _4pt(po, _from_buffer(_DOUBLES, s), _from_buffer(_DOUBLES, d), tol)
        if rc:
            check(rc)
        _normalize(po, po)  # H is finite and non-zero: cannot fail
        return out, _INFO_4PT
    if s.shape != d.shape or s.ndim != 2 or s.shape[1] != 2:
        s, d = _pair(src, dst)
    try:
        solve = _METHODS[method]
    except (KeyError, TypeError):
        raise InvalidArgument(f"unknown method {method!r}; one of {sorted(_METHODS)}") from None
    return solve(s, d, weights, tol, **options)


def homography_from_lines(src: Any, dst: Any,
                          tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, EstimateInfo]:
    """The homography H of the point map x' = H·x under which the (n, 3)
    homogeneous lines src map to dst (l' = H⁻ᵀ·l), n ≥ 4, by the normalised
    DLT (p2_homography_lines)."""
    s, d = _pair(src, dst, 3)
    n = s.shape[0]
    out, po = mat3_out()
    info = _dlt_info()
    check(lib.p2_homography_lines(po, info, n, ptr("double *", s), ptr("double *", d), tol))
    return out, _info("lines", n, info)


def homography_mixed(src_points: Any, dst_points: Any, src_lines: Any, dst_lines: Any,
                     tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, EstimateInfo]:
    """The homography from (np, 2) point and (nl, 3) line correspondences
    together, np + nl ≥ 4 (two points and two lines never suffice), by the
    normalised DLT (p2_homography_mixed)."""
    sp, dp = _pair(np.reshape(src_points, (-1, 2)), np.reshape(dst_points, (-1, 2)))
    sl, dl = _pair(np.reshape(src_lines, (-1, 3)), np.reshape(dst_lines, (-1, 3)), 3)
    out, po = mat3_out()
    info = _dlt_info()
    check(lib.p2_homography_mixed(po, info, sp.shape[0], ptr("double *", sp),
                                  ptr("double *", dp), sl.shape[0], ptr("double *", sl),
                                  ptr("double *", dl), tol))
    return out, _info("mixed", sp.shape[0] + sl.shape[0], info)


def affine_fit(src: Any, dst: Any, weights: Any = None, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The least-squares affinity [A t; 0 0 1] from n ≥ 3 correspondences,
    exact for 3 (p2_affine_fit)."""
    s, d = _pair(src, dst)
    w, pw = _weights(weights, s.shape[0])
    out, po = mat3_out()
    check(lib.p2_affine_fit(po, s.shape[0], ptr("double *", s), ptr("double *", d), pw, tol))
    return out


_ORIENTATIONS = {"preserve": lib.P2_ORIENTATION_PRESERVING,
                 "reverse": lib.P2_ORIENTATION_REVERSING,
                 "best": lib.P2_ORIENTATION_UNDEFINED}


def _orientation(orientation: str) -> int:
    try:
        return _ORIENTATIONS[orientation]
    except (KeyError, TypeError):
        raise InvalidArgument(f"orientation must be one of {sorted(_ORIENTATIONS)}, "
                              f"not {orientation!r}") from None


def similarity_fit(src: Any, dst: Any, weights: Any = None, orientation: str = "preserve",
               tol: float = DEFAULT_TOL) -> np.ndarray:
    """The least-squares similarity [k·R t; 0 0 1] from n ≥ 2 correspondences
    (Umeyama); orientation "preserve" (a rotation), "reverse" (a reflection)
    or "best" (p2_similarity_fit)."""
    s, d = _pair(src, dst)
    w, pw = _weights(weights, s.shape[0])
    out, po = mat3_out()
    check(lib.p2_similarity_fit(po, s.shape[0], ptr("double *", s), ptr("double *", d), pw,
                                _orientation(orientation), tol))
    return out


def euclidean_fit(src: Any, dst: Any, weights: Any = None, orientation: str = "preserve",
              tol: float = DEFAULT_TOL) -> np.ndarray:
    """The least-squares isometry [R t; 0 0 1] from n ≥ 2 correspondences;
    orientation as for similarity_fit() (p2_euclidean_fit)."""
    s, d = _pair(src, dst)
    w, pw = _weights(weights, s.shape[0])
    out, po = mat3_out()
    check(lib.p2_euclidean_fit(po, s.shape[0], ptr("double *", s), ptr("double *", d), pw,
                               _orientation(orientation), tol))
    return out


def p1_homography_dlt(src: Any, dst: Any, weights: Any = None,
                      tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, EstimateInfo]:
    """The 2×2 homography of the projective line, x' = (h11·x + h12)/(h21·x + h22),
    from n ≥ 3 finite points (1-D arrays), by the normalised DLT; exact for 3
    (p2_p1_homography_dlt)."""
    s = np.ascontiguousarray(src, dtype=np.float64)
    d = np.ascontiguousarray(dst, dtype=np.float64)
    if s.ndim != 1 or s.shape != d.shape:
        raise InvalidArgument(f"src and dst must be 1-D of one length, not {s.shape}, {d.shape}")
    n = s.shape[0]
    w, pw = _weights(weights, n)
    out, po = mat2_out()
    info = _dlt_info()
    check(lib.p2_p1_homography_dlt(po, info, n, ptr("double *", s), ptr("double *", d), pw,
                                   tol))
    return out, _info("p1-dlt", n, info)
