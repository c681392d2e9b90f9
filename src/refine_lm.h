/*
 * refine_lm.h — private pieces of the Levenberg-Marquardt refinement:
 * the conditioning frame, the tangent space of |H|_F = 1, small dense
 * solves.  Nothing here is part of the ABI.
 */
#ifndef P2_REFINE_LM_H
#define P2_REFINE_LM_H

#include "residual.h"
#include "condition.h"

/*
 * Conditioning: x_n = s1 (x - c1) in the first image, x'_n = s2 (x' - c2)
 * in the second (Hartley's centroid and scale).  When the cost measures
 * both images s1 = s2, so that it is the same multiple s^2 of the cost in
 * pixels in both and the minimiser does not move.
 */
struct p2__frame {
    p2__sim2 t1, t2; /* distances in the cost are t2.s times the original */
};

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

/* A refinement problem: the correspondences, their frame, the cost. */
struct problem {
    size_t n;
    const double *src, *dst;
    struct p2__frame f;
    int cost;
};

/* the conditioned correspondence i: (x, y, u, v) */
static inline void p2__cond_point(double q[4], const struct problem *p, size_t i)
{
    const p2__sim2 *t1 = &p->f.t1, *t2 = &p->f.t2;
    q[0] = t1->s * (p->src[2 * i] - t1->cx);
    q[1] = t1->s * (p->src[2 * i + 1] - t1->cy);
    q[2] = t2->s * (p->dst[2 * i] - t2->cx);
    q[3] = t2->s * (p->dst[2 * i + 1] - t2->cy);
}

/* The frame of the points (both images at one scale when common), 0 or
 * P2_EDEGENERATE when the points of an image coincide. */
int p2__make_frame(struct p2__frame *f, size_t n, const double *src, const double *dst,
                   int common);
/* h /= |h|; 0 when h is zero or not finite */
int p2__unit(double h[9]);
/* the first-order (Sampson) correction of the point (q[0], q[1]) */
void p2__sampson_correct(double out[2], const double h[9], const double q[4]);
/* the cost |r|^2 at h (and xhat for the gold standard), infinity when a
 * point it needs maps to infinity */
double p2__eval_cost(const double h[9], const struct problem *p, const double *xhat);
/* J^T J, J^T r and the cost of the transfer or Sampson error at h */
double p2__build_h_only(double a9[81], double g9[9], const double h[9],
                        const struct problem *p);
/* the gold standard's reduced normal equations and its back-substitution */
void p2__build_gold(double s9[81], double rhs9[9], double g9[9], double a9[81],
                    const double h[9], const struct problem *p, const double *xhat,
                    double lambda);
void p2__gold_points_step(double *trial, double *step2, double *wstep2, double *dot_g,
                          const double h[9], const double dh[9], const struct problem *p,
                          const double *xhat, double lambda);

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

#endif /* P2_REFINE_LM_H */
