/*
 * lm.h — the one Levenberg-Marquardt iteration of the library (lm.c).
 * The refinement drives it over the tangent space of |H|_F = 1
 * (refine_lm.c); the geometric circle and ellipse fits through p2__lsq_lm,
 * its client for residuals streamed into the normal equations.  It knows
 * the models only through callbacks (linear-algebra layer).  Nothing here
 * is part of the ABI.
 *
 * Each iteration solves, for m <= 9 parameters, the damped system
 *     (A + lambda D) d = r,   D = diag(max(A_ii, dfloor max_j A_jj))
 * (Marquardt's scaling; r = -g, g = J^T e, for plain least squares, a
 * reduced system for a model that eliminates unknowns) and tries the step;
 * with pred = lambda d^T D d - d^T g, the decrease of the linear model, and
 * rho = (cost - cost') / pred the gain ratio (Nielsen's update):
 *     accepted (cost' < cost):  lambda *= max(1/3, 1 - (2 rho - 1)^3), nu = 2;
 *     refused:                  lambda *= nu, nu *= 2.
 * The stop rule (P2_STOP_*): ZERO at cost 0; XTOL when |d|^2 <= xtol^2 size2
 * (the step is not tried); FTOL when an accepted step lowers the cost by
 * <= ftol of it, or when right after one the linear model predicts no more;
 * STALLED when lambda > 1e19 lambda0 (no step can lower the cost); MAXITER
 * after max_iter steps.
 */
#ifndef P2_LM_H
#define P2_LM_H

#include <stddef.h>
#include <string.h>

/* The sums of one damped step: |d|^2, d^T D d and d^T g over d (by
 * p2__lm_run), plus what a model's lift adds for unknowns it eliminated;
 * size2 (set by the lift) the squared size of the parameters, for xtol. */
typedef struct p2__lm_step {
    double step2, wstep2, dot_g, size2;
} p2__lm_step;

/* A model: its parameter count and four callbacks on its own state ctx. */
typedef struct p2__lm_model {
    int m; /* 1..9 */
    /* the system at the current point for the damping lambda: a (m x m,
     * row-major, undamped in the parameters) and the gradient g; 0, or 1
     * when a model that eliminates unknowns also gives au, whose diagonal
     * gives D, and the right side r (else au = a and r = -g) */
    int (*system)(void *ctx, double lambda, double *a, double *g, double *au, double *r);
    /* the trial point from the step d; sets st->size2 */
    void (*lift)(void *ctx, p2__lm_step *st, const double *d, double lambda);
    /* *cost at the trial point; 0 when it is outside the model's domain */
    int (*trial)(void *ctx, double *cost);
    void (*accept)(void *ctx); /* the trial point becomes the current one */
    void *ctx;
} p2__lm_model;

/* The damping schedule (lambda0, dfloor) and the stop rule's bounds. */
typedef struct p2__lm_control {
    int max_iter;
    double ftol, xtol, lambda0, dfloor;
} p2__lm_control;

struct p2__lm_result {
    int iterations, stop;
    double cost0, cost;
};

/* Iterate from the current point of f, of cost cost0. */
void p2__lm_run(struct p2__lm_result *res, const p2__lm_model *f, const p2__lm_control *c,
                double cost0);

/*
 * The residuals r_i(p) and their Jacobian, accumulated: *cost = sum r_i^2,
 * jtj (m x m, row-major) = sum J_i^T J_i and jtr = sum J_i^T r_i.
 * Returns 0, or non-zero when p is outside the model's domain.
 */
typedef int p2__lsq_eval(double *cost, double *jtj, double *jtr, const double *p, void *ctx);

/* the sums of a p2__lsq_eval at zero, then residual by residual: r with its
 * gradient J (m values) added */
static inline void p2__lsq_clear(double *cost, double *jtj, double *jtr, int m)
{
    *cost = 0.0;
    memset(jtj, 0, (size_t)(m * m) * sizeof *jtj);
    memset(jtr, 0, (size_t)m * sizeof *jtr);
}

static inline void p2__lsq_add(double *cost, double *jtj, double *jtr, const double *J, double r,
                               int m)
{
    *cost += r * r;
    for (int a = 0; a < m; a++) {
        jtr[a] += J[a] * r;
        for (int b = 0; b < m; b++)
            jtj[a * m + b] += J[a] * J[b];
    }
}

typedef struct p2__lsq {
    int m; /* parameters, <= 9 */
    p2__lsq_eval *eval;
    void *ctx;
} p2__lsq;

/* Minimise sum r_i^2 from p (moved to the minimiser found) with
 * lambda0 = 1e-3 max_i (J^T J)_ii and D = diag(J^T J); returns the number
 * of iterations, *cost the final sum of squares. */
int p2__lsq_lm(double *p, double *cost, const p2__lsq *f, int max_iter, double ftol,
               double xtol);

#endif /* P2_LM_H */
