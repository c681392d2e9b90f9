"""Emit the C source of the p2geom._p2geom cffi module (meson calls this)."""
import os
import sys

os.environ["P2GEOM_NO_SETUPTOOLS_FFI"] = "1"
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import p2geom_build  # noqa: E402

header, out = sys.argv[1], sys.argv[2]
ffi = p2geom_build.make_ffi(header)
ffi.emit_c_code(out)
