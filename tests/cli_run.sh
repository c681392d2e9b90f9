# Sourced by the CLI test scripts that count their failures: a scratch
# directory $tmp (removed on exit), fail MESSAGE (prints it and counts it
# in $fails), run CMD... (stdout in $tmp/out, stderr in $tmp/err, the exit
# status in $rc) and has TEXT FILE (FILE contains TEXT).
tmp=$(mktemp -d "${TMPDIR:-/tmp}/p2geom-cli-XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?; }
has() { grep -qF -- "$1" "$2"; }
