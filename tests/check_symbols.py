"""The public surface agrees with itself, in each direction:

  exported symbols (nm -D)  ==  src/libp2geom.map  ==  the header's P2_API
  prototypes  ==  the man pages' .Nm names; and every exported function has
  its own man/man3/<name>.3, a Python wrapper (lib.<name> in the binding,
  or a call from its C helpers)
  and a C test that calls it; every name a Python module exports in __all__
  is used by a Python test.
"""
import argparse
import pathlib
import re
import subprocess
import sys


def exported(lib):
    out = subprocess.run(["nm", "-D", "--defined-only", lib], check=True,
                         capture_output=True, text=True).stdout
    names = set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[1] != "A":
            names.add(parts[2].split("@")[0])
    return names


def map_symbols(path):
    text = path.read_text()
    names = re.findall(r"^\s+(p2_\w+);", text, re.M)
    problems = []
    # within each version node, symbols are in alphabetical order
    for node in re.findall(r"\{(.*?)\}", text, re.S):
        listed = re.findall(r"^\s+(p2_\w+);", node, re.M)
        if listed != sorted(listed):
            problems.append("map: symbols of a node are not in alphabetical order")
    if len(names) != len(set(names)):
        problems.append("map: a symbol is listed twice")
    return set(names), problems


def header_symbols(path):
    text = path.read_text()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return set(re.findall(r"\bP2_API\b[^;(]*?\b(p2_\w+)\s*\(", text))


def man_names(mandir):
    names = set()
    for page in mandir.glob("*.3"):
        for line in page.read_text().splitlines():
            if line.startswith(".Nm "):
                names.update(re.findall(r"\bp2_\w+", line))
    return names


def python_wrapped(pydir):
    """lib.<name> in the modules, an entry("<name>" ...) of the binding's
    table (_table.py), or a call from the binding's own C helpers (*.c
    beside them, compiled into the extension)."""
    text = "".join(p.read_text() for p in pydir.glob("*.py"))
    helpers = "".join(p.read_text() for p in pydir.glob("*.c"))
    return (set(re.findall(r"\blib\.(p2_\w+)", text)) | set(re.findall(r"\bentry\(\"(p2_\w+)\"", text))
            | set(re.findall(r"\b(p2_\w+)\(", helpers)))


def python_untested(pydir, testdir):
    """Names in a module's __all__ that no pytest file mentions."""
    import ast
    tests = "".join(p.read_text() for p in testdir.glob("test_*.py"))
    missing = []
    for mod in sorted(pydir.glob("*.py")):
        for node in ast.parse(mod.read_text()).body:
            if (isinstance(node, ast.Assign) and any(
                    isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets)):
                for name in ast.literal_eval(node.value):
                    if not re.search(r"\b%s\b" % re.escape(name), tests):
                        missing.append(f"{mod.name}: {name} is not called by any Python test")
    return missing


def c_tested(testdir):
    text = "".join(p.read_text() for p in testdir.glob("test_*.c"))
    return set(re.findall(r"\b(p2_\w+)\s*\(", text))


def compare(problems, a_name, a, b_name, b):
    for s in sorted(a - b):
        problems.append(f"{s}: in {a_name} but not in {b_name}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lib", required=True)
    ap.add_argument("--source-root", required=True, type=pathlib.Path)
    args = ap.parse_args()
    root = args.source_root

    syms = exported(args.lib)
    mapped, problems = map_symbols(root / "src" / "libp2geom.map")
    header = header_symbols(root / "include" / "p2geom.h")
    man = man_names(root / "man" / "man3")

    for s in sorted(syms):
        if not s.startswith("p2_"):
            problems.append(f"{s}: exported without the p2_ prefix")
    sets = [("the exported symbols", syms), ("src/libp2geom.map", mapped),
            ("include/p2geom.h", header), ("the man pages' .Nm", man)]
    for i, (an, a) in enumerate(sets):
        for bn, b in sets[i + 1:]:
            compare(problems, an, a, bn, b)
            compare(problems, bn, b, an, a)

    wrapped = python_wrapped(root / "bindings" / "python" / "p2geom")
    tested = c_tested(root / "tests")
    for s in sorted(mapped):
        if not (root / "man" / "man3" / f"{s}.3").is_file():
            problems.append(f"{s}: no man/man3/{s}.3")
        if s not in wrapped:
            problems.append(f"{s}: no Python wrapper calls lib.{s}")
        if s not in tested:
            problems.append(f"{s}: no tests/test_*.c calls it")

    problems += python_untested(root / "bindings" / "python" / "p2geom",
                                root / "bindings" / "python" / "tests")

    for p in problems:
        print(p)
    print(f"{len(mapped)} symbols: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
