"""Robust estimation (robust*.c): homographies, affinities and similarities
from matches with outliers, by RANSAC with MSAC or MAGSAC++-style scoring,
PROSAC ordering, local optimisation and a final maximum-likelihood refit."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional, Tuple

import numpy as np

from . import _fast
from ._core import DEFAULT_TOL, InvalidArgument, check, ffi, lib, mat3_out, points, ptr, real

_INT_MAX = 2 ** (8 * ffi.sizeof("int") - 1) - 1
_SIZE_MAX = 2 ** (8 * ffi.sizeof("size_t")) - 1

__all__ = ["RobustInfo", "homography_robust", "affine_robust", "similarity_robust",
           "robust_work_size", "SCORINGS"]

#: scoring names -> enum p2_score
SCORINGS = {"msac": lib.P2_SCORE_MSAC, "count": lib.P2_SCORE_COUNT,
            "magsac": lib.P2_SCORE_MAGSAC}

#: final refinement of a homography -> enum p2_cost, or P2_ROBUST_OFF ("none": the DLT alone)
_REFINES = {"none": lib.P2_ROBUST_OFF, "second": lib.P2_COST_TRANSFER,
            "transfer": lib.P2_COST_TRANSFER, "both": lib.P2_COST_SAMPSON,
            "sampson": lib.P2_COST_SAMPSON, "gold": lib.P2_COST_GOLD}

_STOPS = {lib.P2_ROBUST_STOP_CONFIDENCE: "confidence", lib.P2_ROBUST_STOP_MAXITER: "maxiter"}


@dataclass(frozen=True)
class RobustInfo:
    """What a robust estimate found (struct p2_robust_info).

    ``inliers`` is a boolean array of length n, True for the matches whose
    transfer error under H is below ``threshold`` (pixels of dst).
    ``iterations`` samples were drawn, ``degenerate`` of them rejected
    before scoring, ``lo_runs`` local optimisations run; ``stop`` is
    "confidence" or "maxiter" (the cap was reached: H is the best found).
    ``score`` is the result's score over all matches (an outlier counts 1),
    ``rms`` the RMS transfer error of the inliers.
    """

    method: str
    n: int
    inliers: np.ndarray
    n_inliers: int
    iterations: int
    degenerate: int
    lo_runs: int
    stop: str
    score: float
    rms: float
    threshold: float


def _choice(table: dict, value: Any, name: str) -> int:
    if isinstance(value, str):
        if value not in table:
            raise InvalidArgument(f"{name} must be one of {sorted(table)}, not {value!r}")
        return table[value]
    return _fast.integer(value, "robust", name, -_INT_MAX - 1, _INT_MAX)  # never truncated


def _options(n: int, confidence: float, max_iter: int, min_iter: int, scoring: Any,
             lo_iter: int, refine: Any, seed: int, quality: Any):
    opt = ffi.new("p2_robust_options *")
    opt.size = ffi.sizeof("p2_robust_options")
    opt.confidence = confidence
    opt.max_iter = _fast.integer(max_iter, "robust", "max_iter", -_INT_MAX - 1, _INT_MAX)
    opt.min_iter = _fast.integer(min_iter, "robust", "min_iter", -_INT_MAX - 1, _INT_MAX)
    opt.scoring = _choice(SCORINGS, scoring, "scoring")
    opt.lo_iter = _fast.integer(lo_iter, "robust", "lo_iter", -_INT_MAX - 1, _INT_MAX)
    opt.refine = _choice(_REFINES, refine, "refine")
    opt.seed = _fast.integer(seed, "robust", "seed", 0, 2 ** 64 - 1)
    q = None
    if quality is not None:
        q = real(quality, "quality")
        if q.shape != (n,):
            raise InvalidArgument(f"quality must have shape ({n},), not {q.shape}")
        opt.quality = ptr("double *", q)
    return opt, q


def _robust(fn, method: str, src: Any, dst: Any, threshold: float, confidence: float,
            max_iter: int, min_iter: int, scoring: Any, lo_iter: int, refine: Any, seed: int,
            quality: Any) -> Tuple[np.ndarray, RobustInfo]:
    s = points(src, 2, "src")
    d = points(dst, 2, "dst")
    if s.shape != d.shape:
        raise InvalidArgument(f"src and dst differ in shape: {s.shape} and {d.shape}")
    n = s.shape[0]
    opt, q = _options(n, confidence, max_iter, min_iter, scoring, lo_iter, refine, seed, quality)
    out, po = mat3_out()
    mask = np.zeros(n, dtype=np.uint8)
    info = ffi.new("p2_robust_info *")
    info.size = ffi.sizeof("p2_robust_info")
    check(fn(po, info, ffi.cast("unsigned char *", ffi.from_buffer(mask)), n,
             ptr("double *", s), ptr("double *", d), float(threshold), opt, ffi.NULL, 0))
    del q  # kept alive through the call
    # the natural form of every estimator (README): oriented on the inliers,
    # |h33| = 1 unless h33 is negligible
    inl = np.ascontiguousarray(s[mask.view(bool)])
    _fast.natural(out, inl, DEFAULT_TOL)
    return out, RobustInfo(method=method, n=n, inliers=mask.astype(bool),
                           n_inliers=int(info.inliers), iterations=info.iterations,
                           degenerate=info.degenerate, lo_runs=info.lo_runs,
                           stop=_STOPS.get(info.stop, str(info.stop)), score=info.score,
                           rms=info.rms, threshold=info.threshold)


def homography_robust(src: Any, dst: Any, threshold: float, *, confidence: float = 0.999,
                      max_iter: int = 10000, min_iter: int = 0, scoring: Any = "msac",
                      lo_iter: int = 8, refine: Any = "second", seed: int = 0,
                      quality: Optional[Any] = None) -> Tuple[np.ndarray, RobustInfo]:
    """The homography of the (n, 2) matches src -> dst, n >= 5, any share of
    them outliers (p2_homography_robust): H in its natural form (the sign
    under which the inliers' images have w > 0, |h33| = 1 unless h33 is
    negligible; README, "Semantics"), and a RobustInfo.

    ``threshold`` is the inlier distance in pixels of dst; ``scoring`` is
    "msac" (default), "count" or "magsac"; ``lo_iter`` local refits per new
    best model (-1: none); ``refine`` the final refinement: "second"
    (transfer error, the default), "both" (Sampson), "gold" or "none";
    ``quality`` (n numbers, higher better) switches to PROSAC ordering;
    ``seed`` makes the result reproducible bit for bit.  Raises Degenerate
    when no model is supported by more than a minimal sample.
    """
    return _robust(lib.p2_homography_robust, "robust", src, dst, threshold, confidence,
                   max_iter, min_iter, scoring, lo_iter, refine, seed, quality)


def affine_robust(src: Any, dst: Any, threshold: float, *, confidence: float = 0.999,
                  max_iter: int = 10000, min_iter: int = 0, scoring: Any = "msac",
                  lo_iter: int = 8, seed: int = 0,
                  quality: Optional[Any] = None) -> Tuple[np.ndarray, RobustInfo]:
    """The affinity (last row 0 0 1) of matches with outliers, from 3-point
    samples (p2_affine_robust); the options as for homography_robust()."""
    return _robust(lib.p2_affine_robust, "affine_robust", src, dst, threshold, confidence,
                   max_iter, min_iter, scoring, lo_iter, "second", seed, quality)


def similarity_robust(src: Any, dst: Any, threshold: float, *, confidence: float = 0.999,
                      max_iter: int = 10000, min_iter: int = 0, scoring: Any = "msac",
                      lo_iter: int = 8, seed: int = 0,
                      quality: Optional[Any] = None) -> Tuple[np.ndarray, RobustInfo]:
    """The orientation-preserving similarity of matches with outliers, from
    2-point samples (p2_similarity_robust); the options as for
    homography_robust()."""
    return _robust(lib.p2_similarity_robust, "similarity_robust", src, dst, threshold,
                   confidence, max_iter, min_iter, scoring, lo_iter, "second", seed, quality)


def robust_work_size(n: int, refine: Any = "second", quality: bool = False) -> int:
    """The bytes of workspace the robust estimators need for n matches
    (p2_robust_work_size); the Python functions let the library allocate it."""
    opt = ffi.new("p2_robust_options *")
    opt.size = ffi.sizeof("p2_robust_options")
    opt.refine = _choice(_REFINES, refine, "refine")
    n = _fast.integer(n, "robust_work_size", "n", 0, _SIZE_MAX)
    keep = np.zeros(max(n, 1))
    if quality:
        opt.quality = ptr("double *", keep)
    out = ffi.new("size_t *")
    check(lib.p2_robust_work_size(out, n, opt))
    return int(out[0])


def _homography_robust(src: np.ndarray, dst: np.ndarray, weights: Any, tol: float,
                       threshold: Optional[float] = None,
                       **options: Any) -> Tuple[np.ndarray, RobustInfo]:
    """homography(..., method="robust", threshold=...): homography_robust()."""
    if weights is not None:
        raise InvalidArgument("method 'robust' takes no weights (quality= orders the samples)")
    if threshold is None:
        raise InvalidArgument("method 'robust' needs threshold=")
    return homography_robust(src, dst, threshold, **options)
