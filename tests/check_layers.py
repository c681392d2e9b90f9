#!/usr/bin/env python3
"""The walk test of src/ (src/README.md): every file belongs to one layer,
the quoted includes form no circle, and no file includes a header of a
layer above its own.

    python3 tests/check_layers.py [--source-root DIR] [--print]

--print lists each file with its layer and includes.  Exit status 1 with
one line per problem.
"""
import argparse
import fnmatch
import os
import re
import sys

# (layer, name, file patterns), lowest first; the first match wins
LAYERS = [
    (1, "kernel", ["compiler.h", "kernel3.h", "kernel3.c", "internal.h", "status.c"]),
    (2, "linear algebra", ["svd*.[ch]", "qr.[ch]", "lm.[ch]"]),
    (3, "conditioning", ["condition.h", "normalize.c"]),
    (4, "geometry", ["mat3.c", "incidence.c", "map.c", "map_batch.c", "hierarchy*.[ch]",
                     "invariant.c", "decompose.c", "p1.c", "conic*.[ch]"]),
    (5, "estimation", ["estimate*.[ch]", "residual*.[ch]", "refine*.[ch]", "orient.[ch]",
                       "robust*.[ch]"]),
    (6, "images", ["warp*.[ch]", "rectify*.[ch]", "segments*.[ch]", "vanishing*.[ch]"]),
]
PUBLIC = {"p2geom.h"}  # include/: below every layer
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layer_of(name):
    for level, _, patterns in LAYERS:
        if any(fnmatch.fnmatch(name, p) for p in patterns):
            return level
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source-root", default=os.path.join(os.path.dirname(__file__), ".."))
    ap.add_argument("--print", action="store_true")
    args = ap.parse_args()
    src = os.path.join(args.source_root, "src")
    files = sorted(f for f in os.listdir(src) if f.endswith((".c", ".h")))
    graph, problems = {}, []
    for f in files:
        with open(os.path.join(src, f), encoding="utf-8") as fh:
            graph[f] = [i for i in INCLUDE.findall(fh.read()) if i not in PUBLIC]
        if layer_of(f) is None:
            problems.append("%s: in no layer (add it to LAYERS and to src/README.md)" % f)
    for f, incs in graph.items():
        for i in incs:
            if i not in graph:
                problems.append("%s: includes %s, which is not in src/" % (f, i))
            elif layer_of(f) and layer_of(i) and layer_of(i) > layer_of(f):
                problems.append("%s (layer %d) includes %s (layer %d): upward"
                                % (f, layer_of(f), i, layer_of(i)))
    # circles: a depth-first walk, grey = on the current path
    state, path = {}, []

    def walk(f):
        state[f] = "grey"
        path.append(f)
        for i in graph.get(f, []):
            if i not in graph:
                continue
            if state.get(i) == "grey":
                problems.append("circle: " + " -> ".join(path[path.index(i):] + [i]))
            elif i not in state:
                walk(i)
        path.pop()
        state[f] = "black"

    for f in files:
        if f not in state:
            walk(f)
    if args.print:
        for f in files:
            print("%d %-22s %s" % (layer_of(f) or 0, f, " ".join(graph[f])))
    for p in problems:
        print(p)
    print("%d files, %d includes, %d problems"
          % (len(files), sum(len(v) for v in graph.values()), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
