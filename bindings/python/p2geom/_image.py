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

from . import _core
from ._core import SIDE_MAX, Size, shape2, sizes
from ._core import (CLASSIFY_TOL, DEFAULT_TOL, Error, InvalidArgument, OutOfMemory, ffi, lib,
                    mat3_out)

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


def _check_image(a: np.ndarray, name: str, fn: str = "warp") -> None:
    if a.ndim not in (2, 3) or (a.ndim == 3 and not 1 <= a.shape[2] <= 4):
        raise InvalidArgument(f"{fn}: {name} must have shape (h, w) or (h, w, c) with c in "
                              f"1..4, not {a.shape}")
    if a.dtype.newbyteorder("=") not in _TYPES:
        raise InvalidArgument(f"{fn}: {name} must be uint8, uint16, int16, float32 or "
                              f"float64, not {a.dtype}")
    if a.shape[0] < 1 or a.shape[1] < 1:
        raise InvalidArgument(f"{fn}: {name} must have h, w >= 1, not {a.shape}")


def _image(a: np.ndarray, name: str, writable: bool):
    """The p2_image of a (h, w[, c]) array, without a copy: the descriptor
    points into the array's own buffer."""
    _check_image(a, name)
    if writable and not a.flags.writeable:
        raise InvalidArgument(f"warp: {name} must be writable")
    im = ffi.new("p2_image *")
    im.height, im.width = a.shape[0], a.shape[1]
    im.channels = a.shape[2] if a.ndim == 3 else 1
    im.type = _TYPES[a.dtype.newbyteorder("=")]
    im.stride = a.strides[0]
    im.data = ffi.cast("void *", a.ctypes.data)
    return im


def _rows(a: np.ndarray) -> np.ndarray:
    """One (h, w[, c]) picture with each row one run of samples: a itself
    when it is (a crop is), a copy otherwise."""
    if a.ndim in (2, 3) and a.size and not _pixels_contiguous(a):
        return np.ascontiguousarray(a)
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


#: the causes of P2_EINVAL that the checks here leave to p2_warp
_WARP_INVALID = ("out and image overlap, or an image is not one the library takes (a side "
                 "above 2^30, a row beyond SIZE_MAX, unaligned samples)")


def _run_bands(di, si, hp, opt, begin: int, end: int, width: int, threads: int,
               arrays: dict) -> None:
    """p2_warp over the rows [begin, end) in bands on the shared threads;
    the GIL is released during each call (cffi), so the bands run at once.
    Every band validates the same arguments: they all fail, writing
    nothing, or all succeed."""
    bands = _bands(begin, end, width, threads)
    if len(bands) == 1:
        opt.row_begin, opt.row_end = begin, end
        codes = [lib.p2_warp(di, si, hp, opt)]
    else:
        def one(band):
            o = ffi.new("p2_warp_options *")
            ffi.memmove(o, opt, ffi.sizeof("p2_warp_options"))
            o.row_begin, o.row_end = band
            return lib.p2_warp(di, si, hp, o)
        codes = list(_executor(len(bands)).map(one, bands))
    for rc in codes:
        if rc:
            raise _core.error("warp", rc, arrays, invalid=_WARP_INVALID)


def _fills(fill: Any, c: int) -> Tuple[float, ...]:
    """The fill: one number for every channel, or one per channel."""
    fn = "warp"
    if type(fill) is int or type(fill) is float:
        return (_core.number(fill, fn, "fill", finite=False),) * c
    _core.refuse_masked(fill, fn, "fill")
    if isinstance(fill, np.ndarray) and fill.ndim == 0:
        fill = fill[()]
    if isinstance(fill, (list, tuple, np.ndarray)):
        if isinstance(fill, np.ndarray) and fill.ndim != 1 or len(fill) != c:
            what = f"shape {fill.shape}" if isinstance(fill, np.ndarray) else f"{len(fill)}"
            raise InvalidArgument(f"{fn}: fill must be a number or {c} numbers, not {what}")
        return tuple(_core.number(v, fn, f"fill[{k}]", finite=False)
                     for k, v in enumerate(fill))
    return (_core.number(fill, fn, "fill", finite=False),) * c


class _WarpOptions:
    """The options of a warp, checked once (for a stack, once for all)."""

    def __init__(self, interpolation: Any, border: Any, inverse: Any, tol: Any,
                 threads: Any):
        fn = "warp"
        self.interpolation = _core.choice(interpolation, _INTERP, fn, "interpolation")
        self.border = _core.choice(border, _BORDER, fn, "border")
        self.transparent = border == "transparent"
        self.flags = P2_WARP_INVERSE if _core.flag(inverse, fn, "inverse") else 0
        self.tol = _core.check_tol(tol, fn)
        self.threads = _cores() if threads is None else \
            _core.integer(threads, fn, "threads", 1, 1 << 16)

    def struct(self, fills: Tuple[float, ...]):
        opt = _core.new_sized("p2_warp_options *")
        opt.interpolation, opt.border, opt.flags = self.interpolation, self.border, self.flags
        opt.fill[0:len(fills)] = fills
        opt.tol = self.tol
        return opt


def _new_out(shape: Tuple[int, ...], dtype: np.dtype, zeros: bool) -> np.ndarray:
    try:
        return (np.zeros if zeros else np.empty)(shape, dtype=dtype)
    except ValueError:  # numpy's "array is too big"
        raise InvalidArgument(f"warp: an output of shape {shape} is beyond the addressable "
                              "memory") from None
    except MemoryError:
        raise OutOfMemory(f"warp: an output of shape {shape} could not be allocated") from None


def _check_out(out: Any, src: np.ndarray, lead: Tuple[int, ...] = ()) -> None:
    if not isinstance(out, np.ndarray):
        raise TypeError(f"warp: out must be a numpy array, not {type(out).__name__}")
    c = src.shape[-1] if src.ndim == 3 + len(lead) else 1
    if (out.dtype != src.dtype or out.ndim != src.ndim or out.shape[:len(lead)] != lead
            or out.shape[len(lead) + 2:] != src.shape[len(lead) + 2:]):
        want = f"a stack of {lead[0]} images" if lead else "an image"
        raise InvalidArgument(f"warp: out must be {want} of {src.dtype} with {c} channels "
                              f"like the image, not {out.dtype} of shape {out.shape}")
    if not out.flags.writeable:
        raise InvalidArgument("warp: out must be writable")


def _warp_one(src: np.ndarray, h: np.ndarray, out: np.ndarray, opts: _WarpOptions,
              fills: Tuple[float, ...], rows: Optional[Tuple[int, int]]) -> np.ndarray:
    if not _pixels_contiguous(out):
        raise InvalidArgument("warp: out must have contiguous rows")
    b, e = (0, out.shape[0]) if rows is None else rows
    if e > out.shape[0]:
        raise InvalidArgument(f"warp: rows must be (begin, end) with 0 <= begin <= end <= "
                              f"{out.shape[0]}, not {rows}")
    if b == e:  # nothing to do (and row_end 0 would mean every row in C)
        return out
    opt = opts.struct(fills)
    di, si = _image(out, "out", True), _image(src, "image", False)
    _run_bands(di, si, ffi.from_buffer("p2_mat3 *", h), opt, b, e, out.shape[1],
               opts.threads, {"H": h, "fill": np.array(fills)})
    return out


def warp(image: Any, H: Any, shape: Union[Size, Tuple[int, int], None] = None, *,
         interpolation: str = "bilinear", border: str = "constant",
         fill: Union[float, Sequence[float]] = 0, out: Optional[np.ndarray] = None,
         inverse: bool = False, rows: Optional[Tuple[int, int]] = None,
         tol: float = 0.0, threads: Optional[int] = None) -> np.ndarray:
    """The image resampled under H (source to destination; ``inverse=True``
    for destination to source), into a new (h, w[, c]) array of ``shape``
    or into ``out``.  ``shape`` is a :class:`p2geom.Size` (width, height),
    as the rectifications return it, or a plain numpy shape (h, w) as in
    1.1; default the source's.  H is 3 × 3, or a 2 × 3 affinity as
    ``cv2.warpAffine`` takes it ([[A], [0, 0, 1]]: the same pixels).

    ``interpolation``: "nearest", "bilinear" (the default, as OpenCV's) or
    "bicubic" (a = -0.75);
    ``border``: "constant" (``fill``, a number or one per channel),
    "replicate", "transparent" (pixels outside are left as in ``out``),
    "reflect", "reflect101" or "wrap" (OpenCV's BORDER_REFLECT, _101 and
    _WRAP); ``rows``: (begin, end), only those destination rows (a new
    output is zero outside them).  A C-contiguous array, or a view whose
    rows are apart (a crop), is read in place (p2_warp).

    ``threads``: the rows are done in bands on that many threads at most
    (None: the processors this process may use; 1: on the
    calling thread only), with the GIL released; the pixels are the same
    for any number.

    A stack: with H of shape (n, 3, 3) (or (n, 2, 3)) the image is a stack
    of n images, shape (n, h, w[, c]), image k warped by H[k] into out[k]
    of the (n, h', w'[, c]) result (one image under n maps:
    ``np.broadcast_to(image, (n,) + image.shape)``, no copy)."""
    fn = "warp"
    hs = _core.real(H, fn, "H")
    stack = hs.ndim == 3
    hs = _core.homography(hs, fn, "H", stack=stack)
    opts = _WarpOptions(interpolation, border, inverse, tol, threads)
    src = _core.samples(image, fn)
    lead = hs.shape[:1] if stack else ()
    if stack:
        if src.ndim not in (3, 4) or src.shape[0] != lead[0]:
            raise InvalidArgument(f"{fn}: with H of shape {hs.shape} the image must be a "
                                  f"stack of shape ({lead[0]}, h, w[, c]), not {src.shape}")
        if lead[0] == 0:
            raise InvalidArgument(f"{fn}: the stack is empty")
        _check_image(src[0], "image[0]")
    else:
        _check_image(src, "image")
    c = src.shape[-1] if src.ndim == 3 + len(lead) else 1
    fills = _fills(fill, c)
    r = None if rows is None else _core.sizes(rows, fn, "rows", 0, SIDE_MAX,
                                              "(begin, end)")
    if r is not None and r[0] > r[1]:
        raise InvalidArgument(f"{fn}: rows must be (begin, end) with begin <= end, not {rows}")
    if out is None:
        size = src.shape[len(lead):len(lead) + 2] if shape is None else shape2(shape, fn)
        # every pixel is written but under a transparent border (whose
        # pixels outside are left as they are) or outside the rows: zeros
        partial = opts.transparent or (r is not None and r != (0, size[0]))
        out = _new_out(lead + tuple(size) + src.shape[len(lead) + 2:], src.dtype, partial)
    else:
        _check_out(out, src, lead)
    if not stack:
        return _warp_one(_rows(src), hs, out, opts, fills, r)
    # every map checked on a 1 x 1 picture first, so that a bad H[k]
    # raises before out[0 .. k) is written
    probe = np.empty((1, 1) + src.shape[3:], dtype=src.dtype)
    for k in range(lead[0]):
        try:
            _warp_one(_rows(src[k, :1, :1]), hs[k], probe, opts, fills, None)
        except Error as e:
            e.args = (f"{e.args[0]} (at index [{k}])",)
            e.index = (k,)
            raise
    for k in range(lead[0]):
        _warp_one(_rows(src[k]), hs[k], out[k], opts, fills, r)
    return out


def _extent(v: Any, fn: str, name: str) -> float:
    return _core.number(v, fn, name, 0.0, open_lo=True)


def warp_bounds(H: Any, width: Union[float, Size], height: Optional[float] = None) -> np.ndarray:
    """(xmin, ymin, xmax, ymax) of the image of a width x height picture
    under H (3 × 3, or a 2 × 3 affinity); raises IdealPoint when the
    picture crosses the vanishing line or lies behind it (p2_warp_bounds).
    ``width`` may be a :class:`p2geom.Size`, ``height`` then omitted."""
    fn = "warp_bounds"
    h = _core.homography(H, fn)
    if isinstance(width, Size) and height is None:
        width, height = width
    w, hh = _extent(width, fn, "width"), _extent(height, fn, "height")
    box = np.empty(4)
    rc = lib.p2_warp_bounds(ffi.from_buffer("double[]", box), ffi.from_buffer("p2_mat3 *", h),
                            w, hh)
    if rc:
        raise _core.error(fn, rc, {"H": h})
    return box


def warp_fit(H: Any, width: float, height: float, out_width: float,
             out_height: float) -> np.ndarray:
    """S H, S the scale and translation that fit the image of the
    width x height picture into an out_width x out_height one, centred
    (p2_warp_fit); H is 3 × 3 or a 2 × 3 affinity, the result 3 × 3 in its
    natural form (the library's orientation, |h33| = 1; README,
    "Semantics"): ``warp(photo, warp_fit(H, w, h, W, Hh), (Hh, W))``, or
    with a :class:`p2geom.Size` ``warp(photo, G, Size(W, Hh))``."""
    fn = "warp_fit"
    h = _core.homography(H, fn)
    ext = [_extent(v, fn, n) for v, n in ((width, "width"), (height, "height"),
                                         (out_width, "out_width"), (out_height, "out_height"))]
    out, po = mat3_out()
    rc = lib.p2_warp_fit(po, ffi.from_buffer("p2_mat3 *", h), *ext)
    if rc:
        raise _core.error(fn, rc, {"H": h})
    return out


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
    c = _core.points(corners, fn, "corners")
    if c.shape[0] != 4:
        raise InvalidArgument(f"{fn}: corners must have shape (4, 2), not {c.shape}")
    w, h = (0, 0) if size is None else sizes(size, fn, "size")
    t = _core.check_tol(tol, fn)
    full = _core.flag(full, fn, "full")
    out, po = mat3_out()
    got = ffi.new("size_t[2]")
    arrays = {"corners": c}
    if image_size is None:
        rc = lib.p2_rectify_corners(po, got, ffi.from_buffer("double[]", c), w, h, t)
        if rc:
            raise _core.error(fn, rc, arrays)
        return out, Size(int(got[0]), int(got[1]))
    iw, ih = sizes(image_size, fn, "image_size", 1)
    isz = ffi.new("size_t[2]", [iw, ih])
    aspect, focal = ffi.new("int *"), ffi.new("double *")
    rc = lib.p2_rectify_corners_camera(po, got, aspect, focal, ffi.from_buffer("double[]", c),
                                       w, h, isz, t)
    if rc:
        raise _core.error(fn, rc, arrays, cname="p2_rectify_corners_camera")
    h_, got_ = out, Size(int(got[0]), int(got[1]))
    if not full:
        return h_, got_
    return h_, got_, _ASPECTS[aspect[0]], float(focal[0])


def _point(x: Any, fn: str, name: str) -> np.ndarray:
    """One point (x, y) as a C-contiguous float64 (1, 2) array."""
    a = _core.points(x, fn, name)
    if a.shape[0] != 1:
        raise InvalidArgument(f"{fn}: {name} must have shape (2,), not {np.shape(x)}")
    return a


def _rectify(c_fn: Any, name: str, x: Any, shape: Tuple[int, ...], inside: Any,
             tol: Any) -> np.ndarray:
    """H = c_fn(x, inside, tol) of rectify_affine and rectify_metric."""
    fn = c_fn.__name__[3:]
    a = _core.array(x, fn, name, shape)
    p = _point(inside, fn, "inside")
    t = _core.check_tol(tol, fn)
    out, po = mat3_out()
    rc = c_fn(po, ffi.from_buffer(ffi.typeof(c_fn).args[1], a), ffi.from_buffer("double[]", p), t)
    if rc:
        raise _core.error(fn, rc, {name: a, "inside": p})
    return out


def rectify_affine(l: Any, inside: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """H sending the imaged line at infinity l back to (0, 0, 1), fixing the
    point ``inside`` (x, y) of the picture and keeping it in front
    (p2_rectify_affine); H in its natural form (|h33| = 1)."""
    return _rectify(lib.p2_rectify_affine, "l", l, (3,), inside, tol)


def rectify_metric(dual: Any, inside: Any, tol: float = CLASSIFY_TOL) -> np.ndarray:
    """H sending the imaged dual conic of the circular points back to
    diag(1, 1, 0), with ``inside`` in front and no mirror
    (p2_rectify_metric); H in its natural form (|h33| = 1)."""
    return _rectify(lib.p2_rectify_metric, "dual", dual, (3, 3), inside, tol)


def _line_pairs(pairs: Any, fn: str) -> np.ndarray:
    """n pairs of lines, (n, 2, 3) or (n, 6), as a contiguous (n, 6) array."""
    a = _core.real(pairs, fn, "pairs")
    if a.ndim == 3 and a.shape[1:] == (2, 3):
        a = a.reshape(-1, 6)
    if a.ndim != 2 or a.shape[1] != 6:
        raise InvalidArgument(f"{fn}: pairs must have shape (n, 2, 3) or (n, 6), not "
                              f"{np.shape(pairs)}")
    return a


def _orthogonal(c_fn: Any, fn: str, pairs: Any, tol: Any, least: int) -> np.ndarray:
    a = _line_pairs(pairs, fn)
    if a.shape[0] < least:
        raise InvalidArgument(f"{fn}: {a.shape[0]} pairs, at least {least} needed")
    t = _core.check_tol(tol, fn)
    out, po = mat3_out()
    rc = c_fn(po, a.shape[0], ffi.from_buffer("double[]", a), t)
    if rc:
        raise _core.error(fn, rc, {"pairs": a}, cname=c_fn.__name__)
    return out


def dual_conic_from_orthogonal_lines(pairs: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """The imaged C*inf from n >= 5 imaged pairs of world-orthogonal lines,
    an (n, 2, 3) or (n, 6) array (p2_dual_conic_from_orthogonal_lines)."""
    return _orthogonal(lib.p2_dual_conic_from_orthogonal_lines,
                       "dual_conic_from_orthogonal_lines", pairs, tol, 5)


def dual_conic_from_orthogonal_lines_affine(pairs: Any, tol: float = DEFAULT_TOL) -> np.ndarray:
    """C*inf' = [S 0; 0 0] of an affinely rectified image from n >= 2 of its
    pairs of world-orthogonal lines, an (n, 2, 3) or (n, 6) array
    (p2_dual_conic_from_orthogonal_lines_affine); pass it to
    rectify_metric."""
    return _orthogonal(lib.p2_dual_conic_from_orthogonal_lines_affine,
                       "dual_conic_from_orthogonal_lines_affine", pairs, tol, 2)
