/*
 * refine_lm.h — private pieces of the Levenberg-Marquardt refinement:
 * the conditioning frame, the tangent space of |H|_F = 1, small dense
 * solves.  Nothing here is part of the ABI.
 */
#ifndef P2_REFINE_LM_H
#define P2_REFINE_LM_H

#include "residual.h"

/*
 * Conditioning: x_n = s1 (x - c1) in the first image, x'_n = s2 (x' - c2)
 * in the second (Hartley's centroid and scale).  When the cost measures
 * both images s1 = s2, so that it is the same multiple s^2 of the cost in
 * pixels in both and the minimiser does not move.
 */
struct p2__frame {
    double c1[2], c2[2];
    double s1, s2;
    double cost_scale; /* distances in the cost are this times the original */
};

/* H_n = T2 H T1^-1 (conditioned) or H = T2^-1 H_n T1 (back), as 9 doubles. */
void p2__frame_apply(double out[9], const double h[9], const struct p2__frame *f, int back);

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

#endif /* P2_REFINE_LM_H */
