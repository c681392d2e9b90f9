#!/bin/sh
# p2geom estimate, map and demo: outputs and exit statuses.
set -u
p2geom=$1
. "$(dirname "$0")/cli_run.sh"

# exact correspondences of H = [2 0 1; 0 2 0; 0 0 1], with commas, comments
# and blank lines
cat >"$tmp/exact.txt" <<'END'
# x y x' y'
0 0 1 0
1, 0, 3, 0

0 1 1 2   # a comment
1 1 3 2
2 3 5 6
END

for refine in none transfer sampson gold; do
    run "$p2geom" estimate --refine "$refine" "$tmp/exact.txt"
    [ "$rc" -eq 0 ] || fail "estimate --refine $refine: exit $rc"
    # the h33 = 1 view of H, printed to 10 digits
    sed -n '5,7p' "$tmp/out" | awk '{ for (i = 1; i <= 3; i++) printf "%.6f ", $i; print "" }' \
        >"$tmp/h"
    printf '2.000000 0.000000 1.000000 \n0.000000 2.000000 0.000000 \n0.000000 0.000000 1.000000 \n' \
        | sed 's/-0.000000/0.000000/g' >"$tmp/want"
    sed -i 's/-0.000000/0.000000/g' "$tmp/h"
    cmp -s "$tmp/h" "$tmp/want" || fail "estimate --refine $refine: H is $(cat "$tmp/h")"
done

# the Python binding's noise names: second = transfer, both = sampson
for pair in "second transfer" "both sampson"; do
    set -- $pair
    run "$p2geom" estimate --refine "$1" "$tmp/exact.txt"
    [ "$rc" -eq 0 ] || fail "estimate --refine $1: exit $rc"
    cp "$tmp/out" "$tmp/alias"
    run "$p2geom" estimate --refine "$2" "$tmp/exact.txt"
    cmp -s "$tmp/out" "$tmp/alias" || fail "estimate --refine $1 is not --refine $2"
    run "$p2geom" estimate --robust 1 --refine "$1" "$tmp/exact.txt"
    [ "$rc" -eq 0 ] || fail "estimate --robust 1 --refine $1: exit $rc"
done

# the natural form: H = [1 0 0; 0 1 0; 1 0 -1] puts these points (x > 1)
# in front, w = x - 1 > 0, with h33 = -1; -H, with h33 = 1, would put
# them all behind
awk 'BEGIN { split("2 0 3 1 4 3 5 0 2 4 3 5 6 2 2.5 1.5", p, " ");
             for (i = 1; i < 16; i += 2) { x = p[i]; y = p[i + 1];
                 printf "%s %s %.17g %.17g\n", x, y, x / (x - 1), y / (x - 1) } }' \
    >"$tmp/behind.txt"
for refine in none sampson; do
    run "$p2geom" estimate --refine "$refine" "$tmp/behind.txt"
    [ "$rc" -eq 0 ] || fail "estimate (natural form) --refine $refine: exit $rc"
    sed -n '7p' "$tmp/out" | awk '{ printf "%.6f %.6f %.6f\n", $1, $2, $3 }' \
        | sed 's/-0.000000/0.000000/g' >"$tmp/row3"
    [ "$(cat "$tmp/row3")" = "1.000000 0.000000 -1.000000" ] \
        || fail "estimate --refine $refine: the third row is $(cat "$tmp/row3"), not 1 0 -1"
done
run "$p2geom" estimate --robust 0.5 "$tmp/behind.txt"
sed -n '7p' "$tmp/out" | awk '{ printf "%.6f %.6f %.6f\n", $1, $2, $3 }' \
    | sed 's/-0.000000/0.000000/g' >"$tmp/row3"
[ "$(cat "$tmp/row3")" = "1.000000 0.000000 -1.000000" ] \
    || fail "estimate --robust: the third row is $(cat "$tmp/row3"), not 1 0 -1"

# a failed library call: the function and the rule of its man page
printf '0 0 1 1\n1 1 2 2\n2 2 3 3\n3 3 4 4\n' >"$tmp/line.txt"
run "$p2geom" estimate --model affine "$tmp/line.txt"
[ "$rc" -eq 1 ] || fail "estimate on collinear points: exit $rc"
has "p2geom estimate: p2_affine_fit: The points of either side coincide or are collinear" \
    "$tmp/err" || fail "estimate on collinear points: $(cat "$tmp/err")"

# the subgroups fit the same data (an affine H, a similarity even)
for model in affine similarity euclidean; do
    run "$p2geom" estimate --model "$model" <"$tmp/exact.txt"
    [ "$rc" -eq 0 ] || fail "estimate --model $model: exit $rc"
    grep -q "^model $model\$" "$tmp/out" || fail "estimate --model $model: no model line"
done

# per-point residuals, plain and JSON
run "$p2geom" estimate --residuals "$tmp/exact.txt"
[ "$(grep -c '^residual ' "$tmp/out")" -eq 5 ] || fail "--residuals: not 5 residual lines"
run "$p2geom" estimate --json --residuals --refine gold "$tmp/exact.txt"
[ "$rc" -eq 0 ] || fail "--json: exit $rc"
python3 - "$tmp/out" <<'END' || fail "--json: not the JSON expected"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["model"] == "homography" and d["refine"] == "gold" and d["points"] == 5
assert d["metric"] == "reprojection" and d["converged"] is True
assert len(d["residuals"]) == 5 and d["rms"] < 1e-9
h = d["H"]
assert abs(h[0][0] - 2) < 1e-9 and abs(h[0][2] - 1) < 1e-9 and abs(h[2][2] - 1) < 1e-15
END

# a bad line: its number in the message, exit 2
printf '0 0 1 0\n1 0 3 0\n0 1 1 two\n' >"$tmp/bad.txt"
run "$p2geom" estimate "$tmp/bad.txt"
[ "$rc" -eq 2 ] || fail "bad line: exit $rc, not 2"
grep -q "bad.txt:3: 'two' is not a finite number" "$tmp/err" || fail "bad line: message $(cat "$tmp/err")"
printf '0 0 1 0 7\n' | { "$p2geom" estimate >/dev/null 2>"$tmp/err"; echo $? >"$tmp/rc"; }
[ "$(cat "$tmp/rc")" -eq 2 ] || fail "five numbers: exit $(cat "$tmp/rc")"
grep -q "<stdin>:1:" "$tmp/err" || fail "five numbers: message $(cat "$tmp/err")"
# too few points, bad options, a degenerate configuration
printf '0 0 1 0\n1 0 3 0\n' | { "$p2geom" estimate >/dev/null 2>&1; echo $? >"$tmp/rc"; }
[ "$(cat "$tmp/rc")" -eq 2 ] || fail "two points: exit $(cat "$tmp/rc")"
run "$p2geom" estimate --model conic "$tmp/exact.txt"
[ "$rc" -eq 2 ] || fail "--model conic: exit $rc"
run "$p2geom" estimate --model affine --refine gold "$tmp/exact.txt"
[ "$rc" -eq 2 ] || fail "affine with --refine gold: exit $rc"
run "$p2geom" estimate "$tmp/missing.txt"
[ "$rc" -eq 2 ] || fail "missing file: exit $rc"
printf '0 0 0 0\n1 1 1 1\n2 2 2 2\n3 3 3 3\n4 4 4 4\n' >"$tmp/line.txt"
run "$p2geom" estimate "$tmp/line.txt"
[ "$rc" -eq 1 ] || fail "collinear points: exit $rc, not 1"
grep -q "degenerate" "$tmp/err" || fail "collinear points: message $(cat "$tmp/err")"

# map: x' = H x, an ideal image reported, bad lines
printf '0 0\n1,1\n# c\n\n2 3\n' | "$p2geom" map 2 0 1 0 2 0 0 0 1 >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 0 ] || fail "map: exit $rc"
printf '1 0\n3 2\n5 6\n' | cmp -s - "$tmp/out" || fail "map: output $(cat "$tmp/out")"
printf '1 1\n0 0\n' | "$p2geom" map 1 0 0 0 1 0 0 0 -1e-300 >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 0 ] || fail "map with h33 tiny: exit $rc"
printf '0 0\n1 1\n' | "$p2geom" map 1 0 1 0 1 0 1 0 0 >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] || fail "map to infinity: exit $rc, not 1"
head -n 1 "$tmp/out" | grep -q '^ideal 1 0$' || fail "map to infinity: $(cat "$tmp/out")"
grep -q "point 1 maps to a point at infinity" "$tmp/err" || fail "map to infinity: message"
printf '0 0\n1\n' | "$p2geom" map 1 0 0 0 1 0 0 0 1 >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] || fail "map bad line: exit $rc"
grep -q "<stdin>:2: expected 2 numbers" "$tmp/err" || fail "map bad line: $(cat "$tmp/err")"
run "$p2geom" map 1 0 0 0 1 0 0 0
[ "$rc" -eq 2 ] || fail "map with 8 numbers: exit $rc"
run "$p2geom" map 1 0 0 0 1 0 0 0 nan
[ "$rc" -eq 2 ] || fail "map with nan: exit $rc"

# --robust: the exact matches of H = [2 0 1; 0 2 0; 0 0 1] with every
# third one an outlier; the mask of --residuals and the JSON's
awk 'BEGIN { for (i = 0; i < 30; i++) { x = (i * 37) % 101; y = (i * 59) % 97;
    u = 2 * x + 1; v = 2 * y; if (i % 3 == 0) { u += 40 + i; v -= 25 }
    print x, y, u, v } }' >"$tmp/outliers.txt"
run "$p2geom" estimate --robust 0.5 --seed 7 --residuals "$tmp/outliers.txt"
[ "$rc" -eq 0 ] || fail "estimate --robust: exit $rc"
grep -q '^inliers 20 of 30 ' "$tmp/out" || fail "estimate --robust: not 20 inliers of 30"
[ "$(grep -c ' outlier$' "$tmp/out")" -eq 10 ] || fail "--robust --residuals: not 10 outliers"
awk '/^residual / { if (($2 - 1) % 3 == 0 && $4 != "outlier") bad = 1 } END { exit bad }' \
    "$tmp/out" || fail "--robust --residuals: an outlier marked inlier"
sed -n '5,7p' "$tmp/out" | awk '{ for (i = 1; i <= 3; i++) printf "%.6f ", $i; print "" }' \
    | sed 's/-0.000000/0.000000/g' >"$tmp/h"
printf '2.000000 0.000000 1.000000 \n0.000000 2.000000 0.000000 \n0.000000 0.000000 1.000000 \n' \
    >"$tmp/want"
cmp -s "$tmp/h" "$tmp/want" || fail "estimate --robust: H is $(cat "$tmp/h")"
for model in affine similarity; do
    run "$p2geom" estimate --robust 0.5 --model "$model" "$tmp/outliers.txt"
    grep -q '^inliers 20 of 30 ' "$tmp/out" || fail "--robust --model $model: not 20 inliers"
done
# the library's words: --scoring, --max-iter, --refine
for opt in "--scoring lmeds" "--scoring magsac" "--scoring count" "--max-iter 500" \
        "--refine none" "--refine transfer" "--refine gold" "--refine robust"; do
    run "$p2geom" estimate --robust 0.5 $opt "$tmp/outliers.txt"
    grep -q '^inliers 20 of 30 ' "$tmp/out" || fail "--robust $opt: not 20 inliers"
done
run "$p2geom" estimate --robust 0 --scoring lmeds "$tmp/outliers.txt"
grep -q '^inliers 20 of 30 ' "$tmp/out" || fail "--robust 0 --scoring lmeds: not 20 inliers"
run "$p2geom" estimate --robust 0.5 --max-iter 2 --seed 1 "$tmp/outliers.txt"
grep -q 'stop maxiter' "$tmp/out" || [ "$rc" -ne 0 ] || fail "--max-iter 2: not stopped by the cap"
# a rigid motion: x' = x + (3, -2)
awk 'BEGIN { for (i = 0; i < 12; i++) { x = (i * 37) % 101; y = (i * 59) % 97;
    u = x + 3; v = y - 2; if (i % 4 == 0) { u += 50 } print x, y, u, v } }' >"$tmp/rigid.txt"
run "$p2geom" estimate --robust 0.5 --model euclidean "$tmp/rigid.txt"
grep -q '^inliers 9 of 12 ' "$tmp/out" || fail "--robust --model euclidean: not 9 inliers"
# the minimal sample: the exact model, said so
head -4 "$tmp/outliers.txt" | tail -3 >"$tmp/three.txt"
run "$p2geom" estimate --robust 0.5 --model affine "$tmp/three.txt"
grep -q 'minimal: no redundancy' "$tmp/out" || fail "--robust on 3 matches: not minimal"
run "$p2geom" estimate --robust 0.5 --json --residuals "$tmp/outliers.txt"
python3 - "$tmp/out" <<'END' || fail "--robust --json: not the JSON expected"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["inliers"] == 20 and d["threshold"] == 0.5 and d["stop"] == "confidence"
assert d["mask"] == [i % 3 != 0 for i in range(30)] and d["minimal"] is False
END
for bad in "--robust 0" "--robust -1" "--robust x" "--seed 3" "--robust 1 --seed -2" \
        "--scoring lmeds" "--max-iter 5" "--robust 1 --max-iter 0" "--robust 1 --max-iter x" \
        "--refine robust" "--robust 1 --scoring best" "--robust 1 --model affine --refine gold"; do
    run "$p2geom" estimate $bad "$tmp/outliers.txt"
    [ "$rc" -eq 2 ] || fail "estimate $bad: exit $rc, not 2"
done
# --seed: digits only (decimal, or 0x hexadecimal), no sign, no blank
for bad in " -1" "-1" "+1" "1 " "" "0x" "1.5" "18446744073709551616" "0x10000000000000000"; do
    run "$p2geom" estimate --robust 1 --seed "$bad" "$tmp/outliers.txt"
    [ "$rc" -eq 2 ] && has "--seed '$bad': not an unsigned 64-bit integer" "$tmp/err" \
        || fail "estimate --seed '$bad': exit $rc, $(cat "$tmp/err")"
done
for good in 18446744073709551615 0xffffffffffffffff 0 007; do
    run "$p2geom" estimate --robust 1 --seed "$good" "$tmp/outliers.txt"
    [ "$rc" -eq 0 ] || fail "estimate --seed $good: exit $rc, $(cat "$tmp/err")"
done
run "$p2geom" estimate --robust 1 --seed 0x10 "$tmp/outliers.txt"
cp "$tmp/out" "$tmp/seed16"
run "$p2geom" estimate --robust 1 --seed 16 "$tmp/outliers.txt"
cmp -s "$tmp/out" "$tmp/seed16" || fail "--seed 0x10 and 16 differ"
# counted nouns: iterations, not samples; one correspondence, two of them
run "$p2geom" estimate --robust 0.5 "$tmp/outliers.txt"
grep -qE '^inliers 20 of 30 \(threshold 0.5, [0-9]+ iterations?, stop [a-z]+\)$' "$tmp/out" \
    || fail "estimate --robust: not 'N iterations': $(cat "$tmp/out")"
printf '0 0 1 1\n' >"$tmp/one.txt"
run "$p2geom" estimate "$tmp/one.txt"
[ "$rc" -eq 2 ] && has "1 correspondence, homography needs 4" "$tmp/err" || fail "1 correspondence: $(cat "$tmp/err")"
printf '0 0 1 1\n1 0 2 1\n' >"$tmp/two.txt"
run "$p2geom" estimate "$tmp/two.txt"
[ "$rc" -eq 2 ] && has "2 correspondences, homography needs 4" "$tmp/err" || fail "2 correspondences: $(cat "$tmp/err")"

# all matches random: no model, the library's code
awk 'BEGIN { srand(5); for (i = 0; i < 30; i++) print 1000 * rand(), 1000 * rand(), 1000 * rand(), 1000 * rand() }' \
    >"$tmp/random.txt"
run "$p2geom" estimate --robust 0.1 "$tmp/random.txt"
[ "$rc" -ne 0 ] && [ "$rc" -ne 2 ] || fail "estimate --robust on random matches: exit $rc"
# the refusal says which rule failed, with its numbers
grep -Eq 'no model supported beyond its sample in [0-9]+ samples \(the best: [0-9]+ of 30' \
    "$tmp/err" || fail "estimate --robust on random matches: $(cat "$tmp/err")"

# demo: the true and estimated H, the errors of the four refinements
run "$p2geom" demo
[ "$rc" -eq 0 ] || fail "demo: exit $rc"
grep -q '^true H' "$tmp/out" || fail "demo: no true H"
grep -q '^estimated H' "$tmp/out" || fail "demo: no estimated H"
[ "$(grep -cE '^(none|transfer|sampson|gold) ' "$tmp/out")" -eq 4 ] || fail "demo: not 4 rows"
# with 0.5 pixel of noise on 48 points the errors to the truth are a
# fraction of a pixel (sigma sqrt(8/48) = 0.2 for the ML estimate)
awk '/^(none|transfer|sampson|gold) / { if ($4 > 1.0) bad = 1 } END { exit bad }' \
    "$tmp/out" || fail "demo: an error to the truth above 1 pixel"
run "$p2geom" demo extra
[ "$rc" -eq 2 ] || fail "demo extra: exit $rc"

[ "$fails" -eq 0 ] && echo "cli estimate/map/demo: all checks passed"
exit "$fails"
