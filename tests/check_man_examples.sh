#!/bin/sh
# Every EXAMPLES display of man/man3 compiles without a warning under
# -Wall -Wextra, as C99 and as C++11.  A display is a fragment: it goes in
# the body of a function, with the usual headers; the identifiers it takes
# from its page's text (h, n, src, ...) are errors that are not counted
# here, every warning is (a {sizeof x} initialiser, say, is
# -Wmissing-field-initializers in C++).
set -u
src=$1
cc=${CC:-cc}
cxx=${CXX:-c++}
tmp=${TMPDIR:-/tmp}/p2geom-man-examples-$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
fails=0 count=0
for page in "$src"/man/man3/*.3; do
    grep -q '^\.Sh EXAMPLES' "$page" || continue
    name=$(basename "$page" .3)
    sed -n '/^\.Sh EXAMPLES/,/^\.Sh [A-Z]/p' "$page" | sed -n '/^\.Bd -literal/,/^\.Ed/p' \
        | grep -v '^\.Bd\|^\.Ed' \
        | sed 's/\\e/\\/g; s/\\-/-/g; s/\\(aq/'"'"'/g; s/\\&//g' >"$tmp/body"
    {
        printf '#include <p2geom.h>\n#include <math.h>\n#include <stdio.h>\n'
        printf '#include <stdlib.h>\n#include <string.h>\n'
        # a whole program stands alone, a fragment is a function's body
        if grep -q 'main(' "$tmp/body"; then
            printf '#line 1 "%s EXAMPLES"\n' "$name"
            cat "$tmp/body"
        else
            printf 'int example(void);\nint example(void)\n{\n#line 1 "%s EXAMPLES"\n' "$name"
            cat "$tmp/body"
            printf 'return 0;\n}\n'
        fi
    } >"$tmp/$name.c"
    count=$((count + 1))
    for lang in c c++; do
        if [ "$lang" = c ]; then
            "$cc" -std=c99 -Wall -Wextra -Wno-unused -Wno-implicit-function-declaration -fsyntax-only -I"$src/include" \
                "$tmp/$name.c" 2>"$tmp/err"
        else
            "$cxx" -x c++ -std=c++11 -Wall -Wextra -Wno-unused -fsyntax-only -I"$src/include" \
                "$tmp/$name.c" 2>"$tmp/err"
        fi
        if grep -q 'warning:' "$tmp/err"; then
            echo "FAIL $name ($lang):"
            grep -A3 'warning:' "$tmp/err"
            fails=$((fails + 1))
        fi
    done
done
echo "man examples: $count pages, $fails warnings"
[ "$count" -gt 0 ] && [ "$fails" -eq 0 ]
