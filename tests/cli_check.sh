# Sourced by the CLI test scripts: one case is a name, the exit status it
# must have, a line its output must contain ("" for none) and the command.
# The line is matched whole (grep -x) when check_whole_line=1, else as a
# substring.  A failure prints the output and sets fail=1.
check_whole_line=${check_whole_line:-0}
check() {
    name=$1 want=$2 line=$3
    shift 3
    out=$("$@" 2>&1)
    got=$?
    if [ "$got" -ne "$want" ]; then
        echo "FAIL $name: exit $got, expected $want"; echo "$out"; fail=1; return
    fi
    if [ "$check_whole_line" = 1 ]; then match=-qxF; else match=-qF; fi
    if [ -n "$line" ] && ! printf '%s\n' "$out" | grep $match -- "$line"; then
        echo "FAIL $name: no line '$line' in:"; echo "$out"; fail=1; return
    fi
    echo "ok $name"
}
