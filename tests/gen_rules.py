#!/usr/bin/env python3
"""Write src/status_rules.c, the table of p2_status_rule(3), from the ERRORS
sections of man/man3/*.3: for each function and each code its page lists,
the entry's text as plain text (mdoc's macros rendered as mandoc renders
them in ASCII, the argument names as written).

    tests/gen_rules.py            # rewrite src/status_rules.c (after a page changes)
    tests/gen_rules.py --check    # exit 1 if the file is not what the pages give

The file is committed, so that a build from the sources alone (the Python
package's) needs no man pages; meson test runs --check.

A page shared by several functions gives an entry to each of them unless
the entry is scoped (check_errors_documented.py states the convention): an
entry whose text begins with a colon-ended list of `.Fn` names is split at
each such list, and each function takes the parts that name it.
"""
import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MANDIR = ROOT / "man" / "man3"
OUT = ROOT / "src" / "status_rules.c"

CODES = {"P2_EINVAL": -1, "P2_ENONFINITE": -2, "P2_EDEGENERATE": -3, "P2_EIDEAL": -4,
         "P2_ENOCONV": -5, "P2_ENOMEM": -6, "P2_ERANGE": -7}

# mdoc's delimiters: closing ones attach to the word before, opening ones to
# the word after
CLOSE = {".", ",", ";", ":", "?", "!", ")", "]"}
OPEN = {"(", "["}
ESCAPES = [(r"\-", "-"), (r"\(em", "--"), (r"\(en", "-"), (r"\(sc", "section "),
           (r"\(mu", "x"), (r"\(<=", "<="), (r"\(>=", ">="), (r"\(aq", "'"),
           (r"\(dq", '"'), (r"\e", "\\"), (r"\&", ""), (r"\ ", " "), (r"\|", "")]
# macros whose arguments are words as written
WORDS = {"Fa", "Dv", "Vt", "Va", "Ar", "Cm", "Li", "Er", "Em", "Sy", "Ev", "Pa", "Ic",
         "Sx", "Nm", "Ft", "Ev", "Fl", "St", "An", "Lk", "Mt", "Ms", "Tn"}
# macros that enclose their arguments
ENCLOSE = {"Pq": ("(", ")"), "Bq": ("[", "]"), "Dq": ('"', '"'), "Sq": ("'", "'"),
           "Ql": ("'", "'"), "Qq": ('"', '"'), "Brq": ("{", "}")}


def unescape(s):
    for a, b in ESCAPES:
        s = s.replace(a, b)
    return s


def tokens(line):
    """The arguments of an mdoc line, quoted ones kept whole."""
    return [t[1:-1] if t.startswith('"') else t for t in re.findall(r'"[^"]*"|\S+', line)]


class Text:
    """Words joined as mandoc joins them: a space between words, none
    before a closing delimiter, after an opening one, or where .Ns says."""

    def __init__(self):
        self.out = ""
        self.glue = True

    def word(self, w):
        if not w:
            return
        if self.out and not self.glue and w not in CLOSE:
            self.out += " "
        self.out += w
        self.glue = w in OPEN

    def nospace(self):
        self.glue = True


def render_args(args, text):
    """One macro line's arguments (macro names inside it called too)."""
    i = 0
    while i < len(args):
        a = args[i]
        if a == "Ns":
            text.nospace()
        elif a == "Xr" and i + 2 < len(args):
            text.word(f"{args[i + 1]}({args[i + 2]})")
            i += 2
        elif a == "Fn" and i + 1 < len(args):
            text.word(f"{args[i + 1]}()")
            i += 1
        elif a in ENCLOSE:
            o, c = ENCLOSE[a]
            rest = Text()
            j = i + 1
            tail = []
            while j < len(args) and args[j] not in ENCLOSE:
                j += 1
            inner = args[i + 1:j]
            # trailing closing delimiters stay outside the enclosure
            while inner and inner[-1] in CLOSE:
                tail.insert(0, inner.pop())
            render_args(inner, rest)
            text.word(o)
            text.nospace()
            text.word(rest.out)
            text.nospace()
            text.word(c)
            text.glue = False
            for t in tail:
                text.word(t)
            i = j
            continue
        elif a in WORDS or a in ("No", "Fo", "Fc", "Po", "Pc", "Op", "Oo", "Oc"):
            if a == "Po":
                text.word("(")
            elif a == "Pc":
                text.word(")")
        else:
            text.word(unescape(a))
        i += 1


def render(lines):
    text = Text()
    for line in lines:
        if line.startswith(".\\\"") or line.startswith("'\\\""):
            continue
        if line.startswith("."):
            parts = tokens(line[1:])
            if not parts:
                continue
            m = parts[0]
            if m in ("Bl", "El", "Bd", "Ed", "Pp", "Lp", "Sh", "Ss"):
                continue
            if m == "It":
                render_args(parts[1:], text)
                continue
            if m == "Fn" and len(parts) > 1:
                text.word(f"{parts[1]}()")
                for t in parts[2:]:
                    text.word(unescape(t))
                continue
            render_args(parts if m in ("Xr", "Ns") or m in ENCLOSE else
                        (parts[1:] if m in WORDS or m == "Fa" else parts[1:]), text)
            if m in ("Xr",) or m in ENCLOSE:
                pass
        else:
            for w in tokens(unescape(line)):
                text.word(w)
    return re.sub(r"\s+", " ", text.out).strip()


def name_list(lines, i):
    """The names of the `.Fn` lines from lines[i] on, the index after
    them, and whether the list ends in a colon."""
    names = []
    j = i
    while j < len(lines):
        m = re.fullmatch(r"\.Fn (p2_\w+)( ,| :)?\s*", lines[j])
        if not m:
            return names, j, False
        names.append(m.group(1))
        j += 1
        if m.group(2) == " :":
            return names, j, True
        if not m.group(2):
            return names, j, False
    return names, j, False


def sentence(s, lines):
    """s as a sentence: a capital first letter unless it begins with a name
    (an argument, a constant: the first line of its source is a macro),
    which keeps its case, and a full stop."""
    s = s.strip().rstrip(";,").strip()
    if not s:
        return s
    first = next((x for x in lines if x.strip()), "")
    if not re.match(r"\.(Fa|Dv|Fn|Va|Vt|Ar|Cm|Li|Ev|Xr)\b", first):
        s = s[0].upper() + s[1:]
    return s if s.endswith((".", "?", "!")) else s + "."


def entry_rules(body, names):
    """{function: text} of one ERRORS entry of a page naming `names`."""
    lines = body.splitlines()
    lead = []
    if lines and lines[0] == "For":
        lines = lines[1:]
        lead = []
    if not name_list(lines, 0)[2]:
        text = sentence(render(lines), lines)
        return {n: text for n in names}
    parts = {}
    i = 0
    scope = []
    chunk = []
    while i < len(lines):
        found, j, scoped = name_list(lines, i)
        if scoped:
            if scope:
                for n in scope:
                    parts.setdefault(n, []).append((render(chunk), chunk))
            scope, chunk = found, []
            i = j
            continue
        chunk.append(lines[i])
        i += 1
    for n in scope:
        parts.setdefault(n, []).append((render(chunk), chunk))
    del lead
    return {n: sentence("; ".join(p.rstrip(" ;,.") for p, _ in parts[n]), parts[n][0][1])
            for n in names if n in parts}


def page_rules(text):
    names = []
    for line in text.splitlines():
        if line.startswith(".Nm "):
            names += re.findall(r"\bp2_\w+", line)
    rules = {}
    sec = re.search(r"^\.Sh ERRORS\n(.*?)(?=^\.Sh |\Z)", text, re.M | re.S)
    if not sec:
        return rules
    items = re.split(r"^\.It Bq Er (P2_E[A-Z]+)\s*\n", sec.group(1), flags=re.M)
    for code, body in zip(items[1::2], items[2::2]):
        body = re.sub(r"^\.El\s*$", "", body, flags=re.M)
        for n, t in entry_rules(body, names).items():
            rules[(n, CODES[code])] = t
    return rules


def table():
    rules = {}
    for page in sorted(MANDIR.glob("*.3")):
        text = page.read_text()
        if text.startswith(".so "):
            continue
        rules.update(page_rules(text))
    return rules


def c_string(s):
    s = s.replace("\\", "\\\\").replace('"', '\\"')
    # lines of at most 100 columns: split at spaces
    pieces, cur = [], ""
    for w in s.split(" "):
        if cur and len(cur) + len(w) + 1 > 80:
            pieces.append(cur + " ")
            cur = w
        else:
            cur = f"{cur} {w}" if cur else w
    pieces.append(cur)
    return "\n".join(f'     "{p}"' for p in pieces)


def source(rules):
    keys = sorted(rules, key=lambda k: (k[0].encode(), -k[1]))
    out = ["/* status_rules.c — the rule of each status code of each function, the",
           " * text of the ERRORS entry of its man page (p2_status_rule(3)).",
           " *",
           " * GENERATED by tests/gen_rules.py from the pages of man/man3: do not edit; run",
           " * tests/gen_rules.py after a page's ERRORS section changes (meson test",
           " * checks that this file is what the pages give). */",
           "#include <string.h>",
           "",
           '#include "internal.h"',
           "",
           "struct p2__rule {",
           "    const char *function;",
           "    int code;",
           "    const char *text;",
           "};",
           "",
           "/* each text once (the functions of one page share its entries) */"]
    texts = sorted(set(rules.values()))
    index = {t: i for i, t in enumerate(texts)}
    for i, t in enumerate(texts):
        out.append(f"static const char t{i}[] =\n{c_string(t)};")
    out += ["",
            "/* sorted by function (strcmp), then by code, decreasing (P2_EINVAL first) */",
            "static const struct p2__rule rules[] = {"]
    for f, c in keys:
        out.append(f'    {{"{f}", {c}, t{index[rules[(f, c)]]}}},')
    out += ["};",
            "",
            "/* binary search: the table is static and read-only, so the call is",
            " * reentrant and thread-safe */",
            "P2_API const char *p2_status_rule(const char *function, int code)",
            "{",
            "    if (!function)",
            "        return NULL;",
            "    size_t lo = 0, hi = sizeof rules / sizeof rules[0];",
            "    while (lo < hi) {",
            "        size_t mid = lo + (hi - lo) / 2;",
            "        int c = strcmp(rules[mid].function, function);",
            "        if (c == 0)",
            "            c = rules[mid].code > code ? -1 : rules[mid].code < code ? 1 : 0;",
            "        if (c == 0)",
            "            return rules[mid].text;",
            "        if (c < 0)",
            "            lo = mid + 1;",
            "        else",
            "            hi = mid;",
            "    }",
            "    return NULL;",
            "}",
            ""]
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    rules = table()
    text = source(rules)
    if args.check:
        if not OUT.is_file() or OUT.read_text() != text:
            print(f"{OUT}: not what man/man3 gives; run tests/gen_rules.py", file=sys.stderr)
            return 1
        print(f"{OUT}: {len(rules)} rules, as the pages give")
        return 0
    OUT.write_text(text)
    print(f"wrote {OUT}: {len(rules)} rules")
    return 0


if __name__ == "__main__":
    sys.exit(main())
