/*
 * lm_small.h — Levenberg-Marquardt for small parameter vectors (m <= 9)
 * over residuals streamed by a callback into the normal equations, so that
 * no n-sized buffer is needed (lm_small.c).  The geometric circle and
 * ellipse fits use it.  Nothing here is part of the ABI.
 */
#ifndef P2_LM_SMALL_H
#define P2_LM_SMALL_H

#include <stddef.h>

/*
 * The residuals r_i(p) and their Jacobian, accumulated: *cost = sum r_i^2,
 * jtj (m x m, row-major) = sum J_i^T J_i and jtr = sum J_i^T r_i.
 * Returns 0, or non-zero when p is outside the model's domain.
 */
typedef int p2__lsq_eval(double *cost, double *jtj, double *jtr, const double *p, void *ctx);

typedef struct p2__lsq {
    int m;             /* parameters, <= 9 */
    p2__lsq_eval *eval;
    void *ctx;
} p2__lsq;

/* Minimise from p (moved to the minimiser found); returns the number of
 * iterations, *cost the final sum of squares.  Stops when a step changes
 * the cost by <= ftol of it or p by <= xtol of |p|, or after max_iter. */
int p2__lsq_lm(double *p, double *cost, const p2__lsq *f, int max_iter, double ftol,
               double xtol);

#endif
