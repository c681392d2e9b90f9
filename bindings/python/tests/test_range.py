"""The range policy of p2geom(3) through the binding: a result beyond
DBL_MAX raises p2geom.OutOfRange (P2_ERANGE, also an OverflowError), and a
result a double holds is returned even when its terms overflow."""
import numpy as np
import pytest

import p2geom


def test_out_of_range_is_its_own_exception():
    assert issubclass(p2geom.OutOfRange, p2geom.Error)
    assert issubclass(p2geom.OutOfRange, OverflowError)
    assert p2geom.OutOfRange.code == -7
    assert "range" in p2geom.strerror(-7)


def test_products_beyond_dbl_max_raise():
    big = 1e200 * np.eye(3)
    with pytest.raises(p2geom.OutOfRange):
        p2geom.mat3_mul(big, big)
    with pytest.raises(p2geom.OutOfRange):
        p2geom.mat3_det(big)
    with pytest.raises(p2geom.OutOfRange):
        p2geom.mat3_adjugate(big)
    with pytest.raises(p2geom.OutOfRange):
        p2geom.mat3_mul_vec(big, [1e200, 0, 0])


def test_terms_overflow_result_does_not():
    a = np.array([[1e308, 1e308, 0], [0, 1, 0], [0, 0, 1]])
    b = np.array([[4, 0, 0], [-3.5, 1, 0], [0, 0, 1]])
    out = p2geom.mat3_mul(a, b)
    assert np.isfinite(out).all()
    assert out[0, 0] == pytest.approx(0.5e308, rel=1e-15)


def test_h33_view_beyond_range():
    a = np.diag([1e300, 1.0, 1e-10])
    with pytest.raises(p2geom.OutOfRange):
        p2geom.mat3_normalize_h33(a, 0.0)
