"""Line segments of a picture by the LSD method (segments.c,
segments_region.c, segments_nfa.c; ``man p2_line_segments``).

Images are numpy arrays of shape (h, w) or (h, w, c), c = 1..4, of uint8,
uint16 or float32 (grey of 0..1), as for :func:`p2geom.warp`; colour
(RGB, RGBA) is converted to grey by the Rec. 601 luma weights, a grey with
alpha keeps its grey.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from . import _core
from ._core import InvalidArgument, ffi, lib

__all__ = ["line_segments", "line_segments_work_size"]

_TYPES = {np.dtype(np.uint8): lib.P2_SAMPLE_U8, np.dtype(np.uint16): lib.P2_SAMPLE_U16,
          np.dtype(np.float32): lib.P2_SAMPLE_F32}
_FULL = {np.dtype(np.uint8): 255.0, np.dtype(np.uint16): 65535.0, np.dtype(np.float32): 1.0}
_LUMA = np.array([0.299, 0.587, 0.114], dtype=np.float32)


def _grey(image: Any, fn: str = "line_segments") -> np.ndarray:
    """A 2-D array of one of the three sample types, the picture's grey."""
    a = _core.samples(image, fn, kinds="uint8, uint16 or float32")
    if a.dtype not in _TYPES:
        raise InvalidArgument(f"{fn}: image must be uint8, uint16 or float32, not {a.dtype}")
    if a.ndim == 3 and 1 <= a.shape[2] <= 4:
        if a.shape[2] <= 2:           # grey, grey + alpha
            a = a[:, :, 0]
        else:                         # RGB, RGBA: float grey of 0..1
            full = _FULL[a.dtype]
            a = (a[:, :, :3].astype(np.float32) @ _LUMA) / np.float32(full)
    if a.ndim != 2:
        raise InvalidArgument(f"{fn}: image must have shape (h, w) or (h, w, c) with c in "
                              f"1..4, not {a.shape}")
    if a.shape[0] < 1 or a.shape[1] < 1:
        raise InvalidArgument(f"{fn}: image must have h, w >= 1, not {a.shape}")
    if a.strides[1] != a.dtype.itemsize or a.strides[0] < a.shape[1] * a.dtype.itemsize:
        a = np.ascontiguousarray(a)
    return a


def _options(scale: Any, log_eps: Any, fn: str):
    opt = _core.new_sized("p2_segments_options *")
    opt.scale = _core.number(scale, fn, "scale", 1 / 256, 1.0)
    opt.log_eps = _core.number(log_eps, fn, "log_eps")
    return opt


_SEGMENTS_INVALID = ("the picture is too large: a side above 2^24, or 2^32 points or more "
                     "after resampling by scale")


def line_segments_work_size(width: int, height: int, *, scale: float = 0.8) -> int:
    """The bytes of workspace p2_line_segments uses on a width x height
    picture (p2_line_segments_work_size); the Python function lets the
    library allocate it."""
    fn = "line_segments_work_size"
    w = _core.integer(width, fn, "width", 1, 1 << 24)
    h = _core.integer(height, fn, "height", 1, 1 << 24)
    out = ffi.new("size_t *")
    rc = lib.p2_line_segments_work_size(out, w, h, _options(scale, 0.0, fn))
    if rc:
        raise _core.error(fn, rc, invalid=_SEGMENTS_INVALID)
    return int(out[0])


def line_segments(image: Any, *, scale: float = 0.8, log_eps: float = 0.0) -> np.ndarray:
    """The line segments of a picture, an (n, 6) float64 array of rows
    (x1, y1, x2, y2, width, -log10 NFA), strongest gradients first
    (p2_line_segments).

    Pixel (x, y) is ``image[y, x]``, centred on the point (x, y); a
    segment is oriented, the gradient across it (dark to bright) along
    (y2 - y1, x1 - x2).
    ``scale`` in [1/256, 1]: the picture is resampled by it first (after a
    Gaussian of deviation 0.6 / scale; 1: at full resolution, unsmoothed);
    ``log_eps``: a segment's NFA is at most 10^-log_eps, as many false
    detections expected in noise (0: one, the paper's)."""
    fn = "line_segments"
    a = _grey(image)
    opt = _options(scale, log_eps, fn)
    im = ffi.new("p2_image *")
    im.height, im.width = a.shape
    im.channels = 1
    im.type = _TYPES[a.dtype]
    im.stride = a.strides[0]
    im.data = ffi.cast("void *", a.ctypes.data)
    count = ffi.new("size_t *")
    # room for the segments of most pictures; the exact count otherwise
    cap = max(256, a.shape[0] * a.shape[1] // 256)
    for _ in range(2):
        out = np.empty((cap, 6))
        rc = lib.p2_line_segments(ffi.from_buffer("double[]", out), count, cap, im, opt,
                                  ffi.NULL, 0)
        if rc != lib.P2_ERANGE:
            break
        cap = int(count[0])
    if rc:
        raise _core.error(fn, rc, invalid=_SEGMENTS_INVALID)
    return out[:int(count[0])].copy()
