/* bench_estimate.h — seeded correspondences for the estimation benchmarks. */
#ifndef P2_BENCH_ESTIMATE_H
#define P2_BENCH_ESTIMATE_H

#include <math.h>
#include <stdint.h>

#include "p2geom.h"
#include "bench_common.h"

static inline double b_now(void) { return bench_now(); }

typedef struct { uint64_t s; } b_rng;

static inline double b_uniform(b_rng *r, double lo, double hi)
{
    return bench_uniform(&r->s, lo, hi);
}

static inline double b_normal(b_rng *r)
{
    double u = b_uniform(r, 1.1102230246251565e-16, 1.0), v = b_uniform(r, 0.0, 1.0);
    return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

/* a homography of an image of 640 x 480 pixels onto another, moderately projective */
static inline p2_mat3 b_homography(b_rng *r)
{
    p2_mat3 h = {{{1 + 0.1 * b_uniform(r, -1, 1), 0.1 * b_uniform(r, -1, 1), 20 * b_uniform(r, -1, 1)},
                  {0.1 * b_uniform(r, -1, 1), 1 + 0.1 * b_uniform(r, -1, 1), 20 * b_uniform(r, -1, 1)},
                  {2e-4 * b_uniform(r, -1, 1), 2e-4 * b_uniform(r, -1, 1), 1}}};
    return h;
}

/* n points in the 640 x 480 image and their images, dst noise sigma pixels */
static inline void b_problem(b_rng *r, const p2_mat3 *h, size_t n, double *src, double *dst,
                             double sigma)
{
    for (size_t i = 0; i < n; i++) {
        double x = b_uniform(r, 0, 640), y = b_uniform(r, 0, 480);
        double z = h->m[2][0] * x + h->m[2][1] * y + h->m[2][2];
        src[2 * i] = x;
        src[2 * i + 1] = y;
        dst[2 * i] = (h->m[0][0] * x + h->m[0][1] * y + h->m[0][2]) / z + sigma * b_normal(r);
        dst[2 * i + 1] = (h->m[1][0] * x + h->m[1][1] * y + h->m[1][2]) / z + sigma * b_normal(r);
    }
}

/* RMS distance between H_est x and H_true x over the n source points */
static inline double b_rms_to_truth(const p2_mat3 *e, const p2_mat3 *h, size_t n, const double *src)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) {
        double x = src[2 * i], y = src[2 * i + 1], p[2][2];
        const p2_mat3 *m[2] = {e, h};
        for (int k = 0; k < 2; k++) {
            double z = m[k]->m[2][0] * x + m[k]->m[2][1] * y + m[k]->m[2][2];
            p[k][0] = (m[k]->m[0][0] * x + m[k]->m[0][1] * y + m[k]->m[0][2]) / z;
            p[k][1] = (m[k]->m[1][0] * x + m[k]->m[1][1] * y + m[k]->m[1][2]) / z;
        }
        s += (p[0][0] - p[1][0]) * (p[0][0] - p[1][0]) + (p[0][1] - p[1][1]) * (p[0][1] - p[1][1]);
    }
    return sqrt(s / (double)n);
}

#endif
