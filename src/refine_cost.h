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
    if (p2__is_ideal(hx[2], h + 6, x, y))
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

/* Forward-mode derivatives: a value and its gradient in the 9 entries of H. */
typedef struct { double v, d[9]; } p2__dual;

static inline p2__dual p2__dlin(double ka, const p2__dual *a, double kb, const p2__dual *b)
{
    p2__dual r;
    r.v = ka * a->v + kb * b->v;
    for (int k = 0; k < 9; k++)
        r.d[k] = ka * a->d[k] + kb * b->d[k];
    return r;
}

static inline p2__dual p2__dmul(const p2__dual *a, const p2__dual *b)
{
    p2__dual r;
    r.v = a->v * b->v;
    for (int k = 0; k < 9; k++)
        r.d[k] = a->d[k] * b->v + a->v * b->d[k];
    return r;
}

/* a b + c d */
static inline p2__dual p2__ddot2(const p2__dual *a, const p2__dual *b,
                                 const p2__dual *c, const p2__dual *d)
{
    p2__dual r;
    r.v = a->v * b->v + c->v * d->v;
    for (int k = 0; k < 9; k++)
        r.d[k] = a->d[k] * b->v + a->v * b->d[k] + c->d[k] * d->v + c->v * d->d[k];
    return r;
}

static inline p2__dual p2__ddiv(const p2__dual *a, const p2__dual *b)
{
    p2__dual r;
    double ib = 1.0 / b->v;
    r.v = a->v * ib;
    for (int k = 0; k < 9; k++)
        r.d[k] = (a->d[k] - r.v * b->d[k]) * ib;
    return r;
}

static inline p2__dual p2__dsqrt(const p2__dual *a)
{
    p2__dual r;
    r.v = sqrt(a->v);
    double k2 = 0.5 / r.v;
    for (int k = 0; k < 9; k++)
        r.d[k] = a->d[k] * k2;
    return r;
}

/*
 * Sampson residual r = L^-1 e, where e is the algebraic error (first two
 * rows of x' x H x) and L L^T = J J^T its Gram matrix over the point
 * coordinates (Cholesky), so that |r|^2 = e^T (J J^T)^-1 e is the squared
 * Sampson error; and its exact 2 x 9 Jacobian in h.  Returns 0 when H x is
 * ideal (J J^T singular).
 */
static inline int p2__sampson_jac(double r[2], double jh[18], const double h[9],
                                  double x, double y, double u, double v)
{
    p2__dual hd[9];
    for (int i = 0; i < 9; i++) {
        memset(&hd[i], 0, sizeof hd[i]);
        hd[i].v = h[i];
        hd[i].d[i] = 1.0;
    }
    double c0 = h[6] * x + h[7] * y + h[8];
    if (p2__is_ideal(c0, h + 6, x, y))
        return 0;
    p2__dual a, b, c, t;
    a = p2__dlin(x, &hd[0], y, &hd[1]);
    a = p2__dlin(1.0, &a, 1.0, &hd[2]);
    b = p2__dlin(x, &hd[3], y, &hd[4]);
    b = p2__dlin(1.0, &b, 1.0, &hd[5]);
    c = p2__dlin(x, &hd[6], y, &hd[7]);
    c = p2__dlin(1.0, &c, 1.0, &hd[8]);
    p2__dual e1 = p2__dlin(v, &c, -1.0, &b);   /* v c - b */
    p2__dual e2 = p2__dlin(1.0, &a, -u, &c);   /* a - u c */
    p2__dual j11 = p2__dlin(v, &hd[6], -1.0, &hd[3]);
    p2__dual j12 = p2__dlin(v, &hd[7], -1.0, &hd[4]);
    p2__dual j21 = p2__dlin(1.0, &hd[0], -u, &hd[6]);
    p2__dual j22 = p2__dlin(1.0, &hd[1], -u, &hd[7]);
    p2__dual cc = p2__dmul(&c, &c);
    p2__dual m11 = p2__ddot2(&j11, &j11, &j12, &j12);
    m11 = p2__dlin(1.0, &m11, 1.0, &cc);
    p2__dual m12 = p2__ddot2(&j11, &j21, &j12, &j22);
    p2__dual m22 = p2__ddot2(&j21, &j21, &j22, &j22);
    m22 = p2__dlin(1.0, &m22, 1.0, &cc);
    if (!(m11.v > 0.0))
        return 0;
    p2__dual l11 = p2__dsqrt(&m11);
    p2__dual l21 = p2__ddiv(&m12, &l11);
    t = p2__dmul(&l21, &l21);
    t = p2__dlin(1.0, &m22, -1.0, &t);
    if (!(t.v > 0.0))
        return 0;
    p2__dual l22 = p2__dsqrt(&t);
    p2__dual r1 = p2__ddiv(&e1, &l11);
    t = p2__dmul(&l21, &r1);
    t = p2__dlin(1.0, &e2, -1.0, &t);
    p2__dual r2 = p2__ddiv(&t, &l22);
    r[0] = r1.v;
    r[1] = r2.v;
    memcpy(jh, r1.d, sizeof r1.d);
    memcpy(jh + 9, r2.d, sizeof r2.d);
    return 1;
}

#endif /* P2_REFINE_COST_H */
