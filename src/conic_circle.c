/*
 * conic_circle.c — circle fits returning (centre, radius), in the data's
 * conditioned frame x^ = s (x - c): the algebraic fit of Kasa, the least
 * squares of x^2 + y^2 + D x + E y + F over (D, E, F) (a linear problem,
 * exact for points on a circle), and the geometric one, least squares on
 * the distances |x_i - c| - r by Levenberg-Marquardt from it.
 */

#include "condition.h"
#include "svd.h"
#include "conic_internal.h"
#include "lm.h"

/*
 * Kasa in the conditioned frame: min |W z + r|, rows w = (u, v, 1),
 * r = u^2 + v^2, z = (D, E, F), by the streaming QR of [W r] (no normal
 * equations: the conditioning of W, not its square):
 *     R11 z = -r1,  [W r] = Q [R11 r1; 0 rho].
 * Collinear points: W singular to tol, (s3 / s1)^2 <= tol for the singular
 * values of R11 (the eigenvalues of W^T W), or to its rounding,
 * s3 <= ROUND_PIVOT s1, where z is not determined by the data's digits.
 */
static int kasa(double circ[3], const p2__sim2 *t, size_t n, const double *xy, double tol)
{
    p2__qr q;
    p2__qr_init(&q, 4);
    for (size_t i = 0; i < n; i++) {
        double u = t->s * (xy[2 * i] - t->cx), v = t->s * (xy[2 * i + 1] - t->cy);
        const double row[4] = {u, v, 1.0, u * u + v * v};
        p2__qr_add(&q, row);
    }
    p2__qr_flush(&q);
    /* a reflector meets a column whose remaining squared norm underflows
     * (then R may hold NaN) only when W is singular far below its rounding:
     * s3 <= that norm < 2^-500 <= s1 2^-500 */
    for (int a = 0; a < 4; a++)
        if (!p2__all_finite(q.r[a], 4))
            return P2_EDEGENERATE;
    double r11[9], sv[3];
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            r11[3 * a + b] = q.r[a][b];
    int rc = p2__svd(sv, NULL, 3, 3, r11);
    if (rc != P2_OK)
        return rc;
    const double ratio = sv[2] / sv[0];
    if (!(ratio > P2_ROUND_PIVOT) || !(ratio * ratio > tol))
        return P2_EDEGENERATE;
    double z[3];
    for (int a = 2; a >= 0; a--) {
        double acc = -q.r[a][3];
        for (int b = a + 1; b < 3; b++)
            acc -= q.r[a][b] * z[b];
        z[a] = acc / q.r[a][a];
    }
    double a0 = -0.5 * z[0], b0 = -0.5 * z[1], r2 = a0 * a0 + b0 * b0 - z[2];
    if (!(r2 > 0))
        return P2_EDEGENERATE;
    circ[0] = a0;
    circ[1] = b0;
    circ[2] = sqrt(r2);
    return P2_OK;
}

int p2__fit_out(double *out, double *rms, const double *q, int nq, int nlen, double cost,
                size_t n, const p2__sim2 *t)
{
    double o[5] = {t->cx + q[0] / t->s, t->cy + q[1] / t->s};
    for (int i = 2; i < nq; i++)
        o[i] = i < 2 + nlen ? q[i] / t->s : q[i];
    double dev = sqrt(cost / (double)n) / t->s;
    if (rms && !isfinite(dev))
        return P2_ERANGE;
    int rc = p2__put_finite(out, o, (size_t)nq, P2_ERANGE);
    if (rc == P2_OK && rms)
        *rms = dev;
    return rc;
}

/* the checks of tol and xy, the conditioning's P2_EDEGENERATE (coincident
 * points) and P2_ERANGE (a spread beyond the range), then Kasa */
static int circle_prepare(double c[3], p2__sim2 *t, size_t n, const double *xy, double tol)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(xy, 2 * n);
    int rc = p2__sim2_points(t, n, xy, NULL);
    if (rc != P2_OK)
        return rc;
    return kasa(c, t, n, xy, tol);
}

P2_API int p2_circle_fit(double circle[3], size_t n, const double *xy, double tol)
{
    P2_REQUIRE(circle && xy);
    P2_REQUIRE(n >= 3);
    double c[3];
    p2__sim2 t;
    int rc = circle_prepare(c, &t, n, xy, tol);
    if (rc != P2_OK)
        return rc;
    return p2__fit_out(circle, NULL, c, 3, 1, 0.0, n, &t);
}

/* d_i = |x_i - c| - r; dd_i/dc = -(x_i - c) / |x_i - c|, dd_i/dr = -1 */
static int circle_eval(double *cost, double *jtj, double *jtr, const double *p, void *ctx)
{
    const struct p2__fit_data *e = ctx;
    p2__lsq_clear(cost, jtj, jtr, 3);
    for (size_t i = 0; i < e->n; i++) {
        double u = e->t->s * (e->xy[2 * i] - e->t->cx) - p[0];
        double v = e->t->s * (e->xy[2 * i + 1] - e->t->cy) - p[1];
        double rho = hypot(u, v), d = rho - p[2];
        double J[3] = {rho > 0 ? -u / rho : 0.0, rho > 0 ? -v / rho : 0.0, -1.0};
        p2__lsq_add(cost, jtj, jtr, J, d, 3);
    }
    return 0;
}

P2_API int p2_circle_fit_geometric(double circle[3], double *rms, size_t n, const double *xy,
                                   double tol)
{
    P2_REQUIRE(circle && xy);
    P2_REQUIRE(n >= 3);
    double c[3], cost;
    p2__sim2 t;
    int rc = circle_prepare(c, &t, n, xy, tol);
    if (rc != P2_OK)
        return rc;
    struct p2__fit_data e = {xy, n, &t};
    p2__lsq f = {3, circle_eval, &e};
    /* the LM accepts only steps of a smaller finite cost: c stays finite */
    p2__lsq_lm(c, &cost, &f, 200, 1e-15, 1e-13);
    c[2] = fabs(c[2]);
    return p2__fit_out(circle, rms, c, 3, 1, cost, n, &t);
}
