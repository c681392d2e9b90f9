/*
 * hierarchy_internal.h — helpers shared by hierarchy.c, decompose.c,
 * invariant.c and p1.c.  Nothing here is part of the ABI.
 */
#ifndef P2_HIERARCHY_INTERNAL_H
#define P2_HIERARCHY_INTERNAL_H

#include "internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* |x| of the largest entry of a 3x3 matrix (0 for the zero matrix). */
static inline double p2__max_abs9(const p2_mat3 *a)
{
    double m = 0.0;
    for (int k = 0; k < 9; k++)
        m = fmax(m, fabs(a->m[k / 3][k % 3]));
    return m;
}

/* b = a / (its largest entry): every test below is scale-invariant, and
 * working on b keeps squares and determinants clear of overflow.  Returns
 * 0 for the zero matrix. */
static inline int p2__rescale(p2_mat3 *b, const p2_mat3 *a)
{
    double m = p2__max_abs9(a);
    if (m == 0.0)
        return 0;
    for (int k = 0; k < 9; k++)
        b->m[k / 3][k % 3] = a->m[k / 3][k % 3] / m;
    return 1;
}

static inline double p2__det3(const p2_mat3 *a)
{
    const double (*m)[3] = a->m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
         - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
         + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

static inline double p2__frob3(const p2_mat3 *a) { return p2__norm(&a->m[0][0], 9); }

/*
 * The scale-invariant singularity test of p2_mat3_inverse(3):
 * r = 3^(3/2) |det a| / |a|_F^3 lies in [0, 1] and behaves like 1/cond(a).
 * a must already be rescaled.
 */
static inline int p2__singular3(const p2_mat3 *a, double tol)
{
    double det = p2__det3(a), n = p2__frob3(a);
    return det == 0.0 || !(fabs(det) > tol * n * n * n / (3.0 * sqrt(3.0)));
}

/*
 * The split of a 2x2 matrix [a b; c d] into a conformal part
 * P = [p -q; q p] = rho_p R(alpha) and an anticonformal part
 * Q = [r w; w -r] = rho_q [cos beta, sin beta; sin beta, -cos beta].
 * Its singular values are rho_p + rho_q and |rho_p - rho_q|, its
 * determinant rho_p^2 - rho_q^2, and |A|_F^2 = 2 (rho_p^2 + rho_q^2): A is a
 * similarity exactly when one part vanishes.
 */
typedef struct {
    double rho_p, alpha; /* conformal: scale and angle */
    double rho_q, beta;  /* anticonformal: scale and twice the mirror angle */
} p2__conformal;

static inline p2__conformal p2__split2(double a, double b, double c, double d)
{
    p2__conformal s;
    double p = 0.5 * (a + d), q = 0.5 * (c - b);
    double r = 0.5 * (a - d), w = 0.5 * (c + b);
    s.rho_p = hypot(p, q);
    s.alpha = atan2(q, p);
    s.rho_q = hypot(r, w);
    s.beta = atan2(w, r);
    return s;
}

/* an angle brought into (-pi, pi] */
static inline double p2__wrap_pi(double a)
{
    a = remainder(a, 2.0 * M_PI);
    if (a <= -M_PI)
        a += 2.0 * M_PI;
    return a;
}

/* |x y| = x1 y2 - x2 y1, the bracket of two points of P^1 (2.5) */
static inline double p2__bracket2(const double *x, const double *y)
{
    return x[0] * y[1] - x[1] * y[0];
}

/* Internal classification shared by p2_classify and the parameter
 * extractions; h is already finite. */
int p2__classify(int *cls, int *orientation, const p2_mat3 *h, double tol);

/* [s R(theta) diag(eps, 1), t; 0 0 1] (2.4.1, 2.8) */
void p2__similarity(p2_mat3 *h, double s, double theta, const double t[2], int eps);

#endif
