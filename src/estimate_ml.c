/* estimate_ml.c — the one call most users want: the normalised DLT, then
 * the maximum-likelihood refinement of the chosen noise model. */
#include <stddef.h>
#include <string.h>

#include "internal.h"
#include "orient.h"
#include "refine.h"

P2_API int p2_homography_estimate(p2_mat3 *h, double *src_hat, p2_refine_info *info,
                                  size_t n, const double *src, const double *dst, int cost,
                                  const p2_refine_options *opt, double tol, void *work,
                                  size_t work_size)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE(cost >= P2_COST_NONE && cost <= P2_COST_GOLD);
    P2_REQUIRE(!info || info->size >= offsetof(p2_refine_info, final_rms) + sizeof(double));
    /* every argument checked before the DLT does any work; with
     * P2_COST_NONE opt is not used but checked alike (an input given with a
     * NaN tolerance is refused), against the transfer cost's empty
     * workspace */
    struct p2__refine_args a;
    int rc = p2__refine_args(&a, n, cost == P2_COST_NONE ? P2_COST_TRANSFER : cost, info, opt,
                             work, work_size);
    if (rc != P2_OK)
        return rc;
    p2_mat3 h0;
    rc = p2_homography_dlt(&h0, NULL, n, src, dst, NULL, tol);
    if (rc != P2_OK)
        return rc;
    if (cost != P2_COST_NONE) {
        /* the refinement's natural form (orient.h) at P2_TOL_DEFAULT, which
         * this call's tol changes only where the origin nears the horizon */
        p2_mat3 r;
        rc = p2_homography_refine(&r, src_hat, info, &h0, n, src, dst, cost, opt, work,
                                  work_size);
        if (rc == P2_OK && (rc = p2__natural_scale(&r, n, src, tol)) == P2_OK)
            *h = r;
        return rc;
    }
    /* the DLT alone: its transfer error, NaN when it has no finite value (a
     * point mapped to infinity, which the DLT's algebraic fit does not
     * exclude, or a distance beyond DBL_MAX): never an infinity with P2_OK */
    double rms;
    if (p2_residuals(&rms, NULL, &h0, n, src, dst, NULL, P2_METRIC_TRANSFER) != P2_OK)
        rms = NAN;
    if (src_hat && src_hat != src) /* src_hat may be src itself */
        memcpy(src_hat, src, 2 * n * sizeof *src);
    if (info) {
        info->iterations = 0;
        info->stop = P2_STOP_NONE;
        info->converged = 1;
        info->initial_rms = info->final_rms = rms;
    }
    *h = h0;
    return P2_OK;
}
