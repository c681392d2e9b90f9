"""Estimation from correspondences (normalize.c, estimate*.c): conditioning,
homographies from points, lines or both, the affine, similarity and
Euclidean subgroups, and the homography of the projective line."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Dict, Optional, Tuple

import numpy as np

from numpy.typing import ArrayLike, NDArray

from . import _core
from ._core import (DEFAULT_TOL, InvalidArgument, ffi, lib, mat2_out,
                    mat3_out, new_sized, ptr)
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


def _info(method: str, n: int, info) -> EstimateInfo:
    return EstimateInfo(method, n, info.sigma_min, info.sigma_next, info.sigma_max, info.rank)


def normalize_points(xy: ArrayLike, weights: Optional[ArrayLike] = None) -> np.ndarray:
    """The Hartley conditioning T = [s 0 -s·cx; 0 s -s·cy; 0 0 1] of an (n, 2)
    point set: its (weighted) centroid to the origin, its mean distance from
    it to √2 (p2_normalize_points)."""
    fn = "normalize_points"
    a = _core.points(xy, fn, "xy")
    if a.shape[0] == 0:
        raise InvalidArgument(f"{fn}: xy is empty")
    w, pw = _core.weights(weights, fn, a.shape[0])
    out, po = mat3_out()
    rc = lib.p2_normalize_points(po, a.shape[0], ptr("double *", a), pw)
    if rc:
        raise _core.error(fn, rc, {"xy": a, "weights": w})
    return out


_INFO_4PT = EstimateInfo("4pt", 4)
_NDARRAY, _F64, _INF = np.ndarray, np.dtype(np.float64), float("inf")
_S42, _S33 = (4, 2), (3, 3)
_empty, _from_buffer = np.empty, ffi.from_buffer
_DOUBLES, _MAT3_P = ffi.typeof("double[]"), ffi.typeof("p2_mat3 *")
_4pt_stack = lib.p2_homography_4pt_batch  # the k solves of a stack (natural), one call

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
    ls, ld = _core.core(src, _S42, fn, "src"), _core.core(dst, _S42, fn, "dst")
    batch = _core.broadcast(fn, (("src", ls), ("dst", ld)))
    s = src if ls == batch else np.ascontiguousarray(np.broadcast_to(src, batch + _S42))
    d = dst if ld == batch else np.ascontiguousarray(np.broadcast_to(dst, batch + _S42))
    out = _empty(batch + _S33)
    status = np.empty(batch, dtype=np.intc)
    rc = _4pt_stack(_from_buffer(_MAT3_P, out),
                                         _from_buffer("int[]", status), status.size,
                                         _from_buffer(_DOUBLES, s), _from_buffer(_DOUBLES, d), tol)
    if rc:
        raise _core.error(fn, rc, {"src": src, "dst": dst}, cname="p2_homography_4pt")
    bad = np.flatnonzero(status)
    if bad.size:
        e = _core.error(fn, int(status.flat[bad[0]]), index=_core.index_of(batch, int(bad[0])),
                        cname="p2_homography_4pt")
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
    w, pw = _core.weights(weights, "homography", n)
    out, po = mat3_out()
    info = new_sized("p2_dlt_info *")
    rc = lib.p2_homography_dlt(po, info, n, ptr("double *", src), ptr("double *", dst), pw, tol)
    if rc:
        raise _core.error("homography", rc, {"src": src, "dst": dst, "weights": w},
                          cname="p2_homography_dlt")
    return out, _info("dlt", n, info)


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
    points (or OpenCV's (n, 1, 2)); returns (H, info).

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
    if (type(method) is str and method == "4pt" and type(src) is _NDARRAY and type(dst) is _NDARRAY
            and src.shape == _S42 and dst.shape == _S42 and src.dtype == _F64
            and dst.dtype == _F64 and src.flags.c_contiguous and dst.flags.c_contiguous
            and weights is None and not options and type(tol) is float and 0.0 <= tol < _INF):
        out = _empty(_S33)  # one quadruple: one C call, H in its natural form
        rc = lib.p2_homography_4pt(_from_buffer(_MAT3_P, out), _from_buffer(_DOUBLES, src),
                                   _from_buffer(_DOUBLES, dst), tol)
        if rc == 0:
            return out, _INFO_4PT
    fn = "homography"
    if not isinstance(method, str) or method not in _METHODS:
        raise InvalidArgument(f"{fn}: method must be one of {sorted(_METHODS)}, "
                              f"not {method!r}")
    t = _core.check_tol(tol, fn)
    if method == "4pt":  # (..., 4, 2) stacks, or one (4, 2) or (4, 1, 2) quadruple
        s, d = _core.real(src, fn, "src"), _core.real(dst, fn, "dst")
        if s.shape == (4, 1, 2) and d.shape == (4, 1, 2):
            s, d = s.reshape(4, 2), d.reshape(4, 2)
        elif s.shape == (4, 1, 2) or d.shape == (4, 1, 2):
            s, d = _core.pair(s, d, fn)
    else:
        s, d = _core.pair(src, dst, fn, 4)
    return _METHODS[method](s, d, weights, t, **options)


def homography_from_lines(src: ArrayLike, dst: ArrayLike,
                          tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, EstimateInfo]:
    """The homography H of the point map x' = H·x under which the (n, 3)
    homogeneous lines src map to dst (l' = H⁻ᵀ·l), n ≥ 4, by the normalised
    DLT (p2_homography_lines).  H is in its natural form (README,
    "Semantics"), as homography()'s: oriented, so that H⁻ᵀ·l is a positive
    multiple of l' for most lines (the library's sign, kept), and scaled
    to |h33| = 1 unless h33 is negligible (then |H|_F = 1)."""
    fn = "homography_from_lines"
    s, d = _core.pair(src, dst, fn, 4, 3)
    t = _core.check_tol(tol, fn)
    n = s.shape[0]
    out, po = mat3_out()
    info = new_sized("p2_dlt_info *")
    rc = lib.p2_homography_lines(po, info, n, ptr("double *", s), ptr("double *", d), t)
    if rc:
        raise _core.error(fn, rc, {"src": s, "dst": d}, cname="p2_homography_lines")
    return out, _info("lines", n, info)


def _maybe_empty(x: ArrayLike, fn: str, name: str, cols: int) -> np.ndarray:
    a = _core.real(x, fn, name)
    if a.size == 0:
        return np.empty((0, cols))
    return _core.points(a, fn, name, cols)


def homography_mixed(src_points: ArrayLike, dst_points: ArrayLike, src_lines: ArrayLike, dst_lines: ArrayLike,
                     tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, EstimateInfo]:
    """The homography from (np, 2) point and (nl, 3) line correspondences
    together, np + nl ≥ 4 (two points and two lines never suffice), by the
    normalised DLT (p2_homography_mixed).  H is in its natural form, as
    homography_from_lines()'s: the library's orientation (points in front,
    lines to positive multiples) kept, |h33| = 1 unless h33 is negligible."""
    fn = "homography_mixed"
    sp, dp = (_maybe_empty(src_points, fn, "src_points", 2),
              _maybe_empty(dst_points, fn, "dst_points", 2))
    sl, dl = (_maybe_empty(src_lines, fn, "src_lines", 3),
              _maybe_empty(dst_lines, fn, "dst_lines", 3))
    for (a, b), names in (((sp, dp), "src_points and dst_points"),
                          ((sl, dl), "src_lines and dst_lines")):
        if a.shape != b.shape:
            raise InvalidArgument(f"{fn}: {names} differ in shape: {a.shape} and {b.shape}")
    if sp.shape[0] + sl.shape[0] < 4:
        raise InvalidArgument(f"{fn}: {sp.shape[0]} points and {sl.shape[0]} lines, at least 4 "
                              "correspondences needed")
    t = _core.check_tol(tol, fn)
    out, po = mat3_out()
    info = new_sized("p2_dlt_info *")
    rc = lib.p2_homography_mixed(po, info, sp.shape[0], ptr("double *", sp),
                                 ptr("double *", dp), sl.shape[0], ptr("double *", sl),
                                 ptr("double *", dl), t)
    if rc:
        raise _core.error(fn, rc, {"src_points": sp, "dst_points": dp, "src_lines": sl,
                          "dst_lines": dl})
    return out, _info("mixed", sp.shape[0] + sl.shape[0], info)


def _fit(c_fn: Any, fn: str, least: int, src: ArrayLike, dst: ArrayLike, weights: Any,
         tol: Any, *extra: int) -> np.ndarray:
    s, d = _core.pair(src, dst, fn, least)
    w, pw = _core.weights(weights, fn, s.shape[0])
    t = _core.check_tol(tol, fn)
    out, po = mat3_out()
    rc = c_fn(po, s.shape[0], ptr("double *", s), ptr("double *", d), pw, *extra, t)
    if rc:
        raise _core.error(fn, rc, {"src": s, "dst": d, "weights": w}, cname=c_fn.__name__)
    return out


def affine_fit(src: ArrayLike, dst: ArrayLike, weights: Optional[ArrayLike] = None, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The least-squares affinity [A t; 0 0 1] from n ≥ 3 correspondences
    ((n, 2) or OpenCV's (n, 1, 2)), exact for 3 (p2_affine_fit)."""
    return _fit(lib.p2_affine_fit, "affine_fit", 3, src, dst, weights, tol)


_ORIENTATIONS = {"preserve": lib.P2_ORIENTATION_PRESERVING,
                 "reverse": lib.P2_ORIENTATION_REVERSING,
                 "best": lib.P2_ORIENTATION_UNDEFINED}
def similarity_fit(src: ArrayLike, dst: ArrayLike, weights: Optional[ArrayLike] = None, orientation: str = "preserve",
               tol: float = DEFAULT_TOL) -> np.ndarray:
    """The least-squares similarity [k·R t; 0 0 1] from n ≥ 2 correspondences
    (Umeyama); orientation "preserve" (a rotation), "reverse" (a reflection)
    or "best" (p2_similarity_fit)."""
    fn = "similarity_fit"
    o = _core.choice(orientation, _ORIENTATIONS, fn, "orientation")
    return _fit(lib.p2_similarity_fit, fn, 2, src, dst, weights, tol, o)


def euclidean_fit(src: ArrayLike, dst: ArrayLike, weights: Optional[ArrayLike] = None, orientation: str = "preserve",
              tol: float = DEFAULT_TOL) -> np.ndarray:
    """The least-squares isometry [R t; 0 0 1] from n ≥ 2 correspondences;
    orientation as for similarity_fit() (p2_euclidean_fit)."""
    fn = "euclidean_fit"
    o = _core.choice(orientation, _ORIENTATIONS, fn, "orientation")
    return _fit(lib.p2_euclidean_fit, fn, 2, src, dst, weights, tol, o)


def p1_homography_dlt(src: ArrayLike, dst: ArrayLike, weights: Optional[ArrayLike] = None,
                      tol: float = DEFAULT_TOL) -> Tuple[np.ndarray, EstimateInfo]:
    """The 2×2 homography of the projective line, x' = (h11·x + h12)/(h21·x + h22),
    from n ≥ 3 finite points (1-D arrays), by the normalised DLT; exact for 3
    (p2_p1_homography_dlt)."""
    fn = "p1_homography_dlt"
    s, d = _core.real(src, fn, "src"), _core.real(dst, fn, "dst")
    if s.ndim != 1 or s.shape != d.shape:
        raise InvalidArgument(f"{fn}: src and dst must be 1-D of one length, not {s.shape}, "
                              f"{d.shape}")
    n = s.shape[0]
    if n < 3:
        raise InvalidArgument(f"{fn}: {n} correspondences, at least 3 needed")
    w, pw = _core.weights(weights, fn, n)
    t = _core.check_tol(tol, fn)
    out, po = mat2_out()
    info = new_sized("p2_dlt_info *")
    rc = lib.p2_p1_homography_dlt(po, info, n, ptr("double *", s), ptr("double *", d), pw, t)
    if rc:
        raise _core.error(fn, rc, {"src": s, "dst": d, "weights": w})
    return out, _info("p1-dlt", n, info)
