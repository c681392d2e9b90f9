"""map_points_flagged: map_points in one pass, points that are not finite
flagged instead of refused (p2_map_points_flagged)."""
import numpy as np
import pytest

import p2geom as p2


def _views(rng, k):
    h = np.tile(np.eye(3), (k, 1, 1))
    h[:, :2, :] += rng.normal(0, 0.2, (k, 2, 3))
    h[:, 2, :2] = rng.normal(0, 0.05, (k, 2))
    return h


def test_finite_points_are_map_points_bit_for_bit(rng):
    h = _views(rng, 1)[0]
    xy = rng.uniform(-50, 50, (1001, 2))
    xy[::17, 1] = -(h[2, 0] * xy[::17, 0] + h[2, 2]) / h[2, 1]  # on the vanishing line
    y, f = p2.map_points_flagged(h, xy)
    want, ideal = p2.map_points(h, xy, return_ideal=True)
    assert f.dtype == np.uint8 and f.shape == (1001,)
    assert (p2.POINT_FINITE, p2.POINT_IDEAL, p2.POINT_NONFINITE) == (0, 1, 2)
    assert ((f == p2.POINT_FINITE) == ~ideal).all()
    assert np.array_equal(f == p2.POINT_IDEAL, ideal) and not (f == p2.POINT_NONFINITE).any()
    assert np.array_equal(y, want, equal_nan=True)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_points_not_finite_are_flagged_not_refused(rng, bad):
    h = _views(rng, 1)[0]
    xy = rng.uniform(-5, 5, (40, 2))
    xy[3, 0] = bad
    xy[7, 1] = bad
    with pytest.raises(p2.NonFinite):
        p2.map_points(h, xy)
    y, f = p2.map_points_flagged(h, xy)
    assert f[3] == f[7] == p2.POINT_NONFINITE
    assert np.isnan(y[[3, 7]]).all()
    good = np.ones(40, bool)
    good[[3, 7]] = False
    assert np.array_equal(y[good], p2.map_points(h, xy[good]), equal_nan=True)


def test_stacks_broadcast_and_equal_loops(rng):
    h = _views(rng, 4)
    xy = rng.uniform(-5, 5, (4, 30, 2))
    xy[1, 2, 0] = np.nan
    y, f = p2.map_points_flagged(h, xy)
    for j in range(4):
        yj, fj = p2.map_points_flagged(h[j], xy[j])
        assert np.array_equal(y[j], yj, equal_nan=True) and np.array_equal(f[j], fj)
    y1, f1 = p2.map_points_flagged(h, xy[0])  # one point set for every H
    assert y1.shape == (4, 30, 2) and f1.shape == (4, 30)


def test_layouts_in_place_and_affine(rng):
    h = _views(rng, 1)[0]
    xy = rng.uniform(-5, 5, (12, 2))
    y, f = p2.map_points_flagged(h, xy.reshape(12, 1, 2))  # cv2's layout
    assert np.array_equal(y, p2.map_points(h, xy))
    a = np.array([[1.0, 0.5, 3.0], [0.2, 2.0, -1.0]])
    ya, _ = p2.map_points_flagged(a, xy)
    assert np.array_equal(ya, p2.map_points(np.vstack([a, [0, 0, 1]]), xy))
    buf = xy.copy()
    out, _ = p2.map_points_flagged(h, buf, out=buf)
    assert out is buf and np.array_equal(buf, y)


def test_h_checked_first_nothing_written(rng):
    xy = rng.uniform(-5, 5, (6, 2))
    out = np.full((2, 6, 2), 7.0)
    h = _views(rng, 2)
    h[1, 0, 1] = np.nan
    with pytest.raises(p2.NonFinite, match="map_points_flagged"):
        p2.map_points_flagged(h, xy, out=out)
    assert (out == 7.0).all()
    h[1] = 0.0
    with pytest.raises(p2.Degenerate, match="map_points_flagged"):
        p2.map_points_flagged(h, xy, out=out)
    assert (out == 7.0).all()
    with pytest.raises(p2.InvalidArgument):
        p2.map_points_flagged(h[0], xy, tol=-1.0)
    with pytest.raises(TypeError):
        p2.map_points_flagged(h[0], xy.astype(complex))
