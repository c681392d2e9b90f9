// The Node consumer, through koffi: the library is found with pkg-config
// (or $P2GEOM_LIB names it), its functions declared from C prototypes.
'use strict';
const koffi = require('koffi');
const { execFileSync } = require('child_process');

function libraryPath() {
  if (process.env.P2GEOM_LIB) return process.env.P2GEOM_LIB;
  try {
    const dir = execFileSync('pkg-config', ['--variable=libdir', 'p2geom']).toString().trim();
    return dir + '/libp2geom.so.1';
  } catch (e) {
    return 'libp2geom.so.1'; // the dynamic linker's search
  }
}

const lib = koffi.load(libraryPath());
koffi.struct('p2_vec3', { v: koffi.array('double', 3, 'Array') });
koffi.struct('p2_mat3', { m: koffi.array('double', 9, 'Array') }); // row-major 3 x 3
const version = lib.func('const char *p2_version(void)');
const strerror = lib.func('const char *p2_strerror(int code)');
const homography4pt = lib.func(
  'int p2_homography_4pt(_Out_ p2_mat3 *h, const double *src, const double *dst, double tol)');
const mapPoint = lib.func(
  'int p2_map_point(_Out_ p2_vec3 *out, const p2_mat3 *h, const p2_vec3 *x, double tol)');
const join = lib.func(
  'int p2_join(_Out_ p2_vec3 *l, const p2_vec3 *x, const p2_vec3 *y, double tol)');

const src = new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]);
const dst = new Float64Array([10, 10, 20, 11, 21, 22, 9, 19]);
const h = {};
const y = {};
const x = { v: [0.5, 0.5, 1] };
let rc = homography4pt(h, src, dst, 1e-12);
if (rc === 0) rc = mapPoint(y, h, x, 1e-12);
if (rc !== 0) {
  console.error(strerror(rc));
  process.exit(1);
}
console.log(`p2geom ${version()}`);
console.log(`H(0.5, 0.5) = (${(y.v[0] / y.v[2]).toFixed(6)}, ${(y.v[1] / y.v[2]).toFixed(6)})`);
rc = join({}, x, x, 1e-12);
console.log(`join(x, x): ${strerror(rc)}`);
process.exit(rc === 0 ? 1 : 0);
