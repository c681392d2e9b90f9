/*
 * refine.c — maximum-likelihood refinement of a homography by
 * Levenberg-Marquardt, written here: the problems are small and
 * structured (8 parameters for H, plus 2 per point for the gold standard,
 * whose normal equations are block-arrow and reduced per point by the
 * Schur complement), so a general least-squares library would only add
 * O(n^2) storage or a dependency.
 *
 * H is kept at |H|_F = 1 in conditioned coordinates and moved in the
 * tangent space of that sphere (8 parameters), so no entry is fixed and
 * h33 = 0 stays reachable.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "refine_cost.h"
#include "refine_lm.h"

#define DEFAULT_MAX_ITER 100
#define DEFAULT_FTOL 1e-10
#define DEFAULT_XTOL 1e-12
#define LAMBDA_TAU 1e-3   /* first damping, relative to the largest curvature */
#define LAMBDA_MAX 1e16   /* damping beyond which no step can decrease the cost */

/* size of version 1.0 of the structs */
#define OPTIONS_SIZE_1_0 (offsetof(p2_refine_options, xtol) + sizeof(double))
#define INFO_SIZE_1_0 (offsetof(p2_refine_info, final_rms) + sizeof(double))

struct problem {
    size_t n;
    const double *src, *dst;
    struct p2__frame f;
    int cost;
};

/* the conditioned correspondence i: (x, y, u, v) */
static inline void cond_point(double q[4], const struct problem *p, size_t i)
{
    q[0] = p->f.s1 * (p->src[2 * i] - p->f.c1[0]);
    q[1] = p->f.s1 * (p->src[2 * i + 1] - p->f.c1[1]);
    q[2] = p->f.s2 * (p->dst[2 * i] - p->f.c2[0]);
    q[3] = p->f.s2 * (p->dst[2 * i + 1] - p->f.c2[1]);
}

/* centroid and mean distance to it; 0 when the points coincide to rounding */
static double spread(double c[2], size_t n, const double *xy)
{
    double cx = 0, cy = 0, d = 0, big = 0;
    for (size_t i = 0; i < n; i++) {
        cx += xy[2 * i];
        cy += xy[2 * i + 1];
    }
    cx /= (double)n;
    cy /= (double)n;
    for (size_t i = 0; i < n; i++) {
        double dx = xy[2 * i] - cx, dy = xy[2 * i + 1] - cy;
        d += sqrt(dx * dx + dy * dy);
        big = fmax(big, fmax(fabs(xy[2 * i]), fabs(xy[2 * i + 1])));
    }
    d /= (double)n;
    c[0] = cx;
    c[1] = cy;
    return d > 4.0 * DBL_EPSILON * big ? d : 0.0;
}

static int make_frame(struct p2__frame *f, size_t n, const double *src, const double *dst,
                      int common)
{
    double d1 = spread(f->c1, n, src), d2 = spread(f->c2, n, dst);
    if (d1 == 0.0 || d2 == 0.0)
        return P2_EDEGENERATE;
    f->s1 = sqrt(2.0) / d1;
    f->s2 = sqrt(2.0) / d2;
    if (common)
        f->s1 = f->s2 = 2.0 * sqrt(2.0) / (d1 + d2);
    if (!isfinite(f->s1) || !isfinite(f->s2))
        return P2_EDEGENERATE;
    f->cost_scale = f->s2;
    return P2_OK;
}

static int unit(double h[9])
{
    double norm = p2__norm(h, 9);
    if (!(norm > 0.0) || !isfinite(norm))
        return 0;
    for (int k = 0; k < 9; k++)
        h[k] /= norm;
    return 1;
}

/* The first-order (Sampson) correction of (x, y) towards the variety of H. */
static void sampson_correct(double out[2], const double h[9], const double q[4])
{
    double e[2], m[3];
    p2__algebraic(e, m, h, q[0], q[1], q[2], q[3]);
    double det = m[0] * m[2] - m[1] * m[1];
    out[0] = q[0];
    out[1] = q[1];
    if (!(det > 0.0))
        return;
    double w0 = (m[2] * e[0] - m[1] * e[1]) / det, w1 = (m[0] * e[1] - m[1] * e[0]) / det;
    double j11 = q[3] * h[6] - h[3], j12 = q[3] * h[7] - h[4];
    double j21 = h[0] - q[2] * h[6], j22 = h[1] - q[2] * h[7];
    /* delta = -J^T (J J^T)^-1 e, its (x, y) part */
    out[0] -= j11 * w0 + j21 * w1;
    out[1] -= j12 * w0 + j22 * w1;
}

static double sq(double a) { return a * a; }

/* The cost: the sum of squared residuals in conditioned coordinates, or
 * infinity when a point it needs maps to infinity. */
static double eval_cost(const double h[9], const struct problem *p, const double *xhat)
{
    double sum = 0.0, q[4], hx[3];
    for (size_t i = 0; i < p->n; i++) {
        cond_point(q, p, i);
        if (p->cost == P2_COST_GOLD) {
            double xh = xhat[2 * i], yh = xhat[2 * i + 1];
            p2__map_xy(hx, h, xh, yh);
            if (p2__is_ideal(hx[2], h + 6, xh, yh))
                return INFINITY;
            sum += sq(xh - q[0]) + sq(yh - q[1]) + sq(hx[0] / hx[2] - q[2])
                 + sq(hx[1] / hx[2] - q[3]);
        } else {
            p2__map_xy(hx, h, q[0], q[1]);
            if (p2__is_ideal(hx[2], h + 6, q[0], q[1]))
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

static void symmetrize(double a[81])
{
    for (int k = 0; k < 9; k++)
        for (int l = 0; l < k; l++)
            a[9 * k + l] = a[9 * l + k];
}

/*
 * Normal equations of the transfer cost, by blocks: with p = (x, y, 1) / c,
 * the rows of J are [p, 0, -(a/c) p] and [0, p, -(b/c) p], so J^T J is made
 * of four weighted sums of p p^T (a quarter of the work of the 9 x 9 sum).
 */
static double build_transfer(double a9[81], double g9[9], const double h[9],
                             const struct problem *p)
{
    /* the sums in named scalars, so that they live in registers */
    double s0[6] = {0}, s1[6] = {0}, s2[6] = {0}, s3[6] = {0}, g[9] = {0}, cost = 0.0;
    const double c1x = p->f.c1[0], c1y = p->f.c1[1], c2x = p->f.c2[0], c2y = p->f.c2[1];
    const double k1 = p->f.s1, k2 = p->f.s2;
    for (size_t i = 0; i < p->n; i++) {
        double x = k1 * (p->src[2 * i] - c1x), y = k1 * (p->src[2 * i + 1] - c1y);
        double u = k2 * (p->dst[2 * i] - c2x), v = k2 * (p->dst[2 * i + 1] - c2y);
        double c = h[6] * x + h[7] * y + h[8];
        if (!(fabs(c) > 8.0 * DBL_EPSILON * (fabs(h[6] * x) + fabs(h[7] * y) + fabs(h[8]))))
            return INFINITY; /* p2__is_ideal */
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
    const double *s[4] = {s0, s1, s2, s3};
    static const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
    memset(a9, 0, 81 * sizeof *a9);
    for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++) {
            double p0 = s[0][idx[k][l]];
            a9[9 * k + l] = p0;                          /* (h1, h1) */
            a9[9 * (3 + k) + 3 + l] = p0;                /* (h2, h2) */
            a9[9 * k + 6 + l] = -s[1][idx[k][l]];        /* (h1, h3) */
            a9[9 * (6 + l) + k] = -s[1][idx[k][l]];
            a9[9 * (3 + k) + 6 + l] = -s[2][idx[k][l]];  /* (h2, h3) */
            a9[9 * (6 + l) + 3 + k] = -s[2][idx[k][l]];
            a9[9 * (6 + k) + 6 + l] = s[3][idx[k][l]];   /* (h3, h3) */
        }
    memcpy(g9, g, sizeof g);
    return cost;
}

/* Normal equations J^T J, J^T r of the transfer or Sampson cost at h, and
 * the cost |r|^2 (infinity when a point maps to infinity). */
static double build_h_only(double a9[81], double g9[9], const double h[9],
                           const struct problem *p)
{
    double q[4], r[2], jh[18], cost = 0.0;
    if (p->cost == P2_COST_TRANSFER)
        return build_transfer(a9, g9, h, p);
    memset(a9, 0, 81 * sizeof *a9);
    memset(g9, 0, 9 * sizeof *g9);
    for (size_t i = 0; i < p->n; i++) {
        cond_point(q, p, i);
        if (!p2__sampson_jac(r, jh, h, q[0], q[1], q[2], q[3]))
            return INFINITY;
        accumulate(a9, g9, jh, r);
        cost += r[0] * r[0] + r[1] * r[1];
    }
    symmetrize(a9);
    return cost;
}

/*
 * The gold standard's pieces for point i at (h, xhat_i): residuals
 * r = (xhat - x, yhat - y, transfer of xhat), the Jacobian jh of the last
 * two in h, and jp in the corrected point.  Then
 *   B = jh^T jp (9 x 2),  V = I + jp^T jp,  g_b = r12 + jp^T r34.
 */
struct gold_piece {
    double r[4], jh[18], jp[4];
    double b[18];   /* B, 9 x 2 row-major */
    double w[3];    /* (V + lambda I)^-1, symmetric (00, 01, 11) */
    double gb[2];
};

static int gold_piece(struct gold_piece *g, const double h[9], const double q[4],
                      const double xh[2], double lambda)
{
    g->r[0] = xh[0] - q[0];
    g->r[1] = xh[1] - q[1];
    if (!p2__transfer_jac(g->r + 2, g->jh, g->jp, h, xh[0], xh[1], q[2], q[3]))
        return 0;
    const double *jp = g->jp;
    for (int k = 0; k < 9; k++) {
        g->b[2 * k] = g->jh[k] * jp[0] + g->jh[9 + k] * jp[2];
        g->b[2 * k + 1] = g->jh[k] * jp[1] + g->jh[9 + k] * jp[3];
    }
    double v00 = 1.0 + lambda + jp[0] * jp[0] + jp[2] * jp[2];
    double v01 = jp[0] * jp[1] + jp[2] * jp[3];
    double v11 = 1.0 + lambda + jp[1] * jp[1] + jp[3] * jp[3];
    double det = v00 * v11 - v01 * v01; /* >= 1: V >= I */
    g->w[0] = v11 / det;
    g->w[1] = -v01 / det;
    g->w[2] = v00 / det;
    g->gb[0] = g->r[0] + jp[0] * g->r[2] + jp[2] * g->r[3];
    g->gb[1] = g->r[1] + jp[1] * g->r[2] + jp[3] * g->r[3];
    return 1;
}

/*
 * The reduced (Schur complement) normal equations of the gold standard in
 * the 9 entries of H, for damping lambda:
 *   s9 = sum A_i - B_i W_i^-1 B_i^T,  rhs9 = sum -g_a,i + B_i W_i^-1 g_b,i,
 * with A_i = jh^T jh, W_i = V_i + lambda I; g9 = sum g_a,i; a9 = sum A_i.
 */
static void build_gold(double s9[81], double rhs9[9], double g9[9], double a9[81],
                       const double h[9], const struct problem *p, const double *xhat,
                       double lambda)
{
    struct gold_piece g;
    double q[4];
    memset(s9, 0, 81 * sizeof *s9);
    memset(rhs9, 0, 9 * sizeof *rhs9);
    memset(g9, 0, 9 * sizeof *g9);
    if (a9)
        memset(a9, 0, 81 * sizeof *a9);
    for (size_t i = 0; i < p->n; i++) {
        cond_point(q, p, i);
        if (!gold_piece(&g, h, q, xhat + 2 * i, lambda))
            continue;
        double c[18]; /* C = B W^-1 */
        for (int k = 0; k < 9; k++) {
            c[2 * k] = g.b[2 * k] * g.w[0] + g.b[2 * k + 1] * g.w[1];
            c[2 * k + 1] = g.b[2 * k] * g.w[1] + g.b[2 * k + 1] * g.w[2];
        }
        double gah[9];
        for (int k = 0; k < 9; k++)
            gah[k] = 0;
        if (a9) {
            double unused[9] = {0};
            accumulate(a9, unused, g.jh, g.r + 2);
        }
        accumulate(s9, gah, g.jh, g.r + 2);
        for (int k = 0; k < 9; k++) {
            for (int l = k; l < 9; l++)
                s9[9 * k + l] -= c[2 * k] * g.b[2 * l] + c[2 * k + 1] * g.b[2 * l + 1];
            rhs9[k] += -gah[k] + c[2 * k] * g.gb[0] + c[2 * k + 1] * g.gb[1];
            g9[k] += gah[k];
        }
    }
    symmetrize(s9);
    if (a9)
        symmetrize(a9);
}

/*
 * The back-substitution of the gold standard: delta_b,i = -W_i^-1 (g_b,i +
 * B_i^T dh), the trial points xhat + delta_b into trial, and the parts of
 * |delta|^2 and delta^T g that belong to the points.
 */
static void gold_points_step(double *trial, double *step2, double *dot_g, const double h[9],
                             const double dh[9], const struct problem *p, const double *xhat,
                             double lambda)
{
    struct gold_piece g;
    double q[4];
    *step2 = 0.0;
    *dot_g = 0.0;
    for (size_t i = 0; i < p->n; i++) {
        cond_point(q, p, i);
        double d0 = 0.0, d1 = 0.0;
        if (gold_piece(&g, h, q, xhat + 2 * i, lambda)) {
            double t0 = g.gb[0], t1 = g.gb[1];
            for (int k = 0; k < 9; k++) {
                t0 += g.b[2 * k] * dh[k];
                t1 += g.b[2 * k + 1] * dh[k];
            }
            d0 = -(g.w[0] * t0 + g.w[1] * t1);
            d1 = -(g.w[1] * t0 + g.w[2] * t1);
            *dot_g += d0 * g.gb[0] + d1 * g.gb[1];
        }
        trial[2 * i] = xhat[2 * i] + d0;
        trial[2 * i + 1] = xhat[2 * i + 1] + d1;
        *step2 += d0 * d0 + d1 * d1;
    }
}

static double largest_diag(const double *a, int m)
{
    double big = 0.0;
    for (int i = 0; i < m; i++)
        big = fmax(big, a[m * i + i]);
    return big;
}

struct lm_result {
    int iterations, stop;
    double cost0, cost;
};

/* Levenberg-Marquardt with Nielsen's damping update, from h (unit) and,
 * for the gold standard, xhat (the n corrected points; trial: n more). */
static void levenberg_marquardt(struct lm_result *res, double h[9], double **xhat_p,
                                double **trial_p, const struct problem *p,
                                int max_iter, double ftol, double xtol)
{
    const int gold = p->cost == P2_COST_GOLD;
    double a9[81], g9[9], s9[81], rhs9[9], a8[64], g8[8], d8[8], dh[9], ht[9];
    double a9t[81], g9t[9];
    double *xhat = gold ? *xhat_p : NULL, *trial = gold ? *trial_p : NULL;
    /* without the gold standard's points, one pass gives the cost and the
     * normal equations together, at the start and at every trial */
    double cost = gold ? eval_cost(h, p, xhat) : build_h_only(a9, g9, h, p);
    double lambda = -1.0, nu = 2.0;
    int built = 0, it = 0, stop = P2_STOP_MAXITER;
    struct p2__tangent t;
    res->cost0 = cost;
    while (isfinite(cost)) {
        if (cost == 0.0) {
            stop = P2_STOP_ZERO;
            break;
        }
        if (it >= max_iter)
            break;
        if (!built) {
            p2__tangent_at(&t, h);
            built = 1;
        }
        if (lambda < 0.0) {
            if (gold)
                build_gold(s9, rhs9, g9, a9, h, p, xhat, 0.0);
            p2__tangent_project(a8, g8, &t, a9, g9);
            lambda = LAMBDA_TAU * fmax(largest_diag(a8, 8), gold ? 1.0 : 0.0);
            if (!(lambda > 0.0))
                lambda = LAMBDA_TAU;
        }
        it++;
        if (gold) {
            double rhs[8];
            build_gold(s9, rhs9, g9, NULL, h, p, xhat, lambda);
            p2__tangent_project(a8, rhs, &t, s9, rhs9);
            p2__tangent_vec(g8, &t, g9);
            for (int i = 0; i < 8; i++)
                a8[9 * i] += lambda;
            if (!p2__spd_solve(d8, a8, rhs, 8))
                goto reject;
        } else {
            p2__tangent_project(a8, g8, &t, a9, g9);
            double rhs[8];
            for (int i = 0; i < 8; i++) {
                a8[9 * i] += lambda;
                rhs[i] = -g8[i];
            }
            if (!p2__spd_solve(d8, a8, rhs, 8))
                goto reject;
        }
        p2__tangent_lift(dh, &t, d8);
        double step2 = 0.0, dot_g = 0.0, size2 = 1.0;
        for (int i = 0; i < 8; i++) {
            step2 += d8[i] * d8[i];
            dot_g += d8[i] * g8[i];
        }
        if (gold) {
            double s2b, dgb;
            gold_points_step(trial, &s2b, &dgb, h, dh, p, xhat, lambda);
            step2 += s2b;
            dot_g += dgb;
            for (size_t i = 0; i < 2 * p->n; i++)
                size2 += xhat[i] * xhat[i];
        }
        if (step2 <= xtol * xtol * size2) {
            stop = P2_STOP_XTOL;
            break;
        }
        for (int k = 0; k < 9; k++)
            ht[k] = h[k] + dh[k];
        if (!unit(ht))
            goto reject;
        {
            double pred = lambda * step2 - dot_g; /* L(0) - L(delta) */
            /* at the minimum to ftol by the linear model, right after a
             * successful step (so that heavy damping cannot fake it): the
             * trial would cost a pass over the points for nothing */
            if (nu == 2.0 && pred >= 0.0 && pred <= ftol * cost) {
                stop = P2_STOP_FTOL;
                break;
            }
            double cost_t = gold ? eval_cost(ht, p, trial) : build_h_only(a9t, g9t, ht, p);
            if (cost_t < cost && pred > 0.0) {
                double rho = (cost - cost_t) / pred, rel = (cost - cost_t) / cost;
                memcpy(h, ht, sizeof ht);
                cost = cost_t;
                if (gold) {
                    double *tmp = xhat;
                    xhat = trial;
                    trial = tmp;
                } else {
                    memcpy(a9, a9t, sizeof a9);
                    memcpy(g9, g9t, sizeof g9);
                }
                built = 0;
                lambda *= fmax(1.0 / 3.0, 1.0 - pow(2.0 * rho - 1.0, 3));
                nu = 2.0;
                if (rel <= ftol) {
                    stop = P2_STOP_FTOL;
                    break;
                }
                continue;
            }
        }
reject:
        lambda *= nu;
        nu *= 2.0;
        if (lambda > LAMBDA_MAX) {
            stop = P2_STOP_STALLED;
            break;
        }
    }
    if (gold) {
        *xhat_p = xhat;
        *trial_p = trial;
    }
    res->iterations = it;
    res->stop = stop;
    res->cost = cost;
}

P2_API int p2_homography_refine_work_size(size_t *bytes, size_t n, int cost)
{
    P2_REQUIRE(bytes && n >= 4);
    P2_REQUIRE(cost >= P2_COST_NONE && cost <= P2_COST_GOLD);
    P2_REQUIRE(n <= SIZE_MAX / (4 * sizeof(double)));
    *bytes = cost == P2_COST_GOLD ? 4 * n * sizeof(double) : 0;
    return P2_OK;
}

/* The refinement proper, once the arguments are checked and the
 * workspace (4 n doubles for the gold standard, else none) is in buf. */
static int refine(p2_mat3 *h, double *src_hat, p2_refine_info *info, const p2_mat3 *h0,
                  size_t n, const double *src, const double *dst, int cost, int max_iter,
                  double ftol, double xtol, double *buf)
{
    P2_REQUIRE_FINITE(h0->m, 9);
    P2_REQUIRE_FINITE(src, 2 * n);
    P2_REQUIRE_FINITE(dst, 2 * n);

    struct problem p = {n, src, dst, {{0, 0}, {0, 0}, 0, 0, 0}, cost};
    int rc = make_frame(&p.f, n, src, dst, cost != P2_COST_TRANSFER);
    if (rc != P2_OK)
        return rc;
    double hn[9], q[4];
    memcpy(hn, h0->m, sizeof hn);
    p2__frame_apply(hn, hn, &p.f, 0);
    if (!unit(hn))
        return P2_EDEGENERATE;

    /* the gold standard starts from the first-order corrected points */
    double *xhat = buf, *trial = buf ? buf + 2 * n : NULL;
    if (buf)
        for (size_t i = 0; i < n; i++) {
            cond_point(q, &p, i);
            sampson_correct(xhat + 2 * i, hn, q);
        }
    struct lm_result res;
    levenberg_marquardt(&res, hn, &xhat, &trial, &p, max_iter, ftol, xtol);
    if (!isfinite(res.cost0))
        return P2_EIDEAL;

    double hb[9];
    p2_mat3 out;
    p2__frame_apply(hb, hn, &p.f, 1);
    memcpy(out.m, hb, sizeof hb);
    rc = p2_mat3_normalize(&out, &out);
    if (rc != P2_OK)
        return rc;
    if (src_hat)
        for (size_t i = 0; i < n; i++) {
            double c[2];
            if (cost == P2_COST_GOLD) {
                c[0] = xhat[2 * i];
                c[1] = xhat[2 * i + 1];
            } else if (cost == P2_COST_SAMPSON) {
                cond_point(q, &p, i);
                sampson_correct(c, hn, q);
            } else {
                src_hat[2 * i] = src[2 * i];
                src_hat[2 * i + 1] = src[2 * i + 1];
                continue;
            }
            src_hat[2 * i] = p.f.c1[0] + c[0] / p.f.s1;
            src_hat[2 * i + 1] = p.f.c1[1] + c[1] / p.f.s1;
        }
    *h = out;
    if (info) {
        double k = 1.0 / (p.f.cost_scale * sqrt((double)n));
        info->iterations = res.iterations;
        info->stop = res.stop;
        info->converged = res.stop != P2_STOP_MAXITER;
        info->initial_rms = sqrt(res.cost0) * k;
        info->final_rms = sqrt(res.cost) * k;
    }
    return P2_OK;
}

P2_API int p2_homography_refine(p2_mat3 *h, double *src_hat, p2_refine_info *info,
                                const p2_mat3 *h0, size_t n, const double *src,
                                const double *dst, int cost, const p2_refine_options *opt,
                                void *work, size_t work_size)
{
    size_t need;
    P2_REQUIRE(h && h0 && src && dst && cost != P2_COST_NONE);
    int rc = p2_homography_refine_work_size(&need, n, cost);
    if (rc != P2_OK)
        return rc;
    P2_REQUIRE(!info || info->size >= INFO_SIZE_1_0);
    int max_iter = DEFAULT_MAX_ITER;
    double ftol = DEFAULT_FTOL, xtol = DEFAULT_XTOL;
    if (opt) {
        P2_REQUIRE(opt->size >= OPTIONS_SIZE_1_0 && opt->max_iter >= 0);
        P2_REQUIRE_TOL(opt->ftol);
        P2_REQUIRE_TOL(opt->xtol);
        if (opt->max_iter > 0)
            max_iter = opt->max_iter;
        if (opt->ftol > 0)
            ftol = opt->ftol;
        if (opt->xtol > 0)
            xtol = opt->xtol;
    }
    P2_REQUIRE(!work || work_size >= need);
    double *buf = NULL;
    if (need > 0) {
        buf = work ? (double *)work : malloc(need);
        if (!buf)
            return P2_ENOMEM;
    }
    rc = refine(h, src_hat, info, h0, n, src, dst, cost, max_iter, ftol, xtol, buf);
    if (!work)
        free(buf);
    return rc;
}
