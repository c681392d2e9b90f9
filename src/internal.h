/*
 * internal.h — private helpers shared by the library's sources.
 * Nothing here is part of the ABI.
 */
#ifndef P2_INTERNAL_H
#define P2_INTERNAL_H

#include <math.h>
#include <stddef.h>

#include "p2geom.h"

/* Return P2_EINVAL from the calling function when a pointer is NULL. */
#define P2_REQUIRE(cond) do { if (!(cond)) return P2_EINVAL; } while (0)

/* Return P2_ENONFINITE when any of n doubles is NaN or infinite. */
#define P2_REQUIRE_FINITE(p, n) \
    do { if (!p2__all_finite((const double *)(p), (n))) return P2_ENONFINITE; } while (0)

/* A tolerance is a finite number >= 0. */
#define P2_REQUIRE_TOL(tol) \
    do { if (!(isfinite(tol) && (tol) >= 0.0)) return P2_EINVAL; } while (0)

static inline int p2__all_finite(const double *a, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(a[i]))
            return 0;
    return 1;
}

static inline double p2__dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* a x b */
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
    double scale = 0.0;
    for (size_t i = 0; i < n; i++)
        if (fabs(a[i]) > scale)
            scale = fabs(a[i]);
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

/* The larger of two numbers neither of which is NaN: fmax without its
 * libm call (GCC keeps fmax a call unless NaN semantics are given up). */
static inline double p2__max(double a, double b) { return a > b ? a : b; }

/* |x| of the largest entry of a 3x3 matrix (0 for the zero matrix). */
static inline double p2__max_abs9(const p2_mat3 *a)
{
    const double *p = &a->m[0][0];
    double m = 0.0;
    for (int k = 0; k < 9; k++)
        m = p2__max(m, fabs(p[k]));
    return m;
}

/* b = a / (its largest |entry|): every test below is scale-invariant, and
 * working on b keeps squares and determinants clear of overflow.  Returns
 * that largest |entry|, 0 for the zero matrix (b is then not written). */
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

#endif /* P2_INTERNAL_H */
