#!/bin/sh
# `meson install --destdir`, then build a C program with nothing but
# pkg-config against the installed tree, run it, and call the installed
# shared library from Python through ctypes.  The installed p2geom and the
# README's C example, built with the README's command, run without
# LD_LIBRARY_PATH (meson test sets one: it is removed here).
set -eu
unset LD_LIBRARY_PATH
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
${CC:-cc} -std=c99 -Wall -Wextra -Wpedantic -Werror $cflags "$src/tests/install_check.c" $libs \
    -Wl,-rpath,"$(pkg-config --variable=libdir p2geom)" -o "$work/prog"
"$work/prog"

# the installed program: its run path is relative to itself, so it finds
# the library installed with it even under a DESTDIR
cli=$(find "$dest" -path '*/bin/p2geom' | head -n 1)
[ -n "$cli" ] || { echo "p2geom not installed"; exit 1; }
ldd "$cli" | grep -F "libp2geom.so.1 => $dest" || { echo "installed p2geom: wrong library"; ldd "$cli"; exit 1; }
"$cli" version | grep -qx "p2geom $(pkg-config --modversion p2geom)" || { echo "installed p2geom fails"; exit 1; }
"$cli" demo >/dev/null

# the README's C example, with the README's command: the example and the
# command line are read from README.md, cc as written there
sed -n '/^```c$/,/^```$/p' "$src/README.md" | sed '1d;$d' >"$work/prog.c"
[ -s "$work/prog.c" ] || { echo "README.md has no C example"; exit 1; }
readme_cc=$(grep -m1 '^    cc .*prog\.c.*pkg-config' "$src/README.md" | sed 's/^    //')
[ -n "$readme_cc" ] || { echo "README.md has no cc command for prog.c"; exit 1; }
echo "README: $readme_cc"
(cd "$work" && eval "$readme_cc") | grep -qx -- "-0.5" || { echo "README C example fails"; exit 1; }

# static linking through pkg-config --static
slibs=$(pkg-config --static --libs p2geom | sed "s|-lp2geom|$static|")
${CC:-cc} -std=c99 $cflags "$src/tests/install_check.c" $slibs -o "$work/prog_static"
"$work/prog_static"

python3 "$src/tests/ctypes_check.py" "$lib"
