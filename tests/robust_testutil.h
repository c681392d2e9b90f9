/* robust_testutil.h — matches with outliers for the robust suites. */
#ifndef P2_ROBUST_TESTUTIL_H
#define P2_ROBUST_TESTUTIL_H

#include <string.h>

#include "testutil.h"

#define R_SIZE 1000.0 /* the images are [0, R_SIZE]^2 pixels */

/* the signature of p2_homography_robust and its kin */
typedef int (*robust_fn)(p2_mat3 *, p2_robust_info *, unsigned char *, size_t, const double *,
                         const double *, double, const p2_robust_options *, void *, size_t);

/* the default options and an empty info, their size fields set */
static inline p2_robust_options opts(void)
{
    p2_robust_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    return o;
}

static inline p2_robust_info info0(void)
{
    p2_robust_info i;
    memset(&i, 0, sizeof i);
    i.size = sizeof i;
    return i;
}

/* a homography of a 1000-pixel image with a moderate perspective */
static inline p2_mat3 r_homography(t_rng *r)
{
    p2_mat3 h = {{{1.0 + 0.1 * t_uniform(r, -1, 1), 0.1 * t_uniform(r, -1, 1), 50 * t_uniform(r, -1, 1)},
                  {0.1 * t_uniform(r, -1, 1), 1.0 + 0.1 * t_uniform(r, -1, 1), 50 * t_uniform(r, -1, 1)},
                  {2e-4 * t_uniform(r, -1, 1), 2e-4 * t_uniform(r, -1, 1), 1.0}}};
    return h;
}

static inline void r_map(double *out, const p2_mat3 *h, const double *x)
{
    double w = h->m[2][0] * x[0] + h->m[2][1] * x[1] + h->m[2][2];
    out[0] = (h->m[0][0] * x[0] + h->m[0][1] * x[1] + h->m[0][2]) / w;
    out[1] = (h->m[1][0] * x[0] + h->m[1][1] * x[1] + h->m[1][2]) / w;
}

/*
 * n matches src -> dst = H src, a fraction `outliers` of them (chosen at
 * random, truth[i] = 0) replaced by a uniform point at least `gap` pixels
 * from H src; sigma: Gaussian noise on the inliers' dst.  Returns the
 * number of inliers.
 */
static inline size_t r_matches(t_rng *r, const p2_mat3 *h, size_t n, double outliers, double sigma,
                               double gap, double *src, double *dst, unsigned char *truth)
{
    size_t in = 0;
    for (size_t i = 0; i < n; i++) {
        double *x = src + 2 * i, *y = dst + 2 * i;
        x[0] = t_uniform(r, 0, R_SIZE);
        x[1] = t_uniform(r, 0, R_SIZE);
        r_map(y, h, x);
        truth[i] = t_uniform(r, 0, 1) >= outliers;
        if (truth[i]) {
            y[0] += sigma * t_normal(r);
            y[1] += sigma * t_normal(r);
            in++;
            continue;
        }
        double e[2] = {y[0], y[1]};
        do {
            y[0] = t_uniform(r, 0, R_SIZE);
            y[1] = t_uniform(r, 0, R_SIZE);
        } while (hypot(y[0] - e[0], y[1] - e[1]) < gap);
    }
    return in;
}

/* RMS of |H_est x - H x| over the true inliers */
static inline double r_rms_to_truth(const p2_mat3 *est, const p2_mat3 *h, size_t n,
                                    const double *src, const unsigned char *truth)
{
    double s = 0;
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        if (!truth[i])
            continue;
        double a[2], b[2];
        r_map(a, est, src + 2 * i);
        r_map(b, h, src + 2 * i);
        s += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
        k++;
    }
    return sqrt(s / (double)k);
}

#endif
