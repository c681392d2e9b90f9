/*
 * internal.h — the private header every source of the library includes
 * first.  Nothing here is part of the ABI.
 *
 * The layers of src/ (src/README.md says more).  A file includes only
 * headers of its own layer or of the layers below it; no circles.
 *
 *   1. kernel        compiler.h (attribute and clone macros), kernel3.h
 *                    (3x3 helpers, finite and ideal tests, rounding bounds,
 *                    exact powers of two), this header (argument checks)
 *   2. linear algebra svd.h / svd.c (the one door to LAPACKE), svd_tri.c,
 *                    qr.h / qr.c (streaming Householder QR), lm.h / lm.c (the one
 *                    Levenberg-Marquardt iteration, models by callbacks)
 *   3. conditioning  condition.h / normalize.c: the one similarity object
 *                    p2__sim2 and its constructors
 *   4. geometry      mat3.c, incidence.c, map.c, map_batch.c, hierarchy*.c,
 *                    invariant.c, decompose.c, p1.c, conic*.c
 *   5. estimation    estimate_dlt.h / estimate_dlt.c (the DLT driver) and
 *                    its row functions (estimate_dlt.c, estimate_affine.c,
 *                    estimate_p1.c, estimate_lines.c), estimate_4pt.c,
 *                    residual*.c, refine*.c, estimate_ml.c, and the robust
 *                    driver robust.c over its model table (robust.h:
 *                    robust_models.c, robust_sample.c, robust_score.c,
 *                    robust_sprt.c), orient.h/.c (the sign rule), and the
 *                    camera from a plane homography (camera.h, camera_*.c)
 *   6. images        warp*.c, rectify*.c
 * tests/check_layers.py (the layers test) holds this table.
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

/* Solve a x = b for a symmetric positive definite m x m a (m <= 9,
 * row-major) by Cholesky; 0 when a is not positive definite to rounding
 * (a pivot <= P2_ROUND_PIVOT times the largest diagonal entry). */
int p2__spd_solve(double *x, const double *a, const double *b, int m);

/* A tolerance is a finite number >= 0. */
#define P2_REQUIRE_TOL(tol) \
    do { if (!(isfinite(tol) && (tol) >= 0.0)) return P2_EINVAL; } while (0)

#endif /* P2_INTERNAL_H */
