"""The camera from a plane homography (camera_*.c): the motions of two
calibrated views of a plane, the pose of a plane, and the intrinsics from
views of a plane (HZ §8.8, §13.1)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, List, Optional, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._core import CLASSIFY_TOL, DEFAULT_TOL, Degenerate, InvalidArgument, ffi, lib, new_sized, ptr
from ._refine import refine_options

__all__ = ["Motions", "CalibInfo", "homography_motion", "plane_pose",
           "calibrate_from_homographies"]

_INT_MAX = 2 ** (8 * ffi.sizeof("int") - 1) - 1
_STOPS = {lib.P2_STOP_NONE: "none", lib.P2_STOP_FTOL: "ftol", lib.P2_STOP_XTOL: "xtol",
          lib.P2_STOP_ZERO: "zero", lib.P2_STOP_STALLED: "stalled",
          lib.P2_STOP_MAXITER: "maxiter"}


@dataclass(frozen=True, eq=False)
class Motions:
    """The decompositions H ~ K2 (R + t nᵀ/d) K⁻¹ (p2_homography_motion):
    ``R`` (k, 3, 3), ``t`` (k, 3) the translations over the plane's
    distance d, ``n`` (k, 3) the unit normals in the first camera (0 for a
    pure rotation).  With matches, only those that put every match in
    front of both cameras (p2_homography_motion_select), and ``behind``
    (4, 2): for each decomposition before the selection the matches behind
    the first and the second camera."""

    R: np.ndarray
    t: np.ndarray
    n: np.ndarray
    behind: Optional[np.ndarray] = field(default=None)

    def __len__(self) -> int:
        return self.R.shape[0]


@dataclass(frozen=True, eq=False)
class CalibInfo:
    """What p2_calibrate_from_homographies did: ``R`` (m, 3, 3) and ``t``
    (m, 3) the pose of the plane in each view; ``rms`` the RMS reprojection
    error of the result in pixels and ``initial_rms`` that of the closed
    form (NaN without points); ``distortion_z`` the radial term's z-score
    (NaN without points); ``iterations``, ``stop``, ``converged`` the
    refinement's; ``rank`` and ``sigma`` (smallest, next, largest) the
    closed form's system."""

    R: np.ndarray
    t: np.ndarray
    rms: float
    initial_rms: float
    distortion_z: float
    iterations: int
    stop: str
    converged: bool
    rank: int
    sigma: Tuple[float, float, float]


def _k_in(k: Any, name: str, fn: str):
    a = _core.array(k, fn, name, (3, 3))
    return a, ptr("p2_mat3 *", a)


def _stack(h: Any, name: str, fn: str) -> Tuple[np.ndarray, bool]:
    a = _core.real(h, fn, name)
    if a.shape == (3, 3):
        return a.reshape(1, 3, 3), False
    if a.ndim != 3 or a.shape[1:] != (3, 3):
        raise InvalidArgument(f"{fn}: {name} must have shape (3, 3) or (m, 3, 3), not {a.shape}")
    return np.ascontiguousarray(a), True


_K_RULE = ("K (or K2) must be a camera matrix: upper triangular, k33 != 0, fx > 0 and fy > 0 "
           "after dividing by k33")


def _motion_one(h, pk, pk2, s, d, tol, fn, idx, arrays):
    mo = ffi.new("p2_motion[4]")
    count = ffi.new("int *")
    rc = lib.p2_homography_motion(mo, count, ptr("p2_mat3 *", h), pk, pk2, tol)
    if rc:
        raise _core.error(fn, rc, arrays, index=idx, invalid=_K_RULE)
    m, behind = count[0], None
    if s is not None:
        kept = ffi.new("p2_motion[4]")
        nk = ffi.new("int *")
        bh = ffi.new("size_t[8]")
        rc = lib.p2_homography_motion_select(kept, nk, bh, mo, m, pk, pk2, s.shape[0],
                                             ptr("double *", s), ptr("double *", d))
        if rc:
            raise _core.error(fn, rc, arrays, index=idx, cname="p2_homography_motion_select",
                              invalid=_K_RULE)
        behind = np.array([[bh[2 * i], bh[2 * i + 1]] for i in range(m)], dtype=np.int64)
        if nk[0] == 0:
            raise Degenerate(f"{fn}: no decomposition puts every match in front of both "
                             f"cameras (matches behind the first, second camera per solution: "
                             f"{behind.tolist()}): outliers, a wrong K, or matches of another "
                             "plane")
        mo, m = kept, nk[0]
    buf = np.frombuffer(ffi.buffer(mo, m * ffi.sizeof("p2_motion")), dtype=np.float64)
    buf = buf.reshape(m, 15).copy()
    return Motions(R=buf[:, :9].reshape(m, 3, 3), t=buf[:, 9:12], n=buf[:, 12:15], behind=behind)


def homography_motion(H: ArrayLike, K: ArrayLike, K2: Optional[ArrayLike] = None, *,
                      src: Optional[ArrayLike] = None, dst: Optional[ArrayLike] = None,
                      tol: float = CLASSIFY_TOL) -> Union[Motions, List[Motions]]:
    """The motions (R, t/d, n) of two views of a plane from their homography
    H ~ K2 (R + t nᵀ/d) K⁻¹ (p2_homography_motion): 4 in general, 2 when
    the translation is along the normal, 1 for a pure rotation (gaps of
    the singular values within ``tol`` count as zero).  With the matches
    ``src`` (pixels of the first view) and ``dst`` (of the second), only
    the motions that put every match in front of both cameras
    (p2_homography_motion_select); :class:`p2geom.Degenerate` names the
    counts behind each camera when none does.  H may be a stack (m, 3, 3):
    a list of :class:`Motions` (one set of matches for all)."""
    fn = "homography_motion"
    hs, stacked = _stack(H, "H", fn)
    k_, pk = _k_in(K, "K", fn)
    k2_, pk2 = _k_in(K2, "K2", fn) if K2 is not None else (None, ffi.NULL)
    tol = _core.check_tol(tol, fn)
    s = d = None
    if (src is None) != (dst is None):
        raise InvalidArgument(f"{fn}: give both src and dst, or neither")
    if src is not None:
        s, d = _core.pair(src, dst, fn, 1)
    arrays = {"H": hs, "K": k_, "K2": k2_, "src": s, "dst": d}
    out = [_motion_one(hs[i], pk, pk2, s, d, tol, fn, (i,) if stacked else None, arrays)
           for i in range(hs.shape[0])]
    return out if stacked else out[0]


def plane_pose(H: ArrayLike, K: ArrayLike, *, src: Optional[ArrayLike] = None,
               dst: Optional[ArrayLike] = None, tol: float = DEFAULT_TOL, max_iter: int = 0,
               ftol: float = 0.0, xtol: float = 0.0) -> Tuple[np.ndarray, np.ndarray]:
    """The pose (R, t) of the plane Z = 0 from its plane-to-image homography
    H ~ K [r1 r2 t] (p2_plane_pose): R the nearest rotation, the plane in
    front.  With the plane's points ``src`` (n, 2) and their images ``dst``
    (n, 2), n >= 3, the pose is refined on the reprojection error (the ML
    pose, accurate like a PnP solver).  H may be a stack (m, 3, 3) without
    points: R (m, 3, 3), t (m, 3)."""
    fn = "plane_pose"
    hs, stacked = _stack(H, "H", fn)
    k_, pk = _k_in(K, "K", fn)
    tol = _core.check_tol(tol, fn)
    opt = refine_options(max_iter, ftol, xtol, fn)
    if (src is None) != (dst is None):
        raise InvalidArgument(f"{fn}: give both src and dst, or neither")
    n, ps, pd, s, d = 0, ffi.NULL, ffi.NULL, None, None
    if src is not None:
        if stacked:
            raise InvalidArgument(f"{fn}: points go with one H, not a stack")
        s, d = _core.pair(src, dst, fn, 3)
        n, ps, pd = s.shape[0], ptr("double *", s), ptr("double *", d)
    m = hs.shape[0]
    R, t = np.empty((m, 3, 3)), np.empty((m, 3))
    for i in range(m):
        rc = lib.p2_plane_pose(ptr("p2_mat3 *", R[i]), ptr("double *", t[i]), ffi.NULL,
                               ptr("p2_mat3 *", hs[i]), pk, n, ps, pd, opt, tol)
        if rc:
            raise _core.error(fn, rc, {"H": hs, "K": k_, "src": s, "dst": d},
                              index=(i,) if stacked else None, invalid=_K_RULE)
    return (R, t) if stacked else (R[0], t[0])


def calibrate_from_homographies(Hs: ArrayLike, *, zero_skew: bool = True,
                                principal_point: Optional[ArrayLike] = None,
                                points: Optional[Tuple[ArrayLike, ArrayLike]] = None,
                                distortion_z: float = 0.0, tol: float = 1e-10,
                                max_iter: int = 0, ftol: float = 0.0,
                                xtol: float = 0.0) -> Tuple[np.ndarray, CalibInfo]:
    """K from m views of a plane, the plane-to-image homographies ``Hs``
    (m, 3, 3), by the linear constraints of the image of the absolute conic
    (p2_calibrate_from_homographies): m >= 2 with zero skew (the default),
    m >= 3 with ``zero_skew=False``, m >= 1 with zero skew and a known
    ``principal_point``.  ``points=(plane_xy (n, 2), image_xy (m, n, 2))``
    refines K and the poses on the reprojection error (ML, no lens
    distortion) and tests the residuals for a radial distortion: above
    ``distortion_z`` (0: 10; negative: no test) it raises
    :class:`p2geom.OutOfRange`.  Degenerate view sets (parallel planes)
    raise :class:`p2geom.Degenerate`.  Returns K and a :class:`CalibInfo`."""
    fn = "calibrate_from_homographies"
    hs, _ = _stack(Hs, "Hs", fn)
    m = hs.shape[0]
    tol = _core.check_tol(tol, fn)
    opt = new_sized("p2_calib_options *")
    opt.flags = 0 if _core.flag(zero_skew, fn, "zero_skew") else lib.P2_CALIB_SKEW
    if principal_point is not None:
        pp = _core.array(principal_point, fn, "principal_point", (2,))
        opt.flags |= lib.P2_CALIB_FIX_PRINCIPAL_POINT
        opt.principal_point = [float(pp[0]), float(pp[1])]
    opt.distortion_z = _core.number(distortion_z, fn, "distortion_z")
    opt.max_iter = _core.integer(max_iter, fn, "max_iter", 0, _INT_MAX)
    opt.ftol = _core.check_tol(ftol, fn, "ftol")
    opt.xtol = _core.check_tol(xtol, fn, "xtol")
    n, ps, pd, s, d = 0, ffi.NULL, ffi.NULL, None, None
    if points is not None:
        try:
            src, dst = points
        except (TypeError, ValueError):
            raise InvalidArgument(f"{fn}: points must be (plane_xy, image_xy)") from None
        s = _core.points(src, fn, "plane_xy")
        d = _core.real(dst, fn, "image_xy")
        if d.ndim == 4 and d.shape[2] == 1:  # OpenCV's (m, n, 1, 2)
            d = d.reshape(d.shape[0], d.shape[1], d.shape[3])
        if d.shape != (m, s.shape[0], 2) or s.shape[0] < 4:
            raise InvalidArgument(f"{fn}: image_xy must have shape (m, n, 2) = "
                                  f"({m}, {s.shape[0]}, 2) with n >= 4, not {d.shape}")
        d = np.ascontiguousarray(d)
        n, ps, pd = s.shape[0], ptr("double *", s), ptr("double *", d)
    K = np.empty((3, 3))
    R, t = np.empty((m, 3, 3)), np.empty((m, 3))
    info = new_sized("p2_calib_info *")
    rc = lib.p2_calibrate_from_homographies(ptr("p2_mat3 *", K), ptr("p2_mat3 *", R),
                                            ptr("p2_vec3 *", t), info, m, ptr("p2_mat3 *", hs),
                                            n, ps, pd, opt, tol)
    if rc:
        need = 2 if zero_skew else 3
        if principal_point is not None:
            need -= 1
        raise _core.error(fn, rc, {"Hs": hs, "plane_xy": s, "image_xy": d},
                          invalid=f"{m} views; at least {need} are needed with these options")
    return K, CalibInfo(R=R, t=t, rms=info.final_rms, initial_rms=info.initial_rms,
                        distortion_z=info.distortion_z, iterations=info.iterations,
                        stop=_STOPS.get(info.stop, str(info.stop)),
                        converged=bool(info.converged), rank=info.rank,
                        sigma=(info.sigma_min, info.sigma_next, info.sigma_max))

