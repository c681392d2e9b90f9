"""p2geom.line_segments: segments on drawn edges, none in noise, colour and
the sample types, bad input."""
import numpy as np
import pytest

import p2geom


def square(w=120, h=90, lo=50, hi=200, box=(30.0, 20.0, 90.0, 70.0)):
    """A bright axis-aligned box over [x0, x1] x [y0, y1], anti-aliased by
    its coverage of each pixel (pixel x covers [x - 1/2, x + 1/2))."""
    x0, y0, x1, y1 = box
    xs = np.arange(w, dtype=float)
    ys = np.arange(h, dtype=float)
    cx = np.clip(np.minimum(xs + 0.5, x1) - np.maximum(xs - 0.5, x0), 0, 1)
    cy = np.clip(np.minimum(ys + 0.5, y1) - np.maximum(ys - 0.5, y0), 0, 1)
    return lo + (hi - lo) * np.outer(cy, cx)


def near_box(seg, box, tol=1.0):
    x0, y0, x1, y1 = box
    for s in seg:
        ends = s[:4].reshape(2, 2)
        ok = (np.all(np.abs(ends[:, 0] - x0) <= tol) or np.all(np.abs(ends[:, 0] - x1) <= tol)
              or np.all(np.abs(ends[:, 1] - y0) <= tol) or np.all(np.abs(ends[:, 1] - y1) <= tol))
        if not ok:
            return False
    return True


def test_square_edges():
    g = np.round(square()).astype(np.uint8)
    seg = p2geom.line_segments(g)
    assert seg.shape[1] == 6 and seg.dtype == np.float64
    assert len(seg) >= 4
    assert near_box(seg, (30.0, 20.0, 90.0, 70.0))
    assert np.all(seg[:, 4] >= 1.0) and np.all(seg[:, 5] > 0)


def test_types_and_colour_agree():
    g = square()
    u8 = np.round(g).astype(np.uint8)
    ref = p2geom.line_segments(u8)
    u16 = u8.astype(np.uint16) * 257
    f32 = (u8 / np.float32(255)).astype(np.float32)
    for im in (u16, f32, np.dstack([u8, u8, u8]), u8[:, :, None], np.dstack([u8, u8 * 0 + 255])):
        seg = p2geom.line_segments(im)
        assert seg.shape == ref.shape
        np.testing.assert_allclose(seg[:, :5], ref[:, :5], atol=1e-3)
    # a view with rows apart (a crop) reads the same pixels
    big = np.zeros((100, 140), np.uint8)
    big[5:95, 10:130] = u8
    crop = p2geom.line_segments(big[5:95, 10:130])
    np.testing.assert_allclose(crop, ref, atol=1e-9)


def test_noise():
    rng = np.random.default_rng(3)
    total = 0
    for _ in range(5):
        im = np.clip(rng.normal(128, 40, (160, 160)), 0, 255).astype(np.uint8)
        total += len(p2geom.line_segments(im))
    assert total <= 5


def test_options_and_work_size():
    g = np.round(square()).astype(np.uint8)
    full = p2geom.line_segments(g, scale=1.0)
    assert near_box(full, (30.0, 20.0, 90.0, 70.0))
    strict = p2geom.line_segments(g, log_eps=3.0)
    assert np.all(strict[:, 5] > 3.0)
    assert p2geom.line_segments_work_size(1280, 960) > 1280 * 960 * 0.64 * 20


def test_bad():
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.line_segments(np.zeros((10, 10), np.float64))
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.line_segments(np.zeros((10, 10, 5), np.uint8))
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.line_segments(np.zeros((0, 10), np.uint8))
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.line_segments(np.zeros((10, 10), np.uint8), scale=1.5)
    with pytest.raises(p2geom.InvalidArgument):
        p2geom.line_segments(np.zeros((10, 10), np.uint8), log_eps=np.nan)
    f = np.zeros((10, 10), np.float32)
    f[3, 3] = np.nan
    with pytest.raises(p2geom.NonFinite):
        p2geom.line_segments(f)


def test_many_segments():
    """More segments than the first guess of room (w h / 256, 625 here):
    the count the library asks for, then all of them."""
    sq = 20
    board = ((np.arange(400)[:, None] // sq + np.arange(400)[None, :] // sq) % 2 * 150 + 50)
    seg = p2geom.line_segments(board.astype(np.uint8), scale=1.0)
    assert len(seg) > 625
    # every segment on a square's side, the lines x, y = k sq - 1/2
    mid = (seg[:, :2] + seg[:, 2:4]) / 2
    d = np.abs((mid + 0.5) / sq - np.round((mid + 0.5) / sq)) * sq
    assert np.all(np.minimum(d[:, 0], d[:, 1]) <= 1.0)
