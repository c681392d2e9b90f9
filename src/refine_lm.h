/*
 * refine_lm.h — the Levenberg-Marquardt step of the refinement
 * (refine_lm.c): the tangent space of |H|_F = 1, small dense solves, and
 * the iteration over the costs of refine_cost.h.  Above the costs, below
 * the driver (refine.c).  Nothing here is part of the ABI.
 */
#ifndef P2_REFINE_LM_H
#define P2_REFINE_LM_H

#include "refine_cost.h"

/* Householder reflection Q = I - 2 w w^T / |w|^2 with Q h = -+e_k, h unit:
 * the columns j != k of Q are an orthonormal basis of the tangent space
 * h^T dh = 0 of the unit sphere |h| = 1 at h. */
struct p2__tangent {
    double w[9];
    double beta; /* 2 / |w|^2 */
    int k;
};

void p2__tangent_at(struct p2__tangent *t, const double h[9]);
/* a8 = U^T a9 U and g8 = U^T g9 (U: the columns j != k of Q) */
void p2__tangent_project(double a8[64], double g8[8], const struct p2__tangent *t,
                         const double a9[81], const double g9[9]);
/* g8 = U^T g9 */
void p2__tangent_vec(double g8[8], const struct p2__tangent *t, const double g9[9]);
/* dh = U d8 */
void p2__tangent_lift(double dh[9], const struct p2__tangent *t, const double d8[8]);

/* Solve a x = b for a symmetric positive definite m x m (m <= 9) by
 * Cholesky; returns 0 when a is not positive definite to rounding. */
int p2__spd_solve(double *x, const double *a, const double *b, int m);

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

#endif /* P2_REFINE_LM_H */
