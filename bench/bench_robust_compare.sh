#!/bin/sh
# bench_robust_compare.sh SEEDS BUILD... — bench_robust_opencv of several
# builds (meson build directories, each with bench/bench_robust_opencv and
# src/libp2geom.so.1), interleaved cell by cell (build 1, 2, ..., then the
# next cell), ROUNDS times (environment, default 1).  Prints per cell and
# build the median time of p2 MSAC (the defaults), its ratio to the first
# build's and to cv USAC_MAGSAC's in the same run, its RMS / bound and its
# failures; with ROUNDS > 1, each time the minimum over the rounds.  E.g.
#     git archive 9c2b11d | tar -x -C /tmp/p2-11 && (cd /tmp/p2-11 &&
#       meson setup build --buildtype=release && ninja -C build bench/bench_robust_opencv)
#     ROUNDS=3 bench/bench_robust_compare.sh 20 /tmp/p2-11/build build
set -e
seeds=${1:?usage: bench_robust_compare.sh SEEDS BUILD...}
shift
[ $# -ge 1 ] || { echo "usage: bench_robust_compare.sh SEEDS BUILD..." >&2; exit 2; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
round=1
while [ "$round" -le "${ROUNDS:-1}" ]; do
    for n in 200 1000 5000; do
        for o in 0.3 0.5 0.8; do
            b=0
            for dir in "$@"; do
                echo "== $b $n $o" >> "$out"
                LD_LIBRARY_PATH="$dir/src" "$dir/bench/bench_robust_opencv" "$seeds" "$n" "$o" \
                    | tail -n +3 >> "$out"
                b=$((b + 1))
            done
        done
    done
    round=$((round + 1))
done
python3 - "$out" "$@" <<'EOF'
import sys
rows, cur = {}, None
for line in open(sys.argv[1]):
    f = line.split()
    if line.startswith("=="):
        cur = (int(f[1]), f[2], f[3])
        continue
    if len(f) < 11:
        continue
    name = f[2] + " " + f[3]
    if name not in ("p2 MSAC", "cv USAC_MAGSAC"):
        continue
    t = float(f[4])
    key = cur + (name,)
    old = rows.get(key)
    rows[key] = (t, f[7], f[10]) if old is None or t < old[0] else old
builds = sys.argv[2:]
for i, b in enumerate(builds):
    print(f"# build {i}: {b}")
print(f"{'n':>5} {'out':>4} " + " ".join(
    f"{'b%d_ms' % i:>8} {'x_b0':>5} {'x_USAC':>6} {'RMS/b':>6} {'fail%':>5}" for i in range(len(builds))))
for n in ("200", "1000", "5000"):
    for o in ("0.3", "0.5", "0.8"):
        t0 = rows[(0, n, o, "p2 MSAC")][0]
        cells = []
        for i in range(len(builds)):
            t, rms, fail = rows[(i, n, o, "p2 MSAC")]
            u = rows[(i, n, o, "cv USAC_MAGSAC")][0]
            cells.append(f"{t:8.3f} {t / t0:5.2f} {t / u:6.2f} {rms:>6} {fail:>5}")
        print(f"{n:>5} {o:>4} " + " ".join(cells))
EOF
