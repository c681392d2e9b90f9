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

from . import _core
from ._core import Size
from ._core import InvalidArgument, ffi, lib, mat3_out, ptr

__all__ = ["vanishing_point", "vanishing_points", "rectify_auto"]

_INT_MAX = 2 ** 31 - 1
_VP_MAX = 8  # P2_VP_MAX, a #define cffi does not see
_SIZE_MAX = 2 ** 63 - 1
_LEVELS = {"affine": lib.P2_RECTIFY_AFFINE, "metric": lib.P2_RECTIFY_METRIC}
_LEVEL_NAMES = {lib.P2_RECTIFY_NONE: "none", lib.P2_RECTIFY_AFFINE: "affine",
                lib.P2_RECTIFY_METRIC: "metric"}
_SOURCES = {lib.P2_SOURCE_NONE: "none", lib.P2_SOURCE_CAMERA: "camera",
            lib.P2_SOURCE_PAIRS: "pairs", lib.P2_SOURCE_FRONTAL: "frontal"}


def _segments(s: Any, fn: str, name: str = "segments", least: int = 0) -> np.ndarray:
    """s as a C-contiguous float64 (n, 4) array, n >= least: (n, 4) as it
    is (or cv2.HoughLinesP's (n, 1, 4)), (n, 6) detector rows cut to their
    first four columns."""
    a = _core.real(s, fn, name)
    if a.ndim == 1 and a.shape[0] in (4, 6):
        a = a.reshape(1, -1)
    if a.ndim == 3 and a.shape[1] == 1:
        a = a.reshape(a.shape[0], a.shape[2])
    if a.ndim != 2 or a.shape[1] not in (4, 6):
        raise InvalidArgument(f"{fn}: {name} must have shape (n, 4), (n, 1, 4) or (n, 6), not "
                              f"{a.shape}")
    if a.shape[0] < least:
        raise InvalidArgument(f"{fn}: {a.shape[0]} segments, at least {least} needed")
    return np.ascontiguousarray(a[:, :4]) if a.shape[1] == 6 else a


def vanishing_point(segments: Any, weights: Any = None, tol: float = 1e-10, *,
                    full: bool = False):
    """The maximum-likelihood vanishing point (3,) of n >= 2 segments, finite
    or ideal: the point whose lines pass nearest the segments' endpoints
    (p2_vanishing_point_fit).  ``weights`` (n,) are relative, >= 0.  With
    ``full=True``: (vp, cov, rms), cov the (3, 3) covariance of vp for one
    pixel of endpoint noise, rms the endpoints' RMS distance to their lines."""
    fn = "vanishing_point"
    s = _segments(segments, fn, least=2)
    n = s.shape[0]
    w, wp = _core.weights(weights, fn, n)
    t = _core.check_tol(tol, fn)
    full = _core.flag(full, fn, "full")
    vp = np.empty(3)
    cov = np.empty((3, 3))
    rms = ffi.new("double *")
    rc = lib.p2_vanishing_point_fit(ptr("p2_vec3 *", vp),
                                    ptr("p2_mat3 *", cov) if full else ffi.NULL, rms, n,
                                    ptr("double *", s), wp, t)
    if rc:
        raise _core.error(fn, rc, {"segments": s, "weights": w}, cname="p2_vanishing_point_fit")
    return (vp, cov, float(rms[0])) if full else vp


def _vp_options(min_support: int, max_iter: int, confidence: float, seed: int):
    fn = "vanishing_points"
    opt = _core.new_sized("p2_vp_options *")
    opt.min_support = _core.integer(min_support, fn, "min_support", 0, _INT_MAX)
    opt.max_iter = _core.integer(max_iter, fn, "max_iter", 0, _INT_MAX)
    opt.confidence = _core.number(confidence, fn, "confidence", 0.0, 1.0)
    opt.seed = _core.integer(seed, fn, "seed", 0, 2 ** 64 - 1)
    return opt


def vanishing_points(segments: Any, k: int = 3, threshold: float = 1.5, *, min_support: int = 0,
                     max_iter: int = 0, confidence: float = 0.0,
                     seed: int = 0) -> Tuple[np.ndarray, np.ndarray]:
    """Up to k (1..8) dominant vanishing points of the segments, robustly
    (p2_vanishing_points): (vps, labels), vps of shape (m, 3), m <= k, the
    best supported first, and labels (n,) the index of each segment's
    vanishing point or -1.  ``threshold`` is the endpoints' distance in
    pixels; 0 in an option is its default; the same seed, the same result."""
    fn = "vanishing_points"
    s = _segments(segments, fn, least=2)
    n = s.shape[0]
    k = _core.integer(k, fn, "k", 1, 8)
    t = _core.number(threshold, fn, "threshold", 0.0, open_lo=True)
    opt = _vp_options(min_support, max_iter, confidence, seed)
    count = ffi.new("size_t *")
    vps = np.empty((8, 3))
    labels = np.empty(n, dtype=np.intc)
    rc = lib.p2_vanishing_points(count, ptr("p2_vec3 *", vps), ptr("int *", labels), n,
                                 ptr("double *", s), k, t, opt)
    if rc:
        raise _core.error(fn, rc, {"segments": s})
    return vps[:int(count[0])].copy(), labels


def _grey(image: Any, fn: str) -> np.ndarray:
    a = _core.samples(image, fn, "source", "an image or segments")
    if a.ndim not in (2, 3):
        raise InvalidArgument(f"{fn}: an image must have 2 or 3 dimensions, not {a.ndim} "
                              "(segments need image_size)")
    if a.ndim == 3:
        c = a.shape[2]
        rgb = a[..., :3].astype(np.float32) if c >= 3 else a[..., 0].astype(np.float32)
        if c >= 3:
            return (0.299 * rgb[..., 0] + 0.587 * rgb[..., 1] + 0.114 * rgb[..., 2]).astype(np.float32)
        return rgb
    return a


_NO_PLANE = ("fewer than two families of parallel lines of one plane in the segments (fewer "
             "than four segments, the endpoints all one point, or the region on the vanishing "
             "line)")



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
    fn = "rectify_auto"
    if image_size is None:
        from . import line_segments  # the detector
        from ._segments import _grey as _detector_grey
        img = _detector_grey(_grey(source, fn), fn)  # the checks of line_segments, named
        segs = _segments(line_segments(img), fn)
        width, height = int(img.shape[1]), int(img.shape[0])
    else:
        segs = _segments(source, fn, "source")
        width, height = _core.sizes(image_size, fn, "image_size", 1)
    opt = _core.new_sized("p2_rectify_auto_options *")
    opt.threshold = _core.number(threshold, fn, "threshold", 0.0, open_lo=True)
    opt.max_vps = _core.integer(max_vps, fn, "max_vps", 0, _VP_MAX)
    if opt.max_vps == 1:
        raise InvalidArgument(f"{fn}: max_vps must be 0 (4) or in [2, {_VP_MAX}], not 1")
    opt.level = _core.choice(level, _LEVELS, fn, "level")
    opt.max_scale = _core.number(max_scale, fn, "max_scale", 0.0, open_lo=True)
    opt.seed = _core.integer(seed, fn, "seed", 0, 2 ** 64 - 1)
    info = _core.new_sized("p2_rectify_auto_info *")
    size = ffi.new("size_t[2]")
    isz = ffi.new("size_t[2]", [width, height])
    h, hp = mat3_out()
    n = segs.shape[0]
    labels = np.empty(n, dtype=np.intc)
    rc = lib.p2_rectify_auto(hp, size, info, ptr("int *", labels), n, ptr("double *", segs), isz, opt)
    if rc == lib.P2_EDEGENERATE:  # no two families: the photo as it is, and why
        return np.eye(3), Size(width, height), SimpleNamespace(
            level="none", source="none", vps=np.zeros((0, 3)), support=(), horizon=None,
            focal=0.0, families=0, reason=_NO_PLANE, segments=segs,
            labels=np.full(n, -1, dtype=np.intc))
    if rc:
        raise _core.error(fn, rc, {"segments": segs})
    vps = np.array([list(info.vp[0].v), list(info.vp[1].v)])
    return h, Size(int(size[0]), int(size[1])), SimpleNamespace(
        level=_LEVEL_NAMES[info.level], source=_SOURCES[info.source], vps=vps,
        support=(int(info.support[0]), int(info.support[1])),
        horizon=np.array(list(info.horizon.v)), focal=float(info.focal),
        families=int(info.families), reason="", segments=segs, labels=labels)

