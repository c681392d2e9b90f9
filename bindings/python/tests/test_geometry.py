import numpy as np
import pytest

import p2geom as p2

EPS = np.finfo(float).eps


def random_h(rng):
    return np.eye(3) + 0.3 * rng.uniform(-1, 1, (3, 3))


def test_join_meet_exact():
    assert np.array_equal(p2.join([0, 0, 1], [1, 1, 1]), [-1, 1, 0])
    assert np.array_equal(p2.meet([-1, 0, 1], [0, -1, 1]), [1, 1, 1])
    # parallel lines meet at infinity
    assert np.array_equal(p2.meet([-1, 0, 1], [-1, 0, 2]), [0, 1, 0])
    assert np.array_equal(p2.line_at_infinity(), [0, 0, 1])


def test_join_incidence_random(rng):
    for _ in range(200):
        x, y = rng.uniform(-1, 1, (2, 3))
        l = p2.join(x, y)
        # x . (x × y) = 0 to rounding (see test_incidence.c for the bound)
        assert p2.incident(x, l, tol=64 * EPS)
        assert p2.incident(y, l, tol=64 * EPS)
        assert p2.collinear(x, y, 0.3 * x - 2.0 * y, tol=64 * EPS)
        np.testing.assert_allclose(l, np.cross(x, y), rtol=0, atol=4 * EPS)


def test_coincident_is_degenerate():
    x = np.array([1.0, 2, 3])
    with pytest.raises(p2.Degenerate):
        p2.join(x, -5 * x)
    with pytest.raises(p2.Degenerate):
        p2.meet(x, 1e200 * x)
    with pytest.raises(p2.Degenerate):
        p2.join(x, [0, 0, 0])


def test_normalize_and_ideal():
    assert np.array_equal(p2.point_normalize([2, 4, -2]), [-1, -2, 1])
    np.testing.assert_allclose(p2.line_normalize([3, 4, 10]), [0.6, 0.8, 2.0], rtol=2 * EPS)
    with pytest.raises(p2.IdealPoint):
        p2.point_normalize([1, 2, 0])
    with pytest.raises(p2.IdealPoint):
        p2.line_normalize([0, 0, 3])
    assert p2.point_is_ideal([1, 2, 1e-20])
    assert not p2.point_is_ideal([1, 2, 1e-20], tol=0.0)
    assert not p2.point_is_ideal([-1e300, 2e300, 1e300])
    with pytest.raises(p2.Degenerate):
        p2.point_is_ideal([0, 0, 0])


def test_distance_angle_parallels(rng):
    assert p2.point_line_distance([-6, -8, -2], [3, 4, -5]) == pytest.approx(4.0, rel=8 * EPS)
    assert p2.line_angle([0, 1, 0], [1, -1, 0]) == pytest.approx(np.pi / 4, rel=2 * EPS)
    assert np.array_equal(p2.line_direction([1, 2, 3]), [2, -1, 0])
    for _ in range(100):
        l = rng.uniform(-1, 1, 3)
        x = np.append(rng.uniform(-1, 1, 2), 1.0) * rng.choice([-2.0, 0.5])
        par = p2.line_parallel_through(l, x)
        per = p2.line_perpendicular_through(l, x)
        assert abs(p2.point_line_distance(x, par)) < 1e-14
        assert p2.line_angle(l, par) <= 4 * EPS
        assert p2.line_angle(l, per) == pytest.approx(np.pi / 2, rel=4 * EPS)
    with pytest.raises(p2.IdealPoint):
        p2.point_line_distance([1, 1, 0], [1, 2, 3])
    with pytest.raises(p2.IdealPoint):
        p2.line_angle([0, 0, 1], [1, 2, 3])
    with pytest.raises(p2.IdealPoint):
        p2.line_parallel_through([1, 2, 3], [1, 0, 0])
    with pytest.raises(p2.IdealPoint):
        p2.line_direction([0, 0, 1])


def test_map_point_line_conic(rng):
    for _ in range(100):
        H = random_h(rng)
        x, y = rng.uniform(-1, 1, (2, 3))
        xm = p2.map_point(H, x)
        assert np.array_equal(xm, p2.mat3_mul_vec(H, x))
        # map then unmap
        back = p2.map_point(np.linalg.inv(H), xm)
        np.testing.assert_allclose(back / np.linalg.norm(back) * np.sign(back @ x),
                                   x / np.linalg.norm(x), atol=1e-13)
        # incidence preserved, and l' is H^-T l itself
        l = p2.join(x, y)
        lm = p2.map_line(H, l)
        np.testing.assert_allclose(lm, np.linalg.inv(H).T @ l, rtol=1e-13, atol=1e-14)
        assert p2.incident(xm, lm, tol=256 * EPS)
        # conic and dual conic agree: C*' ∝ adj C'
        C = rng.uniform(-1, 1, (3, 3))
        C = C + C.T
        Cm = p2.map_conic(H, C)
        assert np.array_equal(Cm, Cm.T)
        assert xm @ Cm @ xm == pytest.approx(x @ C @ x, abs=1e-13)
        Csm = p2.map_dual_conic(H, p2.mat3_adjugate(C))
        if abs(np.linalg.det(C)) > 1e-3:
            assert p2.mat3_proportional(Csm, p2.mat3_adjugate(Cm), tol=1e-12)
    singular = np.array([[1.0, 2, 3], [2, 4, 6], [1, 0, 1]])
    with pytest.raises(p2.Degenerate):
        p2.map_line(singular, [1, 2, 3])
    with pytest.raises(p2.Degenerate):
        p2.map_conic(singular, np.eye(3))
    with pytest.raises(p2.Degenerate):
        p2.map_point(singular, [-1, -1, 1])
    p2.map_dual_conic(singular, np.eye(3))  # no inverse needed


def test_map_points_batch(rng):
    H = random_h(rng)
    xy = rng.uniform(-2, 2, (1001, 2))
    out, ideal = p2.map_points(H, xy, return_ideal=True)
    assert out.shape == (1001, 2) and ideal.dtype == np.bool_ and ideal.shape == (1001,)
    # the arithmetic of p2_map_points written out, elementwise: bit for bit
    x, y = xy[:, 0], xy[:, 1]
    u = H[0, 0] * x + H[0, 1] * y + H[0, 2]
    v = H[1, 0] * x + H[1, 1] * y + H[1, 2]
    w = H[2, 0] * x + H[2, 1] * y + H[2, 2]
    r = 1.0 / w
    finite = ~ideal
    assert np.array_equal(ideal, ~(np.abs(w) > 1e-12 * np.maximum(np.abs(u), np.abs(v))))
    assert np.array_equal(out[finite], np.c_[u * r, v * r][finite])
    assert np.isnan(out[ideal]).all()
    # the homogeneous batch: each row x to H x
    xyw = rng.uniform(-1, 1, (101, 3))
    hm = p2.map_points_h(H, xyw)
    for i in (0, 50, 100):
        assert np.array_equal(hm[i], p2.mat3_mul_vec(H, xyw[i]))
    # in place, and zero-copy output
    buf = xy.copy()
    res, ideal2 = p2.map_points(H, buf, out=buf, return_ideal=True)
    assert res is buf
    np.testing.assert_array_equal(buf[finite], out[finite])
    assert np.array_equal(ideal2, ideal)
    # an empty batch
    e, f = p2.map_points(H, np.zeros((0, 2)), return_ideal=True)
    assert e.shape == (0, 2) and f.shape == (0,)


def test_map_points_flags_ideal(rng):
    # h33 = 0: (x, y) -> (1/x, y/x); x = 0 is the vanishing line
    H = np.array([[0.0, 0, 1], [0, 1, 0], [1, 0, 0]])
    xy = np.array([[2.0, 3], [0, 1], [-4, 8], [0, -5]])
    out, ideal = p2.map_points(H, xy, tol=0.0, return_ideal=True)
    assert ideal.tolist() == [False, True, False, True]
    assert np.array_equal(out[0], [0.5, 1.5])
    assert np.isnan(out[1]).all() and np.isnan(out[3]).all()
    # a projective H: points on its vanishing line (third row) go to infinity
    for _ in range(20):
        H = random_h(rng)
        x = rng.uniform(-3, 3, 50)
        y = -(H[2, 0] * x + H[2, 2]) / H[2, 1]
        _, ideal = p2.map_points(H, np.c_[x, y], return_ideal=True)
        assert ideal.all()
        # an affine H never does
        A = H.copy()
        A[2, :2] = 0
        _, ideal = p2.map_points(A, rng.uniform(-3, 3, (50, 2)), return_ideal=True)
        assert not ideal.any()


def test_map_points_reads_and_writes_in_place(rng):
    # a C-contiguous float64 input is not copied: mapping it into itself
    # changes the caller's array
    xyw = rng.uniform(-1, 1, (10, 3))
    before = xyw.copy()
    res = p2.map_points_h(2.0 * np.eye(3), xyw, out=xyw)
    assert res is xyw
    assert np.array_equal(xyw, 2.0 * before)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nonfinite_raises(bad):
    # the functions of the table: test_table.py; the point sets here
    xy = np.ones((100, 2))
    xy[99, 1] = bad
    out = np.full((100, 2), 7.0)
    with pytest.raises(p2.NonFinite):
        p2.map_points(np.eye(3), xy, out=out)
    assert (out == 7.0).all()  # untouched
    with pytest.raises(p2.NonFinite):
        p2.map_points_h(np.eye(3), np.c_[xy, np.ones(100)])


def test_bad_arguments():
    with pytest.raises(p2.InvalidArgument):
        p2.map_points(np.eye(3), np.ones((4, 3)))
    with pytest.raises(p2.InvalidArgument):
        p2.map_points(np.eye(3), np.ones((4, 2)), tol=np.nan)
    with pytest.raises(p2.InvalidArgument):
        p2.map_points(np.eye(3), np.ones((4, 2)), out=np.empty((4, 2), dtype=np.float32))
    with pytest.raises(p2.InvalidArgument):
        p2.map_points_h(np.eye(3), np.ones((4, 3)), out=np.empty((3, 3)))
    with pytest.raises(p2.Degenerate):
        p2.map_points(np.zeros((3, 3)), np.ones((4, 2)))


def test_concurrent_lines_and_stacks():
    x = np.array([2.0, -1.0, 1.0])
    l, m = p2.join(x, [0.0, 1.0, 1.0]), p2.join(x, [3.0, 5.0, 1.0])
    n = p2.join(x, [-4.0, 2.0, 1.0])
    assert p2.concurrent(l, m, n) is True
    assert p2.concurrent(l, m, [1.0, 1.0, 1.0]) is False
    got = p2.concurrent(np.stack([l, l]), m, np.stack([n, [1.0, 1.0, 1.0]]))
    assert got.dtype == bool and got.tolist() == [True, False]
