/*
 * scale.h — exact rescaling by powers of two (private; layer 1, the kernel).
 *
 * Homogeneous quantities may be given at any scale, 1e-200 as well as
 * 1e200.  The geometry routines compute on copies scaled by a power of two
 * (exact: only the exponent changes), so that products neither overflow nor
 * underflow, and scale the result back by the matching power of two, which
 * gives bit for bit the product of the unscaled inputs whenever that product
 * is representable, and a positive power-of-two multiple of it otherwise.
 */
#ifndef P2_SCALE_H
#define P2_SCALE_H

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "kernel3.h"

/* 2^k for -1022 <= k <= 1023, built from its bits */
static inline double p2__pow2(int k)
{
    uint64_t bits = (uint64_t)(k + 1023) << 52;
    double r;
    memcpy(&r, &bits, sizeof r);
    return r;
}

/* 2^k a, exact unless the result overflows or is subnormal (ldexp's rule) */
static inline double p2__ldexp(double a, int k)
{
    if (k >= -1022 && k <= 1023)
        return a * p2__pow2(k);
    return ldexp(a, k);
}

/* The e with max |a_i| 2^-e in [0.5, 1) (frexp's); 0 for a zero vector. */
static inline int p2__exponent(const double *a, size_t n)
{
    double m = p2__maxabs(a, n);
    if (m >= DBL_MIN) { /* normal: read the exponent field */
        uint64_t bits;
        memcpy(&bits, &m, sizeof bits);
        return (int)((bits >> 52) & 0x7ff) - 1022;
    }
    int e = 0;
    if (m > 0.0)
        (void)frexp(m, &e);
    return e;
}

/* out = 2^-e a (out may be a) */
static inline void p2__scale_down(double *out, const double *a, size_t n, int e)
{
    for (size_t i = 0; i < n; i++)
        out[i] = p2__ldexp(a[i], -e);
}

/*
 * out = 2^e y, with e clamped so that the largest entry of the result
 * stays a normal finite number (out may be y).
 */
static inline void p2__scale_up(double *out, const double *y, size_t n, int e)
{
    int ey = p2__exponent(y, n);
    if (ey + e > DBL_MAX_EXP)
        e = DBL_MAX_EXP - ey;
    if (ey + e < DBL_MIN_EXP)
        e = DBL_MIN_EXP - ey;
    for (size_t i = 0; i < n; i++)
        out[i] = p2__ldexp(y[i], e);
}

/* s = D a, row i of a scaled by 2^-e_i, e_i
 * the exponent of the row's largest entry: a tiny entry beside a huge one
 * in another row keeps its bits (one scale for all of a would flush it) */
static inline void p2__scale_rows3(p2_mat3 *s, int e[3], const p2_mat3 *a)
{
    for (int i = 0; i < 3; i++) {
        e[i] = p2__exponent(a->m[i], 3);
        p2__scale_down(s->m[i], a->m[i], 3, e[i]);
    }
}

/*
 * out_i = 2^(k_i + s) y_i: entries computed at exponents of their own (rows
 * of H scaled separately, so that a tiny entry beside a huge one is not
 * flushed), brought to one scale.  s = 0 when the largest entry is
 * representable, which gives every entry exactly (rounded once if it is
 * subnormal); otherwise s brings the largest to the edge of the range, as
 * p2__scale_up does.  Returns the exponent of the largest entry before s
 * (INT_MIN when every y_i is zero).
 */
static inline int p2__scale_up_each(double *out, const double *y, const int *k, size_t n)
{
    int top = INT_MIN;
    for (size_t i = 0; i < n; i++)
        if (y[i] != 0.0) {
            int e = p2__exponent(&y[i], 1) + k[i];
            top = e > top ? e : top;
        }
    int s = 0;
    if (top != INT_MIN && top > DBL_MAX_EXP)
        s = DBL_MAX_EXP - top;
    if (top != INT_MIN && top < DBL_MIN_EXP)
        s = DBL_MIN_EXP - top;
    for (size_t i = 0; i < n; i++)
        out[i] = p2__ldexp(y[i], k[i] + s);
    return top;
}

/*
 * The Euclidean norm of a vector already scaled by p2__exponent (entries at
 * most 1 in magnitude, so the sum of squares cannot overflow): a plain
 * square root, unless the sum is so small that squares may have underflowed.
 */
static inline double p2__norm_scaled(const double *a, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
        s += a[i] * a[i];
    if (s < 0x1p-900)
        return p2__norm(a, n);
    return sqrt(s);
}

#endif /* P2_SCALE_H */
