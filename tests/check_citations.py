"""Every reference to the book in man/ and docs/ names it: "HZ (2.16)",
"HZ example 2.12", "HZ table 2.1", "HZ §2.7", "HZ result 2.13".

HZ is R. Hartley and A. Zisserman, Multiple View Geometry in Computer
Vision, 2nd ed., Cambridge University Press, 2004 (p2geom(3), STANDARDS).
A bare "(2.16)", "example 2.12" or "section 2.3" is an error.  A list that
starts with HZ carries it on ("HZ (2.16) and (2.17)", "HZ sections 2.2 to
2.5", "HZ results 2.13, 2.14").

What this cannot judge it leaves alone: a parenthesised number that is a
value (chapter 0, or an argument as in f(2.5)), a number cited with another
work's name right before it ("Fischler and Bolles (1981)" has no dot), and a
line marked `hz-check: not a reference` (in a roff comment on the line
before, or on the line itself in any other file).  Binary files are skipped.
Every page's .Os line names the project's current MAJOR.MINOR.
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
        ok = bool(CITED.search(before))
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
        "result 2.13", "figures 2.3 and 2.4"]
CITED_OK = ["the elation of HZ (2.16), which", "HZ example 2.12.", "HZ example 2.15:",
            "HZ table 2.1 gives", "HZ \\(sc2.2 to \\(sc2.5 of", "HZ §2.7",
            "HZ (2.16) and (2.17)", "(HZ \\(sc2.4.1)", "HZ results 2.13, 2.14",
            "HZ\nexample 2.12", "f(2.5) and sqrt(2.0)", "a weight (0.5)",
            "version 1.2.0", "P2GEOM_1.2", "Fischler and Bolles' RANSAC (1981)",
            "HZ (2.16) or HZ example 2.12; HZ table 2.1"]


def self_test():
    bad = 0
    for text in BARE:
        if not violations(roff_text(text)):
            print(f"self-test: {text!r} is bare but was not found")
            bad += 1
    for text in CITED_OK:
        found = violations(roff_text(text))
        if found:
            print(f"self-test: {text!r} is cited or no reference, but was found: {found}")
            bad += 1
    print(f"self-test: {len(BARE) + len(CITED_OK) - bad} passed, {bad} failed")
    return 1 if bad else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    ap.add_argument("--source-root", required=True)
    ap.add_argument("--version", required=True, help="the project's version, X.Y.Z")
    ap.add_argument("paths", nargs="*", help="files to check (default: man/ and docs/)")
    a = ap.parse_args()
    root = pathlib.Path(a.source_root)
    version = ".".join(a.version.split(".")[:2])
    if a.paths:
        files = [pathlib.Path(p) for p in a.paths]
    else:
        files = sorted(p for d in ("man", "docs") for p in (root / d).rglob("*")
                       if p.is_file() and p.suffix in TEXT_SUFFIXES)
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
        lines = roff_text(source) if is_roff else plain_text(source)
        refs += len(re.findall(r"\bHZ\b", " ".join(t for _, t in lines)))
        for no, excerpt in violations(lines):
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
