/*
 * conic_form.c — the quadratic form of a conic as the conic files use it:
 * its unit representative, its value x^T q y, an orthonormal basis of a
 * plane, the points of the form on a line, and the sign rule of the
 * homogeneous points they return.
 */
#include <string.h>

#include "conic_internal.h"

int p2__conic_unit(double q[3][3], const p2_mat3 *c)
{
    double big = p2__max_abs9(c);
    if (big == 0.0)
        return 0;
    /* scaled by the largest entry first: the sums below cannot overflow,
     * and what underflows is negligible against the entry of size 1/2..1
     * (p2__prescale for a subnormal one). */
    double pre = p2__prescale(big);
    double inv = 0.5 / (big * pre), s[3][3], ss = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            s[i][j] = (c->m[i][j] * pre * inv) + (c->m[j][i] * pre * inv);
            ss += s[i][j] * s[i][j];
        }
    if (ss == 0.0)
        return 0;
    double k = 1.0 / sqrt(ss);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            q[i][j] = s[i][j] * k;
    return 1;
}

int p2__conic_pair(p2_mat3 *c, const double a[3], const double b[3])
{
    P2_REQUIRE_FINITE(a, 3);
    P2_REQUIRE_FINITE(b, 3);
    double u[3], v[3];
    if (p2__unit3(u, a) == 0.0 || p2__unit3(v, b) == 0.0)
        return P2_EDEGENERATE;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c->m[i][j] = u[i] * v[j] + v[i] * u[j];
    return P2_OK;
}

void p2__plane_basis(double p[3], double q[3], const double n[3])
{
    int k = 0;
    for (int i = 1; i < 3; i++)
        if (fabs(n[i]) < fabs(n[k]))
            k = i;
    double e[3] = {0, 0, 0}, t[3];
    e[k] = 1.0;
    p2__cross3(t, n, e);
    p2__unit3(p, t);
    p2__cross3(q, n, p); /* unit: n and p are orthonormal */
}

double p2__form(double q[3][3], const double x[3], const double y[3])
{
    double s = 0.0;
    for (int i = 0; i < 3; i++)
        s += x[i] * p2__dot3(q[i], y);
    return s;
}

int p2__pencil_points(double pts[2][3], double q[3][3], const double p[3],
                      const double r[3], double tol)
{
    double alpha = p2__form(q, p, p), beta = p2__form(q, p, r), gamma = p2__form(q, r, r);
    /* q and p, r are of unit size: no overflow in the squares */
    double dag = 0.5 * (alpha - gamma);
    double half = 0.5 * (alpha + gamma), rad = sqrt(dag * dag + beta * beta);
    double m1 = half + (half >= 0 ? rad : -rad);
    double det = alpha * gamma - beta * beta;
    if (!(fabs(m1) > tol))
        return -1;
    double m2 = det / m1;
    double st[2][2];
    int count;
    if (fabs(m2) <= tol) {
        /* the eigenvector of m2: the null direction of M - m2 I */
        double u0 = beta, u1 = m2 - alpha, v0 = m2 - gamma, v1 = beta;
        if (u0 * u0 + u1 * u1 >= v0 * v0 + v1 * v1) {
            st[0][0] = u0;
            st[0][1] = u1;
        } else {
            st[0][0] = v0;
            st[0][1] = v1;
        }
        count = 1;
    } else if (det < 0.0) {
        /* roots (gamma, k) and (k, alpha), k = -(beta + sign(beta) sqrt(disc)):
         * no cancellation, no division */
        double disc = beta * beta - alpha * gamma;
        double k = -(beta + (beta >= 0 ? sqrt(disc) : -sqrt(disc)));
        st[0][0] = gamma;
        st[0][1] = k;
        st[1][0] = k;
        st[1][1] = alpha;
        count = 2;
    } else {
        return 0;
    }
    for (int i = 0; i < count; i++) {
        double x[3];
        for (int j = 0; j < 3; j++)
            x[j] = st[i][0] * p[j] + st[i][1] * r[j];
        p2__unit3(pts[i], x);
    }
    return count;
}

void p2__point_sign(p2_vec3 *out, const double u[3])
{
    double s = 1.0;
    if (u[2] != 0.0)
        s = u[2] < 0 ? -1.0 : 1.0;
    else if (u[0] != 0.0)
        s = u[0] < 0 ? -1.0 : 1.0;
    else
        s = u[1] < 0 ? -1.0 : 1.0;
    for (int i = 0; i < 3; i++)
        out->v[i] = s * u[i] + 0.0;
}

void p2__point_out(p2_vec3 *out, const double x[3])
{
    double u[3];
    if (p2__unit3(u, x) == 0.0) {
        memset(out->v, 0, sizeof out->v);
        return;
    }
    p2__point_sign(out, u);
}
