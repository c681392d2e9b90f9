/* bench_refine_common.h — seeded problems of the refinement benches, with
 * the true points kept and noise in one image or both. */
#ifndef P2_BENCH_REFINE_COMMON_H
#define P2_BENCH_REFINE_COMMON_H

#include <math.h>

#include "bench_estimate.h" /* b_now, b_rng, b_uniform, b_normal */

/* a moderately projective map of a 640 x 480 image */
static inline p2_mat3 br_homography(b_rng *r)
{
    p2_mat3 h = {{{1 + 0.1 * b_uniform(r, -1, 1), 0.1 * b_uniform(r, -1, 1), 20 * b_uniform(r, -1, 1)},
                  {0.1 * b_uniform(r, -1, 1), 1 + 0.1 * b_uniform(r, -1, 1), 20 * b_uniform(r, -1, 1)},
                  {3e-4 * b_uniform(r, -1, 1), 3e-4 * b_uniform(r, -1, 1), 1}}};
    return h;
}

static inline void br_map(double out[2], const p2_mat3 *h, double x, double y)
{
    double w = h->m[2][0] * x + h->m[2][1] * y + h->m[2][2];
    out[0] = (h->m[0][0] * x + h->m[0][1] * y + h->m[0][2]) / w;
    out[1] = (h->m[1][0] * x + h->m[1][1] * y + h->m[1][2]) / w;
}

/* n true points in the image (into truth), their images; noise of sigma
 * pixels on dst, and on src when both */
static inline void br_problem(b_rng *r, const p2_mat3 *h, size_t n, double *truth, double *src,
                              double *dst, double sigma, int both)
{
    for (size_t i = 0; i < n; i++) {
        double x = b_uniform(r, 0, 640), y = b_uniform(r, 0, 480);
        truth[2 * i] = x;
        truth[2 * i + 1] = y;
        br_map(dst + 2 * i, h, x, y);
        dst[2 * i] += sigma * b_normal(r);
        dst[2 * i + 1] += sigma * b_normal(r);
        src[2 * i] = x + (both ? sigma * b_normal(r) : 0.0);
        src[2 * i + 1] = y + (both ? sigma * b_normal(r) : 0.0);
    }
}

/* RMS over the true points of |H_est x - H_true x| */
static inline double br_error(const p2_mat3 *e, const p2_mat3 *h, size_t n, const double *truth)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) {
        double a[2], b[2];
        br_map(a, e, truth[2 * i], truth[2 * i + 1]);
        br_map(b, h, truth[2 * i], truth[2 * i + 1]);
        s += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
    }
    return sqrt(s / (double)n);
}

#endif
