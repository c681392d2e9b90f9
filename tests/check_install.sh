#!/bin/sh
# `meson install --destdir`, then build a C program with nothing but
# pkg-config against the installed tree, run it, and call the installed
# shared library from Python through ctypes.
set -eu
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
dest=$work/root
meson install -C "$build" --destdir "$dest" --no-rebuild --quiet
pc=$(find "$dest" -name p2geom.pc | head -n 1)
[ -n "$pc" ] || { echo "p2geom.pc not installed"; exit 1; }
lib=$(find "$dest" -name 'libp2geom.so.1' | head -n 1)
[ -n "$lib" ] || { echo "libp2geom.so.1 not installed"; exit 1; }
static=$(find "$dest" -name 'libp2geom.a' | head -n 1)
[ -n "$static" ] || { echo "libp2geom.a not installed"; exit 1; }
find "$dest" -path '*/man3/p2geom.3' | grep -q . || { echo "man pages not installed"; exit 1; }
find "$dest" -path '*/include/p2geom.h' | grep -q . || { echo "header not installed"; exit 1; }

export PKG_CONFIG_PATH="$(dirname "$pc")"
export PKG_CONFIG_SYSROOT_DIR="$dest"
cflags=$(pkg-config --cflags p2geom)
libs=$(pkg-config --libs p2geom)
echo "pkg-config: $cflags $libs"
${CC:-cc} -std=c99 -Wall -Wextra -Wpedantic -Werror $cflags "$src/tests/install_check.c" $libs -o "$work/prog"
LD_LIBRARY_PATH="$(dirname "$lib")" "$work/prog"

# static linking through pkg-config --static
slibs=$(pkg-config --static --libs p2geom | sed "s|-lp2geom|$static|")
${CC:-cc} -std=c99 $cflags "$src/tests/install_check.c" $slibs -o "$work/prog_static"
"$work/prog_static"

python3 "$src/tests/ctypes_check.py" "$lib"
