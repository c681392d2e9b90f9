"""Every error code a man page promises is asserted by a C test, and every
code a C test asserts is promised by the man page.

For each function exported by src/libp2geom.map:

  * the codes of the ERRORS section of the page that names it in a .Nm
    line (the items `.It Bq Er P2_E...`; a page shared by several
    functions promises its codes to each of them unless an item is scoped,
    see below);
  * the codes asserted on a call of that function in the suites the runner
    runs (tests/suites.def), inside a test of a CU_TestInfo table or a
    function it calls: the
    first argument of T_STATUS, CU_ASSERT_EQUAL or CU_ASSERT_EQUAL_FATAL
    is a call of the function (directly, through a function-like macro
    `#define X(...) p2_name(__VA_ARGS__)`, or through a function pointer
    initialised from it in the same file), and the second argument is the
    code; `CU_ASSERT(p2_name(...) == P2_E...)` counts too.

A documented code that no test asserts is a hole (unless it is in
EXCEPTIONS below with its reason); an asserted code the page does not
document is a documentation bug. An exception that is no longer needed is
reported too, so that the list cannot go stale.

Scoping in a shared page: an item whose text begins with the names of some
of the page's functions followed by a colon, as in

    .It Bq Er P2_EIDEAL
    .Fn p2_point_normalize :
    ... why ...
    .Fn p2_line_normalize :
    ... why ...

(the first list may follow a line `For`)
applies only to the functions named in such colon-ended lists (a list may
be several `.Fn` lines, `.Fn p2_a ,` then `.Fn p2_b :`). Any other item
applies to every function of the page.
"""
import argparse
import pathlib
import re
import sys

CODES = ("P2_EINVAL", "P2_ENONFINITE", "P2_EDEGENERATE", "P2_EIDEAL",
         "P2_ENOCONV", "P2_ENOMEM", "P2_ERANGE")

# (function, code): why no CUnit test can assert it
_LAPACK = ("LAPACK's dgesvd reports info > 0 (its QR iteration did not "
           "converge), which no finite input we can build provokes; the "
           "mapping is one line of src/svd.c")
EXCEPTIONS = {
    ("p2_homography_dlt", "P2_ENOCONV"): _LAPACK,
    ("p2_homography_lines", "P2_ENOCONV"): _LAPACK,
    ("p2_homography_mixed", "P2_ENOCONV"): _LAPACK,
    ("p2_homography_estimate", "P2_ENOCONV"): _LAPACK,
    ("p2_p1_homography_dlt", "P2_ENOCONV"): _LAPACK,
    ("p2_dual_conic_from_orthogonal_lines", "P2_ENOCONV"): _LAPACK,
    ("p2_dual_conic_from_orthogonal_lines_affine", "P2_ENOCONV"): _LAPACK,
    ("p2_homography_motion", "P2_ENOCONV"): _LAPACK,
    ("p2_plane_pose", "P2_ENOCONV"): _LAPACK,
    ("p2_calibrate_from_homographies", "P2_ENOCONV"): _LAPACK,
    ("p2_calibrate_from_homographies", "P2_ENOMEM"):
        "the k homographies (and the points) are read and checked before "
        "the poses' workspace, a few kilobytes a view, is allocated: a "
        "failing allocation needs inputs of that size first",
    ("p2_homography_estimate", "P2_ENOMEM"):
        "the DLT reads all n points before the workspace is allocated, so a "
        "failing allocation needs arrays as large as the workspace itself; "
        "the same allocation is asserted through p2_homography_refine",
}


def strip_c_comments(text):
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def split_args(s):
    """Split the text of a macro's argument list at top-level commas."""
    args, depth, cur = [], 0, []
    for c in s:
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        if c == "," and depth == 0:
            args.append("".join(cur))
            cur = []
        else:
            cur.append(c)
    args.append("".join(cur))
    return [a.strip() for a in args]


def balanced(text, start):
    """Text from start (just after an opening parenthesis) to its match."""
    depth, i = 1, start
    while depth and i < len(text):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
        i += 1
    return text[start:i - 1]


def aliases(text):
    """Names in a test file that stand for one or more p2_ functions."""
    alias = {}
    for m in re.finditer(r"^\s*#\s*define\s+(\w+)\s*\([^)]*\)\s*(p2_\w+)\s*\(", text, re.M):
        alias.setdefault(m.group(1), set()).add(m.group(2))
    # int (*fit)(...) = cond ? p2_a : p2_b;
    for m in re.finditer(r"\(\s*\*\s*(\w+)\s*\)\s*\(", text):
        rest = text[m.end():]
        close = len(balanced(rest, 0)) + 1
        tail = rest[close:]
        eq = re.match(r"\s*=\s*([^;]*);", tail)
        if eq:
            names = set(re.findall(r"\bp2_\w+\b", eq.group(1)))
            if names:
                alias.setdefault(m.group(1), set()).update(names)
    return alias


def registered_suites(testdir):
    """The test files the runner runs: test_<name>.c for P2_SUITE(name) in
    tests/suites.def."""
    text = strip_c_comments((testdir / "suites.def").read_text())
    return [testdir / f"test_{n}.c" for n in re.findall(r"^P2_SUITE\((\w+)\)", text, re.M)]


def live_ranges(text):
    """The (start, end) spans of the function bodies a registered test
    reaches: the functions named in a CU_TestInfo table, and, transitively,
    the functions of the file they call.  An assertion elsewhere (a test
    function left out of the table, code under #if 0) does not count."""
    text = re.sub(r"^#if 0\b.*?^#endif", lambda m: " " * len(m.group(0)), text, flags=re.M | re.S)
    bodies = {}
    for m in re.finditer(r"^(?:static\s+)?(?:inline\s+)?[\w\s\*]*?\b(\w+)\s*\([^;{)]*\)\s*\{",
                         text, re.M):
        start = m.end()
        depth, i = 1, start
        while depth and i < len(text):
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
        bodies[m.group(1)] = (start, i)
    roots = set()
    for t in re.finditer(r"CU_TestInfo\s+\w+\s*\[\s*\]\s*=\s*\{(.*?)\};", text, re.S):
        roots |= set(re.findall(r"\{\s*\"(?:[^\"\\]|\\.)*\"\s*,\s*(\w+)\s*\}", t.group(1)))
    live, todo = set(), [r for r in roots if r in bodies]
    while todo:
        f = todo.pop()
        if f in live:
            continue
        live.add(f)
        a, b = bodies[f]
        for callee in re.findall(r"\b(\w+)\s*\(", text[a:b]):
            if callee in bodies and callee not in live:
                todo.append(callee)
    return [bodies[f] for f in live]


def asserted(testdir):
    """{function: {code: [file:line, ...]}} from the registered suites."""
    found = {}
    for path in registered_suites(testdir):
        text = strip_c_comments(path.read_text())
        alias = aliases(text)
        live = live_ranges(text)

        def callee(expr):
            m = re.match(r"\s*(\w+)\s*\(", expr)
            if not m:
                return set()
            name = m.group(1)
            if name.startswith("p2_"):
                return {name}
            return alias.get(name, set())

        def record(fns, code, pos):
            if not any(a <= pos < b for a, b in live):
                return
            where = f"{path.name}:{text.count(chr(10), 0, pos) + 1}"
            for fn in fns:
                found.setdefault(fn, {}).setdefault(code, []).append(where)

        for m in re.finditer(r"\b(T_STATUS|CU_ASSERT_EQUAL_FATAL|CU_ASSERT_EQUAL"
                             r"|CU_ASSERT_FATAL|CU_ASSERT)\s*\(", text):
            args = split_args(balanced(text, m.end()))
            if m.group(1) in ("CU_ASSERT", "CU_ASSERT_FATAL"):
                if len(args) == 1:
                    eq = re.match(r"(.*\))\s*==\s*(P2_E[A-Z]+)\s*$", args[0], re.S)
                    if eq:
                        record(callee(eq.group(1)), eq.group(2), m.start())
            elif len(args) == 2 and re.fullmatch(r"P2_E[A-Z]+", args[1]):
                record(callee(args[0]), args[1], m.start())
    return found


def name_list(lines, i):
    """The names of the `.Fn` lines from lines[i] on, and whether the list
    ends in a colon (a scope such as `.Fn p2_a ,` `.Fn p2_b :`)."""
    names = set()
    for line in lines[i:]:
        m = re.fullmatch(r"\.Fn (p2_\w+)( ,| :)?\s*", line)
        if not m:
            return names, False
        names.add(m.group(1))
        if m.group(2) == " :":
            return names, True
        if not m.group(2):
            return names, False
    return names, False


def page_errors(text, names):
    """{function: {codes}} promised by the ERRORS section of one page."""
    promised = {n: set() for n in names}
    sec = re.search(r"^\.Sh ERRORS\n(.*?)(?=^\.Sh |\Z)", text, re.M | re.S)
    if not sec:
        return promised
    items = re.split(r"^\.It Bq Er (P2_E[A-Z]+)\s*\n", sec.group(1), flags=re.M)
    for code, body in zip(items[1::2], items[2::2]):
        lines = body.splitlines()
        if lines and lines[0] == "For":
            lines = lines[1:]
        scope = set()
        if name_list(lines, 0)[1]:
            for i in range(len(lines)):
                names_here, scoped = name_list(lines, i)
                if scoped:
                    scope |= names_here
        targets = (scope & set(names)) or set(names)
        for n in targets:
            promised[n].add(code)
    return promised


def documented(mandir):
    promised = {}
    for page in sorted(mandir.glob("*.3")):
        text = page.read_text()
        if text.startswith(".so "):
            continue
        names = []
        for line in text.splitlines():
            if line.startswith(".Nm "):
                names += re.findall(r"\bp2_\w+", line)
        for n, codes in page_errors(text, names).items():
            promised.setdefault(n, set()).update(codes)
    return promised


def status_functions(header):
    """The exported functions that return a status (int): p2_strerror and
    the like return something else and have no error codes."""
    text = re.sub(r"/\*.*?\*/", "", header.read_text(), flags=re.S)
    return set(re.findall(r"\bP2_API\s+(?:P2_NODISCARD\s+)?int\s+(p2_\w+)\s*\(", text))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source-root", required=True, type=pathlib.Path)
    ap.add_argument("-v", "--verbose", action="store_true")
    a = ap.parse_args()
    root = a.source_root
    functions = re.findall(r"^\s+(p2_\w+);", (root / "src/libp2geom.map").read_text(), re.M)
    returns_status = status_functions(root / "include/p2geom.h")
    promised = documented(root / "man/man3")
    tested = asserted(root / "tests")

    problems, excused, pairs = [], [], 0
    for fn in functions:
        if fn not in returns_status:
            if fn in tested:
                problems.append(f"{fn}: does not return a status but a test asserts a code")
            continue
        doc = promised.get(fn)
        if doc is None:
            problems.append(f"{fn}: no man page names it")
            continue
        got = tested.get(fn, {})
        for code in CODES:
            if code in doc:
                pairs += 1
                why = EXCEPTIONS.get((fn, code))
                if code in got and why:
                    problems.append(f"{fn}: {code} is asserted ({got[code][0]}): "
                                    "drop its exception")
                elif code not in got and why:
                    excused.append(f"{fn}: {code} not asserted: {why}")
                elif code not in got:
                    problems.append(f"{fn}: {code} is in its ERRORS section but no "
                                    "C test asserts it")
                elif a.verbose:
                    print(f"ok {fn} {code} ({got[code][0]})")
            else:
                if code in got:
                    problems.append(f"{fn}: {code} is asserted ({got[code][0]}) but "
                                    "is not in its ERRORS section")
                if (fn, code) in EXCEPTIONS:
                    problems.append(f"{fn}: exception for {code}, which is not documented")

    for line in excused:
        print("excused:", line)
    for line in problems:
        print(line)
    print(f"{len(functions)} functions, {pairs} documented codes, "
          f"{len(excused)} excused, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
