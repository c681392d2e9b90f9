#!/bin/sh
# Every man page passes mandoc's linter at warning level.
set -eu
mandir=$1
status=0
count=0
for page in "$mandir"/man1/*.1 "$mandir"/man3/*.3; do
    [ -e "$page" ] || continue
    count=$((count + 1))
    # a .so stub is linted through the page it names
    if head -n 1 "$page" | grep -q '^\.so '; then
        target=$mandir/$(sed -n '1s/^\.so //p' "$page")
        [ -f "$target" ] || { echo "$page: .so target $target missing"; status=1; }
        continue
    fi
    if ! out=$(mandoc -Tlint -Wwarning "$page" 2>&1) || [ -n "$out" ]; then
        echo "$out"
        status=1
    fi
done
[ "$count" -gt 0 ] || { echo "no man pages found in $mandir"; exit 1; }
echo "$count pages checked"
exit $status
