/*
 * conic_distance.c — the orthogonal distance from points to a conic and
 * the closest points on it, in the conic's own frame: the point relative
 * to the centre (the vertex of a parabola), rotated to the axes, reflected
 * into the first quadrant, and the foot from the one sign change of the
 * normal condition there, found by bisection to the last bit:
 *   - ellipse (e0 cos t, e1 sin t): the equation of D. Eberly ("Distance
 *     from a point to an ellipse"), in the angle t;
 *   - hyperbola (a cosh u, b sinh u), the nearer branch;
 *   - parabola (t^2 / 4f, t), a cubic in t.
 * A circle is exact: the foot is radial.  Distances are signed: negative
 * inside (on the side of the foci).
 */
#include <float.h>
#include <string.h>

#include "conic_frame.h"

/* x where the increasing g changes sign on [lo, hi] (g(lo) <= 0 <= g(hi)),
 * by bisection to the last bit */
static double bisect(double (*g)(double, const double *), const double *k, double lo,
                     double hi)
{
    for (int i = 0; i < 2200; i++) {
        double mid = 0.5 * (lo + hi), v;
        if (mid <= lo || mid >= hi)
            break;
        v = g(mid, k);
        if (v < 0)
            lo = mid;
        else if (v > 0)
            hi = mid;
        else
            return mid;
    }
    return 0.5 * (lo + hi);
}

/* e0 y0 sin t - cos t (e1 y1 + d sin t), k = (e0 y0, e1 y1, d), and the
 * same of t = pi/2 - tau, negated: both increasing */
static double ell_low(double t, const double *k)
{
    return k[0] * sin(t) - cos(t) * (k[1] + k[2] * sin(t));
}

static double ell_high(double tau, const double *k)
{
    return sin(tau) * (k[1] + k[2] * cos(tau)) - k[0] * cos(tau);
}

/*
 * The foot x of y on the ellipse of semi-axes e0 >= e1 > 0, y in the first
 * quadrant; returns the distance, negative inside.  The foot (e0 cos t, e1 sin t)
 * has its normal through y where
 *     phi(t) = e0 y0 sin t - cos t (e1 y1 + d sin t) = 0,  d = e0^2 - e1^2,
 * phi(0) = -e1 y1 < 0 < phi(pi/2) = e0 y0, and phi has one sign change on
 * [0, pi/2] (it has the sign of Eberly's F, monotone in his s): bisection
 * in t below pi/4, in pi/2 - t above, so that a small sine or cosine keeps
 * its digits.  Everything is first scaled by a power of two, the largest
 * of e0, y0, y1 to [0.5, 1): no product overflows.
 */
static double foot_quadrant(double x[2], double e0, double e1, double y0, double y1)
{
    const double v[4] = {e0, e1, y0, y1};
    const int ex = p2__exponent(v, 4);
    e0 = p2__ldexp(e0, -ex), e1 = p2__ldexp(e1, -ex);
    y0 = p2__ldexp(y0, -ex), y1 = p2__ldexp(y1, -ex);
    const double d = (e0 - e1) * (e0 + e1);
    double c, s;
    if (y1 > 0 && y0 > 0) {
        const double k[3] = {e0 * y0, e1 * y1, d};
        if (ell_low(0.25 * P2_PI, k) >= 0) {
            double t = bisect(ell_low, k, 0.0, 0.25 * P2_PI);
            c = cos(t), s = sin(t);
        } else {
            double tau = bisect(ell_high, k, 0.0, 0.25 * P2_PI);
            c = sin(tau), s = cos(tau);
        }
    } else if (y1 > 0) { /* on the minor axis */
        c = 0.0, s = 1.0;
    } else if (e0 * y0 < d) { /* on the major axis, inside its evolute */
        c = e0 * y0 / d, s = sqrt((1.0 - c) * (1.0 + c));
    } else {
        c = 1.0, s = 0.0;
    }
    x[0] = p2__ldexp(e0 * c, ex);
    x[1] = p2__ldexp(e1 * s, ex);
    /* inside: (y0 / e0)^2 + (y1 / e1)^2 < 1, in products of the scaled */
    const double in = (y0 * e1) * (y0 * e1) + (y1 * e0) * (y1 * e0) - (e0 * e1) * (e0 * e1);
    const double dist = p2__ldexp(hypot(e0 * c - y0, e1 * s - y1), ex);
    return in < 0 ? -dist : dist;
}

/* (a^2 + b^2) sinh u - a y0 tanh u - b y1, k = (a^2 + b^2, a y0, b y1):
 * the normal condition of the hyperbola divided by cosh u, increasing */
static double hyp_g(double u, const double *k)
{
    return k[0] * sinh(u) - k[1] * tanh(u) - k[2];
}

/*
 * The foot x of y (first quadrant) on the branch x0 > 0 of the hyperbola
 * x0^2 / a^2 - x1^2 / b^2 = 1: (a cosh u, b sinh u) with
 *     chi(u) = (a^2 + b^2) sinh u cosh u - a y0 sinh u - b y1 cosh u = 0,
 * chi(0) = -b y1 <= 0, one sign change on u >= 0 (the Lagrange multiplier
 * of the foot is monotone in u), and sinh u <= (a y0 + b y1) / (a^2 + b^2)
 * there.  Returns the distance, negative on the side of the foci
 * (x0^2 / a^2 - x1^2 / b^2 > 1).
 */
static double foot_hyperbola(double x[2], double a, double b, double y0, double y1)
{
    const double v[4] = {a, b, y0, y1};
    const int ex = p2__exponent(v, 4);
    a = p2__ldexp(a, -ex), b = p2__ldexp(b, -ex);
    y0 = p2__ldexp(y0, -ex), y1 = p2__ldexp(y1, -ex);
    const double k[3] = {a * a + b * b, a * y0, b * y1};
    double ch, sh;
    if (y1 > 0) {
        double r = (k[1] + k[2]) / k[0];
        double u = bisect(hyp_g, k, 0.0, asinh(isfinite(r) ? r : DBL_MAX));
        ch = cosh(u), sh = sinh(u);
    } else if (k[1] > k[0]) { /* on the transverse axis, beyond its evolute */
        ch = k[1] / k[0], sh = sqrt((ch - 1.0) * (ch + 1.0));
    } else {
        ch = 1.0, sh = 0.0;
    }
    x[0] = p2__ldexp(a * ch, ex);
    x[1] = p2__ldexp(b * sh, ex);
    const double in = (y0 * b) * (y0 * b) - (y1 * a) * (y1 * a) - (a * b) * (a * b);
    const double dist = p2__ldexp(hypot(a * ch - y0, b * sh - y1), ex);
    return in > 0 ? -dist : dist;
}

/*
 * The signed distance of x to the ellipse (hyperbola: the hyperbola of
 * p2_conic_axes) p = (x0, y0, a, b, theta) and its foot; y, the point in
 * the conic's frame, is written for the caller (the Jacobian of the
 * geometric fit) with the foot there, ft.
 */
static double conic_foot(double foot[2], double y[2], double ft[2], const double p[5],
                         const double x[2], int hyperbola)
{
    const double cs = cos(p[4]), sn = sin(p[4]), dx = x[0] - p[0], dy = x[1] - p[1];
    y[0] = cs * dx + sn * dy;
    y[1] = -sn * dx + cs * dy;
    double d, f[2];
    if (!hyperbola && p[2] == p[3]) { /* a circle: radial, exact */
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
        /* the larger axis of an ellipse first, the point reflected to the
         * first quadrant */
        int swap = !hyperbola && p[3] > p[2];
        double e0 = swap ? p[3] : p[2], e1 = swap ? p[2] : p[3];
        double u0 = swap ? y[1] : y[0], u1 = swap ? y[0] : y[1], g[2];
        d = hyperbola ? foot_hyperbola(g, e0, e1, fabs(u0), fabs(u1))
                      : foot_quadrant(g, e0, e1, fabs(u0), fabs(u1));
        g[0] = u0 < 0 ? -g[0] : g[0];
        g[1] = u1 < 0 ? -g[1] : g[1];
        f[0] = swap ? g[1] : g[0];
        f[1] = swap ? g[0] : g[1];
    }
    ft[0] = f[0];
    ft[1] = f[1];
    foot[0] = p[0] + cs * f[0] - sn * f[1];
    foot[1] = p[1] + sn * f[0] + cs * f[1];
    return d;
}

double p2__ellipse_foot(double foot[2], double y[2], double ft[2], const double p[5],
                        const double x[2])
{
    return conic_foot(foot, y, ft, p, x, 0);
}

/* t^3 + p t + q, k = (p, q) */
static double par_g(double t, const double *k) { return (t * t + k[0]) * t + k[1]; }

/*
 * The foot x of y (y1 >= 0) on the parabola x1^2 = 4 f x0: (t^2 / 4f, t)
 * with the normal through y where
 *     t^3 + p t + q = 0,  p = 4 f (2 f - y0),  q = -8 f^2 y1,
 * q < 0: one root t > 0 (the cubic falls from q and then rises), below
 * sqrt|p| + cbrt|q|; q = 0: t = sqrt(-p) beyond the evolute, else the
 * vertex.  Returns the distance, negative on the side of the focus.
 */
static double foot_parabola(double x[2], double f, double y0, double y1)
{
    const double v[3] = {f, y0, y1};
    const int ex = p2__exponent(v, 3);
    f = p2__ldexp(f, -ex), y0 = p2__ldexp(y0, -ex), y1 = p2__ldexp(y1, -ex);
    const double k[2] = {4.0 * f * (2.0 * f - y0), -8.0 * f * f * y1};
    double t = 0.0;
    if (k[1] < 0)
        t = bisect(par_g, k, 0.0, sqrt(fabs(k[0])) + cbrt(-k[1]));
    else if (k[0] < 0)
        t = sqrt(-k[0]);
    const double x0 = t * t / (4.0 * f);
    x[0] = p2__ldexp(x0, ex);
    x[1] = p2__ldexp(t, ex);
    const double dist = p2__ldexp(hypot(x0 - y0, t - y1), ex);
    return y1 * y1 < 4.0 * f * y0 ? -dist : dist;
}

static int check_ellipse(const double p[5])
{
    P2_REQUIRE_FINITE(p, 5);
    P2_REQUIRE(p[2] > 0 && p[3] > 0);
    return P2_OK;
}

/* d and foot may be the same objects as xy and params: every input is read
 * before the outputs of its point are written, params copied first */
P2_API int p2_ellipse_distances(double *d, double *foot, size_t n, const double *xy,
                                const double params[5])
{
    P2_REQUIRE(d && xy && params);
    int rc = check_ellipse(params);
    if (rc != P2_OK)
        return rc;
    P2_REQUIRE_FINITE(xy, 2 * n);
    double p[5];
    memcpy(p, params, sizeof p);
    for (size_t i = 0; i < n; i++) { /* a distance beyond DBL_MAX, before any write */
        double f[2], y[2], ft[2];
        double di = p2__ellipse_foot(f, y, ft, p, xy + 2 * i);
        if (!isfinite(di) || !isfinite(f[0]) || !isfinite(f[1]))
            return P2_ERANGE;
    }
    for (size_t i = 0; i < n; i++) {
        double f[2], y[2], ft[2];
        double di = p2__ellipse_foot(f, y, ft, p, xy + 2 * i);
        d[i] = di;
        if (foot) {
            foot[2 * i] = f[0];
            foot[2 * i + 1] = f[1];
        }
    }
    return P2_OK;
}

/* A parabola of the frame f (PARALLEL, beta != 0) in its frame: vertex,
 * axis d = -sign(beta mu1) e2 towards the focus, normal e1, focal length
 * (p2__parabola_vertex) */
static int parabola_foot(double *d, double foot[2], const p2__conic_frame *f, const double x[2])
{
    double v[2], focal;
    int rc = p2__parabola_vertex(v, &focal, f);
    if (rc != P2_OK)
        return rc;
    const double sg = f->beta * f->mu1 > 0 ? -1.0 : 1.0;
    const double ax[2] = {sg * f->e2[0], sg * f->e2[1]}, n[2] = {f->e1[0], f->e1[1]};
    const double dx = x[0] - v[0], dy = x[1] - v[1];
    const double y0 = ax[0] * dx + ax[1] * dy, y1 = n[0] * dx + n[1] * dy;
    double g[2];
    double dist = foot_parabola(g, focal, y0, fabs(y1));
    g[1] = y1 < 0 ? -g[1] : g[1];
    const double out[3] = {dist, v[0] + ax[0] * g[0] + n[0] * g[1],
                           v[1] + ax[1] * g[0] + n[1] * g[1]};
    if (!p2__all_finite(out, 3))
        return P2_ERANGE;
    *d = out[0];
    if (foot)
        memcpy(foot, out + 1, 2 * sizeof(double));
    return P2_OK;
}

/* The distance to a conic given by its matrix, read in its own frame: the
 * axes of an ellipse or a hyperbola (p2_conic_axes), the vertex, axis and
 * focal length of a parabola, then the distance in the conic's frame. */
P2_API int p2_conic_distance(double *d, double foot[2], const p2_mat3 *c, const double xy[2],
                             double tol)
{
    P2_REQUIRE(d && c && xy);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    P2_REQUIRE_FINITE(xy, 2);
    p2__conic_frame fr;
    int rc = p2__conic_frame_make(&fr, c, tol);
    if (rc != P2_OK)
        return rc;
    if (fr.aff == P2_CONIC_PARABOLA && fr.family == P2__FAMILY_PARALLEL)
        return parabola_foot(d, foot, &fr, xy);
    int kind;
    double p[5], f[2], y[2], ft[2], dist;
    rc = p2_conic_axes(&kind, p, c, tol);
    if (rc == P2_EIDEAL) /* a parabola to tol only: a thin central conic */
        rc = P2_EDEGENERATE;
    if (rc != P2_OK)
        return rc;
    if (kind == P2_CONIC_CIRCLE)
        p[3] = p[2];
    dist = conic_foot(f, y, ft, p, xy, kind == P2_CONIC_HYPERBOLA);
    if (!isfinite(dist) || !p2__all_finite(f, 2))
        return P2_ERANGE;
    *d = dist;
    if (foot)
        memcpy(foot, f, sizeof f);
    return P2_OK;
}
