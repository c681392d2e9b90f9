"""Vanishing points of line segments and the automatic rectification of a
photographed plane (vanishing.c, vanishing_search.c, rectify_auto.c).

Segments are (n, 4) arrays of x1, y1, x2, y2, or the (n, 6) rows of
``p2geom.line_segments`` (whose first four columns are used).  Vanishing
points are homogeneous 3-vectors, unit, largest entry positive.
"""
from __future__ import annotations

from types import SimpleNamespace
from typing import Any, Optional, Tuple

import numpy as np

from . import _fast
from ._args import Size
from ._core import DEFAULT_TOL, InvalidArgument, Degenerate, check, ffi, lib, mat3_out, ptr, real

__all__ = ["vanishing_point", "vanishing_points", "rectify_auto"]

_INT_MAX = 2 ** 31 - 1
_SIZE_MAX = 2 ** 63 - 1
_LEVELS = {"affine": lib.P2_RECTIFY_AFFINE, "metric": lib.P2_RECTIFY_METRIC}
_LEVEL_NAMES = {lib.P2_RECTIFY_NONE: "none", lib.P2_RECTIFY_AFFINE: "affine",
                lib.P2_RECTIFY_METRIC: "metric"}
_SOURCES = {lib.P2_SOURCE_NONE: "none", lib.P2_SOURCE_CAMERA: "camera",
            lib.P2_SOURCE_PAIRS: "pairs", lib.P2_SOURCE_FRONTAL: "frontal"}


def _segments(s: Any, name: str = "segments") -> np.ndarray:
    """s as a C-contiguous float64 (n, 4) array: (n, 4) as it is, (n, 6)
    detector rows cut to their first four columns."""
    a = real(s, name)
    if a.ndim == 1 and a.shape[0] in (4, 6):
        a = a.reshape(1, -1)
    if a.ndim != 2 or a.shape[1] not in (4, 6):
        raise InvalidArgument(f"{name} must have shape (n, 4) or (n, 6), not {a.shape}")
    if a.shape[1] == 6:
        a = np.ascontiguousarray(a[:, :4])
    return a


def vanishing_point(segments: Any, weights: Any = None, tol: float = 1e-10, *,
                    full: bool = False):
    """The maximum-likelihood vanishing point (3,) of n >= 2 segments, finite
    or ideal: the point whose lines pass nearest the segments' endpoints
    (p2_vanishing_point_fit).  ``weights`` (n,) are relative, >= 0.  With
    ``full=True``: (vp, cov, rms), cov the (3, 3) covariance of vp for one
    pixel of endpoint noise, rms the endpoints' RMS distance to their lines."""
    s = _segments(segments)
    n = s.shape[0]
    wp = ffi.NULL
    if weights is not None:
        w = real(weights, "weights")
        if w.shape != (n,):
            raise InvalidArgument(f"weights must have shape ({n},), not {w.shape}")
        wp = ptr("double *", w)
    vp = np.empty(3)
    cov = np.empty((3, 3))
    rms = ffi.new("double *")
    check(lib.p2_vanishing_point_fit(ptr("p2_vec3 *", vp), ptr("p2_mat3 *", cov) if full else ffi.NULL,
                                     rms, n, ptr("double *", s), wp, tol))
    return (vp, cov, float(rms[0])) if full else vp


def _vp_options(min_support: int, max_iter: int, confidence: float, seed: int):
    opt = ffi.new("p2_vp_options *")
    opt.size = ffi.sizeof("p2_vp_options")
    opt.min_support = _fast.integer(min_support, "vanishing_points", "min_support", 0, _INT_MAX)
    opt.max_iter = _fast.integer(max_iter, "vanishing_points", "max_iter", 0, _INT_MAX)
    opt.confidence = confidence
    opt.seed = _fast.integer(seed, "vanishing_points", "seed", 0, 2 ** 64 - 1)
    return opt


def vanishing_points(segments: Any, k: int = 3, threshold: float = 1.5, *, min_support: int = 0,
                     max_iter: int = 0, confidence: float = 0.0,
                     seed: int = 0) -> Tuple[np.ndarray, np.ndarray]:
    """Up to k (1..8) dominant vanishing points of the segments, robustly
    (p2_vanishing_points): (vps, labels), vps of shape (m, 3), m <= k, the
    best supported first, and labels (n,) the index of each segment's
    vanishing point or -1.  ``threshold`` is the endpoints' distance in
    pixels; 0 in an option is its default; the same seed, the same result."""
    s = _segments(segments)
    n = s.shape[0]
    k = _fast.integer(k, "vanishing_points", "k", 0, _SIZE_MAX)
    opt = _vp_options(min_support, max_iter, confidence, seed)
    count = ffi.new("size_t *")
    vps = np.empty((8, 3))
    labels = np.empty(n, dtype=np.intc)
    check(lib.p2_vanishing_points(count, ptr("p2_vec3 *", vps), ptr("int *", labels), n,
                                  ptr("double *", s), k, threshold, opt))
    return vps[:int(count[0])].copy(), labels


def _grey(image: Any) -> np.ndarray:
    a = np.asarray(image)
    if a.ndim == 3:
        c = a.shape[2]
        rgb = a[..., :3].astype(np.float32) if c >= 3 else a[..., 0].astype(np.float32)
        if c >= 3:
            return (0.299 * rgb[..., 0] + 0.587 * rgb[..., 1] + 0.114 * rgb[..., 2]).astype(np.float32)
        return rgb
    return a


def rectify_auto(source: Any, *, image_size: Optional[Tuple[int, int]] = None,
                 threshold: float = 1.5, max_vps: int = 4, level: str = "metric",
                 max_scale: float = 2.0, seed: int = 0) -> Tuple[np.ndarray, Size, Any]:
    """(H, size, info): the frontal view of a photographed plane
    (p2_rectify_auto), size a :class:`p2geom.Size` (width, height), its
    ``.shape`` (height, width).  ``source`` is the photo (an image array;
    colour is made grey and its segments found by ``p2geom.line_segments``)
    or its segments with ``image_size=(width, height)``.  H and the size go
    straight into ``p2geom.warp(photo, H, size)``; H is in its natural form
    (|h33| = 1, README "Semantics").

    info.level is "metric" (angles and length ratios of the plane),
    "affine" (parallels and the families' right angle; the aspect ratio is
    unknown) or "none" (no two families of one plane: H is the identity and
    the shape the photo's); info.source ("camera", "frontal" or "none"),
    info.vps (2, 3) the vanishing points used (the one made vertical
    first), info.support, info.horizon, info.focal (pixels, 0 if none),
    info.families, info.reason (why "none"), and info.segments, info.labels:
    the segments used and each one's family (0, 1 as info.vps, or -1)."""
    if image_size is None:
        img = np.asarray(source)
        if img.ndim not in (2, 3):
            raise InvalidArgument(f"an image must have 2 or 3 dimensions, not {img.ndim} "
                                  "(segments need image_size)")
        from . import line_segments  # the detector
        segs = _segments(line_segments(_grey(img)))
        width, height = int(img.shape[1]), int(img.shape[0])
    else:
        segs = _segments(source)
        width = _fast.integer(image_size[0], "rectify_auto", "image_size[0]", 0, _SIZE_MAX)
        height = _fast.integer(image_size[1], "rectify_auto", "image_size[1]", 0, _SIZE_MAX)
    if level not in _LEVELS:
        raise InvalidArgument(f"level must be 'metric' or 'affine', not {level!r}")
    opt = ffi.new("p2_rectify_auto_options *")
    opt.size = ffi.sizeof("p2_rectify_auto_options")
    opt.threshold = threshold
    opt.max_vps = _fast.integer(max_vps, "rectify_auto", "max_vps", 0, _INT_MAX)
    opt.level = _LEVELS[level]
    opt.max_scale = max_scale
    opt.seed = _fast.integer(seed, "rectify_auto", "seed", 0, 2 ** 64 - 1)
    info = ffi.new("p2_rectify_auto_info *")
    info.size = ffi.sizeof("p2_rectify_auto_info")
    size = ffi.new("size_t[2]")
    isz = ffi.new("size_t[2]", [width, height])
    h, hp = mat3_out()
    n = segs.shape[0]
    labels = np.empty(n, dtype=np.intc)
    rc = lib.p2_rectify_auto(hp, size, info, ptr("int *", labels), n, ptr("double *", segs), isz, opt)
    try:
        check(rc)
    except Degenerate as e:
        # no two families: the photo as it is, and why
        if width < 1 or height < 1:
            raise
        return np.eye(3), Size(width, height), SimpleNamespace(
            level="none", source="none", vps=np.zeros((0, 3)), support=(), horizon=None,
            focal=0.0, families=0, reason=str(e), segments=segs,
            labels=np.full(n, -1, dtype=np.intc))
    vps = np.array([list(info.vp[0].v), list(info.vp[1].v)])
    return _fast.natural(h, None, DEFAULT_TOL), Size(int(size[0]), int(size[1])), SimpleNamespace(
        level=_LEVEL_NAMES[info.level], source=_SOURCES[info.source], vps=vps,
        support=(int(info.support[0]), int(info.support[1])),
        horizon=np.array(list(info.horizon.v)), focal=float(info.focal),
        families=int(info.families), reason="", segments=segs, labels=labels)

