"""Residuals and maximum-likelihood refinement (residual.c, refine.c,
estimate_ml.c): the error of correspondences under H, Levenberg-Marquardt
under a noise model, and the DLT-then-refinement call."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._core import DEFAULT_TOL, InvalidArgument, ffi, lib, mat3_out, new_sized, ptr

_SIZE_MAX = 2 ** (8 * ffi.sizeof("size_t")) - 1
_INT_MAX = 2 ** (8 * ffi.sizeof("int") - 1) - 1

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


_SCALAR_FIELDS = ("method", "n", "noise", "iterations", "stop", "converged", "initial_rms",
                  "final_rms", "metric")


@dataclass(frozen=True, eq=False)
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

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, RefineInfo):
            return NotImplemented
        return all(getattr(self, k) == getattr(other, k) for k in _SCALAR_FIELDS) and \
            np.array_equal(self.src_hat, other.src_hat)

    __hash__ = None  # type: ignore[assignment]  # it holds an array

    def __repr__(self) -> str:
        # every field but the corrected points, which are summarised
        fields = ", ".join(f"{k}={getattr(self, k)!r}" for k in _SCALAR_FIELDS)
        sh = self.src_hat
        shat = f"<{sh.shape} {sh.dtype}>" if isinstance(sh, np.ndarray) else repr(sh)
        return f"RefineInfo({fields}, src_hat={shat})"


def _metric(metric: Any, fn: str = "residuals") -> int:
    return _core.choice(metric, METRICS, fn, "metric", METRICS.values())


def _cost(noise: Any, fn: str = "homography_refine") -> int:
    return _core.choice(noise, NOISE_MODELS, fn, "noise", NOISE_MODELS.values())


_REFINE_INVALID = "n is so large that the workspace size overflows"


def residuals(h: ArrayLike, src: ArrayLike, dst: ArrayLike, metric: str = "transfer",
              src_hat: Optional[ArrayLike] = None) -> Tuple[float, np.ndarray]:
    """The RMS and the per-point residuals of the correspondences
    src[i] <-> dst[i] under H (p2_residuals).

    ``metric`` is "algebraic", "transfer" (d(x', Hx)), "symmetric",
    "sampson" or "reprojection" (d(x, x̂)² + d(x', Hx̂)², which needs the
    corrected points ``src_hat``).  Raises :class:`p2geom.IdealPoint` when a
    point the metric maps has its image at infinity.
    """
    fn = "residuals"
    h_ = _core.homography(h, fn, "h")
    ph = ptr("p2_mat3 *", h_)
    s, d = _core.pair(src, dst, fn)
    m = _metric(metric)
    sh = None
    if src_hat is not None:
        sh = _core.points(src_hat, fn, "src_hat")
        if sh.shape != s.shape:
            raise InvalidArgument(f"{fn}: src_hat must have the shape of src, {s.shape}, not "
                                  f"{sh.shape}")
        psh = ptr("double *", sh)
    elif m == lib.P2_METRIC_REPROJECTION:
        raise InvalidArgument(f"{fn}: metric 'reprojection' needs src_hat")
    else:
        psh = ffi.NULL
    n = s.shape[0]
    if n == 0:
        raise InvalidArgument(f"{fn}: src and dst are empty")
    per = np.empty(n)
    rms = ffi.new("double *")
    rc = lib.p2_residuals(rms, ptr("double *", per), ph, n,
                          ptr("double *", s),
                          ptr("double *", d), psh, m)
    if rc:
        raise _core.error("residuals", rc, {"h": h_, "src": s, "dst": d, "src_hat": sh})
    return rms[0], per


def refine_options(max_iter: int, ftol: float, xtol: float, fn: str):
    """The p2_refine_options of the Levenberg-Marquardt loops (0: the
    default)."""
    opt = _core.new_sized("p2_refine_options *")
    opt.max_iter = _core.integer(max_iter, fn, "max_iter", 0, _INT_MAX)
    opt.ftol, opt.xtol = _core.check_tol(ftol, fn, "ftol"), _core.check_tol(xtol, fn, "xtol")
    return opt


_NOISE_OF_COST = {lib.P2_COST_NONE: "none", lib.P2_COST_TRANSFER: "second",
                  lib.P2_COST_SAMPSON: "both", lib.P2_COST_GOLD: "gold"}


def _info(info, cost: int, src_hat: np.ndarray) -> RefineInfo:
    return RefineInfo(method="ml", n=src_hat.shape[0], noise=_NOISE_OF_COST.get(cost, str(cost)),
                      iterations=info.iterations, stop=_STOPS.get(info.stop, str(info.stop)),
                      converged=bool(info.converged), initial_rms=info.initial_rms,
                      final_rms=info.final_rms, metric=_METRIC_OF_COST[cost], src_hat=src_hat)


def homography_refine(h0: ArrayLike, src: ArrayLike, dst: ArrayLike, noise: str = "second", max_iter: int = 0,
                      ftol: float = 0.0, xtol: float = 0.0) -> Tuple[np.ndarray, RefineInfo]:
    """Maximum-likelihood refinement of H from the start h0 by
    Levenberg-Marquardt (p2_homography_refine): ``noise`` is "second" (the
    transfer error), "both" (Sampson) or "gold" (the gold standard).
    ``max_iter``, ``ftol`` and ``xtol`` of 0 take the library's defaults.
    Returns H in its natural form (oriented, |h33| = 1) and a :class:`RefineInfo`; not
    converging is not an error (``info.converged`` is False)."""
    fn = "homography_refine"
    h_ = _core.homography(h0, fn, "h0")
    ph = ptr("p2_mat3 *", h_)
    cost = _cost(noise, fn)
    if cost == lib.P2_COST_NONE:
        raise InvalidArgument(f"{fn}: noise must be 'second', 'both' or 'gold' (or 'transfer', "
                              f"'sampson'), not {noise!r}: there is nothing to refine")
    s, d = _core.pair(src, dst, fn, 4)
    n = s.shape[0]
    opt = refine_options(max_iter, ftol, xtol, fn)
    out, po = mat3_out()
    shat = np.empty((n, 2))
    info = new_sized("p2_refine_info *")
    rc = lib.p2_homography_refine(po, ptr("double *", shat), info, ph, n,
                                  ptr("double *", s),
                                  ptr("double *", d), cost, opt,
                                  ffi.NULL, 0)
    if rc:
        raise _core.error(fn, rc, {"h0": h_, "src": s, "dst": d}, invalid=_REFINE_INVALID)
    return out, _info(info, cost, shat)


def homography_refine_work_size(n: int, noise: str = "gold") -> int:
    """The bytes of workspace the refinement needs for n points: 4 n
    doubles for the gold standard, none otherwise
    (p2_homography_refine_work_size).  The Python functions let the
    library allocate it."""
    fn = "homography_refine_work_size"
    n = _core.integer(n, fn, "n", 0, _SIZE_MAX)
    out = ffi.new("size_t *")
    rc = lib.p2_homography_refine_work_size(out, n, _cost(noise, fn))
    if rc:
        raise _core.error(fn, rc, invalid=f"n = {n} needs a workspace larger than a size_t "
                                              "(or fewer than 4 points)")
    return int(out[0])


def homography_estimate(src: ArrayLike, dst: ArrayLike, noise: str = "second", tol: float = DEFAULT_TOL,
                        max_iter: int = 0, ftol: float = 0.0,
                        xtol: float = 0.0) -> Tuple[np.ndarray, RefineInfo]:
    """The normalised DLT, then the maximum-likelihood refinement of the
    noise model (p2_homography_estimate); ``noise="none"`` is the DLT
    alone.  Returns H and a :class:`RefineInfo`."""
    fn = "homography_estimate"
    s, d = _core.pair(src, dst, fn, 4)
    cost = _cost(noise, fn)
    n = s.shape[0]
    tol = _core.check_tol(tol, fn)
    opt = refine_options(max_iter, ftol, xtol, fn)
    out, po = mat3_out()
    shat = np.empty((n, 2))
    info = new_sized("p2_refine_info *")
    rc = lib.p2_homography_estimate(po, ptr("double *", shat), info, n,
                                    ptr("double *", s),
                                    ptr("double *", d), cost, opt, tol,
                                    ffi.NULL, 0)
    if rc:
        raise _core.error(fn, rc, {"src": s, "dst": d}, invalid=_REFINE_INVALID)
    return out, _info(info, cost, shat)


def _homography_ml(src: np.ndarray, dst: np.ndarray, weights: Any, tol: float,
                   noise: str = "second", max_iter: int = 0, ftol: float = 0.0,
                   xtol: float = 0.0) -> Tuple[np.ndarray, RefineInfo]:
    """homography(..., method="ml"): the normalised DLT, then the
    maximum-likelihood refinement of the noise model (p2_homography_estimate)."""
    if weights is not None:
        raise InvalidArgument("homography: method 'ml' takes no weights")
    return homography_estimate(src, dst, noise=noise, tol=tol, max_iter=max_iter, ftol=ftol,
                               xtol=xtol)
