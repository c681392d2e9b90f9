/*
 * residual.h — private per-correspondence error kernels shared by
 * residual.c (the public metrics) and refine.c (the costs it minimises).
 * Nothing here is part of the ABI.
 *
 * A correspondence is x = (x, y, 1) in the first image and x' = (u, v, 1)
 * in the second; H x = (a, b, c).
 */
#ifndef P2_RESIDUAL_H
#define P2_RESIDUAL_H

#include "internal.h"

/* (a, b, c) = H (x, y, 1)  HZ (2.5) */
static inline void p2__map_xy(double out[3], const double h[9], double x, double y)
{
    out[0] = h[0] * x + h[1] * y + h[2];
    out[1] = h[3] * x + h[4] * y + h[5];
    out[2] = h[6] * x + h[7] * y + h[8];
}

/*
 * The algebraic error of the DLT and its Jacobian, the one copy of the
 * Sampson pieces: with (a, b, c) = H (x, y, 1),
 *     e1 = v c - b,   e2 = a - u c       (the first two rows of x' x H x),
 *     J = [ v h31 - h21   v h32 - h22   0   c ]  = [ j11 j12  0  c ]
 *         [ h11 - u h31   h12 - u h32  -c   0 ]    [ j21 j22 -c  0 ]
 * the Jacobian of (e1, e2) with respect to (x, y, u, v), and its Gram
 * matrix M = J J^T = [m11 m12; m12 m22], which weighs the Sampson error.
 */
struct p2__sampson {
    double c, e1, e2;
    double j11, j12, j21, j22;
    double m11, m12, m22;
};

static inline void p2__sampson_terms(struct p2__sampson *s, const double h[9],
                                     double x, double y, double u, double v)
{
    double hx[3];
    p2__map_xy(hx, h, x, y);
    s->c = hx[2];
    s->e1 = v * hx[2] - hx[1];
    s->e2 = hx[0] - u * hx[2];
    s->j11 = v * h[6] - h[3];
    s->j12 = v * h[7] - h[4];
    s->j21 = h[0] - u * h[6];
    s->j22 = h[1] - u * h[7];
    double c2 = hx[2] * hx[2];
    s->m11 = s->j11 * s->j11 + s->j12 * s->j12 + c2;
    s->m12 = s->j11 * s->j21 + s->j12 * s->j22;
    s->m22 = s->j21 * s->j21 + s->j22 * s->j22 + c2;
}

/*
 * The squared Sampson error e^T (J J^T)^-1 e, the squared distance from
 * (x, y, u, v) to the first-order approximation of the variety of
 * correspondences of H.  Returns a negative number when J J^T is singular
 * (this happens only when H x is ideal: det(J J^T) >= c^4).
 */
static inline double p2__sampson2(const double h[9], double x, double y, double u, double v)
{
    struct p2__sampson t;
    p2__sampson_terms(&t, h, x, y, u, v);
    double det = t.m11 * t.m22 - t.m12 * t.m12;
    if (!(det > 0.0))
        return -1.0;
    /* e^T M^-1 e with M^-1 = [m22 -m12; -m12 m11] / det */
    return (t.m22 * t.e1 * t.e1 - 2.0 * t.m12 * t.e1 * t.e2 + t.m11 * t.e2 * t.e2) / det;
}

#endif /* P2_RESIDUAL_H */
