/*
 * conic_circle.c — circle fits returning (centre, radius), in the data's
 * conditioned frame x^ = s (x - c): the algebraic fit of Kasa, the least
 * squares of x^2 + y^2 + D x + E y + F over (D, E, F) (a linear problem,
 * exact for points on a circle), and the geometric one, least squares on
 * the distances |x_i - c| - r by Levenberg-Marquardt from it.
 */
#include <string.h>

#include "condition.h"
#include "conic_internal.h"
#include "lm.h"

/* Kasa in the conditioned frame: normal equations M z = -g of
 * min sum (u^2 + v^2 + D u + E v + F)^2, M = sum w w^T, w = (u, v, 1) */
static int kasa(double circ[3], const p2__sim2 *t, size_t n, const double *xy, double tol)
{
    double m[3][3] = {{0}}, g[3] = {0};
    for (size_t i = 0; i < n; i++) {
        double u = t->s * (xy[2 * i] - t->cx), v = t->s * (xy[2 * i + 1] - t->cy);
        double w[3] = {u, v, 1.0}, r = u * u + v * v;
        for (int a = 0; a < 3; a++) {
            g[a] += w[a] * r;
            for (int b = 0; b < 3; b++)
                m[a][b] += w[a] * w[b];
        }
    }
    /* collinear points: M singular to tol (its smallest eigenvalue) */
    double ev[3], vec[3][3];
    p2__sym3_eigen(ev, vec, m);
    if (!(fabs(ev[2]) > tol * fabs(ev[0])))
        return P2_EDEGENERATE;
    double z[3] = {0, 0, 0};
    for (int k = 0; k < 3; k++) {
        double proj = -(vec[0][k] * g[0] + vec[1][k] * g[1] + vec[2][k] * g[2]) / ev[k];
        for (int a = 0; a < 3; a++)
            z[a] += proj * vec[a][k];
    }
    double a0 = -0.5 * z[0], b0 = -0.5 * z[1], r2 = a0 * a0 + b0 * b0 - z[2];
    if (!(r2 > 0))
        return P2_EDEGENERATE;
    circ[0] = a0;
    circ[1] = b0;
    circ[2] = sqrt(r2);
    return P2_OK;
}

static void circle_out(double out[3], const double c[3], const p2__sim2 *t)
{
    out[0] = t->cx + c[0] / t->s;
    out[1] = t->cy + c[1] / t->s;
    out[2] = c[2] / t->s;
}

static int circle_prepare(double c[3], p2__sim2 *t, size_t n, const double *xy, double tol)
{
    if (p2__sim2_points(t, n, xy, NULL) != P2_OK)
        return P2_EDEGENERATE;
    return kasa(c, t, n, xy, tol);
}

P2_API int p2_circle_fit(double circle[3], size_t n, const double *xy, double tol)
{
    P2_REQUIRE(circle && xy);
    P2_REQUIRE(n >= 3);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE_ARRAY(xy, 2 * n);
    double c[3];
    p2__sim2 t;
    int rc = circle_prepare(c, &t, n, xy, tol);
    if (rc != P2_OK)
        return rc;
    circle_out(circle, c, &t);
    return P2_OK;
}

/* d_i = |x_i - c| - r; dd_i/dc = -(x_i - c) / |x_i - c|, dd_i/dr = -1 */
struct circle_data {
    const double *xy;
    size_t n;
    const p2__sim2 *t;
};

static int circle_eval(double *cost, double *jtj, double *jtr, const double *p, void *ctx)
{
    const struct circle_data *e = ctx;
    memset(jtj, 0, 9 * sizeof(double));
    memset(jtr, 0, 3 * sizeof(double));
    double c = 0.0;
    for (size_t i = 0; i < e->n; i++) {
        double u = e->t->s * (e->xy[2 * i] - e->t->cx) - p[0];
        double v = e->t->s * (e->xy[2 * i + 1] - e->t->cy) - p[1];
        double rho = hypot(u, v), d = rho - p[2];
        double J[3] = {rho > 0 ? -u / rho : 0.0, rho > 0 ? -v / rho : 0.0, -1.0};
        c += d * d;
        for (int a = 0; a < 3; a++) {
            jtr[a] += J[a] * d;
            for (int b = 0; b < 3; b++)
                jtj[a * 3 + b] += J[a] * J[b];
        }
    }
    *cost = c;
    return 0;
}

P2_API int p2_circle_fit_geometric(double circle[3], double *rms, size_t n, const double *xy,
                                   double tol)
{
    P2_REQUIRE(circle && xy);
    P2_REQUIRE(n >= 3);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE_ARRAY(xy, 2 * n);
    double c[3], cost;
    p2__sim2 t;
    int rc = circle_prepare(c, &t, n, xy, tol);
    if (rc != P2_OK)
        return rc;
    struct circle_data e = {xy, n, &t};
    p2__lsq f = {3, circle_eval, &e};
    p2__lsq_lm(c, &cost, &f, 200, 1e-15, 1e-13);
    if (!p2__all_finite(c, 3))
        return P2_ENOCONV;
    c[2] = fabs(c[2]);
    circle_out(circle, c, &t);
    if (rms)
        *rms = sqrt(cost / (double)n) / t.s;
    return P2_OK;
}
