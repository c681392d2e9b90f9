/*
 * conic_frame.c — a conic in its own frame: the family, centre, centred
 * constant and classes of conic_frame.h, on which the class, rank, centre,
 * axes and split of every conic call are read.
 */
#include <string.h>

#include "conic_frame.h"

/* eigenvalues of the symmetric 2 x 2 [a b; b c], |m1| >= |m2|: the smaller
 * from det / the larger (no cancellation beyond that of det) */
static void eig2(double *m1, double *m2, double a, double b, double c)
{
    double half = 0.5 * (a + c), rad = hypot(0.5 * (a - c), b);
    *m1 = half + (half >= 0 ? rad : -rad);
    *m2 = *m1 != 0.0 ? (a * c - b * b) / *m1 : 0.0;
}

void p2__conic_classes(int *proj, int *aff, double q[3][3], double tol)
{
    double w[3], v[3][3], mu1, mu2;
    p2__sym3_eigen(w, v, q);
    eig2(&mu1, &mu2, q[0][0], q[0][1], q[1][1]);
    int rank = (fabs(w[0]) > tol) + (fabs(w[1]) > tol) + (fabs(w[2]) > tol);
    int l_inf_in = !(fabs(mu1) > tol), l_inf_tangent = !(fabs(mu2) > tol);
    if (rank == 3) {
        if ((w[0] > 0) == (w[1] > 0) && (w[1] > 0) == (w[2] > 0)) {
            /* an imaginary circle passes through I, J as a real one does */
            *proj = P2_CONIC_PROJ_IMAGINARY;
            *aff = 0.5 * fabs(mu1 - mu2) <= tol ? P2_CONIC_IMAGINARY_CIRCLE : P2_CONIC_IMAGINARY;
            return;
        }
        *proj = P2_CONIC_PROJ_REAL;
        if (l_inf_tangent)
            *aff = P2_CONIC_PARABOLA;
        else if (mu1 * mu2 < 0)
            *aff = P2_CONIC_HYPERBOLA;
        else if (0.5 * fabs(mu1 - mu2) <= tol)
            *aff = P2_CONIC_CIRCLE;
        else
            *aff = P2_CONIC_ELLIPSE;
    } else if (rank == 2) {
        if (w[0] * w[1] < 0) {
            *proj = P2_CONIC_PROJ_LINE_PAIR;
            *aff = l_inf_in        ? P2_CONIC_LINE_AND_INFINITY
                   : l_inf_tangent ? P2_CONIC_LINES_PARALLEL
                                   : P2_CONIC_LINES_CROSSING;
        } else {
            *proj = P2_CONIC_PROJ_COMPLEX_PAIR;
            *aff = l_inf_tangent ? P2_CONIC_COMPLEX_LINES_PARALLEL
                                 : P2_CONIC_COMPLEX_LINES_CROSSING;
        }
    } else {
        *proj = P2_CONIC_PROJ_REPEATED_LINE;
        *aff = l_inf_in ? P2_CONIC_REPEATED_INFINITY : P2_CONIC_REPEATED_LINE;
    }
}

static int rank_of(int proj)
{
    return proj <= P2_CONIC_PROJ_IMAGINARY ? 3 : proj <= P2_CONIC_PROJ_COMPLEX_PAIR ? 2 : 1;
}

/* A = mu1 e1 e1^T + mu2 e2 e2^T, |mu1| >= |mu2|, e2 = e1 rotated by +90 deg */
static void block_eigen(p2__conic_frame *f)
{
    /* A brought to a largest entry of 1 first: a c - b^2 would underflow
     * for a block of 1e-160 (a conic 1e80 times larger than its distance
     * to the origin's unit) */
    double k = p2__max(fabs(f->q[0][0]), p2__max(fabs(f->q[0][1]), fabs(f->q[1][1])));
    if (k == 0.0) {
        f->e1[0] = f->e2[1] = 1.0;
        return;
    }
    const double a = f->q[0][0] / k, b = f->q[0][1] / k, c = f->q[1][1] / k;
    double theta = 0.5 * atan2(2.0 * b, a - c), m1, m2;
    eig2(&m1, &m2, a, b, c);
    double cs = cos(theta), sn = sin(theta);
    /* the Rayleigh quotients along (cs, sn) and (-sn, cs) say which is e1:
     * the one nearer m1 (by magnitude alone, +-m of a rectangular
     * hyperbola would tie) */
    double la = a * cs * cs + 2.0 * b * cs * sn + c * sn * sn;
    double lb = a * sn * sn - 2.0 * b * cs * sn + c * cs * cs;
    if (fabs(la - m1) <= fabs(lb - m1)) {
        f->e1[0] = cs;
        f->e1[1] = sn;
    } else {
        f->e1[0] = -sn;
        f->e1[1] = cs;
    }
    f->e2[0] = -f->e1[1];
    f->e2[1] = f->e1[0];
    f->mu1 = k * m1;
    f->mu2 = k * m2;
}

/* the family PARALLEL: a parabola (beta != 0) or a pair of parallel lines */
static void parallel(p2__conic_frame *f)
{
    /* mu1 f'' = f mu1 - gamma^2: f'' itself overflows for a small mu1 */
    const double fm = f->q[2][2] * f->mu1, g2 = f->gamma * f->gamma;
    double bn = hypot(f->q[0][2], f->q[1][2]);
    f->beta_zero = !(fabs(f->beta) > P2__CONIC_ROUND * bn);
    f->fc = fm - g2;
    f->fc_err = P2__CONIC_ROUND * (fabs(fm) + g2);
    f->fc_zero = !(fabs(f->fc) > f->fc_err);
    if (!f->beta_zero) {
        f->proj = P2_CONIC_PROJ_REAL;
        f->aff = P2_CONIC_PARABOLA;
    } else if (f->fc_zero) {
        f->proj = P2_CONIC_PROJ_REPEATED_LINE;
        f->aff = P2_CONIC_REPEATED_LINE;
    } else if (f->fc < 0) { /* -f'' / mu1 = -(mu1 f'') / mu1^2 > 0 */
        f->proj = P2_CONIC_PROJ_LINE_PAIR;
        f->aff = P2_CONIC_LINES_PARALLEL;
    } else {
        f->proj = P2_CONIC_PROJ_COMPLEX_PAIR;
        f->aff = P2_CONIC_COMPLEX_LINES_PARALLEL;
    }
}

/* the family CENTRAL: centre, centred constant, the conic of the frame */
static int central(p2__conic_frame *f, double tol)
{
    /* x0 = -A^-1 b = -(gamma / mu1) e1 - (beta / mu2) e2 */
    const double k1 = f->gamma / f->mu1, k2 = f->beta / f->mu2;
    double x[3] = {-(k1 * f->e1[0] + k2 * f->e2[0]), -(k1 * f->e1[1] + k2 * f->e2[1]), 1.0};
    if (!p2__all_finite(x, 2))
        return P2_ERANGE;
    /* f' = x~^T C^ x~, first-order insensitive to the error of x0 (its
     * gradient there is 2 (A x0 + b) = 0); delta its rounding bound */
    double s = 0.0, m = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            s += x[i] * f->q[i][j] * x[j];
            m += fabs(x[i]) * fabs(f->q[i][j]) * fabs(x[j]);
        }
    if (!isfinite(m))
        return P2_ERANGE;
    f->x0[0] = x[0];
    f->x0[1] = x[1];
    f->fc = s;
    f->fc_err = P2__CONIC_ROUND * m;
    f->fc_zero = !(fabs(s) > f->fc_err);
    /* C_f = [A / |mu1|, 0; 0, sign f'] (or 0): translated to x0, scaled by
     * sqrt|f' / mu1| */
    p2_mat3 cf = {{{0}}};
    double k = 1.0 / fabs(f->mu1);
    cf.m[0][0] = f->q[0][0] * k;
    cf.m[0][1] = cf.m[1][0] = f->q[0][1] * k;
    cf.m[1][1] = f->q[1][1] * k;
    cf.m[2][2] = f->fc_zero ? 0.0 : (s > 0 ? 1.0 : -1.0);
    p2__conic_unit(f->cf, &cf);
    p2__conic_classes(&f->proj, &f->aff, f->cf, tol);
    return P2_OK;
}

int p2__conic_frame_make(p2__conic_frame *f, const p2_mat3 *c, double tol)
{
    memset(f, 0, sizeof *f);
    if (!p2__conic_unit(f->q, c))
        return P2_EDEGENERATE;
    block_eigen(f);
    f->gamma = f->e1[0] * f->q[0][2] + f->e1[1] * f->q[1][2];
    f->beta = f->e2[0] * f->q[0][2] + f->e2[1] * f->q[1][2];
    int rc = P2_OK;
    if (f->mu1 == 0.0) {
        int b_zero = f->q[0][2] == 0.0 && f->q[1][2] == 0.0;
        f->family = P2__FAMILY_INFINITY;
        f->proj = b_zero ? P2_CONIC_PROJ_REPEATED_LINE : P2_CONIC_PROJ_LINE_PAIR;
        f->aff = b_zero ? P2_CONIC_REPEATED_INFINITY : P2_CONIC_LINE_AND_INFINITY;
    } else if (!(fabs(f->mu2) > P2__CONIC_ROUND * fabs(f->mu1))) {
        f->family = P2__FAMILY_PARALLEL;
        f->mu2 = 0.0;
        parallel(f);
    } else {
        f->family = P2__FAMILY_CENTRAL;
        rc = central(f, tol);
    }
    f->rank = rank_of(f->proj);
    return rc;
}

int p2__conic_frame_held(const p2__conic_frame *f)
{
    return f->fc_err <= P2__CONIC_HOLD * fabs(f->fc);
}

int p2__conic_frame_lost(const p2__conic_frame *f)
{
    return f->family == P2__FAMILY_CENTRAL && f->fc != 0.0 && !p2__conic_frame_held(f);
}
