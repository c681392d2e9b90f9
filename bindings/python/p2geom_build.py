"""cffi builder of the p2geom Python binding (API, out-of-line mode).

The cdef is read from the real p2geom.h, between its P2_CDEF markers, so
the binding and the header cannot drift; set_source includes the same
header, so the C compiler checks every declaration cffi was told about.

Used three ways:
  - by meson (gen_cffi.py) to emit the C source of the in-tree module;
  - by setuptools (``pip install ./bindings/python``, a wheel, an sdist):
    the library's C sources, from this source tree (or the copy an sdist
    carries in libp2geom/), are compiled into the extension module itself,
    so that the package needs nothing at run time but LAPACKE.  The
    extension uses the limited C API (abi3): one wheel for every CPython
    >= 3.9;
  - the same with P2GEOM_LINK=installed (or P2GEOM_PREFIX set): the
    extension links the installed libp2geom instead, found with
    ``pkg-config p2geom`` or under $P2GEOM_PREFIX, its directory recorded
    as the run path.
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
# in p2geom/_binding.c and _direct.c (the module p2geom._direct) with their
# declarations (the cdef) in _binding.h.
_HERE = pathlib.Path(__file__).resolve().parent
BINDING_HELPERS_CDEF = (_HERE / "p2geom" / "_binding.h").read_text()
BINDING_HELPERS_SOURCE = "\n".join((_HERE / "p2geom" / f).read_text()
                                   for f in ("_binding.c", "_direct.c"))


def make_ffi(header, include_dirs=(), library_dirs=(), rpath=(), **source_args):
    """The FFI of the binding; source_args go to set_source and replace
    its default of linking libp2geom."""
    ffi = cffi.FFI()
    ffi.cdef(cdef_from_header(pathlib.Path(header).read_text()))
    ffi.cdef(BINDING_HELPERS_CDEF)
    args = dict(include_dirs=list(include_dirs),
                library_dirs=list(library_dirs),
                runtime_library_dirs=list(rpath),
                libraries=["p2geom"])
    args.update(source_args)
    ffi.set_source(MODULE, BINDING_HELPERS_SOURCE, **args)
    return ffi


HERE = pathlib.Path(__file__).resolve().parent


def library_source_root():
    """The directory holding include/p2geom.h and src/*.c: the copy an
    sdist carries, else the source tree this binding lives in."""
    for root in (HERE / "libp2geom", HERE.parent.parent):
        if (root / "include" / "p2geom.h").is_file() and (root / "src").is_dir():
            return root
    raise RuntimeError("the libp2geom sources are not found next to %s; build from the "
                       "p2geom source tree or its sdist, or set P2GEOM_LINK=installed" % HERE)


def _pkg_config(*args):
    try:
        out = subprocess.run(["pkg-config", *args], check=True, capture_output=True,
                             text=True).stdout
        return shlex.split(out)
    except (OSError, subprocess.CalledProcessError):
        return None


# The library's own compile flags (those of src/meson.build that matter):
# its symbols hidden inside the extension, whose one export is PyInit.
# -fno-wrapv: CPython's CFLAGS carry -fwrapv, which setuptools passes to
# every object; signed overflow defined to wrap keeps GCC from reasoning
# about the warp's int loop counters and offsets and doubles the cost of a
# bicubic row.  The library never relies on wrapping (its integer
# arithmetic is checked not to overflow), so the flag is taken back, after
# CPython's (extra_postargs come last, and the last of two such flags wins).
# -ffp-contract=off: no fused multiply-add, so that every level of the
# dispatch gives the bits of the others (src/meson.build's rule).
LIBRARY_MACROS = [("P2GEOM_BUILDING", None), ("P2_API", ""), ("_POSIX_C_SOURCE", "200809L")]
LIBRARY_CFLAGS = ["-std=c99", "-fvisibility=hidden", "-fno-math-errno", "-fno-wrapv",
                  "-ffp-contract=off", "-pthread"]


def library_levels():
    """{level: (compiler flags, files)} of the dispatch's instruction sets
    (src/levels.def), on an x86 machine; {} elsewhere.  A level's files are
    compiled with its flags, and every file with -DP2_BUILD_LEVEL, as
    src/meson.build does."""
    import platform
    if platform.machine().lower() not in ("x86_64", "amd64", "i386", "i686", "x86"):
        return {}
    levels = {}
    with open(library_source_root() / "src" / "levels.def", encoding="utf-8") as fh:
        for line in fh:
            words = line.split()
            if len(words) > 2 and not line.startswith("#"):
                flags, files = levels.setdefault(words[0], ([], []))
                (flags if words[1] == "flags" else files).extend(words[2:])
    return levels


def library_sources():
    """Absolute paths of the library's C sources: setup.py compiles them
    into a static archive that the extension links (setuptools refuses
    absolute paths as an extension's own sources), each level's files with
    its flags (library_levels)."""
    return [str(c) for c in sorted((library_source_root() / "src").glob("*.c"))]


def bundled_ffi():
    """The extension of the bundled library: its header, LAPACKE and libm;
    the archive of library_sources() is added by setup.py's build_ext."""
    root = library_source_root()
    lapacke = _pkg_config("--libs", "lapacke") or ["-llapacke"]
    return make_ffi(
        root / "include" / "p2geom.h",
        include_dirs=[str(root / "include")]
        + [f[2:] for f in (_pkg_config("--cflags-only-I", "lapacke") or [])],
        define_macros=[("P2_API", "")],
        libraries=[f[2:] for f in lapacke if f.startswith("-l")] + ["m"],
        library_dirs=[f[2:] for f in lapacke if f.startswith("-L")],
        py_limited_api=True)


def _installed():
    """Include and library directories of the installed p2geom: under
    $P2GEOM_PREFIX, else as pkg-config says, else /usr/local."""
    prefix = os.environ.get("P2GEOM_PREFIX")
    if prefix:
        libs = [os.path.join(prefix, d) for d in ("lib", "lib64", "lib/x86_64-linux-gnu")
                if os.path.isdir(os.path.join(prefix, d))]
        return [os.path.join(prefix, "include")], libs
    inc = _pkg_config("--variable=includedir", "p2geom")
    libs = _pkg_config("--variable=libdir", "p2geom")
    if inc and libs:
        return inc, libs
    return ["/usr/local/include"], ["/usr/local/lib", "/usr/local/lib/x86_64-linux-gnu"]


def _header_in(dirs):
    for d in dirs:
        h = pathlib.Path(d) / "p2geom.h"
        if h.is_file():
            return h
    raise RuntimeError("p2geom.h not found in %s: install libp2geom first "
                       "(meson install), or set P2GEOM_PREFIX or PKG_CONFIG_PATH" % dirs)


def link_installed():
    """Whether to link the installed libp2geom rather than build it in."""
    return os.environ.get("P2GEOM_LINK") == "installed" or bool(os.environ.get("P2GEOM_PREFIX"))


if __name__ != "__main__" and os.environ.get("P2GEOM_NO_SETUPTOOLS_FFI") is None:
    if link_installed():
        _inc, _libs = _installed()
        ffibuilder = make_ffi(_header_in(_inc), _inc, _libs, rpath=_libs,
                              py_limited_api=True)
    else:
        ffibuilder = bundled_ffi()
