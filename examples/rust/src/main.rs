//! The Rust consumer: an `extern "C"` block over the C ABI, no crate.
use std::ffi::CStr;
use std::os::raw::{c_char, c_double, c_int};
use std::process::exit;

#[repr(C)]
#[derive(Default, Clone, Copy)]
struct Vec3 {
    v: [c_double; 3],
}

#[repr(C)]
#[derive(Default, Clone, Copy)]
struct Mat3 {
    m: [[c_double; 3]; 3],
}

const P2_OK: c_int = 0;

extern "C" {
    fn p2_version() -> *const c_char;
    fn p2_strerror(code: c_int) -> *const c_char;
    fn p2_homography_4pt(h: *mut Mat3, src: *const c_double, dst: *const c_double,
                         tol: c_double) -> c_int;
    fn p2_map_point(out: *mut Vec3, h: *const Mat3, x: *const Vec3, tol: c_double) -> c_int;
    fn p2_join(l: *mut Vec3, x: *const Vec3, y: *const Vec3, tol: c_double) -> c_int;
}

fn text(p: *const c_char) -> String {
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

fn main() {
    let src = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    let dst = [10.0, 10.0, 20.0, 11.0, 21.0, 22.0, 9.0, 19.0];
    let (mut h, mut y, mut l) = (Mat3::default(), Vec3::default(), Vec3::default());
    let x = Vec3 { v: [0.5, 0.5, 1.0] };
    let mut rc = unsafe { p2_homography_4pt(&mut h, src.as_ptr(), dst.as_ptr(), 1e-12) };
    if rc == P2_OK {
        rc = unsafe { p2_map_point(&mut y, &h, &x, 1e-12) };
    }
    if rc != P2_OK {
        eprintln!("{}", text(unsafe { p2_strerror(rc) }));
        exit(1);
    }
    println!("p2geom {}", text(unsafe { p2_version() }));
    println!("H(0.5, 0.5) = ({:.6}, {:.6})", y.v[0] / y.v[2], y.v[1] / y.v[2]);
    rc = unsafe { p2_join(&mut l, &x, &x, 1e-12) };
    println!("join(x, x): {}", text(unsafe { p2_strerror(rc) }));
    exit(if rc == P2_OK { 1 } else { 0 });
}
