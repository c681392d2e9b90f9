/*
 * conic_distance.c — the orthogonal distance from points to an ellipse or
 * a circle and the closest points on it, in the ellipse's own frame: the
 * point y = R^T (x - c) relative to the centre, reflected into the first
 * quadrant, and the foot (e0 cos t, e1 sin t) from the root of
 *     F(s) = (e0 y0 / (s + e0^2))^2 + (e1 y1 / (s + e1^2))^2 - 1 = 0
 * (the foot is x_i = e_i^2 y_i / (s + e_i^2)), found by bisection on the
 * bracket in which F is monotone (D. Eberly, "Distance from a point to an
 * ellipse"), to the last bit.  A circle is exact: the foot is radial.
 * Distances are signed: negative inside.
 */
#include <string.h>

#include "conic_frame.h"

/* the root s of F(s) in the scaled form of Eberly: r0 = (e0/e1)^2,
 * z = y / e, g = F(0) */
static double root_bisect(double r0, double z0, double z1, double g)
{
    double n0 = r0 * z0, s0 = z1 - 1.0, s1 = g < 0 ? 0.0 : hypot(n0, z1) - 1.0, s = 0.0;
    for (int i = 0; i < 1100; i++) {
        s = 0.5 * (s0 + s1);
        if (s == s0 || s == s1)
            break;
        double a = n0 / (s + r0), b = z1 / (s + 1.0);
        g = a * a + b * b - 1.0;
        if (g > 0)
            s0 = s;
        else if (g < 0)
            s1 = s;
        else
            break;
    }
    return s;
}

/* the foot x of y on the ellipse of semi-axes e0 >= e1 > 0, y in the first
 * quadrant; returns the unsigned distance */
static double foot_quadrant(double x[2], double e0, double e1, double y0, double y1)
{
    if (y1 > 0) {
        if (y0 > 0) {
            double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1.0;
            if (g != 0.0) {
                double r0 = (e0 / e1) * (e0 / e1), s = root_bisect(r0, z0, z1, g);
                x[0] = r0 * y0 / (s + r0);
                x[1] = y1 / (s + 1.0);
            } else {
                x[0] = y0;
                x[1] = y1;
            }
        } else {
            x[0] = 0.0;
            x[1] = e1;
        }
    } else {
        double num = e0 * y0, den = e0 * e0 - e1 * e1;
        if (num < den) {
            double xd = num / den;
            x[0] = e0 * xd;
            x[1] = e1 * sqrt(1.0 - xd * xd);
        } else {
            x[0] = e0;
            x[1] = 0.0;
        }
    }
    return hypot(x[0] - y0, x[1] - y1);
}

/*
 * The signed distance of x to the ellipse p = (x0, y0, a, b, theta) and its
 * foot; y, the point in the ellipse's frame, is written for the caller
 * (the Jacobian of the geometric fit) with the foot there, ft.
 */
double p2__ellipse_foot(double foot[2], double y[2], double ft[2], const double p[5],
                        const double x[2])
{
    const double cs = cos(p[4]), sn = sin(p[4]), dx = x[0] - p[0], dy = x[1] - p[1];
    y[0] = cs * dx + sn * dy;
    y[1] = -sn * dx + cs * dy;
    double d, f[2];
    if (p[2] == p[3]) { /* a circle: radial, exact */
        double r = hypot(y[0], y[1]);
        if (r == 0.0) {
            f[0] = p[2];
            f[1] = 0.0;
        } else {
            f[0] = p[2] * (y[0] / r);
            f[1] = p[2] * (y[1] / r);
        }
        d = r - p[2];
    } else {
        /* the larger axis first, the point reflected to the first quadrant */
        int swap = p[3] > p[2];
        double e0 = swap ? p[3] : p[2], e1 = swap ? p[2] : p[3];
        double u0 = swap ? y[1] : y[0], u1 = swap ? y[0] : y[1], g[2];
        d = foot_quadrant(g, e0, e1, fabs(u0), fabs(u1));
        g[0] = u0 < 0 ? -g[0] : g[0];
        g[1] = u1 < 0 ? -g[1] : g[1];
        f[0] = swap ? g[1] : g[0];
        f[1] = swap ? g[0] : g[1];
        double in = (y[0] / p[2]) * (y[0] / p[2]) + (y[1] / p[3]) * (y[1] / p[3]);
        if (in < 1.0)
            d = -d;
    }
    ft[0] = f[0];
    ft[1] = f[1];
    foot[0] = p[0] + cs * f[0] - sn * f[1];
    foot[1] = p[1] + sn * f[0] + cs * f[1];
    return d;
}

static int check_ellipse(const double p[5])
{
    P2_REQUIRE_FINITE(p, 5);
    P2_REQUIRE(p[2] > 0 && p[3] > 0);
    return P2_OK;
}

P2_API int p2_ellipse_distances(double *d, double *foot, size_t n, const double *xy,
                                const double params[5])
{
    P2_REQUIRE(d && xy && params);
    int rc = check_ellipse(params);
    if (rc != P2_OK)
        return rc;
    P2_REQUIRE_FINITE_ARRAY(xy, 2 * n);
    for (size_t i = 0; i < n; i++) {
        double f[2], y[2], ft[2];
        d[i] = p2__ellipse_foot(f, y, ft, params, xy + 2 * i);
        if (foot) {
            foot[2 * i] = f[0];
            foot[2 * i + 1] = f[1];
        }
    }
    return P2_OK;
}

/* The distance to a conic given by its matrix: its axes, read in its frame
 * (p2_conic_axes), then the parametric distance. */
P2_API int p2_conic_distance(double *d, double foot[2], const p2_mat3 *c, const double xy[2],
                             double tol)
{
    P2_REQUIRE(d && c && xy);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    P2_REQUIRE_FINITE(xy, 2);
    int kind;
    double p[5], f[2], y[2], ft[2];
    int rc = p2_conic_axes(&kind, p, c, tol);
    if (rc == P2_EIDEAL)
        rc = P2_EDEGENERATE;
    if (rc != P2_OK)
        return rc;
    if (kind == P2_CONIC_HYPERBOLA)
        return P2_EDEGENERATE;
    if (kind == P2_CONIC_CIRCLE)
        p[3] = p[2];
    *d = p2__ellipse_foot(f, y, ft, p, xy);
    if (foot)
        memcpy(foot, f, sizeof f);
    return P2_OK;
}
