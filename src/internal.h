/*
 * internal.h — the private header every source of the library includes
 * (directly or through the header of its module).  Nothing here is part
 * of the ABI.
 *
 * The layers of src/ and the files of each are written once, in the
 * table of src/README.md, which tests/check_layers.py reads.
 */
#ifndef P2_INTERNAL_H
#define P2_INTERNAL_H

#include <math.h>
#include <stddef.h>

#include "p2geom.h"
#include "compiler.h"
#include "kernel3.h"

/* Return P2_EINVAL from the calling function when a pointer is NULL. */
#define P2_REQUIRE(cond) do { if (!(cond)) return P2_EINVAL; } while (0)

/* p2__all_finite compiled for the vector units of the machine
 * (P2_CLONES), for the long arrays of the batches and the estimators */
int p2__finite_array(const double *a, size_t n);

/* Return P2_ENONFINITE when any of n doubles is NaN or infinite: the inline
 * test for a few, the one compiled for the vector units beyond 16 */
#define P2_REQUIRE_FINITE(p, n) \
    do { \
        size_t n_ = (n); \
        const double *p_ = (const double *)(p); \
        if (!(n_ <= 16 ? p2__all_finite(p_, n_) : p2__finite_array(p_, n_))) \
            return P2_ENONFINITE; \
    } while (0)

/* A tolerance is a finite number >= 0. */
#define P2_REQUIRE_TOL(tol) \
    do { if (!(isfinite(tol) && (tol) >= 0.0)) return P2_EINVAL; } while (0)

#endif /* P2_INTERNAL_H */
