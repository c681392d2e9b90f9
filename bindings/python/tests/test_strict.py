"""A strict binding (issue 12's Python cases): what is not real numbers is
refused with a TypeError naming the argument, an out= that overlaps an
input other than being it is refused, enum and size arguments are never
truncated, and every error names the function, the argument and the rule."""
import numpy as np
import pytest

import p2geom as p2

H = np.array([[2.0, 0.1, 1.0], [0.2, 3.0, -1.0], [0.01, 0.02, 1.0]])
SRC = np.random.default_rng(3).uniform(-1, 1, (10, 2))
DST = p2.map_points(H, SRC)
SQ = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])

BAD_DATA = {
    "complex": lambda a: np.asarray(a) + 0j,
    "bool": lambda a: np.ones(np.shape(a), dtype=bool),
    "object": lambda a: np.asarray(a).astype(object),
    "string": lambda a: np.asarray(a).astype(str),
    "bytes": lambda a: np.asarray(a).astype("S8"),
}

# (function name, argument name, call with that argument replaced)
CALLS = [
    ("join", "x", lambda v: p2.join(v, [0.0, 1.0, 1.0]) if np.ndim(v) else None, [1.0, 2.0, 1.0]),
    ("join", "y", lambda v: p2.join([0.0, 1.0, 1.0], v), [1.0, 2.0, 1.0]),
    ("meet", "m", lambda v: p2.meet([0.0, 1.0, 1.0], v), [1.0, 2.0, 1.0]),
    ("map_point", "x", lambda v: p2.map_point(H, v), [1.0, 2.0, 1.0]),
    ("map_point", "H", lambda v: p2.map_point(v, [1.0, 2.0, 1.0]), H),
    ("map_points", "xy", lambda v: p2.map_points(H, v), SRC),
    ("map_points", "H", lambda v: p2.map_points(v, SRC), H),
    ("map_line", "l", lambda v: p2.map_line(H, v), [1.0, 2.0, 1.0]),
    ("map_conic", "C", lambda v: p2.map_conic(H, v), np.eye(3)),
    ("mat3_mul", "b", lambda v: p2.mat3_mul(H, v), H),
    ("mat3_inverse", "a", lambda v: p2.mat3_inverse(v), H),
    ("classify", "H", lambda v: p2.classify(v), H),
    ("decompose", "H", lambda v: p2.decompose(v), H),
    ("homography", "src", lambda v: p2.homography(v, DST), SRC),
    ("homography", "dst", lambda v: p2.homography(SQ, v, method="4pt"), SQ * 2),
    ("homography", "weights", lambda v: p2.homography(SRC, DST, weights=v), np.ones(10)),
    ("", "src", lambda v: p2.homography_estimate(v, DST), SRC),
    ("", "dst", lambda v: p2.residuals(H, SRC, v), DST),
    ("", "weights", lambda v: p2.affine_fit(SRC, DST, weights=v), np.ones(10)),
    ("", "x", lambda v: p2.point_normalize(v), [1.0, 2.0, 1.0]),
    ("", "C", lambda v: p2.conic_eval(v, [1.0, 0.0, 1.0]), np.eye(3)),
]


@pytest.mark.parametrize("kind", sorted(BAD_DATA))
@pytest.mark.parametrize("fn,arg,call,good", CALLS, ids=[f"{c[0] or 'other'}-{c[1]}-{i}"
                                                         for i, c in enumerate(CALLS)])
def test_not_real_numbers_are_refused(fn, arg, call, good, kind):
    call(good)  # the good value passes
    with pytest.raises(TypeError, match=rf"\b{arg}\b") as e:
        call(BAD_DATA[kind](good))
    if fn:
        assert str(e.value).startswith(f"{fn}: ")


def test_complex_weights_are_not_zeros():
    with pytest.raises(TypeError, match="weights must be real numbers"):
        p2.homography(SRC, DST, weights=np.ones(10) + 1j)


def test_ragged_and_object_lists():
    with pytest.raises(TypeError, match="join: x"):
        p2.join([1.0, [2.0], 3.0], [1.0, 2.0, 3.0])
    with pytest.raises(TypeError, match="join: y"):
        p2.join([1.0, 2.0, 3.0], [1.0, None, 3.0])


def test_out_may_be_the_input_but_not_overlap_it(rng):
    xy = rng.uniform(-1, 1, (100, 2))
    want = p2.map_points(H, xy)
    buf = xy.copy()
    assert p2.map_points(H, buf, out=buf) is buf
    np.testing.assert_array_equal(buf, want)
    big = np.zeros((101, 2))
    big[:100] = xy
    with pytest.raises(p2.InvalidArgument, match="map_points: out overlaps xy"):
        p2.map_points(H, big[:100], out=big[1:])  # shifted by one point
    assert np.array_equal(big[:100], xy)  # nothing written
    flat = np.zeros(202)
    flat[:200] = xy.ravel()
    with pytest.raises(p2.InvalidArgument, match="out overlaps xy"):
        p2.map_points(H, flat[:200].reshape(100, 2), out=flat[1:201].reshape(100, 2))
    hbuf = np.zeros(9 + 200)
    hbuf[:9] = H.ravel()
    with pytest.raises(p2.InvalidArgument, match="out overlaps H"):
        p2.map_points(hbuf[:9].reshape(3, 3), xy, out=hbuf[9:].reshape(100, 2)) \
            if False else p2.map_points(hbuf[:9].reshape(3, 3), xy,
                                        out=hbuf[1:201].reshape(100, 2))
    xyw = rng.uniform(-1, 1, (10, 3))
    big3 = np.zeros((11, 3))
    big3[:10] = xyw
    with pytest.raises(p2.InvalidArgument, match="map_points_h: out overlaps xyw"):
        p2.map_points_h(H, big3[:10], out=big3[1:])
    # an unrelated out is fine, and a stacked out too
    out = np.empty((3, 100, 2))
    assert p2.map_points(np.stack([H] * 3), xy, out=out) is out


@pytest.mark.parametrize("value,exc", [(2.7, p2.InvalidArgument), (1.9, p2.InvalidArgument),
                                       ("1", p2.InvalidArgument), (True, TypeError),
                                       (2 ** 70, p2.InvalidArgument), (-1, p2.InvalidArgument),
                                       (None, TypeError)])
def test_enum_arguments_are_not_truncated(value, exc):
    with pytest.raises(exc, match="noise"):
        p2.homography_estimate(SRC, DST, noise=value)
    with pytest.raises(exc, match="noise"):
        p2.homography_refine(H, SRC, DST, noise=value)
    with pytest.raises(exc, match="residuals: metric"):
        p2.residuals(H, SRC, DST, metric=value)
    with pytest.raises(exc, match="homography_refine_work_size: noise"):
        p2.homography_refine_work_size(4, noise=value)
    if value == -1:  # a valid eps, and a class code C answers for
        return
    if isinstance(value, str):  # a string is a name; an int argument refuses it
        exc = TypeError
    with pytest.raises(exc, match="isometry: eps"):
        p2.isometry(0.3, (0.0, 0.0), eps=value)
    with pytest.raises(exc, match="class_dof: cls"):
        p2.class_dof(value)


def test_integral_values_are_accepted():
    assert p2.residuals(H, SRC, DST, metric=1.0)[0] == p2.residuals(H, SRC, DST, "transfer")[0]
    assert p2.residuals(H, SRC, DST, metric=np.int64(1))[0] == \
        p2.residuals(H, SRC, DST, "transfer")[0]
    assert p2.homography_refine_work_size(np.uint8(10), "gold") == \
        p2.homography_refine_work_size(10, "gold")


@pytest.mark.parametrize("n,exc", [("4", TypeError), (4.5, p2.InvalidArgument),
                                   (2 ** 64, p2.InvalidArgument), (-1, p2.InvalidArgument),
                                   (True, TypeError)])
def test_size_arguments_are_not_truncated(n, exc):
    with pytest.raises(exc, match="homography_refine_work_size: n"):
        p2.homography_refine_work_size(n)
    with pytest.raises(exc if exc is TypeError else p2.InvalidArgument, match="max_iter"):
        p2.homography_estimate(SRC, DST, max_iter=n)


def test_tolerances(rng):
    for bad in (-1.0, np.nan, np.inf):
        with pytest.raises(p2.InvalidArgument, match=r"join: tol must be finite and >= 0"):
            p2.join([1.0, 0, 1], [0, 1.0, 1], tol=bad)
        with pytest.raises(p2.InvalidArgument, match=r"homography: tol"):
            p2.homography(SQ, SQ * 2, method="4pt", tol=bad)
        with pytest.raises(p2.InvalidArgument, match=r"homography_estimate: ftol"):
            p2.homography_estimate(SRC, DST, ftol=bad)
    with pytest.raises(TypeError, match="join: tol must be a real number"):
        p2.join([1.0, 0, 1], [0, 1.0, 1], tol="1e-9")


def test_errors_name_function_argument_and_rule():
    with pytest.raises(p2.InvalidArgument,
                       match=r"^homography: 3 correspondences, at least 4 needed$"):
        p2.homography(SRC[:3], DST[:3])
    with pytest.raises(p2.InvalidArgument, match=r"^homography: method '4pt' needs 4 "
                                                 r"correspondences, not 5 in src$"):
        p2.homography(SRC[:5], DST[:5], method="4pt")
    with pytest.raises(p2.InvalidArgument, match=r"^homography: method must be one of"):
        p2.homography(SRC, DST, method="ransac?")
    with pytest.raises(p2.InvalidArgument, match=r"^homography: src and dst differ in shape"):
        p2.homography(SRC, DST[:9])
    with pytest.raises(p2.InvalidArgument, match=r"^homography: a weight is negative"):
        p2.homography(SRC, DST, weights=-np.ones(10))
    with pytest.raises(p2.NonFinite, match=r"^homography: NaN or infinity in dst$"):
        p2.homography(SRC, np.where(DST > 0.5, np.inf, DST))
    with pytest.raises(p2.Degenerate, match=r"^homography: the correspondences do not "):
        p2.homography(np.c_[np.arange(10.0), np.arange(10.0)], DST)
    with pytest.raises(p2.InvalidArgument, match=r"^homography_estimate: 3 correspondences"):
        p2.homography_estimate(SRC[:3], DST[:3])
    with pytest.raises(p2.InvalidArgument, match=r"^map_points: xy must have shape \(\.\.\., 2\)"):
        p2.map_points(H, np.ones((4, 3)))
    with pytest.raises(p2.InvalidArgument, match=r"^join: the stacks of x \(2,\), y \(3,\)"):
        p2.join(np.ones((2, 3)), np.ones((3, 3)))
    with pytest.raises(p2.Degenerate, match=r"^map_points: H is zero"):
        p2.map_points(np.zeros((3, 3)), SRC)
    e = pytest.raises(p2.Degenerate, p2.join, [1.0, 0, 1], [2.0, 0, 2])
    assert e.value.function == "join" and e.value.code == p2.Degenerate.code
