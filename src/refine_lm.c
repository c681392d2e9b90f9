/*
 * refine_lm.c — the refinement as a model of the one Levenberg-Marquardt
 * iteration (lm.h): the tangent space of |H|_F = 1, its damped system and
 * its trial steps.
 */
#include <string.h>

#include "refine_lm.h"

/* Householder reflection Q = I - 2 w w^T / |w|^2 with Q h = -+e_k, h unit:
 * the columns j != k of Q are an orthonormal basis of the tangent space
 * h^T dh = 0 of the unit sphere |h| = 1 at h. */
struct tangent {
    double w[9];
    double beta; /* 2 / |w|^2 */
    int k;
};

static void tangent_at(struct tangent *t, const double h[9])
{
    int k = p2__argmax_abs(h, 9);
    /* w = h + sign(h_k) e_k avoids cancellation; |w|^2 = 2 (1 + |h_k|) */
    memcpy(t->w, h, sizeof t->w);
    t->w[k] += h[k] < 0 ? -1.0 : 1.0;
    double w2 = 0;
    for (int i = 0; i < 9; i++)
        w2 += t->w[i] * t->w[i];
    t->beta = 2.0 / w2;
    t->k = k;
}

/* y = Q x */
static void reflect(double y[9], const struct tangent *t, const double x[9])
{
    double d = 0;
    for (int i = 0; i < 9; i++)
        d += t->w[i] * x[i];
    d *= t->beta;
    for (int i = 0; i < 9; i++)
        y[i] = x[i] - d * t->w[i];
}

/* a8 = U^T a9 U and g8 = U^T g9 (U: the columns j != k of Q) */
static void tangent_project(double a8[64], double g8[8], const struct tangent *t,
                            const double a9[81], const double g9[9])
{
    double qa[81], qaq[81], col[9], out[9];
    /* Q a (columns), then (Q a) Q = (Q (Q a)^T)^T, a symmetric */
    for (int j = 0; j < 9; j++) {
        for (int i = 0; i < 9; i++)
            col[i] = a9[9 * i + j];
        reflect(out, t, col);
        for (int i = 0; i < 9; i++)
            qa[9 * i + j] = out[i];
    }
    for (int i = 0; i < 9; i++) {
        reflect(out, t, qa + 9 * i); /* row i of Q a, reflected = row i of Q a Q */
        memcpy(qaq + 9 * i, out, sizeof out);
    }
    int k = t->k;
    for (int i = 0, p = 0; i < 9; i++) {
        if (i == k)
            continue;
        for (int j = 0, q = 0; j < 9; j++) {
            if (j == k)
                continue;
            a8[8 * p + q] = qaq[9 * i + j];
            q++;
        }
        p++;
    }
    /* g8 = U^T g9 */
    reflect(out, t, g9);
    for (int i = 0, p = 0; i < 9; i++)
        if (i != t->k)
            g8[p++] = out[i];
}

/* dh = U d8 */
static void tangent_lift(double dh[9], const struct tangent *t, const double d8[8])
{
    double z[9];
    for (int i = 0, p = 0; i < 9; i++)
        z[i] = i == t->k ? 0.0 : d8[p++];
    reflect(dh, t, z);
}

/* The refinement as a model of the iteration (lm.h): h and ht = h + dh;
 * the gold standard's corrected points, x[k] at h and x[!k] at ht; for the
 * transfer and Sampson costs the normal equations a9, g9, [k] at h and [!k]
 * at ht (from the pass that gives its cost).  The damped system is in the
 * tangent space t at h. */
struct model {
    const struct p2__refine_problem *p;
    int gold, k;
    double *h, *x[2], ht[9], a9[2][81], g9[2][9];
    struct tangent t;
};

/*
 * The system in the tangent space at h, with Marquardt's D = diag(A) there
 * (so that H, curvature ~ n, and each corrected point, ~ 1, are damped
 * alike); the reduced system of the gold standard has the points' damping
 * folded in by p2__build_gold.
 */
static int system_at(void *ctx, double lambda, double *a8, double *g8, double *a8u, double *rhs)
{
    struct model *s = ctx;
    double *a9 = s->a9[s->k], *g9 = s->g9[s->k], s9[81], rhs9[9];
    tangent_at(&s->t, s->h);
    if (s->gold) {
        p2__build_gold(s9, rhs9, g9, a9, s->h, s->p, s->x[s->k], lambda);
        tangent_project(a8, rhs, &s->t, s9, rhs9);
    }
    tangent_project(s->gold ? a8u : a8, g8, &s->t, a9, g9);
    return s->gold;
}

/* ht = h + U d8 and, for the gold standard, the points' step with its sums */
static void lift(void *ctx, p2__lm_step *st, const double *d8, double lambda)
{
    struct model *s = ctx;
    double dh[9], s2b, ws2b, dgb;
    tangent_lift(dh, &s->t, d8);
    for (int k = 0; k < 9; k++)
        s->ht[k] = s->h[k] + dh[k];
    st->size2 = 1.0;
    if (s->gold) {
        const double *x = s->x[s->k];
        p2__gold_points_step(s->x[!s->k], &s2b, &ws2b, &dgb, s->h, dh, s->p, x, lambda);
        st->step2 += s2b;
        st->wstep2 += ws2b;
        st->dot_g += dgb;
        for (size_t i = 0; i < 2 * s->p->n; i++)
            st->size2 += x[i] * x[i];
    }
}

static int trial(void *ctx, double *cost)
{
    struct model *s = ctx;
    const int t = !s->k;
    if (!p2__unit(s->ht))
        return 0;
    *cost = s->gold ? p2__eval_cost(s->ht, s->p, s->x[t])
                    : p2__build_h_only(s->a9[t], s->g9[t], s->ht, s->p);
    return 1;
}

static void accept(void *ctx)
{
    struct model *s = ctx;
    memcpy(s->h, s->ht, sizeof s->ht);
    s->k = !s->k;
}

void p2__levenberg_marquardt(struct p2__lm_result *res, double h[9], double **xhat_p,
                             double **trial_p, const struct p2__refine_problem *p,
                             int max_iter, double ftol, double xtol)
{
    struct model s;
    s.p = p;
    s.gold = p->cost == P2_COST_GOLD;
    s.k = 0;
    s.h = h;
    s.x[0] = *xhat_p;
    s.x[1] = *trial_p;
    /* without the gold standard's points, one pass gives the cost and the
     * normal equations together, at the start and at every trial */
    double cost0 = s.gold ? p2__eval_cost(h, p, s.x[0]) : p2__build_h_only(s.a9[0], s.g9[0], h, p);
    /* lambda0 relative to the curvatures; D floored at 1e-9 of the largest */
    const p2__lm_model model = {8, system_at, lift, trial, accept, &s};
    const p2__lm_control ctl = {max_iter, ftol, xtol, 1e-3, 1e-9};
    p2__lm_run(res, &model, &ctl, cost0);
    *xhat_p = s.x[s.k];
    *trial_p = s.x[!s.k];
}
