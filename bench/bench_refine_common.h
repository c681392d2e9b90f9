/* bench_refine_common.h — timing and seeded data of the refinement benches. */
#ifndef P2_BENCH_REFINE_COMMON_H
#define P2_BENCH_REFINE_COMMON_H

#include <math.h>
#include <stdint.h>
#include <time.h>

#include "p2geom.h"

static inline double br_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct { uint64_t s; } br_rng;

static inline double br_uniform(br_rng *r, double lo, double hi)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) + 0.5) * 1.1102230246251565e-16;
}

static inline double br_normal(br_rng *r)
{
    double u = br_uniform(r, 0, 1), v = br_uniform(r, 0, 1);
    return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

/* a moderately projective map of a 640 x 480 image */
static inline p2_mat3 br_homography(br_rng *r)
{
    p2_mat3 h = {{{1 + 0.1 * br_uniform(r, -1, 1), 0.1 * br_uniform(r, -1, 1), 20 * br_uniform(r, -1, 1)},
                  {0.1 * br_uniform(r, -1, 1), 1 + 0.1 * br_uniform(r, -1, 1), 20 * br_uniform(r, -1, 1)},
                  {3e-4 * br_uniform(r, -1, 1), 3e-4 * br_uniform(r, -1, 1), 1}}};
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
static inline void br_problem(br_rng *r, const p2_mat3 *h, size_t n, double *truth, double *src,
                              double *dst, double sigma, int both)
{
    for (size_t i = 0; i < n; i++) {
        double x = br_uniform(r, 0, 640), y = br_uniform(r, 0, 480);
        truth[2 * i] = x;
        truth[2 * i + 1] = y;
        br_map(dst + 2 * i, h, x, y);
        dst[2 * i] += sigma * br_normal(r);
        dst[2 * i + 1] += sigma * br_normal(r);
        src[2 * i] = x + (both ? sigma * br_normal(r) : 0.0);
        src[2 * i + 1] = y + (both ? sigma * br_normal(r) : 0.0);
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
