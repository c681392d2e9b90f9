"""Images: warping under an oriented homography and the rectifications of
the plane (warp.c, warp_bounds.c, rectify.c, rectify_lines.c).

Images are numpy arrays of shape (h, w) or (h, w, c), c = 1..4, of uint8,
uint16, int16, float32 or float64; pixel (x, y) is ``image[y, x]`` and is centred on the
point (x, y), OpenCV's convention.  A homography maps source to destination
coordinates and is oriented: only the pixels whose preimage has w > 0 are
drawn (see ``man p2_warp``).
"""
from __future__ import annotations

import os
import threading
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np

from . import _args, _fast
from ._args import Size, shape2, sizes
from ._core import (DEFAULT_TOL, Degenerate, IdealPoint, InvalidArgument, NonFinite,
                    OutOfRange, check, ffi, lib, mat3_in, mat3_out,
                    points, vec3_in)

__all__ = ["Size", "warp", "warp_bounds", "warp_fit", "rectify_corners", "rectify_affine",
           "rectify_metric", "dual_conic_from_orthogonal_lines",
           "dual_conic_from_orthogonal_lines_affine"]

_TYPES = {np.dtype(np.uint8): lib.P2_SAMPLE_U8, np.dtype(np.uint16): lib.P2_SAMPLE_U16,
          np.dtype(np.int16): lib.P2_SAMPLE_S16, np.dtype(np.float32): lib.P2_SAMPLE_F32,
          np.dtype(np.float64): lib.P2_SAMPLE_F64}
_INTERP = {"nearest": lib.P2_INTERP_NEAREST, "bilinear": lib.P2_INTERP_BILINEAR,
           "bicubic": lib.P2_INTERP_BICUBIC}
_BORDER = {"constant": lib.P2_BORDER_CONSTANT, "replicate": lib.P2_BORDER_REPLICATE,
           "transparent": lib.P2_BORDER_TRANSPARENT, "reflect": lib.P2_BORDER_REFLECT,
           "reflect101": lib.P2_BORDER_REFLECT101, "wrap": lib.P2_BORDER_WRAP}
P2_WARP_INVERSE = 1  # p2geom.h's #define, which cffi does not see


def _pixels_contiguous(a: np.ndarray) -> bool:
    """Each row of a is one run of samples (rows may be apart: a crop)."""
    item = a.dtype.itemsize
    c = a.shape[2] if a.ndim == 3 else 1
    if a.ndim == 3 and a.strides[2] != item:
        return False
    return a.strides[1] == c * item and a.strides[0] >= a.shape[1] * c * item


def _check_image(a: np.ndarray, name: str) -> None:
    if a.ndim not in (2, 3) or (a.ndim == 3 and not 1 <= a.shape[2] <= 4):
        raise InvalidArgument(f"{name} must have shape (h, w) or (h, w, c) with c in 1..4, "
                              f"not {a.shape}")
    if a.dtype.newbyteorder("=") not in _TYPES:
        raise InvalidArgument(f"{name} must be uint8, uint16, int16, float32 or float64, "
                              f"not {a.dtype}")


def _image(a: np.ndarray, name: str, writable: bool):
    """The p2_image of a (h, w[, c]) array, without a copy: the descriptor
    points into the array's own buffer."""
    _check_image(a, name)
    if writable and not a.flags.writeable:
        raise InvalidArgument(f"{name} must be writable")
    im = ffi.new("p2_image *")
    im.height, im.width = a.shape[0], a.shape[1]
    im.channels = a.shape[2] if a.ndim == 3 else 1
    im.type = _TYPES[a.dtype.newbyteorder("=")]
    im.stride = a.strides[0]
    im.data = ffi.cast("void *", a.ctypes.data)
    return im


def _source(image: Any) -> np.ndarray:
    a = np.asarray(image)
    if a.dtype.newbyteorder("=") in _TYPES:
        a = a.astype(a.dtype.newbyteorder("="), copy=False)
    if a.ndim in (2, 3) and a.size and not _pixels_contiguous(a):
        a = np.ascontiguousarray(a)
    return a


def _cores() -> int:
    """The number of processors this process may run on (its affinity
    mask where the system has one), at least 1."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


# The threads of the row bands, shared by every warp (a pool of the
# binding, not of the C library, which keeps none): made on first use,
# grown when a call asks for more.
_pool: Optional[ThreadPoolExecutor] = None
_pool_size = 0
_pool_lock = threading.Lock()


def _forget_pool() -> None:
    """In a child after fork the pool's threads are not there: the child
    makes a pool of its own on first use, not relying on the parent's."""
    global _pool, _pool_size, _pool_lock
    _pool, _pool_size, _pool_lock = None, 0, threading.Lock()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_pool)

# A band is at least this many destination pixels (and a multiple of 16
# rows, the C warp's band): below it a thread costs more than it saves.
_BAND_PIXELS = 1 << 16


def _executor(n: int) -> ThreadPoolExecutor:
    global _pool, _pool_size
    with _pool_lock:
        if _pool is None or _pool_size < n:
            old = _pool
            _pool, _pool_size = ThreadPoolExecutor(max_workers=n,
                                                   thread_name_prefix="p2geom-warp"), n
            if old is not None:
                old.shutdown(wait=False)
        return _pool


def _bands(begin: int, end: int, width: int, threads: int):
    """[begin, end) split into at most ``threads`` bands of whole multiples
    of 16 rows (the last one the rest), none under _BAND_PIXELS pixels."""
    rows = end - begin
    n = min(threads, max(1, rows * width // _BAND_PIXELS), max(1, rows // 16))
    if n <= 1:
        return [(begin, end)]
    step = -(-rows // n)
    step = -(-step // 16) * 16
    return [(b, min(b + step, end)) for b in range(begin, end, step)]


def _run_bands(di, si, hp, opt, begin: int, end: int, width: int, threads: int) -> None:
    """p2_warp over the rows [begin, end) in bands on the shared threads;
    the GIL is released during each call (cffi), so the bands run at once.
    Every band validates the same arguments: they all fail, writing
    nothing, or all succeed."""
    bands = _bands(begin, end, width, threads)
    if len(bands) == 1:
        opt.row_begin, opt.row_end = begin, end
        check(lib.p2_warp(di, si, hp, opt))
        return
    def one(band):
        o = ffi.new("p2_warp_options *")
        ffi.memmove(o, opt, ffi.sizeof("p2_warp_options"))
        o.row_begin, o.row_end = band
        return lib.p2_warp(di, si, hp, o)
    codes = list(_executor(len(bands)).map(one, bands))
    for rc in codes:
        check(rc)


def warp(image: Any, H: Any, shape: Union[Size, Tuple[int, int], None] = None, *,
         interpolation: str = "bilinear", border: str = "constant",
         fill: Union[float, Sequence[float]] = 0, out: Optional[np.ndarray] = None,
         inverse: bool = False, rows: Optional[Tuple[int, int]] = None,
         tol: float = 0.0, threads: Optional[int] = None) -> np.ndarray:
    """The image resampled under H (source to destination; ``inverse=True``
    for destination to source), into a new (h, w[, c]) array of ``shape``
    or into ``out``.  ``shape`` is a :class:`p2geom.Size` (width, height),
    as the rectifications return it, or a plain numpy shape (h, w) as in
    1.1; default the source's.

    ``interpolation``: "nearest", "bilinear" or "bicubic" (a = -0.75);
    ``border``: "constant" (``fill``, a number or one per channel),
    "replicate", "transparent" (pixels outside are left as in ``out``),
    "reflect", "reflect101" or "wrap" (OpenCV's BORDER_REFLECT, _101 and
    _WRAP); ``rows``: (begin, end), only those destination rows.  A
    C-contiguous array, or a view whose rows are apart (a crop), is read in
    place (p2_warp).

    ``threads``: the rows are done in bands on that many threads at most
    (None: the processors this process may use; 1: on the
    calling thread only), with the GIL released; the pixels are the same
    for any number.

    A stack: with H of shape (n, 3, 3) the image is a stack of n images,
    shape (n, h, w[, c]), image k warped by H[k] into out[k] of the
    (n, h', w'[, c]) result (one image under n maps:
    ``np.broadcast_to(image, (n,) + image.shape)``, no copy)."""
    if threads is None:
        threads = _cores()
    elif isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise InvalidArgument(f"threads must be None or an integer >= 1, not {threads!r}")
    if np.ndim(H) == 3:
        return _warp_stack(image, H, shape, interpolation=interpolation, border=border,
                           fill=fill, out=out, inverse=inverse, rows=rows, tol=tol,
                           threads=threads)
    src = _source(image)
    _check_image(src, "image")
    if interpolation not in _INTERP:
        raise InvalidArgument(f"interpolation must be one of {sorted(_INTERP)}, not {interpolation!r}")
    if border not in _BORDER:
        raise InvalidArgument(f"border must be one of {sorted(_BORDER)}, not {border!r}")
    hk, hp = mat3_in(H, "H")
    c = src.shape[2] if src.ndim == 3 else 1
    if out is None:
        shape = src.shape[:2] if shape is None else shape2(shape, "warp")
        # every pixel is written but under a transparent border, whose
        # pixels outside are left as they are: zeros then
        alloc = np.zeros if border == "transparent" else np.empty
        out = alloc(tuple(shape) + src.shape[2:], dtype=src.dtype)
    elif out.dtype != src.dtype or out.shape[2:] != src.shape[2:]:
        raise InvalidArgument(f"out must be {src.dtype} with {c} channels like the image, "
                              f"not {out.dtype} of shape {out.shape}")
    if not _pixels_contiguous(out):
        raise InvalidArgument("out must have contiguous rows")
    fills = np.asarray(fill, dtype=np.float64)
    if fills.ndim == 0:
        fills = np.full(c, float(fills))
    if fills.shape != (c,):
        raise InvalidArgument(f"fill must be a number or {c} numbers, not {np.shape(fill)}")
    opt = ffi.new("p2_warp_options *")
    opt.size = ffi.sizeof("p2_warp_options")
    opt.interpolation = _INTERP[interpolation]
    opt.border = _BORDER[border]
    opt.flags = P2_WARP_INVERSE if inverse else 0
    for k in range(c):
        opt.fill[k] = float(fills[k])
    b, e = 0, out.shape[0]
    if rows is not None:
        b, e = int(rows[0]), int(rows[1])
        if not 0 <= b <= e <= out.shape[0]:
            raise InvalidArgument(f"rows must be (begin, end) within 0..{out.shape[0]}, not {rows}")
        if b == e:  # nothing to do (and row_end 0 would mean every row in C)
            return out
    opt.tol = tol
    di, si = _image(out, "out", True), _image(src, "image", False)
    _run_bands(di, si, hp, opt, b, e, out.shape[1], int(threads))
    return out


def _warp_stack(image: Any, H: Any, shape: Optional[Tuple[int, int]], *,
                out: Optional[np.ndarray], **options: Any) -> np.ndarray:
    """warp() of image[k] under H[k], k = 0..n-1, into out[k]."""
    hs = np.asarray(H, dtype=np.float64)
    images = np.asarray(image)
    n = hs.shape[0]
    if hs.shape[1:] != (3, 3):
        raise InvalidArgument(f"H must have shape (3, 3) or (n, 3, 3), not {hs.shape}")
    if images.ndim not in (3, 4) or images.shape[0] != n:
        raise InvalidArgument(f"with H of shape {hs.shape} the image must be a stack of "
                              f"shape ({n}, h, w[, c]), not {images.shape}")
    if n == 0:
        raise InvalidArgument("the stack is empty")
    _check_image(images[0], "image[0]")
    if out is None:
        shape = images.shape[1:3] if shape is None else shape2(shape, "warp")
        alloc = np.zeros if options.get("border") == "transparent" else np.empty
        out = alloc((n,) + tuple(shape) + images.shape[3:], dtype=images.dtype)
    elif out.ndim != images.ndim or out.shape[0] != n:
        raise InvalidArgument(f"out must be a stack of {n} images like the image, "
                              f"not of shape {out.shape}")
    # every map checked on a 1 x 1 picture first, so that a bad H[k]
    # raises before out[0 .. k) is written
    probe = dict(options, rows=None)
    for k in range(n):
        warp(images[k, :1, :1], hs[k], (1, 1), **probe)
    for k in range(n):
        warp(images[k], hs[k], out=out[k], **options)
    return out


def warp_bounds(H: Any, width: float, height: float) -> np.ndarray:
    """(xmin, ymin, xmax, ymax) of the image of a width x height picture
    under H; raises IdealPoint when the picture crosses the vanishing line
    or lies behind it (p2_warp_bounds)."""
    hk, hp = mat3_in(H, "H")
    box = np.empty(4)
    check(lib.p2_warp_bounds(ffi.from_buffer("double[]", box), hp, float(width), float(height)))
    return box


def warp_fit(H: Any, width: float, height: float, out_width: float,
             out_height: float) -> np.ndarray:
    """S H, S the scale and translation that fit the image of the picture
    into an out_width x out_height one, centred (p2_warp_fit)."""
    hk, hp = mat3_in(H, "H")
    out, po = mat3_out()
    check(lib.p2_warp_fit(po, hp, float(width), float(height), float(out_width),
                          float(out_height)))
    return out


_RULES_CORNERS = {
    Degenerate: "the corners are not a convex quadrilateral in the order top-left, "
                "top-right, bottom-right, bottom-left (they cross, three are collinear to "
                "tol, or two coincide)",
    OutOfRange: "a side taken from the corners (size 0) is above 2^30 pixels",
    InvalidArgument: "a size is above 2^30 pixels"}
_ASPECTS = {lib.P2_ASPECT_GIVEN: "given", lib.P2_ASPECT_MEAN: "mean",
            lib.P2_ASPECT_CAMERA: "camera"}


def rectify_corners(corners: Any, size: Optional[Tuple[int, int]] = None,
                    tol: float = DEFAULT_TOL, *, image_size: Optional[Tuple[int, int]] = None,
                    full: bool = False):
    """(H, size) that rectify a photographed rectangle from its four corners
    (4, 2) (or OpenCV's (4, 1, 2)): top-left, top-right, bottom-right,
    bottom-left.  ``size`` (width, height), 0 or None for the mean side
    lengths (p2_rectify_corners).  The size returned is a
    :class:`p2geom.Size` (width, height), which ``warp(photo, H, size)``
    takes as it is; H is in its natural form (README, "Semantics": the
    corners in front, |h33| = 1).  With the photo's ``image_size`` (width,
    height), a size not given has the rectangle's true aspect ratio, from
    the focal length of a camera of square pixels centred on the photo, or
    the mean sides when it is not recoverable (p2_rectify_corners_camera);
    then ``full=True`` returns (H, size, aspect, focal), aspect "camera",
    "mean" or "given" saying which was used, focal in pixels (0 if none)."""
    fn = "rectify_corners"
    c = _args.points(corners, fn, "corners")
    if c.shape[0] != 4:
        raise InvalidArgument(f"{fn}: corners must have shape (4, 2), not {c.shape}")
    w, h = (0, 0) if size is None else sizes(size, fn, "size")
    t = _fast.check_tol(tol, fn)
    full = _args.flag(full, fn, "full")
    out, po = mat3_out()
    got = ffi.new("size_t[2]")
    arrays = {"corners": c}
    if image_size is None:
        rc = lib.p2_rectify_corners(po, got, ffi.from_buffer("double[]", c), w, h, t)
        if rc:
            raise _args.fail(fn, rc, _RULES_CORNERS, arrays)
        return _fast.natural(out, c, DEFAULT_TOL), Size(int(got[0]), int(got[1]))
    iw, ih = sizes(image_size, fn, "image_size", 1)
    isz = ffi.new("size_t[2]", [iw, ih])
    aspect, focal = ffi.new("int *"), ffi.new("double *")
    rc = lib.p2_rectify_corners_camera(po, got, aspect, focal, ffi.from_buffer("double[]", c),
                                       w, h, isz, t)
    if rc:
        raise _args.fail(fn, rc, _RULES_CORNERS, arrays)
    h_, got_ = _fast.natural(out, c, DEFAULT_TOL), Size(int(got[0]), int(got[1]))
    if not full:
        return h_, got_
    return h_, got_, _ASPECTS[aspect[0]], float(focal[0])


def _point(x: Any, name: str) -> np.ndarray:
    """One point (x, y) as a C-contiguous float64 (1, 2) array."""
    a = points(x, 2, name)
    if a.shape[0] != 1:
        raise InvalidArgument(f"{name} must have shape (2,), not {np.shape(x)}")
    return a


def rectify_affine(l: Any, inside: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """H sending the imaged line at infinity l back to (0, 0, 1), fixing the
    point ``inside`` (x, y) of the picture and keeping it in front
    (p2_rectify_affine)."""
    lk, lp = vec3_in(l, "l")
    x = _point(inside, "inside")
    out, po = mat3_out()
    check(lib.p2_rectify_affine(po, lp, ffi.from_buffer("double[]", x), tol))
    return out


def rectify_metric(dual: Any, inside: Any, tol: float = 1e-9) -> np.ndarray:
    """H sending the imaged dual conic of the circular points back to
    diag(1, 1, 0), with ``inside`` in front and no mirror
    (p2_rectify_metric)."""
    ck, cp = mat3_in(dual, "dual")
    x = _point(inside, "inside")
    out, po = mat3_out()
    check(lib.p2_rectify_metric(po, cp, ffi.from_buffer("double[]", x), tol))
    return out


def _line_pairs(pairs: Any) -> np.ndarray:
    """n pairs of lines, (n, 2, 3) or (n, 6), as a contiguous (n, 6) array."""
    a = np.ascontiguousarray(pairs, dtype=np.float64)
    if a.ndim == 3 and a.shape[1:] == (2, 3):
        a = a.reshape(-1, 6)
    if a.ndim != 2 or a.shape[1] != 6:
        raise InvalidArgument(f"pairs must have shape (n, 2, 3) or (n, 6), not {np.shape(pairs)}")
    return a


def dual_conic_from_orthogonal_lines(pairs: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The imaged C*inf from n >= 5 imaged pairs of world-orthogonal lines,
    an (n, 2, 3) or (n, 6) array (p2_dual_conic_from_orthogonal_lines)."""
    a = _line_pairs(pairs)
    out, po = mat3_out()
    check(lib.p2_dual_conic_from_orthogonal_lines(po, a.shape[0], ffi.from_buffer("double[]", a),
                                                  tol))
    return out


def dual_conic_from_orthogonal_lines_affine(pairs: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """C*inf' = [S 0; 0 0] of an affinely rectified image from n >= 2 of its
    pairs of world-orthogonal lines, an (n, 2, 3) or (n, 6) array
    (p2_dual_conic_from_orthogonal_lines_affine); pass it to
    rectify_metric."""
    a = _line_pairs(pairs)
    out, po = mat3_out()
    check(lib.p2_dual_conic_from_orthogonal_lines_affine(po, a.shape[0],
                                                         ffi.from_buffer("double[]", a), tol))
    return out
