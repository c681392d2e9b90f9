/*
 * conic_ellipse.c — the ellipse fits that return (centre, semi-axes,
 * angle): computed in the data's conditioned frame x^ = s (x - c), where
 * the conic is of unit size at the origin, and only then moved to the
 * caller's frame.  Data far from the origin keep their precision even
 * where a 3 x 3 matrix in the caller's frame could not hold the ellipse.
 */

#include "condition.h"
#include "conic_frame.h"
#include "lm.h"

/* the algebraic ellipse fit in the conditioned frame, as parameters there */
static int fit_conditioned(double q[5], p2__sim2 *t, size_t n, const double *xy, double tol)
{
    double k[6];
    int rc = p2__ellipse_conditioned(k, t, n, xy, tol), kind;
    if (rc != P2_OK)
        return rc;
    p2_mat3 c;
    rc = p2_conic_from_coeffs(&c, k);
    if (rc == P2_OK)
        rc = p2_conic_axes(&kind, q, &c, tol);
    if (rc != P2_OK || (kind != P2_CONIC_ELLIPSE && kind != P2_CONIC_CIRCLE))
        return P2_EDEGENERATE;
    return P2_OK;
}

P2_API int p2_ellipse_fit(double params[5], size_t n, const double *xy, double tol)
{
    P2_REQUIRE(params && xy);
    P2_REQUIRE(n >= 5);
    double q[5];
    p2__sim2 t;
    int rc = fit_conditioned(q, &t, n, xy, tol);
    if (rc != P2_OK)
        return rc;
    return p2__fit_out(params, NULL, q, 5, 2, 0.0, n, &t);
}

/* the geometric fit's residuals, the signed distances d_i, and their
 * gradient by the envelope theorem: at the foot X(t_i) of x_i with unit
 * normal n_i (towards x_i), d_i = n_i.(x_i - X(t_i)) and
 *     dd_i / dp = -n_i^T dX / dp (t_i fixed),
 * X = c + R (a cos t, b sin t): dX/dc = I, dX/da = R (cos t, 0),
 * dX/db = R (0, sin t), dX/dtheta = R' (a cos t, b sin t). */
static int ellipse_eval(double *cost, double *jtj, double *jtr, const double *p, void *ctx)
{
    const struct p2__fit_data *e = ctx;
    if (!(p[2] > 0 && p[3] > 0))
        return 1;
    p2__lsq_clear(cost, jtj, jtr, 5);
    double cs = cos(p[4]), sn = sin(p[4]);
    for (size_t i = 0; i < e->n; i++) {
        const double x[2] = {e->t->s * (e->xy[2 * i] - e->t->cx),
                             e->t->s * (e->xy[2 * i + 1] - e->t->cy)};
        double foot[2], y[2], ft[2];
        double d = p2__ellipse_foot(foot, y, ft, p, x);
        /* the unit normal at the foot, in the ellipse's frame: grad of
         * (u/a)^2 + (v/b)^2, oriented so that d = n.(y - ft) */
        double g0 = ft[0] / (p[2] * p[2]), g1 = ft[1] / (p[3] * p[3]), gn = hypot(g0, g1);
        double n0 = g0 / gn, n1 = g1 / gn;
        double ct = ft[0] / p[2], st = ft[1] / p[3];
        /* in the caller's (conditioned) frame: N = R n */
        double N0 = cs * n0 - sn * n1, N1 = sn * n0 + cs * n1;
        double J[5] = {-N0, -N1, -n0 * ct, -n1 * st,
                       -(N0 * (-(foot[1] - p[1])) + N1 * (foot[0] - p[0]))};
        p2__lsq_add(cost, jtj, jtr, J, d, 5);
    }
    return 0;
}

P2_API int p2_ellipse_fit_geometric(double params[5], double *rms, size_t n, const double *xy,
                                    double tol)
{
    P2_REQUIRE(params && xy);
    P2_REQUIRE(n >= 5);
    double q[5], cost;
    p2__sim2 t;
    int rc = fit_conditioned(q, &t, n, xy, tol);
    if (rc != P2_OK)
        return rc;
    if (q[2] == q[3]) /* a circle: any angle; the fit needs a distinct pair */
        q[3] *= 1.0 - 1e-9;
    struct p2__fit_data e = {xy, n, &t};
    p2__lsq f = {5, ellipse_eval, &e};
    p2__lsq_lm(q, &cost, &f, 200, 1e-15, 1e-13);
    if (!p2__all_finite(q, 5) || !(q[2] > 0 && q[3] > 0))
        return P2_ENOCONV;
    /* a >= b and theta in (-pi/2, pi/2], as p2_conic_axes */
    if (q[3] > q[2]) {
        double s = q[2];
        q[2] = q[3];
        q[3] = s;
        q[4] += 0.5 * P2_PI;
    }
    q[4] = remainder(q[4], P2_PI);
    if (q[4] <= -0.5 * P2_PI)
        q[4] += P2_PI;
    return p2__fit_out(params, rms, q, 5, 2, cost, n, &t);
}
