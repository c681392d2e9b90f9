/*
 * kernel3.h — the bottom layer of the library (private): the ONE copy of
 * each small idea the other files share.  3-vectors and 3x3 matrices are
 * plain arrays of doubles here (3 and 9, row-major): a p2_mat3 m is
 * passed as &m.m[0][0].  Nothing here calls anything above it.
 *
 *   - the finite test (p2__all_finite) and the ideal test (p2__ideal),
 *     each with one documented rule;
 *   - the named rounding bounds (P2_ROUND_*) and pi (P2_PI);
 *   - the largest |entry| (p2__maxabs, p2__argmax_abs, p2__max_abs9), the
 *     subnormal pre-scale (p2__prescale), the rescalings (p2__rescale,
 *     p2__unit3, p2__normalize_n; exact powers of two are in scale.h);
 *   - dot, cross, norm, product, transpose, adjugate, determinant.
 */
#ifndef P2_KERNEL3_H
#define P2_KERNEL3_H

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "p2geom.h"
#include "compiler.h"

#define P2_PI 3.14159265358979323846

/*
 * Named rounding bounds, as multiples of eps = DBL_EPSILON.
 *
 * P2_ROUND_SUM: the relative error of a short sum of products (a dot
 *   product of 3 terms, an entry of H x) or of a mean: a quantity no larger
 *   than 8 eps times the sum of the magnitudes of its terms is zero to
 *   rounding (its sign and size mean nothing).  The conditioning's
 *   coincidence test and the ideal test of a mapped point use it.
 * P2_ROUND_DET3: the same for the determinant of a 3x3 matrix of unit
 *   Frobenius norm (six triple products): 16 eps.
 * P2_ROUND_PIVOT: a Cholesky pivot of a small dense system (m <= 9) that
 *   is at most 64 eps times the largest diagonal entry is zero.
 */
#define P2_ROUND_SUM   (8.0 * DBL_EPSILON)
#define P2_ROUND_DET3  (16.0 * DBL_EPSILON)
#define P2_ROUND_PIVOT (64.0 * DBL_EPSILON)

/*
 * The finite test: 1 when the n doubles are all finite (no NaN, no
 * infinity).  x - x is 0 for a finite x and NaN otherwise, and a sum with
 * a NaN is NaN: eight independent partial sums, no branch per element, so
 * that the check of a long array vectorises.
 */
static inline int p2__all_finite(const double *a, size_t n)
{
    double s[8] = {0};
    size_t i = 0;
    for (; i + 8 <= n; i += 8)
        for (int l = 0; l < 8; l++)
            s[l] += a[i + l] - a[i + l];
    for (; i < n; i++)
        s[0] += a[i] - a[i];
    return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7])) == 0.0;
}

/*
 * The ideal test: a homogeneous point whose last coordinate w is at most
 * tol times the magnitude `scale` of the rest is a point at infinity,
 *     ideal  <=>  |w| <= tol scale     (and when w is NaN).
 * Two uses, one rule:
 *   - a given point (x, y, w) with the caller's tol: scale = max(|x|, |y|)
 *     (p2_point_is_ideal, the maps, the invariants);
 *   - a computed c = h31 x + h32 y + h33 of a mapped finite point, zero to
 *     rounding: scale = |h31 x| + |h32 y| + |h33|, tol = P2_ROUND_SUM
 *     (p2__ideal_mapped: the residuals and the refinement's costs).
 * Invariant under (x, y, w) -> k (x, y, w) and H -> k H.
 */
static inline int p2__ideal(double w, double scale, double tol)
{
    return !(fabs(w) > tol * scale);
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

/* max |a_i| (0 for n = 0 or a zero vector) */
static inline double p2__maxabs(const double *a, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++)
        m = p2__max(m, fabs(a[i]));
    return m;
}

/* the index of the entry of largest magnitude, the first on ties */
static inline int p2__argmax_abs(const double *a, int n)
{
    int best = 0;
    for (int k = 1; k < n; k++)
        if (fabs(a[k]) > fabs(a[best]))
            best = k;
    return best;
}

/* |x| of the largest entry of a 3x3 matrix (0 for the zero matrix). */
static inline double p2__max_abs9(const p2_mat3 *a)
{
    return p2__maxabs(&a->m[0][0], 9);
}

/*
 * The subnormal pre-scale: a vector whose largest |entry| big is subnormal
 * is first multiplied by this factor 2^600 (exact), or 1 / big overflows
 * and its norm keeps only the few bits of a subnormal.  1 otherwise.
 */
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
    double c0 = a[1] * b[2] - a[2] * b[1];
    double c1 = a[2] * b[0] - a[0] * b[2];
    double c2 = a[0] * b[1] - a[1] * b[0];
    out[0] = c0;
    out[1] = c1;
    out[2] = c2;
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

/*
 * The canonical representative of a homogeneous vector of n <= 9 doubles:
 * unit norm, and its entry of largest magnitude (the first on ties)
 * positive (the rule of p2_mat3_normalize).  out may be a.  Returns 0 for
 * the zero vector (out untouched), 1 otherwise.
 */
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

/*
 * b = a / (its largest |entry|): every test below is scale-invariant, and
 * working on b keeps squares and determinants clear of overflow.  Returns
 * that largest |entry|, 0 for the zero matrix (b is then not written).
 */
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
    double c[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    memcpy(out, c, sizeof c);
}

/* out = a^T (out may be a) */
static inline void p2__transpose3(double *out, const double *a)
{
    double t[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            t[3 * i + j] = a[3 * j + i];
    memcpy(out, t, sizeof t);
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
    double t[9];
    for (int i = 0; i < 3; i++) {
        int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; j++) {
            int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            /* cofactor (i, j), placed at (j, i) */
            t[3 * j + i] = a[3 * i1 + j1] * a[3 * i2 + j2] - a[3 * i1 + j2] * a[3 * i2 + j1];
        }
    }
    memcpy(out, t, sizeof t);
}

static inline double p2__det3(const p2_mat3 *a)
{
    const double (*m)[3] = a->m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
         - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
         + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* |a|_F of a rescaled matrix (entries in [-1, 1], one of them +-1): no
 * overflow, and no underflow that matters */
static inline double p2__frob3(const p2_mat3 *a)
{
    const double *p = &a->m[0][0];
    double s = 0.0;
    for (int i = 0; i < 9; i++)
        s += p[i] * p[i];
    return sqrt(s);
}

/*
 * The scale-invariant singularity test of p2_mat3_inverse(3):
 * r = 3^(3/2) |det a| / |a|_F^3 lies in [0, 1] and behaves like 1/cond(a).
 * a must already be rescaled.
 */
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

#endif /* P2_KERNEL3_H */
