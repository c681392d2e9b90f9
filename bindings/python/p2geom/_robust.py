"""Robust estimation (robust*.c): homographies, affinities, similarities and
rigid motions from matches with outliers, by RANSAC with MSAC, MAGSAC++-style
or LMedS scoring, PROSAC ordering, LO+ local optimisation and a robust
(iteratively reweighted) final fit."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional, Tuple

import numpy as np


from . import _core
from ._core import Degenerate, InvalidArgument, ffi, lib, mat3_out, ptr

_INT_MAX = 2 ** (8 * ffi.sizeof("int") - 1) - 1
_SIZE_MAX = 2 ** (8 * ffi.sizeof("size_t")) - 1

__all__ = ["RobustInfo", "homography_robust", "affine_robust", "similarity_robust",
           "euclidean_robust", "robust_work_size", "SCORINGS", "REFINES"]

#: scoring names -> enum p2_score
SCORINGS = {"msac": lib.P2_SCORE_MSAC, "count": lib.P2_SCORE_COUNT,
            "magsac": lib.P2_SCORE_MAGSAC, "lmeds": lib.P2_SCORE_LMEDS}

#: the final fit -> p2_robust_options.refine: "robust" (the default: the
#: iteratively reweighted fit over all matches), the maximum-likelihood
#: refinements of a homography's inliers (enum p2_cost), or "none" (the
#: least-squares refit of the inliers alone)
REFINES = {"robust": lib.P2_ROBUST_IRLS, "none": lib.P2_ROBUST_OFF,
           "transfer": lib.P2_COST_TRANSFER, "second": lib.P2_COST_TRANSFER,
           "sampson": lib.P2_COST_SAMPSON, "both": lib.P2_COST_SAMPSON,
           "gold": lib.P2_COST_GOLD}

_STOPS = {lib.P2_ROBUST_STOP_CONFIDENCE: "confidence", lib.P2_ROBUST_STOP_MAXITER: "maxiter",
          lib.P2_ROBUST_STOP_MINIMAL: "minimal"}

#: the minimal sample and the model's name, per C entry point
_MODELS = {"robust": (4, "homography"), "affine_robust": (3, "affinity"),
           "similarity_robust": (2, "similarity"), "euclidean_robust": (2, "rigid motion")}


@dataclass(frozen=True)
class RobustInfo:
    """What a robust estimate found (struct p2_robust_info).

    ``inliers`` is the inlier count (as in C and the CLI's JSON) and
    ``mask`` a read-only boolean array of length n, True for the matches
    whose transfer error under H is below ``threshold`` (pixels of dst).
    ``iterations`` samples were drawn, ``degenerate`` of them rejected
    before scoring, ``lo_runs`` local optimisations run; ``stop`` is
    "confidence", "maxiter" (the cap was reached: H is the best found) or
    "minimal" (n was the minimal sample: nothing searched).  ``minimal`` is
    True when H is the exact model through a minimal sample (no redundancy,
    no evidence against outliers).  ``score`` is the result's score over all
    matches (an outlier counts 1; with "lmeds" the median error), ``rms``
    the RMS transfer error of the inliers.
    """

    method: str
    n: int
    inliers: int
    mask: np.ndarray
    iterations: int
    degenerate: int
    lo_runs: int
    stop: str
    minimal: bool
    score: float
    rms: float
    threshold: float


def _options(fn: str, n: int, confidence: float, max_iter: int, min_iter: int, scoring: Any,
             lo_iter: int, refine: Any, seed: int, quality: Any):
    opt = _core.new_sized("p2_robust_options *")
    c = _core.number(confidence, fn, "confidence", 0.0, 1.0)
    if c == 1.0:
        raise InvalidArgument(f"{fn}: confidence must be 0 (the default) or in (0, 1), not "
                              f"{confidence!r}")
    opt.confidence = c
    opt.max_iter = _core.integer(max_iter, fn, "max_iter", 0, _INT_MAX)
    opt.min_iter = _core.integer(min_iter, fn, "min_iter", 0, _INT_MAX)
    opt.scoring = _core.choice(scoring, SCORINGS, fn, "scoring", (0, *SCORINGS.values()))
    opt.lo_iter = _core.integer(lo_iter, fn, "lo_iter", lib.P2_ROBUST_OFF, 100)
    opt.refine = _core.choice(refine, REFINES, fn, "refine", REFINES.values())
    opt.seed = _core.integer(seed, fn, "seed", 0, 2 ** 64 - 1)
    q = None
    if quality is not None:
        q = _core.array(quality, fn, "quality", (n,))
        opt.quality = ptr("double *", q)
    return opt, q


def _refusal(method: str, n: int, info: Any, threshold: float) -> str:
    """Which rule refused the matches, with its numbers (info.failure)."""
    m, model = _MODELS[method]
    it, why = info.iterations, info.failure
    image = {lib.P2_ROBUST_FAIL_COLLINEAR_SRC: "first", lib.P2_ROBUST_FAIL_COLLINEAR_DST: "second"}
    flat = "coincide" if m == 2 else "are collinear"
    if why in image:
        if info.stop == 0:
            return f"the {n} points of the {image[why]} image all coincide"
        if info.stop == lib.P2_ROBUST_STOP_MINIMAL:
            return f"the {n} matches are a degenerate sample: the points {flat} in the " \
                   f"{image[why]} image"
        return f"all {it} samples degenerate: the points {flat} in the {image[why]} image"
    if why == lib.P2_ROBUST_FAIL_FOLDED:
        what = "the model through the 4 matches" if info.stop == lib.P2_ROBUST_STOP_MINIMAL \
            else f"all {it} samples degenerate: each model"
        return f"{what} maps a point of its sample behind the camera (it folds the plane)"
    if why == lib.P2_ROBUST_FAIL_SINGULAR:
        what = "the model through the 4 matches" if info.stop == lib.P2_ROBUST_STOP_MINIMAL \
            else f"all {it} samples degenerate: each model"
        return f"{what} is all but singular (it maps the plane onto a line)"
    if why == lib.P2_ROBUST_FAIL_LINE:
        return f"the {info.inliers} inliers lie on one line but for fewer than 2 (within 1 % " \
               f"of their extent): they do not determine the {model}"
    if why == lib.P2_ROBUST_FAIL_SUPPORT:
        t = f"{info.threshold:.6g}"
        return f"no model supported beyond its sample in {it} samples (the best: " \
               f"{info.inliers} of {n} matches within {t} px, a sample is {m}; " \
               f"{info.degenerate} samples degenerate)"
    return f"the points of an image all coincide ({n} matches)"


_ROBUST_INVALID = ("min_iter exceeds the effective max_iter (0: 100 000), or n is too large "
                   "for the workspace")


def _robust(c_fn, fn: str, method: str, src: Any, dst: Any, threshold: float,
            confidence: float, max_iter: int, min_iter: int, scoring: Any, lo_iter: int,
            refine: Any, seed: int, quality: Any) -> Tuple[np.ndarray, RobustInfo]:
    m, _ = _MODELS[method]
    s, d = _core.pair(src, dst, fn)
    n = s.shape[0]
    if n < m:
        raise InvalidArgument(f"{fn}: {n} matches, at least {m} needed (the sample)")
    opt, q = _options(fn, n, confidence, max_iter, min_iter, scoring, lo_iter, refine, seed,
                      quality)
    lmeds = opt.scoring == lib.P2_SCORE_LMEDS
    t = _core.number(threshold, fn, "threshold", 0.0, open_lo=not lmeds)
    out, po = mat3_out()
    mask = np.zeros(n, dtype=np.uint8)
    info = _core.new_sized("p2_robust_info *")
    rc = c_fn(po, info, ffi.cast("unsigned char *", ffi.from_buffer(mask)), n,
              ptr("double *", s), ptr("double *", d), t, opt, ffi.NULL, 0)
    del q  # kept alive through the call
    if rc == lib.P2_EDEGENERATE:
        e = Degenerate(f"{fn}: {_refusal(method, n, info, t)}")
        e.function = fn
        raise e
    if rc:
        raise _core.error(fn, rc, {"src": s, "dst": d, "quality": quality}, cname=c_fn.__name__,
                          invalid=_ROBUST_INVALID)
    # H is in the natural form of every estimator (README), from C
    mk = mask.astype(bool)
    mk.flags.writeable = False
    return out, RobustInfo(method=method, n=n, inliers=int(info.inliers), mask=mk,
                           iterations=info.iterations, degenerate=info.degenerate,
                           lo_runs=info.lo_runs, stop=_STOPS.get(info.stop, str(info.stop)),
                           minimal=bool(info.flags & lib.P2_ROBUST_MINIMAL), score=info.score,
                           rms=info.rms, threshold=info.threshold)


def homography_robust(src: Any, dst: Any, threshold: float, *, confidence: float = 0.999,
                      max_iter: int = 0, min_iter: int = 0, scoring: Any = "msac",
                      lo_iter: int = 8, refine: Any = "robust", seed: int = 0,
                      quality: Optional[Any] = None) -> Tuple[np.ndarray, RobustInfo]:
    """The homography of the (n, 2) matches src -> dst (or OpenCV's
    (n, 1, 2)), n >= 4, any share of them outliers (p2_homography_robust):
    H in its natural form (the sign
    under which the inliers' images have w > 0, |h33| = 1 unless h33 is
    negligible; README, "Semantics"), and a RobustInfo.  With n = 4 it is
    the exact H through them (info.minimal).

    ``threshold`` is the inlier distance in pixels of dst (0 with "lmeds":
    the one the median gives); ``scoring`` is "msac" (default), "count",
    "magsac" or "lmeds"; ``max_iter`` caps the samples (0: 100 000; the
    search ends when the confidence is met); ``lo_iter`` local refits per
    new best model (-1: none); ``refine`` the final fit: "robust" (the
    default: reweighted over every match within 3 thresholds), the Gaussian
    fits of the inliers "transfer" ("second"), "sampson" ("both") or
    "gold", or "none"; ``quality`` (n numbers, higher better) switches to
    PROSAC ordering; ``seed`` makes the result reproducible bit for bit.
    Raises Degenerate, saying which rule failed with its numbers, when the
    matches do not determine a model.
    """
    return _robust(lib.p2_homography_robust, "homography_robust", "robust", src, dst, threshold, confidence,
                   max_iter, min_iter, scoring, lo_iter, refine, seed, quality)


def affine_robust(src: Any, dst: Any, threshold: float, *, confidence: float = 0.999,
                  max_iter: int = 0, min_iter: int = 0, scoring: Any = "msac",
                  lo_iter: int = 8, refine: Any = "robust", seed: int = 0,
                  quality: Optional[Any] = None) -> Tuple[np.ndarray, RobustInfo]:
    """The affinity (last row 0 0 1) of matches with outliers, n >= 3, from
    3-point samples (p2_affine_robust); the options as for
    homography_robust() ("robust" or "none" for refine)."""
    return _robust(lib.p2_affine_robust, "affine_robust", "affine_robust", src, dst, threshold, confidence,
                   max_iter, min_iter, scoring, lo_iter, refine, seed, quality)


def similarity_robust(src: Any, dst: Any, threshold: float, *, confidence: float = 0.999,
                      max_iter: int = 0, min_iter: int = 0, scoring: Any = "msac",
                      lo_iter: int = 8, refine: Any = "robust", seed: int = 0,
                      quality: Optional[Any] = None) -> Tuple[np.ndarray, RobustInfo]:
    """The orientation-preserving similarity of matches with outliers, n >= 2,
    from 2-point samples (p2_similarity_robust); the options as for
    homography_robust()."""
    return _robust(lib.p2_similarity_robust, "similarity_robust", "similarity_robust", src, dst, threshold,
                   confidence, max_iter, min_iter, scoring, lo_iter, refine, seed, quality)


def euclidean_robust(src: Any, dst: Any, threshold: float, *, confidence: float = 0.999,
                     max_iter: int = 0, min_iter: int = 0, scoring: Any = "msac",
                     lo_iter: int = 8, refine: Any = "robust", seed: int = 0,
                     quality: Optional[Any] = None) -> Tuple[np.ndarray, RobustInfo]:
    """The rigid motion (rotation and translation) of matches with outliers,
    n >= 2, from 2-point samples (p2_euclidean_robust); the options as for
    homography_robust()."""
    return _robust(lib.p2_euclidean_robust, "euclidean_robust", "euclidean_robust", src, dst, threshold,
                   confidence, max_iter, min_iter, scoring, lo_iter, refine, seed, quality)


def robust_work_size(n: int, refine: Any = "robust", quality: bool = False) -> int:
    """The bytes of workspace the robust estimators need for n matches
    (p2_robust_work_size); the Python functions let the library allocate it."""
    fn = "robust_work_size"
    opt = _core.new_sized("p2_robust_options *")
    opt.refine = _core.choice(refine, REFINES, fn, "refine", REFINES.values())
    n = _core.integer(n, fn, "n", 2, _SIZE_MAX)
    if _core.flag(quality, fn, "quality"):  # n finite entries: the size is the same
        try:
            keep = np.zeros(n)
        except (MemoryError, ValueError):
            raise InvalidArgument(f"{fn}: n = {n} qualities cannot be allocated") from None
        opt.quality = ptr("double *", keep)
    out = ffi.new("size_t *")
    rc = lib.p2_robust_work_size(out, n, opt)
    if rc:
        raise _core.error(fn, rc, invalid=f"n = {n} needs a workspace larger than a size_t")
    return int(out[0])


def _homography_robust(src: np.ndarray, dst: np.ndarray, weights: Any, tol: float,
                       threshold: Optional[float] = None,
                       **options: Any) -> Tuple[np.ndarray, RobustInfo]:
    """homography(..., method="robust", threshold=...): homography_robust()."""
    if weights is not None:
        raise InvalidArgument("homography: method 'robust' takes no weights (quality= orders "
                              "the samples)")
    if threshold is None:
        raise InvalidArgument("homography: method 'robust' needs threshold=")
    return homography_robust(src, dst, threshold, **options)
