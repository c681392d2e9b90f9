"""A strict binding (issue 12's Python cases): what is not real numbers is
refused with a TypeError naming the argument, an out= that overlaps an
input other than being it is refused, enum and size arguments are never
truncated, and every error names the function, the argument and the rule."""
import numpy as np
import pytest
from conftest import c_rule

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

# (function name, argument name, call with that argument replaced); the
# functions of the table (p2geom._table) are tested from it, in test_table.py
CALLS = [
    ("join", "x", lambda v: p2.join(v, [0.0, 1.0, 1.0]) if np.ndim(v) else None, [1.0, 2.0, 1.0]),
    ("join", "y", lambda v: p2.join([0.0, 1.0, 1.0], v), [1.0, 2.0, 1.0]),
    ("map_point", "x", lambda v: p2.map_point(H, v), [1.0, 2.0, 1.0]),
    ("map_point", "H", lambda v: p2.map_point(v, [1.0, 2.0, 1.0]), H),
    ("map_points", "xy", lambda v: p2.map_points(H, v), SRC),
    ("map_points", "H", lambda v: p2.map_points(v, SRC), H),
    ("decompose", "H", lambda v: p2.decompose(v), H),
    ("homography", "src", lambda v: p2.homography(v, DST), SRC),
    ("homography", "dst", lambda v: p2.homography(SQ, v, method="4pt"), SQ * 2),
    ("homography", "weights", lambda v: p2.homography(SRC, DST, weights=v), np.ones(10)),
    ("", "src", lambda v: p2.homography_estimate(v, DST), SRC),
    ("", "dst", lambda v: p2.residuals(H, SRC, v), DST),
    ("", "weights", lambda v: p2.affine_fit(SRC, DST, weights=v), np.ones(10)),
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
        with pytest.raises(p2.InvalidArgument, match=r"join: tol must be a finite number >= 0"):
            p2.join([1.0, 0, 1], [0, 1.0, 1], tol=bad)
        with pytest.raises(p2.InvalidArgument, match=r"homography: tol"):
            p2.homography(SQ, SQ * 2, method="4pt", tol=bad)
        with pytest.raises(p2.InvalidArgument, match=r"homography_estimate: ftol"):
            p2.homography_estimate(SRC, DST, ftol=bad)
    with pytest.raises(p2.InvalidArgument, match="join: tol = an integer of 2001 bits, beyond the range of a double"):
        p2.join([1.0, 0, 1], [0, 1.0, 1], tol=2 ** 2000)  # not cffi's OverflowError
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
    with pytest.raises(p2.Degenerate, match=c_rule("homography", "p2_homography_dlt", p2.Degenerate)):
        p2.homography(np.c_[np.arange(10.0), np.arange(10.0)], DST)
    with pytest.raises(p2.InvalidArgument, match=r"^homography_estimate: 3 correspondences"):
        p2.homography_estimate(SRC[:3], DST[:3])
    with pytest.raises(p2.InvalidArgument, match=r"^map_points: xy must have shape \(\.\.\., 2\)"):
        p2.map_points(H, np.ones((4, 3)))
    with pytest.raises(p2.InvalidArgument, match=r"^join: the stacks of x \(2,\), y \(3,\)"):
        p2.join(np.ones((2, 3)), np.ones((3, 3)))
    with pytest.raises(p2.Degenerate, match=c_rule("map_points", "p2_map_points", p2.Degenerate)):
        p2.map_points(np.zeros((3, 3)), SRC)
    e = pytest.raises(p2.Degenerate, p2.join, [1.0, 0, 1], [2.0, 0, 2])
    assert e.value.function == "join" and e.value.code == p2.Degenerate.code


def test_integers_beyond_the_c_types_are_invalid_not_overflow():
    assert p2.strerror(2 ** 80) == p2.strerror(-2 ** 31)  # an unknown code's words
    assert p2.strerror(np.int64(-3)) == p2.strerror(-3)
    with pytest.raises(TypeError, match="strerror: code"):
        p2.strerror("3")
    with pytest.raises(p2.InvalidArgument, match="class_dof: cls"):
        p2.class_dof(2 ** 80)
    with pytest.raises(p2.InvalidArgument, match="isometry: theta"):
        p2.isometry(2 ** 2000)
    with pytest.raises(p2.InvalidArgument, match="conic_from_axes: kind"):
        p2.conic_from_axes(float("inf"), [0.0, 0.0, 2.0, 1.0, 0.0])


def test_masked_arrays_are_refused_not_unmasked():
    x = np.ma.masked_array([1.0, 2.0, 1.0], mask=[False, True, False])
    for call in (lambda: p2.join(x, [0.0, 1.0, 1.0]), lambda: p2.map_points(H, np.ma.asarray(SRC)),
                 lambda: p2.conic_fit(np.ma.asarray(SRC))):
        with pytest.raises(TypeError, match="masked array"):
            call()


def test_affine_2x3_wherever_h_maps():
    A = np.array([[2.0, 0.5, 3.0], [-0.4, 1.5, -1.0]])
    Hh = np.vstack([A, [0.0, 0.0, 1.0]])
    x = np.array([1.0, 2.0, 1.0])
    assert np.array_equal(p2.map_point(A, x), p2.map_point(Hh, x))
    assert np.array_equal(p2.map_point(A, x[:2]), p2.map_point(Hh, x[:2]))
    assert np.array_equal(p2.map_points(A, SRC), p2.map_points(Hh, SRC))
    assert np.array_equal(p2.map_points(np.stack([A, A]), SRC), p2.map_points(np.stack([Hh, Hh]), SRC))
    assert np.array_equal(p2.map_points_h(A, np.c_[SRC, np.ones(10)]),
                          p2.map_points_h(Hh, np.c_[SRC, np.ones(10)]))
    assert np.array_equal(p2.map_line(A, x), p2.map_line(Hh, x))
    assert np.array_equal(p2.map_conic(A, np.eye(3)), p2.map_conic(Hh, np.eye(3)))
    assert np.array_equal(p2.map_dual_conic(A, np.eye(3)), p2.map_dual_conic(Hh, np.eye(3)))
    with pytest.raises(p2.InvalidArgument, match="map_points_h: H must have shape"):
        p2.map_points_h(np.eye(4), np.c_[SRC, np.ones(10)])


def test_cv2_point_layout_in_the_point_set_functions(rng):
    t = np.linspace(0.0, 2.0 * np.pi, 12, endpoint=False)
    xy = np.stack([3.0 + 2.0 * np.cos(t), -1.0 + np.sin(t)], axis=1)
    for f in (p2.conic_fit, p2.conic_fit_ellipse, p2.ellipse_fit, p2.circle_fit):
        assert np.array_equal(f(xy[:, None, :]), f(xy))
    d, foot = p2.ellipse_distances([3.0, -1.0, 2.0, 1.0, 0.0], xy[:, None, :])
    assert d.shape == (12,) and foot.shape == (12, 2)
    assert np.array_equal(p2.map_points_h(H, np.c_[xy, np.ones(12)][:, None, :]),
                          p2.map_points_h(H, np.c_[xy, np.ones(12)]))


def test_point_set_errors_name_the_function_and_rule():
    with pytest.raises(p2.InvalidArgument, match=r"^conic_fit_ellipse: "):
        p2.conic_fit_ellipse(SRC[:4])
    with pytest.raises(p2.NonFinite, match=r"^conic_fit: NaN or infinity in xy$"):
        p2.conic_fit(np.where(SRC > 0.9, np.nan, SRC))


def test_status_rule_and_the_natural_form():
    assert p2.status_rule("p2_no_such_function", -3) is None
    assert p2.status_rule("p2_join", 2 ** 80) is None
    with pytest.raises(TypeError, match="status_rule: function"):
        p2.status_rule(3, -3)
    h = 5.0 * H
    n = p2.homography_natural(-h, SRC)
    assert abs(n[2, 2]) == 1.0 and np.allclose(n, H / H[2, 2], rtol=1e-15, atol=0)
    assert np.array_equal(p2.homography_natural(h), p2.homography_natural(h, None))


def test_the_hand_written_calls_name_function_and_rule():
    with pytest.raises(p2.NonFinite, match=r"^p1_map: NaN or infinity in x$"):
        p2.p1_map(np.eye(2), [[1.0, np.nan]])
    with pytest.raises(p2.NonFinite, match=r"^ellipse_distances: NaN or infinity in params$"):
        p2.ellipse_distances([0.0, 0.0, np.nan, 1.0, 0.0], SRC)
    with pytest.raises(p2.InvalidArgument, match=r"^ellipse_distances: \S"):
        p2.ellipse_distances([0.0, 0.0, -2.0, 1.0, 0.0], SRC)
    with pytest.raises(p2.Degenerate, match=r"^affine_compose: .*lambda1 or lambda2 is 0"):
        p2.affine_compose(0.1, 0.2, 0.0, 0.0)
    with pytest.raises(p2.InvalidArgument, match=r"^affine_compose: theta = an integer of \d+ bits, beyond the range of a double"):
        p2.affine_compose(2 ** 2000, 0.2, 2.0, 1.0)
    with pytest.raises(TypeError, match=r"^affine_compose: phi must be a real number"):
        p2.affine_compose(0.1, "0.2", 2.0, 1.0)
