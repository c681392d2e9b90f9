/*
 * estimate_batch.c — the 4-point solve over k quadruples in one call.
 *
 * H_j x_ij ~ x'_ij, i = 1..4, for j = 0..k-1: the inner loop of robust
 * estimation and of any runtime that solves many small problems, which then
 * pays one crossing into the library instead of k.  Each quadruple is
 * solved by p2_homography_4pt(3) itself, so a batch gives bit for bit the
 * answers of k single calls.
 */
#include <stdint.h>

#include "internal.h"

P2_API int p2_homography_4pt_batch(p2_mat3 *h, int *status, size_t k, const double *src,
                                   const double *dst, double tol)
{
    P2_REQUIRE(k == 0 || (h && status && src && dst));
    P2_REQUIRE(k <= SIZE_MAX / (8 * sizeof(double)));
    P2_REQUIRE_TOL(tol);
    /* every input is checked before anything is written */
    P2_REQUIRE_FINITE(src, 8 * k);
    P2_REQUIRE_FINITE(dst, 8 * k);
    for (size_t j = 0; j < k; j++)
        status[j] = p2_homography_4pt(h + j, src + 8 * j, dst + 8 * j, tol);
    return P2_OK;
}
