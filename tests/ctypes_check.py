"""Call the installed shared library through ctypes, with no header and no
compiler: the C ABI alone is enough for another runtime to embed p2geom."""
import ctypes
import sys

lib = ctypes.CDLL(sys.argv[1])


class Mat3(ctypes.Structure):
    _fields_ = [("m", (ctypes.c_double * 3) * 3)]


class Vec3(ctypes.Structure):
    _fields_ = [("v", ctypes.c_double * 3)]


lib.p2_version.restype = ctypes.c_char_p
lib.p2_strerror.restype = ctypes.c_char_p
lib.p2_strerror.argtypes = [ctypes.c_int]
for name in ("p2_mat3_inverse", "p2_mat3_mul_vec", "p2_mat3_det"):
    getattr(lib, name).restype = ctypes.c_int
lib.p2_mat3_inverse.argtypes = [ctypes.POINTER(Mat3), ctypes.POINTER(Mat3), ctypes.c_double]
lib.p2_mat3_mul_vec.argtypes = [ctypes.POINTER(Vec3), ctypes.POINTER(Mat3), ctypes.POINTER(Vec3)]
lib.p2_mat3_det.argtypes = [ctypes.POINTER(ctypes.c_double), ctypes.POINTER(Mat3)]

h = Mat3()
for i, row in enumerate(((2, 0, 1), (0, 4, 0), (0, 0, 1))):
    for j, value in enumerate(row):
        h.m[i][j] = value
inv = Mat3()
assert lib.p2_mat3_inverse(ctypes.byref(inv), ctypes.byref(h), 1e-12) == 0
assert (inv.m[0][0], inv.m[0][2], inv.m[1][1]) == (0.5, -0.5, 0.25)

x, y = Vec3((3, 4, 1)), Vec3()
assert lib.p2_mat3_mul_vec(ctypes.byref(y), ctypes.byref(h), ctypes.byref(x)) == 0
assert list(y.v) == [7.0, 16.0, 1.0]

singular = Mat3()
rc = lib.p2_mat3_inverse(ctypes.byref(inv), ctypes.byref(singular), 1e-12)
assert rc == -3, rc  # P2_EDEGENERATE
assert lib.p2_strerror(rc) == b"degenerate configuration"

det = ctypes.c_double()
h.m[1][1] = float("nan")
assert lib.p2_mat3_det(ctypes.byref(det), ctypes.byref(h)) == -2  # P2_ENONFINITE

print("ctypes: p2geom", lib.p2_version().decode(), "called through its C ABI")
