// The Go consumer, through cgo: the flags come from pkg-config, the run
// path from CGO_LDFLAGS (see ../README.md).
package main

/*
#cgo pkg-config: p2geom
#include <p2geom.h>
*/
import "C"

import (
	"fmt"
	"os"
)

func main() {
	src := []C.double{0, 0, 1, 0, 1, 1, 0, 1}
	dst := []C.double{10, 10, 20, 11, 21, 22, 9, 19}
	var h C.p2_mat3
	var y, l C.p2_vec3
	x := C.p2_vec3{v: [3]C.double{0.5, 0.5, 1}}
	rc := C.p2_homography_4pt(&h, &src[0], &dst[0], 1e-12)
	if rc == C.P2_OK {
		rc = C.p2_map_point(&y, &h, &x, 1e-12)
	}
	if rc != C.P2_OK {
		fmt.Fprintln(os.Stderr, C.GoString(C.p2_strerror(rc)))
		os.Exit(1)
	}
	fmt.Printf("p2geom %s\n", C.GoString(C.p2_version()))
	fmt.Printf("H(0.5, 0.5) = (%.6f, %.6f)\n", float64(y.v[0]/y.v[2]), float64(y.v[1]/y.v[2]))
	rc = C.p2_join(&l, &x, &x, 1e-12)
	fmt.Printf("join(x, x): %s\n", C.GoString(C.p2_strerror(rc)))
	if rc != C.P2_EDEGENERATE {
		os.Exit(1)
	}
}
