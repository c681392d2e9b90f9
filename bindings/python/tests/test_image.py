"""p2geom.warp and the rectifications: exactness, OpenCV's pixel grid,
orientation, views without copies, errors."""
import math

import numpy as np
import pytest
from conftest import c_rule

import p2geom as p2

H = np.array([[0.92, 0.11, 12.0], [-0.06, 1.05, 6.0], [2e-4, 4e-4, 1.0]])


def smooth(h, w, c=None, dtype=np.uint8):
    y, x = np.mgrid[0:h, 0:w].astype(float)
    chans = [0.5 + 0.25 * np.sin(x / 6.0 + k) * np.cos(y / 8.5) + 0.2 * np.sin((x + 0.7 * y) / 11.0)
             for k in range(c or 1)]
    a = np.stack(chans, axis=-1) if c else chans[0]
    if dtype in (np.float32, np.float64):
        return a.astype(dtype)
    top = np.iinfo(dtype).max
    return np.round(a * top).astype(dtype)


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.int16, np.float32, np.float64])
@pytest.mark.parametrize("c", [None, 1, 2, 3, 4])
@pytest.mark.parametrize("interp", ["nearest", "bilinear", "bicubic"])
def test_identity_and_translation_exact(dtype, c, interp):
    a = smooth(23, 31, c, dtype)
    np.testing.assert_array_equal(p2.warp(a, np.eye(3), interpolation=interp), a)
    t = np.array([[1.0, 0, 3], [0, 1, -2], [0, 0, 1]])
    b = p2.warp(a, t, interpolation=interp, fill=7)
    np.testing.assert_array_equal(b[:21, 3:], a[2:, :28])
    assert (b[21:] == 7).all() and (b[:, :3] == 7).all()


def test_lines_up_with_opencv():
    cv2 = pytest.importorskip("cv2")
    a = smooth(150, 200, 3)
    for interp, flag in [("nearest", cv2.INTER_NEAREST), ("bilinear", cv2.INTER_LINEAR),
                         ("bicubic", cv2.INTER_CUBIC)]:
        ours = p2.warp(a, H, (180, 230), interpolation=interp).astype(int)
        theirs = cv2.warpPerspective(a, H, (230, 180), flags=flag).astype(int)
        inner = np.abs(ours - theirs)[20:160, 20:200]
        # OpenCV quantises the sub-pixel position to 1/32: a level or two
        assert np.percentile(inner, 99) <= (0 if interp == "nearest" else 2)


def test_behind_the_camera_is_border():
    a = smooth(60, 60)
    out = p2.warp(a, -np.eye(3), fill=9)
    assert (out == 9).all()
    g = np.array([[-1.0, 0, 50], [0, -1, 0], [0, -0.02, 1]])
    out = p2.warp(a, g, (110, 200), inverse=True, fill=9, border="replicate")
    assert (out[51:] == 9).all()


def test_view_without_copy_and_out():
    a = smooth(50, 60, 3)
    crop = a[5:45, 7:50]
    assert not crop.flags.c_contiguous
    np.testing.assert_array_equal(p2.warp(crop, np.eye(3)), crop)
    out = np.full((40, 43, 3), 5, np.uint8)
    r = p2.warp(crop, np.eye(3), out=out, rows=(10, 20))
    assert r is out
    np.testing.assert_array_equal(out[10:20], crop[10:20])
    assert (out[:10] == 5).all() and (out[20:] == 5).all()
    # strided columns are copied, not refused
    np.testing.assert_array_equal(p2.warp(a[:, ::2], np.eye(3)), a[:, ::2])


def test_transparent_and_fill_per_channel():
    a = smooth(20, 20, 2, np.float32)
    t = np.array([[1.0, 0, 10], [0, 1, 0], [0, 0, 1]])
    out = np.full((20, 20, 2), -1, np.float32)
    p2.warp(a, t, out=out, border="transparent")
    assert (out[:, :10] == -1).all()
    b = p2.warp(a, t, fill=(0.25, 0.75))
    assert (b[:, :9, 0] == 0.25).all() and (b[:, :9, 1] == 0.75).all()
    # a new output under a transparent border is zeros where nothing is drawn
    # (the other borders write every pixel into an uninitialised array)
    for _ in range(3):
        junk = np.full((20, 20, 2), 9, np.float32)  # freed memory the next array may get
        del junk
        z = p2.warp(a, t, border="transparent")
        assert (z[:, :10] == 0).all()
        np.testing.assert_array_equal(z[:, 10:], a[:, :10])
        zs = p2.warp(np.stack([a, a]), np.stack([t, t]), border="transparent")
        assert (zs[:, :, :10] == 0).all()


def test_warp_errors():
    a = smooth(10, 10)
    with pytest.raises(p2.InvalidArgument):
        p2.warp(a.astype(np.int32), np.eye(3))
    with pytest.raises(p2.InvalidArgument):
        p2.warp(np.zeros((4, 4, 5), np.uint8), np.eye(3))
    with pytest.raises(p2.InvalidArgument):
        p2.warp(a, np.eye(3), interpolation="lanczos")
    with pytest.raises(p2.InvalidArgument):
        p2.warp(a, np.eye(3), border="mirror")
    with pytest.raises(p2.InvalidArgument):
        p2.warp(a, np.eye(3), out=np.zeros((10, 10), np.uint16))
    with pytest.raises(p2.InvalidArgument):
        p2.warp(a, np.eye(3), out=a)  # overlapping buffers
    with pytest.raises(p2.InvalidArgument):
        p2.warp(a, np.eye(3), rows=(5, 20))
    with pytest.raises(p2.Degenerate):
        p2.warp(a, np.zeros((3, 3)))
    with pytest.raises(p2.NonFinite):
        p2.warp(a, np.eye(3), fill=math.nan)


def test_metric_from_two_pairs_after_affine():
    # the stratified way: affine from the vanishing line, then C* from two
    # orthogonal pairs of the affinely rectified image, then metric
    l_inf = p2.map_line(H, np.array([0.0, 0.0, 1.0]))
    inside = p2.map_points(H, np.array([[80.0, 50.0]]))[0]
    ha = p2.rectify_affine(l_inf, inside)
    a = ha @ H
    world = [([1.0, 0, -10], [0, 1.0, -20]), ([1.0, 1.0, -90], [1.0, -1.0, 15])]
    pairs = np.array([[p2.map_line(a, np.array(l)), p2.map_line(a, np.array(m))]
                      for l, m in world])
    cs = p2.dual_conic_from_orthogonal_lines_affine(pairs)
    assert (cs[2] == 0).all() and (cs[:, 2] == 0).all()
    expect = p2.map_dual_conic(a, np.diag([1.0, 1.0, 0.0]))
    assert np.linalg.norm(cs - expect / np.linalg.norm(expect)) < 1e-9
    hm = p2.rectify_metric(cs, p2.map_points(a, np.array([[80.0, 50.0]]))[0])
    p = p2.map_points(hm @ a, np.array([[0.0, 0], [160, 0], [0, 100]]))
    u, v = p[1] - p[0], p[2] - p[0]
    assert abs(u @ v) / (np.linalg.norm(u) * np.linalg.norm(v)) < 1e-9
    assert abs(np.linalg.norm(u) / np.linalg.norm(v) - 1.6) < 1e-9
    with pytest.raises(p2.InvalidArgument):
        p2.dual_conic_from_orthogonal_lines_affine(pairs[:1])
    with pytest.raises(p2.Degenerate):
        p2.dual_conic_from_orthogonal_lines_affine(np.stack([pairs[0], pairs[0]]))
    with pytest.raises(p2.IdealPoint):
        p2.dual_conic_from_orthogonal_lines_affine(
            np.array([[[0.0, 0, 1], [0, 1.0, 0]], [[1.0, 1, 0], [1, -1.0, 0]]]))


def test_warp_stack():
    a = smooth(40, 50, 3)
    t = np.array([[1.0, 0, 3], [0, 1, -2], [0, 0, 1]])
    hs = np.stack([H, t, np.eye(3)])
    images = np.stack([a, a[::-1].copy(), a[:, ::-1].copy()])
    out = p2.warp(images, hs, (45, 55), interpolation="bicubic", fill=(1, 2, 3))
    assert out.shape == (3, 45, 55, 3)
    for k in range(3):  # each image under its own map, as one warp does it
        np.testing.assert_array_equal(
            out[k], p2.warp(images[k], hs[k], (45, 55), interpolation="bicubic", fill=(1, 2, 3)))
    # one image under n maps, through a broadcast view (no copy); into out
    one = np.broadcast_to(a, (3,) + a.shape)
    dst = np.full((3, 40, 50, 3), 4, np.uint8)
    assert p2.warp(one, hs, out=dst, border="transparent") is dst
    np.testing.assert_array_equal(dst[2], a)
    np.testing.assert_array_equal(dst[1][:38, 3:], a[2:, :47])
    assert (dst[1][38:] == 4).all()
    # grey stacks (n, h, w)
    g = np.stack([smooth(20, 30), smooth(20, 30)[::-1].copy()])
    np.testing.assert_array_equal(p2.warp(g, np.stack([np.eye(3)] * 2)), g)
    with pytest.raises(p2.InvalidArgument):
        p2.warp(images, hs[:2])
    with pytest.raises(p2.InvalidArgument):
        p2.warp(a, hs)  # (h, w, 3) is not a stack of 3 (h = 40)
    with pytest.raises(p2.InvalidArgument):
        p2.warp(images, hs, out=np.zeros((2, 40, 50, 3), np.uint8))
    with pytest.raises(p2.InvalidArgument):
        p2.warp(images[:0], hs[:0])
    with pytest.raises(p2.InvalidArgument):
        p2.warp(images, np.zeros((3, 3, 4)))
    with pytest.raises(p2.Degenerate):
        p2.warp(images, np.stack([H, np.zeros((3, 3)), H]), out=dst)
    assert (dst[1][38:] == 4).all() and (dst[0] == p2.warp(a, H, border="transparent",
                                                           out=np.full_like(a, 4))).all()
    with pytest.raises(p2.NonFinite):
        p2.warp(images, np.stack([H, H, np.full((3, 3), np.nan)]), out=dst)


def test_bounds_and_fit():
    box = p2.warp_bounds(np.array([[2.0, 0, 5], [0, 2, -3], [0, 0, 1]]), 10, 20)
    np.testing.assert_allclose(box, [4, -4, 24, 36], atol=1e-12)
    with pytest.raises(p2.IdealPoint):
        p2.warp_bounds(np.array([[1.0, 0, 0], [0, 1, 0], [-0.2, 0, 1]]), 10, 20)
    f = p2.warp_fit(H, 200, 150, 640, 480)
    b = p2.warp_bounds(f, 200, 150)
    assert b[0] >= -0.5 - 1e-9 and b[2] <= 639.5 + 1e-9 and b[3] <= 479.5 + 1e-9


def test_rectify_corners_round_trip():
    world = smooth(100, 160, None, np.float32)
    photo = p2.warp(world, H, (260, 300), interpolation="bicubic")
    c = p2.map_points(H, np.array([[-0.5, -0.5], [159.5, -0.5], [159.5, 99.5], [-0.5, 99.5]]))
    h, size = p2.rectify_corners(c, (160, 100))
    assert size == (160, 100)
    back = p2.warp(photo, h, (100, 160), interpolation="bicubic")
    err = (back - world)[4:96, 4:156]
    assert 10 * math.log10(1 / np.mean(err ** 2)) >= 40
    h0, size0 = p2.rectify_corners(c)
    assert size0[0] > 100 and size0[1] > 50
    # the size goes straight into warp: the same picture as the shape (h, w)
    assert isinstance(size, p2.Size) and size.shape == (100, 160)
    assert np.array_equal(p2.warp(photo, h, size, interpolation="bicubic"), back)
    with pytest.raises(p2.Degenerate):
        p2.rectify_corners(c[[0, 1, 3, 2]])
    with pytest.raises(p2.InvalidArgument):
        p2.rectify_corners(c[:3])


def test_affine_and_metric():
    world_lines = np.array([[1.0, 0, 0], [1, 0, -160], [0, 1, 0], [0, 1, -100]])
    img = np.array([p2.map_line(H, l) for l in world_lines])
    v1, v2 = p2.meet(img[0], img[1]), p2.meet(img[2], img[3])
    inside = p2.map_points(H, np.array([[80.0, 50.0]]))[0]
    ha = p2.rectify_affine(p2.join(v1, v2), inside)
    m = [p2.map_line(ha, l) for l in img]
    for a, b in [(m[0], m[1]), (m[2], m[3])]:
        assert abs(a[0] * b[1] - a[1] * b[0]) / (np.hypot(*a[:2]) * np.hypot(*b[:2])) < 1e-12
    cs = p2.map_dual_conic(H, np.diag([1.0, 1.0, 0.0]))
    hm = p2.rectify_metric(cs, inside)
    g = hm @ H
    p = p2.map_points(g, np.array([[0.0, 0], [160, 0], [0, 100]]))
    u, v = p[1] - p[0], p[2] - p[0]
    assert abs(u @ v) / (np.linalg.norm(u) * np.linalg.norm(v)) < 1e-9
    assert abs(np.linalg.norm(u) / np.linalg.norm(v) - 1.6) < 1e-9
    # C* from five orthogonal pairs
    rng = np.random.default_rng(5)
    pairs = []
    for _ in range(6):
        x, y, t = rng.uniform(0, 160), rng.uniform(0, 100), rng.uniform(0, 3)
        l = np.array([math.cos(t), math.sin(t), -(math.cos(t) * x + math.sin(t) * y)])
        n = np.array([-math.sin(t), math.cos(t), -(-math.sin(t) * x + math.cos(t) * y)])
        pairs.append([p2.map_line(H, l), p2.map_line(H, n)])
    ce = p2.dual_conic_from_orthogonal_lines(np.array(pairs))
    assert np.linalg.norm(ce / np.linalg.norm(ce) - cs / np.linalg.norm(cs)) < 1e-9
    with pytest.raises(p2.InvalidArgument):
        p2.dual_conic_from_orthogonal_lines(np.array(pairs)[:4])
    vl = p2.join(v1, v2)
    with pytest.raises(p2.IdealPoint):
        p2.rectify_affine(vl, np.array([0.0, -vl[2] / vl[1]]))  # a point on the line
    with pytest.raises(p2.Degenerate):
        p2.rectify_metric(np.eye(3), inside)



# numpy's pad modes of the borders: OpenCV's REFLECT is numpy's "symmetric",
# REFLECT_101 numpy's "reflect"
PAD_MODES = {"replicate": "edge", "reflect": "symmetric", "reflect101": "reflect", "wrap": "wrap"}


@pytest.mark.parametrize("border", sorted(PAD_MODES))
@pytest.mark.parametrize("dtype", [np.uint8, np.int16, np.float64])
@pytest.mark.parametrize("interp", ["nearest", "bilinear", "bicubic"])
def test_borders_are_numpy_pads(border, dtype, interp):
    """A border is the source padded by numpy in its mode: the warp under
    the border equals the warp of the padded source under a constant one,
    wherever the preimage lies within the pad; integer shifts bit for bit."""
    a = smooth(37, 45, 3, dtype)
    if dtype == np.int16:
        a = (a.astype(np.int32) * 2 - 32767).astype(np.int16)
    P = 60
    padded = np.pad(a, ((P, P), (P, P), (0, 0)), mode=PAD_MODES[border])
    for tx, ty in [(19, 0), (-23, 5), (27, -31)]:
        t = np.array([[1.0, 0, tx], [0, 1, ty], [0, 0, 1]])
        got = p2.warp(a, t, (50, 60), interpolation=interp, border=border)
        want = padded[P - ty:P - ty + 50, P - tx:P - tx + 60]
        np.testing.assert_array_equal(got, want)
    h = np.array([[0.9, 0.2, 10.0], [-0.15, 0.95, 4.0], [3e-3, -2e-3, 1.0]])
    shift = np.array([[1.0, 0, -P], [0, 1, -P], [0, 0, 1]])
    got = p2.warp(a, h, (60, 70), interpolation=interp, border=border)
    want = p2.warp(padded, h @ shift, (60, 70), interpolation=interp, border="constant", fill=-1)
    g = np.linalg.inv(h)
    y, x = np.mgrid[0:60, 0:70].astype(float)
    X, Y, W = (g[i, 0] * x + g[i, 1] * y + g[i, 2] for i in range(3))
    u, v = X / W, Y / W
    inside = (W > 0) & (u > 3 - P) & (v > 3 - P) & (u < 37 + P - 4) & (v < 45 + P - 4)
    assert inside.mean() > 0.9
    tol = 1e-4 if dtype == np.float64 else 0  # f64 arithmetic is in doubles
    diff = np.abs(got.astype(float) - want.astype(float))[inside]
    assert diff.max() <= tol * max(1.0, np.abs(a).max())


def test_borders_against_opencv():
    cv2 = pytest.importorskip("cv2")
    a = smooth(120, 160, 3)
    h = np.array([[0.5, 0.1, 40.0], [-0.05, 0.55, 30.0], [1e-3, 5e-4, 1.0]])
    for border, flag in [("reflect", cv2.BORDER_REFLECT), ("reflect101", cv2.BORDER_REFLECT_101),
                         ("wrap", cv2.BORDER_WRAP), ("replicate", cv2.BORDER_REPLICATE)]:
        ours = p2.warp(a, h, (200, 260), border=border).astype(int)
        theirs = cv2.warpPerspective(a, h, (260, 200), flags=cv2.INTER_LINEAR,
                                     borderMode=flag).astype(int)
        assert np.percentile(np.abs(ours - theirs), 99) <= 2


@pytest.mark.parametrize("interp", ["nearest", "bilinear", "bicubic"])
def test_threads_give_the_same_pixels(interp):
    a = smooth(600, 800, 3)
    one = p2.warp(a, H, (630, 830), interpolation=interp, threads=1)
    for n in (None, 2, 3, 7, 64):
        np.testing.assert_array_equal(p2.warp(a, H, (630, 830), interpolation=interp,
                                              threads=n), one)
    part = p2.warp(a, H, (630, 830), interpolation=interp, rows=(17, 601), threads=4,
                   border="transparent")
    whole = p2.warp(a, H, (630, 830), interpolation=interp, threads=1, border="transparent")
    np.testing.assert_array_equal(part[17:601], whole[17:601])
    assert (part[:17] == 0).all() and (part[601:] == 0).all()
    stack = np.stack([a, a[::-1].copy()])
    hs = np.stack([H, np.eye(3)])
    np.testing.assert_array_equal(p2.warp(stack, hs, threads=3), p2.warp(stack, hs, threads=1))


def test_threads_errors_and_bands():
    a = smooth(20, 30)
    for bad in (0, -1, 1.5, 2 ** 70):
        with pytest.raises(p2.InvalidArgument, match="warp: threads"):
            p2.warp(a, np.eye(3), threads=bad)
    for bad in ("2", True, 2j):
        with pytest.raises(TypeError, match="warp: threads"):
            p2.warp(a, np.eye(3), threads=bad)
    assert p2.warp(a, np.eye(3), threads=2.0).shape == a.shape
    # a singular H fails on every band, and nothing is written
    out = np.full((400, 600), 5, np.uint8)
    with pytest.raises(p2.Degenerate):
        p2.warp(smooth(400, 600), np.zeros((3, 3)), out=out, threads=4)
    assert (out == 5).all()
    from p2geom._image import _bands
    for begin, end, width, threads in [(0, 1080, 1920, 8), (5, 1000, 1920, 3), (0, 7, 1920, 4),
                                       (0, 100, 10, 4), (3, 3000, 2000, 64)]:
        bands = _bands(begin, end, width, threads)
        assert bands[0][0] == begin and bands[-1][1] == end and len(bands) <= threads
        assert all(b[1] == c[0] for b, c in zip(bands, bands[1:]))
        assert all((b[1] - b[0]) % 16 == 0 for b in bands[:-1])


def test_f32_fill_beyond_range_and_long_translation():
    a = smooth(20, 30, None, np.float32)
    with pytest.raises(p2.OutOfRange):
        p2.warp(a, np.eye(3), fill=1e39)
    t = np.array([[1.0, 0, 50000], [0, 1, 0], [0, 0, 1]])
    out = p2.warp(a, t, border="wrap")
    np.testing.assert_array_equal(out, np.roll(a, 50000 % 30, axis=1))


def test_rectify_size_beyond_the_warp_is_an_error():
    with pytest.raises(p2.OutOfRange):
        p2.rectify_corners([[0, 0], [3e9, 0], [3e9, 100], [0, 100]])
    h, size = p2.rectify_corners([[0, 0], [3e9, 0], [3e9, 100], [0, 100]], size=(640, 0))
    assert size == (640, 100)


@pytest.mark.skipif(not hasattr(__import__("os"), "fork"), reason="no fork")
def test_threads_after_fork():
    """A child forked after the threads were made warps on threads of its own."""
    import os
    from p2geom._image import _bands
    a = smooth(600, 800)
    assert len(_bands(0, 600, 800, 4)) == 4  # the pool is used
    want = p2.warp(a, H, threads=4)
    pid = os.fork()
    if pid == 0:  # the child: exit 0 when its threaded warp is the parent's
        ok = np.array_equal(p2.warp(a, H, threads=4), want)
        os._exit(0 if ok else 1)
    _, status = os.waitpid(pid, 0)
    assert os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0


def test_size_and_plain_shape():
    """A Size (width, height) is the output's size; a plain pair keeps
    meaning numpy's shape (height, width), as in 1.1."""
    photo = smooth(120, 200, None, np.float32)
    corners = [[10, 20], [180, 10], [190, 110], [5, 100]]
    h, size = p2.rectify_corners(corners)
    w, hh = size                                  # 1.1's unpacking: (width, height)
    assert (w, hh) == (size.width, size.height) and size.shape == (hh, w) and w != hh
    by_size = p2.warp(photo, h, size)
    assert by_size.shape == (hh, w)
    assert np.array_equal(by_size, p2.warp(photo, h, (hh, w)))      # plain: (h, w)
    assert p2.warp(photo, h, (w, hh)).shape == (w, hh)               # never reinterpreted
    # the right picture: the corners land on the output's corners
    quad = p2.map_points(h, np.asarray(corners, float))
    assert np.allclose(quad, [[-0.5, -0.5], [w - 0.5, -0.5], [w - 0.5, hh - 0.5],
                              [-0.5, hh - 0.5]], atol=1e-6)
    assert np.array_equal(p2.warp(photo, *p2.rectify_corners(corners)), by_size)
    np.testing.assert_array_equal(p2.warp_bounds(h, size), p2.warp_bounds(h, w, hh))
    # a Size in a stack warp too
    stack = p2.warp(np.stack([photo, photo]), np.stack([h, h]), size)
    assert stack.shape == (2, hh, w) and np.array_equal(stack[1], by_size)
    # the pickled Size is a Size
    import pickle
    assert pickle.loads(pickle.dumps(size)) == size and isinstance(
        pickle.loads(pickle.dumps(size)), p2.Size)


@pytest.mark.parametrize("interp", ["nearest", "bilinear", "bicubic"])
def test_affine_2x3_is_the_3x3(interp):
    """A 2 x 3 affinity (cv2.warpAffine's) warps as [[A], [0, 0, 1]]."""
    a = smooth(60, 80, 3)
    m = np.array([[0.9, 0.2, 5.5], [-0.1, 1.1, -3.25]])
    h = np.vstack([m, [0, 0, 1]])
    for inverse in (False, True):
        np.testing.assert_array_equal(
            p2.warp(a, m, (70, 90), interpolation=interp, inverse=inverse),
            p2.warp(a, h, (70, 90), interpolation=interp, inverse=inverse))
    stack = np.stack([a, a[::-1].copy()])
    np.testing.assert_array_equal(p2.warp(stack, np.stack([m, 0.5 * m])),
                                  p2.warp(stack, np.stack([h, np.vstack([0.5 * m, [0, 0, 1]])])))
    np.testing.assert_array_equal(p2.warp_bounds(m, 80, 60), p2.warp_bounds(h, 80, 60))
    np.testing.assert_array_equal(p2.warp_fit(m, 80, 60, 100, 50), p2.warp_fit(h, 80, 60, 100, 50))
    with pytest.raises(p2.InvalidArgument, match=r"warp: H must have shape \(3, 3\) or \(2, 3\)"):
        p2.warp(a, m[:, :2])


def test_warp_rows_without_out_is_deterministic():
    a = smooth(50, 60)
    for border in ("constant", "replicate", "transparent"):
        one = p2.warp(a, H, (40, 70), rows=(5, 17), border=border, fill=9)
        assert (one[:5] == 0).all() and (one[17:] == 0).all()
        np.testing.assert_array_equal(one[5:17], p2.warp(a, H, (40, 70), border=border,
                                                         fill=9)[5:17])
        np.testing.assert_array_equal(one, p2.warp(a, H, (40, 70), rows=(5, 17), border=border,
                                                   fill=9))
    stack = p2.warp(np.stack([a, a]), np.stack([H, H]), (40, 70), rows=(5, 17))
    assert (stack[:, :5] == 0).all() and (stack[:, 17:] == 0).all()
    # rows and sizes are never truncated: 2.0 is 2, 2.5 refused
    np.testing.assert_array_equal(p2.warp(a, H, (40, 70), rows=(5.0, 17.0)), one[...] * 0 +
                                  p2.warp(a, H, (40, 70), rows=(5, 17)))
    for bad in [(2.5, 9), (0, 9.5), (9, 5), (0, 41), (-1, 3), (0, 2 ** 70), (0,), (1, 2, 3)]:
        with pytest.raises(p2.InvalidArgument, match="warp: rows"):
            p2.warp(a, H, (40, 70), rows=bad)
    for bad in [("0", 9), (True, 9), "09", (0, 9j)]:
        with pytest.raises((TypeError, p2.InvalidArgument), match="warp: rows"):
            p2.warp(a, H, (40, 70), rows=bad)


def test_warp_stack_refuses_complex_and_strings():
    a = smooth(20, 30)
    hs = np.stack([H, H])
    for bad in (hs.astype(complex), [[["1", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]]] * 2,
                np.ma.masked_array(hs)):
        with pytest.raises(TypeError, match="warp: H"):
            p2.warp(np.stack([a, a]), bad)
    for bad in (np.stack([a, a]).astype(complex), np.array([[["x"]]] * 2), np.stack([a, a]) > 3,
                np.ma.masked_array(np.stack([a, a]))):
        with pytest.raises(TypeError, match="warp: image"):
            p2.warp(bad, hs)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # refused, not cast with a ComplexWarning
        with pytest.raises(TypeError, match="warp: H"):
            p2.warp(a, H.astype(complex))


def test_warp_fill_size_and_option_strictness():
    a = smooth(20, 30, 3)
    for bad in ("1", True, [1, 2, "3"], [1, 2, True], 1j, None):
        with pytest.raises(TypeError, match="warp: fill"):
            p2.warp(a, H, fill=bad)
    for bad in ([1, 2], [[1, 2, 3]], np.ones((1, 3))):
        with pytest.raises(p2.InvalidArgument, match="warp: fill must be a number or 3 numbers"):
            p2.warp(a, H, fill=bad)
    with pytest.raises(p2.InvalidArgument, match="warp: fill = an integer of 2001 bits, beyond the range of a double"):
        p2.warp(a, H, fill=2 ** 2000)
    with pytest.raises(p2.NonFinite, match="warp: NaN or infinity in fill"):
        p2.warp(a, H, fill=math.nan)
    assert p2.warp(a, H, fill=np.array([1.0, 2, 3])).shape == a.shape
    assert p2.warp(a, H, fill=np.float32(4)).shape == a.shape
    for bad in [(2 ** 70, 1), (0, 5), (2.5, 4), (1, 2, 3), (1,)]:
        with pytest.raises(p2.InvalidArgument, match="warp: shape"):
            p2.warp(a, H, bad)
    with pytest.raises(p2.InvalidArgument, match="warp: shape"):
        p2.warp(a, H, p2.Size(2 ** 31, 1))
    for bad in [("4", 4), (True, 4)]:
        with pytest.raises(TypeError, match="warp: shape"):
            p2.warp(a, H, bad)
    assert p2.warp(a, H, (4.0, 5.0)).shape == (4, 5, 3)
    for kw, bad, cls in [("interpolation", "cubic", p2.InvalidArgument),
                         ("interpolation", ["bilinear"], p2.InvalidArgument),
                         ("border", 0, p2.InvalidArgument), ("inverse", "no", TypeError),
                         ("inverse", 2, TypeError), ("tol", "0", TypeError),
                         ("tol", 2 ** 2000, p2.InvalidArgument), ("tol", -1, p2.InvalidArgument),
                         ("out", [[0]], TypeError)]:
        with pytest.raises(cls, match=f"warp: {kw}"):
            p2.warp(a, H, **{kw: bad})
    with pytest.raises(p2.Degenerate, match=c_rule("warp", "p2_warp", p2.Degenerate)):
        p2.warp(a, np.zeros((3, 3)))
    with pytest.raises(p2.NonFinite, match="warp: NaN or infinity in H"):
        p2.warp(a, np.full((3, 3), np.nan))
