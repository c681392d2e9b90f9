"""The arguments of the point-set, estimation, image and camera functions,
swept once for all of them: OpenCV's (n, 1, 2) point layout gives the
same answer as (n, 2); masked, complex, string and bool arrays are a
TypeError naming the function and the argument; numbers and integers refuse
strings, bools and complex (TypeError), are never truncated, and an int
beyond the doubles is an InvalidArgument — never an OverflowError or an
AttributeError; every failure names the function."""
import math

import numpy as np
import pytest

import p2geom as p2

H = np.array([[0.92, 0.11, 12.0], [-0.06, 1.05, 6.0], [2e-4, 4e-4, 1.0]])
K = np.array([[800.0, 0, 320], [0, 780, 240], [0, 0, 1]])
_rng = np.random.default_rng(21)
SRC = _rng.uniform(0, 100, (12, 2))
DST = p2.map_points(H, SRC)
DST_OUT = DST.copy()
DST_OUT[::4] += 40.0                                  # a quarter outliers
LINES = np.c_[_rng.normal(size=(8, 2)), _rng.uniform(-50, 50, 8)]
LINES_DST = LINES @ np.linalg.inv(H)
CORNERS = np.array([[118.0, 52], [566, 118], [548, 402], [92, 446]])
IMG = (np.arange(40 * 50) % 251).astype(np.uint8).reshape(40, 50)
# segments of two families of a plane (a grid seen in perspective)
_G = np.array([[[x, 0, x, 100] for x in range(0, 101, 10)] +
               [[0, y, 100, y] for y in range(0, 101, 10)]], float)[0]
SEGS = np.c_[p2.map_points(H, _G[:, :2]), p2.map_points(H, _G[:, 2:])]
PAIRS = np.array([[[1.0, 0, -1], [0, 1, -2]], [[1, 1, -3], [1, -1, 1]], [[2, 1, 0], [-1, 2, 5]],
                  [[1, 3, 1], [3, -1, 2]], [[1, -2, 4], [2, 1, -1]], [[3, 1, 2], [-1, 3, 1]]])
PAIRS = PAIRS @ np.linalg.inv(H)                      # images of orthogonal pairs

def _views(m=4):
    """m exact views of a planar grid through K: the homographies and the
    images of the grid."""
    rng = np.random.default_rng(5)
    g = np.mgrid[0:8, 0:6].reshape(2, -1).T.astype(float) - [3.5, 2.5]
    hs, img = [], []
    for _ in range(m):
        a = rng.uniform(-0.5, 0.5, 3)
        rx = np.array([[1, 0, 0], [0, np.cos(a[0]), -np.sin(a[0])], [0, np.sin(a[0]), np.cos(a[0])]])
        ry = np.array([[np.cos(a[1]), 0, np.sin(a[1])], [0, 1, 0], [-np.sin(a[1]), 0, np.cos(a[1])]])
        r = rx @ ry
        p = K @ np.c_[r[:, 0], r[:, 1], [rng.uniform(-1, 1), rng.uniform(-1, 1), 10 + a[2]]]
        hs.append(p)
        img.append(p2.map_points(p, g))
    return g, np.array(hs), np.array(img)


PLANE_XY, VIEWS_H, VIEWS_XY = _views()

#: name -> (the call of the public function with keyword arguments, its
#: valid arguments, the point-set arguments (OpenCV's layout applies)).
CALLS = {
    "homography": (lambda **k: p2.homography(**k), dict(src=SRC, dst=DST), ("src", "dst")),
    "homography_robust": (lambda **k: p2.homography_robust(**k),
                          dict(src=SRC, dst=DST_OUT, threshold=1.0, seed=1), ("src", "dst")),
    "affine_robust": (lambda **k: p2.affine_robust(**k),
                      dict(src=SRC, dst=SRC * 2 + 1, threshold=1.0, seed=1), ("src", "dst")),
    "similarity_robust": (lambda **k: p2.similarity_robust(**k),
                          dict(src=SRC, dst=SRC * 2 + 1, threshold=1.0, seed=1), ("src", "dst")),
    "euclidean_robust": (lambda **k: p2.euclidean_robust(**k),
                         dict(src=SRC, dst=SRC + 1, threshold=1.0, seed=1), ("src", "dst")),
    "normalize_points": (lambda **k: p2.normalize_points(**k), dict(xy=SRC), ("xy",)),
    "affine_fit": (lambda **k: p2.affine_fit(**k), dict(src=SRC, dst=SRC * 2), ("src", "dst")),
    "similarity_fit": (lambda **k: p2.similarity_fit(**k), dict(src=SRC, dst=SRC * 2),
                       ("src", "dst")),
    "euclidean_fit": (lambda **k: p2.euclidean_fit(**k), dict(src=SRC, dst=SRC + 3),
                      ("src", "dst")),
    "homography_from_lines": (lambda **k: p2.homography_from_lines(**k),
                              dict(src=LINES, dst=LINES_DST), ()),
    "homography_mixed": (lambda **k: p2.homography_mixed(**k),
                         dict(src_points=SRC[:3], dst_points=DST[:3], src_lines=LINES[:2],
                              dst_lines=LINES_DST[:2]), ("src_points", "dst_points")),
    "residuals": (lambda **k: p2.residuals(**k), dict(h=H, src=SRC, dst=DST), ("src", "dst")),
    "homography_refine": (lambda **k: p2.homography_refine(**k),
                          dict(h0=H + 1e-4, src=SRC, dst=DST), ("src", "dst")),
    "homography_estimate": (lambda **k: p2.homography_estimate(**k), dict(src=SRC, dst=DST),
                            ("src", "dst")),
    "rectify_corners": (lambda **k: p2.rectify_corners(**k), dict(corners=CORNERS),
                        ("corners",)),
    "rectify_affine": (lambda **k: p2.rectify_affine(**k),
                       dict(l=[1e-3, 2e-3, 1.0], inside=[10.0, 20.0]), ("inside",)),
    "plane_pose": (lambda **k: p2.plane_pose(**k),
                   dict(H=K @ np.c_[np.eye(3)[:, :2], [0.1, 0.2, 5]], K=K,
                        src=SRC, dst=p2.map_points(K @ np.c_[np.eye(3)[:, :2], [0.1, 0.2, 5]],
                                                   SRC)), ("src", "dst")),
    "vanishing_point": (lambda **k: p2.vanishing_point(**k), dict(segments=SEGS[:11]), ()),
    "vanishing_points": (lambda **k: p2.vanishing_points(**k), dict(segments=SEGS, seed=1),
                         ()),
    "rectify_auto": (lambda **k: p2.rectify_auto(**k),
                     dict(source=SEGS, image_size=(640, 480)), ()),
    "warp": (lambda **k: p2.warp(**k), dict(image=IMG, H=H), ()),
    "warp_bounds": (lambda **k: p2.warp_bounds(**k), dict(H=H, width=50, height=40), ()),
    "warp_fit": (lambda **k: p2.warp_fit(**k),
                 dict(H=H, width=50, height=40, out_width=80, out_height=60), ()),
    "dual_conic_from_orthogonal_lines": (lambda **k: p2.dual_conic_from_orthogonal_lines(**k),
                                         dict(pairs=PAIRS), ()),
    "dual_conic_from_orthogonal_lines_affine": (
        lambda **k: p2.dual_conic_from_orthogonal_lines_affine(**k), dict(pairs=PAIRS[:, :, :]),
        ()),
    "line_segments": (lambda **k: p2.line_segments(**k), dict(image=IMG), ()),
    "rectify_metric": (lambda **k: p2.rectify_metric(**k),
                       dict(dual=np.linalg.inv(H) @ np.diag([1.0, 1, 0]) @ np.linalg.inv(H).T,
                            inside=[50.0, 40.0]), ("inside",)),
    "p1_homography_dlt": (lambda **k: p2.p1_homography_dlt(**k),
                          dict(src=[1.0, 2, 3, 4], dst=[2.0, 4, 7, 9]), ()),
    "homography_motion": (lambda **k: p2.homography_motion(**k),
                          dict(H=K @ (np.eye(3) + np.outer([0.1, 0, 0], [0, 0, 1])) @
                               np.linalg.inv(K), K=K), ()),
    "robust_work_size": (lambda **k: p2.robust_work_size(**k), dict(n=100), ()),
    "homography_refine_work_size": (lambda **k: p2.homography_refine_work_size(**k),
                                    dict(n=100), ()),
    "line_segments_work_size": (lambda **k: p2.line_segments_work_size(**k),
                                dict(width=64, height=48), ()),
    "calibrate_from_homographies": (lambda **k: p2.calibrate_from_homographies(**k),
                                    dict(Hs=VIEWS_H, points=(PLANE_XY, VIEWS_XY)), ()),
    "warp(stack)": (lambda **k: p2.warp(**k), dict(image=np.stack([IMG, IMG]),
                                                    H=np.stack([H, H])), ()),
}

#: name -> its array arguments
ARRAYS = {
    "homography": ("src", "dst"), "homography_robust": ("src", "dst"),
    "affine_robust": ("src", "dst"), "similarity_robust": ("src", "dst"),
    "euclidean_robust": ("src", "dst"), "normalize_points": ("xy",),
    "affine_fit": ("src", "dst"), "similarity_fit": ("src", "dst"),
    "euclidean_fit": ("src", "dst"), "homography_from_lines": ("src", "dst"),
    "homography_mixed": ("src_points", "dst_lines"), "residuals": ("h", "src", "dst"),
    "homography_refine": ("h0", "src", "dst"), "homography_estimate": ("src", "dst"),
    "rectify_corners": ("corners",), "rectify_affine": ("l", "inside"),
    "plane_pose": ("H", "K", "src", "dst"), "vanishing_point": ("segments",),
    "vanishing_points": ("segments",), "rectify_auto": ("source",), "warp": ("image", "H"),
    "warp_bounds": ("H",), "warp_fit": ("H",), "dual_conic_from_orthogonal_lines": ("pairs",),
    "dual_conic_from_orthogonal_lines_affine": ("pairs",), "line_segments": ("image",),
    "rectify_metric": ("dual", "inside"), "p1_homography_dlt": ("src", "dst"),
    "homography_motion": ("H", "K"), "warp(stack)": ("image", "H"),
    "calibrate_from_homographies": ("Hs",),
}

#: name -> its number and integer arguments
SCALARS = {
    "homography": ("tol",),
    "homography_robust": ("threshold", "confidence", "max_iter", "min_iter", "lo_iter", "seed"),
    "affine_robust": ("threshold", "confidence", "max_iter", "seed"),
    "similarity_robust": ("threshold", "lo_iter"),
    "euclidean_robust": ("threshold", "min_iter"),
    "affine_fit": ("tol",), "similarity_fit": ("tol",), "euclidean_fit": ("tol",),
    "homography_from_lines": ("tol",), "homography_mixed": ("tol",),
    "homography_refine": ("max_iter", "ftol", "xtol"),
    "homography_estimate": ("tol", "max_iter", "ftol", "xtol"),
    "rectify_corners": ("tol",), "rectify_affine": ("tol",),
    "plane_pose": ("tol", "max_iter", "ftol"),
    "vanishing_point": ("tol",),
    "vanishing_points": ("k", "threshold", "min_support", "max_iter", "confidence", "seed"),
    "rectify_auto": ("threshold", "max_vps", "max_scale", "seed"),
    "warp": ("fill", "tol", "threads"),
    "warp_bounds": ("width", "height"),
    "warp_fit": ("width", "height", "out_width", "out_height"),
    "dual_conic_from_orthogonal_lines": ("tol",),
    "dual_conic_from_orthogonal_lines_affine": ("tol",),
    "line_segments": ("scale", "log_eps"),
    "rectify_metric": ("tol",), "p1_homography_dlt": ("tol",), "homography_motion": ("tol",),
    "robust_work_size": ("n",), "homography_refine_work_size": ("n",),
    "calibrate_from_homographies": ("tol", "max_iter", "ftol", "xtol", "distortion_z"),
    "line_segments_work_size": ("width", "height", "scale"),
    "warp(stack)": ("fill", "tol", "threads"),
}

#: name -> its pair-of-integers arguments
PAIRS_OF_INTEGERS = {"rectify_corners": ("size", "image_size"), "rectify_auto": ("image_size",),
                     "warp": ("shape", "rows"), "warp(stack)": ("shape", "rows")}


def _fn(name):
    """The function a message names: the stack warp is warp."""
    return name.split("(")[0]


def _call(name, **override):
    f, args, _ = CALLS[name]
    return f(**dict(args, **override))


def _same(a, b):
    if isinstance(a, tuple):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            _same(x, y)
    elif isinstance(a, np.ndarray):
        np.testing.assert_array_equal(a, b)
    elif hasattr(a, "__dataclass_fields__") or hasattr(a, "__dict__"):
        for k in vars(a):
            _same(getattr(a, k), getattr(b, k))
    else:
        assert a == b or (a != a and b != b)


@pytest.mark.parametrize("name", sorted(CALLS))
def test_valid_call_works(name):
    _call(name)


POINT_ARGS = [(n, a) for n in sorted(CALLS) for a in CALLS[n][2]]


@pytest.mark.parametrize("name,arg", POINT_ARGS)
def test_opencv_layout_is_the_same(name, arg):
    """(n, 1, 2), as cv2.findContours and cv2.goodFeaturesToTrack give them."""
    want = _call(name)
    args = CALLS[name][1]
    cv = {a: np.asarray(args[a], float).reshape(-1, 1, 2) for a in CALLS[name][2]}
    _same(_call(name, **cv), want)
    # one of them in the layout, the other not
    _same(_call(name, **{arg: cv[arg]}), want)


def test_opencv_segments_layout():
    """cv2.HoughLinesP gives (n, 1, 4)."""
    _same(p2.vanishing_point(SEGS[:11].reshape(-1, 1, 4)), p2.vanishing_point(SEGS[:11]))
    _same(p2.rectify_auto(SEGS.reshape(-1, 1, 4), image_size=(640, 480))[:2],
          p2.rectify_auto(SEGS, image_size=(640, 480))[:2])
    h, size = p2.rectify_corners(CORNERS.reshape(4, 1, 2).astype(np.int32))
    _same((h, size), p2.rectify_corners(CORNERS))
    # the camera's plane points and images, (n, 1, 2) and (m, n, 1, 2)
    _same(p2.calibrate_from_homographies(VIEWS_H, points=(PLANE_XY[:, None],
                                                          VIEWS_XY[:, :, None])),
          p2.calibrate_from_homographies(VIEWS_H, points=(PLANE_XY, VIEWS_XY)))
    m = K @ (np.eye(3) + np.outer([0.1, 0, 0], [0, 0, 1])) @ np.linalg.inv(K)
    src = _rng.uniform(0, 400, (20, 2))
    dst = p2.map_points(m, src)
    _same(p2.homography_motion(m, K, src=src[:, None], dst=dst[:, None]),
          p2.homography_motion(m, K, src=src, dst=dst))



def _bad_arrays(value):
    a = np.asarray(value, float)
    return [("complex", a.astype(complex)), ("string", a.astype(str)),
            ("bool", a > a.mean()), ("masked", np.ma.masked_array(a, mask=np.zeros(a.shape))),
            ("object", a.astype(object) if a.ndim else np.array([None, 1], dtype=object))]


ARRAY_CASES = [(n, a, k) for n in sorted(ARRAYS) for a in ARRAYS[n]
               for k in ("complex", "string", "bool", "masked", "object")]


@pytest.mark.parametrize("name,arg,kind", ARRAY_CASES)
def test_arrays_of_other_kinds_are_refused(name, arg, kind):
    import warnings
    value = dict(_bad_arrays(CALLS[name][1][arg]))[kind]
    if kind == "object" and name in ("warp", "line_segments", "rectify_auto") and arg != "H":
        value = np.asarray(CALLS[name][1][arg]).astype(object)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no ComplexWarning: refused, not cast
        with pytest.raises(TypeError, match=f"^{_fn(name)}: {arg}"):
            _call(name, **{arg: value})


BAD_SCALARS = [("string", "1", TypeError), ("bool", True, TypeError), ("complex", 1j, TypeError),
               ("huge", 2 ** 2000, p2.InvalidArgument), ("-huge", -2 ** 2000, p2.InvalidArgument),
               ("list", [1.0], TypeError), ("None", None, TypeError)]
SCALAR_CASES = [(n, a, k, v, c) for n in sorted(SCALARS) for a in SCALARS[n]
                for k, v, c in BAD_SCALARS]


@pytest.mark.parametrize("name,arg,kind,value,cls", SCALAR_CASES,
                         ids=[f"{n}-{a}-{k}" for n, a, k, _, _ in SCALAR_CASES])
def test_numbers_refuse_strings_bools_and_overflow(name, arg, kind, value, cls):
    if arg == "fill" and kind == "list":  # one fill value per channel: a list of 1
        _call(name, fill=value)
        return
    if arg == "threads" and kind == "None":  # the default: every processor
        return
    try:
        _call(name, **{arg: value})
    except (OverflowError, AttributeError) as e:
        if not isinstance(e, p2.Error):
            pytest.fail(f"{name}({arg}={value!r}) raised {type(e).__name__}: {e}")
        raise
    except (TypeError, p2.InvalidArgument) as e:
        assert isinstance(e, cls), f"{name}({arg}={value!r}): {type(e).__name__}: {e}"
        assert str(e).startswith(f"{_fn(name)}: {arg}"), str(e)
    else:
        pytest.fail(f"{name}({arg}={value!r}) was accepted")


INTEGERS = [("homography_robust", "max_iter"), ("homography_robust", "seed"),
            ("homography_refine", "max_iter"), ("vanishing_points", "k"),
            ("rectify_auto", "max_vps"), ("warp", "threads")]


@pytest.mark.parametrize("name,arg", INTEGERS)
def test_integers_are_never_truncated(name, arg):
    with pytest.raises(p2.InvalidArgument, match=f"^{name}: {arg}"):
        _call(name, **{arg: 2.5})
    _same(_call(name, **{arg: 2.0}), _call(name, **{arg: 2}))


PAIR_CASES = [(n, a) for n in sorted(PAIRS_OF_INTEGERS) for a in PAIRS_OF_INTEGERS[n]]


@pytest.mark.parametrize("name,arg", PAIR_CASES)
def test_sizes_are_strict(name, arg):
    for bad in [(2 ** 70, 1), (2.5, 4), (1, 2, 3), (4,), 5]:
        with pytest.raises(p2.InvalidArgument, match=f"^{_fn(name)}: {arg}"):
            _call(name, **{arg: bad})
    for bad in [("4", 4), (True, 4), (4j, 4), "45"]:
        with pytest.raises((TypeError, p2.InvalidArgument), match=f"^{_fn(name)}: {arg}"):
            _call(name, **{arg: bad})
    good = {"size": (40, 30), "image_size": (640, 480), "shape": (30, 40), "rows": (3, 9)}[arg]
    _same(_call(name, **{arg: tuple(float(v) for v in good)}), _call(name, **{arg: good}))


def test_threshold_errors_name_the_rule():
    for bad in (-1.0, 0.0, math.nan, math.inf):
        with pytest.raises(p2.InvalidArgument,
                           match=r"^homography_robust: threshold must be a finite number"):
            p2.homography_robust(SRC, DST_OUT, bad)
    with pytest.raises(p2.InvalidArgument, match="^homography_robust: threshold"):
        p2.homography_robust(SRC, DST_OUT, 2 ** 2000)
    # 0 with the median: the threshold it gives
    p2.homography_robust(SRC, DST_OUT, 0.0, scoring="lmeds", seed=1)
    with pytest.raises(p2.InvalidArgument, match="^homography_robust: confidence must be 0"):
        p2.homography_robust(SRC, DST_OUT, 1.0, confidence=1.0)
    with pytest.raises(p2.InvalidArgument, match="^homography_robust: scoring must be one of"):
        p2.homography_robust(SRC, DST_OUT, 1.0, scoring="ransac")
    with pytest.raises(p2.InvalidArgument, match="^homography_robust: refine must be one of"):
        p2.homography_robust(SRC, DST_OUT, 1.0, refine=17)
    with pytest.raises(p2.InvalidArgument, match="^homography_robust: 3 matches, at least 4"):
        p2.homography_robust(SRC[:3], DST[:3], 1.0)


def test_failures_name_the_function_and_the_rule():
    msg = {}
    collinear = np.c_[np.arange(6.0), 2 * np.arange(6.0)]

    def catch(name, cls, f):
        with pytest.raises(cls) as e:
            f()
        assert str(e.value).startswith(f"{name}: "), str(e.value)
        assert "degenerate configuration" not in str(e.value)
        assert "NULL pointer" not in str(e.value) and "invalid argument (" not in str(e.value)
        msg[name] = str(e.value)

    catch("rectify_corners", p2.Degenerate, lambda: p2.rectify_corners(CORNERS[[0, 1, 3, 2]]))
    assert "convex quadrilateral" in msg["rectify_corners"]
    catch("rectify_corners", p2.Degenerate,
          lambda: p2.rectify_corners(CORNERS[[0, 1, 3, 2]], image_size=(640, 480)))
    catch("warp", p2.Degenerate, lambda: p2.warp(IMG, np.zeros((3, 3))))
    assert "singular" in msg["warp"]
    catch("warp", p2.Degenerate, lambda: p2.warp(np.stack([IMG, IMG]),
                                                 np.stack([H, np.ones((3, 3))])))
    assert "(at index [1])" in msg["warp"]
    catch("warp_bounds", p2.IdealPoint, lambda: p2.warp_bounds(
        [[1, 0, 0], [0, 1, 0], [-0.05, 0, 1]], 50, 40))
    catch("warp_fit", p2.Degenerate, lambda: p2.warp_fit(np.diag([1.0, 0, 1]), 50, 40, 80, 60))
    catch("homography", p2.Degenerate, lambda: p2.homography(collinear, collinear))
    catch("homography_robust", p2.Degenerate,
          lambda: p2.homography_robust(collinear, collinear, 1.0))
    catch("affine_robust", p2.Degenerate, lambda: p2.affine_robust(collinear, collinear, 1.0))
    catch("affine_fit", p2.Degenerate, lambda: p2.affine_fit(collinear, collinear))
    catch("similarity_fit", p2.Degenerate, lambda: p2.similarity_fit(np.ones((3, 2)),
                                                                     np.ones((3, 2))))
    catch("normalize_points", p2.Degenerate, lambda: p2.normalize_points(np.ones((3, 2))))
    catch("normalize_points", p2.InvalidArgument,
          lambda: p2.normalize_points(SRC, weights=-np.ones(12)))
    assert "weight is negative" in msg["normalize_points"]
    catch("homography_from_lines", p2.Degenerate,
          lambda: p2.homography_from_lines(np.tile(LINES[:1], (5, 1)), np.tile(LINES[:1], (5, 1))))
    catch("homography_refine", p2.InvalidArgument,
          lambda: p2.homography_refine(H, SRC, DST, noise="none"))
    catch("homography_refine", p2.NonFinite,
          lambda: p2.homography_refine(np.full((3, 3), np.nan), SRC, DST))
    assert "NaN or infinity in h0" in msg["homography_refine"]
    catch("residuals", p2.InvalidArgument,
          lambda: p2.residuals(H, SRC, DST, metric="reprojection"))
    catch("rectify_affine", p2.IdealPoint, lambda: p2.rectify_affine([1.0, 0, -10], [10, 5]))
    catch("rectify_metric", p2.Degenerate, lambda: p2.rectify_metric(np.zeros((3, 3)), [1, 2]))
    catch("dual_conic_from_orthogonal_lines", p2.InvalidArgument,
          lambda: p2.dual_conic_from_orthogonal_lines(PAIRS[:4]))
    catch("dual_conic_from_orthogonal_lines", p2.IdealPoint,
          lambda: p2.dual_conic_from_orthogonal_lines(np.r_[PAIRS, [[[0, 0, 1.0], [1, 0, 0]]]]))
    catch("vanishing_point", p2.Degenerate,
          lambda: p2.vanishing_point(np.tile([[0, 0, 1.0, 1]], (4, 1))))
    catch("vanishing_points", p2.Degenerate,
          lambda: p2.vanishing_points(np.tile([[3.0, 3, 3, 3]], (4, 1))))
    catch("line_segments", p2.InvalidArgument, lambda: p2.line_segments(IMG.astype(np.int16)))
    catch("p1_homography_dlt", p2.Degenerate,
          lambda: p2.p1_homography_dlt([1.0, 1, 1], [2.0, 3, 4]))
    catch("homography_motion", p2.Degenerate, lambda: p2.homography_motion(np.zeros((3, 3)), K))
    catch("robust_work_size", p2.InvalidArgument, lambda: p2.robust_work_size(1))
    # the reason rectify_auto gives for no plane is the rule, not the C words
    _, size, info = p2.rectify_auto(SEGS[:3], image_size=(640, 480))
    assert info.level == "none" and "families" in info.reason and size == p2.Size(640, 480)


WEIRD = [2 ** 70, -2 ** 70, 2 ** 2000, math.inf, -math.inf, math.nan, object(), "x", b"x", {}, [],
         (), None, np.array(2 ** 70), 1e308, -0.0, [2 ** 70, 1], (1, 2 ** 70), np.float32(3),
         np.int64(-5), -1, 0, 1, 2.5, True, np.zeros((0, 2)), np.zeros((2, 0)),
         np.zeros((3, 3, 3, 3)), [[1, 2], [3]], np.array([1, 2], dtype="M8[s]")]


@pytest.mark.parametrize("name", sorted(CALLS))
def test_any_value_of_any_argument_is_a_named_error_or_an_answer(name):
    """Every argument of every function, given each of WEIRD: an answer, a
    p2geom.Error or a TypeError naming the function — never an
    OverflowError, AttributeError or ValueError of numpy or cffi."""
    import inspect
    fn = p2.warp if name == "warp(stack)" else getattr(p2, name)
    for arg in inspect.signature(fn).parameters:
        for value in WEIRD:
            try:
                _call(name, **{arg: value})
            except p2.Error:
                pass
            except TypeError as e:
                assert str(e).startswith(f"{_fn(name)}: "), f"{arg}={value!r}: {e}"
            except Exception as e:  # noqa: BLE001 - the point of the test
                pytest.fail(f"{name}({arg}={value!r}) raised {type(e).__name__}: {e}")
