/*
 * refine.h — the refinement driver's one private entry (refine.c), for
 * p2_homography_estimate (estimate_ml.c).  Nothing here is part of the ABI.
 */
#ifndef P2_REFINE_H
#define P2_REFINE_H

#include "internal.h"

/* The arguments of the refinement other than the data, checked (P2_OK or
 * P2_EINVAL) and resolved: the workspace size, the defaults for the zeros
 * of opt.  Shared with p2_homography_estimate, which checks them before
 * its DLT runs. */
struct p2__refine_args {
    size_t need;
    int max_iter;
    double ftol, xtol;
};
int p2__refine_args(struct p2__refine_args *a, size_t n, int cost, const p2_refine_info *info,
                    const p2_refine_options *opt, const void *work, size_t work_size);

#endif /* P2_REFINE_H */
