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

/* q = p2__conic_unit of [a b 0; b c 0; 0 0 d], |a|, |b|, |c| <= 1 up to
 * rounding and d in {-1, 0, 1}: the same operations on the non-zero
 * entries (the zeros add nothing to the sums), so the same bits */
static void cf_unit(double q[3][3], double a, double b, double c, double d)
{
    double big = p2__max(p2__max(fabs(a), fabs(b)), p2__max(fabs(c), fabs(d)));
    if (big != 1.0) { /* the general path (a rounded ratio above 1, or d = 0) */
        p2_mat3 t = {{{a, b, 0.0}, {b, c, 0.0}, {0.0, 0.0, d}}};
        memset(q, 0, 9 * sizeof q[0][0]);
        p2__conic_unit(q, &t);
        return;
    }
    /* big = 1: pre = 1, inv = 0.5, s = x inv + x inv (x itself unless
     * x is subnormal) */
    a = a * 0.5 + a * 0.5;
    b = b * 0.5 + b * 0.5;
    c = c * 0.5 + c * 0.5;
    double ss = a * a + b * b;
    ss += b * b;
    ss += c * c;
    ss += d * d;
    const double k = 1.0 / sqrt(ss);
    q[0][0] = a * k;
    q[0][1] = q[1][0] = b * k;
    q[1][1] = c * k;
    q[0][2] = q[2][0] = q[1][2] = q[2][1] = 0.0 * k;
    q[2][2] = d * k;
}

/* the family CENTRAL: centre, centred constant, the conic of the frame */
static int central(p2__conic_frame *f, double tol, int classes)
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
    /* divided, not multiplied by 1 / |mu1|, which overflows for a
     * subnormal mu1; each ratio is at most 1 */
    const double k = fabs(f->mu1);
    cf_unit(f->cf, f->q[0][0] / k, f->q[0][1] / k, f->q[1][1] / k,
            f->fc_zero ? 0.0 : (s > 0 ? 1.0 : -1.0));
    if (classes)
        p2__conic_classes(&f->proj, &f->aff, f->cf, tol);
    return P2_OK;
}

static int frame_of_unit(p2__conic_frame *f, double tol, int classes);

/* The frame; the classes (proj, aff, rank) only when classes is set: the
 * frame itself (family, centre, C_f) does not depend on them. */
static int frame_build(p2__conic_frame *f, const p2_mat3 *c, double tol, int classes)
{
    memset(f, 0, sizeof *f);
    if (!p2__conic_unit(f->q, c))
        return P2_EDEGENERATE;
    return frame_of_unit(f, tol, classes);
}

/* the same from f->q = C^, already made (the rest of f zero) */
static int frame_of_unit(p2__conic_frame *f, double tol, int classes)
{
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
        rc = central(f, tol, classes);
    }
    f->rank = rank_of(f->proj);
    return rc;
}

int p2__conic_frame_make(p2__conic_frame *f, const p2_mat3 *c, double tol)
{
    return frame_build(f, c, tol, 1);
}

int p2__conic_frame_bare(p2__conic_frame *f, double q[3][3])
{
    memset(f, 0, sizeof *f);
    memcpy(f->q, q, sizeof f->q);
    return frame_of_unit(f, 0.0, 0);
}

int p2__conic_frame_held(const p2__conic_frame *f)
{
    return f->fc_err <= P2__CONIC_HOLD * fabs(f->fc);
}

int p2__conic_frame_lost(const p2__conic_frame *f)
{
    return f->family == P2__FAMILY_CENTRAL && f->fc != 0.0 && !p2__conic_frame_held(f);
}

/* ---- the similarity of the frame, and points and lines through it ---- */

int p2__parabola_vertex(double v[2], double *focal, const p2__conic_frame *f)
{
    /* mu1 (s - s_v)^2 = -2 beta (r - r_v), s = e1.x, r = e2.x */
    const double sv = -f->gamma / f->mu1, rv = -f->fc / (2.0 * f->beta * f->mu1);
    const double out[3] = {sv * f->e1[0] + rv * f->e2[0], sv * f->e1[1] + rv * f->e2[1],
                           0.5 * fabs(f->beta / f->mu1)};
    if (!p2__all_finite(out, 3) || !(f->fc_err <= P2__CONIC_HOLD * f->beta * f->beta))
        return P2_ERANGE;
    v[0] = out[0];
    v[1] = out[1];
    *focal = out[2];
    return P2_OK;
}

int p2__conic_to_frame(double q[3][3], const double g[3])
{
    const double s = g[2], x[3] = {g[0], g[1], 1.0};
    double y[3];
    for (int i = 0; i < 3; i++)
        y[i] = p2__dot3(q[i], x);
    p2_mat3 t = {{{s * s * q[0][0], s * s * q[0][1], s * y[0]},
                  {s * s * q[1][0], s * s * q[1][1], s * y[1]},
                  {s * y[0], s * y[1], p2__dot3(x, y)}}};
    double r[3][3];
    if (!p2__all_finite(&t.m[0][0], 9) || !p2__conic_unit(r, &t))
        return 0;
    memcpy(q, r, sizeof r);
    return 1;
}

/* the anchor and the size of the conic's own frame: 1 when it has a size
 * of its own, 0 when only the anchor (lines through a point, parallel
 * lines at one line) or nothing (the identity: l_inf a component) */
static int anchor_size(double g[3], const p2__conic_frame *f)
{
    g[0] = g[1] = 0.0;
    g[2] = 1.0;
    if (f->family == P2__FAMILY_CENTRAL) {
        g[0] = f->x0[0];
        g[1] = f->x0[1];
        g[2] = f->fc_zero ? 1.0 : sqrt(fabs(f->fc)) / sqrt(fabs(f->mu1));
        return !f->fc_zero;
    }
    if (f->family != P2__FAMILY_PARALLEL)
        return 0;
    if (!f->beta_zero)
        return p2__parabola_vertex(g, &g[2], f) == P2_OK;
    /* parallel lines: the foot of their mid-line, their half gap */
    const double sv = -f->gamma / f->mu1;
    g[0] = sv * f->e1[0];
    g[1] = sv * f->e1[1];
    g[2] = f->fc_zero ? 1.0 : sqrt(fabs(f->fc)) / fabs(f->mu1);
    return !f->fc_zero;
}

/* the size of the argument: the distance of the point (line) arg from the
 * anchor.  At the anchor to rounding (or ideal, or l_inf, or beyond the
 * range) the argument's unit vector is one in every frame, and the size
 * is the anchor's distance from the origin (1 at the origin): the lines
 * through the anchor, which it meets, are then known to eps there. */
static double size_of_arg(const double g[3], const double arg[3], int is_line)
{
    double u[3], d, err;
    p2__unit3(u, arg);
    if (is_line) { /* |l.(x0, 1)| / |(l0, l1)| */
        d = fabs(u[0] * g[0] + u[1] * g[1] + u[2]);
        err = fabs(u[0] * g[0]) + fabs(u[1] * g[1]) + fabs(u[2]);
        d /= hypot(u[0], u[1]);
    } else {
        d = hypot(u[0] - g[0] * u[2], u[1] - g[1] * u[2]);
        err = fabs(u[0]) + fabs(u[1]) + (fabs(g[0]) + fabs(g[1])) * fabs(u[2]);
        d /= fabs(u[2]);
    }
    /* at the anchor to rounding: the anchor itself (see sim_point_in) */
    if (!(d > 0.0) || !isfinite(d) || !(d * fabs(is_line ? 1.0 : u[2]) > P2__CONIC_ROUND * err)) {
        double a = hypot(g[0], g[1]);
        return isfinite(a) && a > 0.0 ? a : 1.0;
    }
    return d;
}

void p2__conic_sim_make(p2__conic_sim *s, const p2__conic_frame *f, const double arg[3],
                        int is_line)
{
    int own = anchor_size(s->g, f);
    if (!p2__all_finite(s->g, 3) || !(s->g[2] > 0.0)) {
        s->g[0] = s->g[1] = 0.0;
        s->g[2] = 1.0;
        own = 0;
    }
    if (!own && (s->g[0] != 0.0 || s->g[1] != 0.0))
        s->g[2] = size_of_arg(s->g, arg, is_line);
    memcpy(s->q, f->q, sizeof s->q);
    if (f->family == P2__FAMILY_CENTRAL) /* exactly centred: C_f */
        memcpy(s->q, f->cf, sizeof s->q);
    else if (!p2__conic_to_frame(s->q, s->g)) {
        s->g[0] = s->g[1] = 0.0;
        s->g[2] = 1.0;
        memcpy(s->q, f->q, sizeof s->q);
    }
}

/* y = in unit, k = g scaled by 2^-e, e the exponent that brings the
 * largest of |x0|, |y0|, s to [0.5, 1), at least 0: the products of the
 * maps below then cannot overflow */
static int sim_prepare(double y[3], double k[3], const p2__conic_sim *s, const double in[3])
{
    int e = p2__exponent(s->g, 3);
    e = e > 0 ? e : 0;
    p2__unit3(y, in);
    if (e == 0) /* 2^-0 g = g: the frame of a conic of size about 1 */
        memcpy(k, s->g, 3 * sizeof k[0]);
    else
        p2__scale_down(k, s->g, 3, e);
    return e;
}

/* u = G^-1 x ~ (X - x0 W, Y - y0 W, s W), unit */
void p2__sim_point_in(double u[3], const p2__conic_sim *s, const double x[3])
{
    double y[3], k[3];
    int e = sim_prepare(y, k, s, x);
    const double y0 = p2__ldexp(y[0], -e), y1 = p2__ldexp(y[1], -e);
    double v[3] = {y0 - k[0] * y[2], y1 - k[1] * y[2], k[2] * y[2]};
    /* the anchor to the rounding of the difference: exactly the anchor */
    double err = fabs(y0) + fabs(y1) + (fabs(k[0]) + fabs(k[1])) * fabs(y[2]);
    if (!(hypot(v[0], v[1]) > P2__CONIC_ROUND * err))
        v[0] = v[1] = 0.0;
    p2__unit3(u, v);
}

/* l_f = G^T l ~ (s l0, s l1, l0 x0 + l1 y0 + l2), unit */
void p2__sim_line_in(double lf[3], const p2__conic_sim *s, const double l[3])
{
    double y[3], k[3];
    int e = sim_prepare(y, k, s, l);
    const double c = p2__ldexp(y[2], -e);
    double v[3] = {k[2] * y[0], k[2] * y[1], y[0] * k[0] + y[1] * k[1] + c};
    /* through the anchor to the rounding of l.(x0, 1): exactly through it */
    if (!(fabs(v[2]) > P2__CONIC_ROUND * (fabs(y[0] * k[0]) + fabs(y[1] * k[1]) + fabs(c))))
        v[2] = 0.0;
    p2__unit3(lf, v);
}

/* x = G u ~ (s u0 + x0 u2, s u1 + y0 u2, u2), unit */
void p2__sim_point_out(double x[3], const p2__conic_sim *s, const double u[3])
{
    double y[3], k[3];
    int e = sim_prepare(y, k, s, u);
    const double v[3] = {k[2] * y[0] + k[0] * y[2], k[2] * y[1] + k[1] * y[2],
                         p2__ldexp(y[2], -e)};
    p2__unit3(x, v);
}

/* l = G^-T l_f ~ (lf0, lf1, s lf2 - x0 lf0 - y0 lf1), unit */
void p2__sim_line_out(double l[3], const p2__conic_sim *s, const double lf[3])
{
    double y[3], k[3];
    int e = sim_prepare(y, k, s, lf);
    const double v[3] = {p2__ldexp(y[0], -e), p2__ldexp(y[1], -e),
                         k[2] * y[2] - k[0] * y[0] - k[1] * y[1]};
    p2__unit3(l, v);
}

int p2__conic_sim_of(p2__conic_sim *s, int *rank, double u[3], const p2_mat3 *c,
                     const double arg[3], int is_line, double tol)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    P2_REQUIRE_FINITE(arg, 3);
    if (p2__is_zero(arg, 3))
        return P2_EDEGENERATE;
    p2__conic_frame f;
    int rc = frame_build(&f, c, tol, rank != NULL);
    if (rc == P2_EDEGENERATE)
        return rc;
    if (rc != P2_OK) { /* a centre beyond the range: the caller's frame */
        s->g[0] = s->g[1] = 0.0;
        s->g[2] = 1.0;
        memcpy(s->q, f.q, sizeof s->q);
        if (rank) {
            double w[3], v[3][3];
            p2__sym3_eigen(w, v, s->q);
            *rank = (fabs(w[0]) > tol) + (fabs(w[1]) > tol) + (fabs(w[2]) > tol);
        }
    } else {
        p2__conic_sim_make(s, &f, arg, is_line);
        if (rank)
            *rank = f.rank;
    }
    if (is_line)
        p2__sim_line_in(u, s, arg);
    else
        p2__sim_point_in(u, s, arg);
    return P2_OK;
}
