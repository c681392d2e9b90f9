/*
 * conic_internal.h — private helpers shared by the conic sources
 * (conic*.c).  Nothing here is part of the ABI: the functions are hidden.
 */
#ifndef P2_CONIC_INTERNAL_H
#define P2_CONIC_INTERNAL_H

#include "internal.h"
#include "dense.h" /* Jacobi */

/*
 * q = sym(c) / |sym(c)|_F, sym(c) = (c + c^T) / 2, the representative of a
 * conic every scale-invariant test of these files works on.  Returns 0 when
 * sym(c) = 0 (no conic), 1 otherwise.  Never overflows.
 */
int p2__conic_unit(double q[3][3], const p2_mat3 *c);

/* c = u v^T + v u^T for the unit vectors u, v of a and b (HZ example 2.8);
 * P2_ENONFINITE, P2_EDEGENERATE when a or b is not finite, or zero. */
int p2__conic_pair(p2_mat3 *c, const double a[3], const double b[3]);

/* p, q: an orthonormal basis of the plane n^T x = 0 (n a unit vector), so
 * that (p, q, n) is a right-handed orthonormal frame. */
void p2__plane_basis(double p[3], double q[3], const double n[3]);

/*
 * The real points s p + t r (p, r orthonormal) of the quadratic form q,
 * q of unit Frobenius norm: the roots of
 *     alpha s^2 + 2 beta s t + gamma t^2 = 0,
 * alpha = p^T q p, beta = p^T q r, gamma = r^T q r.  With m1, m2 the
 * eigenvalues of M = [alpha beta; beta gamma], |m1| >= |m2|:
 *   |m1| <= tol        -> -1, the line lies in the form (M = 0);
 *   |m2| <= tol        ->  1, a double point (tangency), pts[0];
 *   det M < 0          ->  2, two points, pts[0], pts[1];
 *   det M > 0          ->  0, no real point.
 * The points are unit vectors.  -det M = -(m1 m2) is the discriminant,
 * and for a line l with unit normal n, det M = n^T adj(q) n HZ (2.4).
 */
int p2__pencil_points(double pts[2][3], double q[3][3], const double p[3],
                      const double r[3], double tol);

/* x^T q y */
double p2__form(double q[3][3], const double x[3], const double y[3]);

/* a unit homogeneous point with the sign rule of the conic outputs:
 * x3 > 0 when x3 != 0, else the first non-zero coordinate positive */
void p2__point_out(p2_vec3 *out, const double x[3]);

/* the same sign rule for a point already of unit norm */
void p2__point_sign(p2_vec3 *out, const double u[3]);

/*
 * The ellipse fit of p2_conic_fit_ellipse in the data's conditioned frame
 * x^ = s (x - c) (conic_fit.c), after the checks of tol and xy: the
 * coefficients k = (a..f) of HZ (2.1) there and the frame t.  n = 5: the
 * conic through the points when it is an ellipse to tol; n >= 6: the
 * direct fit.
 */
struct p2__sim2;
int p2__ellipse_conditioned(double k[6], struct p2__sim2 *t, size_t n, const double *xy,
                            double tol);

/* The data of a geometric fit (the context of its p2__lsq_eval): n points
 * and their conditioning t. */
struct p2__fit_data {
    const double *xy;
    size_t n;
    const struct p2__sim2 *t;
};

/*
 * The parameters q of a fit in the frame x^ = s (x - c) (nq of them: the
 * centre, nlen lengths, then angles) in the caller's frame, and (rms not
 * NULL) the RMS sqrt(cost / n) / s of its n residuals; P2_ERANGE, nothing
 * written, when one is beyond DBL_MAX (conic_circle.c).
 */
int p2__fit_out(double *out, double *rms, const double *q, int nq, int nlen, double cost,
                size_t n, const struct p2__sim2 *t);

#endif
