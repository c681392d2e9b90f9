"""Vanishing points and the automatic rectification from Python: synthetic
segments of a facade through a pinhole camera, the faces' shapes, options
and errors, and rectify_corners with the photo's size."""
import math

import numpy as np
import pytest

import p2geom as p2


def camera_view(f, tilt, phi, w=1280, h=960, tw=600, th=800, fill=0.55):
    """The photo H of a tw x th texture (see tests/vanishing_testutil.h)."""
    m = np.array([math.sin(tilt) * math.cos(phi), math.sin(tilt) * math.sin(phi), math.cos(tilt)])
    e1 = np.array([1.0, 0, 0]) - m[0] * m
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(m, e1)
    d = f * tw / (fill * w)
    t = np.array([0, 0, d]) - 0.5 * tw * e1 - 0.5 * th * e2
    k = np.array([[f, 0, 0.5 * (w - 1)], [0, f, 0.5 * (h - 1)], [0, 0, 1]])
    return k @ np.column_stack([e1, e2, t])


def facade(tw=600, th=800):
    s = [(0, 0, tw, 0), (tw, 0, tw, th), (tw, th, 0, th), (0, th, 0, 0)]
    for fl in range(6):
        y0 = 40 + fl * 125
        s.append((10, y0 + 118, tw - 10, y0 + 118))
        for k in range(4):
            x0 = 45 + k * 140
            s += [(x0, y0, x0 + 80, y0), (x0 + 80, y0, x0 + 80, y0 + 100),
                  (x0 + 80, y0 + 100, x0, y0 + 100), (x0, y0 + 100, x0, y0)]
    return np.array(s, dtype=float)


def project(hp, seg, sigma, rng):
    def m(x, y):
        q = hp @ np.vstack([x, y, np.ones_like(x)])
        return (q[:2] / q[2]).T
    out = np.hstack([m(seg[:, 0], seg[:, 1]), m(seg[:, 2], seg[:, 3])])
    return out + sigma * rng.standard_normal(out.shape)


def similarity_error(m, tw, th):
    c = [p2.map_points(m, [[x, y]])[0] for x, y in ((0, 0), (tw, 0), (tw, th), (0, th))]
    worst = 0.0
    for k in range(4):
        u, v = c[k - 1] - c[k], c[(k + 1) % 4] - c[k]
        a = math.degrees(math.acos(np.dot(u, v) / (np.linalg.norm(u) * np.linalg.norm(v))))
        worst = max(worst, abs(90 - a))
    mw = 0.5 * (np.linalg.norm(c[1] - c[0]) + np.linalg.norm(c[2] - c[3]))
    mh = 0.5 * (np.linalg.norm(c[3] - c[0]) + np.linalg.norm(c[2] - c[1]))
    return worst, abs((mw / mh) / (tw / th) - 1), c


def test_vanishing_point_exact_and_full():
    rng = np.random.default_rng(1)
    v = np.array([900.0, -400.0, 1.0])
    mids = rng.uniform([60, 50], [580, 430], size=(10, 2))
    d = v[:2] - mids
    d /= np.linalg.norm(d, axis=1)[:, None]
    seg = np.hstack([mids - 30 * d, mids + 30 * d])
    got = p2.vanishing_point(seg)
    assert got.shape == (3,)
    assert np.allclose(got / got[2], v, atol=1e-6)
    vp, cov, rms = p2.vanishing_point(seg, full=True)
    assert cov.shape == (3, 3) and rms < 1e-9 and abs(vp @ cov @ vp) < 1e-9 * np.trace(cov)
    # (n, 6) detector rows and weights
    rows = np.hstack([seg, np.ones((10, 2))])
    assert np.allclose(p2.vanishing_point(rows), got)
    assert np.allclose(p2.vanishing_point(seg, weights=np.full(10, 3.0)), got)
    with pytest.raises(p2.InvalidArgument):
        p2.vanishing_point(seg[:, :3])
    with pytest.raises(p2.InvalidArgument):
        p2.vanishing_point(seg[:1])
    with pytest.raises(p2.NonFinite):
        bad = seg.copy()
        bad[2, 1] = np.nan
        p2.vanishing_point(bad)
    with pytest.raises(p2.Degenerate):
        p2.vanishing_point([[0, 0, 1, 1], [2, 2, 3, 3], [5, 5, 9, 9]])


def test_vanishing_points_labels_seeded():
    rng = np.random.default_rng(2)
    seg = project(camera_view(1300, math.radians(35), 0.7), facade(), 0.3, rng)
    clutter = np.hstack([rng.uniform(0, 1000, (30, 2)), rng.uniform(0, 1000, (30, 2))])
    clutter[:, 2:] = clutter[:, :2] + rng.uniform(-10, 10, (30, 2))
    allseg = np.vstack([seg, clutter])
    vps, labels = p2.vanishing_points(allseg, k=3, seed=5)
    assert vps.shape[1] == 3 and 2 <= vps.shape[0] <= 3
    assert labels.shape == (len(allseg),) and labels.min() >= -1 and labels.max() < len(vps)
    assert np.all(labels[:len(seg)] >= 0)
    vps2, labels2 = p2.vanishing_points(allseg, k=3, seed=5)
    assert np.array_equal(vps, vps2) and np.array_equal(labels, labels2)
    with pytest.raises(p2.InvalidArgument):
        p2.vanishing_points(allseg, k=0)
    with pytest.raises(p2.InvalidArgument):
        p2.vanishing_points(allseg, k=9)
    with pytest.raises(p2.InvalidArgument):
        p2.vanishing_points(allseg, threshold=-1.0)


@pytest.mark.parametrize("tilt", [20, 35, 55])
def test_rectify_auto_segments_metric(tilt):
    rng = np.random.default_rng(tilt)
    good = 0
    for _ in range(10):
        f = rng.uniform(0.8, 1.5) * 1280
        hp = camera_view(f, math.radians(tilt), rng.uniform(-math.pi, math.pi))
        seg = project(hp, facade(), 0.3, rng)
        inside = np.all((seg > 1) & (seg < [1279, 959, 1279, 959]), axis=1)
        h, size, info = p2.rectify_auto(seg[inside], image_size=(1280, 960))
        assert info.level in ("metric", "affine")
        assert info.labels.shape == (int(inside.sum()),)
        angle, aspect, c = similarity_error(h @ hp, 600, 800)
        good += info.level == "metric" and angle < 0.5 and aspect < 0.01 and c[3][1] > c[0][1]
        assert 1 <= size[0] <= 2560 and 1 <= size[1] <= 2560
    assert good >= 9


def test_rectify_auto_affine_none_and_warp():
    rng = np.random.default_rng(7)
    hp = camera_view(1200, math.radians(30), 1.0)
    seg = project(hp, facade(), 0.2, rng)
    h, size, info = p2.rectify_auto(seg, image_size=(1280, 960), level="affine")
    assert info.level == "affine" and info.source == "none" and info.focal == 0
    h, size, info = p2.rectify_auto(seg, image_size=(1280, 960), seed=3)
    assert info.level == "metric" and info.source == "camera" and info.vps.shape == (2, 3)
    # H and size go straight into warp
    photo = np.zeros((960, 1280), np.uint8)
    out = p2.warp(photo, h, size)
    assert isinstance(size, p2.Size) and out.shape == size.shape == (size.height, size.width)
    # one family: nothing to rectify, the photo as it is
    lines = np.array([[100, 100 + 20 * i, 900, 103 + 20 * i] for i in range(30)], float)
    h, size, info = p2.rectify_auto(lines, image_size=(640, 480))
    assert info.level == "none" and np.array_equal(h, np.eye(3)) and size == p2.Size(640, 480)
    assert info.reason
    with pytest.raises(p2.InvalidArgument):
        p2.rectify_auto(seg, image_size=(1280, 960), level="projective")
    with pytest.raises(p2.InvalidArgument):
        p2.rectify_auto(seg, image_size=(0, 960))
    with pytest.raises(p2.InvalidArgument):
        p2.rectify_auto(np.zeros(5))


def test_rectify_corners_image_size():
    hp = camera_view(1000, math.radians(45), 1.2, tw=400, th=400, fill=0.4)
    c = p2.map_points(hp, [[0, 0], [400, 0], [400, 400], [0, 400]])
    h, size = p2.rectify_corners(c)
    assert abs(size[0] / size[1] - 1) > 0.05  # the mean sides: not square
    h, size = p2.rectify_corners(c, image_size=(1280, 960))
    assert abs(size[0] / size[1] - 1) < 0.01
    h, size, how, f = p2.rectify_corners(c, image_size=(1280, 960), full=True)
    assert how == "camera" and abs(f - 1000) < 1e-6
    trap = [[100, 100], [500, 100], [450, 300], [150, 300]]
    h, size, how, f = p2.rectify_corners(trap, image_size=(640, 480), full=True)
    assert how == "mean" and f == 0
    with pytest.raises(p2.InvalidArgument):
        p2.rectify_corners(c, image_size=(0, 480))


def render_facade(hp, w=640, h=480, ss=2):
    """The facade's photo under hp, grey u8 (windows dark, cornices light)."""
    hi = np.linalg.inv(hp)
    ys, xs = np.mgrid[0:h, 0:w].astype(float)
    acc = np.zeros((h, w))
    for a in range(ss):
        for b in range(ss):
            x, y = xs - 0.5 + (a + 0.5) / ss, ys - 0.5 + (b + 0.5) / ss
            q = hi[:, 0, None, None] * x + hi[:, 1, None, None] * y + hi[:, 2, None, None]
            u, v = q[0] / q[2], q[1] / q[2]
            g = np.full(u.shape, 0.6)
            for fl in range(6):
                y0 = 40 + fl * 125
                for k in range(4):
                    x0 = 45 + k * 140
                    g[(u >= x0) & (u < x0 + 80) & (v >= y0) & (v < y0 + 100)] = 0.2
                g[(v >= y0 + 114) & (v < y0 + 122)] = 0.85
            g[(u < 0) | (u >= 600) | (v < 0) | (v >= 800)] = 0.45
            acc += g
    return np.clip(np.rint(255 * acc / (ss * ss)), 0, 255).astype(np.uint8)


def test_rectify_auto_image_grey_and_colour():
    hp = camera_view(700, math.radians(40), 2.2, w=640, h=480)
    img = render_facade(hp)
    h, shape, info = p2.rectify_auto(img)
    assert info.level == "metric" and info.source == "camera"
    angle, aspect, c = similarity_error(h @ hp, 600, 800)
    assert angle < 0.5 and aspect < 0.01 and c[3][1] > c[0][1]
    assert abs(info.focal / 700 - 1) < 0.01
    out = p2.warp(img, h, shape)
    assert out.shape == shape.shape
    # colour: the same grey, the same answer
    rgb = np.repeat(img[:, :, None], 3, axis=2)
    h2, shape2, info2 = p2.rectify_auto(rgb)
    assert info2.level == "metric" and abs(info2.focal / info.focal - 1) < 1e-3


def test_vanishing_points_frames():
    rng = np.random.default_rng(9)
    seg = project(camera_view(1100, math.radians(30), 0.4), facade(), 0.3, rng)
    vps, labels = p2.vanishing_points(seg, k=2, seed=1)
    for k in (1e-100, 1e100):
        moved = k * seg + 1e8 * k * 640
        vps2, labels2 = p2.vanishing_points(moved, k=2, threshold=1.5 * k, seed=1)
        assert np.array_equal(labels, labels2)
        for v, w in zip(vps, vps2):
            want = np.array([v[0] + 1e8 * 640 * v[2], v[1] + 1e8 * 640 * v[2], v[2] / k])
            want /= np.linalg.norm(want)
            assert min(np.linalg.norm(w - want), np.linalg.norm(w + want)) < 1e-5
