/*
 * refine_cost.h — the residuals of the three costs in conditioned
 * coordinates and their Jacobians with respect to the 9 entries of H
 * (and, for the gold standard, the corrected point).  Private.
 */
#ifndef P2_REFINE_COST_H
#define P2_REFINE_COST_H

#include <string.h>

#include "residual.h"

/*
 * Transfer residual r = (a/c - u, b/c - v), (a, b, c) = H (x, y, 1), and its
 * Jacobian with respect to h (2 x 9, row-major) and, when jp is not NULL,
 * to (x, y) (2 x 2).  Returns 0 when H x is ideal.
 */
static inline int p2__transfer_jac(double r[2], double jh[18], double jp[4],
                                   const double h[9], double x, double y, double u, double v)
{
    double hx[3];
    p2__map_xy(hx, h, x, y);
    if (p2__ideal_mapped(hx[2], h + 6, x, y))
        return 0;
    double ic = 1.0 / hx[2], pa = hx[0] * ic, pb = hx[1] * ic;
    r[0] = pa - u;
    r[1] = pb - v;
    double p[3] = {x * ic, y * ic, ic};
    for (int k = 0; k < 3; k++) {
        jh[k] = p[k];
        jh[3 + k] = 0.0;
        jh[6 + k] = -pa * p[k];
        jh[9 + k] = 0.0;
        jh[12 + k] = p[k];
        jh[15 + k] = -pb * p[k];
    }
    if (jp) {
        /* d(a/c)/dx = (h11 - (a/c) h31) / c, ... */
        jp[0] = (h[0] - pa * h[6]) * ic;
        jp[1] = (h[1] - pa * h[7]) * ic;
        jp[2] = (h[3] - pb * h[6]) * ic;
        jp[3] = (h[4] - pb * h[7]) * ic;
    }
    return 1;
}

/*
 * Sampson residual r = L^-1 e, where e is the algebraic error (first two
 * rows of x' x H x) and L L^T = M = J J^T its Gram matrix over the point
 * coordinates (Cholesky), so that |r|^2 = e^T M^-1 e is the squared Sampson
 * error; and its exact 2 x 9 Jacobian in h.  In closed form, with
 * D = m11 m22 - m12^2,
 *     r1 = e1 / sqrt(m11),   r2 = (m11 e2 - m12 e1) / sqrt(m11 D),
 * and dr1 = (de1 - r1 dm11 / (2 m11)) / sqrt(m11),
 *     dr2 = (dN - N (dm11 / m11 + dD / D) / 2) / sqrt(m11 D),
 * N = m11 e2 - m12 e1, from the gradients of e1, e2 (linear in h) and of
 * m11, m12, m22 (quadratic in h).  Returns 0 when H x is ideal (M singular).
 */
static inline int p2__sampson_jac(double r[2], double jh[18], const double h[9],
                                       double x, double y, double u, double v)
{
    double c = h[6] * x + h[7] * y + h[8];
    if (p2__ideal_mapped(c, h + 6, x, y))
        return 0;
    double a = h[0] * x + h[1] * y + h[2], b = h[3] * x + h[4] * y + h[5];
    double e1 = v * c - b, e2 = a - u * c;
    double j11 = v * h[6] - h[3], j12 = v * h[7] - h[4];
    double j21 = h[0] - u * h[6], j22 = h[1] - u * h[7];
    double m11 = j11 * j11 + j12 * j12 + c * c, m22 = j21 * j21 + j22 * j22 + c * c;
    double m12 = j11 * j21 + j12 * j22, d = m11 * m22 - m12 * m12;
    if (!(m11 > 0.0) || !(d > 0.0))
        return 0;
    double de1[9] = {0, 0, 0, -x, -y, -1, v * x, v * y, v};
    double de2[9] = {x, y, 1, 0, 0, 0, -u * x, -u * y, -u};
    double dm11[9] = {0, 0, 0, -2 * j11, -2 * j12, 0, 2 * (j11 * v + c * x),
                      2 * (j12 * v + c * y), 2 * c};
    double dm22[9] = {2 * j21, 2 * j22, 0, 0, 0, 0, 2 * (c * x - u * j21),
                      2 * (c * y - u * j22), 2 * c};
    double dm12[9] = {j11, j12, 0, -j21, -j22, 0, v * j21 - u * j11, v * j22 - u * j12, 0};
    double s11 = sqrt(m11), k2 = 1.0 / sqrt(m11 * d), nn = m11 * e2 - m12 * e1;
    r[0] = e1 / s11;
    r[1] = nn * k2;
    for (int k = 0; k < 9; k++) {
        double dd = m22 * dm11[k] + m11 * dm22[k] - 2.0 * m12 * dm12[k];
        double dn = e2 * dm11[k] + m11 * de2[k] - e1 * dm12[k] - m12 * de1[k];
        jh[k] = (de1[k] - 0.5 * e1 * dm11[k] / m11) / s11;
        jh[9 + k] = (dn - 0.5 * nn * (dm11[k] / m11 + dd / d)) * k2;
    }
    return 1;
}

#endif /* P2_REFINE_COST_H */
