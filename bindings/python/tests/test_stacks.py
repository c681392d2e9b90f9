"""Stacks broadcast as numpy.linalg does, in one call into C: every stacked
function against numpy's own arithmetic and against its own single calls
(bit for bit: the stack runs the same C function on each element)."""
import numpy as np
import pytest
from conftest import c_rule

import p2geom as p2

EPS = np.finfo(float).eps


def rand_h(rng, *lead):
    h = rng.normal(size=lead + (3, 3))
    h[..., [0, 1, 2], [0, 1, 2]] += 3.0  # well conditioned: the tests compare to 1e-12
    return h


def proportional(a, b, tol):
    """a ∝ b along the last axis (vectors) or the last two (matrices)."""
    a = a.reshape(a.shape[:-2] + (-1,)) if a.ndim >= 2 and a.shape[-2:] == (3, 3) else a
    b = b.reshape(a.shape)
    na = a / np.linalg.norm(a, axis=-1, keepdims=True)
    nb = b / np.linalg.norm(b, axis=-1, keepdims=True)
    s = np.sign(np.sum(na * nb, axis=-1, keepdims=True))
    return np.max(np.abs(na - s * nb)) < tol


@pytest.mark.parametrize("shapes", [((5, 3), (5, 3)), ((5, 3), (3,)), ((3,), (4, 3)),
                                    ((2, 1, 3), (4, 3)), ((0, 3), (3,))])
@pytest.mark.parametrize("name", ["join", "meet"])
def test_join_meet_stacks(rng, name, shapes):
    f = getattr(p2, name)
    a, b = rng.normal(size=shapes[0]), rng.normal(size=shapes[1])
    r = f(a, b)
    batch = np.broadcast_shapes(shapes[0][:-1], shapes[1][:-1])
    assert r.shape == batch + (3,) and r.dtype == np.float64
    A, B = np.broadcast_to(a, batch + (3,)), np.broadcast_to(b, batch + (3,))
    if r.size:
        # x × y is computed to a few roundings of the products
        assert proportional(r, np.cross(A, B), 1e-13)
        flat = [f(x, y) for x, y in zip(A.reshape(-1, 3), B.reshape(-1, 3))]
        assert np.array_equal(r.reshape(-1, 3), np.array(flat))


def test_stack_error_names_the_index(rng):
    x = rng.normal(size=(3, 4, 3))
    y = rng.normal(size=(3, 4, 3))
    y[1, 2] = 5.0 * x[1, 2]  # the same point
    with pytest.raises(p2.Degenerate, match=c_rule("join", "p2_join", p2.Degenerate) + r" \(at index \[1, 2\]\)$"):
        p2.join(x, y)
    x[2, 3, 1] = np.nan
    with pytest.raises(p2.NonFinite, match=r"join: NaN or infinity in x"):
        p2.join(x, np.ones(3))


@pytest.mark.parametrize("hs,xs", [((3, 3), (7, 3)), ((5, 3, 3), (5, 3)), ((5, 3, 3), (3,)),
                                   ((2, 1, 3, 3), (6, 3))])
def test_map_point_line_stacks(rng, hs, xs):
    h = rand_h(rng, *hs[:-2])
    x = rng.normal(size=xs)
    y = p2.map_point(h, x)
    want = np.einsum("...ij,...j->...i", h, x)
    assert y.shape == want.shape
    # H x: three products and two sums a coordinate
    np.testing.assert_allclose(y, want, rtol=0, atol=4 * EPS * np.abs(h).max() * np.abs(x).max() * 3)
    l = p2.map_line(h, x)
    want = np.einsum("...ji,...j->...i", np.linalg.inv(h), x)  # H^-T l
    assert l.shape == want.shape and proportional(l, want, 1e-12)


@pytest.mark.parametrize("hs,xs", [((3, 3), (7, 2)), ((5, 3, 3), (5, 2)), ((4, 3, 3), (2,))])
def test_map_point_inhomogeneous(rng, hs, xs):
    h = rand_h(rng, *hs[:-2])
    x = rng.normal(size=xs)
    y = p2.map_point(h, x)
    X = np.concatenate([x, np.ones(x.shape[:-1] + (1,))], axis=-1)
    Y = np.einsum("...ij,...j->...i", h, X)
    np.testing.assert_allclose(y, Y[..., :2] / Y[..., 2:], rtol=1e-13, atol=1e-13)
    y2, ideal = p2.map_point(h, x, return_ideal=True)
    assert np.array_equal(y2, y) and ideal.shape == y.shape[:-1] and not ideal.any()


@pytest.mark.parametrize("hs,ps", [((3, 3), (6, 2)), ((4, 3, 3), (4, 6, 2)), ((3, 3), (4, 6, 2)),
                                   ((4, 3, 3), (6, 2)), ((2, 1, 3, 3), (3, 6, 2)),
                                   ((4, 3, 3), (4, 0, 2)), ((0, 3, 3), (6, 2))])
def test_map_points_stacks(rng, hs, ps):
    h = rand_h(rng, *hs[:-2])
    xy = rng.normal(size=ps)
    y = p2.map_points(h, xy)
    batch = np.broadcast_shapes(hs[:-2], ps[:-2])
    assert y.shape == batch + ps[-2:]
    X = np.concatenate([xy, np.ones(xy.shape[:-1] + (1,))], axis=-1)
    Y = np.einsum("...ij,...nj->...ni", h, X)
    np.testing.assert_allclose(y, Y[..., :2] / Y[..., 2:], rtol=1e-13, atol=1e-13)
    y2, ideal = p2.map_points(h, xy, return_ideal=True)
    assert np.array_equal(y2, y, equal_nan=True) and ideal.shape == y.shape[:-1]
    # each set as a single call, bit for bit
    H, P = np.broadcast_to(h, batch + (3, 3)), np.broadcast_to(xy, batch + ps[-2:])
    for idx in np.ndindex(*batch):
        assert np.array_equal(p2.map_points(H[idx], P[idx]), y[idx])


def test_map_points_stack_flags_ideal():
    swap = np.array([[0.0, 0, 1], [0, 1, 0], [1, 0, 0]])  # x = 0 goes to infinity
    h = np.stack([np.eye(3), swap])
    xy = np.array([[[0.0, 1.0], [2.0, 3.0]], [[0.0, 1.0], [2.0, 3.0]]])
    y, ideal = p2.map_points(h, xy, tol=0.0, return_ideal=True)
    assert ideal.tolist() == [[False, False], [True, False]]
    assert np.isnan(y[1, 0]).all() and np.array_equal(y[1, 1], [0.5, 1.5])


@pytest.mark.parametrize("lead", [(), (5,), (2, 3)])
def test_map_conic_mat3_stacks(rng, lead):
    h = rand_h(rng, *lead)
    c = rng.normal(size=lead + (3, 3))
    c = c + np.swapaxes(c, -1, -2)
    hi = np.linalg.inv(h)
    want = np.swapaxes(hi, -1, -2) @ c @ hi
    got = p2.map_conic(h, c)
    assert got.shape == want.shape and proportional(got, want, 1e-11)
    np.testing.assert_allclose(p2.mat3_mul(h, c), h @ c, rtol=0, atol=1e-13 * np.abs(h @ c).max())
    inv = p2.mat3_inverse(h)
    assert inv.shape == h.shape
    np.testing.assert_allclose(inv @ h, np.broadcast_to(np.eye(3), h.shape), atol=1e-12)
    # broadcast one matrix over a stack
    np.testing.assert_allclose(p2.mat3_mul(h, np.eye(3)), h, rtol=0, atol=0)


def test_mat3_inverse_stack_singular_index(rng):
    h = rand_h(rng, 4)
    h[2] = np.outer([1.0, 2, 3], [3.0, 1, 1])  # rank 1
    with pytest.raises(p2.Degenerate, match=r"mat3_inverse: a is singular.*at index \[2\]"):
        p2.mat3_inverse(h)


def test_classify_decompose_stacks(rng):
    iso = p2.isometry(0.3, [1.0, 2.0])
    sim = p2.similarity(2.0, -0.7, [3.0, 1.0])
    proj = rand_h(rng)
    h = np.stack([iso, sim, proj]).reshape(3, 1, 3, 3)
    c = p2.classify(h)
    assert c.cls.shape == (3, 1)
    for i, one in enumerate((iso, sim, proj)):
        s = p2.classify(one)
        assert (c.cls[i, 0], c.orientation[i, 0], c.dof[i, 0], c.invariants[i, 0]) == \
            (int(s.cls), int(s.orientation), s.dof, int(s.invariants))
    for order in ("SAP", "PAS"):
        hh = rand_h(rng, 4)
        hh[..., 2, 2] = np.abs(hh[..., 2, 2]) + 1.0
        d = p2.decompose(hh, order=order)
        assert d.hs.shape == (4, 3, 3) and d.scale.shape == (4,)
        for i in range(4):
            s = p2.decompose(hh[i], order=order)
            assert np.array_equal(s.hs, d.hs[i]) and s.eps == d.eps[i] and s.v33 == d.v33[i]
        prod = d.hs @ d.ha @ d.hp if order == "SAP" else d.hp @ d.ha @ d.hs
        prod = d.scale[:, None, None] * prod
        assert proportional(prod, hh, 1e-12)


@pytest.mark.parametrize("ss,ds", [((6, 4, 2), (6, 4, 2)), ((4, 2), (6, 4, 2)),
                                   ((2, 1, 4, 2), (3, 4, 2)), ((0, 4, 2), (4, 2))])
def test_homography_4pt_stacks(rng, ss, ds):
    src = rng.uniform(-1, 1, ss)
    h_true = rand_h(rng, *ds[:-2])
    sq = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])
    dst = p2.map_points(h_true, np.broadcast_to(sq, ds)) if ds[:-2] else p2.map_points(h_true, sq)
    h, info = p2.homography(src, dst, method="4pt")
    batch = np.broadcast_shapes(ss[:-2], ds[:-2])
    assert h.shape == batch + (3, 3) and info.method == "4pt"
    if h.size:
        np.testing.assert_allclose(p2.map_points(h, np.broadcast_to(src, batch + (4, 2))),
                                   np.broadcast_to(dst, batch + (4, 2)), rtol=1e-9, atol=1e-9)
    S, D = np.broadcast_to(src, batch + (4, 2)), np.broadcast_to(dst, batch + (4, 2))
    for idx in np.ndindex(*batch):
        one, _ = p2.homography(np.ascontiguousarray(S[idx]), np.ascontiguousarray(D[idx]),
                               method="4pt")
        assert np.array_equal(one, h[idx])


def test_homography_4pt_stack_degenerate(rng):
    src = rng.uniform(-1, 1, (10, 4, 2))
    dst = rng.uniform(-1, 1, (10, 4, 2))
    src[7, 2] = 0.5 * (src[7, 0] + src[7, 1])
    src[9, 3] = src[9, 0]
    with pytest.raises(p2.Degenerate, match=c_rule("homography", "p2_homography_4pt", p2.Degenerate)
                       + r" \(at index \[7\]\); 2 of 10 quadruples$") as e:
        p2.homography(src, dst, method="4pt")
    assert e.value.failed.tolist() == [7, 9]
