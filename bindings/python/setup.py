"""setuptools glue of the cffi module; see p2geom_build.py for what is built."""
import os
import pathlib
import shutil
import sys

from setuptools import setup
from setuptools.command.build_ext import build_ext
from setuptools.command.sdist import sdist

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import p2geom_build  # noqa: E402


class BuildExtWithLibrary(build_ext):
    """Compile libp2geom's sources into a static archive under the build
    directory and link it into the module, unless linking the installed
    library (P2GEOM_LINK=installed)."""

    def _accepts(self, flags):
        """Whether the compiler takes these flags (a level it cannot build
        is left out, as src/meson.build does)."""
        try:
            from setuptools.errors import CompileError
        except ImportError:  # older setuptools
            from distutils.errors import CompileError
        os.makedirs(self.build_temp, exist_ok=True)
        probe = os.path.join(self.build_temp, "p2geom_flags_probe.c")
        with open(probe, "w", encoding="utf-8") as fh:
            fh.write("int p2geom_flags_probe;\n")
        try:
            self.compiler.compile([probe], output_dir=self.build_temp, extra_postargs=flags)
            return True
        except CompileError:
            return False

    def build_extension(self, ext):
        if ext.name == p2geom_build.MODULE and not p2geom_build.link_installed():
            # the dispatch's levels (src/levels.def): a level's files with
            # its flags, every file told which levels are built
            levels = p2geom_build.library_levels()
            built = {l for l, (flags, _) in levels.items() if self._accepts(flags)}
            macros = p2geom_build.LIBRARY_MACROS + [("P2_BUILD_" + l.upper(), None)
                                                    for l in sorted(built)]
            groups = {None: ([], [])}
            for c in p2geom_build.library_sources():
                level = next((l for l, (_, fs) in levels.items()
                              if pathlib.Path(c).name in fs), None)
                if level is None or level in built:  # a level not built: none of its files
                    groups.setdefault(level, (levels[level][0] if level else [], []))[1].append(c)
            objects = []
            for flags, sources in groups.values():
                objects += self.compiler.compile(
                    sources, output_dir=self.build_temp, macros=macros,
                    include_dirs=[str(p2geom_build.library_source_root() / "include")],
                    extra_postargs=p2geom_build.LIBRARY_CFLAGS + flags, debug=self.debug)
            self.compiler.create_static_lib(objects, "p2geom_bundled",
                                            output_dir=self.build_temp, debug=self.debug)
            archive = os.path.join(self.build_temp,
                                   self.compiler.library_filename("p2geom_bundled"))
            # the archive before the libraries it needs (LAPACKE, libm)
            ext.extra_objects = [archive] + list(ext.extra_objects or [])
            # cpu.c's pthread_once
            ext.extra_link_args = list(ext.extra_link_args or []) + ["-pthread"]
            if sys.platform.startswith("linux"):  # its symbols stay inside
                ext.extra_link_args = list(ext.extra_link_args or []) + [
                    "-Wl,--exclude-libs,ALL"]
        super().build_extension(ext)


class SdistWithLibrary(sdist):
    """An sdist that carries the library's sources in libp2geom/, so that
    it builds anywhere (nothing is copied into the source tree)."""

    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, files)
        dest = pathlib.Path(base_dir) / "libp2geom"
        root = p2geom_build.library_source_root()
        (dest / "include").mkdir(parents=True, exist_ok=True)
        shutil.copy2(root / "include" / "p2geom.h", dest / "include")
        shutil.copytree(root / "src", dest / "src", dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("meson.build", "*.map"))  # levels.def stays


setup(
    cffi_modules=["p2geom_build.py:ffibuilder"],
    cmdclass={"build_ext": BuildExtWithLibrary, "sdist": SdistWithLibrary},
    options={
        # one wheel for every CPython >= 3.9 (the module uses the limited API)
        "bdist_wheel": {"py_limited_api": "cp39"},
        # always rebuild: a build/ left by an earlier install must not keep
        # its objects or the run path of a prefix that is gone
        "build_ext": {"force": True},
    },
)
