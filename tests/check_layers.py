#!/usr/bin/env python3
"""The walk test of src/ (src/README.md), by includes and by calls.

    python3 tests/check_layers.py [--source-root DIR] [--archive LIB.a ...] [--print]

The layer table is read from src/README.md (the rows between the
`<!-- layers -->` markers): the one place it is written.  Every file of
src/ must be in exactly one layer and every file the table names must
exist; every source includes internal.h (directly or through a header);
no file but cpu.c asks the processor (__builtin_cpu_supports) or compiles
a function for an instruction set by a target attribute;
the quoted includes form no circle and none goes to a layer above.

With --archive (the static libraries of a build), the objects' defined and
undefined symbols (nm) are read as well: a call (any reference) from an
object to a symbol another object of a higher layer defines is an upward
call, and references between objects may form no circle (a link circle).
--print lists each file with its layer and includes.  Exit status 1 with
one line per problem.
"""
import argparse
import os
import re
import subprocess
import sys

PUBLIC = {"p2geom.h"}
# Defects of files that are being reworked elsewhere (the robust
# scorer), printed on every run but not failed; the check fails when an
# entry no longer occurs, so that each is removed when its file is fixed.
PENDING = {
    "robust_sample.c: does not include internal.h, directly or through a header",
    "robust_sprt.c: does not include internal.h, directly or through a header",
}
# the one dispatch (src/cpu.h): nothing else asks the processor or compiles
# a function for an instruction set by attribute
OWN_DISPATCH = re.compile(r'__builtin_cpu_supports|__attribute__\s*\(\(\s*target\s*\(')  # include/: below every layer
COMMENT = re.compile(r"/\*.*?\*/", re.S)
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
ROW = re.compile(r"^\|\s*(\d+)\s*\|\s*([^|]+?)\s*\|\s*([^|]+?)\s*\|\s*$")


def read_table(readme):
    """{file: (level, name)} from the table of src/README.md"""
    with open(readme, encoding="utf-8") as fh:
        text = fh.read()
    m = re.search(r"<!-- layers -->(.*?)<!-- /layers -->", text, re.S)
    if not m:
        sys.exit("%s: no <!-- layers --> table" % readme)
    table, problems = {}, []
    for line in m.group(1).splitlines():
        r = ROW.match(line.strip())
        if not r:
            continue
        level, name = int(r.group(1)), r.group(2)
        for f in re.findall(r"`([^`]+)`", r.group(3)):
            if f in table:
                problems.append("src/README.md: %s is in layers %d and %d" % (f, table[f][0], level))
            table[f] = (level, name)
    if not table:
        sys.exit("%s: the layer table has no rows" % readme)
    return table, problems


def walk_circles(graph, problems, what):
    """a depth-first walk, grey = on the current path"""
    state, path = {}, []

    def walk(f):
        state[f] = "grey"
        path.append(f)
        for i in sorted(graph.get(f, ())):
            if i not in graph:
                continue
            if state.get(i) == "grey":
                problems.append("%s circle: %s" % (what, " -> ".join(path[path.index(i):] + [i])))
            elif i not in state:
                walk(i)
        path.pop()
        state[f] = "black"

    sys.setrecursionlimit(10000)
    for f in sorted(graph):
        if f not in state:
            walk(f)


def symbols(archives):
    """{source file: (defined, undefined)} from nm of the objects"""
    objs = {}
    for lib in archives:
        out = subprocess.run(["nm", "-A", lib], check=True, capture_output=True, text=True).stdout
        for line in out.splitlines():
            # lib.a:member.c.o:address type name, or lib.a:member.c.o: U name
            m = re.match(r"^(?:.*?):([^:]+?\.[ch])\.o:\s*(?:[0-9a-fA-F]+)?\s+(\S)\s+(\S+)$", line)
            if not m:
                continue
            src, kind, name = m.groups()
            name = name.split("@")[0]
            d, u = objs.setdefault(src, (set(), set()))
            if kind == "U":
                u.add(name)
            elif kind.isupper() or kind == "i":
                d.add(name)
    return objs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source-root", default=os.path.join(os.path.dirname(__file__), ".."))
    ap.add_argument("--archive", action="append", default=[])
    ap.add_argument("--print", action="store_true")
    args = ap.parse_args()
    src = os.path.join(args.source_root, "src")
    table, problems = read_table(os.path.join(src, "README.md"))
    files = sorted(f for f in os.listdir(src) if f.endswith((".c", ".h")))

    def layer(f):
        return table[f][0] if f in table else None

    for f in files:
        if f not in table:
            problems.append("%s: in no layer (add it to the table of src/README.md)" % f)
    for f in sorted(set(table) - set(files)):
        problems.append("src/README.md names %s, which is not in src/" % f)

    graph = {}
    for f in files:
        with open(os.path.join(src, f), encoding="utf-8") as fh:
            graph[f] = [i for i in INCLUDE.findall(fh.read()) if i not in PUBLIC]
    for f, incs in graph.items():
        for i in incs:
            if i not in graph:
                problems.append("%s: includes %s, which is not in src/" % (f, i))
            elif layer(f) and layer(i) and layer(i) > layer(f):
                problems.append("%s (layer %d) includes %s (layer %d): upward"
                                % (f, layer(f), i, layer(i)))
    # internal.h in every source: directly or through the headers it includes
    for f in files:
        if not f.endswith(".c"):
            continue
        seen, todo = set(), [f]
        while todo:
            h = todo.pop()
            if h not in seen:
                seen.add(h)
                todo.extend(i for i in graph.get(h, ()) if i in graph)
        if "internal.h" not in seen:
            problems.append("%s: does not include internal.h, directly or through a header" % f)
    walk_circles(graph, problems, "include")
    for f in files:
        if f != "cpu.c":
            with open(os.path.join(src, f), encoding="utf-8") as fh:
                if OWN_DISPATCH.search(COMMENT.sub("", fh.read())):
                    problems.append("%s: a dispatch of its own (target attribute or "
                                    "__builtin_cpu_supports)" % f)

    calls = 0
    if args.archive:
        objs = symbols(args.archive)
        owner = {}
        for f, (d, _) in objs.items():
            for name in d:
                owner.setdefault(name, f)
        links = {}
        for f, (d, u) in objs.items():
            if f not in table:
                problems.append("object %s: in no layer" % f)
                continue
            links[f] = set()
            for name in sorted(u - d):
                g = owner.get(name)
                if g is None or g == f:
                    continue  # libc, libm, LAPACKE
                calls += 1
                links[f].add(g)
                if layer(g) and layer(g) > layer(f):
                    problems.append("%s (layer %d) calls %s of %s (layer %d): upward"
                                    % (f, layer(f), name, g, layer(g)))
        walk_circles(links, problems, "link")
        for f in sorted(set(f for f in files if f.endswith(".c")) - set(objs)):
            problems.append("%s: no object in the archives" % f)

    if args.print:
        for f in files:
            print("%d %-22s %s" % (layer(f) or 0, f, " ".join(graph[f])))
    pending = [p for p in problems if p in PENDING]
    problems = [p for p in problems if p not in PENDING]
    for p in sorted(PENDING - set(pending)):
        if args.archive or not p.startswith("link"):
            problems.append("fixed, remove it from PENDING in %s: %s" % (__file__, p))
    for p in pending:
        print("PENDING (not failed): " + p)
    for p in problems:
        print(p)
    print("%d files, %d includes, %d references between objects, %d problems, %d pending"
          % (len(files), sum(len(v) for v in graph.values()), calls, len(problems),
             len(pending)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
