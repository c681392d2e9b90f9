"""Estimation from correspondences (normalize.c, estimate*.c): conditioning,
homographies from points, lines or both, the affine, similarity and
Euclidean subgroups, and the homography of the projective line."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, Optional, Tuple

import numpy as np

from numpy.typing import ArrayLike, NDArray

from . import _fast
from ._core import (DEFAULT_TOL, Degenerate, InvalidArgument, check, ffi, lib, mat2_out,
                    mat3_out, new_sized, points, ptr, real)
from ._refine import _homography_ml
from ._robust import _homography_robust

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


def _weights(weights: ArrayLike, n: int, fn: str = ""):
    """The optional weights as a C-contiguous float64 (n,) array and its pointer."""
    if weights is None:
        return None, ffi.NULL
    w = real(weights, "weights", fn)
    if w.shape != (n,):
        raise InvalidArgument(f"{fn + ': ' if fn else ''}weights must have shape ({n},), "
                              f"not {w.shape}")
    return w, ptr("double *", w)


def _pair(src: ArrayLike, dst: ArrayLike, cols: int = 2):
    s = points(src, cols, "src")
    d = points(dst, cols, "dst")
    if s.shape != d.shape:
        raise InvalidArgument(f"src and dst differ in shape: {s.shape} and {d.shape}")
    return s, d


def _dlt_info():
    return new_sized("p2_dlt_info *")


def _info(method: str, n: int, info) -> EstimateInfo:
    return EstimateInfo(method, n, info.sigma_min, info.sigma_next, info.sigma_max, info.rank)


def normalize_points(xy: ArrayLike, weights: Optional[ArrayLike] = None) -> np.ndarray:
    """The Hartley conditioning T = [s 0 -s·cx; 0 s -s·cy; 0 0 1] of an (n, 2)
    point set: its (weighted) centroid to the origin, its mean distance from
    it to √2 (p2_normalize_points)."""
    a = points(xy, 2, "xy")
    w, pw = _weights(weights, a.shape[0])
    out, po = mat3_out()
    check(lib.p2_normalize_points(po, a.shape[0], ptr("double *", a), pw))
    return out


_INFO_4PT = EstimateInfo("4pt", 4)
_S42, _S33 = (4, 2), (3, 3)
_empty, _from_buffer = np.empty, ffi.from_buffer
_DOUBLES, _MAT3_P = ffi.typeof("double[]"), ffi.typeof("p2_mat3 *")
_direct_4pt = _fast.direct("p2py_homography_4pt_one")  # the solve and the natural form
_4pt_stack = lib.p2py_homography_4pt_natural  # the k solves of a stack, one call

_RULES_4PT = {Degenerate: "three of the four points of src or dst are collinear, or two "
                          "coincide, to tol"}
_RULES_DLT = {Degenerate: "the correspondences do not determine H (coincident or collinear "
                          "points, rank below 8 to tol)",
              InvalidArgument: "a weight is negative"}


def _homography_4pt(src: np.ndarray, dst: np.ndarray, weights: ArrayLike, tol: float,
                    **options: Any) -> Tuple[np.ndarray, EstimateInfo]:
    """The 4-point solves of a (..., 4, 2) stack, one call into C for all
    (p2_homography_4pt_batch)."""
    fn = "homography"
    if options:
        raise TypeError(f"{fn}: method '4pt' takes no option {sorted(options)}")
    if weights is not None:
        raise InvalidArgument(f"{fn}: method '4pt' takes no weights")
    for name, a in (("src", src), ("dst", dst)):
        if a.ndim == 2 and a.shape[1] == 2 and a.shape[0] != 4:
            raise InvalidArgument(f"{fn}: method '4pt' needs 4 correspondences, not "
                                  f"{a.shape[0]} in {name}")
    ls, ld = _fast.core(src, _S42, fn, "src"), _fast.core(dst, _S42, fn, "dst")
    batch = _fast.broadcast(fn, (("src", ls), ("dst", ld)))
    s = src if ls == batch else np.ascontiguousarray(np.broadcast_to(src, batch + _S42))
    d = dst if ld == batch else np.ascontiguousarray(np.broadcast_to(dst, batch + _S42))
    out = _empty(batch + _S33)
    status = np.empty(batch, dtype=np.intc)
    rc = _4pt_stack(_from_buffer(_MAT3_P, out),
                                         _from_buffer("int[]", status), status.size,
                                         _from_buffer(_DOUBLES, s), _from_buffer(_DOUBLES, d), tol)
    if rc:
        raise _fast.error(fn, rc, _RULES_4PT, None, {"src": src, "dst": dst})
    bad = np.flatnonzero(status)
    if bad.size:
        e = _fast.error(fn, int(status.flat[bad[0]]), _RULES_4PT,
                        _fast.index_of(batch, int(bad[0])))
        if batch:
            e.args = (f"{e.args[0]}; {bad.size} of {status.size} quadruples",)
        e.failed = bad
        raise e
    return out, _INFO_4PT


def _homography_dlt(src: np.ndarray, dst: np.ndarray, weights: ArrayLike, tol: float,
                    **options: Any) -> Tuple[np.ndarray, EstimateInfo]:
    if options:
        raise TypeError(f"homography: method 'dlt' takes no option {sorted(options)}")
    n = src.shape[0]
    w, pw = _weights(weights, n, "homography")
    out, po = mat3_out()
    info = _dlt_info()
    rc = lib.p2_homography_dlt(po, info, n, ptr("double *", src), ptr("double *", dst), pw, tol)
    if rc:
        raise _fast.error("homography", rc, _RULES_DLT, None,
                          {"src": src, "dst": dst, "weights": w})
    return _fast.natural(out, src, tol), _info("dlt", n, info)


#: The estimators behind homography(), by method name.  Each takes the
#: float64 arrays src and dst ((n, 2); (..., 4, 2) for "4pt"), the weights
#: (or None), the checked tolerance and the method's own keyword options,
#: and returns (H in its natural form, info).
_METHODS: Dict[str, Callable[..., Tuple[np.ndarray, Any]]] = {
    "4pt": _homography_4pt,
    "dlt": _homography_dlt,
    "ml": _homography_ml,
    "robust": _homography_robust,
}


def homography(src: ArrayLike, dst: ArrayLike, method: str = "dlt", weights: Optional[ArrayLike] = None,
               tol: float = DEFAULT_TOL, **options: Any) -> Tuple[NDArray[np.float64], Any]:
    """The homography H with H·src ~ dst, from (n, 2) arrays of corresponding
    points; returns (H, info).

    H is in its natural form (README, "Semantics"): oriented, so that the
    images of src have w > 0 (the sign most of them agree on), and scaled
    to |h33| = 1 unless |h33| <= tol·max|h_ij| (h33 negligible or 0, when
    the origin maps to infinity or nearly): H is then at unit Frobenius
    norm.  H is never divided by a zero h33.

    method="4pt": the exact solve from 4 correspondences, no three points
    collinear on either side (p2_homography_4pt); src and dst may be
    (..., 4, 2) stacks, broadcast, solved in one call into C
    (p2_homography_4pt_batch), H then (..., 3, 3).
    method="dlt": the normalised DLT from n ≥ 4, with optional per-point
    weights on the squared residuals (p2_homography_dlt); info holds the
    singular values of the conditioned system.
    method="ml": the normalised DLT, then the maximum-likelihood refinement
    by Levenberg-Marquardt (p2_homography_estimate) for the noise model
    ``noise``: "second" (noise in dst only, the transfer error; the
    default), "both" (noise in both, the Sampson error), "gold" (noise in
    both, the gold standard, which also estimates the corrected src points)
    or "none" (the DLT alone); options max_iter, ftol, xtol as for
    homography_refine().  info is then a RefineInfo.

    method="robust": from matches with outliers (p2_homography_robust),
    with the required option ``threshold`` (pixels of dst) and those of
    homography_robust(); info is then a RobustInfo with the inlier mask.

    Raises Degenerate when the configuration does not determine H; every
    error names the argument and the rule.
    """
    if method == "4pt" and weights is None and not options:  # one solve: one C call
        r = _direct_4pt(src, dst, tol)
        if r is not None:
            return r, _INFO_4PT
    fn = "homography"
    if not isinstance(method, str) or method not in _METHODS:
        raise InvalidArgument(f"{fn}: method must be one of {sorted(_METHODS)}, "
                              f"not {method!r}")
    s, d = _fast.real_array(src, fn, "src"), _fast.real_array(dst, fn, "dst")
    t = _fast.check_tol(tol, fn)
    if method != "4pt":
        for name, a in (("src", s), ("dst", d)):
            if a.ndim != 2 or a.shape[1] != 2:
                raise InvalidArgument(f"{fn}: {name} must have shape (n, 2), not {a.shape}")
        if s.shape != d.shape:
            raise InvalidArgument(f"{fn}: src and dst differ in shape: {s.shape} and {d.shape}")
        if s.shape[0] < 4:
            raise InvalidArgument(f"{fn}: {s.shape[0]} correspondences, at least 4 needed")
    return _METHODS[method](s, d, weights, t, **options)


def homography_from_lines(src: ArrayLike, dst: ArrayLike,
                          tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, EstimateInfo]:
    """The homography H of the point map x' = H·x under which the (n, 3)
    homogeneous lines src map to dst (l' = H⁻ᵀ·l), n ≥ 4, by the normalised
    DLT (p2_homography_lines).  H is in its natural form (README,
    "Semantics"), as homography()'s: oriented, so that H⁻ᵀ·l is a positive
    multiple of l' for most lines (the library's sign, kept), and scaled
    to |h33| = 1 unless h33 is negligible (then |H|_F = 1)."""
    s, d = _pair(src, dst, 3)
    n = s.shape[0]
    out, po = mat3_out()
    info = _dlt_info()
    check(lib.p2_homography_lines(po, info, n, ptr("double *", s), ptr("double *", d), tol))
    return _fast.natural(out, None, tol), _info("lines", n, info)


def homography_mixed(src_points: ArrayLike, dst_points: ArrayLike, src_lines: ArrayLike, dst_lines: ArrayLike,
                     tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, EstimateInfo]:
    """The homography from (np, 2) point and (nl, 3) line correspondences
    together, np + nl ≥ 4 (two points and two lines never suffice), by the
    normalised DLT (p2_homography_mixed).  H is in its natural form, as
    homography_from_lines()'s: the library's orientation (points in front,
    lines to positive multiples) kept, |h33| = 1 unless h33 is negligible."""
    sp, dp = _pair(np.reshape(src_points, (-1, 2)), np.reshape(dst_points, (-1, 2)))
    sl, dl = _pair(np.reshape(src_lines, (-1, 3)), np.reshape(dst_lines, (-1, 3)), 3)
    out, po = mat3_out()
    info = _dlt_info()
    check(lib.p2_homography_mixed(po, info, sp.shape[0], ptr("double *", sp),
                                  ptr("double *", dp), sl.shape[0], ptr("double *", sl),
                                  ptr("double *", dl), tol))
    return _fast.natural(out, None, tol), _info("mixed", sp.shape[0] + sl.shape[0], info)


def affine_fit(src: ArrayLike, dst: ArrayLike, weights: Optional[ArrayLike] = None, tol: float = DEFAULT_TOL) -> np.ndarray:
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


def similarity_fit(src: ArrayLike, dst: ArrayLike, weights: Optional[ArrayLike] = None, orientation: str = "preserve",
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


def euclidean_fit(src: ArrayLike, dst: ArrayLike, weights: Optional[ArrayLike] = None, orientation: str = "preserve",
              tol: float = DEFAULT_TOL) -> np.ndarray:
    """The least-squares isometry [R t; 0 0 1] from n ≥ 2 correspondences;
    orientation as for similarity_fit() (p2_euclidean_fit)."""
    s, d = _pair(src, dst)
    w, pw = _weights(weights, s.shape[0])
    out, po = mat3_out()
    check(lib.p2_euclidean_fit(po, s.shape[0], ptr("double *", s), ptr("double *", d), pw,
                               _orientation(orientation), tol))
    return out


def p1_homography_dlt(src: ArrayLike, dst: ArrayLike, weights: Optional[ArrayLike] = None,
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
