/*
 * refine_lm.h — the Levenberg-Marquardt iteration of the refinement
 * (refine_lm.c) over the costs of refine_cost.h.  Above the costs, below
 * the driver (refine.c).  Nothing here is part of the ABI.
 */
#ifndef P2_REFINE_LM_H
#define P2_REFINE_LM_H

#include "refine_cost.h"

/*
 * Levenberg-Marquardt with Nielsen's damping update, from h (unit, in the
 * problem's conditioned frame) and, for the gold standard, *xhat_p (the n
 * corrected points) with *trial_p (n more; the two buffers may be swapped
 * on return).  h is moved to the minimiser found.  Each iteration solves
 * one damped step (solve_damped) and tries it, updating the damping
 * (try_step, damp_more).
 */
struct p2__lm_result {
    int iterations, stop;
    double cost0, cost;
};

void p2__levenberg_marquardt(struct p2__lm_result *res, double h[9], double **xhat_p,
                             double **trial_p, const struct p2__refine_problem *p,
                             int max_iter, double ftol, double xtol);

/* Solve a x = b for a symmetric positive definite m x m (m <= 9) by
 * Cholesky: 1, or 0 when a is not positive definite to rounding (x is then
 * not written).  Also the step of the small LM of lm_small.c. */
int p2__spd_solve(double *x, const double *a, const double *b, int m);

#endif /* P2_REFINE_LM_H */
