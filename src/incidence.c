/*
 * incidence.c — points and lines of P^2: join, meet, ideal points, the line
 * at infinity, incidence, collinearity, distances, angles, parallels.
 *
 * A point x = (x1, x2, x3) and a line l = (a, b, c) are homogeneous
 * 3-vectors; x lies on l when x . l = 0 (HZ result 2.1).
 * Every test is relative: it compares quantities of the same degree in each
 * input, so x and k x (k != 0, negative too) give the same answer.  The zero
 * vector is neither a point nor a line: it gives P2_EDEGENERATE.
 *
 * Ideal points and the line at infinity, to a tolerance tol:
 *   x is ideal            when |x3| <= tol max(|x1|, |x2|),
 *   l is the line at inf. when max(|a|, |b|) <= tol |c|;
 * that is, the inhomogeneous point, or the foot of the perpendicular from
 * the origin to the line, lies outside the square [-1/tol, 1/tol]^2.
 * tol = 0 makes both tests exact (x3 = 0, a = b = 0).  A finite point or
 * line is needed by the distance, the angle and the parallels; the ideal
 * one gives P2_EIDEAL.
 */
#include <string.h>

#include "internal.h"


/* The checks of the functions that need finite elements: tol; a, then b
 * (NULL: none, else a line) finite; both non-zero; neither at infinity (a
 * is a line when a_line). */
P2_INLINE int finite_elements(const p2_vec3 *a, int a_line, const p2_vec3 *b, double tol)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(a->v, 3);
    if (b)
        P2_REQUIRE_FINITE(b->v, 3);
    if (p2__is_zero(a->v, 3) || (b && p2__is_zero(b->v, 3)))
        return P2_EDEGENERATE;
    if ((a_line ? p2__ideal_line(a->v, tol) : p2__ideal_point(a->v, tol))
        || (b && p2__ideal_line(b->v, tol)))
        return P2_EIDEAL;
    return P2_OK;
}

/*
 * out = a x b, refused when |a x b| <= tol |a| |b|: the sine of the angle
 * between the two vectors of R^3 is at most tol, so a and b are the same
 * element of P^2 to the tolerance.  Computed on copies scaled by powers of
 * two; the result is a x b exactly when representable.  The argument
 * checks first, as in the workers below.
 */
static int cross_distinct(p2_vec3 *out, const p2_vec3 *a, const p2_vec3 *b, double tol)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(a->v, 3);
    P2_REQUIRE_FINITE(b->v, 3);
    if (p2__is_zero(a->v, 3) || p2__is_zero(b->v, 3))
        return P2_EDEGENERATE;
    int ea = p2__exponent(a->v, 3), eb = p2__exponent(b->v, 3);
    double as[3], bs[3], c[3];
    p2__scale_down(as, a->v, 3, ea);
    p2__scale_down(bs, b->v, 3, eb);
    p2__cross3(c, as, bs);
    double n = p2__norm_scaled(c, 3);
    if (!(n > tol * p2__norm_scaled(as, 3) * p2__norm_scaled(bs, 3)) || n == 0.0)
        return P2_EDEGENERATE;
    p2__scale_up(c, c, 3, ea + eb);
    memcpy(out->v, c, sizeof c);
    return P2_OK;
}

/* l = x × y, the line through two points (HZ result 2.4: the join) */
P2_API int p2_join(p2_vec3 *l, const p2_vec3 *x, const p2_vec3 *y, double tol)
{
    P2_REQUIRE(l && x && y);
    return cross_distinct(l, x, y, tol);
}

/* x = l × m, the intersection of two lines (HZ result 2.2: the meet) */
P2_API int p2_meet(p2_vec3 *x, const p2_vec3 *l, const p2_vec3 *m, double tol)
{
    P2_REQUIRE(x && l && m);
    return cross_distinct(x, l, m, tol);
}

/* (x1/x3, x2/x3, 1): the inhomogeneous point of a finite x */
P2_API int p2_point_normalize(p2_vec3 *out, const p2_vec3 *x, double tol)
{
    P2_REQUIRE(out && x);
    int rc = finite_elements(x, 0, NULL, tol);
    if (rc != P2_OK)
        return rc;
    double y[3] = {x->v[0] / x->v[2], x->v[1] / x->v[2], 1.0};
    return p2__put_finite(out->v, y, 3, P2_EIDEAL); /* tol so small that x/x3 overflows */
}

/* l / sqrt(a^2 + b^2): then l . (x, y, 1) is the signed distance */
P2_API int p2_line_normalize(p2_vec3 *out, const p2_vec3 *l, double tol)
{
    P2_REQUIRE(out && l);
    int rc = finite_elements(l, 1, NULL, tol);
    if (rc != P2_OK)
        return rc;
    double n = p2__norm(l->v, 2);
    double y[3] = {l->v[0] / n, l->v[1] / n, l->v[2] / n};
    return p2__put_finite(out->v, y, 3, P2_EIDEAL);
}

P2_API int p2_point_is_ideal(int *ideal, const p2_vec3 *x, double tol)
{
    P2_REQUIRE(ideal && x);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(x->v, 3);
    if (p2__is_zero(x->v, 3))
        return P2_EDEGENERATE;
    *ideal = p2__ideal_point(x->v, tol);
    return P2_OK;
}

/* l_inf = (0, 0, 1): x . l_inf = 0 exactly for the ideal points */
P2_API int p2_line_at_infinity(p2_vec3 *l)
{
    P2_REQUIRE(l);
    static const p2_vec3 l_inf = {{0.0, 0.0, 1.0}};
    *l = l_inf;
    return P2_OK;
}

/* x . l = 0 (HZ result 2.1), as |x . l| <= tol |x| |l|: the cosine of the angle of
 * the two vectors of R^3 */
P2_API int p2_incident(int *on, const p2_vec3 *x, const p2_vec3 *l, double tol)
{
    P2_REQUIRE(on && x && l);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(x->v, 3);
    P2_REQUIRE_FINITE(l->v, 3);
    if (p2__is_zero(x->v, 3) || p2__is_zero(l->v, 3))
        return P2_EDEGENERATE;
    double ux[3], ul[3];
    p2__unit3(ux, x->v);
    p2__unit3(ul, l->v);
    *on = fabs(p2__dot3(ux, ul)) <= tol;
    return P2_OK;
}

/* |det [a; b; c]| <= tol |a| |b| |c|: the volume of the parallelepiped of
 * the three unit vectors, 0 exactly when they are linearly dependent */
static int dependent3(int *yes, const p2_vec3 *a, const p2_vec3 *b, const p2_vec3 *c,
                      double tol)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(a->v, 3);
    P2_REQUIRE_FINITE(b->v, 3);
    P2_REQUIRE_FINITE(c->v, 3);
    if (p2__is_zero(a->v, 3) || p2__is_zero(b->v, 3) || p2__is_zero(c->v, 3))
        return P2_EDEGENERATE;
    double ua[3], ub[3], uc[3], ab[3];
    p2__unit3(ua, a->v);
    p2__unit3(ub, b->v);
    p2__unit3(uc, c->v);
    p2__cross3(ab, ua, ub);
    *yes = fabs(p2__dot3(ab, uc)) <= tol;
    return P2_OK;
}

P2_API int p2_collinear(int *yes, const p2_vec3 *x, const p2_vec3 *y, const p2_vec3 *z,
                        double tol)
{
    P2_REQUIRE(yes && x && y && z);
    return dependent3(yes, x, y, z, tol);
}

P2_API int p2_concurrent(int *yes, const p2_vec3 *l, const p2_vec3 *m, const p2_vec3 *n,
                         double tol)
{
    P2_REQUIRE(yes && l && m && n);
    return dependent3(yes, l, m, n, tol);
}

/* d = (a x1/x3 + b x2/x3 + c) / sqrt(a^2 + b^2), positive on the side the
 * normal (a, b) points to */
P2_API int p2_point_line_distance(double *d, const p2_vec3 *x, const p2_vec3 *l, double tol)
{
    P2_REQUIRE(d && x && l);
    int rc = finite_elements(x, 0, l, tol);
    if (rc != P2_OK)
        return rc;
    double n = p2__norm(l->v, 2);
    double px = x->v[0] / x->v[2], py = x->v[1] / x->v[2];
    double r = (l->v[0] / n) * px + (l->v[1] / n) * py + l->v[2] / n;
    return p2__put_finite(d, &r, 1, P2_EIDEAL); /* tol so small that a coordinate overflows */
}

/* The angle in [0, pi/2] between two finite lines: the angle between their
 * normals (a, b), either way round, since l and -l are the same line. */
P2_API int p2_line_angle(double *theta, const p2_vec3 *l, const p2_vec3 *m, double tol)
{
    P2_REQUIRE(theta && l && m);
    int rc = finite_elements(l, 1, m, tol);
    if (rc != P2_OK)
        return rc;
    double nl[2], nm[2];
    p2__scale_down(nl, l->v, 2, p2__exponent(l->v, 2));
    p2__scale_down(nm, m->v, 2, p2__exponent(m->v, 2));
    double s = nl[0] * nm[1] - nl[1] * nm[0];
    double c = nl[0] * nm[0] + nl[1] * nm[1];
    *theta = atan2(fabs(s), fabs(c));
    return P2_OK;
}

/* l × l_inf = (b, -a, 0): the point at infinity of l, its direction */
P2_API int p2_line_direction(p2_vec3 *d, const p2_vec3 *l, double tol)
{
    P2_REQUIRE(d && l);
    int rc = finite_elements(l, 1, NULL, tol);
    if (rc != P2_OK)
        return rc;
    double y[3] = {l->v[1], -l->v[0], 0.0};
    memcpy(d->v, y, sizeof y);
    return P2_OK;
}

/*
 * The line through x whose point at infinity is v: x × v, oriented by the
 * sign of x3 so that the normal it has does not depend on the scale of x.
 * x and l are scaled by powers of two first.
 */
static int line_through(p2_vec3 *out, const p2_vec3 *l, const p2_vec3 *x, double tol,
                        int perpendicular)
{
    int rc = finite_elements(x, 0, l, tol);
    if (rc != P2_OK)
        return rc;
    int el = p2__exponent(l->v, 3), ex = p2__exponent(x->v, 3);
    double ls[3], xs[3], v[3], y[3];
    p2__scale_down(ls, l->v, 3, el);
    p2__scale_down(xs, x->v, 3, ex);
    if (perpendicular) { /* v = (a, b, 0), the direction of the normal */
        v[0] = ls[0];
        v[1] = ls[1];
    } else {             /* v = (b, -a, 0), the direction of l */
        v[0] = ls[1];
        v[1] = -ls[0];
    }
    v[2] = 0.0;
    p2__cross3(y, xs, v);
    if (xs[2] < 0.0)
        p2__negate(y, 3);
    p2__scale_up(y, y, 3, el + ex);
    memcpy(out->v, y, sizeof y);
    return P2_OK;
}

/* x × (b, -a, 0) = (a x3, b x3, -(a x1 + b x2)), up to the sign of x3 */
P2_API int p2_line_parallel_through(p2_vec3 *out, const p2_vec3 *l, const p2_vec3 *x,
                                    double tol)
{
    P2_REQUIRE(out && l && x);
    return line_through(out, l, x, tol, 0);
}

/* x × (a, b, 0) = (-b x3, a x3, b x1 - a x2), up to the sign of x3 */
P2_API int p2_line_perpendicular_through(p2_vec3 *out, const p2_vec3 *l, const p2_vec3 *x,
                                         double tol)
{
    P2_REQUIRE(out && l && x);
    return line_through(out, l, x, tol, 1);
}
