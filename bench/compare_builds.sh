#!/bin/sh
# Before/after in one run: builds REV (a temporary export of that commit,
# git archive, with its own build directory) and this checkout (in BUILD,
# default build-compare; or the commit NEW, in a second temporary export), with
# the project's default flags, then runs bench_estimate, bench_refine,
# bench_map and bench_conic from both, interleaved (base, new, base, new, ...),
# ROUNDS times each, and prints for every figure the minimum over the runs of
# each build and the ratio new / base (< 1: the new build is faster).
#
#     bench/compare_builds.sh REV [ROUNDS [NEW]]      # ROUNDS defaults to 3
#     BENCHES="bench_map" bench/compare_builds.sh REV  # only some of the benches
#
# bench/README.md says how to read the figures.
set -eu
rev=${1:?usage: bench/compare_builds.sh REV [ROUNDS [NEW]]}
rounds=${2:-3}
newrev=${3:-}
top=$(git rev-parse --show-toplevel)
tmp=$(mktemp -d /tmp/p2geom-compare.XXXXXX)
base=$tmp/base
new_src=$top new_build=${BUILD:-$top/build-compare}
benches=${BENCHES:-"bench_estimate bench_refine bench_map bench_conic"}
targets=$(for b in $benches; do printf 'bench/%s ' "$b"; done)

cleanup() {
    rm -rf "$tmp"
}
trap cleanup EXIT INT TERM

export_rev() { # REV DIR: the tree of REV in DIR, nothing else touched
    mkdir -p "$2" && git -C "$top" archive "$1" | tar -x -C "$2"
}
export_rev "$rev" "$base"
if [ -n "$newrev" ]; then
    new_src=$tmp/new new_build=$tmp/new/build
    export_rev "$newrev" "$new_src"
fi
for d in "$base:$base/build" "$new_src:$new_build"; do
    src=${d%%:*} bld=${d#*:}
    [ -d "$bld" ] || meson setup "$bld" "$src" -Dpython=disabled -Dopencv_bench=disabled >/dev/null
    # shellcheck disable=SC2086
    ninja -C "$bld" $targets >/dev/null
done

export OPENBLAS_NUM_THREADS=1
for r in $(seq "$rounds"); do
    for b in $benches; do
        args=""
        case $b in bench_map|bench_conic) args=5 ;; esac # runs per figure
        for side in base new; do
            if [ $side = base ]; then bin=$base/build/bench/$b; else bin=$new_build/bench/$b; fi
            # shellcheck disable=SC2086
            "$bin" $args > "$tmp/$side.$b.$r"
        done
    done
done

python3 - "$tmp" "$rounds" $benches <<'EOF'
import re, sys
tmp, rounds, benches = sys.argv[1], int(sys.argv[2]), sys.argv[3:]

def figures(bench, text):
    """(label, time) pairs: the minimum column where the bench prints one"""
    out, section = [], ""
    for line in text.splitlines():
        m = re.match(r"^(\d+) points", line)
        if m:
            section = m.group(1) + " pts: "
        if bench == "bench_estimate":
            m = re.match(r"^(p2_\S+(?: n = \d+)?)\s+([\d.]+) (?:ns|us)/call", line)
            if m:
                out.append((m.group(1), float(m.group(2))))
        elif bench == "bench_refine":
            m = re.match(r"^\s*(\d+) (dlt only|\S+)\s+([\d.]+)\s+\d+\s", line)
            if m:
                out.append(("n = %s %s" % (m.group(1), m.group(2)), float(m.group(3))))
        elif bench == "bench_map":
            m = re.match(r"^\s+(p2_\S.*?)\s{2,}[\d.]+ ns/(?:call|point)\s+\(min\s+([\d.]+)\)", line)
            if m:
                out.append((section + m.group(1), float(m.group(2))))
        elif bench == "bench_conic":
            m = re.match(r"^(\S.*?)\s{2,}[\d.]+ \[\s*([\d.]+)\]", line)
            if m:
                out.append((m.group(1), float(m.group(2))))
    return out

print("%-14s %-42s %12s %12s %8s" % ("bench", "figure", "base (min)", "new (min)", "new/base"))
ratios = []
for b in benches:
    best = {"base": {}, "new": {}}
    order = []
    for side in best:
        for r in range(1, rounds + 1):
            for label, t in figures(b, open("%s/%s.%s.%d" % (tmp, side, b, r)).read()):
                if label not in order:
                    order.append(label)
                best[side][label] = min(t, best[side].get(label, float("inf")))
    for label in order:
        tb, tn = best["base"].get(label), best["new"].get(label)
        if tb and tn:
            ratios.append(tn / tb)
            print("%-14s %-42s %12.2f %12.2f %8.3f" % (b, label, tb, tn, tn / tb))
if ratios:
    ratios.sort()
    print("ratios new/base over %d figures: min %.3f, median %.3f, max %.3f"
          % (len(ratios), ratios[0], ratios[len(ratios) // 2], ratios[-1]))
EOF
