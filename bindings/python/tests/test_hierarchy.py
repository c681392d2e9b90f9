import math

import numpy as np
import pytest

import p2geom as p2

EX_2_15 = np.array([[1.707, 0.586, 1.0], [2.707, 8.242, 2.0], [1.0, 2.0, 1.0]])


def members(rng):
    """One random member of each class, with h33 = 1."""
    th, t = rng.uniform(-np.pi, np.pi), rng.uniform(-5, 5, 2)
    yield p2.Class.EUCLIDEAN, p2.isometry(th, t, 1)
    yield p2.Class.ISOMETRY, p2.isometry(th, t, -1)
    yield p2.Class.SIMILARITY, p2.similarity(rng.uniform(1.5, 3), th, t, -1)
    yield p2.Class.AFFINE, p2.affine_compose(th, 0.3, 2.0, -0.7, t)
    h = np.eye(3) + 0.3 * rng.uniform(-1, 1, (3, 3))
    h[2, 0] = 0.2
    yield p2.Class.PROJECTIVE, h


def test_classify_members_and_scale(rng):
    for _ in range(50):
        for cls, h in members(rng):
            for k in (1.0, -1.0, -3e-7, 2e9):
                c = p2.classify(k * h, tol=1e-9)
                assert isinstance(c, p2.Classification)
                assert c.cls == cls
                assert c.dof == p2.class_dof(cls)
                assert c.invariants == p2.invariants_preserved(cls)
                if cls == p2.Class.PROJECTIVE:
                    assert c.orientation == p2.Orientation.UNDEFINED
                else:
                    want = np.sign(np.linalg.det(h[:2, :2]))
                    assert c.orientation == want


def test_table_2_1():
    assert [p2.class_dof(c) for c in p2.Class] == [3, 3, 4, 6, 8]
    assert p2.class_name(p2.Class.SIMILARITY) == "similarity"
    inv = p2.invariants_preserved
    assert p2.Invariant.ANGLE in inv(p2.Class.SIMILARITY)
    assert p2.Invariant.ANGLE not in inv(p2.Class.AFFINE)
    assert p2.Invariant.AREA_RATIO in inv(p2.Class.AFFINE)
    assert p2.Invariant.AREA_RATIO not in inv(p2.Class.PROJECTIVE)
    assert p2.Invariant.CROSS_RATIO in inv(p2.Class.PROJECTIVE)
    assert inv(p2.Class.EUCLIDEAN) == inv(p2.Class.ISOMETRY)
    with pytest.raises(p2.InvalidArgument):
        p2.class_dof(0)
    with pytest.raises(p2.InvalidArgument):
        p2.class_name(9)
    with pytest.raises(p2.InvalidArgument):
        p2.invariants_preserved(6)


def test_round_trips(rng):
    for _ in range(50):
        th, s, t = rng.uniform(-np.pi, np.pi), rng.uniform(0.1, 10), rng.uniform(-5, 5, 2)
        th2, t2, e2 = p2.isometry_params(-2.0 * p2.isometry(th, t, -1))
        assert e2 == -1 and math.isclose(th2, th, abs_tol=1e-14)
        np.testing.assert_allclose(t2, t, atol=1e-14)
        s2, th2, t2, e2 = p2.similarity_params(p2.similarity(s, th, t, 1))
        assert e2 == 1 and math.isclose(s2, s, rel_tol=1e-14)
        a = rng.uniform(-2, 2, (2, 2)) + 3 * np.eye(2)
        a2, t2 = p2.affine_params(-5 * p2.affine(a, t))
        np.testing.assert_allclose(a2, a, atol=1e-14)
        h = rng.uniform(-1, 1, (3, 3)) + 2 * np.eye(3)
        assert np.array_equal(p2.projective(*p2.projective_blocks(h)), h)
        v = rng.uniform(-1, 1, 2)
        v2, w = p2.elation_params(-3 * p2.elation(v, 2.0))
        np.testing.assert_allclose(v2, v, atol=1e-15)
        assert math.isclose(w, 2.0, rel_tol=1e-15)


def test_affine_decompose_convention(rng):
    for _ in range(200):
        a = rng.uniform(-2, 2, (2, 2))
        if abs(np.linalg.det(a)) < 0.05:
            continue
        h = -7 * p2.affine(a, [1, 2])
        p = p2.affine_decompose(h)
        assert isinstance(p, p2.AffineParts)
        sv = np.linalg.svd(a, compute_uv=False)
        assert -np.pi < p.theta <= np.pi and 0 <= p.phi < np.pi
        assert p.lambda1 >= abs(p.lambda2) > 0
        np.testing.assert_allclose([p.lambda1, abs(p.lambda2)], sv, rtol=1e-13)
        assert np.sign(p.lambda2) == np.sign(np.linalg.det(a))
        back = p2.affine_compose(p.theta, p.phi, p.lambda1, p.lambda2, p.t)
        np.testing.assert_allclose(back, h / h[2, 2], atol=1e-13)


def test_example_2_15():
    d = p2.decompose(EX_2_15)
    assert isinstance(d, p2.Decomposition) and d.order == "SAP"
    c = 2 * math.cos(math.pi / 4)
    np.testing.assert_allclose(d.hs, [[c, -c, 1], [c, c, 2], [0, 0, 1]], atol=5e-4)
    np.testing.assert_allclose(d.ha, [[0.5, 1, 0], [0, 2, 0], [0, 0, 1]], atol=5e-4)
    assert np.array_equal(d.hp, [[1, 0, 0], [0, 1, 0], [1, 2, 1]])
    assert round(d.s, 3) == 2.0 and round(math.degrees(d.theta), 3) == 45.0
    np.testing.assert_allclose(d.hs @ d.ha @ d.hp, EX_2_15, rtol=0, atol=1e-14)


def test_decompose_both_orders(rng):
    for _ in range(200):
        h = (np.eye(3) + 0.3 * rng.uniform(-1, 1, (3, 3))) * rng.choice([-1e3, 1, -2e-4])
        h[0] *= rng.choice([-1, 1])
        sap = p2.decompose(h, "SAP")
        np.testing.assert_allclose(sap.hs @ sap.ha @ sap.hp, h, atol=1e-12 * np.abs(h).max())
        assert sap.s > 0 and math.isclose(np.linalg.det(sap.K), 1.0, rel_tol=1e-13)
        assert sap.K[0, 0] > 0 and sap.K[1, 0] == 0
        assert sap.eps == np.sign(np.linalg.det(h) / h[2, 2])
        pas = p2.decompose(h, order="PAS")
        np.testing.assert_allclose(pas.scale * pas.hp @ pas.ha @ pas.hs, h,
                                   atol=1e-12 * np.abs(h).max())
        assert pas.hp[2, 2] == 1 and pas.s > 0
    with pytest.raises(p2.InvalidArgument):
        p2.decompose(np.eye(3), order="ASP")


def test_invariants():
    x = np.array([[0, 0, 1], [1, 0, 1], [2, 0, 1], [3, 0, 1]], float)
    assert math.isclose(p2.cross_ratio(x), 0.25)
    x[3] = [5, 0, 0]
    assert math.isclose(p2.cross_ratio(x), 0.5)  # x4 ideal: the plain ratio
    h = np.array([[1, 0.2, 3], [0.1, 2, 1], [0.3, 0.1, 1]])
    y = x @ h.T
    assert math.isclose(p2.cross_ratio(y), 0.5, rel_tol=1e-13)
    p = np.array([0, 1, 1.0])
    lines = np.cross(p, np.array([[0, 0, 1], [1, 0, 1], [2, 0, 1], [3, 0, 1]], float))
    assert math.isclose(p2.cross_ratio_lines(lines), 0.25)
    assert math.isclose(p2.length_ratio([[0, 0, 1], [3, 4, 1], [1, 1, 1], [2, 1, 1]]), 5.0)
    t = [[0, 0, 1], [1, 0, 1], [0, 1, 1], [0, 0, 1], [0, 2, 1], [2, 0, 1]]
    assert math.isclose(p2.area_ratio(t), -0.25)
    assert math.isclose(p2.angle([0, 1, 0], [1, -1, 5]), math.pi / 4)
    with pytest.raises(p2.Degenerate):
        p2.cross_ratio([[0, 0, 1], [1, 0, 1], [2, 1, 1], [3, 0, 1]])
    with pytest.raises(p2.IdealPoint):
        p2.length_ratio([[0, 0, 1], [1, 0, 0], [1, 1, 1], [2, 1, 1]])
    with pytest.raises(p2.IdealPoint):
        p2.angle([0, 0, 1], [1, 0, 0])
    with pytest.raises(p2.NonFinite):
        p2.area_ratio(np.full((6, 3), np.nan))
    with pytest.raises(p2.InvalidArgument):
        p2.cross_ratio(np.zeros((3, 3)))


def test_p1(rng):
    h = np.array([[2.0, 1], [1, 1]])
    x = np.array([[0, 1], [1, 1], [1, 0]], float)
    g = p2.p1_from_3pt(x, p2.p1_map(h, x))
    np.testing.assert_allclose(g, h / np.linalg.norm(h), atol=1e-15)
    x4 = np.array([[0, 1], [1, 1], [2.5, 1], [1, 0]])
    assert math.isclose(p2.p1_cross_ratio(x4), p2.p1_cross_ratio(p2.p1_map(h, x4)), rel_tol=1e-13)
    kind, f = p2.p1_fixed_points(np.diag([2.0, 1]))
    assert kind == p2.P1Fixed.REAL and np.array_equal(f, [[1, 0], [0, 1]])
    kind, f = p2.p1_fixed_points([[1.0, 1], [0, 1]])
    assert kind == p2.P1Fixed.DOUBLE
    kind, f = p2.p1_fixed_points([[0.0, -1], [1, 0]])
    assert kind == p2.P1Fixed.COMPLEX and f.dtype == complex
    z = f[0]
    hz = np.array([[0, -1], [1, 0]]) @ z
    assert abs(hz[0] * z[1] - hz[1] * z[0]) < 1e-15
    assert p2.p1_fixed_points(-2 * np.eye(2))[0] == p2.P1Fixed.ALL
    with pytest.raises(p2.Degenerate):
        p2.p1_from_3pt([[0, 1], [0, 2], [1, 0]], x)
    with pytest.raises(p2.Degenerate):
        p2.p1_map([[1, 2], [2, 4]], x)
    with pytest.raises(p2.NonFinite):
        p2.p1_fixed_points([[np.inf, 0], [0, 1]])
    with pytest.raises(p2.InvalidArgument):
        p2.p1_from_3pt(x, x, tol=-1)


def test_errors():
    sing = np.array([[1.0, 2, 3], [2, 4, 6], [1, 0, 1]])
    for f in (p2.classify, p2.decompose, p2.affine_decompose, p2.isometry_params,
              p2.similarity_params, p2.affine_params, p2.elation_params):
        with pytest.raises(p2.Degenerate):
            f(sing)
        bad = np.eye(3)
        bad[2, 1] = np.nan
        with pytest.raises(p2.NonFinite):
            f(bad)
        with pytest.raises(p2.InvalidArgument):
            f(np.eye(3), tol=-1.0)
    with pytest.raises(p2.NonFinite):
        p2.projective_blocks(np.full((3, 3), np.inf))
    # h33 = 0: no 2.16, but 2.17
    h0 = np.array([[1.0, 0, 0], [0, 1, 1], [0, 1, 0]])
    with pytest.raises(p2.Degenerate):
        p2.decompose(h0, "SAP")
    p2.decompose(h0, "PAS")
    with pytest.raises(p2.Degenerate):
        p2.decompose(np.array([[1.0, 1, 0], [1, 1, 1], [0, 1, 1]]), "PAS")
    # not a member of the class
    with pytest.raises(p2.InvalidArgument):
        p2.isometry_params(p2.similarity(2.0, 0.1))
    with pytest.raises(p2.InvalidArgument):
        p2.similarity_params(p2.affine([[1, 1], [0, 1]]))
    with pytest.raises(p2.InvalidArgument):
        p2.affine_decompose(EX_2_15)
    with pytest.raises(p2.InvalidArgument):
        p2.isometry(0.0, [0, 0], eps=0)
    with pytest.raises(p2.InvalidArgument):
        p2.similarity(-1.0, 0.0)
    with pytest.raises(p2.Degenerate):
        p2.similarity(0.0, 0.0)
    with pytest.raises(p2.Degenerate):
        p2.affine([[1, 2], [2, 4]])
    with pytest.raises(p2.Degenerate):
        p2.projective([[1, 2], [2, 4]], [0, 0], [0, 0], 1.0)
    with pytest.raises(p2.Degenerate):
        p2.elation([1, 2], 0.0)
    with pytest.raises(p2.Degenerate):
        p2.affine_compose(0, 0, 1.0, 0.0)
    with pytest.raises(p2.NonFinite):
        p2.isometry(np.nan)
    with pytest.raises(p2.NonFinite):
        p2.affine_compose(0, np.inf, 1.0, 1.0)
