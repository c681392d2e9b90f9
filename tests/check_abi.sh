#!/bin/sh
# The built library against the committed ABI baseline: additions are
# fine, an incompatible change fails.  abidiff's exit status is a bit set:
# 1 error, 2 usage error, 4 ABI change, 8 incompatible ABI change.
set -u
src=$1
lib=$2
base=$src/abi/libp2geom.abi
command -v abidiff >/dev/null || { echo "abidiff not found (abigail-tools)"; exit 1; }
[ -f "$base" ] || { echo "no baseline $base"; exit 1; }
abidiff --headers-dir2 "$src/include" "$base" "$lib"
rc=$?
if [ $((rc & 11)) -ne 0 ]; then
    echo "abidiff: exit $rc: incompatible change or error against $base"
    exit 1
fi
[ $((rc & 4)) -ne 0 ] && echo "abidiff: compatible additions only"
echo "abi: ok"
exit 0
