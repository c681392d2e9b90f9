"""debian/libp2geom1.symbols is what debian/gen-symbols writes from
src/libp2geom.map, and the script gives a newer map's node its own
minimum version (a P2GEOM_1.2 node as the release adds it)."""
import argparse
import importlib.machinery
import importlib.util
import pathlib
import sys


def load(root):
    path = root / "debian" / "gen-symbols"
    loader = importlib.machinery.SourceFileLoader("gen_symbols", str(path))
    spec = importlib.util.spec_from_loader("gen_symbols", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source-root", required=True, type=pathlib.Path)
    root = ap.parse_args().source_root
    gen = load(root)
    bad = 0
    map_text = (root / "src" / "libp2geom.map").read_text()
    have = (root / "debian" / "libp2geom1.symbols").read_text()
    if have != gen.symbols_file(map_text):
        print("debian/libp2geom1.symbols is stale: rerun debian/gen-symbols and commit it")
        bad += 1
    # a newer map: a node after the last, in the form the map's rules give
    last = gen.NODE.findall(map_text)[-1][0]
    newer = map_text + ("\nP2GEOM_9.7 {\n  global:\n    p2_zz_new_a;\n    p2_zz_new_b;\n} "
                        f"{last};\n")
    out = gen.symbols_file(newer).splitlines()
    for want in (" P2GEOM_9.7@P2GEOM_9.7 9.7.0", " p2_zz_new_a@P2GEOM_9.7 9.7.0",
                 " p2_zz_new_b@P2GEOM_9.7 9.7.0"):
        if want not in out:
            print(f"a newer map: {want.strip()!r} not written")
            bad += 1
    if len(out) != len(have.splitlines()) + 3 or out[:len(have.splitlines())] != have.splitlines():
        print("a newer map: the old symbols changed")
        bad += 1
    print(f"debian symbols: {'ok' if not bad else str(bad) + ' problems'} "
          f"({have.count('@P2GEOM_')} symbols)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
