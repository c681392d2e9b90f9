"""The camera from a plane homography: homography_motion, plane_pose,
calibrate_from_homographies (seeded synthetic scenes)."""
import numpy as np
import pytest

import p2geom

K = np.array([[800.0, 0, 320], [0, 780, 240], [0, 0, 1]])


def rotation(rng, max_angle):
    u = rng.normal(size=3)
    u /= np.linalg.norm(u)
    a = rng.uniform(0, max_angle)
    w = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + np.sin(a) * w + (1 - np.cos(a)) * w @ w


def scene(rng):
    R = rotation(rng, 0.5)
    n = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 1.0])
    n /= np.linalg.norm(n)
    t = rng.normal(size=3)
    t *= rng.uniform(0.1, 0.5) / np.linalg.norm(t)
    H = K @ (R + np.outer(t, n)) @ np.linalg.inv(K)
    return R, t, n, H


def matches(rng, R, t, n, count=30):
    x = np.column_stack([rng.uniform(0, 640, 4 * count), rng.uniform(0, 480, 4 * count),
                         np.ones(4 * count)])
    m1 = x @ np.linalg.inv(K).T
    dn = m1 @ n
    X1 = m1[dn > 0] / dn[dn > 0, None]
    X2 = X1 @ R.T + t
    ok = X2[:, 2] > 0.05
    y = X2[ok] @ K.T
    return x[dn > 0][ok][:count, :2], (y[:, :2] / y[:, 2:])[:count]


def closest(mo, R, t, n):
    return min(max(np.abs(mo.R[i] - R).max(), np.abs(mo.t[i] - t).max(),
                   np.abs(mo.n[i] - n).max()) for i in range(len(mo)))


def test_motion_truth_any_scale_sign(rng):
    for k in range(50):
        R, t, n, H = scene(rng)
        mo = p2geom.homography_motion(H * (-1) ** k * 10.0 ** rng.uniform(-100, 100), K)
        assert isinstance(mo, p2geom.Motions)
        assert len(mo) == 4 and mo.R.shape == (4, 3, 3) and mo.t.shape == (4, 3)
        assert closest(mo, R, t, n) < 1e-9


def test_motion_select_and_stack(rng):
    R, t, n, H = scene(rng)
    src, dst = matches(rng, R, t, n)
    kept = p2geom.homography_motion(H, K, src=src, dst=dst)
    assert 1 <= len(kept) <= 2 and closest(kept, R, t, n) < 1e-9
    assert kept.behind.shape == (4, 2)
    R2, t2, n2, H2 = scene(rng)
    both = p2geom.homography_motion(np.stack([H, H2]), K, K)
    assert isinstance(both, list) and len(both) == 2
    assert closest(both[1], R2, t2, n2) < 1e-9


def test_motion_special_cases(rng):
    R = rotation(rng, 0.4)
    assert len(p2geom.homography_motion(K @ R @ np.linalg.inv(K), K)) == 1
    n = np.array([0.1, 0.2, 1.0]) / np.linalg.norm([0.1, 0.2, 1.0])
    H = K @ (R + np.outer(0.3 * R @ n, n)) @ np.linalg.inv(K)
    assert len(p2geom.homography_motion(H, K)) == 2


def test_motion_none_in_front_names_counts(rng):
    R, t, n, H = scene(rng)
    src, dst = matches(rng, R, t, n)
    # two matches far out on opposite sides: every plane (n_x, n_y not 0)
    # has one of them behind the first camera
    src = np.vstack([src, [[1e7, 1e7], [-1e7, -1e7]]])
    dst = np.vstack([dst, [[0.0, 0.0], [0.0, 0.0]]])
    with pytest.raises(p2geom.Degenerate, match="behind"):
        p2geom.homography_motion(H, K, src=src, dst=dst)


def test_motion_errors():
    with pytest.raises(p2geom.InvalidArgument, match="camera matrix"):
        p2geom.homography_motion(np.eye(3), np.ones((3, 3)))
    with pytest.raises(p2geom.NonFinite):
        p2geom.homography_motion(np.full((3, 3), np.nan), K)
    with pytest.raises(p2geom.Degenerate):
        p2geom.homography_motion(np.zeros((3, 3)), K)
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.homography_motion(np.eye(3), K, src=np.zeros((3, 2)))


def grid():
    g = np.mgrid[0:8, 0:6].reshape(2, -1).T.astype(float)
    return g - g.mean(axis=0)


def views(rng, m, sigma=0.0):
    xy = grid()
    Hs, img, Rs, ts = [], [], [], []
    for _ in range(m):
        R = rotation(rng, 0.8)
        t = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(8, 14)])
        P = K @ np.column_stack([R[:, 0], R[:, 1], t])
        x = np.column_stack([xy, np.ones(len(xy))]) @ P.T
        x = x[:, :2] / x[:, 2:] + sigma * rng.normal(size=(len(xy), 2))
        img.append(x)
        Hs.append(p2geom.homography(xy, x)[0] if sigma else P)
        Rs.append(R)
        ts.append(t)
    return xy, np.array(Hs), np.array(img), np.array(Rs), np.array(ts)


def test_plane_pose_exact_and_stack(rng):
    xy, Hs, img, Rs, ts = views(rng, 4)
    R, t = p2geom.plane_pose(-3.0 * Hs[0], K)
    assert np.abs(R - Rs[0]).max() < 1e-12 and np.abs(t - ts[0]).max() < 1e-11
    R, t = p2geom.plane_pose(Hs, K)
    assert R.shape == (4, 3, 3) and np.abs(R - Rs).max() < 1e-12
    R, t = p2geom.plane_pose(Hs[1], K, src=xy, dst=img[1])
    assert np.abs(R - Rs[1]).max() < 1e-10


def test_calibrate_exact_and_ml(rng):
    xy, Hs, img, Rs, ts = views(rng, 5)
    k, info = p2geom.calibrate_from_homographies(Hs)
    assert np.abs(k - K).max() < 1e-6 * K[0, 0]
    assert isinstance(info, p2geom.CalibInfo)
    assert info.R.shape == (5, 3, 3) and np.isnan(info.rms)
    k, info = p2geom.calibrate_from_homographies(Hs, points=(xy, img))
    assert np.abs(k - K).max() < 1e-6 * K[0, 0] and info.rms < 1e-6
    xy, Hs, img, Rs, ts = views(rng, 10, sigma=0.5)
    k, info = p2geom.calibrate_from_homographies(Hs, points=(xy, img))
    assert np.abs(k - K).max() < 1e-2 * K[0, 0]
    assert 0.4 < info.rms < 0.6 and info.rms <= info.initial_rms


def test_calibrate_errors(rng):
    xy, Hs, img, Rs, ts = views(rng, 3)
    with pytest.raises(p2geom.InvalidArgument, match="at least 3"):
        p2geom.calibrate_from_homographies(Hs[:2], zero_skew=False)
    with pytest.raises(p2geom.Degenerate, match="parallel"):
        p2geom.calibrate_from_homographies(np.stack([Hs[0], 2 * Hs[0], -Hs[0]]))
    bad = Hs.copy()
    bad[1, 0, 0] = np.inf
    with pytest.raises(p2geom.NonFinite, match="Hs"):
        p2geom.calibrate_from_homographies(bad)
    with pytest.raises(p2geom.InvalidArgument, match="image_xy"):
        p2geom.calibrate_from_homographies(Hs, points=(xy, img[:2]))


@pytest.mark.parametrize("scale", [1e-100, 1e100, 3.0])
def test_frame_change_pixels_and_k(rng, scale):
    """x -> a x + b in the image with K -> T K: the same poses, K -> T K."""
    xy, Hs, img, Rs, ts = views(rng, 6, sigma=0.5)
    T = np.array([[scale, 0, scale * 640e3], [0, scale, 0], [0, 0, 1.0]])
    img2 = scale * (img + [640e3, 0])
    Hs2 = np.einsum("ij,mjk->mik", T, Hs)
    k0, i0 = p2geom.calibrate_from_homographies(Hs, points=(xy, img), distortion_z=-1)
    k1, i1 = p2geom.calibrate_from_homographies(Hs2, points=(xy, img2), distortion_z=-1)
    kt = T @ k0
    assert np.abs(k1 - kt).max() <= 1e-6 * kt[0, 0] + 1e-15 * np.abs(kt).max()
    assert np.abs(i1.R - i0.R).max() < 1e-6
    R0, t0 = p2geom.plane_pose(Hs[0], K, src=xy, dst=img[0])
    R1, t1 = p2geom.plane_pose(Hs2[0], T @ K, src=xy, dst=img2[0])
    assert np.abs(R1 - R0).max() < 1e-6 and np.abs(t1 - t0).max() < 1e-6 * np.abs(t0).max()
    mo0 = p2geom.homography_motion(Hs[1] @ np.linalg.inv(Hs[0]), K)
    mo1 = p2geom.homography_motion(Hs2[1] @ np.linalg.inv(Hs2[0]), T @ K)
    assert len(mo0) == len(mo1)
    for i in range(len(mo0)):
        assert min(np.abs(mo1.R[j] - mo0.R[i]).max() for j in range(len(mo1))) < 1e-6


def test_calibrate_rejects_distortion(rng):
    """Radial distortion k1 = -0.2 in the views: OutOfRange, named; with
    the test off, a K and the z-score that says why."""
    xy, Hs, img, Rs, ts = views(rng, 8)
    Kinv = np.linalg.inv(K)
    dist = []
    for v in range(8):
        m = np.column_stack([img[v], np.ones(len(xy))]) @ Kinv.T
        r2 = (m[:, :2] ** 2).sum(axis=1, keepdims=True)
        md = m[:, :2] * (1 - 0.2 * r2)
        x = np.column_stack([md, np.ones(len(xy))]) @ K.T
        dist.append(x[:, :2] + 0.2 * rng.normal(size=(len(xy), 2)))
    dist = np.array(dist)
    Hd = np.array([p2geom.homography(xy, d)[0] for d in dist])
    with pytest.raises(p2geom.OutOfRange, match="distortion"):
        p2geom.calibrate_from_homographies(Hd, points=(xy, dist))
    k, info = p2geom.calibrate_from_homographies(Hd, points=(xy, dist), distortion_z=-1)
    assert info.distortion_z > 10
