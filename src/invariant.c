/*
 * invariant.c — the invariants of HZ table 2.1: cross ratio of four collinear
 * points or four concurrent lines (HZ §2.5), ratio of lengths, ratio of areas,
 * angle between lines.
 */
#include "hierarchy_internal.h"

/*
 * Cross(x1, x2; x3, x4) = |x1 x2| |x3 x4| / (|x1 x3| |x2 x4|) (HZ §2.5), with
 * |xi xj| the bracket of the points' coordinates on their common line l.
 * Taking l itself as the third column, det[xi xj l] = (xi x xj) . l is such
 * a bracket (l is not on l), so no basis of the line is chosen and ideal
 * points need no special case.  l is the join of the pair that is the
 * furthest apart, |xi x xj| / (|xi| |xj|) being the sine of their angle as
 * rays of R^3; collinearity is |l . xk| <= tol |l| |xk| for the others.
 */
static int cross_ratio4(double *cr, const p2_vec3 x[4], double tol)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(x, 12);
    double u[4][3];
    if (!p2__unit_rows(&u[0][0], x[0].v, 4, 3))
        return P2_EDEGENERATE;
    double l[3] = {0, 0, 0}, best = 0.0;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++) {
            double c[3];
            p2__cross3(c, u[i], u[j]);
            double nc = p2__norm3(c);
            if (nc > best) {
                best = nc;
                for (int k = 0; k < 3; k++)
                    l[k] = c[k] / nc;
            }
        }
    if (!(best > tol) || best == 0.0)
        return P2_EDEGENERATE; /* all four coincide */
    for (int k = 0; k < 4; k++)
        if (fabs(p2__dot3(l, u[k])) > tol)
            return P2_EDEGENERATE; /* not on one line */
    double br[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double c[3];
            p2__cross3(c, u[i], u[j]);
            br[i][j] = p2__dot3(c, l);
        }
    /* an infinite cross ratio (x1 = x3 or x2 = x4) is not a number */
    if (!(fabs(br[0][2]) > tol) || !(fabs(br[1][3]) > tol))
        return P2_EDEGENERATE;
    return p2__cross_quotient(cr, br[0][1], br[2][3], br[0][2], br[1][3]);
}

P2_API int p2_cross_ratio(double *cr, const p2_vec3 x[4], double tol)
{
    P2_REQUIRE(cr && x);
    return cross_ratio4(cr, x, tol);
}

/* Four concurrent lines: by duality the same formula on their coordinates. */
P2_API int p2_cross_ratio_lines(double *cr, const p2_vec3 l[4], double tol)
{
    P2_REQUIRE(cr && l);
    return cross_ratio4(cr, l, tol);
}

/* p = (x1, x2) / x3 of a finite point, one not ideal at tol relative to
 * |x| (p2__ideal): P2_EDEGENERATE for the zero vector, P2_EIDEAL for an
 * ideal point, P2_ERANGE when x / x3 overflows (tol that small). */
static int inhomogeneous(double p[2], const p2_vec3 *x, double tol)
{
    double n = p2__norm3(x->v);
    if (n == 0.0)
        return P2_EDEGENERATE;
    if (p2__ideal(x->v[2], n, tol) || x->v[2] == 0.0)
        return P2_EIDEAL;
    p[0] = x->v[0] / x->v[2];
    p[1] = x->v[1] / x->v[2];
    return p2__all_finite(p, 2) ? P2_OK : P2_ERANGE;
}

/* |x1 x2| / |x3 x4|, the Euclidean lengths of two segments. */
P2_API int p2_length_ratio(double *ratio, const p2_vec3 x[4], double tol)
{
    P2_REQUIRE(ratio && x);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(x, 12);
    double p[4][2];
    for (int k = 0; k < 4; k++) {
        int rc = inhomogeneous(p[k], &x[k], tol);
        if (rc != P2_OK)
            return rc;
    }
    /* the plane scaled by 2^-e (the ratio is invariant): no difference overflows */
    int e = p2__exponent(&p[0][0], 8);
    p2__scale_down(&p[0][0], &p[0][0], 8, e);
    double d12 = hypot(p[0][0] - p[1][0], p[0][1] - p[1][1]);
    double d34 = hypot(p[2][0] - p[3][0], p[2][1] - p[3][1]);
    double ref = hypot(p[2][0], p[2][1]) + hypot(p[3][0], p[3][1]);
    if (!(d34 > tol * ref) || d34 == 0.0)
        return P2_EDEGENERATE;
    if (!isfinite(d12) || !isfinite(d12 / d34))
        return P2_ERANGE;
    *ratio = d12 / d34;
    return P2_OK;
}

/*
 * Signed area of the triangle x1 x2 x3: det[x1 x2 x3] / (2 x13 x23 x33),
 * the determinant of the points scaled to x3 = 1.  The ratio of two signed
 * areas is an affine invariant, orientation-reversing maps included.
 */
P2_API int p2_area_ratio(double *ratio, const p2_vec3 x[6], double tol)
{
    P2_REQUIRE(ratio && x);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(x, 18);
    p2_mat3 t[2];
    for (int k = 0; k < 6; k++) { /* rows x / x3 */
        int rc = inhomogeneous(t[k / 3].m[k % 3], &x[k], tol);
        if (rc != P2_OK)
            return rc;
        t[k / 3].m[k % 3][2] = 1.0;
    }
    /* the plane scaled by 2^-e (the ratio is invariant), e the exponent of
     * the largest coordinate: no area or side below overflows */
    double big = 0.0;
    for (int k = 0; k < 6; k++)
        big = fmax(big, fmax(fabs(t[k / 3].m[k % 3][0]), fabs(t[k / 3].m[k % 3][1])));
    int e = p2__exponent(&big, 1);
    for (int k = 0; k < 6; k++)
        p2__scale_down(t[k / 3].m[k % 3], t[k / 3].m[k % 3], 2, e);
    double a1 = p2__det3(&t[0]), a2 = p2__det3(&t[1]);
    /* the second triangle is flat when its area is negligible next to the
     * square of its longest side */
    double side = 0.0;
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        side = fmax(side, hypot(t[1].m[i][0] - t[1].m[j][0], t[1].m[i][1] - t[1].m[j][1]));
    }
    if (!(fabs(a2) > tol * side * side) || a2 == 0.0)
        return P2_EDEGENERATE;
    if (!isfinite(a1 / a2)) /* a flat second triangle for a tolerance below 1e-308 */
        return P2_ERANGE;
    *ratio = a1 / a2;
    return P2_OK;
}

/* The angle between two lines, in [0, pi/2]: lines are not oriented.  The
 * similarity invariant of HZ table 2.1 is p2_line_angle itself, one worker
 * with one test of the line at infinity (kernel3.h, p2__ideal_line): the
 * two answer alike for every input. */
P2_API int p2_angle(double *angle, const p2_vec3 *l, const p2_vec3 *m, double tol)
{
    return p2_line_angle(angle, l, m, tol);
}
