"""cffi builder of the p2geom Python binding (API, out-of-line mode).

The cdef is read from the real p2geom.h, between its P2_CDEF markers, so
the binding and the header cannot drift; set_source includes the same
header, so the C compiler checks every declaration cffi was told about.

Used two ways:
  - by meson (gen_cffi.py) to emit the C source of the in-tree module;
  - by setuptools (``pip install ./bindings/python``) against an installed
    library, found with ``pkg-config p2geom`` or under $P2GEOM_PREFIX.
"""
import os
import pathlib
import re
import shlex
import subprocess

import cffi

MODULE = "p2geom._p2geom"


def cdef_from_header(text):
    """The declarations between the P2_CDEF markers, as cffi takes them."""
    body = text.split("/* P2_CDEF_BEGIN */", 1)[1].split("/* P2_CDEF_END */", 1)[0]
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
    body = re.sub(r"//[^\n]*", "", body)
    body = "\n".join(l for l in body.splitlines() if not l.lstrip().startswith("#"))
    return re.sub(r"\b(P2_API|P2_NODISCARD)\b", "", body)


# Helpers compiled into the extension only (not the library, not its ABI),
# in p2geom/_binding.c with their declarations (the cdef) in _binding.h.
_HERE = pathlib.Path(__file__).resolve().parent
BINDING_HELPERS_CDEF = (_HERE / "p2geom" / "_binding.h").read_text()
BINDING_HELPERS_SOURCE = (_HERE / "p2geom" / "_binding.c").read_text()


def make_ffi(header, include_dirs=(), library_dirs=(), rpath=()):
    ffi = cffi.FFI()
    ffi.cdef(cdef_from_header(pathlib.Path(header).read_text()))
    ffi.cdef(BINDING_HELPERS_CDEF)
    ffi.set_source(MODULE, BINDING_HELPERS_SOURCE,
                   include_dirs=list(include_dirs),
                   library_dirs=list(library_dirs),
                   runtime_library_dirs=list(rpath),
                   libraries=["p2geom"])
    return ffi


def _installed():
    """Include and library directories of the installed p2geom."""
    prefix = os.environ.get("P2GEOM_PREFIX")
    if prefix:
        inc = [os.path.join(prefix, "include")]
        libs = [os.path.join(prefix, d) for d in ("lib", "lib64", "lib/x86_64-linux-gnu")
                if os.path.isdir(os.path.join(prefix, d))]
        return inc, libs
    try:
        cflags = subprocess.run(["pkg-config", "--cflags-only-I", "p2geom"], check=True,
                                capture_output=True, text=True).stdout
        ldflags = subprocess.run(["pkg-config", "--libs-only-L", "p2geom"], check=True,
                                 capture_output=True, text=True).stdout
        inc = [f[2:] for f in shlex.split(cflags) if f.startswith("-I")]
        libs = [f[2:] for f in shlex.split(ldflags) if f.startswith("-L")]
        if not inc:
            inc = [subprocess.run(["pkg-config", "--variable=includedir", "p2geom"],
                                  check=True, capture_output=True, text=True).stdout.strip()]
        if not libs:
            libs = [subprocess.run(["pkg-config", "--variable=libdir", "p2geom"],
                                   check=True, capture_output=True, text=True).stdout.strip()]
        return inc, libs
    except (OSError, subprocess.CalledProcessError):
        return ["/usr/local/include"], ["/usr/local/lib", "/usr/local/lib/x86_64-linux-gnu"]


def _header_in(dirs):
    for d in dirs:
        h = pathlib.Path(d) / "p2geom.h"
        if h.is_file():
            return h
    raise RuntimeError("p2geom.h not found in %s: install libp2geom first "
                       "(meson install), or set P2GEOM_PREFIX or PKG_CONFIG_PATH" % dirs)


if __name__ != "__main__" and os.environ.get("P2GEOM_NO_SETUPTOOLS_FFI") is None:
    _inc, _libs = _installed()
    ffibuilder = make_ffi(_header_in(_inc), _inc, _libs, rpath=_libs)
