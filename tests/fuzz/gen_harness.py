"""Write the libFuzzer dispatch table of every exported function.

The functions are read from include/p2geom.h (every P2_API prototype) and
checked against src/libp2geom.map; the error codes each may return are read
from the ERRORS section of its man page (the parser of
tests/check_errors_documented.py).  Nothing here names a function: each
parameter is described by a rule for its type and role, so a function added
to the header is fuzzed as soon as it is declared.

The rules (a parameter matches the first that applies):

  * `double tol`                         a tolerance (FZ_TOL)
  * `double x`, `int x`                  a scalar double, an int (enum, flag)
  * `size_t n`, `np`, `nl`               a count of points or lines (FZ_COUNT)
  * `void *work` + `size_t work_size`    a caller's workspace of work_size bytes
  * `const char *name`                   a function's name (FZ_NAME: NULL, a name
                                         of the table, or other bytes)
  * `T *p`, `T p[k]` with T a value type (double, int, unsigned, size_t,
    unsigned char, p2_vec3, p2_mat2, p2_mat3, any struct of the header
    whose members are such values): k elements (1 for `*p`), const =
    input, else output; a counted array (below) has n * per elements.
  * counted arrays: a `double *` or `unsigned char *` named in PER_POINT
    (an `int *` named in INT_COUNTED)
    holds `per` numbers per point; its count is the size_t of COUNT_OF
    (by the name's suffix, `n` by default).  In the P^1 family (p2_p1_*)
    points have one affine or two homogeneous coordinates; in the line
    family (p2_*_lines) src and dst are lines, three numbers each.  An
    array of points without a count must give its length in the header.

A struct member `size_t size` is the struct's version field (set to
sizeof, sometimes less); any other member must be a value type.  A struct
with a pointer member (an image, say) needs a rule of its own in
STRUCT_RULES, keyed by its type, giving the C code that fills it; until
it has one this script fails with a message saying so, and the `fuzz-rules`
test with it, so that no function escapes the fuzzer silently.
"""
import argparse
import pathlib
import re
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import check_errors_documented as docs  # noqa: E402

VALUES = {  # type: (C kind, doubles or ints per element)
    "double": ("D", 1), "int": ("I", 1), "unsigned": ("U", 1),
    "unsigned char": ("B", 1), "size_t": ("Z", 1), "unsigned long long": ("Z", 1),
    "p2_vec3": ("D", 3), "p2_mat2": ("D", 4), "p2_mat3": ("D", 9),
}
# numbers per point of a counted array, by name (None: as the function's
# first counted input: `out` of a map is the shape of what it maps)
PER_POINT = {"xy": 2, "src": 2, "dst": 2, "src_xy": 2, "dst_xy": 2, "src_hat": 2,
             "out": None, "xyw": 3, "src_lines": 3, "dst_lines": 3, "lines": 3,
             "w": 1, "per_point": 1, "ideal": 1, "flags": 1, "inliers": 1, "mask": 1, "quality": 1,
             "segments": 4, "labels": 1}
PER_POINT_P1 = {"src": 1, "dst": 1, "x": 2, "y": 2, "w": 1}
# in the line family (p2_*_lines) src and dst are lines
PER_POINT_LINES = dict(PER_POINT, src=3, dst=3)
# the arrays of one function whose items are not those of the tables above
PER_FUNCTION = {"p2_ellipse_distances": {"d": 1, "foot": 2},
                "p2_dual_conic_from_orthogonal_lines": {"lines": 6},  # n line pairs
                "p2_dual_conic_from_orthogonal_lines_affine": {"lines": 6},
                "p2_line_segments": {"segments": 6},  # capacity rows of 6
                # the plane's n points, one set for the k views; their images
                "p2_calibrate_from_homographies": {"plane": 2, "image": 2}}
# the int arrays that are counted (one int per point); other int * are scalars
INT_COUNTED = {"labels"}
# a counted array's count by its name's suffix, where the function has it
COUNT_OF = {"_xy": "np", "_lines": "nl", "segments": "capacity"}
COUNTS = ("n", "np", "nl", "capacity")
# batches: `size_t k` items, every pointer per item except these (one per call)
WHOLE_CALL = {"n_ideal", "n_flagged", "info", "opt", "work", "bytes", "kmat", "plane"}
# the 4-point family: src and dst hold 4 points, 8 numbers, per item
# pointers that may be NULL by their pages (others are NULL now and then too:
# the page then promises P2_EINVAL)
OPTIONAL = {"info", "w", "ideal", "flags", "mask", "per_point", "src_hat", "opt", "work", "inliers",
            "quality", "mult", "k2", "behind", "rotations", "translations", "cov", "rms",
            "labels", "segments"}
# struct type -> C statements filling `T *v` from the stream `in`; `n` is
# the call's count of points (0 if it has none); fz_alloc(in, bytes) gives
# memory freed after the call.  A rule per TYPE, used by every function
# that takes it.
STRUCT_RULES = {
    # max_iter is a request for time: as drawn, up to 2^31 steps of the
    # gold standard run for seconds on a data set that does not converge
    # (ftol and xtol may be drawn tiny too), so it is kept below 1000, ten
    # times the default; every other member as drawn
    "p2_refine_options": """    fz_fill_values(v, &T_p2_refine_options, in);
    if (v->max_iter > 1000)
        v->max_iter %= 1000;""",
    # the calibration's refinement: max_iter kept below 1000 as above
    "p2_calib_options": """    fz_fill_values(v, &T_p2_calib_options, in);
    if (v->max_iter > 1000)
        v->max_iter %= 1000;""",
    # max_iter is a request for time: as drawn, up to 10^6 pair samples for
    # each of 8 vanishing points; kept below 20000, ten times the default
    "p2_vp_options": """    fz_fill_values(v, &T_p2_vp_options, in);
    if (v->max_iter > 20000)
        v->max_iter %= 20000;""",
    # quality: NULL, or n doubles (PROSAC's ordering)
    "p2_robust_options": """    fz_fill_values(v, &T_p2_robust_options, in);
    v->quality = NULL;
    if (n && (fz_byte(in) & 1)) {
        double *q = fz_alloc(in, n * sizeof *q);
        for (size_t i = 0; i < n; i++)
            q[i] = fz_double(in);
        v->quality = q;
    }""",
    # a small image: sizes of a few pixels, a stride that may be too small,
    # channels and sample type as drawn (bad ones are P2_EINVAL), data of
    # stride * height bytes (sometimes NULL)
    "p2_image": """    v->width = fz_byte(in) % 9;
    v->height = fz_byte(in) % 9;
    v->channels = (int)(fz_byte(in) % 6);
    v->type = fz_int(in);
    /* the sample sizes of enum p2_sample (u8, u16, f32, f64, s16) */
    size_t sample = v->type == 2 || v->type == 5 ? 2 : v->type == 3 ? 4 : v->type == 4 ? 8 : 1,
           row = v->width * sample *
        (size_t)(v->channels > 0 ? v->channels : 1);
    unsigned b = fz_byte(in);
    v->stride = b < 200 ? row + (b % 3) * 8 : b % 64;
    size_t bytes = v->stride * v->height;
    v->data = (b & 7) == 7 ? NULL : fz_alloc(in, bytes);
    for (size_t i = 0; v->data && i < bytes; i++)
        ((unsigned char *)v->data)[i] = (unsigned char)fz_byte(in);""",
}


class RuleError(Exception):
    pass


BAD_STRUCTS = {}  # struct without a rule -> why (its functions are not fuzzed)


def strip(text):
    return re.sub(r"/\*.*?\*/", " ", text, flags=re.S)


def cdef(header):
    text = strip(header.read_text())
    m = re.search(r"P2_CDEF_BEGIN(.*)P2_CDEF_END", header.read_text(), re.S)
    return strip(m.group(1)) if m else text


def structs(text):
    """{name: [(type, member, count)]} of `typedef struct name {...} name;`."""
    out = {}
    for m in re.finditer(r"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*(\w+)\s*;", text, re.S):
        members = []
        for decl in m.group(2).split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            d = re.fullmatch(r"(const\s+)?([\w ]+?)\s*(\*?)\s*(\w+)\s*((?:\[\d+\])*)", decl)
            if not d:
                raise RuleError(f"struct {m.group(1)}: cannot read member '{decl}'")
            count = 1
            for k in re.findall(r"\d+", d.group(5)):
                count *= int(k)
            members.append((d.group(2), d.group(4), count, bool(d.group(3))))
        if m.group(3) not in VALUES:
            out[m.group(3)] = members
    return out


def prototypes(text):
    return re.findall(r"P2_API\s+(P2_NODISCARD\s+)?([\w ]+?\**)\s*(p2_\w+)\s*\(([^)]*)\);", text)


def params(args):
    out = []
    for a in args.split(","):
        a = " ".join(a.split())
        if a == "void":
            continue
        m = re.fullmatch(r"(const\s+)?([\w ]+?)\s*(\*?)\s*(\w+)\s*(?:\[(\d*)\])?", a)
        if not m:
            raise RuleError(f"cannot read parameter '{a}'")
        out.append(dict(const=bool(m.group(1)), typ=m.group(2), ptr=bool(m.group(3)) or m.group(5) is not None,
                        name=m.group(4), k=int(m.group(5)) if m.group(5) else 1))
    return out


def type_table(struct_defs):
    """C definitions of fz_type for every value type and struct."""
    lines = []
    for t, (kind, per) in VALUES.items():
        ident = t.replace(" ", "_")
        lines.append(f"static const fz_field F_{ident}[] = {{{{0, FZ_F_{kind}, {per}}}}};")
        lines.append(f"static const fz_type T_{ident} = {{\"{t}\", sizeof({t}), F_{ident}, 1, NULL}};")
    for s, members in struct_defs.items():
        fields, why = [], None
        for typ, name, count, ptr in members:
            if ptr:  # a pointer member is the rule's to fill (checks see the values)
                if s not in STRUCT_RULES:
                    why = (f"struct {s}: member '{name}' is a pointer: add a rule for "
                           f"{s} to STRUCT_RULES in tests/fuzz/gen_harness.py")
                continue
            if typ == "size_t" and name == "size":
                fields.append(f"{{offsetof({s}, size), FZ_F_SIZE, 1}}")
                continue
            if typ not in VALUES:
                why = f"struct {s}: member '{name}' has type {typ}: no rule"
                continue
            kind, per = VALUES[typ]
            fields.append(f"{{offsetof({s}, {name}), FZ_F_{kind}, {per * count}}}")
        if why:
            BAD_STRUCTS[s] = why
            continue
        fill = "NULL"
        lines.append(f"static const fz_field F_{s}[] = {{{', '.join(fields) or '{0, FZ_F_B, 0}'}}};")
        if s in STRUCT_RULES:
            lines.append(f"static const fz_type T_{s};")
            lines.append(f"static void fill_{s}(void *p, fz_in *in, size_t n)\n{{\n"
                         f"    {s} *v = p;\n    (void)n;\n{STRUCT_RULES[s]}\n}}")
            fill = f"fill_{s}"
        lines.append(f"static const fz_type T_{s} = {{\"{s}\", sizeof({s}), F_{s}, "
                     f"{len(fields)}, {fill}}};")
    return lines


def describe(fname, ps, struct_defs):
    """The fz_param initialisers of one function, and its call expression."""
    names = [p["name"] for p in ps]
    rows, args = [], []
    for i, p in enumerate(ps):
        n, t = p["name"], p["typ"]
        if not p["ptr"]:
            if t == "double":
                kind, cast = ("FZ_TOL" if n == "tol" else "FZ_DOUBLE"), "d"
            elif t == "size_t" and n == "work_size":
                kind, cast = "FZ_WORKSIZE", "z"
            elif t == "size_t":  # n, np, nl count arrays; any other is a size
                kind, cast = "FZ_COUNT", "z"
            elif t in ("int", "unsigned"):
                kind, cast = "FZ_INT", "i"
            else:
                raise RuleError(f"{fname}: scalar '{t} {n}' has no rule")
            rows.append(f"{{\"{n}\", {kind}, NULL, 0, -1, 0, -1}}")
            args.append(f"s[{i}].{cast}" if cast != "i" or t == "int" else f"(unsigned)s[{i}].i")
            continue
        if t == "void" and n == "work":
            if "work_size" not in names:
                raise RuleError(f"{fname}: 'void *work' without 'size_t work_size'")
            rows.append(f"{{\"{n}\", FZ_WORK, NULL, 0, {names.index('work_size')}, 0, -1}}")
            args.append(f"s[{i}].p")
            continue
        if t == "char" and p["const"] and p["k"] == 1:  # a name, a C string
            rows.append(f"{{\"{n}\", FZ_NAME, NULL, 0, -1, 0, -1}}")
            args.append(f"s[{i}].p")
            continue
        if t in BAD_STRUCTS:
            raise RuleError(f"{fname}: {BAD_STRUCTS[t]}")
        if t not in VALUES and t not in struct_defs:
            raise RuleError(f"{fname}: parameter '{t} *{n}' has no rule")
        tid = "T_" + t.replace(" ", "_")
        per_table = PER_POINT_P1 if fname.startswith("p2_p1_") else \
            PER_POINT_LINES if fname.endswith("_lines") else PER_POINT
        per_table = dict(per_table, **PER_FUNCTION.get(fname, {}))
        count, per = -1, p["k"]
        counted = (t in ("double", "unsigned char") or (t == "int" and n in INT_COUNTED)) \
            and p["k"] == 1 and n in per_table
        kidx = next((j for j, q in enumerate(ps) if q["name"] == "k" and not q["ptr"]
                     and q["typ"] == "size_t"), None)
        if counted and "4pt" in fname and n in ("src", "dst"):
            counted, per4 = False, 8
        else:
            per4 = None
        if counted and not any(c in names for c in COUNTS):
            raise RuleError(f"{fname}: '{t} *{n}' is an array of points with no size_t n: "
                            "give its length in the header ({n}[k])")
        if counted:
            cname = next((v for s, v in COUNT_OF.items() if n.endswith(s) and v in names), "n")
            if cname not in names:
                raise RuleError(f"{fname}: counted array '{n}' but no size_t {cname}")
            count, per = names.index(cname), per_table[n]
            if per is None:
                per = next((per_table[q["name"]] for q in ps if q["const"] and q["ptr"]
                            and q["name"] in per_table and per_table[q["name"]]), None)
                if per is None:
                    raise RuleError(f"{fname}: '{n}' is shaped as an input, but it has none")
        if per4:
            per = per4
        count2 = -1
        if kidx is not None and n not in WHOLE_CALL:  # one per item of the batch
            if count < 0:
                count = kidx
            else:
                count2 = kidx
        kind = "FZ_IN" if p["const"] else "FZ_OUT"
        opt = 1 if n in OPTIONAL else 0
        rows.append(f"{{\"{n}\", {kind}, &{tid}, {per}, {count}, {opt}, {count2}}}")
        args.append(f"s[{i}].p")
    return rows, args


def generate(root):
    header = root / "include" / "p2geom.h"
    text = cdef(header)
    struct_defs = structs(text)
    exported = set(re.findall(r"^\s+(p2_\w+);", (root / "src" / "libp2geom.map").read_text(), re.M))
    promised = docs.documented(root / "man" / "man3")
    out = ["/* Generated by tests/fuzz/gen_harness.py from include/p2geom.h and the",
           " * man pages: do not edit. */", "#include <stddef.h>", "#include \"fuzz_engine.h\"", "",
           "#if defined(__GNUC__)",
           "#pragma GCC diagnostic ignored \"-Wunused-const-variable\"",
           "#pragma GCC diagnostic ignored \"-Wunused-variable\"",
           "#endif"]
    out += type_table(struct_defs)
    entries, problems = [], []
    for nodiscard, ret, fname, args in prototypes(text):
        if fname not in exported:
            problems.append(f"{fname}: declared but not in src/libp2geom.map")
            continue
        try:
            ps = params(args)
            rows, call_args = describe(fname, ps, struct_defs)
        except RuleError as e:
            problems.append(str(e))
            continue
        ret = " ".join(ret.split())
        if ret == "int" and nodiscard:
            codes = promised.get(fname)
            if codes is None:
                problems.append(f"{fname}: no man page names it")
                continue
            mask = " | ".join(f"FZ_CODE({c})" for c in sorted(codes)) or "0"
            body = f"return {fname}({', '.join(call_args)});"
            rk = "FZ_RET_STATUS"
        elif ret == "const char *" or ret == "const char*":
            # NULL allowed where RETURN VALUES says so (and not "non-NULL")
            ret_sec = re.search(r"^\.Sh RETURN VALUES\n(.*?)(?=^\.Sh |\Z)",
                                page_text(root, fname), re.M | re.S)
            ret_sec = ret_sec.group(1) if ret_sec else ""
            nullable = "Dv NULL" in ret_sec and "non-NULL" not in ret_sec
            mask, rk = "0", "FZ_RET_STRING_OR_NULL" if nullable else "FZ_RET_STRING"
            body = f"return {fname}({', '.join(call_args)}) ? 0 : 1;"
        else:
            problems.append(f"{fname}: return type '{ret}' has no rule")
            continue
        out.append(f"static const fz_param P_{fname}[] = {{\n    " +
                   (",\n    ".join(rows) or "{NULL, FZ_INT, NULL, 0, -1, 0, -1}") + "\n};")
        out.append(f"static int C_{fname}(const fz_slot *s)\n{{\n    (void)s;\n    {body}\n}}")
        page = page_text(root, fname)
        alias_ok = 0 if re.search(r"must not be the same object", page) else 1
        nan_ok = 1 if re.search(r"set\s+to\s+NaN", page) else 0
        entries.append(f"    {{\"{fname}\", P_{fname}, {len(rows)}, {mask}, {rk}, {alias_ok}, "
                       f"{nan_ok}, C_{fname}}},")
    missing = exported - {e.split('"')[1] for e in entries}
    for m in sorted(missing):
        if not any(p.startswith(m + ":") for p in problems):
            problems.append(f"{m}: in the map but not declared in the header")
    out.append("const fz_func fz_funcs[] = {")
    out += entries
    out.append("};")
    out.append("const size_t fz_nfuncs = sizeof fz_funcs / sizeof fz_funcs[0];")
    return "\n".join(out) + "\n", problems, len(entries)


def page_text(root, fname):
    page = root / "man" / "man3" / f"{fname}.3"
    if not page.exists():
        return ""
    text = page.read_text()
    m = re.match(r"\.so\s+(\S+)", text)
    return (root / "man" / m.group(1)).read_text() if m else text


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source-root", required=True, type=pathlib.Path)
    ap.add_argument("--output", type=pathlib.Path)
    ap.add_argument("--check", action="store_true", help="only report functions without a rule")
    ap.add_argument("--depfile", type=pathlib.Path, help="write the files read, for the build")
    a = ap.parse_args()
    try:
        code, problems, count = generate(a.source_root)
    except RuleError as e:
        code, problems, count = "", [str(e)], 0
    for p in problems:
        print(f"fuzz rules: {p}", file=sys.stderr)
    if a.output and not problems:
        a.output.write_text(code)
    if a.output and a.depfile:
        root = a.source_root.resolve()
        read = [root / "include" / "p2geom.h", root / "src" / "libp2geom.map",
                HERE.parent / "check_errors_documented.py"]
        read += sorted((root / "man" / "man3").glob("*.3"))
        a.depfile.write_text(f"{a.output}: " + " ".join(str(p) for p in read) + "\n")
    print(f"{count} functions in the fuzz table, {len(problems)} without a rule")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
