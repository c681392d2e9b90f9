#!/bin/sh
# Build and run each consumer against the installed libp2geom that
# pkg-config finds (set PKG_CONFIG_PATH for a prefix of your own), without
# LD_LIBRARY_PATH, and check that all print the same.  A language whose
# toolchain is missing is an error unless P2GEOM_EXAMPLES_OPTIONAL=1.
#   sh examples/run.sh [c cxx cmake go rust node]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
unset LD_LIBRARY_PATH
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pkg-config --exists p2geom || { echo "examples: pkg-config finds no p2geom"; exit 1; }
libdir=$(pkg-config --variable=libdir p2geom)
rpath="-Wl,-rpath,$libdir"
langs=${*:-c cxx cmake go rust node}
fails=0 ran=0

have() {
    command -v "$1" >/dev/null 2>&1 && return 0
    if [ "${P2GEOM_EXAMPLES_OPTIONAL:-0}" = 1 ]; then
        echo "examples: $2 skipped, no $1"
    else
        echo "examples: $2: no $1"; fails=$((fails + 1))
    fi
    return 1
}

build_and_run() { # lang
    case $1 in
    c) have "${CC:-cc}" C || return 0
       ${CC:-cc} -std=c99 -Wall -Wextra -Wpedantic -Werror "$here/c/example.c" \
           $(pkg-config --cflags --libs p2geom) "$rpath" -o "$work/c" && "$work/c" ;;
    cxx) have "${CXX:-c++}" C++ || return 0
       ${CXX:-c++} -std=c++11 -Wall -Wextra -Wpedantic -Werror "$here/cxx/example.cpp" \
           $(pkg-config --cflags --libs p2geom) "$rpath" -o "$work/cxx" && "$work/cxx" ;;
    cmake) have cmake CMake || return 0
       have "${CXX:-c++}" CMake || return 0
       # find_package(p2geom) in the prefix pkg-config names
       cmake -S "$here/cmake" -B "$work/cmake" -DCMAKE_BUILD_TYPE=Release \
           -DCMAKE_PREFIX_PATH="$(pkg-config --variable=prefix p2geom)" >"$work/cmake.log" 2>&1 \
           || { cat "$work/cmake.log"; return 1; }
       cmake --build "$work/cmake" >>"$work/cmake.log" 2>&1 || { cat "$work/cmake.log"; return 1; }
       "$work/cmake/p2geom-example" ;;
    go) have go Go || return 0
       cp -r "$here/go" "$work/go-src"
       (cd "$work/go-src" && GOTOOLCHAIN=local GOFLAGS=-mod=mod CGO_LDFLAGS="$rpath" \
           go build -o "$work/go" .) && "$work/go" ;;
    rust) have cargo Rust || return 0
       CARGO_TARGET_DIR="$work/rust-target" cargo build -q --offline \
           --manifest-path "$here/rust/Cargo.toml" && "$work/rust-target/debug/p2geom-example" ;;
    node) have node Node || return 0
       have npm Node || return 0
       cp "$here/node/package.json" "$here/node/index.js" "$work/"
       mkdir -p "$work/node" && mv "$work/package.json" "$work/index.js" "$work/node/"
       (cd "$work/node" && npm install --no-audit --no-fund --loglevel=error >/dev/null) \
           && node "$work/node/index.js" ;;
    *) echo "examples: unknown language $1"; return 1 ;;
    esac
}

for lang in $langs; do
    if out=$(build_and_run "$lang" 2>"$work/err"); then
        [ -z "$out" ] && continue  # skipped
        printf '%s\n' "$out" >"$work/$lang.out"
        ran=$((ran + 1))
        if [ -f "$work/first.out" ] && ! cmp -s "$work/first.out" "$work/$lang.out"; then
            echo "FAIL $lang: prints something else:"; cat "$work/$lang.out"; fails=$((fails + 1))
        else
            [ -f "$work/first.out" ] || cp "$work/$lang.out" "$work/first.out"
            echo "ok $lang"
        fi
    else
        echo "FAIL $lang:"; cat "$work/err"; printf '%s\n' "$out"; fails=$((fails + 1))
    fi
done
[ -f "$work/first.out" ] && sed 's/^/    /' "$work/first.out"
echo "examples: $ran passed, $fails failed"
[ "$fails" -eq 0 ]
