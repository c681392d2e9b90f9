#!/bin/sh
# Every EXAMPLES display of man/man3 compiles without a warning under
# -Wall -Wextra, as C99 and as C++11.  A display is a fragment: each goes in
# the body of a function of its own, all in one file with the usual headers
# (a whole program, with main, in a file of its own); the identifiers a
# fragment takes from its page's text (h, n, src, ...) are errors that are
# not counted here, every warning is (a {sizeof x} initialiser, say, is
# -Wmissing-field-initializers in C++).
set -u
src=$1
cc=${CC:-cc}
cxx=${CXX:-c++}
tmp=${TMPDIR:-/tmp}/p2geom-man-examples-$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
head='#include <p2geom.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>'
printf '%s\n' "$head" >"$tmp/fragments.c"
count=0 k=0
for page in "$src"/man/man3/*.3; do
    grep -q '^\.Sh EXAMPLES' "$page" || continue
    name=$(basename "$page" .3)
    sed -n '/^\.Sh EXAMPLES/,/^\.Sh [A-Z]/p' "$page" | sed -n '/^\.Bd -literal/,/^\.Ed/p' \
        | grep -v '^\.Bd\|^\.Ed' \
        | sed 's/\\e/\\/g; s/\\-/-/g; s/\\(aq/'"'"'/g; s/\\&//g' >"$tmp/body"
    count=$((count + 1))
    if grep -q 'main(' "$tmp/body"; then
        k=$((k + 1))
        { printf '%s\n#line 1 "%s EXAMPLES"\n' "$head" "$name"; cat "$tmp/body"; } >"$tmp/prog$k.c"
    else
        { printf 'int example_%s(void);\nint example_%s(void)\n{\n#line 1 "%s EXAMPLES"\n' \
              "$count" "$count" "$name"
          cat "$tmp/body"
          printf 'return 0;\n}\n'; } >>"$tmp/fragments.c"
    fi
done
fails=0
for f in "$tmp"/fragments.c "$tmp"/prog*.c; do
    [ -f "$f" ] || continue
    "$cc" -std=c99 -Wall -Wextra -Wno-unused -Wno-implicit-function-declaration -fsyntax-only \
        -I"$src/include" "$f" >"$tmp/err.c" 2>&1
    "$cxx" -x c++ -std=c++11 -Wall -Wextra -Wno-unused -fsyntax-only -I"$src/include" "$f" \
        >"$tmp/err.c++" 2>&1
    for lang in c c++; do
        if grep -q 'warning:' "$tmp/err.$lang"; then
            echo "FAIL ($lang):"
            grep -A3 'warning:' "$tmp/err.$lang"
            fails=$((fails + 1))
        fi
    done
done
echo "man examples: $count pages, $fails with warnings"
[ "$count" -gt 0 ] && [ "$fails" -eq 0 ]
