"""Every reference to the book in man/, docs/ and the code names it:
"HZ (2.16)", "HZ example 2.12", "HZ table 2.1", "HZ §2.7", "HZ result 2.13".

HZ is R. Hartley and A. Zisserman, Multiple View Geometry in Computer
Vision, 2nd ed., Cambridge University Press, 2004 (p2geom(3), STANDARDS).
A bare "(2.16)", "example 2.12" or "section 2.3" is an error.  A list that
starts with HZ carries it on ("HZ (2.16) and (2.17)", "HZ sections 2.2 to
2.5", "HZ results 2.13, 2.14").

What this cannot judge it leaves alone: a parenthesised number that is a
value (chapter 0, or an argument as in f(2.5)), a number cited with another
work's name right before it ("Fischler and Bolles (1981)" has no dot; "LSD
§2.1" and "MaSKS §5.3.3" are those works' sections, OTHER_WORKS), and a
line marked `hz-check: not a reference` (in a roff comment on the line
before, or on the line itself in any other file).  Binary files are skipped.
Every page's .Os line names the project's current MAJOR.MINOR.

In the code (src/, include/, tools/, bindings/python/, tests/, bench/,
examples/) only the comments and docstrings are judged: C comments in .c, .h, .cpp
and .def files, and comments and docstrings in .py files (and # comments
in shell scripts and meson.build files).  A number in code, or in a
string that is no docstring, is a value.
"""
import argparse
import pathlib
import re
import sys

KEYWORDS = ("example", "table", "section", "result", "algorithm", "definition",
            "figure", "chapter", "appendix", "equation")
NUM = r"\d{1,2}(?:\.\d{1,2}){1,3}"
# one reference: (2.16) | example 2.12 | §2.7 (section sign, or roff's \(sc)
REF = re.compile(
    r"(?P<eq>(?<![\w\]\)])\((?P<eqn>" + NUM + r")\))"
    r"|(?P<kw>\b(?:" + "|".join(KEYWORDS) + r")s?\s+(?P<kwn>" + NUM + r"))"
    r"|(?P<sec>§\s*(?P<secn>\d{1,2}(?:\.\d{1,2}){0,3}))",
    re.IGNORECASE)
CITED = re.compile(r"\bHZ\s*$")
# other works a number may be cited by, each named in full where it is cited:
# LSD, Grompone von Gioi, Jakubowicz, Morel and Randall, "LSD: a Line Segment
# Detector", IPOL 2012; MaSKS, Ma, Soatto, Kosecka and Sastry, An Invitation
# to 3-D Vision, Springer 2004
OTHER_WORKS = ("LSD", "MaSKS")
CITED_OTHER = re.compile(r"\b(?:" + "|".join(OTHER_WORKS) + r")\s*$")
# between two references of one list: ", " "and" "or" "to" "–" "; " and an
# optional keyword again ("HZ (2.16) and example 2.12")
LIST_GLUE = re.compile(r"^\s*(?:,|;|and|or|to|-|–|,\s*and|,\s*or)\s*$", re.IGNORECASE)
MARK = "hz-check: not a reference"
TEXT_SUFFIXES = {".1", ".3", ".md", ".html", ".htm", ".txt", ".py", ".c", ".h",
                 ".sh", ".css", ".build", ".in", ".cmake"}


def roff_text(source):
    """The lines of a roff page as text: comments dropped, macro names
    dropped, the few escapes that matter translated.  Each item is
    (line number, text)."""
    out, skip_next = [], False
    for no, line in enumerate(source.splitlines(), 1):
        if line.startswith('.\\"') or line.startswith("'\\\""):
            skip_next = MARK in line
            continue
        if skip_next or MARK in line:
            skip_next = False
            continue
        text = line.replace("\\(sc", "§").replace("\\[sc]", "§").replace("\\&", "") \
                   .replace("\\-", "-").replace("\\(en", "–").replace("\\e", "\\")
        if text.startswith("."):
            words = text[1:].split()
            # the macro, and the callable macros after it (.Pq Xr ...)
            words = [w for i, w in enumerate(words)
                     if not (i == 0 or re.fullmatch(r"[A-Z][a-z][a-z]?", w))]
            text = " ".join(words)
        out.append((no, text))
    return out


def c_comments(source):
    """The comments of a C source as text, one item per line (line number,
    text of that line's comments).  A line with no comment is a break, so a
    citation never carries over code; string and character literals are
    skipped, so "/*" in a string opens nothing."""
    out, i, n, no = [], 0, len(source), 1
    line_text, in_comment = [], None   # None, "block" or "line"
    def flush():
        text = " ".join(line_text).strip()
        out.append((no, text if text and MARK not in text else BREAK))
        line_text.clear()
    buf = []
    while i < n:
        c = source[i]
        if in_comment is None:
            if source.startswith("/*", i):
                in_comment, i = "block", i + 2
                continue
            if source.startswith("//", i):
                in_comment, i = "line", i + 2
                continue
            if c in "\"'":
                j = i + 1
                while j < n and source[j] != c and source[j] != "\n":
                    j += 2 if source[j] == "\\" else 1
                i = j + 1
                continue
            if c == "\n":
                flush()
                no += 1
            i += 1
            continue
        if in_comment == "block" and source.startswith("*/", i):
            line_text.append("".join(buf).lstrip(" *"))
            buf.clear()
            in_comment, i = None, i + 2
            continue
        if c == "\n":
            line_text.append("".join(buf).lstrip(" *"))
            buf.clear()
            if in_comment == "line":
                in_comment = None
            flush()
            no += 1
        else:
            buf.append(c)
        i += 1
    if buf:
        line_text.append("".join(buf))
    flush()
    return out


def py_comments(source):
    """The comments and docstrings of a Python source, one item per line;
    a line with neither is a break."""
    import ast
    import io
    import tokenize
    texts = {}
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return hash_comments(source)
    lines = source.splitlines()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef,
                             ast.AsyncFunctionDef)) and node.body:
            first = node.body[0]
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) \
                    and isinstance(first.value.value, str):
                for no in range(first.lineno, first.end_lineno + 1):
                    texts.setdefault(no, []).append(lines[no - 1])
    for tok in tokenize.generate_tokens(io.StringIO(source).readline):
        if tok.type == tokenize.COMMENT:
            texts.setdefault(tok.start[0], []).append(tok.string[1:])
    out = []
    for no in range(1, len(lines) + 1):
        text = " ".join(texts.get(no, [])).strip()
        out.append((no, text if text and MARK not in text else BREAK))
    return out


def hash_comments(source):
    """The # comments of a shell script or meson.build (a # inside quotes
    is not one)."""
    out = []
    for no, line in enumerate(source.splitlines(), 1):
        m = re.match(r"""^(?:[^'"#]|'[^']*'|"[^"]*")*#(.*)$""", line)
        text = m.group(1).strip() if m else ""
        out.append((no, text if text and MARK not in text else BREAK))
    return out


C_SUFFIXES = {".c", ".h", ".cpp", ".def"}
HASH_SUFFIXES = {".sh"}
CODE_DIRS = ("src", "include", "tools", "bindings/python", "tests", "bench", "examples")
# its docstring and its samples show the bare forms on purpose
SELF = "tests/check_citations.py"
# a line that is no text breaks a list and a citation ("HZ" then code)
BREAK = "\u00b6"
# files whose bare references wait for changes made elsewhere to land: they
# are listed, not failed, and a listed file that has become clean is a
# problem (take it off the list)
PENDING = set()


def code_text(path, source):
    """The judged text of a source file of the code, or None if it is none."""
    if path.suffix in C_SUFFIXES:
        return c_comments(source)
    if path.suffix == ".py":
        return py_comments(source)
    if path.suffix in HASH_SUFFIXES or path.name == "meson.build":
        return hash_comments(source)
    return None


def plain_text(source):
    return [(no, line) for no, line in enumerate(source.splitlines(), 1)
            if MARK not in line]


def violations(lines):
    """(line number, excerpt) of each bare reference.  The lines are joined
    with spaces so that "HZ" at the end of one line cites the start of the
    next."""
    text, starts = "", []
    for no, line in lines:
        starts.append((len(text), no))
        text += line + " "
    found, last_cited_end = [], None
    for m in REF.finditer(text):
        if m.group("eq"):
            chapter = int(m.group("eqn").split(".")[0])
            if chapter == 0:   # (0.5): a value, not an equation
                continue
        before = text[:m.start()]
        ok = bool(CITED.search(before) or CITED_OTHER.search(before))
        if not ok and last_cited_end is not None:
            ok = bool(LIST_GLUE.match(text[last_cited_end:m.start()]))
        if ok:
            last_cited_end = m.end()
            continue
        last_cited_end = None
        no = max(n for start, n in starts if start <= m.start())
        found.append((no, text[max(0, m.start() - 30):m.end() + 10].strip()))
    return found


def os_version_problems(path, source, version):
    for no, line in enumerate(source.splitlines(), 1):
        if line.startswith(".Os"):
            m = re.match(r"\.Os\s+p2geom\s+(\d+\.\d+)\s*$", line)
            if not m or m.group(1) != version:
                yield no, f"{line!r}: the pages say `.Os p2geom {version}`"


# the rule on samples: each bare one is found, each cited or unjudgeable one is not
BARE = ["the elation of (2.16), which", "see example 2.12.", "Example 2.15:",
        "table 2.1 gives", "sections 2.2 to 2.5 of", "\\(sc2.7", "§ 2.7.1",
        "HZ (2.16) and then later, much later, (2.17)", "as (2.4.1)",
        "result 2.13", "figures 2.3 and 2.4", "the LSD method (\\(sc2.1)"]
CITED_OK = ["the elation of HZ (2.16), which", "HZ example 2.12.", "HZ example 2.15:",
            "HZ table 2.1 gives", "HZ \\(sc2.2 to \\(sc2.5 of", "HZ §2.7",
            "HZ (2.16) and (2.17)", "(HZ \\(sc2.4.1)", "HZ results 2.13, 2.14",
            "HZ\nexample 2.12", "f(2.5) and sqrt(2.0)", "a weight (0.5)",
            "version 1.2.0", "P2GEOM_1.2", "Fischler and Bolles' RANSAC (1981)",
            "HZ (2.16) or HZ example 2.12; HZ table 2.1", "LSD \\(sc2.2, \\(sc2.3",
            "MaSKS \\(sc5.3.3", "(since 1.2)"]


# in code: (sample, bare references expected) of a C and a Python source
CODE_SAMPLES = [
    ("a.c", "/* the elation of (2.16) */\nx = f(2.16);\n", 1),
    ("a.c", "/* HZ (2.16) */\ny = 0.5 * (1.5);\nputs(\"/* (2.4) */\");\n", 0),
    ("a.c", "/* cited by HZ\n * (2.16) and (2.17) */\n", 0),
    ("a.c", "/* by HZ */\nint a;\n/* (2.16) */\n", 1),
    ("a.c", "// see example 2.12\nchar c = '\"'; /* HZ table 2.1 */\n", 1),
    ("a.py", '"""HZ (2.16), then example 2.12."""\nx = g(2.16)  # HZ §4.7\n'
             's = "(2.4)"\n', 1),
    ("a.py", "def f():\n    \"\"\"The DLT, HZ algorithm 4.2.\"\"\"\n    return (4.2)\n", 0),
    ("a.py", "# bare §8.8\n", 1),
    ("a.sh", "echo '# (2.16)'  # HZ (2.17)\n# (2.18)\n", 1),
]


def self_test():
    bad = 0
    for name, source, want in CODE_SAMPLES:
        got = len(violations(code_text(pathlib.Path(name), source)))
        if got != want:
            print(f"self-test: {source!r} has {want} bare references, {got} were found")
            bad += 1
    for text in BARE:
        if not violations(roff_text(text)):
            print(f"self-test: {text!r} is bare but was not found")
            bad += 1
    for text in CITED_OK:
        found = violations(roff_text(text))
        if found:
            print(f"self-test: {text!r} is cited or no reference, but was found: {found}")
            bad += 1
    print(f"self-test: {len(BARE) + len(CITED_OK) + len(CODE_SAMPLES) - bad} passed, {bad} failed")
    return 1 if bad else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    ap.add_argument("--source-root", required=True)
    ap.add_argument("--version", required=True, help="the project's version, X.Y.Z")
    ap.add_argument("paths", nargs="*",
                    help="files to check (default: man/, docs/ and the code)")
    a = ap.parse_args()
    root = pathlib.Path(a.source_root)
    version = ".".join(a.version.split(".")[:2])
    if a.paths:
        files = [pathlib.Path(p) for p in a.paths]
    else:
        files = sorted(p for d in ("man", "docs") for p in (root / d).rglob("*")
                       if p.is_file() and p.suffix in TEXT_SUFFIXES)
        files += sorted(p for d in CODE_DIRS for p in (root / d).rglob("*")
                        if p.is_file() and code_text(p, "") is not None
                        and p.resolve() != (root / SELF).resolve()
                        and "fuzz/corpus" not in p.as_posix())
    bad = checked = refs = 0
    for path in files:
        try:
            source = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue  # not text: nothing to judge
        checked += 1
        is_roff = path.suffix in (".1", ".3") or source.startswith(".Dd")
        if is_roff and source.startswith(".so "):
            continue  # an alias page: its target is checked
        rel = path.resolve().as_posix()
        in_code = any(rel.startswith((root.resolve() / d).as_posix() + "/") for d in CODE_DIRS)
        code = code_text(path, source) if in_code else None
        lines = roff_text(source) if is_roff else code if code is not None \
            else plain_text(source)
        refs += len(re.findall(r"\bHZ\b", " ".join(t for _, t in lines)))
        found = violations(lines)
        rel = path.resolve().relative_to(root.resolve()).as_posix() \
            if path.resolve().is_relative_to(root.resolve()) else None
        if rel in PENDING:
            for no, excerpt in found:
                print(f"{path}:{no}: pending, a bare reference: {excerpt!r}")
            if not found:
                print(f"{path}: no bare reference left, take it off PENDING")
                bad += 1
            found = []
        for no, excerpt in found:
            print(f"{path}:{no}: a bare reference, write it as HZ ...: {excerpt!r}")
            bad += 1
        if is_roff:
            for no, msg in os_version_problems(path, source, version):
                print(f"{path}:{no}: {msg}")
                bad += 1
    if checked == 0:
        print("no files found to check")
        return 1
    print(f"{checked} files checked, {refs} HZ citations, {bad} problems")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
