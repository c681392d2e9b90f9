"""The direct calls (p2geom._direct, _direct.c): with exact float64
C-contiguous ndarrays of the core shapes each scalar wrapper makes one
CPython call into C; every other argument takes the general path.  Both
paths must give the same bits, and the errors of the general path."""
import numpy as np
import pytest

import p2geom as p2
from p2geom import _fast

RNG = np.random.default_rng(14)
H = np.array([[1.05, 0.04, 12.0], [-0.03, 0.97, -8.0], [1.5e-4, -1e-4, 1.0]])
V = [RNG.normal(size=3) for _ in range(3)]

def homography_4pt(src, dst):
    return p2.homography(src, dst, method="4pt")[0]


Q = np.array([[0.0, 0], [640, 0], [640, 480], [0, 480]])

# (function, its arguments): every function of the direct table
CALLS = [
    (p2.join, (V[0], V[1])), (p2.meet, (V[0], V[1])),
    (p2.line_parallel_through, (V[0], V[1])), (p2.line_perpendicular_through, (V[0], V[1])),
    (p2.map_line, (H, V[0])), (p2.mat3_mul_vec, (H, V[0])), (p2.map_conic, (H, H @ H.T)),
    (p2.mat3_mul, (H, H.T)), (p2.map_dual_conic, (H, H @ H.T)), (p2.mat3_inverse, (H,)),
    (p2.mat3_normalize_h33, (H,)), (p2.mat3_transpose, (H,)), (p2.mat3_adjugate, (H,)),
    (p2.mat3_normalize, (H,)), (p2.point_normalize, (V[0],)), (p2.line_normalize, (V[0],)),
    (p2.line_direction, (V[0],)), (p2.mat3_det, (H,)), (p2.incident, (V[0], V[1])),
    (p2.point_line_distance, (V[0], V[1])), (p2.line_angle, (V[0], V[1])),
    (p2.point_is_ideal, (V[0],)), (p2.collinear, (V[0], V[1], V[2])),
    (p2.concurrent, (V[0], V[1], V[2])), (p2.mat3_proportional, (H, -2.0 * H)),
    (p2.line_at_infinity, ()), (p2.mat3_identity, ()),
    (homography_4pt, (Q, Q + RNG.uniform(-40, 40, (4, 2)))),
    (p2.map_point, (H, V[0])), (p2.map_point, (H, V[0][:2].copy())),
    (p2.map_points, (H, RNG.uniform(0, 640, (4, 2)))),
    (p2.map_points, (H, RNG.uniform(0, 640, (5000, 2)))),  # long: through cffi
]


def test_the_direct_module_is_in_use():
    # the mirror of numpy's array struct agreed with numpy at import
    assert _fast._DIRECT is not None
    assert _fast.direct("p2_join")(V[0], V[1], 1e-12) is not None


def general_forms(a):
    """The same values as arguments of the general path: a list, a
    Fortran-order or strided view, a big-endian copy, a subclass."""
    yield a.tolist()
    yield np.asfortranarray(a) if a.ndim == 2 else np.repeat(a, 2)[::2]
    yield a.astype(">f8")
    yield a.view(type("Sub", (np.ndarray,), {}))


@pytest.mark.parametrize("i", range(len(CALLS)))
def test_direct_and_general_paths_agree(i):
    f, args = CALLS[i]
    r = f(*args)
    for k in range(len(args)):
        for g in general_forms(args[k]):
            s = f(*args[:k], g, *args[k + 1:])
            assert type(s) is type(r)
            assert np.array_equal(np.asarray(s), np.asarray(r), equal_nan=True)
    if isinstance(r, np.ndarray):
        assert r.dtype == np.float64 and r.flags.c_contiguous and r.flags.writeable
        assert all(not np.shares_memory(r, a) for a in args)


def test_a_failing_direct_call_raises_the_general_error():
    x = np.array([1.0, 2.0, 1.0])
    with pytest.raises(p2.Degenerate, match=r"^join: x and y coincide"):
        p2.join(x, 3.0 * x)
    with pytest.raises(p2.NonFinite, match=r"^map_points: NaN or infinity in xy"):
        p2.map_points(H, np.array([[1.0, np.nan]]))
    with pytest.raises(p2.InvalidArgument, match=r"^mat3_inverse: tol must be finite"):
        p2.mat3_inverse(H, -1.0)
    with pytest.raises(TypeError, match=r"^join: tol must be a real number"):
        p2.join(x, V[1], True)
    with pytest.raises(p2.Degenerate):
        p2.mat3_inverse(np.zeros((3, 3)))


def test_keywords_and_defaults_reach_the_same_call():
    assert np.array_equal(p2.join(x=V[0], y=V[1], tol=1e-12), p2.join(V[0], V[1]))
    assert np.array_equal(p2.map_points(H, xy=CALLS[-2][1][1], tol=0.0),
                          p2.map_points(H, CALLS[-2][1][1]))
