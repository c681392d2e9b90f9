#!/bin/sh
# Run by `meson install`: refresh the dynamic linker's cache, so that a
# library installed into a directory it searches (/usr/local/lib/<multiarch>
# on Debian) is found by the programs linked against it at once.  Not for
# a DESTDIR (a staging tree) and not without root (a prefix of one's own,
# where the run path does the work).
[ -n "${DESTDIR:-}" ] && exit 0
[ "$(id -u)" -eq 0 ] || exit 0
PATH=$PATH:/sbin:/usr/sbin
command -v ldconfig >/dev/null 2>&1 || exit 0
ldconfig || true
