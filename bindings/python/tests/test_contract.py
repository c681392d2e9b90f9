"""The contract every wrapper keeps, checked over the whole package: a NaN
or an infinity anywhere in an input array raises p2geom.NonFinite, and a
tolerance that is NaN, infinite or negative raises p2geom.InvalidArgument
(P2_ENONFINITE and P2_EINVAL of the C functions, checked before any work).
"""
import math

import numpy as np
import pytest

import p2geom as p2

H = np.array([[2.0, 0.1, 1.0], [0.2, 3.0, -1.0], [0.01, 0.02, 1.0]])
AFF = np.array([[2.0, 0.5, 3.0], [-0.4, 1.5, -1.0], [0.0, 0.0, 1.0]])
SIM = np.array([[0.0, -2.0, 1.0], [2.0, 0.0, 3.0], [0.0, 0.0, 1.0]])
ELA = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, -0.2, 1.5]])
X = np.array([1.0, 2.0, 1.0])
Y = np.array([-1.0, 0.5, 2.0])
Z = np.array([3.0, -2.0, 1.0])
L = np.array([1.0, -1.0, 0.5])
M = np.array([2.0, 1.0, -3.0])
N = np.array([0.5, 3.0, 1.0])
ELLIPSE = np.diag([1.0, 2.0, -1.0])
CIRCLE = np.diag([1.0, 1.0, -4.0])
ON = np.array([1.0, 0.0, 1.0])          # on ELLIPSE
P2D = np.array([[2.0, 1.0], [0.5, 3.0]])
COLL4 = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [3.0, 0.0, 1.0], [7.0, 0.0, 2.0]])
CONC4 = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0], [1.0, 2.0, 0.0]])
SIX = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.0, 1.0, 1.0],
                [2.0, 0.0, 1.0], [0.0, 3.0, 1.0], [1.0, 1.0, 1.0]])
FIVE = np.array([[1.0, 0.0, 1.0], [-1.0, 0.0, 1.0], [0.0, 0.7071067811865476, 1.0],
                 [0.0, -0.7071067811865476, 1.0], [0.6, 0.565685424949238, 1.0]])
FIVE_LINES = np.array([[1.0, 0.0, -1.0], [1.0, 0.0, 1.0], [0.0, 1.0, -1.0],
                       [0.0, 1.0, 1.0], [1.0, 1.0, -2.0]])
t = np.linspace(0.0, 2.0 * math.pi, 12, endpoint=False)
ELLIPSE_XY = np.stack([3.0 + 2.0 * np.cos(t), -1.0 + np.sin(t)], axis=1)
rng = np.random.default_rng(20261212)
SRC = rng.uniform(-1.0, 1.0, (10, 2))
DST = p2.map_points(H, SRC)
P1X = np.array([[1.0, 1.0], [2.0, 1.0], [3.0, 1.0]])
P1Y = np.array([[1.0, 2.0], [0.0, 1.0], [5.0, 1.0]])
P1X4 = np.array([[0.0, 1.0], [1.0, 1.0], [2.0, 1.0], [3.0, 1.0]])

# (name, callable, array arguments, the position of tol among them or None)
# each callable takes its array arguments positionally, then tol if any
CASES = [
    ("mat3_mul", lambda a, b: p2.mat3_mul(a, b), [H, AFF], False),
    ("mat3_transpose", lambda a: p2.mat3_transpose(a), [H], False),
    ("mat3_det", lambda a: p2.mat3_det(a), [H], False),
    ("mat3_adjugate", lambda a: p2.mat3_adjugate(a), [H], False),
    ("mat3_inverse", lambda a, tol=1e-12: p2.mat3_inverse(a, tol), [H], True),
    ("mat3_normalize", lambda a: p2.mat3_normalize(a), [H], False),
    ("mat3_normalize_h33", lambda a, tol=1e-12: p2.mat3_normalize_h33(a, tol), [H], True),
    ("mat3_proportional", lambda a, b, tol=1e-12: p2.mat3_proportional(a, b, tol), [H, AFF], True),
    ("mat3_mul_vec", lambda a, x: p2.mat3_mul_vec(a, x), [H, X], False),
    ("join", lambda x, y, tol=1e-12: p2.join(x, y, tol), [X, Y], True),
    ("meet", lambda l, m, tol=1e-12: p2.meet(l, m, tol), [L, M], True),
    ("point_normalize", lambda x, tol=1e-12: p2.point_normalize(x, tol), [X], True),
    ("line_normalize", lambda l, tol=1e-12: p2.line_normalize(l, tol), [L], True),
    ("point_is_ideal", lambda x, tol=1e-12: p2.point_is_ideal(x, tol), [X], True),
    ("incident", lambda x, l, tol=1e-12: p2.incident(x, l, tol), [X, L], True),
    ("collinear", lambda x, y, z, tol=1e-12: p2.collinear(x, y, z, tol), [X, Y, Z], True),
    ("concurrent", lambda l, m, n, tol=1e-12: p2.concurrent(l, m, n, tol), [L, M, N], True),
    ("point_line_distance", lambda x, l, tol=1e-12: p2.point_line_distance(x, l, tol), [X, L], True),
    ("line_angle", lambda l, m, tol=1e-12: p2.line_angle(l, m, tol), [L, M], True),
    ("line_direction", lambda l, tol=1e-12: p2.line_direction(l, tol), [L], True),
    ("line_parallel_through", lambda l, x, tol=1e-12: p2.line_parallel_through(l, x, tol), [L, X], True),
    ("line_perpendicular_through",
     lambda l, x, tol=1e-12: p2.line_perpendicular_through(l, x, tol), [L, X], True),
    ("map_point", lambda h, x, tol=1e-12: p2.map_point(h, x, tol), [H, X], True),
    ("map_line", lambda h, l, tol=1e-12: p2.map_line(h, l, tol), [H, L], True),
    ("map_conic", lambda h, c, tol=1e-12: p2.map_conic(h, c, tol), [H, ELLIPSE], True),
    ("map_dual_conic", lambda h, c: p2.map_dual_conic(h, c), [H, ELLIPSE], False),
    ("map_points", lambda h, xy, tol=1e-12: p2.map_points(h, xy, tol), [H, SRC], True),
    ("map_points_h", lambda h, xyw: p2.map_points_h(h, xyw), [H, SIX], False),
    ("classify", lambda h, tol=1e-12: p2.classify(h, tol), [H], True),
    ("isometry", lambda t: p2.isometry(0.3, t), [np.array([1.0, 2.0])], False),
    ("isometry_params", lambda h, tol=1e-12: p2.isometry_params(h, tol),
     [np.array([[0.0, -1.0, 1.0], [1.0, 0.0, 3.0], [0.0, 0.0, 1.0]])], True),
    ("similarity", lambda t: p2.similarity(2.0, 0.3, t), [np.array([1.0, 2.0])], False),
    ("similarity_params", lambda h, tol=1e-12: p2.similarity_params(h, tol), [SIM], True),
    ("affine", lambda a, t: p2.affine(a, t), [P2D, np.array([1.0, 2.0])], False),
    ("affine_params", lambda h, tol=1e-12: p2.affine_params(h, tol), [AFF], True),
    ("affine_compose", lambda t: p2.affine_compose(0.1, 0.2, 2.0, 0.5, t),
     [np.array([1.0, 2.0])], False),
    ("affine_decompose", lambda h, tol=1e-12: p2.affine_decompose(h, tol), [AFF], True),
    ("projective", lambda a, t, v: p2.projective(a, t, v, 1.0),
     [P2D, np.array([1.0, 2.0]), np.array([0.1, 0.2])], False),
    ("projective_blocks", lambda h: p2.projective_blocks(h), [H], False),
    ("elation", lambda v: p2.elation(v, 1.5), [np.array([0.3, -0.2])], False),
    ("elation_params", lambda h, tol=1e-12: p2.elation_params(h, tol), [ELA], True),
    ("decompose SAP", lambda h, tol=1e-12: p2.decompose(h, "SAP", tol), [H], True),
    ("decompose PAS", lambda h, tol=1e-12: p2.decompose(h, "PAS", tol), [H], True),
    ("cross_ratio", lambda x, tol=1e-12: p2.cross_ratio(x, tol), [COLL4], True),
    ("cross_ratio_lines", lambda l, tol=1e-12: p2.cross_ratio_lines(l, tol), [CONC4], True),
    ("length_ratio", lambda x, tol=1e-12: p2.length_ratio(x, tol), [COLL4], True),
    ("area_ratio", lambda x, tol=1e-12: p2.area_ratio(x, tol), [SIX], True),
    ("angle", lambda l, m, tol=1e-12: p2.angle(l, m, tol), [L, M], True),
    ("p1_cross_ratio", lambda x, tol=1e-12: p2.p1_cross_ratio(x, tol), [P1X4], True),
    ("p1_map", lambda h, x: p2.p1_map(h, x), [P2D, P1X], False),
    ("p1_from_3pt", lambda x, y, tol=1e-12: p2.p1_from_3pt(x, y, tol), [P1X, P1Y], True),
    ("p1_fixed_points", lambda h, tol=1e-12: p2.p1_fixed_points(h, tol), [P2D], True),
    ("conic_from_coeffs", lambda k: p2.conic_from_coeffs(k),
     [np.array([1.0, 0.0, 2.0, 0.0, 0.0, -1.0])], False),
    ("conic_to_coeffs", lambda c: p2.conic_to_coeffs(c), [ELLIPSE], False),
    ("conic_symmetrize", lambda c: p2.conic_symmetrize(c), [H], False),
    ("conic_eval", lambda c, x: p2.conic_eval(c, x), [ELLIPSE, X], False),
    ("conic_contains", lambda c, x, tol=1e-12: p2.conic_contains(c, x, tol), [ELLIPSE, X], True),
    ("conic_polar", lambda c, x, tol=1e-12: p2.conic_polar(c, x, tol), [ELLIPSE, X], True),
    ("conic_tangent", lambda c, x, tol=1e-12: p2.conic_tangent(c, x, tol), [ELLIPSE, ON], True),
    ("conic_pole", lambda c, l, tol=1e-12: p2.conic_pole(c, l, tol), [ELLIPSE, L], True),
    ("conic_dual", lambda c: p2.conic_dual(c), [ELLIPSE], False),
    ("dual_conic_from_points", lambda x, y: p2.dual_conic_from_points(x, y), [X, Y], False),
    ("conic_through_points", lambda x, tol=1e-12: p2.conic_through_points(x, tol), [FIVE], True),
    ("dual_conic_through_lines",
     lambda l, tol=1e-12: p2.dual_conic_through_lines(l, tol), [FIVE_LINES], True),
    ("conic_fit", lambda xy, tol=1e-12: p2.conic_fit(xy, tol), [ELLIPSE_XY], True),
    ("conic_fit_ellipse", lambda xy, tol=1e-12: p2.conic_fit_ellipse(xy, tol), [ELLIPSE_XY], True),
    ("conic_from_lines", lambda l, m: p2.conic_from_lines(l, m), [L, M], False),
    ("conic_rank", lambda c, tol=1e-12: p2.conic_rank(c, tol), [ELLIPSE], True),
    ("conic_split", lambda c, tol=1e-12: p2.conic_split(c, tol),
     [p2.conic_from_lines(L, M)], True),
    ("conic_vertex", lambda c, tol=1e-12: p2.conic_vertex(c, tol),
     [p2.conic_from_lines(L, M)], True),
    ("conic_classify", lambda c, tol=1e-12: p2.conic_classify(c, tol), [ELLIPSE], True),
    ("conic_center", lambda c, tol=1e-12: p2.conic_center(c, tol), [ELLIPSE], True),
    ("conic_axes", lambda c, tol=1e-12: p2.conic_axes(c, tol), [ELLIPSE], True),
    ("conic_intersect_line", lambda c, l, tol=1e-12: p2.conic_intersect_line(c, l, tol),
     [ELLIPSE, L], True),
    ("conic_is_tangent_line", lambda c, l, tol=1e-12: p2.conic_is_tangent_line(c, l, tol),
     [ELLIPSE, L], True),
    ("conic_tangents_from_point",
     lambda c, x, tol=1e-12: p2.conic_tangents_from_point(c, x, tol), [ELLIPSE, Z], True),
    ("conic_intersect", lambda a, b, tol=1e-9: p2.conic_intersect(a, b, tol),
     [ELLIPSE, CIRCLE], True),
    ("residuals", lambda h, s, d: p2.residuals(h, s, d), [H, SRC, DST], False),
    ("homography_refine", lambda h, s, d: p2.homography_refine(h, s, d), [H, SRC, DST], False),
    ("homography_estimate", lambda s, d, tol=1e-12: p2.homography_estimate(s, d, tol=tol),
     [SRC, DST], True),
    # images (image.py)
    ("warp", lambda h: p2.warp(np.zeros((6, 7), np.uint8), h), [H], False),
    ("warp fill", lambda f: p2.warp(np.zeros((6, 7, 2), np.uint8), np.eye(3), fill=f),
     [np.array([1.0, 2.0])], False),
    ("warp_bounds", lambda h: p2.warp_bounds(h, 10, 20), [np.eye(3)], False),
    ("warp_fit", lambda h: p2.warp_fit(h, 10, 20, 30, 40), [np.eye(3)], False),
    ("rectify_corners", lambda c, tol=1e-12: p2.rectify_corners(c, tol=tol),
     [np.array([[0.0, 0.0], [10.0, 1.0], [11.0, 9.0], [-1.0, 8.0]])], True),
    ("rectify_affine", lambda l, x, tol=1e-12: p2.rectify_affine(l, x, tol),
     [np.array([1e-3, 2e-3, -1.0]), np.array([5.0, 7.0])], True),
    ("rectify_metric", lambda c, x, tol=1e-9: p2.rectify_metric(c, x, tol),
     [np.diag([1.0, 2.0, 0.0]), np.array([5.0, 7.0])], True),
    ("dual_conic_from_orthogonal_lines",
     lambda p, tol=1e-12: p2.dual_conic_from_orthogonal_lines(p, tol),
     [np.array([[[1.0, 0.2, -3.0], [-0.2, 1.0, 1.0]], [[0.3, 1.0, 2.0], [1.0, -0.3, -5.0]],
                [[1.0, 1.0, -1.0], [1.0, -1.1, 4.0]], [[0.5, -1.0, 7.0], [1.0, 0.45, -2.0]],
                [[1.0, 3.0, 0.5], [3.1, -1.0, 1.5]], [[2.0, 0.1, -8.0], [-0.1, 2.05, 3.0]]])],
     True),
    ("dual_conic_from_orthogonal_lines_affine",
     lambda p, tol=1e-12: p2.dual_conic_from_orthogonal_lines_affine(p, tol),
     [np.array([[[1.0, 0.0, -3.0], [0.0, 1.0, 1.0]], [[1.0, 1.0, 2.0], [1.0, -1.0, -5.0]]])],
     True),
]
IDS = [c[0] for c in CASES]


@pytest.mark.parametrize("name,fn,args,has_tol", CASES, ids=IDS)
def test_valid_arguments_pass(name, fn, args, has_tol):
    """The arguments of the table are valid: what the other tests change is
    the only thing wrong."""
    fn(*[np.array(a) for a in args])


@pytest.mark.parametrize("name,fn,args,has_tol", CASES, ids=IDS)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_nonfinite_in_any_element(name, fn, args, has_tol, bad):
    for k, a in enumerate(args):
        for idx in np.ndindex(np.shape(a)):
            given = [np.array(b, dtype=float) for b in args]
            given[k][idx] = bad
            keep = [g.copy() for g in given]
            with pytest.raises(p2.NonFinite):
                fn(*given)
            for g, c in zip(given, keep):  # inputs are never written
                np.testing.assert_array_equal(g, c)


@pytest.mark.parametrize("name,fn,args,has_tol", [c for c in CASES if c[3]],
                         ids=[c[0] for c in CASES if c[3]])
@pytest.mark.parametrize("tol", [math.nan, math.inf, -math.inf, -1e-12])
def test_bad_tolerance(name, fn, args, has_tol, tol):
    with pytest.raises(p2.InvalidArgument):
        fn(*[np.array(a) for a in args], tol=tol)
