/*
 * refine.c — maximum-likelihood refinement of a homography by
 * Levenberg-Marquardt, written here: the problems are small and
 * structured (8 parameters for H, plus 2 per point for the gold standard,
 * whose normal equations are block-arrow and reduced per point by the
 * Schur complement), so a general least-squares library would only add
 * O(n^2) storage or a dependency.
 *
 * H is kept at |H|_F = 1 in conditioned coordinates and moved in the
 * tangent space of that sphere (8 parameters), so no entry is fixed and
 * h33 = 0 stays reachable.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "orient.h"
#include "refine.h"
#include "refine_lm.h"

#define DEFAULT_MAX_ITER 100
#define DEFAULT_FTOL 1e-10
#define DEFAULT_XTOL 1e-12

/* size of version 1.0 of the structs */
#define OPTIONS_SIZE_1_0 (offsetof(p2_refine_options, xtol) + sizeof(double))
#define INFO_SIZE_1_0 (offsetof(p2_refine_info, final_rms) + sizeof(double))

P2_API int p2_homography_refine_work_size(size_t *bytes, size_t n, int cost)
{
    P2_REQUIRE(bytes && n >= 4);
    P2_REQUIRE(cost >= P2_COST_NONE && cost <= P2_COST_GOLD);
    P2_REQUIRE(n <= SIZE_MAX / (4 * sizeof(double)));
    *bytes = cost == P2_COST_GOLD ? 4 * n * sizeof(double) : 0;
    return P2_OK;
}

/*
 * Does H_0 map a source point to infinity, c = h3 . (x, y, 1) zero to
 * rounding (p2__ideal_mapped), in the data's own coordinates?  When it
 * maps none but the conditioned cost is not finite, H_n = T2 H_0 T1^-1 lost
 * its entries to underflow: H_0 at unit norm cannot hold the map at this
 * scale (p2_homography_dlt(3), Range), which is P2_ERANGE, not an ideal
 * point.
 */
static int maps_to_infinity(const p2_mat3 *h0, size_t n, const double *src)
{
    const double *r3 = h0->m[2];
    for (size_t i = 0; i < n; i++) {
        double x = src[2 * i], y = src[2 * i + 1];
        if (p2__ideal_mapped(r3[0] * x + r3[1] * y + r3[2], r3, x, y))
            return 1;
    }
    return 0;
}

/* The refinement proper, once the arguments are checked and the
 * workspace (4 n doubles for the gold standard, else none) is in buf. */
static int refine(p2_mat3 *h, double *src_hat, p2_refine_info *info, const p2_mat3 *h0,
                  size_t n, const double *src, const double *dst, int cost, int max_iter,
                  double ftol, double xtol, double *buf)
{
    P2_REQUIRE_FINITE(h0->m, 9);
    P2_REQUIRE_FINITE(src, 2 * n);
    P2_REQUIRE_FINITE(dst, 2 * n);

    struct p2__refine_problem p = {n, src, dst, {{0, 0, 1}, {0, 0, 1}}, cost};
    int rc = p2__make_frame(&p.f, n, src, dst, cost != P2_COST_TRANSFER);
    if (rc != P2_OK)
        return rc;
    double hn[9], q[4];
    memcpy(hn, h0->m, sizeof hn);
    /* H_n ~ T2 H T1^-1 */
    p2__sim2 i1 = p2__sim2_inverse(&p.f.t1), i2 = p2__sim2_inverse(&p.f.t2);
    p2__sim2_unmap(hn, hn, &i1, &i2);
    if (!p2__unit(hn))
        return P2_EDEGENERATE;

    /* the gold standard starts from the first-order corrected points */
    double *xhat = buf, *trial = buf ? buf + 2 * n : NULL;
    if (buf)
        for (size_t i = 0; i < n; i++) {
            p2__cond_point(q, &p, i);
            p2__sampson_correct(xhat + 2 * i, hn, q);
        }
    struct p2__lm_result res;
    p2__levenberg_marquardt(&res, hn, &xhat, &trial, &p, max_iter, ftol, xtol);
    if (!isfinite(res.cost0))
        return maps_to_infinity(h0, n, src) ? P2_EIDEAL : P2_ERANGE;

    /* H ~ T2^-1 H_n T1 at unit norm; P2_ERANGE where that norm cannot
     * hold it (p2_homography_dlt(3), Range) */
    p2_mat3 out, hm;
    memcpy(hm.m, hn, sizeof hm.m);
    if ((rc = p2__denormalize(&out, &hm, &p.f.t1, &p.f.t2)) != P2_OK)
        return rc;
    /* the sign that puts most of the images in front (orient.h), from src
     * before src_hat, which may be src itself, is written */
    (void)p2__orient(&out, n, src);
    if ((rc = p2__natural_scale(&out, n, src, P2_TOL_DEFAULT)) != P2_OK)
        return rc;
    if (src_hat)
        for (size_t i = 0; i < n; i++) {
            double c[2];
            if (cost == P2_COST_GOLD) {
                c[0] = xhat[2 * i];
                c[1] = xhat[2 * i + 1];
            } else if (cost == P2_COST_SAMPSON) {
                p2__cond_point(q, &p, i);
                p2__sampson_correct(c, hn, q);
            } else {
                src_hat[2 * i] = src[2 * i];
                src_hat[2 * i + 1] = src[2 * i + 1];
                continue;
            }
            src_hat[2 * i] = p.f.t1.cx + c[0] / p.f.t1.s;
            src_hat[2 * i + 1] = p.f.t1.cy + c[1] / p.f.t1.s;
        }
    *h = out;
    if (info) {
        double k = 1.0 / (p.f.t2.s * sqrt((double)n));
        info->iterations = res.iterations;
        info->stop = res.stop;
        info->converged = res.stop != P2_STOP_MAXITER;
        info->initial_rms = sqrt(res.cost0) * k;
        info->final_rms = sqrt(res.cost) * k;
    }
    return P2_OK;
}

int p2__refine_args(struct p2__refine_args *a, size_t n, int cost, const p2_refine_info *info,
                    const p2_refine_options *opt, const void *work, size_t work_size)
{
    P2_REQUIRE(cost != P2_COST_NONE);
    int rc = p2_homography_refine_work_size(&a->need, n, cost);
    if (rc != P2_OK)
        return rc;
    P2_REQUIRE(!info || info->size >= INFO_SIZE_1_0);
    a->max_iter = DEFAULT_MAX_ITER;
    a->ftol = DEFAULT_FTOL;
    a->xtol = DEFAULT_XTOL;
    if (opt) {
        P2_REQUIRE(opt->size >= OPTIONS_SIZE_1_0 && opt->max_iter >= 0);
        P2_REQUIRE_TOL(opt->ftol);
        P2_REQUIRE_TOL(opt->xtol);
        if (opt->max_iter > 0)
            a->max_iter = opt->max_iter;
        if (opt->ftol > 0)
            a->ftol = opt->ftol;
        if (opt->xtol > 0)
            a->xtol = opt->xtol;
    }
    P2_REQUIRE(!work || work_size >= a->need);
    return P2_OK;
}

P2_API int p2_homography_refine(p2_mat3 *h, double *src_hat, p2_refine_info *info,
                                const p2_mat3 *h0, size_t n, const double *src,
                                const double *dst, int cost, const p2_refine_options *opt,
                                void *work, size_t work_size)
{
    struct p2__refine_args a;
    P2_REQUIRE(h && h0 && src && dst);
    int rc = p2__refine_args(&a, n, cost, info, opt, work, work_size);
    if (rc != P2_OK)
        return rc;
    size_t need = a.need;
    int max_iter = a.max_iter;
    double ftol = a.ftol, xtol = a.xtol;
    double *buf = NULL;
    if (need > 0) {
        buf = work ? (double *)work : malloc(need);
        if (!buf)
            return P2_ENOMEM;
    }
    rc = refine(h, src_hat, info, h0, n, src, dst, cost, max_iter, ftol, xtol, buf);
    if (!work)
        free(buf);
    return rc;
}
