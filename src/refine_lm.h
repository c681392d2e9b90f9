/*
 * refine_lm.h — the Levenberg-Marquardt iteration of the refinement
 * (refine_lm.c) over the costs of refine_cost.h.  Above the costs, below
 * the driver (refine.c).  Nothing here is part of the ABI.
 */
#ifndef P2_REFINE_LM_H
#define P2_REFINE_LM_H

#include "lm.h"
#include "refine_cost.h"

/*
 * Levenberg-Marquardt (lm.h) from h (unit, in the problem's conditioned
 * frame) and, for the gold standard, *xhat_p (the n corrected points) with
 * *trial_p (n more; the two buffers may be swapped on return).  h is moved
 * to the minimiser found.
 */
void p2__levenberg_marquardt(struct p2__lm_result *res, double h[9], double **xhat_p,
                             double **trial_p, const struct p2__refine_problem *p,
                             int max_iter, double ftol, double xtol);

#endif /* P2_REFINE_LM_H */
