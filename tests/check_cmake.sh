#!/bin/sh
# The installed CMake package: `meson install` into a scratch tree, then
# find_package(p2geom) from a CMake project there (the files are
# relocatable, so the DESTDIR tree works as a prefix): p2geom::p2geom and
# p2geom::p2geom_static build and run the C example, the version file
# accepts 1.x and refuses 2.0.
#   sh check_cmake.sh BUILD_ROOT SOURCE_ROOT
set -eu
build=$1 src=$2
command -v cmake >/dev/null || { echo "no cmake: skipped"; exit 77; }
unset LD_LIBRARY_PATH  # meson test sets it to the build tree
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
DESTDIR="$tmp/dest" meson install -C "$build" --quiet --no-rebuild >/dev/null
prefix=$(meson introspect "$build" --buildoptions \
    | python3 -c 'import json, sys; print(next(o["value"] for o in json.load(sys.stdin) if o["name"] == "prefix"))')
root=$tmp/dest$prefix
config=$(find "$root" -name p2geomConfig.cmake)
[ -n "$config" ] || { echo "no p2geomConfig.cmake installed"; exit 1; }
[ -f "$(dirname "$config")/p2geomConfigVersion.cmake" ] || { echo "no p2geomConfigVersion.cmake"; exit 1; }

project() { # DIR VERSION TARGET
    mkdir -p "$1"
    cp "$src/examples/c/example.c" "$1/"
    cat >"$1/CMakeLists.txt" <<CM
cmake_minimum_required(VERSION 3.13)
project(check LANGUAGES C)
find_package(p2geom $2 REQUIRED)
add_executable(check example.c)
target_link_libraries(check PRIVATE $3)
CM
}
fails=0
for target in p2geom::p2geom p2geom::p2geom_static; do
    d=$tmp/$(echo "$target" | tr : _)
    project "$d" 1.0 "$target"
    if cmake -S "$d" -B "$d/b" -DCMAKE_PREFIX_PATH="$root" >"$d/log" 2>&1 \
            && cmake --build "$d/b" >>"$d/log" 2>&1 && out=$("$d/b/check"); then
        before=$fails
        echo "$out" | grep -q "^p2geom " || { echo "$target: prints $out"; fails=$((fails + 1)); }
        if [ "$target" = p2geom::p2geom_static ]; then
            ! ldd "$d/b/check" | grep -q libp2geom || { echo "$target: linked the shared library"; fails=$((fails + 1)); }
        else
            ldd "$d/b/check" | grep -q "libp2geom.so.1 => $root" \
                || { echo "$target: not run against the installed library"; ldd "$d/b/check"; fails=$((fails + 1)); }
        fi
        [ "$fails" -ne "$before" ] || echo "ok $target"
    else
        echo "FAIL $target:"; cat "$d/log"; fails=$((fails + 1))
    fi
done
# the version file: 2.0 is another major version
d=$tmp/v2
project "$d" 2.0 p2geom::p2geom
if cmake -S "$d" -B "$d/b" -DCMAKE_PREFIX_PATH="$root" >"$d/log" 2>&1; then
    echo "FAIL find_package(p2geom 2.0) found $(sed -n 's/.*version: //p' "$d/log")"; fails=$((fails + 1))
else
    if grep -q 'considered but not accepted' "$d/log"; then
        echo "ok find_package(p2geom 2.0) refused"
    else
        cat "$d/log"; fails=$((fails + 1))
    fi
fi
echo "cmake: $((3 - fails)) passed, $fails failed"
[ "$fails" -eq 0 ]
