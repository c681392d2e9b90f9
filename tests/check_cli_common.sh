#!/bin/sh
# What every subcommand of p2geom(1) shares: --help and --version, errors
# that name the bad option or value, one number grammar on the command line
# and in files (commas, subnormals, nan refused, NUL bytes refused), header
# lines skipped, --json everywhere, and a failed write an error.
set -u
p2geom=$1
src=$2
. "$(dirname "$0")/cli_run.sh"
json() { python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$1" 2>/dev/null; }

commands=$(sed -n 's/^P2_COMMAND(\([a-z_0-9]*\),.*/\1/p' "$src/tools/commands.def")
[ -n "$commands" ] || fail "no command in commands.def"

# every subcommand: its own help on stdout, exit 0, naming --json;
# --version; an unknown option named in the error, exit 2
for c in $commands; do
    for h in --help -h; do
        run "$p2geom" "$c" $h
        [ "$rc" -eq 0 ] || fail "$c $h: exit $rc"
        has "usage: p2geom $c" "$tmp/out" || fail "$c $h: no usage line: $(head -c 200 "$tmp/out")"
        has "--json" "$tmp/out" || fail "$c $h: no --json in the help"
    done
    run "$p2geom" "$c" --version
    [ "$rc" -eq 0 ] && has "p2geom " "$tmp/out" || fail "$c --version: exit $rc"
    run "$p2geom" "$c" --no-such-option
    [ "$rc" -eq 2 ] || fail "$c --no-such-option: exit $rc"
    has "unknown option '--no-such-option'" "$tmp/err" || fail "$c: bad option not named: $(cat "$tmp/err")"
done
# every option of every --help is in p2geom(1)
for c in $commands; do
    for o in $("$p2geom" "$c" --help | sed -n 's/^  \(--[a-z0-9-]*\).*/\1/p'); do
        grep -qE "Fl ${o#-}([^a-z0-9-]|\$)" "$src/man/man1/p2geom.1" || fail "$c $o: not in man/man1/p2geom.1"
    done
done
run "$p2geom" --version
[ "$rc" -eq 0 ] && grep -qx "p2geom [0-9.]*" "$tmp/out" || fail "--version: exit $rc, $(cat "$tmp/out")"
run "$p2geom" --bogus
[ "$rc" -eq 2 ] && has "unknown option '--bogus'" "$tmp/err" || fail "p2geom --bogus: $rc $(cat "$tmp/err")"

# a bad value is named, with the values allowed
run "$p2geom" estimate --model bogus
[ "$rc" -eq 2 ] && has "unknown value 'bogus' for --model" "$tmp/err" || fail "--model bogus: $(cat "$tmp/err")"
run "$p2geom" classify --tol abc 1 0 0 0 1 0 0 0 1
[ "$rc" -eq 2 ] && has "--tol needs a finite number, got 'abc'" "$tmp/err" || fail "--tol abc: $(cat "$tmp/err")"
run "$p2geom" classify --tol=1e-3 1 0 0 0 1 0 0 0 1
[ "$rc" -eq 0 ] || fail "--tol=1e-3: exit $rc"
run "$p2geom" classify 1 0 0 0 1 0 0 0 x1
[ "$rc" -eq 2 ] && has "'x1' is not a finite number" "$tmp/err" || fail "bad matrix entry: $(cat "$tmp/err")"

# commas in argv as on stdin; negative numbers are operands, not options
run "$p2geom" classify 0,-1,3 1,0,4 0,0,1
[ "$rc" -eq 0 ] && has "class: euclidean" "$tmp/out" || fail "commas in argv: $rc $(cat "$tmp/err")"
run "$p2geom" classify "0, -1, 3," "1, 0, 4," 0 0 1
[ "$rc" -eq 0 ] || fail "commas and blanks in argv: $rc $(cat "$tmp/err")"
printf '1 1\n' | "$p2geom" map 2,0,1,0,2,0,0,0,1 >"$tmp/out" 2>"$tmp/err"
[ "$(cat "$tmp/out")" = "3 2" ] || fail "map with commas: $(cat "$tmp/out" "$tmp/err")"

# one grammar: a subnormal is a number (strtod's ERANGE on underflow is no
# error), hexadecimal floats are numbers, nan and overflow are refused by
# every reader with the same words
printf '1e-310 0\n' | "$p2geom" map 1 0 0 0 1 0 0 0 1 >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 0 ] && [ "$(cat "$tmp/out")" = "9.9999999999999694e-311 0" ] \
    || fail "subnormal on stdin: exit $rc, $(cat "$tmp/out" "$tmp/err")"
printf '2 0\n' | "$p2geom" map 0x1p-1 0 0 0 1 0 0 0 1e-310 >"$tmp/out" 2>"$tmp/err"
[ "$?" -eq 0 ] || fail "hex and subnormal in argv: $(cat "$tmp/err")"
for bad in nan -inf 1e400; do
    why="not a finite number"
    [ "$bad" = 1e400 ] && why="out of the range of a double"
    run "$p2geom" classify 1 0 0 0 1 0 0 0 "$bad"
    [ "$rc" -eq 2 ] && has "'$bad' is $why" "$tmp/err" || fail "classify $bad: $rc $(cat "$tmp/err")"
    printf "0 0\n$bad 1\n" | "$p2geom" map 1 0 0 0 1 0 0 0 1 >/dev/null 2>"$tmp/err"
    [ "$?" -eq 2 ] && has "<stdin>:2: '$bad' is $why" "$tmp/err" || fail "map stdin $bad: $(cat "$tmp/err")"
done

# a NUL byte inside a line is an error, not the end of the line
printf '0 0\n1 1\000 7 7\n' | "$p2geom" map 1 0 0 0 1 0 0 0 1 >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && has "<stdin>:2: a NUL byte" "$tmp/err" || fail "NUL byte: exit $rc, $(cat "$tmp/err")"
printf '1 0 0 0 1 0\000 0 0 1\n' | "$p2geom" classify >/dev/null 2>"$tmp/err"
[ "$?" -eq 2 ] || fail "NUL byte in the matrix on stdin"

# header lines: skipped, reported once; a bad line after the data is an error
printf 'x,y,xp,yp\n"a","b","c","d"\n0 0 1 0\n1 0 3 0\n0 1 1 2\n1 1 3 2\n' >"$tmp/h.csv"
run "$p2geom" estimate --refine none "$tmp/h.csv"
[ "$rc" -eq 0 ] || fail "header lines: exit $rc, $(cat "$tmp/err")"
[ "$(grep -c header "$tmp/err")" -eq 1 ] || fail "header lines: not reported once: $(cat "$tmp/err")"
printf '0 0 1 0\nx y u v\n' >"$tmp/late.csv"
run "$p2geom" estimate "$tmp/late.csv"
[ "$rc" -eq 2 ] && has "late.csv:2: 'x' is not a finite number" "$tmp/err" || fail "late header: $(cat "$tmp/err")"

# a line before the data with one number and one bad field is a row in
# error, not a header that would drop it
printf '0 0 1 x\n1 0 3 0\n0 1 1 2\n1 1 3 2\n2 3 5 6\n' >"$tmp/first.csv"
run "$p2geom" estimate "$tmp/first.csv"
[ "$rc" -eq 2 ] && has "first.csv:1: 'x' is not a finite number" "$tmp/err" || fail "bad first row: $rc $(cat "$tmp/err")"
printf 'l.5 0 1 0\n1 0 3 0\n0 1 1 2\n1 1 3 2\n2 3 5 6\n' >"$tmp/typo.csv"
run "$p2geom" estimate "$tmp/typo.csv"
[ "$rc" -eq 2 ] && has "typo.csv:1: 'l.5' is not a finite number" "$tmp/err" || fail "typo in the first row: $rc $(cat "$tmp/err")"

# a number field of any length: 600 digits, on the first line and after,
# in a file, on stdin and in argv
long1=$(printf '1.%0600d' 0)
long0=$(printf '0.%0600d' 0)
printf '%s 0 1 0\n1 0 3 %s\n0 1 1 2\n1 1 3 2\n2 3 5 6\n' "$long0" "$long0" >"$tmp/long.csv"
run "$p2geom" estimate --refine none "$tmp/long.csv"
[ "$rc" -eq 0 ] && ! has header "$tmp/err" || fail "600-digit fields in a file: $rc $(cat "$tmp/err")"
printf '%s %s\n' "$long1" "$long0" | "$p2geom" map 1 0 0 0 1 0 0 0 1 >"$tmp/out" 2>"$tmp/err"
[ "$(cat "$tmp/out")" = "1 0" ] || fail "600-digit fields on stdin: $(cat "$tmp/out" "$tmp/err")"
run "$p2geom" classify "$long1" 0 0 0 1 0 0 0 "$long1"
[ "$rc" -eq 0 ] && has "class: euclidean" "$tmp/out" || fail "600-digit fields in argv: $rc $(cat "$tmp/out" "$tmp/err")"
printf '%s0x 0\n' "$long1" | "$p2geom" map 1 0 0 0 1 0 0 0 1 >/dev/null 2>"$tmp/err"
[ "$?" -eq 2 ] && has "<stdin>:1: '1.0000000000000000000000000000000000000000000000...' is not a finite number" "$tmp/err" \
    || fail "a long bad field: $(cat "$tmp/err")"

# --json for every subcommand: one JSON object
printf '0 0 1 0\n1 0 3 0\n0 1 1 2\n1 1 3 2\n2 3 5 6\n' >"$tmp/m.txt"
ex="1.707 0.586 1.0 2.707 8.242 2.0 1.0 2.0 1.0"
for c in "classify --json $ex" "decompose --json $ex" "decompose --json --order PAS $ex" \
         "demo --json" "estimate --json $tmp/m.txt" "version --json"; do
    run "$p2geom" $c
    [ "$rc" -eq 0 ] && json "$tmp/out" || fail "$c: exit $rc, not JSON: $(head -c 300 "$tmp/out")"
done
printf '0 0\n1 1\n' | "$p2geom" map --json 1 0 1 0 1 0 1 0 0 >"$tmp/out" 2>/dev/null
[ "$?" -eq 1 ] && json "$tmp/out" && has '"ideal": true' "$tmp/out" || fail "map --json: $(cat "$tmp/out")"
python3 - "$tmp/out" <<'PY' || fail "map --json: not the points expected"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["ideal"] == 1 and d["points"][0] == {"x": 1, "y": 0, "ideal": True}
assert d["points"][1] == {"x": 2, "y": 1, "ideal": False}
PY

# a failed write (a full disk) is an error with a message, not exit 0
if [ -w /dev/full ]; then
    for c in "demo" "version" "classify $ex" "estimate --json $tmp/m.txt"; do
        "$p2geom" $c >/dev/full 2>"$tmp/err"
        rc=$?
        [ "$rc" -eq 1 ] && has "error writing the output" "$tmp/err" || fail "$c > /dev/full: exit $rc, $(cat "$tmp/err")"
    done
    seq 1 20000 | sed 's/$/ 1/' | "$p2geom" map 1 0 0 0 1 0 0 0 1 >/dev/full 2>"$tmp/err"
    [ "$?" -eq 1 ] || fail "map of 20000 points > /dev/full"
    "$p2geom" --help >/dev/full 2>/dev/null && fail "--help > /dev/full: exit 0"
else
    echo "skip: no writable /dev/full"
fi

[ "$fails" -eq 0 ] && echo "cli common: all checks passed"
exit "$fails"
