/*
 * conic_classify.c — the projective and affine classes of a real conic,
 * and the metric properties of a central conic: centre, semi-axes,
 * orientation, and the conic from them.
 *
 * Every answer is read on the conic in its own frame (conic_frame.h):
 * translated to its centre and scaled by the size of its centred form, so
 * that C and H^T C H, H any similarity, have one class, one centre, the
 * same axes.  There tol is relative to the conic of the frame C_f (largest
 * entries +-1), whose tests are those of the unit representative:
 *   - the rank and the signature come from the eigenvalues of C_f, zero when
 *     |lambda_i| <= tol;
 *   - the affine class from the eigenvalues mu_1, mu_2 (|mu_1| >= |mu_2|) of
 *     the upper-left 2 x 2 block of C_f, the restriction of C_f to l_inf:
 *     |mu_2| <= tol, l_inf passes through the vertex of two parallel lines
 *     (a thin ellipse or hyperbola); mu_1 mu_2 < 0, l_inf meets C twice
 *     (hyperbola);
 *   - a circle is an ellipse through the circular points I, J = (1, +-i, 0):
 *     |I^T C_f I| / |I|^2 = |mu_1 - mu_2| / 2 <= tol.
 * A parabola is a conic whose block A is singular to its rounding, with a
 * linear part off the axis of A (conic_frame.h).
 */
#include <string.h>

#include "conic_frame.h"

#define HALF_PI (0.5 * P2_PI)

P2_API int p2_conic_classify(int *projective, int *affine, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(projective && affine && c);
    p2__conic_frame f;
    P2_REQUIRE_CONIC_FRAME(f, c, tol);
    *projective = f.proj;
    *affine = f.aff;
    return P2_OK;
}

/* The centre, the pole of l_inf: x0 = -A^-1 b of the frame; the centre of
 * a parabola is the ideal point (e2, 0) of its axis, exactly ideal. */
P2_API int p2_conic_center(p2_vec3 *x, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(x && c);
    p2__conic_frame f;
    P2_REQUIRE_CONIC_FRAME(f, c, tol);
    if (f.rank != 3 && p2__conic_frame_lost(&f))
        return P2_ERANGE;
    if (f.rank != 3)
        return P2_EDEGENERATE;
    double y[3] = {f.e2[0], f.e2[1], 0.0};
    if (f.family == P2__FAMILY_CENTRAL) {
        y[0] = f.x0[0];
        y[1] = f.x0[1];
        y[2] = 1.0;
    }
    p2__point_out(x, y);
    return P2_OK;
}

/*
 * Centred form (conic_frame.h): (x - x0)^T A (x - x0) + f' = 0, A =
 * mu1 e1 e1^T + mu2 e2 e2^T; the semi-axis along the eigenvector of
 * eigenvalue l is sqrt(-f'/l) when -f'/l > 0.  f' must be known to HOLD
 * relative (P2_ERANGE otherwise): the axes have half its relative error.
 */
P2_API int p2_conic_axes(int *kind, double params[5], const p2_mat3 *c, double tol)
{
    P2_REQUIRE(kind && params && c);
    p2__conic_frame f;
    P2_REQUIRE_CONIC_FRAME(f, c, tol);
    const int aff = f.aff;
    if (p2__conic_frame_lost(&f))
        return P2_ERANGE;
    if (aff == P2_CONIC_PARABOLA)
        return P2_EIDEAL;
    if (aff != P2_CONIC_ELLIPSE && aff != P2_CONIC_CIRCLE && aff != P2_CONIC_HYPERBOLA)
        return P2_EDEGENERATE;
    /* la along theta0 = angle of e1, lb along theta0 + pi/2 = angle of e2 */
    double theta0 = atan2(f.e1[1], f.e1[0]);
    double ra = -f.fc / f.mu1, rb = -f.fc / f.mu2;
    /* the first axis: of a hyperbola the transverse one, the one the curve
     * crosses (-f'/l > 0), else the major one; swap: it is along e2 */
    const int swap = aff == P2_CONIC_HYPERBOLA ? !(ra > 0) : !(ra >= rb);
    double sa = sqrt(swap ? rb : ra), sb = sqrt(fabs(swap ? ra : rb));
    double theta = swap ? theta0 + HALF_PI : theta0;
    if (aff == P2_CONIC_CIRCLE)
        theta = 0.0;
    /* the axis is a direction: theta in (-pi/2, pi/2] */
    while (theta > HALF_PI)
        theta -= P2_PI;
    while (theta <= -HALF_PI)
        theta += P2_PI;
    double out[5] = {f.x0[0], f.x0[1], sa, sb, theta};
    int rc = p2__put_finite(params, out, 5, P2_EDEGENERATE);
    if (rc == P2_OK)
        *kind = aff;
    return rc;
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
    return p2__put_finite(&c->m[0][0], &m.m[0][0], 9, P2_EDEGENERATE);
}
