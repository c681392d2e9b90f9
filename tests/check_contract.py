"""The contract of every exported status function, checked on the shared
library through ctypes with arguments built from the header's prototypes:

  * a NaN or an infinity in any element of a fixed-size input (a p2_mat3,
    p2_vec3, p2_mat2, double[k] or the doubles of an input struct), in the
    first elements of an input array, or in a double argument, gives
    P2_ENONFINITE (P2_EINVAL for a tolerance);
  * a tolerance that is NaN, infinite or negative gives P2_EINVAL;
  * NULL for a pointer the function needs gives P2_EINVAL;
  * whenever a call fails, every output is left untouched (each output is a
    buffer of sentinel bytes, compared after the call), also for inputs
    that are zero, constant, tiny or huge;
  * the range policy of p2geom(3): inputs near DBL_MAX, subnormal, or huge
    and tiny mixed, give P2_OK with every number written finite (NaN only
    where the page says an output is "set to NaN"), or a code; never an
    infinity with P2_OK (a result beyond DBL_MAX is P2_ERANGE).

The arguments are random numbers of [-1, 1] (n = 8 points), the enum
arguments the first valid value; a few functions get inputs of their class
(OVERRIDES), as random ones fail before what is tested here.
"""
import argparse
import ctypes as C
import itertools
import math
import random
import re
import sys

EINVAL, ENONFINITE = -1, -2
SENTINEL = 0xA5
OUT_BYTES = 4096
NPTS = 8
KBATCH = 2  # the problems of a batch function (its size_t k)
# pointers that may be NULL by the documentation
OPTIONAL = {"info", "w", "ideal", "per_point", "src_hat", "opt", "work", "inliers", "mask", "rms",
            "foot", "k2", "behind", "rotations", "translations", "cov", "labels", "flags"}
# the robust estimators fill their info on P2_EDEGENERATE too: it says which
# rule refused the matches (p2_homography_robust(3), Result)
EDEGENERATE = -3
DIAGNOSTIC = {("info", EDEGENERATE)}
# scalars whose NaN, infinity or negative value is P2_EINVAL (a bad option), not P2_ENONFINITE
BAD_OPTION = {"tol", "threshold"}
# the first value of each enum argument is the one used
INTS = {"eps": [1, -1], "cls": [4, 0], "kind": [1, 2, 3], "orientation": [0, 1, -1],
        "metric": [4, 1, 0, 2, 3], "cost": [3, 1, 2, 0], "count": [4]}
ISOMETRY = [0.0, -1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 0.0, 1.0]
CAMERA_K = [600.0, 0.0, 320.0, 0.0, 600.0, 240.0, 0.0, 0.0, 1.0]
OVERRIDES = {
    ("p2_isometry_params", "h"): ISOMETRY,
    ("p2_similarity_params", "h"): [0.0, -2.0, 1.0, 2.0, 0.0, 3.0, 0.0, 0.0, 1.0],
    ("p2_affine_params", "h"): [2.0, 0.5, 3.0, -0.4, 1.5, -1.0, 0.0, 0.0, 1.0],
    ("p2_affine_decompose", "h"): [2.0, 0.5, 3.0, -0.4, 1.5, -1.0, 0.0, 0.0, 1.0],
    ("p2_elation_params", "h"): [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.3, -0.2, 1.5],
    ("p2_conic_from_axes", "params"): [0.5, -1.0, 2.0, 1.0, 0.3],
    ("p2_ellipse_distances", "params"): [0.5, -1.0, 2.0, 1.0, 0.3],
    ("p2_ellipse_bbox", "params"): [0.5, -1.0, 2.0, 1.0, 0.3],
    ("p2_ellipse_arc_bbox", "params"): [0.5, -1.0, 2.0, 1.0, 0.3],
    ("p2_conic_distance", "c"): [1.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, -1.0],
    # the camera functions: a camera matrix K, and H of a plane before it
    ("p2_homography_motion", "k"): CAMERA_K,
    ("p2_homography_motion", "k2"): CAMERA_K,
    ("p2_homography_motion_select", "k"): CAMERA_K,
    ("p2_homography_motion_select", "k2"): CAMERA_K,
    ("p2_plane_pose", "k"): CAMERA_K,
    ("p2_plane_pose", "h"): [600.0, 20.0, 300.0, -10.0, 590.0, 250.0, 0.1, 0.05, 1.0],
}


# inputs of the range policy, cycled over every element of every array input
RANGE_FILLS = [(1e308, -1e308, 3e307), (1e200, 1e-200, -1e200, 7e199), (5e-324, 1e-310, -3e-320),
               (1e300, 1e-300, 1.0, -1e300, 2.0), (1.7e308, 1.0, 0.5, -1.6e308)]
# pages that promise NaN in an output (an ideal image of p2_map_points)
NAN_OUTPUTS = {"p2_map_points", "p2_map_points_stack", "p2_map_points_flagged"}
# inputs whose NaN or infinity is no error but flagged per element, the
# call P2_OK (p2_map_points_flagged(3): the one-pass batch)
FLAGGED = {("p2_map_points_flagged", "xy")}


def prototypes(header):
    text = re.sub(r"/\*.*?\*/", "", open(header).read(), flags=re.S)
    return re.findall(r"P2_API\s+P2_NODISCARD\s+int\s+(p2_\w+)\s*\(([^)]*)\);", text)


def parse(args):
    out = []
    for a in args.split(","):
        a = a.strip()
        if a == "void":
            continue
        m = re.fullmatch(r"(const\s+)?([\w ]+?)\s*(\*?)\s*(\w+)\s*(\[(\d*)\])?", a)
        out.append(dict(const=bool(m.group(1)), typ=m.group(2).strip(),
                        ptr=bool(m.group(3) or m.group(5)), name=m.group(4),
                        k=int(m.group(6)) if m.group(6) else None))
    return out


# arrays of n items that are not 3 doubles each
PER_ITEM = {"lines": 6,  # p2_dual_conic_from_orthogonal_lines: n line pairs
            "segments": 4}  # x1 y1 x2 y2


class Image(C.Structure):
    _fields_ = [("width", C.c_size_t), ("height", C.c_size_t), ("stride", C.c_size_t),
                ("channels", C.c_int), ("type", C.c_int), ("data", C.c_void_p)]


def input_length(p, batch=1):
    """The doubles of an input; a batch function (one with a size_t k, the
    number of problems) reads `batch` of each of its inputs."""
    per = {"p2_mat3": 9, "p2_vec3": 3, "p2_mat2": 4, "double": 1}[p["typ"]]
    if p["k"]:
        return per * p["k"]
    if p["typ"] != "double":
        return batch * per
    return batch * PER_ITEM.get(p["name"], 3) * NPTS  # an array of n points


class Call:
    """One call of fname with fresh arguments; mutate(call) changes them."""

    def __init__(self, lib, fname, params, ints, seed, tol=1e-9):
        rnd = random.Random(seed)
        self.f = getattr(lib, fname)
        self.f.restype = C.c_int
        self.args, self.inputs, self.scalars, self.outputs = [], {}, {}, {}
        batch = KBATCH if any(p["name"] == "k" and p["typ"] == "size_t" and not p["ptr"]
                              for p in params) else 1
        for i, p in enumerate(params):
            n, t = p["name"], p["typ"]
            if not p["ptr"]:
                if t == "double":
                    self.scalars[n] = i
                    self.args.append(C.c_double(tol if n == "tol" else 0.7))
                elif t == "size_t":
                    v = 0 if n == "work_size" else 4 if n in ("np", "nl") else \
                        KBATCH if n == "k" else NPTS
                    self.args.append(C.c_size_t(v))
                else:
                    self.args.append(C.c_int(ints.get(n, 0)))
            elif p["const"] and t in ("p2_mat3", "p2_vec3", "p2_mat2", "double"):
                m = input_length(p, batch)
                vals = OVERRIDES.get((fname, n))
                if vals is None:
                    lo = 0.2 if n == "w" else -1.0
                    vals = [rnd.uniform(lo, 1.0) for _ in range(m)]
                arr = (C.c_double * m)(*vals)
                self.inputs[n] = (arr, False)
                self.args.append(C.cast(arr, C.c_void_p))
            elif p["const"] and t == "size_t":
                # sizes (a photo's width and height): 64 each
                arr = (C.c_size_t * (p["k"] or 1))(*([64] * (p["k"] or 1)))
                self.keep = getattr(self, "keep", []) + [arr]
                self.args.append(C.cast(arr, C.c_void_p))
            elif p["const"] and t == "p2_affine_parts":
                arr = (C.c_double * 8)()
                C.memmove(arr, C.byref(C.c_size_t(OUT_BYTES)), 8)
                for j in range(1, 8):
                    arr[j] = rnd.uniform(0.5, 1.5)
                self.inputs[n] = (arr, True)
                self.args.append(C.cast(arr, C.c_void_p))
            elif p["const"] and t == "p2_motion":
                # p2_homography_motion_select's 4 motions: R = I, t/d, n
                one = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.1, -0.05, 0.02, 0.0, 0.0, 1.0]
                arr = (C.c_double * 60)(*(one * 4))
                self.inputs[n] = (arr, False)
                self.args.append(C.cast(arr, C.c_void_p))
            elif t == "p2_image":
                # an 8 x 8 u8 picture; the pixels of dst are an output
                pix = (C.c_ubyte * 64)(*[rnd.randrange(256) for _ in range(64)])
                im = Image(8, 8, 8, 1, 1, C.cast(pix, C.c_void_p))
                self.keep = getattr(self, "keep", []) + [pix, im]
                if n == "dst":
                    C.memset(pix, SENTINEL, 64)
                    self.outputs[n] = pix
                self.args.append(C.cast(C.pointer(im), C.c_void_p))
            elif p["const"] or t == "void":
                self.args.append(None)  # options, workspace: the defaults
            else:
                b = (C.c_ubyte * OUT_BYTES)(*([SENTINEL] * OUT_BYTES))
                if t in ("p2_decomposition", "p2_affine_parts", "p2_dlt_info", "p2_refine_info",
                         "p2_rectify_auto_info"):
                    C.memmove(b, C.byref(C.c_size_t(OUT_BYTES)), 8)  # size >= version 1.0
                self.outputs[n] = b
                self.args.append(C.cast(b, C.c_void_p))
        self.before = {n: bytes(b) for n, b in self.outputs.items()}

    def run(self):
        rc = self.f(*self.args)
        touched = [n for n, b in self.outputs.items() if bytes(b) != self.before[n]]
        return rc, touched

    def nonfinite(self, params, nan_ok):
        """Outputs of doubles (p2_mat3, p2_vec3, p2_mat2, double) holding a
        non-finite number that the call wrote."""
        bad = []
        for p in params:
            if p["name"] in self.outputs and p["typ"] in ("p2_mat3", "p2_vec3", "p2_mat2", "double"):
                b = self.outputs[p["name"]]
                vals = (C.c_double * (OUT_BYTES // 8)).from_buffer(b)
                if any(math.isinf(v) or (math.isnan(v) and not nan_ok) for v in vals):
                    bad.append(p["name"])
        return bad


def check(lib, fname, params):
    problems = []
    names = [p["name"] for p in params if p["typ"] == "int" and not p["ptr"]]
    seed = sum(map(ord, fname))
    ints = None
    for combo in itertools.product(*[INTS.get(n, [0]) for n in names]):
        trial = dict(zip(names, combo))
        if Call(lib, fname, params, trial, seed).run()[0] != EINVAL:
            ints = trial
            break
    if ints is None:
        return [f"{fname}: the arguments built for it give P2_EINVAL: nothing checked"]

    def expect(label, mutate, want):
        c = Call(lib, fname, params, ints, seed)
        mutate(c)
        rc, touched = c.run()
        if fname.endswith("_robust"):
            touched = [n for n in touched if (n, rc) not in DIAGNOSTIC]
        if want is not None and rc != want:
            problems.append(f"{fname}: {label}: returned {rc}, not {want}")
        if rc != 0 and touched:
            problems.append(f"{fname}: {label}: returned {rc} but wrote {touched}")

    for n in [p["name"] for p in params]:
        c0 = Call(lib, fname, params, ints, seed)
        if n in c0.scalars:
            for v in (math.nan, math.inf, -math.inf) + ((-1e-12,) if n in BAD_OPTION else ()):
                def m(c, n=n, v=v):
                    c.args[c.scalars[n]] = C.c_double(v)
                expect(f"{n} = {v}", m, EINVAL if n in BAD_OPTION else ENONFINITE)
        elif n in c0.inputs:
            arr, is_struct = c0.inputs[n]
            p = next(q for q in params if q["name"] == n)
            idx = range(1, 7) if is_struct else (
                range(len(arr)) if p["k"] or p["typ"] != "double" else range(3))
            for i in idx:
                for v in (math.nan, math.inf):
                    def m(c, n=n, i=i, v=v):
                        c.inputs[n][0][i] = v
                    expect(f"{n}[{i}] = {v}", m,
                           0 if (fname, n) in FLAGGED else ENONFINITE)
            if not is_struct:
                for fill in (0.0, 1.0, 1e-300, 1e300):
                    def m(c, n=n, fill=fill):
                        a = c.inputs[n][0]
                        for i in range(len(a)):
                            a[i] = fill
                    expect(f"{n} filled with {fill}", m, None)
    # the range policy: extreme finite inputs never give Inf with P2_OK
    nan_ok = fname in NAN_OUTPUTS
    for fill in RANGE_FILLS:
        def m(c, fill=fill):
            for arr, is_struct in c.inputs.values():
                if not is_struct:
                    for i in range(len(arr)):
                        arr[i] = fill[i % len(fill)]
        c = Call(lib, fname, params, ints, seed)
        m(c)
        rc, _ = c.run()
        bad = c.nonfinite(params, nan_ok)
        if rc == 0 and bad:
            problems.append(f"{fname}: inputs {fill}: P2_OK with Inf or NaN in {bad} "
                            "(a result beyond DBL_MAX is P2_ERANGE)")
    for i, p in enumerate(params):
        if p["ptr"] and p["name"] not in OPTIONAL and not (p["const"] and p["typ"] == "p2_refine_options"):
            def m(c, i=i):
                c.args[i] = None
            expect(f"{p['name']} = NULL", m, EINVAL)
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", required=True)
    ap.add_argument("--header", required=True)
    a = ap.parse_args()
    lib = C.CDLL(a.lib)
    problems, count = [], 0
    for fname, args in prototypes(a.header):
        count += 1
        problems += check(lib, fname, parse(args))
    for line in problems:
        print(line)
    print(f"{count} functions checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
