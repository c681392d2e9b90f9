/*
 * hierarchy_internal.h — helpers shared by hierarchy.c, decompose.c,
 * invariant.c and p1.c.  Nothing here is part of the ABI.
 */
#ifndef P2_HIERARCHY_INTERNAL_H
#define P2_HIERARCHY_INTERNAL_H

#include "internal.h"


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
    /* on the entries scaled by 2^-e (e the exponent of the largest), so
     * that a + d cannot overflow nor the halves of subnormals round; the
     * angles do not depend on the scale, the rho are 2^e times the scaled */
    double m[4] = {a, b, c, d};
    int e = p2__exponent(m, 4);
    p2__scale_down(m, m, 4, e);
    p2__conformal s;
    double p = 0.5 * (m[0] + m[3]), q = 0.5 * (m[2] - m[1]);
    double r = 0.5 * (m[0] - m[3]), w = 0.5 * (m[2] + m[1]);
    s.rho_p = p2__ldexp(hypot(p, q), e);
    s.alpha = atan2(q, p);
    s.rho_q = p2__ldexp(hypot(r, w), e);
    s.beta = atan2(w, r);
    return s;
}

/* an angle brought into (-pi, pi] */
static inline double p2__wrap_pi(double a)
{
    a = remainder(a, 2.0 * P2_PI);
    if (a <= -P2_PI)
        a += 2.0 * P2_PI;
    return a;
}

/* |x y| = x1 y2 - x2 y1, the bracket of two points of P^1 (HZ §2.5) */
static inline double p2__bracket2(const double *x, const double *y)
{
    return x[0] * y[1] - x[1] * y[0];
}

/*
 * The cross ratio (a b) / (c d) of four brackets (HZ §2.5), on their mantissas
 * with the exponents summed apart, so that a product of two brackets does
 * not underflow where the quotient does not; P2_ERANGE when the quotient
 * exceeds DBL_MAX (c or d nonzero but below DBL_MAX / DBL_MIN of a b).
 */
static inline int p2__cross_quotient(double *cr, double a, double b, double c, double d)
{
    double m[4] = {a, b, c, d};
    int e[4];
    for (int k = 0; k < 4; k++)
        m[k] = frexp(m[k], &e[k]);
    double r = ldexp(m[0] * m[1] / (m[2] * m[3]), e[0] + e[1] - e[2] - e[3]);
    return p2__put_finite(cr, &r, 1, P2_ERANGE);
}

/* Internal classification shared by p2_classify and the parameter
 * extractions; h is already finite. */
int p2__classify(int *cls, int *orientation, const p2_mat3 *h, double tol);

/* [s R(theta) diag(eps, 1), t; 0 0 1] (2.4.1, 2.8) */
void p2__similarity(p2_mat3 *h, double s, double theta, const double t[2], int eps);

/* A and t of an H in class `most` or below, at the scale h33 = 1, after
 * the checks of tol and h (hierarchy.c); P2_EINVAL for an H above that
 * class. */
int p2__affine_view(p2_mat2 *a, double t[2], const p2_mat3 *h, double tol, int most);

#endif
