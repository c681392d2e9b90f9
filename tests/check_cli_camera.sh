#!/bin/sh
# p2geom motion and calibrate: outputs and exit statuses on exact synthetic
# scenes (made here with awk).
set -u
p2geom=$1
. "$(dirname "$0")/cli_run.sh"

# two views of the plane Z = 1 (n = (0, 0, 1), d = 1) by K = 800, 800, 320,
# 240; the second camera turned by 0.1 rad about y, t = (0.2, 0.05, 0.1)
awk 'BEGIN {
    c = cos(0.1); s = sin(0.1)
    for (v = 20; v < 480; v += 60) for (u = 20; u < 640; u += 70) {
        x = (u - 320) / 800; y = (v - 240) / 800
        a = c * x + (s + 0.2); b = y + 0.05; w = -s * x + c + 0.1
        printf "%.17g %.17g %.17g %.17g\n", u, v, 800 * a / w + 320, 800 * b / w + 240
    }
}' >"$tmp/matches.txt"

run "$p2geom" motion --k 800,800,320,240 --json "$tmp/matches.txt"
[ "$rc" -eq 0 ] || fail "motion: exit $rc: $(cat "$tmp/err")"
python3 - "$tmp/out" <<'END' || fail "motion: the true motion is not selected: $(cat "$tmp/out")"
import json, math, sys
o = json.load(open(sys.argv[1]))
c, s = math.cos(0.1), math.sin(0.1)
R = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
t, n = [0.2, 0.05, 0.1], [0, 0, 1]
err = min(max(max(abs(m["R"][i][j] - R[i][j]) for i in range(3) for j in range(3)),
              max(abs(m["t"][i] - t[i]) for i in range(3)),
              max(abs(m["n"][i] - n[i]) for i in range(3))) for m in o["motions"])
sys.exit(0 if err < 1e-6 and o["decompositions"] == 4 and 1 <= len(o["motions"]) <= 2 else 1)
END
run "$p2geom" motion --k 800,800,320,240 "$tmp/matches.txt"
[ "$rc" -eq 0 ] && has "selected:" "$tmp/out" || fail "motion plain: exit $rc"
run "$p2geom" motion "$tmp/matches.txt"
[ "$rc" -eq 2 ] && has "--k" "$tmp/err" || fail "motion without --k: exit $rc"
run "$p2geom" motion --k 800,800,320 "$tmp/matches.txt"
[ "$rc" -eq 2 ] || fail "motion --k of 3 numbers: exit $rc"
run "$p2geom" motion --k -800,800,320,240 "$tmp/matches.txt"
[ "$rc" -eq 2 ] || fail "motion --k fx < 0: exit $rc"
run "$p2geom" motion --k 800,800,320,240 --robust 1 --seed 3 --json "$tmp/matches.txt"
[ "$rc" -eq 0 ] || fail "motion --robust: exit $rc: $(cat "$tmp/err")"
# two far matches on opposite sides: no decomposition has both in front
printf '1e7 1e7 0 0\n-1e7 -1e7 0 0\n' >>"$tmp/matches.txt"
run "$p2geom" motion --k 800,800,320,240 "$tmp/matches.txt"
[ "$rc" -eq 1 ] && has "in front" "$tmp/err" || fail "motion, none in front: exit $rc"

# three views of an 8 x 6 grid by K = 810, 790, 330, 250
for view in 1 2 3; do
    awk -v view="$view" 'BEGIN {
        a = 0.3 * (view == 1) - 0.25 * (view == 3); b = 0.35 * (view == 2) + 0.2 * (view == 3)
        ca = cos(a); sa = sin(a); cb = cos(b); sb = sin(b)
        # R = Rx(a) Ry(b)
        r11 = cb; r12 = 0; r21 = sa * sb; r22 = ca; r31 = -ca * sb; r32 = sa
        tx = 0.3 * view - 0.6; ty = -0.2; tz = 9 + view
        for (j = 0; j < 6; j++) for (i = 0; i < 8; i++) {
            X = i - 3.5; Y = j - 2.5
            x = r11 * X + r12 * Y + tx; y = r21 * X + r22 * Y + ty; z = r31 * X + r32 * Y + tz
            printf "%g %g %.17g %.17g\n", X, Y, 810 * x / z + 330, 790 * y / z + 250
        }
    }' >"$tmp/view$view.txt"
done
run "$p2geom" calibrate --json "$tmp/view1.txt" "$tmp/view2.txt" "$tmp/view3.txt"
[ "$rc" -eq 0 ] || fail "calibrate: exit $rc: $(cat "$tmp/err")"
python3 - "$tmp/out" <<'END' || fail "calibrate: K is not recovered: $(cat "$tmp/out")"
import json, sys
o = json.load(open(sys.argv[1]))
K = [[810, 0, 330], [0, 790, 250], [0, 0, 1]]
err = max(abs(o["K"][i][j] - K[i][j]) for i in range(3) for j in range(3))
sys.exit(0 if err < 1e-6 * 810 and len(o["poses"]) == 3 and o["rms"] < 1e-6 else 1)
END
run "$p2geom" calibrate --closed-form "$tmp/view1.txt" "$tmp/view2.txt" "$tmp/view3.txt"
[ "$rc" -eq 0 ] && has "K: 810" "$tmp/out" || fail "calibrate --closed-form: exit $rc $(cat "$tmp/out")"
run "$p2geom" calibrate --skew "$tmp/view1.txt" "$tmp/view2.txt"
[ "$rc" -eq 1 ] || fail "calibrate --skew with 2 views: exit $rc"
run "$p2geom" calibrate "$tmp/view1.txt" "$tmp/view1.txt"
[ "$rc" -eq 1 ] && has "do not determine" "$tmp/err" || fail "calibrate, one view twice: exit $rc"
head -n 20 "$tmp/view2.txt" >"$tmp/short.txt"
run "$p2geom" calibrate "$tmp/view1.txt" "$tmp/short.txt"
[ "$rc" -eq 2 ] && has "plane points" "$tmp/err" || fail "calibrate, other points: exit $rc"
run "$p2geom" calibrate
[ "$rc" -eq 2 ] || fail "calibrate without files: exit $rc"

[ "$fails" -eq 0 ] || exit 1
echo "cli camera: ok"
