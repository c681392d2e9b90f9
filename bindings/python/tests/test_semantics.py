"""The natural forms of the README's "Semantics": arrays out, ideal flags on
request, H oriented (its inputs' images at w > 0) and at |h33| = 1 unless
h33 is negligible."""
import numpy as np
import pytest

import p2geom as p2
from conftest import assert_natural

EPS = np.finfo(float).eps


def w_of(h, src):
    return src @ h[2, :2] + h[2, 2]


def document_case(rng):
    """A document photographed from the side: pixel coordinates, so that at
    unit Frobenius norm h33 is about 0.005 (the reported surprise)."""
    src = np.array([[0.0, 0], [2100, 0], [2100, 2970], [0, 2970]])  # an A4 page at 0.1 mm
    h = np.array([[0.3, 0.05, 410.0], [-0.02, 0.35, 220.0], [-2e-5, 1e-5, 1.0]])
    dst = p2.map_points(h, src)
    more = rng.uniform(0, [2100, 2970], (40, 2))
    return h, src, dst, more, p2.map_points(h, more)


@pytest.mark.parametrize("method", ["4pt", "dlt", "ml"])
def test_h33_is_one_in_the_document_case(rng, method):
    h, src, dst, more, mdst = document_case(rng)
    s, d = (src, dst) if method == "4pt" else (np.r_[src, more], np.r_[dst, mdst])
    e, _ = p2.homography(s, d, method=method)
    assert abs(e[2, 2] - 1.0) <= 2 * EPS  # h33 of the truth is positive at the inputs
    np.testing.assert_allclose(e, h, rtol=1e-6, atol=1e-9 * np.abs(h).max())
    assert_natural(e, s)
    assert abs(np.linalg.norm(e)) > 100  # not the unit-norm representative


@pytest.mark.parametrize("method", ["4pt", "dlt", "ml"])
def test_sign_puts_the_images_in_front(rng, method):
    # w = x - 0.5: positive at the inputs (x > 1), negative at the origin, so
    # the oriented H has h33 = -1: |h33| = 1 with the sign of orientation
    h = np.array([[1.0, 0.2, 0.0], [0.1, 1.0, 0.0], [1.0, 0.0, -0.5]])
    src = rng.uniform(1.0, 3.0, (4 if method == "4pt" else 30, 2))
    dst = p2.map_points(h, src)
    e, _ = p2.homography(src, dst, method=method)
    assert (w_of(e, src) > 0).all()
    assert e[2, 2] == pytest.approx(-1.0, abs=2 * EPS)
    np.testing.assert_allclose(e, h / abs(h[2, 2]), rtol=1e-8, atol=1e-8)
    # the same from the other representative of the truth, refined from it
    r, _ = p2.homography_refine(-7.0 * h, src, dst)
    assert (w_of(r, src) > 0).all() and r[2, 2] == pytest.approx(-1.0, abs=2 * EPS)


def test_h33_zero_keeps_unit_norm(rng):
    # (x, y) -> (1/x, y/x): h33 = 0 is a homography like another; never divided by
    h = np.array([[0.0, 0, 1], [0, 1, 0], [1, 0, 0]])
    src = rng.uniform(1.0, 2.0, (4, 2))
    e, _ = p2.homography(src, p2.map_points(h, src), method="4pt")
    assert abs(e[2, 2]) <= 1e-12 * np.abs(e).max()
    assert np.linalg.norm(e) == pytest.approx(1.0, abs=8 * EPS)
    assert (w_of(e, src) > 0).all()


def test_stacks_are_each_natural(rng):
    src = rng.uniform(-1, 1, (50, 4, 2))
    h = np.tile(np.eye(3), (50, 1, 1))
    h[:, 2, :2] = rng.normal(0, 0.2, (50, 2))
    h[::2] *= -3.0  # half the truths given with the other sign and scale
    dst = p2.map_points(h, src)
    e, _ = p2.homography(src, dst, method="4pt")
    for i in range(50):
        assert_natural(e[i], src[i])
        assert (w_of(e[i], src[i]) > 0).all()


def test_map_points_returns_an_array():
    h = np.array([[1.0, 0, 2], [0, 1, 3], [0, 0, 1]])
    y = p2.map_points(h, [[0.0, 0.0], [1.0, 1.0]]) + 1  # the cv2 user's first line
    assert isinstance(y, np.ndarray) and y.tolist() == [[3.0, 4.0], [4.0, 5.0]]
    y, ideal = p2.map_points(h, [[0.0, 0.0]], return_ideal=True)
    assert ideal.dtype == np.bool_ and ideal.tolist() == [False]


def test_map_point_inhomogeneous_in_and_out():
    h = np.array([[2.0, 0, 0], [0, 2, 0], [0, 0, 1]])
    assert p2.map_point(h, (1.0, 3.0)).tolist() == [2.0, 6.0]  # (x, y) in, (x', y') out
    assert p2.map_point(h, (1.0, 3.0, 1.0)).tolist() == [2.0, 6.0, 1.0]  # homogeneous stays
    swap = np.array([[0.0, 0, 1], [0, 1, 0], [1, 0, 0]])
    y, ideal = p2.map_point(swap, (0.0, 3.0), return_ideal=True, tol=0.0)
    assert ideal and np.isnan(y).all()  # the image at infinity is reported, never 0 or huge


def test_public_namespace_is_the_api():
    import types
    for name in ("estimate", "conic", "refine", "geometry", "linalg", "hierarchy"):
        assert not isinstance(getattr(p2, name, None), types.ModuleType), name
    modules = [n for n, v in vars(p2).items()
               if isinstance(v, types.ModuleType) and not n.startswith("_")]
    assert modules == []
    assert callable(p2.homography_estimate) and callable(p2.homography_refine)


def test_hints_are_numpy_typing():
    import typing
    hints = typing.get_type_hints(p2.map_points)
    assert "ArrayLike" in str(hints["xy"]) or "Sequence" in str(hints["xy"])
    for f in (p2.join, p2.homography, p2.map_line, p2.mat3_inverse, p2.classify):
        hints = typing.get_type_hints(f)
        assert all(v is not typing.Any for k, v in hints.items()
                   if k not in ("return", "options")), f


def document_lines(rng):
    """The document case of points seen as lines: the page's edges, its
    diagonals and random lines through its points, and their images."""
    h, src, dst, more, mdst = document_case(rng)
    pts = np.c_[np.r_[src, more], np.ones(len(src) + len(more))]
    pairs = [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2), (1, 3)] + [
        (4 + i, 5 + i) for i in range(0, 20, 2)]
    lines = np.array([np.cross(pts[i], pts[j]) for i, j in pairs])
    return h, lines, p2.map_line(h, lines), src, dst


def test_lines_and_mixed_are_natural(rng):
    # the same rule as the point estimators: |h33| = 1 at the truth's sign
    # (h33 > 0 and det H > 0: l' = adj(H)ᵀ·l is a positive multiple of H⁻ᵀ·l)
    h, lines, mlines, src, dst = document_lines(rng)
    for e, _ in (p2.homography_from_lines(lines, mlines),
                 p2.homography_mixed(src[:2], dst[:2], lines[:6], mlines[:6]),
                 p2.homography_mixed(src, dst, lines, mlines)):
        assert e[2, 2] == pytest.approx(1.0, abs=2 * EPS)
        np.testing.assert_allclose(e, h, rtol=1e-6, atol=1e-9 * np.abs(h).max())
        assert abs(np.linalg.norm(e)) > 100  # not the unit-norm representative
    # the orientation is the library's: every l' reversed reverses H, and
    # h33 = -1 then (H and -H are one map, only one maps l to +l')
    r, _ = p2.homography_from_lines(lines, -mlines)
    assert r[2, 2] == pytest.approx(-1.0, abs=2 * EPS)
    np.testing.assert_allclose(r, -p2.homography_from_lines(lines, mlines)[0], rtol=1e-12,
                               atol=1e-12 * np.abs(h).max())
    # the scale of the inputs changes nothing (natural form: one H per map)
    e, _ = p2.homography_from_lines(lines * 1e-7, mlines * 3e5)
    np.testing.assert_allclose(e, p2.homography_from_lines(lines, mlines)[0], rtol=1e-9,
                               atol=1e-9 * np.abs(h).max())


def test_lines_with_h33_zero_keep_unit_norm(rng):
    h = np.array([[0.0, 0, 1], [0, 1, 0], [1, 0, 0]])
    pts = np.c_[rng.uniform(1.0, 2.0, (12, 2)), np.ones(12)]
    lines = np.cross(pts[0::2], pts[1::2])
    e, _ = p2.homography_from_lines(lines, p2.map_line(h, lines))
    assert abs(e[2, 2]) <= 1e-12 * np.abs(e).max()
    assert np.linalg.norm(e) == pytest.approx(1.0, abs=8 * EPS)
    assert p2.mat3_proportional(e, h)


def _hom_w(h, xy):
    return np.asarray(xy) @ h[2, :2] + h[2, 2]


def test_rectification_h_is_natural(rng):
    """rectify_corners (with and without the photo's size): |h33| = 1, the
    corners in front, the same map; h33 = 0 (the origin on the vanishing
    line) keeps |H|_F = 1."""
    corners = np.array([[149.3, 54.4], [450.7, 165.1], [470.8, 403.9], [113.8, 354.4]])
    for h, size in (p2.rectify_corners(corners), p2.rectify_corners(corners, (300, 200)),
                    p2.rectify_corners(corners, image_size=(640, 480))):
        assert_natural(h, corners)
        assert h[2, 2] == 1.0 and (_hom_w(h, corners) > 0).all()
        assert np.abs(h).max() < 1e4          # not the 1e16-1e18 of the raw solve
        w, hh = size
        np.testing.assert_allclose(p2.map_points(h, corners),
                                   [[-0.5, -0.5], [w - 0.5, -0.5], [w - 0.5, hh - 0.5],
                                    [-0.5, hh - 0.5]], atol=1e-9 * max(w, hh))
    # the origin on the vanishing line: h33 = 0 is kept, at unit norm
    hr = np.array([[1.0, 0, 5], [0, 1, 7], [0.01, 0.01, 0]])
    c = p2.map_points(np.linalg.inv(hr), [[1, 1], [3, 1], [3, 2], [1, 2.0]])
    h, size = p2.rectify_corners(c, (200, 100))
    assert abs(h[2, 2]) <= 1e-12 * np.abs(h).max()
    assert_natural(h, c)
    assert (_hom_w(h, c) > 0).all()


def test_rectify_affine_metric_and_warp_fit_are_natural():
    h = np.array([[0.92, 0.11, 12.0], [-0.06, 1.05, 6.0], [2e-4, 4e-4, 1.0]])
    inside = [50.0, 40.0]
    for k in (1e-9, -3.0, 1e9):  # any representative of the vanishing line
        ha = p2.rectify_affine(k * h[2], inside)
        assert_natural(ha, [inside]) and abs(ha[2, 2]) == 1.0 and _hom_w(ha, [inside])[0] > 0
    g = p2.warp_fit(h * 1e-12, 200, 100, 400, 300)   # a scaled H: the same natural G
    corners = [[0, 0], [200, 0], [200, 100], [0, 100]]
    assert g[2, 2] == 1.0 and (_hom_w(g, corners) > 0).all()
    np.testing.assert_allclose(p2.warp_fit(h, 200, 100, 400, 300), g, rtol=1e-12)
    hi = np.linalg.inv(h)
    dual = hi @ np.diag([1.0, 1, 0]) @ hi.T             # the image of C*inf under h⁻¹
    hm = p2.rectify_metric(dual, inside)
    assert abs(hm[2, 2]) == 1.0 and _hom_w(hm, [inside])[0] > 0


def test_rectify_auto_h_is_natural(rng):
    hr = np.array([[0.92, 0.11, 12.0], [-0.06, 1.05, 6.0], [6e-4, 9e-4, 1.0]])
    g = np.array([[[x, 0, x, 400] for x in range(0, 401, 20)] +
                  [[0, y, 400, y] for y in range(0, 401, 20)]], float)[0]
    seg = np.c_[p2.map_points(hr, g[:, :2]), p2.map_points(hr, g[:, 2:])]
    seg += rng.normal(0, 0.05, seg.shape)
    h, size, info = p2.rectify_auto(seg, image_size=(640, 480), seed=1)
    assert info.level in ("affine", "metric")
    ends = np.r_[seg[info.labels >= 0, :2], seg[info.labels >= 0, 2:4]]
    assert_natural(h, ends)
    assert abs(h[2, 2]) == 1.0 and (_hom_w(h, ends) > 0).all()


@pytest.mark.parametrize("k,shift", [(1.0, 1e8), (1e-100, 0.0), (1e100, 0.0), (1e-100, 1e8),
                                     (1e100, 1e8)])
def test_rectify_corners_survives_a_change_of_frame(rng, k, shift):
    """The photo's frame moved by 10^8 of its size and scaled by 10^±100:
    the same rectangle, H still natural (oriented, the |h33| rule)."""
    c = np.array([[149.3, 54.4], [450.7, 165.1], [470.8, 403.9], [113.8, 354.4]])
    a = rng.uniform(0, 2 * np.pi)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    t = shift * 500.0 * np.array([np.cos(a + 1), np.sin(a + 1)])
    ck = k * (c @ rot.T + t)
    h, size = p2.rectify_corners(c, (300, 200))
    hk, sk = p2.rectify_corners(ck, (300, 200))
    assert sk == size
    assert_natural(hk, ck)
    assert (_hom_w(hk, ck) > 0).all()
    # the corners are known to eps of the frame's offset: that, in pixels
    bound = 64 * EPS * (np.abs(t).max() + 500.0)
    assert np.abs(p2.map_points(hk, ck) - p2.map_points(h, c)).max() <= bound + 1e-9
