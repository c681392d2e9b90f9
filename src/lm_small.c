/*
 * lm_small.c — Levenberg-Marquardt for a few parameters (lm_small.h), with
 * Marquardt's diagonal scaling and Nielsen's damping update:
 *     (J^T J + lambda diag(J^T J)) dp = -J^T r,
 *     rho = (cost - cost') / (dp^T (lambda D dp - J^T r)),
 *     accepted: lambda *= max(1/3, 1 - (2 rho - 1)^3), nu = 2;
 *     refused:  lambda *= nu, nu *= 2.
 */
#include <string.h>

#include "internal.h"
#include "lm_small.h"
#include "refine_lm.h"

int p2__lsq_lm(double *p, double *cost, const p2__lsq *f, int max_iter, double ftol,
               double xtol)
{
    const int m = f->m;
    double jtj[81], jtr[9], a[81], d[9], trial[9], tj[81], tr[9], c0, c1;
    if (f->eval(&c0, jtj, jtr, p, f->ctx))
        return 0;
    double lambda = 0.0, nu = 2.0;
    for (int i = 0; i < m; i++)
        lambda = p2__max(lambda, jtj[i * m + i]);
    lambda *= 1e-3;
    int it = 0;
    while (it < max_iter && c0 > 0.0) {
        it++;
        memcpy(a, jtj, sizeof(double) * (size_t)(m * m));
        for (int i = 0; i < m; i++) {
            double di = p2__max(jtj[i * m + i], 1e-300);
            a[i * m + i] += lambda * di;
            d[i] = -jtr[i];
        }
        double dp[9];
        if (!p2__spd_solve(dp, a, d, m)) {
            lambda = lambda * nu + 1e-300;
            nu *= 2.0;
            continue;
        }
        double np = 0.0, ndp = 0.0, pred = 0.0;
        for (int i = 0; i < m; i++) {
            trial[i] = p[i] + dp[i];
            np += p[i] * p[i];
            ndp += dp[i] * dp[i];
            pred += dp[i] * (lambda * p2__max(jtj[i * m + i], 1e-300) * dp[i] - jtr[i]);
        }
        if (!f->eval(&c1, tj, tr, trial, f->ctx) && c1 < c0) {
            double rho = pred > 0 ? (c0 - c1) / pred : 1.0, t = 2.0 * rho - 1.0;
            lambda *= p2__max(1.0 / 3.0, 1.0 - t * t * t);
            nu = 2.0;
            int done = c0 - c1 <= ftol * c0 || sqrt(ndp) <= xtol * (sqrt(np) + xtol);
            memcpy(p, trial, sizeof(double) * (size_t)m);
            memcpy(jtj, tj, sizeof(double) * (size_t)(m * m));
            memcpy(jtr, tr, sizeof(double) * (size_t)m);
            c0 = c1;
            if (done)
                break;
        } else {
            if (sqrt(ndp) <= xtol * (sqrt(np) + xtol))
                break; /* no smaller step can help: at the minimum */
            lambda *= nu;
            nu *= 2.0;
        }
    }
    *cost = c0;
    return it;
}
