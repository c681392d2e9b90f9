/*
 * refine_cost.h — the costs the refinement minimises (refine_cost.c), in
 * conditioned coordinates: the problem, its frame, the residuals and their
 * Jacobians with respect to the 9 entries of H (and, for the gold
 * standard, the corrected points).  Private: nothing here is part of the
 * ABI.  Below the LM step (refine_lm.h) and the driver (refine.c).
 */
#ifndef P2_REFINE_COST_H
#define P2_REFINE_COST_H

#include "internal.h"
#include "condition.h"
#include "residual.h"

/*
 * The frame: x_n = T1 x in the first image, x'_n = T2 x' in the second
 * (Hartley's conditioning, condition.h).  When the cost measures both
 * images t1.s = t2.s, so that it is the same multiple s^2 of the cost in
 * pixels in both and the minimiser does not move.  Distances in the cost
 * are t2.s times those of the data.
 */
struct p2__frame {
    p2__sim2 t1, t2;
};

/* The frame of the points (both images at one scale when common): P2_OK,
 * or P2_EDEGENERATE when the points of an image coincide. */
int p2__make_frame(struct p2__frame *f, size_t n, const double *src, const double *dst,
                   int common);

/* A refinement problem: the correspondences, their frame, the cost. */
struct p2__refine_problem {
    size_t n;
    const double *src, *dst;
    struct p2__frame f;
    int cost;
};

/* the conditioned correspondence i: (x, y, u, v) */
static inline void p2__cond_point(double q[4], const struct p2__refine_problem *p, size_t i)
{
    const p2__sim2 *t1 = &p->f.t1, *t2 = &p->f.t2;
    q[0] = t1->s * (p->src[2 * i] - t1->cx);
    q[1] = t1->s * (p->src[2 * i + 1] - t1->cy);
    q[2] = t2->s * (p->dst[2 * i] - t2->cx);
    q[3] = t2->s * (p->dst[2 * i + 1] - t2->cy);
}

/* h /= |h|; 0 when h is zero or not finite */
int p2__unit(double h[9]);

/* the first-order (Sampson) correction of the point (q[0], q[1]) */
void p2__sampson_correct(double out[2], const double h[9], const double q[4]);

/* the cost |r|^2 at h (and xhat for the gold standard), infinity when a
 * point it needs maps to infinity */
double p2__eval_cost(const double h[9], const struct p2__refine_problem *p,
                     const double *xhat);

/* J^T J, J^T r and the cost of the transfer or Sampson error at h */
double p2__build_h_only(double a9[81], double g9[9], const double h[9],
                        const struct p2__refine_problem *p);

/* the gold standard's reduced normal equations and its back-substitution */
void p2__build_gold(double s9[81], double rhs9[9], double g9[9], double a9[81],
                    const double h[9], const struct p2__refine_problem *p, const double *xhat,
                    double lambda);
void p2__gold_points_step(double *trial, double *step2, double *wstep2, double *dot_g,
                          const double h[9], const double dh[9],
                          const struct p2__refine_problem *p, const double *xhat,
                          double lambda);

#endif /* P2_REFINE_COST_H */
