"""Residuals and maximum-likelihood refinement (residual.c, refine.c,
estimate_ml.c): the error of correspondences under H, Levenberg-Marquardt
under a noise model, and the DLT-then-refinement call."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional, Tuple

import numpy as np

from ._core import DEFAULT_TOL, InvalidArgument, check, ffi, lib, mat3_in, mat3_out, points

__all__ = ["RefineInfo", "residuals", "homography_refine", "homography_refine_work_size",
           "homography_estimate", "NOISE_MODELS", "METRICS"]

#: metric names of :func:`residuals` -> enum p2_metric
METRICS = {
    "algebraic": lib.P2_METRIC_ALGEBRAIC,
    "transfer": lib.P2_METRIC_TRANSFER,
    "symmetric": lib.P2_METRIC_SYMMETRIC,
    "sampson": lib.P2_METRIC_SAMPSON,
    "reprojection": lib.P2_METRIC_REPROJECTION,
}

#: noise models -> enum p2_cost.  "second" (noise in the second image only)
#: is the transfer error, "both" the Sampson error, "gold" the gold standard
#: (both images, the corrected points estimated too); the cost names are
#: accepted as well.
NOISE_MODELS = {
    "none": lib.P2_COST_NONE,
    "second": lib.P2_COST_TRANSFER,
    "transfer": lib.P2_COST_TRANSFER,
    "both": lib.P2_COST_SAMPSON,
    "sampson": lib.P2_COST_SAMPSON,
    "gold": lib.P2_COST_GOLD,
}

_METRIC_OF_COST = {lib.P2_COST_NONE: "transfer", lib.P2_COST_TRANSFER: "transfer",
                   lib.P2_COST_SAMPSON: "sampson", lib.P2_COST_GOLD: "reprojection"}

_STOPS = {lib.P2_STOP_NONE: "none", lib.P2_STOP_FTOL: "ftol", lib.P2_STOP_XTOL: "xtol",
          lib.P2_STOP_ZERO: "zero", lib.P2_STOP_STALLED: "stalled",
          lib.P2_STOP_MAXITER: "maxiter"}


@dataclass(frozen=True)
class RefineInfo:
    """What a refinement did (struct p2_refine_info).

    ``method`` is "ml", ``n`` the correspondences used, ``noise`` the noise
    model ("none", "second", "both" or "gold").  ``stop`` is one of "none" (no refinement), "ftol", "xtol", "zero",
    "stalled" and "maxiter"; ``converged`` is False only for "maxiter", and
    the estimate is then the best found.  ``initial_rms`` and ``final_rms``
    are in the units of the coordinates, in ``metric`` (see
    :func:`residuals`).  ``src_hat`` are the corrected points of the first
    image (the gold standard's estimate; a copy of src for the transfer
    error).
    """

    method: str
    n: int
    noise: str
    iterations: int
    stop: str
    converged: bool
    initial_rms: float
    final_rms: float
    metric: str
    src_hat: np.ndarray


def _metric(metric: Any) -> int:
    if isinstance(metric, str):
        if metric not in METRICS:
            raise InvalidArgument(f"metric must be one of {sorted(METRICS)}, not {metric!r}")
        return METRICS[metric]
    return int(metric)


def _cost(noise: Any) -> int:
    if isinstance(noise, str):
        if noise not in NOISE_MODELS:
            raise InvalidArgument(f"noise must be one of {sorted(NOISE_MODELS)}, not {noise!r}")
        return NOISE_MODELS[noise]
    return int(noise)


def _pairs(src: Any, dst: Any) -> Tuple[np.ndarray, np.ndarray]:
    s = points(src, 2, "src")
    d = points(dst, 2, "dst")
    if s.shape != d.shape:
        raise InvalidArgument(f"src and dst must have the same shape, not {s.shape} and {d.shape}")
    return s, d


def residuals(h: Any, src: Any, dst: Any, metric: str = "transfer",
              src_hat: Optional[Any] = None) -> Tuple[float, np.ndarray]:
    """The RMS and the per-point residuals of the correspondences
    src[i] <-> dst[i] under H (p2_residuals).

    ``metric`` is "algebraic", "transfer" (d(x', Hx)), "symmetric",
    "sampson" or "reprojection" (d(x, x̂)² + d(x', Hx̂)², which needs the
    corrected points ``src_hat``).  Raises :class:`p2geom.IdealPoint` when a
    point the metric maps has its image at infinity.
    """
    h_, ph = mat3_in(h)
    s, d = _pairs(src, dst)
    m = _metric(metric)
    if src_hat is not None:
        sh = points(src_hat, 2, "src_hat")
        if sh.shape != s.shape:
            raise InvalidArgument("src_hat must have the shape of src")
        psh = ffi.cast("double *", ffi.from_buffer(sh))
    else:
        psh = ffi.NULL
    n = s.shape[0]
    per = np.empty(n)
    rms = ffi.new("double *")
    check(lib.p2_residuals(rms, ffi.cast("double *", ffi.from_buffer(per)), ph, n,
                           ffi.cast("double *", ffi.from_buffer(s)),
                           ffi.cast("double *", ffi.from_buffer(d)), psh, m))
    return rms[0], per


def _options(max_iter: int, ftol: float, xtol: float):
    if max_iter == 0 and ftol == 0 and xtol == 0:
        return ffi.NULL
    opt = ffi.new("p2_refine_options *")
    opt.size = ffi.sizeof("p2_refine_options")
    opt.max_iter = max_iter
    opt.ftol = ftol
    opt.xtol = xtol
    return opt


def _info_out():
    info = ffi.new("p2_refine_info *")
    info.size = ffi.sizeof("p2_refine_info")
    return info


_NOISE_OF_COST = {lib.P2_COST_NONE: "none", lib.P2_COST_TRANSFER: "second",
                  lib.P2_COST_SAMPSON: "both", lib.P2_COST_GOLD: "gold"}


def _info(info, cost: int, src_hat: np.ndarray) -> RefineInfo:
    return RefineInfo(method="ml", n=src_hat.shape[0], noise=_NOISE_OF_COST.get(cost, str(cost)),
                      iterations=info.iterations, stop=_STOPS.get(info.stop, str(info.stop)),
                      converged=bool(info.converged), initial_rms=info.initial_rms,
                      final_rms=info.final_rms, metric=_METRIC_OF_COST[cost], src_hat=src_hat)


def homography_refine(h0: Any, src: Any, dst: Any, noise: str = "second", max_iter: int = 0,
                      ftol: float = 0.0, xtol: float = 0.0) -> Tuple[np.ndarray, RefineInfo]:
    """Maximum-likelihood refinement of H from the start h0 by
    Levenberg-Marquardt (p2_homography_refine): ``noise`` is "second" (the
    transfer error), "both" (Sampson) or "gold" (the gold standard).
    ``max_iter``, ``ftol`` and ``xtol`` of 0 take the library's defaults.
    Returns H (unit Frobenius norm) and a :class:`RefineInfo`; not
    converging is not an error (``info.converged`` is False)."""
    h_, ph = mat3_in(h0, "h0")
    s, d = _pairs(src, dst)
    cost = _cost(noise)
    n = s.shape[0]
    out, po = mat3_out()
    shat = np.empty((n, 2))
    info = _info_out()
    check(lib.p2_homography_refine(po, ffi.cast("double *", ffi.from_buffer(shat)), info, ph, n,
                                   ffi.cast("double *", ffi.from_buffer(s)),
                                   ffi.cast("double *", ffi.from_buffer(d)), cost,
                                   _options(max_iter, ftol, xtol), ffi.NULL, 0))
    return out, _info(info, cost, shat)


def homography_refine_work_size(n: int, noise: str = "gold") -> int:
    """The bytes of workspace the refinement needs for n points: 4 n
    doubles for the gold standard, none otherwise
    (p2_homography_refine_work_size).  The Python functions let the
    library allocate it."""
    out = ffi.new("size_t *")
    check(lib.p2_homography_refine_work_size(out, int(n), _cost(noise)))
    return int(out[0])


def homography_estimate(src: Any, dst: Any, noise: str = "second", tol: float = DEFAULT_TOL,
                        max_iter: int = 0, ftol: float = 0.0,
                        xtol: float = 0.0) -> Tuple[np.ndarray, RefineInfo]:
    """The normalised DLT, then the maximum-likelihood refinement of the
    noise model (p2_homography_estimate); ``noise="none"`` is the DLT
    alone.  Returns H and a :class:`RefineInfo`."""
    s, d = _pairs(src, dst)
    cost = _cost(noise)
    n = s.shape[0]
    out, po = mat3_out()
    shat = np.empty((n, 2))
    info = _info_out()
    check(lib.p2_homography_estimate(po, ffi.cast("double *", ffi.from_buffer(shat)), info, n,
                                     ffi.cast("double *", ffi.from_buffer(s)),
                                     ffi.cast("double *", ffi.from_buffer(d)), cost,
                                     _options(max_iter, ftol, xtol), tol, ffi.NULL, 0))
    return out, _info(info, cost, shat)


def _homography_ml(src: np.ndarray, dst: np.ndarray, weights: Any, tol: float,
                   noise: str = "second", max_iter: int = 0, ftol: float = 0.0,
                   xtol: float = 0.0) -> Tuple[np.ndarray, RefineInfo]:
    """homography(..., method="ml"): the normalised DLT, then the
    maximum-likelihood refinement of the noise model (p2_homography_estimate)."""
    if weights is not None:
        raise InvalidArgument("method 'ml' takes no weights")
    return homography_estimate(src, dst, noise=noise, tol=tol, max_iter=max_iter, ftol=ftol,
                               xtol=xtol)
