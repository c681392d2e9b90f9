/*
 * conic_classify.c — the projective and affine classes of a real conic,
 * and the metric properties of a central conic: centre, semi-axes,
 * orientation, and the conic from them.
 *
 * Every test works on the unit representative C^ = sym(C) / |sym(C)|_F
 * with one tolerance tol:
 *   - the rank and the signature come from the eigenvalues of C^, zero when
 *     |lambda_i| <= tol (see conic_degenerate.c for the perturbation bound);
 *   - the affine class from the eigenvalues mu_1, mu_2 (|mu_1| >= |mu_2|) of
 *     the upper-left 2 x 2 block A^ of C^, which is the restriction of C^ to
 *     the line at infinity l_inf = (0, 0, 1) in the orthonormal basis
 *     (1, 0, 0), (0, 1, 0): |mu_1| <= tol, l_inf lies in C; |mu_2| <= tol,
 *     l_inf is tangent to C (parabola) or passes through its vertex
 *     (parallel lines); mu_1 mu_2 < 0, l_inf meets C twice (hyperbola).
 *     These are exactly the counts of p2_conic_intersect_line on l_inf;
 *   - a circle is an ellipse through the circular points I, J = (1, +-i, 0):
 *     |I^T C^ I| / |I|^2 = |mu_1 - mu_2| / 2 <= tol, the point test of
 *     p2_conic_contains applied to I.
 * By Weyl's inequality (A^ is a compression of C^) a perturbation of C of
 * relative Frobenius size rho moves the mu_i by at most rho as well.
 */
#include <string.h>

#include "conic_internal.h"

#define HALF_PI (0.5 * P2_PI)

/* eigenvalues of the symmetric 2 x 2 [a b; b c], |m1| >= |m2| */
static void eig2(double *m1, double *m2, double a, double b, double c)
{
    double half = 0.5 * (a + c), rad = hypot(0.5 * (a - c), b);
    *m1 = half + (half >= 0 ? rad : -rad);
    *m2 = *m1 != 0.0 ? (a * c - b * b) / *m1 : 0.0;
}

static void classify(int *proj, int *aff, double q[3][3], double tol)
{
    double w[3], v[3][3], mu1, mu2;
    p2__sym3_eigen(w, v, q);
    eig2(&mu1, &mu2, q[0][0], q[0][1], q[1][1]);
    int rank = (fabs(w[0]) > tol) + (fabs(w[1]) > tol) + (fabs(w[2]) > tol);
    int l_inf_in = !(fabs(mu1) > tol), l_inf_tangent = !(fabs(mu2) > tol);
    if (rank == 3) {
        if ((w[0] > 0) == (w[1] > 0) && (w[1] > 0) == (w[2] > 0)) {
            *proj = P2_CONIC_PROJ_IMAGINARY;
            *aff = P2_CONIC_IMAGINARY;
            return;
        }
        *proj = P2_CONIC_PROJ_REAL;
        if (l_inf_tangent)
            *aff = P2_CONIC_PARABOLA;
        else if (mu1 * mu2 < 0)
            *aff = P2_CONIC_HYPERBOLA;
        else if (0.5 * fabs(mu1 - mu2) <= tol)
            *aff = P2_CONIC_CIRCLE;
        else
            *aff = P2_CONIC_ELLIPSE;
    } else if (rank == 2) {
        if (w[0] * w[1] < 0) {
            *proj = P2_CONIC_PROJ_LINE_PAIR;
            *aff = l_inf_in        ? P2_CONIC_LINE_AND_INFINITY
                   : l_inf_tangent ? P2_CONIC_LINES_PARALLEL
                                   : P2_CONIC_LINES_CROSSING;
        } else {
            *proj = P2_CONIC_PROJ_COMPLEX_PAIR;
            *aff = l_inf_tangent ? P2_CONIC_COMPLEX_LINES_PARALLEL
                                 : P2_CONIC_COMPLEX_LINES_CROSSING;
        }
    } else {
        *proj = P2_CONIC_PROJ_REPEATED_LINE;
        *aff = l_inf_in ? P2_CONIC_REPEATED_INFINITY : P2_CONIC_REPEATED_LINE;
    }
}

P2_API int p2_conic_classify(int *projective, int *affine, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(projective && affine && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    double q[3][3];
    if (!p2__conic_unit(q, c))
        return P2_EDEGENERATE;
    int p, a;
    classify(&p, &a, q, tol);
    *projective = p;
    *affine = a;
    return P2_OK;
}

/* The centre, the pole of l_inf: adj(C^) (0, 0, 1)^T, the third column of
 * the adjugate.  Its third coordinate is det A^; for a parabola (|mu_2| <=
 * tol) it is set to 0 exactly, so that the class and the centre agree: the
 * centre of a parabola is the ideal point of its axis. */
P2_API int p2_conic_center(p2_vec3 *x, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(x && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    double q[3][3], w[3], v[3][3], adj[3][3], mu1, mu2;
    if (!p2__conic_unit(q, c))
        return P2_EDEGENERATE;
    p2__sym3_eigen(w, v, q);
    if (!(fabs(w[2]) > tol))
        return P2_EDEGENERATE;
    p2__adj3(&adj[0][0], &q[0][0]);
    eig2(&mu1, &mu2, q[0][0], q[0][1], q[1][1]);
    double y[3] = {adj[0][2], adj[1][2], fabs(mu2) > tol ? adj[2][2] : 0.0};
    p2__point_out(x, y);
    return P2_OK;
}

/*
 * Centred form: with C^ = [A b; b^T f], the centre x0 = -A^-1 b and
 *     (x - x0)^T A (x - x0) + f' = 0,   f' = f + b^T x0 = det C^ / det A.
 * A = R diag(la, lb) R^T, R the rotation by theta0; the semi-axis along an
 * eigenvector of eigenvalue l is sqrt(-f'/l) when -f'/l > 0.
 */
P2_API int p2_conic_axes(int *kind, double params[5], const p2_mat3 *c, double tol)
{
    P2_REQUIRE(kind && params && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    double q[3][3];
    if (!p2__conic_unit(q, c))
        return P2_EDEGENERATE;
    int proj, aff;
    classify(&proj, &aff, q, tol);
    if (aff == P2_CONIC_PARABOLA)
        return P2_EIDEAL;
    if (aff != P2_CONIC_ELLIPSE && aff != P2_CONIC_CIRCLE && aff != P2_CONIC_HYPERBOLA)
        return P2_EDEGENERATE;
    const double a00 = q[0][0], a01 = q[0][1], a11 = q[1][1];
    const double b0 = q[0][2], b1 = q[1][2];
    double det = a00 * a11 - a01 * a01;
    double x0 = -(a11 * b0 - a01 * b1) / det, y0 = -(a00 * b1 - a01 * b0) / det;
    double fp = q[2][2] + b0 * x0 + b1 * y0;
    /* la along theta0, lb along theta0 + pi/2, the smaller in magnitude
     * from det / the larger (no cancellation) */
    double theta0 = 0.5 * atan2(2.0 * a01, a00 - a11);
    double half = 0.5 * (a00 + a11), rad = hypot(0.5 * (a00 - a11), a01);
    double la = half + rad, lb = half - rad;
    if (fabs(la) >= fabs(lb))
        lb = det / la;
    else
        la = det / lb;
    double ra = -fp / la, rb = -fp / lb, sa, sb, theta;
    if (aff == P2_CONIC_HYPERBOLA) {
        /* transverse axis: the one the curve crosses, -f'/l > 0 */
        if (ra > 0) {
            sa = sqrt(ra);
            sb = sqrt(-rb);
            theta = theta0;
        } else {
            sa = sqrt(rb);
            sb = sqrt(-ra);
            theta = theta0 + HALF_PI;
        }
    } else if (ra >= rb) {
        sa = sqrt(ra);
        sb = sqrt(rb);
        theta = theta0;
    } else {
        sa = sqrt(rb);
        sb = sqrt(ra);
        theta = theta0 + HALF_PI;
    }
    if (aff == P2_CONIC_CIRCLE)
        theta = 0.0;
    /* the axis is a direction: theta in (-pi/2, pi/2] */
    while (theta > HALF_PI)
        theta -= P2_PI;
    while (theta <= -HALF_PI)
        theta += P2_PI;
    double out[5] = {x0, y0, sa, sb, theta};
    if (!p2__all_finite(out, 5))
        return P2_EDEGENERATE;
    *kind = aff;
    memcpy(params, out, sizeof out);
    return P2_OK;
}

/* The inverse of p2_conic_axes: A = R diag(1/a^2, +-1/b^2) R^T,
 * C = [A, -A x0; -x0^T A, x0^T A x0 - 1]. */
P2_API int p2_conic_from_axes(p2_mat3 *c, int kind, const double params[5])
{
    P2_REQUIRE(c && params);
    P2_REQUIRE_FINITE(params, 5);
    P2_REQUIRE(kind == P2_CONIC_ELLIPSE || kind == P2_CONIC_CIRCLE || kind == P2_CONIC_HYPERBOLA);
    const double x0 = params[0], y0 = params[1], a = params[2], b = params[3], th = params[4];
    P2_REQUIRE(a > 0 && b > 0);
    P2_REQUIRE(kind != P2_CONIC_CIRCLE || a == b);
    double ia = 1.0 / (a * a), ib = (kind == P2_CONIC_HYPERBOLA ? -1.0 : 1.0) / (b * b);
    double cs = cos(th), sn = sin(th);
    double A00 = ia * cs * cs + ib * sn * sn, A11 = ia * sn * sn + ib * cs * cs;
    double A01 = (ia - ib) * cs * sn;
    double g0 = -(A00 * x0 + A01 * y0), g1 = -(A01 * x0 + A11 * y0);
    double f = -(g0 * x0 + g1 * y0) - 1.0;
    p2_mat3 m = {{{A00, A01, g0}, {A01, A11, g1}, {g0, g1, f}}};
    if (!p2__all_finite(&m.m[0][0], 9))
        return P2_EDEGENERATE;
    *c = m;
    return P2_OK;
}
