import numpy as np
import pytest

import p2geom as p2


def random_h(rng):
    return np.eye(3) + 0.3 * rng.uniform(-1, 1, (3, 3))


def test_version_and_strerror():
    assert p2.version() == p2.__version__
    assert p2.strerror(-3) == "degenerate configuration"
    assert issubclass(p2.Degenerate, p2.Error)
    assert p2.Degenerate().code == -3


def test_identity_mul_transpose(rng):
    assert np.array_equal(p2.mat3_identity(), np.eye(3))
    for _ in range(100):
        a, b = rng.uniform(-1, 1, (2, 3, 3))
        np.testing.assert_allclose(p2.mat3_mul(a, b), a @ b, rtol=0, atol=1e-15)
        assert np.array_equal(p2.mat3_transpose(a), a.T)


def test_det_adjugate_inverse(rng):
    for _ in range(100):
        h = random_h(rng)
        np.testing.assert_allclose(p2.mat3_det(h), np.linalg.det(h), rtol=1e-13)
        adj = p2.mat3_adjugate(h)
        np.testing.assert_allclose(h @ adj, p2.mat3_det(h) * np.eye(3), atol=1e-14)
        np.testing.assert_allclose(h @ p2.mat3_inverse(h), np.eye(3), atol=1e-13)


def test_inverse_is_scale_invariant(rng):
    h = random_h(rng)
    for k in (1e-150, -2.0, 1e150):
        np.testing.assert_allclose(p2.mat3_inverse(k * h) * k, p2.mat3_inverse(h), rtol=1e-14)


def test_inverse_singular_raises_degenerate():
    s = np.array([[1.0, 2, 3], [2, 4, 6], [1, 0, 1]])
    with pytest.raises(p2.Degenerate):
        p2.mat3_inverse(s)
    near = np.diag([1.0, 1.0, 1e-9])
    with pytest.raises(p2.Degenerate):
        p2.mat3_inverse(1e100 * near, tol=1e-8)
    assert np.isfinite(p2.mat3_inverse(1e100 * near, tol=1e-10)).all()


def test_inverse_beyond_double_range_raises_out_of_range():
    # a subnormal multiple of the identity is not singular: its inverse
    # overflows (P2_ERANGE), whatever tol; at 2^-1023 it is a double
    for tol in (0.0, 1e-12):
        with pytest.raises(p2.OutOfRange):
            p2.mat3_inverse(np.ldexp(1.0, -1030) * np.eye(3), tol=tol)
    np.testing.assert_array_equal(p2.mat3_inverse(np.ldexp(1.0, -1023) * np.eye(3)),
                                  np.ldexp(1.0, 1023) * np.eye(3))


def test_normalize_and_h33_view(rng):
    h = rng.uniform(-1, 1, (3, 3))
    n = p2.mat3_normalize(h)
    assert np.isclose(np.linalg.norm(n), 1.0, rtol=1e-15)
    np.testing.assert_allclose(p2.mat3_normalize(-7.5 * h), n, atol=1e-15)
    v = p2.mat3_normalize_h33(h)
    assert v[2, 2] == 1.0
    np.testing.assert_allclose(v, h / h[2, 2], rtol=1e-15)
    h0 = np.array([[0.0, 1, 0], [1, 0, 0], [0, -1, 0]])
    p2.mat3_normalize(h0)
    with pytest.raises(p2.IdealPoint):
        p2.mat3_normalize_h33(h0)
    with pytest.raises(p2.Degenerate):
        p2.mat3_normalize(np.zeros((3, 3)))


def test_proportional(rng):
    a = rng.uniform(-1, 1, (3, 3))
    assert p2.mat3_proportional(a, -3e7 * a)
    b = a.copy()
    b[1, 2] += 1e-6
    assert not p2.mat3_proportional(a, b, tol=1e-9)
    assert p2.mat3_proportional(a, b, tol=1e-3)
    with pytest.raises(p2.Degenerate):
        p2.mat3_proportional(a, np.zeros((3, 3)))


def test_mul_vec():
    a = np.array([[1.0, 2, 3], [4, 5, 6], [7, 8, 10]])
    assert np.array_equal(p2.mat3_mul_vec(a, [1, -1, 2]), [5, 11, 19])


# NaN and infinity, shapes and tolerances of every function: test_table.py
