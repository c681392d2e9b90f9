/*
 * lm.c — the Levenberg-Marquardt iteration (lm.h): one damped solve and
 * one trial a step, and its client for streamed least squares.
 */
#include <string.h>

#include "internal.h"
#include "dense.h"
#include "lm.h"

#define LAMBDA_STALL 1e19 /* lambda / lambda0 beyond which no step can help */

enum { LM_CONTINUE = -1 };

struct lm {
    const p2__lm_model *f;
    const p2__lm_control *c;
    double cost, lambda, nu;
};

/* (A + lambda D) d = r at the current point, and the step's sums; 0 when
 * the damped system is not positive definite */
static int solve_damped(p2__lm_step *st, const struct lm *s)
{
    const int m = s->f->m;
    double a[81], au[81], r[9], g[9], dsc[9], d[9];
    if (!s->f->system(s->f->ctx, s->lambda, a, g, au, r)) {
        memcpy(au, a, sizeof(double) * (size_t)(m * m));
        for (int i = 0; i < m; i++)
            r[i] = -g[i];
    }
    double big = p2__max_diag(au, m);
    for (int i = 0; i < m; i++) {
        dsc[i] = fmax(au[(m + 1) * i], s->c->dfloor * big);
        a[(m + 1) * i] += s->lambda * dsc[i];
    }
    if (!p2__spd_solve(d, a, r, m))
        return 0;
    st->step2 = st->wstep2 = st->dot_g = 0.0;
    for (int i = 0; i < m; i++) {
        st->step2 += d[i] * d[i];
        st->wstep2 += dsc[i] * d[i] * d[i];
        st->dot_g += d[i] * g[i];
    }
    s->f->lift(s->f->ctx, st, d, s->lambda);
    return 1;
}

/* Try the step (none when st is NULL: the damped system was singular) and
 * update lambda: a stop code, or LM_CONTINUE (after moving if accepted). */
static int try_step(struct lm *s, const p2__lm_step *st)
{
    const double ftol = s->c->ftol, xtol = s->c->xtol;
    double cost_t;
    if (st) {
        if (st->step2 <= xtol * xtol * st->size2)
            return P2_STOP_XTOL;
        double pred = s->lambda * st->wstep2 - st->dot_g; /* L(0) - L(d) */
        /* at the minimum to ftol by the linear model, right after a
         * successful step (so that heavy damping cannot fake it): the trial
         * would cost a pass over the data for nothing */
        if (s->nu == 2.0 && pred >= 0.0 && pred <= ftol * s->cost)
            return P2_STOP_FTOL;
        if (s->f->trial(s->f->ctx, &cost_t) && cost_t < s->cost && pred > 0.0) {
            double rho = (s->cost - cost_t) / pred, rel = (s->cost - cost_t) / s->cost;
            s->f->accept(s->f->ctx);
            s->cost = cost_t;
            s->lambda *= fmax(1.0 / 3.0, 1.0 - pow(2.0 * rho - 1.0, 3));
            s->nu = 2.0;
            return rel <= ftol ? P2_STOP_FTOL : LM_CONTINUE;
        }
    }
    s->lambda *= s->nu; /* refused */
    s->nu *= 2.0;
    return s->lambda > LAMBDA_STALL * s->c->lambda0 ? P2_STOP_STALLED : LM_CONTINUE;
}

void p2__lm_run(struct p2__lm_result *res, const p2__lm_model *f, const p2__lm_control *c,
                double cost0)
{
    struct lm s = {f, c, cost0, c->lambda0, 2.0};
    int it = 0, stop = LM_CONTINUE;
    while (stop == LM_CONTINUE) {
        p2__lm_step st;
        if (s.cost == 0.0)
            stop = P2_STOP_ZERO;
        else if (!isfinite(s.cost) || it >= c->max_iter)
            stop = P2_STOP_MAXITER;
        else {
            it++;
            stop = try_step(&s, solve_damped(&st, &s) ? &st : NULL);
        }
    }
    res->iterations = it;
    res->stop = stop;
    res->cost0 = cost0;
    res->cost = s.cost;
}

/* p2__lsq_lm's model: p and the trial point, the normal equations at
 * each (k: those of p) */
struct lsq {
    const p2__lsq *f;
    double *p, trial[9], jtj[2][81], jtr[2][9];
    int k;
};

static int lsq_system(void *ctx, double lambda, double *a, double *g, double *au, double *r)
{
    const struct lsq *q = ctx;
    (void)lambda, (void)au, (void)r;
    memcpy(a, q->jtj[q->k], sizeof q->jtj[0]);
    memcpy(g, q->jtr[q->k], sizeof q->jtr[0]);
    return 0;
}

static void lsq_lift(void *ctx, p2__lm_step *st, const double *d, double lambda)
{
    struct lsq *q = ctx;
    (void)lambda;
    st->size2 = 0.0;
    for (int i = 0; i < q->f->m; i++) {
        q->trial[i] = q->p[i] + d[i];
        st->size2 += q->p[i] * q->p[i];
    }
}

static int lsq_trial(void *ctx, double *cost)
{
    struct lsq *q = ctx;
    return !q->f->eval(cost, q->jtj[!q->k], q->jtr[!q->k], q->trial, q->f->ctx);
}

static void lsq_accept(void *ctx)
{
    struct lsq *q = ctx;
    memcpy(q->p, q->trial, sizeof(double) * (size_t)q->f->m);
    q->k = !q->k;
}

int p2__lsq_lm(double *p, double *cost, const p2__lsq *f, int max_iter, double ftol,
               double xtol)
{
    struct lsq q = {f, p, {0}, {{0}}, {{0}}, 0};
    double c0;
    if (f->eval(&c0, q.jtj[0], q.jtr[0], p, f->ctx)) {
        *cost = NAN; /* p outside the domain */
        return 0;
    }
    const p2__lm_model model = {f->m, lsq_system, lsq_lift, lsq_trial, lsq_accept, &q};
    const p2__lm_control ctl = {max_iter, ftol, xtol, 1e-3 * p2__max_diag(q.jtj[0], f->m), 0.0};
    struct p2__lm_result res;
    p2__lm_run(&res, &model, &ctl, c0);
    *cost = res.cost;
    return res.iterations;
}
