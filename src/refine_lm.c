/*
 * refine_lm.c — the Levenberg-Marquardt step of the refinement: the small
 * dense algebra (the tangent space of |H|_F = 1, Cholesky) and the
 * iteration, one damped solve and one trial per step.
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

#define LAMBDA_TAU 1e-3   /* first damping, relative to the curvatures */
#define LAMBDA_MAX 1e16   /* damping beyond which no step can decrease the cost */

/* the largest diagonal entry of the m x m a */
static double largest_diag(const double *a, int m)
{
    double big = 0.0;
    for (int i = 0; i < m; i++)
        big = fmax(big, a[m * i + i]);
    return big;
}

/* Solve a x = b for a symmetric positive definite m x m (m <= 9) by
 * Cholesky; 0 when a is not positive definite to rounding. */
int p2__spd_solve(double *x, const double *a, const double *b, int m)
{
    double l[81], y[9];
    double big = largest_diag(a, m);
    if (!(big > 0) || !isfinite(big))
        return 0;
    for (int j = 0; j < m; j++) {
        double d = a[m * j + j];
        for (int p = 0; p < j; p++)
            d -= l[m * j + p] * l[m * j + p];
        if (!(d > P2_ROUND_PIVOT * big))
            return 0;
        d = sqrt(d);
        l[m * j + j] = d;
        for (int i = j + 1; i < m; i++) {
            double s = a[m * i + j];
            for (int p = 0; p < j; p++)
                s -= l[m * i + p] * l[m * j + p];
            l[m * i + j] = s / d;
        }
    }
    for (int i = 0; i < m; i++) {
        double s = b[i];
        for (int p = 0; p < i; p++)
            s -= l[m * i + p] * y[p];
        y[i] = s / l[m * i + i];
    }
    for (int i = m - 1; i >= 0; i--) {
        double s = y[i];
        for (int p = i + 1; p < m; p++)
            s -= l[m * p + i] * x[p];
        x[i] = s / l[m * i + i];
    }
    return 1;
}

/* The state of the iteration: h and its cost, the damping, and (transfer
 * and Sampson costs) the normal equations at h. */
struct lm {
    const struct p2__refine_problem *p;
    int gold;
    double *h, *xhat, *trial;
    double cost, lambda, nu;
    double a9[81], g9[9];
    struct tangent t;
    int built; /* t is that of h */
};

/* A damped step dh (and the gold standard's trial points) with the sums the
 * trial needs: |d|^2, d^T D d, d^T g and the size of the parameters. */
struct lm_step {
    double dh[9], g8[8];
    double step2, wstep2, dot_g, size2;
};

/*
 * Solve (A + lambda D) d = -g in the tangent space at h, D = diag(A)
 * (Marquardt's damping, so that H (curvature ~ n) and each corrected point
 * (~ 1) are damped alike; the reduced system of the gold standard has the
 * points' damping folded in by p2__build_gold).  0 when the damped system
 * is not positive definite.
 */
static int solve_damped(struct lm_step *st, struct lm *s)
{
    const struct p2__refine_problem *p = s->p;
    double a8[64], a8u[64], rhs[8], dsc[8], d8[8];
    if (!s->built) {
        tangent_at(&s->t, s->h);
        s->built = 1;
    }
    if (s->gold) {
        double s9[81], rhs9[9];
        p2__build_gold(s9, rhs9, s->g9, s->a9, s->h, p, s->xhat, s->lambda);
        tangent_project(a8, rhs, &s->t, s9, rhs9);
        tangent_project(a8u, st->g8, &s->t, s->a9, s->g9);
    } else {
        tangent_project(a8, st->g8, &s->t, s->a9, s->g9);
        memcpy(a8u, a8, sizeof a8);
        for (int i = 0; i < 8; i++)
            rhs[i] = -st->g8[i];
    }
    double big = largest_diag(a8u, 8);
    for (int i = 0; i < 8; i++) {
        dsc[i] = fmax(a8u[9 * i], 1e-9 * big);
        a8[9 * i] += s->lambda * dsc[i];
    }
    if (!p2__spd_solve(d8, a8, rhs, 8))
        return 0;
    tangent_lift(st->dh, &s->t, d8);
    st->step2 = st->wstep2 = st->dot_g = 0.0;
    st->size2 = 1.0;
    for (int i = 0; i < 8; i++) {
        st->step2 += d8[i] * d8[i];
        st->wstep2 += dsc[i] * d8[i] * d8[i];
        st->dot_g += d8[i] * st->g8[i];
    }
    if (s->gold) {
        double s2b, ws2b, dgb;
        p2__gold_points_step(s->trial, &s2b, &ws2b, &dgb, s->h, st->dh, p, s->xhat,
                             s->lambda);
        st->step2 += s2b;
        st->wstep2 += ws2b;
        st->dot_g += dgb;
        for (size_t i = 0; i < 2 * p->n; i++)
            st->size2 += s->xhat[i] * s->xhat[i];
    }
    return 1;
}

enum { LM_CONTINUE = -1, LM_REJECT = -2 };

/*
 * Try h + dh: a stop code (P2_STOP_*), LM_REJECT, or LM_CONTINUE after
 * moving to it.  The gain ratio rho = (cost - cost_t) / pred, pred =
 * L(0) - L(d) the decrease the linear model predicts, sets the damping
 * (Nielsen): lambda *= max(1/3, 1 - (2 rho - 1)^3).
 */
static int try_step(struct lm *s, const struct lm_step *st, double ftol, double xtol)
{
    const struct p2__refine_problem *p = s->p;
    if (st->step2 <= xtol * xtol * st->size2)
        return P2_STOP_XTOL;
    double ht[9], a9t[81], g9t[9];
    for (int k = 0; k < 9; k++)
        ht[k] = s->h[k] + st->dh[k];
    if (!p2__unit(ht))
        return LM_REJECT;
    double pred = s->lambda * st->wstep2 - st->dot_g; /* L(0) - L(delta) */
    /* at the minimum to ftol by the linear model, right after a successful
     * step (so that heavy damping cannot fake it): the trial would cost a
     * pass over the points for nothing */
    if (s->nu == 2.0 && pred >= 0.0 && pred <= ftol * s->cost)
        return P2_STOP_FTOL;
    double cost_t = s->gold ? p2__eval_cost(ht, p, s->trial)
                            : p2__build_h_only(a9t, g9t, ht, p);
    if (!(cost_t < s->cost && pred > 0.0))
        return LM_REJECT;
    double rho = (s->cost - cost_t) / pred, rel = (s->cost - cost_t) / s->cost;
    memcpy(s->h, ht, sizeof ht);
    s->cost = cost_t;
    if (s->gold) {
        double *tmp = s->xhat;
        s->xhat = s->trial;
        s->trial = tmp;
    } else {
        memcpy(s->a9, a9t, sizeof a9t);
        memcpy(s->g9, g9t, sizeof g9t);
    }
    s->built = 0;
    s->lambda *= fmax(1.0 / 3.0, 1.0 - pow(2.0 * rho - 1.0, 3));
    s->nu = 2.0;
    return rel <= ftol ? P2_STOP_FTOL : LM_CONTINUE;
}

/* after a rejected step: lambda *= nu, nu *= 2; stalled beyond LAMBDA_MAX */
static int damp_more(struct lm *s)
{
    s->lambda *= s->nu;
    s->nu *= 2.0;
    return s->lambda > LAMBDA_MAX ? P2_STOP_STALLED : LM_CONTINUE;
}

void p2__levenberg_marquardt(struct p2__lm_result *res, double h[9], double **xhat_p,
                             double **trial_p, const struct p2__refine_problem *p,
                             int max_iter, double ftol, double xtol)
{
    struct lm s;
    s.p = p;
    s.gold = p->cost == P2_COST_GOLD;
    s.h = h;
    s.xhat = s.gold ? *xhat_p : NULL;
    s.trial = s.gold ? *trial_p : NULL;
    /* without the gold standard's points, one pass gives the cost and the
     * normal equations together, at the start and at every trial */
    s.cost = s.gold ? p2__eval_cost(h, p, s.xhat) : p2__build_h_only(s.a9, s.g9, h, p);
    s.lambda = LAMBDA_TAU;
    s.nu = 2.0;
    s.built = 0;
    res->cost0 = s.cost;
    int it = 0, stop = P2_STOP_MAXITER;
    while (isfinite(s.cost)) {
        if (s.cost == 0.0) {
            stop = P2_STOP_ZERO;
            break;
        }
        if (it >= max_iter)
            break;
        it++;
        struct lm_step st;
        int r = solve_damped(&st, &s) ? try_step(&s, &st, ftol, xtol) : LM_REJECT;
        if (r == LM_REJECT)
            r = damp_more(&s);
        if (r != LM_CONTINUE) {
            stop = r;
            break;
        }
    }
    if (s.gold) {
        *xhat_p = s.xhat;
        *trial_p = s.trial;
    }
    res->iterations = it;
    res->stop = stop;
    res->cost = s.cost;
}
