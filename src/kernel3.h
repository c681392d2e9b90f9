/*
 * kernel3.h — the bottom layer (private): the ONE copy of each small idea
 * the other files share.  3x3 matrices are 9 row-major doubles here (pass
 * &m.m[0][0]).  The finite test, the output rule and the ideal test, each
 * with one rule; named rounding bounds; largest entry, negation, subnormal
 * pre-scale, unit vectors, rescalings (exact powers of two at the end); dot,
 * cross, norm, product, transpose, congruence, adjugate, determinant.
 * Nothing here calls anything above it.
 */
#ifndef P2_KERNEL3_H
#define P2_KERNEL3_H

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "p2geom.h"
#include "compiler.h"

#define P2_PI 3.14159265358979323846

/*
 * Rounding bounds.  P2_ROUND_SUM: a short sum of products (an entry of
 * H x, a mean) no larger than 8 eps times the sum of the magnitudes of its
 * terms is zero to rounding.  P2_ROUND_DET3: the same for the determinant
 * of a 3x3 matrix of unit Frobenius norm.  P2_ROUND_PIVOT: a Cholesky pivot
 * of a small system (m <= 9) at most 64 eps times the largest diagonal
 * entry is zero.
 */
#define P2_ROUND_SUM   (8.0 * DBL_EPSILON)
#define P2_ROUND_DET3  (16.0 * DBL_EPSILON)
#define P2_ROUND_PIVOT (64.0 * DBL_EPSILON)

/*
 * The finite test: 1 when the n doubles are all finite.  x 0 is 0 for a
 * finite x and NaN for NaN and infinities, and a sum with a NaN is NaN: no
 * branch per element.  Four partial sums, so that the adds are not one
 * chain of dependent operations (any grouping of the sum gives the same
 * answer).  p2__finite_array is this rule with eight partial sums, compiled
 * for the vector units (kernel3.c), for long arrays; the vector kernels of
 * map_batch.c are this rule too.
 */
static inline int p2__all_finite(const double *a, size_t n)
{
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    size_t m = n - n % 4;
    for (size_t i = 0; i < m; i += 4) {
        s0 += a[i] * 0.0;
        s1 += a[i + 1] * 0.0;
        s2 += a[i + 2] * 0.0;
        s3 += a[i + 3] * 0.0;
    }
    for (size_t i = m; i < n; i++)
        s0 += a[i] * 0.0;
    return (s0 + s1) + (s2 + s3) == 0.0;
}

/*
 * The ideal test: a point whose last coordinate w is at most tol times the
 * magnitude `scale` of the rest is at infinity: ideal <=> !(|w| > tol scale).
 * A given point (x, y, w): scale = max(|x|, |y|) and the caller's tol
 * (p2__ideal_point); a computed c = h31 x + h32 y + h33: scale = |h31 x| +
 * |h32 y| + |h33| and tol = P2_ROUND_SUM (p2__ideal_mapped).  Invariant
 * under x -> k x and H -> k H.
 */
static inline int p2__ideal(double w, double scale, double tol)
{
    return !(fabs(w) > tol * scale);
}

/* The output rule: the n doubles y copied to out when all are finite,
 * P2_OK; else err, out untouched (outputs are never Inf or NaN). */
static inline int p2__put_finite(double *out, const double *y, size_t n, int err)
{
    if (!p2__all_finite(y, n))
        return err;
    memcpy(out, y, n * sizeof *y);
    return P2_OK;
}

/* The larger of two numbers neither of which is NaN: fmax without its
 * libm call (GCC keeps fmax a call unless NaN semantics are given up). */
static inline double p2__max(double a, double b) { return a > b ? a : b; }

/* is c = row3 . (x, y, 1), computed, zero to rounding? (p2__ideal) */
static inline int p2__ideal_mapped(double c, const double row3[3], double x, double y)
{
    return p2__ideal(c, fabs(row3[0] * x) + fabs(row3[1] * y) + fabs(row3[2]), P2_ROUND_SUM);
}

/* is the given point (x, y, w) ideal at tol? (p2__ideal) */
static inline int p2__ideal_point(const double x[3], double tol)
{
    return p2__ideal(x[2], p2__max(fabs(x[0]), fabs(x[1])), tol);
}

/* The one test of the line at infinity, the dual of p2__ideal_point: a
 * given line l = (a, b, c) is at infinity at tol when max(|a|, |b|) <=
 * tol |c|, its direction negligible beside c: the foot of the
 * perpendicular from the origin is beyond 1/tol.  tol = 0: a = b = 0, the
 * one test that no change of frame moves.  Every function that asks
 * whether a line has a direction (p2_line_angle, p2_angle, the distance,
 * the parallels, p2_line_normalize, p2_line_direction) asks this. */
static inline int p2__ideal_line(const double l[3], double tol)
{
    return p2__ideal(p2__max(fabs(l[0]), fabs(l[1])), fabs(l[2]), tol);
}

/* max |a_i| (0 for n = 0 or a zero vector) */
static inline double p2__maxabs(const double *a, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++)
        m = p2__max(m, fabs(a[i]));
    return m;
}

/* a = -a for n doubles */
static inline void p2__negate(double *a, size_t n)
{
    for (size_t i = 0; i < n; i++)
        a[i] = -a[i];
}

/* a is the zero vector: every entry 0 (-0 too) */
static inline int p2__is_zero(const double *a, size_t n) { return p2__maxabs(a, n) == 0.0; }

/* the index of the entry of largest magnitude, the first on ties */
static inline int p2__argmax_abs(const double *a, int n)
{
    int best = 0;
    for (int k = 1; k < n; k++)
        if (fabs(a[k]) > fabs(a[best]))
            best = k;
    return best;
}

/* the largest diagonal entry of the m x m row-major a (NaN-free) */
static inline double p2__max_diag(const double *a, int m)
{
    double big = 0.0;
    for (int i = 0; i < m; i++)
        big = fmax(big, a[m * i + i]);
    return big;
}

/* |x| of the largest entry of a 3x3 matrix (0 for the zero matrix). */
static inline double p2__max_abs9(const p2_mat3 *a)
{
    return p2__maxabs(&a->m[0][0], 9);
}

/* The subnormal pre-scale: 2^600 (exact) for a subnormal largest |entry|
 * big, whose 1 / big overflows and whose norm keeps few bits; else 1. */
static inline double p2__prescale(double big)
{
    return big < DBL_MIN ? 0x1p600 : 1.0;
}

static inline double p2__dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* a x b (out may be a or b) */
static inline void p2__cross3(double out[3], const double a[3], const double b[3])
{
    double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                   a[0] * b[1] - a[1] * b[0]};
    memcpy(out, c, sizeof c);
}

/* sqrt(a^2 + b^2): the formula itself where the squares are in range
 * (neither overflows, and what underflows is below 2^-74 of the sum), hypot,
 * several times slower, elsewhere. */
static inline double p2__hypot(double a, double b)
{
    double s = a * a + b * b;
    return s >= 0x1p-1000 && s <= 0x1p1000 ? sqrt(s) : hypot(a, b);
}

/* Euclidean norm of n doubles, safe from overflow and underflow. */
static inline double p2__norm(const double *a, size_t n)
{
    double scale = p2__maxabs(a, n);
    if (scale == 0.0)
        return 0.0;
    double s = 0.0;
    for (size_t i = 0; i < n; i++) {
        double q = a[i] / scale;
        s += q * q;
    }
    return scale * sqrt(s);
}

static inline double p2__norm3(const double a[3]) { return p2__norm(a, 3); }

/* u_j = a_j / |a_j| for the k vectors a_j of d doubles of a (d <= 3); 0
 * when one of them is zero */
static inline int p2__unit_rows(double *u, const double *a, int k, int d)
{
    for (int j = 0; j < k; j++) {
        double n = p2__norm(a + d * j, (size_t)d);
        if (n == 0.0)
            return 0;
        for (int i = 0; i < d; i++)
            u[d * j + i] = a[d * j + i] / n;
    }
    return 1;
}

/* out = in / |in| (out may be in); returns |in|, 0 for the zero vector
 * (out is then the zero vector).  Never overflows or loses a subnormal's
 * bits. */
static inline double p2__unit3(double out[3], const double in[3])
{
    double big = p2__maxabs(in, 3);
    if (big == 0.0) {
        out[0] = out[1] = out[2] = 0.0;
        return 0.0;
    }
    double pre = p2__prescale(big), inv = 1.0 / (big * pre);
    double y[3] = {in[0] * pre * inv, in[1] * pre * inv, in[2] * pre * inv};
    double n = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]), k = 1.0 / n;
    for (int i = 0; i < 3; i++)
        out[i] = y[i] * k;
    return big * n;
}

/* The canonical representative of n <= 9 homogeneous doubles: unit norm,
 * the entry of largest magnitude (the first on ties) positive.  out may be
 * a.  0 for the zero vector (out untouched), else 1. */
static inline int p2__normalize_n(double *out, const double *a, int n)
{
    int big = p2__argmax_abs(a, n);
    double pre = p2__prescale(fabs(a[big])), b[9];
    for (int k = 0; k < n; k++)
        b[k] = a[k] * pre;
    double norm = p2__norm(b, (size_t)n);
    if (norm == 0.0)
        return 0;
    double k = (b[big] < 0.0 ? -1.0 : 1.0) / norm;
    for (int i = 0; i < n; i++)
        out[i] = b[i] * k;
    return 1;
}

/* b = a / (its largest |entry|), clear of overflow in squares and
 * determinants; returns that entry, 0 for a zero a (b not written). */
static inline double p2__rescale(p2_mat3 *b, const p2_mat3 *a)
{
    double m = p2__max_abs9(a);
    if (m == 0.0)
        return 0.0;
    const double *p = &a->m[0][0];
    double *q = &b->m[0][0];
    double k = 1.0 / m;
    if (isfinite(k))
        for (int i = 0; i < 9; i++)
            q[i] = p[i] * k;
    else /* a subnormal m */
        for (int i = 0; i < 9; i++)
            q[i] = p[i] / m;
    return m;
}

/* out = a b for 3x3 row-major arrays (out may be a or b) */
static inline void p2__mul3(double *out, const double *a, const double *b)
{
    /* written out: as a loop into a temporary array, GCC keeps the loop
     * and copies the array by wider loads than its stores, which stalls */
#define P2_MUL3_IJ(i, j) (a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j])
    double c0 = P2_MUL3_IJ(0, 0), c1 = P2_MUL3_IJ(0, 1), c2 = P2_MUL3_IJ(0, 2);
    double c3 = P2_MUL3_IJ(1, 0), c4 = P2_MUL3_IJ(1, 1), c5 = P2_MUL3_IJ(1, 2);
    double c6 = P2_MUL3_IJ(2, 0), c7 = P2_MUL3_IJ(2, 1), c8 = P2_MUL3_IJ(2, 2);
#undef P2_MUL3_IJ
    out[0] = c0, out[1] = c1, out[2] = c2;
    out[3] = c3, out[4] = c4, out[5] = c5;
    out[6] = c6, out[7] = c7, out[8] = c8;
}

/* out = a^T (out may be a) */
static inline void p2__transpose3(double *out, const double *a)
{
    double t1 = a[1], t2 = a[2], t5 = a[5]; /* written out, as p2__mul3 */
    out[0] = a[0], out[4] = a[4], out[8] = a[8];
    out[1] = a[3], out[2] = a[6], out[5] = a[7];
    out[3] = t1, out[6] = t2, out[7] = t5;
}

/* out = a^T c a, the congruence by which a conic transforms (out may be c) */
static inline void p2__congruence3(double *out, const double *a, const double *c)
{
    double at[9], t[9];
    p2__transpose3(at, a);
    p2__mul3(t, at, c);
    p2__mul3(out, t, a);
}

/* a = (a + a^T) / 2 in place, for an n x n row-major a: a symmetric input
 * stays exactly as it is */
static inline void p2__symmetrize(double *a, int n)
{
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++)
            a[n * i + j] = a[n * j + i] = 0.5 * (a[n * i + j] + a[n * j + i]);
}

/* adj(a) = cof(a)^T, so that a adj(a) = det(a) I (out may be a) */
static inline void p2__adj3(double *out, const double *a)
{
    double t0 = a[4] * a[8] - a[5] * a[7], t1 = a[2] * a[7] - a[1] * a[8], t2 = a[1] * a[5] - a[2] * a[4];
    double t3 = a[5] * a[6] - a[3] * a[8], t4 = a[0] * a[8] - a[2] * a[6], t5 = a[2] * a[3] - a[0] * a[5];
    double t6 = a[3] * a[7] - a[4] * a[6], t7 = a[1] * a[6] - a[0] * a[7], t8 = a[0] * a[4] - a[1] * a[3];
    out[0] = t0, out[1] = t1, out[2] = t2; /* written out, as p2__mul3 */
    out[3] = t3, out[4] = t4, out[5] = t5;
    out[6] = t6, out[7] = t7, out[8] = t8;
}

static inline double p2__det3(const p2_mat3 *a)
{
    const double (*m)[3] = a->m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
         - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
         + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* |a|_F of a rescaled matrix (entries in [-1, 1]) */
static inline double p2__frob3(const p2_mat3 *a)
{
    const double *p = &a->m[0][0];
    double s = 0.0;
    for (int i = 0; i < 9; i++)
        s += p[i] * p[i];
    return sqrt(s);
}

/* The singularity test of p2_mat3_inverse(3) on a rescaled a:
 * r = 3^(3/2) |det a| / |a|_F^3 in [0, 1] behaves like 1/cond(a). */
static inline int p2__singular3_det(const p2_mat3 *a, double tol, double det)
{
    double n = p2__frob3(a);
    return det == 0.0 || !(fabs(det) > tol * n * n * n / (3.0 * sqrt(3.0)));
}

static inline int p2__singular3(const p2_mat3 *a, double tol)
{
    return p2__singular3_det(a, tol, p2__det3(a));
}

/* 3^(3/2) |det a| / |a|_F^3, in [0, 1]: 0 for a singular a (see
 * p2_mat3_inverse); scale-invariant, and safe from overflow */
static inline double p2__det_ratio(const p2_mat3 *a)
{
    p2_mat3 b;
    if (p2__rescale(&b, a) == 0.0)
        return 0.0;
    double n = p2__frob3(&b);
    return fabs(p2__det3(&b)) * 3.0 * sqrt(3.0) / (n * n * n);
}

/* the lower triangle of the n x n row-major a set from its upper one */
static inline void p2__mirror_upper(double *a, int n)
{
    for (int k = 0; k < n; k++)
        for (int l = 0; l < k; l++)
            a[n * k + l] = a[n * l + k];
}

/*
 * Exact rescaling by powers of two.  Homogeneous quantities may come at
 * any scale; the geometry routines compute on copies scaled by a power of
 * two (only the exponent changes), so that products neither overflow nor
 * underflow, and scale the result back: bit for bit the product of the
 * unscaled inputs when representable, a positive power-of-two multiple of
 * it otherwise.
 */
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

/* The e with m 2^-e in [0.5, 1) (frexp's) for an m >= 0; 0 for m = 0. */
static inline int p2__exponent_of(double m)
{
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

/* The e with max |a_i| 2^-e in [0.5, 1) (frexp's); 0 for a zero vector. */
static inline int p2__exponent(const double *a, size_t n)
{
    return p2__exponent_of(p2__maxabs(a, n));
}

/* frexp(d, e) for a finite d, the exponent field read for a normal d */
static inline double p2__frexp(double d, int *e)
{
    if (fabs(d) >= DBL_MIN) {
        uint64_t bits;
        memcpy(&bits, &d, sizeof bits);
        *e = (int)((bits >> 52) & 0x7ff) - 1022;
        bits = (bits & ~(0x7ffull << 52)) | (1022ull << 52);
        memcpy(&d, &bits, sizeof d);
        return d;
    }
    return frexp(d, e);
}

/* out = 2^-e a (out may be a) */
static inline void p2__scale_down(double *out, const double *a, size_t n, int e)
{
    if (-e >= -1022 && -e <= 1023) { /* p2__ldexp's first case, once */
        double k = p2__pow2(-e);
        for (size_t i = 0; i < n; i++)
            out[i] = a[i] * k;
        return;
    }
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

#endif /* P2_KERNEL3_H */
