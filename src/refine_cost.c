/*
 * refine_cost.c — the costs the refinement minimises (refine.c), in
 * conditioned coordinates: their values, their normal equations, and the
 * gold standard's per-point elimination.
 */
#include <string.h>

#include "refine_cost.h"

/* Hartley's frame of each image; when common, both at the harmonic mean
 * of the two scales, s = 2 / (1/s1 + 1/s2) (the mean distance sqrt(2) of
 * the two images together) */
int p2__make_frame(struct p2__frame *f, size_t n, const double *src, const double *dst,
                   int common)
{
    if (p2__sim2_points(&f->t1, n, src, NULL) != P2_OK
        || p2__sim2_points(&f->t2, n, dst, NULL) != P2_OK)
        return P2_EDEGENERATE;
    if (common)
        f->t1.s = f->t2.s = 2.0 / (1.0 / f->t1.s + 1.0 / f->t2.s);
    if (!isfinite(f->t1.s) || !isfinite(f->t2.s))
        return P2_EDEGENERATE;
    return P2_OK;
}

int p2__unit(double h[9])
{
    double norm = p2__norm(h, 9);
    if (!(norm > 0.0) || !isfinite(norm))
        return 0;
    for (int k = 0; k < 9; k++)
        h[k] /= norm;
    return 1;
}

/* The first-order (Sampson) correction of (x, y) towards the variety of H. */
void p2__sampson_correct(double out[2], const double h[9], const double q[4])
{
    struct p2__sampson t;
    p2__sampson_terms(&t, h, q[0], q[1], q[2], q[3]);
    double det = t.m11 * t.m22 - t.m12 * t.m12;
    out[0] = q[0];
    out[1] = q[1];
    if (!(det > 0.0))
        return;
    double w0 = (t.m22 * t.e1 - t.m12 * t.e2) / det, w1 = (t.m11 * t.e2 - t.m12 * t.e1) / det;
    /* delta = -J^T (J J^T)^-1 e, its (x, y) part */
    out[0] -= t.j11 * w0 + t.j21 * w1;
    out[1] -= t.j12 * w0 + t.j22 * w1;
}

static double sq(double a) { return a * a; }

/* The cost: the sum of squared residuals in conditioned coordinates, or
 * infinity when a point it needs maps to infinity. */
double p2__eval_cost(const double h[9], const struct p2__refine_problem *p, const double *xhat)
{
    double sum = 0.0, q[4], hx[3];
    for (size_t i = 0; i < p->n; i++) {
        p2__cond_point(q, p, i);
        if (p->cost == P2_COST_GOLD) {
            double xh = xhat[2 * i], yh = xhat[2 * i + 1];
            p2__map_xy(hx, h, xh, yh);
            if (p2__ideal_mapped(hx[2], h + 6, xh, yh))
                return INFINITY;
            sum += sq(xh - q[0]) + sq(yh - q[1]) + sq(hx[0] / hx[2] - q[2])
                 + sq(hx[1] / hx[2] - q[3]);
        } else {
            p2__map_xy(hx, h, q[0], q[1]);
            if (p2__ideal_mapped(hx[2], h + 6, q[0], q[1]))
                return INFINITY;
            if (p->cost == P2_COST_TRANSFER) {
                sum += sq(hx[0] / hx[2] - q[2]) + sq(hx[1] / hx[2] - q[3]);
            } else {
                double r2 = p2__sampson2(h, q[0], q[1], q[2], q[3]);
                if (r2 < 0.0)
                    return INFINITY;
                sum += r2;
            }
        }
    }
    return sum;
}

/*
 * Sampson residual r = L^-1 e, where e is the algebraic error and
 * L L^T = M = J J^T its Gram matrix over the point coordinates (Cholesky;
 * p2__sampson_terms), so that |r|^2 = e^T M^-1 e is the squared Sampson
 * error; and its exact 2 x 9 Jacobian in h.  In closed form, with
 * D = m11 m22 - m12^2,
 *     r1 = e1 / sqrt(m11),   r2 = (m11 e2 - m12 e1) / sqrt(m11 D),
 * and dr1 = (de1 - r1 dm11 / (2 m11)) / sqrt(m11),
 *     dr2 = (dN - N (dm11 / m11 + dD / D) / 2) / sqrt(m11 D),
 * N = m11 e2 - m12 e1, from the gradients of e1, e2 (linear in h) and of
 * m11, m12, m22 (quadratic in h).  Returns 0 when H x is ideal (M singular).
 */
static int sampson_jac(double r[2], double jh[18], const double h[9],
                       double x, double y, double u, double v)
{
    struct p2__sampson t;
    p2__sampson_terms(&t, h, x, y, u, v);
    if (p2__ideal_mapped(t.c, h + 6, x, y))
        return 0;
    const double c = t.c, e1 = t.e1, e2 = t.e2, j11 = t.j11, j12 = t.j12;
    const double j21 = t.j21, j22 = t.j22, m11 = t.m11, m12 = t.m12, m22 = t.m22;
    double d = m11 * m22 - m12 * m12;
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

/* a += J^T J, g += J^T r for a 2 x 9 Jacobian (upper triangle of a only) */
static inline void accumulate(double a[81], double g[9], const double jh[18], const double r[2])
{
    for (int k = 0; k < 9; k++) {
        double j0 = jh[k], j1 = jh[9 + k];
        if (j0 == 0.0 && j1 == 0.0)
            continue;
        for (int l = k; l < 9; l++)
            a[9 * k + l] += j0 * jh[l] + j1 * jh[9 + l];
        g[k] += j0 * r[0] + j1 * r[1];
    }
}

/* the symmetric 9 x 9 matrix of six 3 x 3 blocks (h1h1, h2h2, h1h2, h1h3,
 * h2h3, h3h3), each a symmetric 3 x 3 given by its 6 distinct entries */
static void assemble(double a9[81], double sums[6][6])
{
    static const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
    static const int row[6] = {0, 1, 0, 0, 1, 2}, col[6] = {0, 1, 1, 2, 2, 2};
    for (int b = 0; b < 6; b++)
        for (int k = 0; k < 3; k++)
            for (int l = 0; l < 3; l++) {
                double v = sums[b][idx[k][l]];
                a9[9 * (3 * row[b] + k) + 3 * col[b] + l] = v;
                a9[9 * (3 * col[b] + l) + 3 * row[b] + k] = v;
            }
}

/*
 * Normal equations of the transfer cost, by blocks: with p = (x, y, 1) / c,
 * the rows of J are [p, 0, -(a/c) p] and [0, p, -(b/c) p], so J^T J is made
 * of four weighted sums of p p^T (a quarter of the work of the 9 x 9 sum).
 */
static double build_transfer(double a9[81], double g9[9], const double h[9],
                             const struct p2__refine_problem *p)
{
    /* the sums in named scalars, so that they live in registers */
    double s0[6] = {0}, s1[6] = {0}, s2[6] = {0}, s3[6] = {0}, g[9] = {0}, cost = 0.0;
    const double c1x = p->f.t1.cx, c1y = p->f.t1.cy, c2x = p->f.t2.cx, c2y = p->f.t2.cy;
    const double k1 = p->f.t1.s, k2 = p->f.t2.s;
    for (size_t i = 0; i < p->n; i++) {
        double x = k1 * (p->src[2 * i] - c1x), y = k1 * (p->src[2 * i + 1] - c1y);
        double u = k2 * (p->dst[2 * i] - c2x), v = k2 * (p->dst[2 * i + 1] - c2y);
        double c = h[6] * x + h[7] * y + h[8];
        if (p2__ideal_mapped(c, h + 6, x, y))
            return INFINITY;
        double ic = 1.0 / c;
        double pa = (h[0] * x + h[1] * y + h[2]) * ic, pb = (h[3] * x + h[4] * y + h[5]) * ic;
        double r0 = pa - u, r1 = pb - v;
        double v0 = x * ic, v1 = y * ic, v2 = ic;
        double pp[6] = {v0 * v0, v0 * v1, v0 * v2, v1 * v1, v1 * v2, v2 * v2};
        double w3 = pa * pa + pb * pb, t = pa * r0 + pb * r1;
        cost += r0 * r0 + r1 * r1;
        for (int l = 0; l < 6; l++) {
            s0[l] += pp[l];
            s1[l] += pa * pp[l];
            s2[l] += pb * pp[l];
            s3[l] += w3 * pp[l];
        }
        g[0] += r0 * v0;
        g[1] += r0 * v1;
        g[2] += r0 * v2;
        g[3] += r1 * v0;
        g[4] += r1 * v1;
        g[5] += r1 * v2;
        g[6] -= t * v0;
        g[7] -= t * v1;
        g[8] -= t * v2;
    }
    double sums[6][6];
    for (int l = 0; l < 6; l++) {
        sums[0][l] = sums[1][l] = s0[l];
        sums[2][l] = 0.0;
        sums[3][l] = -s1[l];
        sums[4][l] = -s2[l];
        sums[5][l] = s3[l];
    }
    assemble(a9, sums);
    memcpy(g9, g, sizeof g);
    return cost;
}

/* Normal equations J^T J, J^T r of the transfer or Sampson cost at h, and
 * the cost |r|^2 (infinity when a point maps to infinity). */
double p2__build_h_only(double a9[81], double g9[9], const double h[9],
                           const struct p2__refine_problem *p)
{
    double q[4], r[2], jh[18], cost = 0.0;
    if (p->cost == P2_COST_TRANSFER)
        return build_transfer(a9, g9, h, p);
    memset(a9, 0, 81 * sizeof *a9);
    memset(g9, 0, 9 * sizeof *g9);
    for (size_t i = 0; i < p->n; i++) {
        p2__cond_point(q, p, i);
        if (!sampson_jac(r, jh, h, q[0], q[1], q[2], q[3]))
            return INFINITY;
        accumulate(a9, g9, jh, r);
        cost += r[0] * r[0] + r[1] * r[1];
    }
    p2__mirror_upper(a9, 9);
    return cost;
}

/*
 * The gold standard at point i and (h, xhat_i): the residuals
 * r = (xhat - x, yhat - y, a/c - u, b/c - v), (a, b, c) = H xhat.  The
 * Jacobian of the last two in h has the rows [p, 0, -pa p] and
 * [0, p, -pb p] with p = xhat / c (as for the transfer error), jp is theirs
 * in xhat; the point's block of the damped normal equations is
 * W = V + lambda diag(V), V = I + jp^T jp, and its gradient
 * g_b = r12 + jp^T r34.
 */
struct gold_piece {
    double p[3], pa, pb;
    double r[4], jp[4]; /* jp row-major 2 x 2 */
    double w[3];        /* W^-1: 00, 01, 11 */
    double vd[2];       /* the diagonal of V = I + jp^T jp, undamped */
    double gb[2];
};

static int gold_piece(struct gold_piece *g, const double h[9], const double q[4],
                      const double xh[2], double lambda)
{
    double hx[3];
    p2__map_xy(hx, h, xh[0], xh[1]);
    if (p2__ideal_mapped(hx[2], h + 6, xh[0], xh[1]))
        return 0;
    double ic = 1.0 / hx[2], pa = hx[0] * ic, pb = hx[1] * ic;
    double *jp = g->jp;
    g->pa = pa;
    g->pb = pb;
    g->p[0] = xh[0] * ic;
    g->p[1] = xh[1] * ic;
    g->p[2] = ic;
    g->r[0] = xh[0] - q[0];
    g->r[1] = xh[1] - q[1];
    g->r[2] = pa - q[2];
    g->r[3] = pb - q[3];
    /* d(a/c)/dx = (h11 - (a/c) h31) / c, ... */
    jp[0] = (h[0] - pa * h[6]) * ic;
    jp[1] = (h[1] - pa * h[7]) * ic;
    jp[2] = (h[3] - pb * h[6]) * ic;
    jp[3] = (h[4] - pb * h[7]) * ic;
    /* W = V + lambda diag(V) (Marquardt) */
    g->vd[0] = 1.0 + jp[0] * jp[0] + jp[2] * jp[2];
    g->vd[1] = 1.0 + jp[1] * jp[1] + jp[3] * jp[3];
    double v00 = (1.0 + lambda) * g->vd[0], v11 = (1.0 + lambda) * g->vd[1];
    double v01 = jp[0] * jp[1] + jp[2] * jp[3];
    double det = v00 * v11 - v01 * v01; /* >= 1: W >= I */
    g->w[0] = v11 / det;
    g->w[1] = -v01 / det;
    g->w[2] = v00 / det;
    g->gb[0] = g->r[0] + jp[0] * g->r[2] + jp[2] * g->r[3];
    g->gb[1] = g->r[1] + jp[1] * g->r[2] + jp[3] * g->r[3];
    return 1;
}

/* g += J_h^T (t0, t1) */
static inline void jt_vec(double g[9], const struct gold_piece *gp, double t0, double t1)
{
    double t2 = -(gp->pa * t0 + gp->pb * t1);
    for (int k = 0; k < 3; k++) {
        g[k] += t0 * gp->p[k];
        g[3 + k] += t1 * gp->p[k];
        g[6 + k] += t2 * gp->p[k];
    }
}

/*
 * J_h^T K J_h for a symmetric 2 x 2 K = [k00 k01; k01 k11]: its six 3 x 3
 * blocks are multiples of p p^T, accumulated as six weighted sums
 * (h1h1, h2h2, h1h2, h1h3, h2h3, h3h3) of its 6 distinct entries.
 */
static inline void jtkj(double sums[6][6], const struct gold_piece *gp, double k00, double k01,
                        double k11)
{
    const double *p = gp->p;
    double pa = gp->pa, pb = gp->pb;
    double pp[6] = {p[0] * p[0], p[0] * p[1], p[0] * p[2], p[1] * p[1], p[1] * p[2], p[2] * p[2]};
    double w[6] = {k00, k11, k01, -(k00 * pa + k01 * pb), -(k01 * pa + k11 * pb),
                   k00 * pa * pa + 2.0 * k01 * pa * pb + k11 * pb * pb};
    for (int b = 0; b < 6; b++)
        for (int l = 0; l < 6; l++)
            sums[b][l] += w[b] * pp[l];
}

/*
 * The reduced (Schur complement) normal equations of the gold standard in
 * the 9 entries of H, for damping lambda: with B_i = J_h^T jp,
 *   s9 = sum A_i - B_i W_i^-1 B_i^T = sum J_h^T (I - jp W^-1 jp^T) J_h,
 *   rhs9 = sum -g_a,i + B_i W_i^-1 g_b,i = sum J_h^T (jp W^-1 g_b - r34),
 * g9 = sum g_a,i = sum J_h^T r34, and a9 = sum A_i when asked.
 */
void p2__build_gold(double s9[81], double rhs9[9], double g9[9], double a9[81],
                       const double h[9], const struct p2__refine_problem *p, const double *xhat,
                       double lambda)
{
    struct gold_piece g;
    double q[4], ss[6][6], sa[6][6];
    memset(ss, 0, sizeof ss);
    memset(sa, 0, sizeof sa);
    memset(rhs9, 0, 9 * sizeof *rhs9);
    memset(g9, 0, 9 * sizeof *g9);
    for (size_t i = 0; i < p->n; i++) {
        p2__cond_point(q, p, i);
        if (!gold_piece(&g, h, q, xhat + 2 * i, lambda))
            continue; /* never: h has a finite cost */
        const double *jp = g.jp, *w = g.w;
        /* jw = jp W^-1 (2 x 2), m = jw jp^T */
        double jw00 = jp[0] * w[0] + jp[1] * w[1], jw01 = jp[0] * w[1] + jp[1] * w[2];
        double jw10 = jp[2] * w[0] + jp[3] * w[1], jw11 = jp[2] * w[1] + jp[3] * w[2];
        double m00 = jw00 * jp[0] + jw01 * jp[1], m01 = jw00 * jp[2] + jw01 * jp[3];
        double m11 = jw10 * jp[2] + jw11 * jp[3];
        jtkj(ss, &g, 1.0 - m00, -m01, 1.0 - m11);
        if (a9)
            jtkj(sa, &g, 1.0, 0.0, 1.0);
        jt_vec(rhs9, &g, jw00 * g.gb[0] + jw01 * g.gb[1] - g.r[2],
               jw10 * g.gb[0] + jw11 * g.gb[1] - g.r[3]);
        jt_vec(g9, &g, g.r[2], g.r[3]);
    }
    assemble(s9, ss);
    if (a9)
        assemble(a9, sa);
}

/*
 * The back-substitution of the gold standard: delta_b,i = -W_i^-1 (g_b,i +
 * B_i^T dh) with B_i^T dh = jp^T (J_h dh), the trial points xhat + delta_b
 * into trial, and the parts of |delta|^2, delta^T diag(V) delta and
 * delta^T g of the points.
 */
void p2__gold_points_step(double *trial, double *step2, double *wstep2, double *dot_g,
                          const double h[9], const double dh[9], const struct p2__refine_problem *p,
                          const double *xhat, double lambda)
{
    struct gold_piece g;
    double q[4];
    *step2 = 0.0;
    *wstep2 = 0.0;
    *dot_g = 0.0;
    for (size_t i = 0; i < p->n; i++) {
        p2__cond_point(q, p, i);
        double d0 = 0.0, d1 = 0.0;
        if (gold_piece(&g, h, q, xhat + 2 * i, lambda)) {
            const double *pv = g.p, *jp = g.jp;
            double p3 = pv[0] * dh[6] + pv[1] * dh[7] + pv[2] * dh[8];
            double u0 = pv[0] * dh[0] + pv[1] * dh[1] + pv[2] * dh[2] - g.pa * p3;
            double u1 = pv[0] * dh[3] + pv[1] * dh[4] + pv[2] * dh[5] - g.pb * p3;
            double t0 = g.gb[0] + jp[0] * u0 + jp[2] * u1;
            double t1 = g.gb[1] + jp[1] * u0 + jp[3] * u1;
            d0 = -(g.w[0] * t0 + g.w[1] * t1);
            d1 = -(g.w[1] * t0 + g.w[2] * t1);
            *dot_g += d0 * g.gb[0] + d1 * g.gb[1];
            *wstep2 += g.vd[0] * d0 * d0 + g.vd[1] * d1 * d1;
        }
        trial[2 * i] = xhat[2 * i] + d0;
        trial[2 * i + 1] = xhat[2 * i + 1] + d1;
        *step2 += d0 * d0 + d1 * d1;
    }
}

