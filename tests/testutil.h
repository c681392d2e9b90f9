/* testutil.h — seeded random data and comparisons shared by the suites. */
#ifndef P2_TESTUTIL_H
#define P2_TESTUTIL_H

#include <math.h>
#include <stdint.h>
#include <CUnit/CUnit.h>

#include "p2geom.h"

/* splitmix64: a seeded, portable generator; every suite seeds its own. */
typedef struct { uint64_t s; } t_rng;

static inline uint64_t t_next(t_rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* uniform in [lo, hi) */
static inline double t_uniform(t_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * (double)(t_next(r) >> 11) * 0x1.0p-53;
}

/* standard normal (Box-Muller) */
static inline double t_normal(t_rng *r)
{
    double u = t_uniform(r, 0x1.0p-53, 1.0), v = t_uniform(r, 0.0, 1.0);
    return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

static inline p2_vec3 t_vec3(t_rng *r)
{
    p2_vec3 x = {{t_uniform(r, -1, 1), t_uniform(r, -1, 1), t_uniform(r, -1, 1)}};
    return x;
}

static inline p2_mat3 t_mat3(t_rng *r)
{
    p2_mat3 a;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            a.m[i][j] = t_uniform(r, -1, 1);
    return a;
}

/* a random homography whose condition number is moderate */
static inline p2_mat3 t_homography(t_rng *r)
{
    p2_mat3 h;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            h.m[i][j] = (i == j ? 1.0 : 0.0) + 0.3 * t_uniform(r, -1, 1);
    return h;
}

static inline double t_norm_mat3(const p2_mat3 *a)
{
    double s = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            s += a->m[i][j] * a->m[i][j];
    return sqrt(s);
}

/* max |a - b| / max(|a|_F, |b|_F, tiny) */
static inline double t_rel_diff_mat3(const p2_mat3 *a, const p2_mat3 *b)
{
    double d = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            d = fmax(d, fabs(a->m[i][j] - b->m[i][j]));
    return d / fmax(fmax(t_norm_mat3(a), t_norm_mat3(b)), 1e-300);
}

/* distance of a and b as points of P^8: | a/|a| - s b/|b| |, s the best sign */
static inline double t_proj_dist(const double *a, const double *b, int n)
{
    double na = 0, nb = 0, dot = 0;
    for (int i = 0; i < n; i++) {
        na += a[i] * a[i];
        nb += b[i] * b[i];
        dot += a[i] * b[i];
    }
    na = sqrt(na);
    nb = sqrt(nb);
    double s = dot < 0 ? -1 : 1, d = 0;
    for (int i = 0; i < n; i++) {
        double e = a[i] / na - s * b[i] / nb;
        d += e * e;
    }
    return sqrt(d);
}

#define T_PROJ_DIST_MAT3(a, b) t_proj_dist(&(a)->m[0][0], &(b)->m[0][0], 9)
#define T_PROJ_DIST_VEC3(a, b) t_proj_dist((a)->v, (b)->v, 3)

/* H^-1 of a test homography known to be invertible */
static inline p2_mat3 t_inverse(const p2_mat3 *h)
{
    p2_mat3 inv;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&inv, h, 1e-12), P2_OK);
    return inv;
}

/* assert an exact status code */
#define T_STATUS(expr, code) CU_ASSERT_EQUAL((expr), (code))

/* assert that the n bytes at p are unchanged from a copy */
#define T_UNTOUCHED(p, copy) CU_ASSERT(memcmp((p), (copy), sizeof *(p)) == 0)

/* outputs filled with T_CANARY before a call that must fail: still so? */
#define T_CANARY 0xA5
static inline int t_untouched(const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++)
        if (b[i] != T_CANARY)
            return 0;
    return 1;
}

#endif
