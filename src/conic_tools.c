/*
 * conic_tools.c — small constructions and measures around conics: the
 * parabola from its vertex, axis and focal length, the bounding box of an
 * ellipse and of an arc of it, the curvature of a conic at a point, harmonic conjugates.
 */
#include <string.h>

#include "conic_frame.h"

/*
 * The parabola of vertex v, axis direction d (towards the focus) and focal
 * length f: with the unit axis d and its normal n = (-d1, d0),
 *     (n.(x - v))^2 = 4 f d.(x - v),
 * i.e. A = n n^T, b = k n - 2 f d, c = k^2 + 4 f (d.v), k = -n.v.
 */
P2_API int p2_conic_parabola(p2_mat3 *c, const double vertex[2], const double axis[2],
                             double focal)
{
    P2_REQUIRE(c && vertex && axis);
    P2_REQUIRE_FINITE(vertex, 2);
    P2_REQUIRE_FINITE(axis, 2);
    P2_REQUIRE_FINITE(&focal, 1);
    P2_REQUIRE(focal > 0);
    double h = hypot(axis[0], axis[1]);
    if (h == 0.0)
        return P2_EDEGENERATE;
    const double d[2] = {axis[0] / h, axis[1] / h}, n[2] = {-d[1], d[0]};
    const double k = -(n[0] * vertex[0] + n[1] * vertex[1]);
    const double dv = d[0] * vertex[0] + d[1] * vertex[1];
    const double b0 = k * n[0] - 2.0 * focal * d[0], b1 = k * n[1] - 2.0 * focal * d[1];
    p2_mat3 m = {{{n[0] * n[0], n[0] * n[1], b0},
                  {n[0] * n[1], n[1] * n[1], b1},
                  {b0, b1, k * k + 4.0 * focal * dv}}};
    return p2__put_finite(&c->m[0][0], &m.m[0][0], 9, P2_ERANGE);
}

/* The axis-aligned box of the ellipse (x0, y0, a, b, theta): the half
 * widths are the support of the ellipse along x and y,
 *     hx = sqrt(a^2 cos^2 + b^2 sin^2),  hy = sqrt(a^2 sin^2 + b^2 cos^2). */
P2_API int p2_ellipse_bbox(double box[4], const double params[5])
{
    P2_REQUIRE(box && params);
    P2_REQUIRE_FINITE(params, 5);
    P2_REQUIRE(params[2] > 0 && params[3] > 0);
    const double c = cos(params[4]), s = sin(params[4]);
    const double hx = hypot(params[2] * c, params[3] * s), hy = hypot(params[2] * s, params[3] * c);
    const double out[4] = {params[0] - hx, params[1] - hy, params[0] + hx, params[1] + hy};
    return p2__put_finite(box, out, 4, P2_ERANGE);
}

/*
 * The box of the arc X(t) = c + R (a cos t, b sin t), t from t0 to t1
 * counterclockwise (t1 >= t0; a span of 2 pi or more is the ellipse): its
 * two ends and the extremes of x and y whose parameters lie on the arc,
 *     x' = 0 at t = atan2(-b sin th, a cos th) + k pi,
 *     y' = 0 at t = atan2(b cos th, a sin th) + k pi.
 */
static void arc_point(double x[2], const double p[5], double t)
{
    const double c = cos(p[4]), s = sin(p[4]), u = p[2] * cos(t), v = p[3] * sin(t);
    x[0] = p[0] + (c * u - s * v);
    x[1] = p[1] + (s * u + c * v);
}

static void box_add(double box[4], const double x[2])
{
    box[0] = fmin(box[0], x[0]);
    box[2] = fmax(box[2], x[0]);
    box[1] = fmin(box[1], x[1]);
    box[3] = fmax(box[3], x[1]);
}

P2_API int p2_ellipse_arc_bbox(double box[4], const double params[5], double t0, double t1)
{
    P2_REQUIRE(box && params);
    P2_REQUIRE_FINITE(params, 5);
    P2_REQUIRE_FINITE(&t0, 1);
    P2_REQUIRE_FINITE(&t1, 1);
    P2_REQUIRE(params[2] > 0 && params[3] > 0 && t1 >= t0);
    if (t1 - t0 >= 2.0 * P2_PI)
        return p2_ellipse_bbox(box, params);
    const double c = cos(params[4]), s = sin(params[4]);
    const double ext[2] = {atan2(-params[3] * s, params[2] * c),
                           atan2(params[3] * c, params[2] * s)};
    double out[4], x[2];
    arc_point(x, params, t0);
    out[0] = out[2] = x[0];
    out[1] = out[3] = x[1];
    arc_point(x, params, t1);
    box_add(out, x);
    /* ext + k pi on the arc: its angle from t0 counterclockwise, read from
     * cos t0 and sin t0 (as the ends are: no reduction of a large t0 by an
     * approximate pi), at most the span */
    const double c0 = cos(t0), s0 = sin(t0), span = t1 - t0;
    for (int i = 0; i < 4; i++) {
        const double tau = ext[i / 2] + (i % 2 ? P2_PI : 0.0), ct = cos(tau), st = sin(tau);
        double d = atan2(st * c0 - ct * s0, ct * c0 + st * s0);
        if (d < 0)
            d += 2.0 * P2_PI;
        if (d <= span) {
            arc_point(x, params, tau);
            box_add(out, x);
        }
    }
    return p2__put_finite(box, out, 4, P2_ERANGE);
}

/*
 * The curvature of the conic F(x) = x~^T C x~ = 0 through x (of its level
 * set through x when x is off it):
 *     kappa = |F_xx F_y^2 - 2 F_xy F_x F_y + F_yy F_x^2| / |grad F|^3,
 * with grad F = 2 (A u + b') and the Hessian 2A, u the point relative to
 * the centre of a central conic (b' = 0 there: no cancellation far from
 * the origin), or to the origin otherwise (b' = b).  Homogeneous in C, and
 * scaled by 1/s when the plane is by s.
 */
P2_API int p2_conic_curvature(double *kappa, const p2_mat3 *c, const double xy[2], double tol)
{
    P2_REQUIRE(kappa && c && xy);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    P2_REQUIRE_FINITE(xy, 2);
    p2__conic_frame f;
    int rc = p2__conic_frame_make(&f, c, tol);
    if (rc != P2_OK)
        return rc;
    double (*q)[3] = f.q;
    double u0 = xy[0], u1 = xy[1], b0 = q[0][2], b1 = q[1][2];
    /* the rounding of the gradient: of u = x - x0 and of A u + b */
    double am = p2__max(p2__max(fabs(q[0][0]), fabs(q[1][1])), fabs(q[0][1]));
    double noise = am * (fabs(xy[0]) + fabs(xy[1])) + fabs(b0) + fabs(b1);
    if (f.family == P2__FAMILY_CENTRAL) {
        u0 -= f.x0[0];
        u1 -= f.x0[1];
        b0 = b1 = 0.0;
        noise = am * (fabs(xy[0]) + fabs(xy[1]) + fabs(f.x0[0]) + fabs(f.x0[1]));
    }
    double gx = q[0][0] * u0 + q[0][1] * u1 + b0, gy = q[0][1] * u0 + q[1][1] * u1 + b1;
    double g = hypot(gx, gy);
    if (!(g > P2__CONIC_ROUND * noise) || !isfinite(g))
        return P2_EDEGENERATE; /* the centre, or the vertex of a line pair */
    double nx = gx / g, ny = gy / g;
    /* kappa = |t^T A t| / |g| for the unit tangent t = (-ny, nx) */
    double tat = q[0][0] * ny * ny - 2.0 * q[0][1] * nx * ny + q[1][1] * nx * nx;
    const double out = fabs(tat) / g;
    return p2__put_finite(kappa, &out, 1, P2_ERANGE);
}

/*
 * The harmonic conjugate d of c with respect to a and b, (a, b; c, d) = -1:
 * with c = alpha a + beta b (least squares over the unit vectors, exact
 * for collinear points), d = alpha a - beta b.
 */
static int harmonic(double *d, const double *a, const double *b, const double *c, int n)
{
    double aa = 0, ab = 0, bb = 0, ac = 0, bc = 0;
    for (int i = 0; i < n; i++) {
        aa += a[i] * a[i];
        ab += a[i] * b[i];
        bb += b[i] * b[i];
        ac += a[i] * c[i];
        bc += b[i] * c[i];
    }
    double det = aa * bb - ab * ab;
    if (!(det > 0))
        return P2_EDEGENERATE;
    double alpha = (ac * bb - bc * ab) / det, beta = (bc * aa - ac * ab) / det;
    for (int i = 0; i < n; i++)
        d[i] = alpha * a[i] - beta * b[i];
    return P2_OK;
}

/* On a line of P^2: a, b, c unit; collinear when |det[a b c]| <= tol, a
 * and b distinct when |a x b| > tol. */
P2_API int p2_harmonic_conjugate(p2_vec3 *d, const p2_vec3 *a, const p2_vec3 *b,
                                 const p2_vec3 *c, double tol)
{
    P2_REQUIRE(d && a && b && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(a->v, 3);
    P2_REQUIRE_FINITE(b->v, 3);
    P2_REQUIRE_FINITE(c->v, 3);
    double ua[3], ub[3], uc[3], ab[3], out[3];
    if (p2__unit3(ua, a->v) == 0.0 || p2__unit3(ub, b->v) == 0.0 || p2__unit3(uc, c->v) == 0.0)
        return P2_EDEGENERATE;
    p2__cross3(ab, ua, ub);
    if (!(p2__norm3(ab) > tol) || !(fabs(p2__dot3(ab, uc)) <= tol))
        return P2_EDEGENERATE;
    int rc = harmonic(out, ua, ub, uc, 3);
    if (rc != P2_OK)
        return rc;
    p2__point_out(d, out);
    return P2_OK;
}

/* On P^1: points (x, w), unit; a and b distinct when |det[a b]| > tol. */
P2_API int p2_p1_harmonic_conjugate(double d[2], const double a[2], const double b[2],
                                    const double c[2], double tol)
{
    P2_REQUIRE(d && a && b && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(a, 2);
    P2_REQUIRE_FINITE(b, 2);
    P2_REQUIRE_FINITE(c, 2);
    const double abc[6] = {a[0], a[1], b[0], b[1], c[0], c[1]};
    double u[6];
    if (!p2__unit_rows(u, abc, 3, 2) || !(fabs(u[0] * u[3] - u[1] * u[2]) > tol))
        return P2_EDEGENERATE;
    double out[2];
    int rc = harmonic(out, u, u + 2, u + 4, 2);
    if (rc != P2_OK)
        return rc;
    double n = hypot(out[0], out[1]), s = out[1] < 0 || (out[1] == 0 && out[0] < 0) ? -1 : 1;
    d[0] = s * out[0] / n;
    d[1] = s * out[1] / n;
    return P2_OK;
}
