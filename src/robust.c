/*
 * robust.c — models from matches with outliers: one driver over the model
 * table of robust.h (RANSAC with MSAC or MAGSAC++-style scoring, PROSAC
 * ordering, the SPRT, local optimisation, final refit), and the public
 * entry points.
 *
 * Everything happens in the conditioned frames of the two point sets
 * (x^ = s (x - c), Hartley's similarity, which maps distances by s): the
 * threshold t becomes t ds there, and the result is brought back by
 * H = Td^-1 H^ Ts.  So the estimate is the same in every frame, and a
 * translation of 1e8 times the data's size costs no digits in the residuals.
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "condition.h"
#include "orient.h"
#include "robust.h"

#define DEFAULT_CONFIDENCE 0.999
#define DEFAULT_MAX_ITER 10000
#define DEFAULT_LO_ITER 8
#define MAX_LO_ITER 100
/* refit, re-mark, refit until the inlier set stops changing, at most */
#define FINAL_ROUNDS 4

#define OPTIONS_SIZE_1_1 (offsetof(p2_robust_options, seed) + sizeof(unsigned long long))
#define INFO_SIZE_1_1 (offsetof(p2_robust_info, threshold) + sizeof(double))

struct settings {
    double confidence;
    int max_iter, min_iter, scoring, lo_iter, cost;
    const double *quality;
    uint64_t seed;
    size_t refine_bytes, need;
};

/* bytes of workspace per match: the conditioned points (4 doubles), the
 * gathered inliers and their weights (5), two masks, the PROSAC order and
 * the refinement's own workspace */
static int settings_of(struct settings *a, size_t n, const p2_robust_options *opt)
{
    a->confidence = DEFAULT_CONFIDENCE;
    a->max_iter = DEFAULT_MAX_ITER;
    a->min_iter = 0;
    a->scoring = P2_SCORE_MSAC;
    a->lo_iter = DEFAULT_LO_ITER;
    a->cost = P2_COST_TRANSFER;
    a->quality = NULL;
    a->seed = 0;
    if (opt) {
        P2_REQUIRE(opt->size >= OPTIONS_SIZE_1_1);
        P2_REQUIRE(opt->confidence == 0.0 || (opt->confidence > 0.0 && opt->confidence < 1.0));
        P2_REQUIRE(opt->max_iter >= 0 && opt->min_iter >= 0);
        P2_REQUIRE(opt->scoring >= 0 && opt->scoring <= P2_SCORE_MAGSAC);
        P2_REQUIRE(opt->lo_iter >= P2_ROBUST_OFF && opt->lo_iter <= MAX_LO_ITER);
        P2_REQUIRE(opt->refine >= P2_ROBUST_OFF && opt->refine <= P2_COST_GOLD);
        if (opt->confidence > 0.0)
            a->confidence = opt->confidence;
        if (opt->max_iter > 0)
            a->max_iter = opt->max_iter;
        a->min_iter = opt->min_iter;
        P2_REQUIRE(a->min_iter <= a->max_iter);
        if (opt->scoring > 0)
            a->scoring = opt->scoring;
        if (opt->lo_iter != 0)
            a->lo_iter = opt->lo_iter == P2_ROBUST_OFF ? 0 : opt->lo_iter;
        if (opt->refine != 0)
            a->cost = opt->refine == P2_ROBUST_OFF ? P2_COST_NONE : opt->refine;
        a->quality = opt->quality;
        a->seed = (uint64_t)opt->seed;
    }
    a->refine_bytes = 0;
    if (a->cost != P2_COST_NONE && n >= 4) {
        int rc = p2_homography_refine_work_size(&a->refine_bytes, n, a->cost);
        if (rc != P2_OK)
            return rc;
    }
    size_t per = 9 * sizeof(double) + 2 + (a->quality ? sizeof(size_t) : 0);
    P2_REQUIRE(n <= (SIZE_MAX - a->refine_bytes) / per);
    a->need = n * per + a->refine_bytes;
    return P2_OK;
}

P2_API int p2_robust_work_size(size_t *bytes, size_t n, const p2_robust_options *opt)
{
    P2_REQUIRE(bytes && n >= 2);
    struct settings a;
    int rc = settings_of(&a, n, opt);
    if (rc != P2_OK)
        return rc;
    /* the qualities are read here too: the options that size the workspace
     * are the estimator's, refused by the same rule */
    if (a.quality && !p2__finite_array(a.quality, n))
        return P2_ENONFINITE;
    *bytes = a.need;
    return P2_OK;
}

/* ---- the state of one call ----------------------------------------- */

struct pair_q { double q, i; };

/* decreasing quality, then increasing index: a total order, so that the
 * sort gives the same permutation wherever it runs */
static int by_quality(const void *pa, const void *pb)
{
    const struct pair_q *a = pa, *b = pb;
    if (a->q != b->q)
        return a->q > b->q ? -1 : 1;
    return (a->i > b->i) - (a->i < b->i);
}

struct state {
    const p2__robust_model *mdl;
    const struct settings *set;
    p2__scorer sc;
    size_t n;
    double *xs, *xd;          /* conditioned points */
    double *cs, *cd, *cw;     /* gathered inliers and their weights */
    unsigned char *mask, *mask2;
    size_t *order;
    void *refine_work;
    int lo_runs;
    double t_src;             /* the threshold as a share of the spread, for the first image */
};

static void carve(struct state *st, void *buf)
{
    size_t n = st->n;
    double *d = buf;
    st->xs = d, st->xd = d + 2 * n;
    st->cs = d + 4 * n, st->cd = d + 6 * n, st->cw = d + 8 * n;
    st->refine_work = st->set->refine_bytes ? (void *)(d + 9 * n) : NULL;
    char *c = (char *)(d + 9 * n) + st->set->refine_bytes;
    st->order = NULL;
    if (st->set->quality) {
        st->order = (size_t *)(void *)c;
        c += n * sizeof(size_t);
    }
    st->mask = (unsigned char *)c;
    st->mask2 = st->mask + n;
}

/* the matches by decreasing quality, sorted in the gather area */
static void prosac_order(struct state *st)
{
    struct pair_q *p = (struct pair_q *)(void *)st->cs;
    for (size_t i = 0; i < st->n; i++) {
        p[i].q = st->set->quality[i];
        p[i].i = (double)i;
    }
    qsort(p, st->n, sizeof *p, by_quality);
    for (size_t i = 0; i < st->n; i++)
        st->order[i] = (size_t)p[i].i;
}

/*
 * The samples needed to draw one all-inlier sample with the given
 * confidence p when a fraction e of the matches are inliers and the test
 * keeps a share `keep` of the good models:
 *     k = log(1 - p) / log(1 - keep e^m).
 */
static int samples_needed(size_t inliers, size_t n, int m, double p, double keep, int cap)
{
    double good = keep * pow((double)inliers / (double)n, m);
    if (good >= 1.0)
        return 1;
    double k = log1p(-p) / log1p(-good);
    return k < (double)cap ? (int)ceil(k) : cap;
}

/*
 * k gathered matches (and weights) thinned in place to LO_FIT of them,
 * evenly spaced in the input's order: a least-squares fit to LO_FIT inliers
 * is within sigma sqrt(8 / LO_FIT) (0.13 sigma) of the fit to all, far
 * below any threshold, so the inlier sets it marks are those of the fit to
 * all, at a fraction of its cost when k is large.  The final refit uses
 * every inlier.
 */
#define LO_FIT 512

static size_t thin(double *cs, double *cd, double *cw, size_t k)
{
    if (k <= LO_FIT)
        return k;
    for (size_t j = 0; j < LO_FIT; j++) {
        size_t i = j * k / LO_FIT; /* i >= j: the copy runs forward safely */
        cs[2 * j] = cs[2 * i], cs[2 * j + 1] = cs[2 * i + 1];
        cd[2 * j] = cd[2 * i], cd[2 * j + 1] = cd[2 * i + 1];
        cw[j] = cw[i];
    }
    return LO_FIT;
}

/*
 * LO-RANSAC's local optimisation of a new best model: refit to its inliers
 * (weighted by W(r) under MAGSAC scoring; thinned to LO_FIT), keep the
 * refit while it scores better, at most lo_iter times.
 */
static void local_opt(struct state *st, p2_mat3 *g, double *cost, size_t *count)
{
    const int m = st->mdl->m, weighted = st->sc.scoring == P2_SCORE_MAGSAC;
    st->lo_runs++;
    for (int it = 0; it < st->set->lo_iter; it++) {
        p2__mark(st->mask, &st->sc, g, st->n, st->xs, st->xd);
        size_t k = p2__gather(st->cs, st->cd, st->cw, st->mask, &st->sc, g, st->n, st->xs,
                              st->xd, weighted);
        p2_mat3 f;
        if (k <= (size_t)m)
            return;
        k = thin(st->cs, st->cd, st->cw, k);
        if (st->mdl->refit(&f, k, st->cs, st->cd, weighted ? st->cw : NULL))
            return;
        (void)p2__orient(&f, k, st->cs);
        size_t c;
        double s = p2__score(&c, &st->sc, &f, st->n, st->xs, st->xd, *cost, NULL, 0);
        if (!(s < *cost))
            return;
        /* the same support again: the next refit would fit the same
         * matches (unweighted), or barely move (weighted) */
        int settled = c == *count;
        *g = f, *cost = s, *count = c;
        if (settled)
            return;
    }
}

struct search {
    p2_mat3 g;
    double cost;
    size_t count;
    int iterations, degenerate, stop;
};

/* the hypothesise-and-verify loop */
static void search(struct search *r, struct state *st)
{
    const struct settings *set = st->set;
    const int m = st->mdl->m;
    p2__sampler smp;
    p2__sampler_init(&smp, set->seed, st->n, m, st->order, set->max_iter);
    p2__sprt test;
    p2__sprt_init(&test);
    r->cost = INFINITY;
    r->count = 0;
    r->degenerate = 0;
    r->stop = P2_ROBUST_STOP_MAXITER;
    int needed = set->max_iter, t;
    for (t = 1; t <= set->max_iter; t++) {
        if (t > needed && t > set->min_iter) {
            r->stop = P2_ROBUST_STOP_CONFIDENCE;
            break;
        }
        size_t idx[4];
        double ss[8], sd[8];
        p2__sampler_draw(&smp, idx, t);
        for (int j = 0; j < m; j++) {
            memcpy(ss + 2 * j, st->xs + 2 * idx[j], 2 * sizeof *ss);
            memcpy(sd + 2 * j, st->xd + 2 * idx[j], 2 * sizeof *sd);
        }
        p2_mat3 g;
        if (st->mdl->minimal(&g, ss, sd) != P2_OK) {
            r->degenerate++;
            continue;
        }
        size_t count;
        /* the test visits the matches from a random start: a bad model is
         * judged on a random subset, whatever the order of the input */
        size_t start = p2__rng_below(&smp.rng, st->n);
        double cost = p2__score(&count, &st->sc, &g, st->n, st->xs, st->xd, r->cost, &test,
                                start);
        if (!(cost < r->cost))
            continue;
        /* local optimisation for a model with more support than any
         * before it (a slightly better score of the same support would
         * refit the same inliers again) */
        if (count > (size_t)m && count > r->count && set->lo_iter > 0)
            local_opt(st, &g, &cost, &count);
        r->g = g, r->cost = cost, r->count = count;
        p2__sprt_good(&test, (double)count / (double)st->n);
        needed = samples_needed(count, st->n, m, set->confidence, p2__sprt_keep(&test),
                                set->max_iter);
    }
    r->iterations = t - 1;
}

/*
 * The final model: the refit to all the inliers (the DLT, or the fit),
 * and the inliers of the result, until they no longer change; then for a
 * homography the same with the P2_COST_* refinement after each refit, over
 * the matches within WIDE t, until they no longer change again.  The cheap
 * refits settle the inlier set that local optimisation (on a thinned set)
 * left, so that the refinement, the expensive step, usually runs once.
 * The wider set of the refinement: a cut at t ~ 3 sigma drops the 1.1 % of
 * the inliers in the noise's tail, and they are the ones the current model
 * fits worst, so the cut pulls the fit toward itself.  So the refinement
 * takes the matches within w t, w t = 4.5 sigma (sigma from the inliers'
 * median residual), w in [1, WIDE]: at t ~ 3 sigma it is the
 * maximum-likelihood fit to nearly all the inliers, as if they were known;
 * a threshold well above the noise (t >= 4.5 sigma, as on real matches,
 * where the near misses are mismatches) keeps w = 1 (measured: both in
 * bench/README.md).
 * mask holds the inliers (within t) of *g on return, and their count is
 * returned (0 on failure, with *rc set).
 */
/*
 * An inlier set has settled when at most 1 in 256 of its k matches changed
 * side under the refit (none, for fewer than 256): the matches that still flip lie
 * at the threshold, and a few of them move a least-squares fit over
 * hundreds by a small fraction of the noise.  (The mask returned is always
 * exactly the inliers of the H returned.)
 */
#define WIDE 1.5

static int settled(const unsigned char *a, const unsigned char *b, size_t n, size_t k)
{
    size_t changed = 0, allow = k / 256;
    for (size_t i = 0; i < n && changed <= allow; i++)
        changed += a[i] != b[i];
    return changed <= allow;
}

/* w^2, w = 4.5 sigma / t from the inliers of g (st->mask), within [1, WIDE] */
static double wide_factor(struct state *st, const p2_mat3 *g)
{
    double sigma = p2__inlier_sigma(st->cw, &st->sc, g, st->mask, st->n, st->xs, st->xd);
    double w = 4.5 * sigma / sqrt(st->sc.t2);
    w = w < 1.0 ? 1.0 : w > WIDE ? WIDE : w;
    return w * w;
}

static size_t finish(struct state *st, p2_mat3 *g, int *rc)
{
    const int m = st->mdl->m;
    const int refines = st->mdl->refines && st->set->cost != P2_COST_NONE;
    /* the refined fits take the matches within w t (see above) */
    p2__scorer wide = st->sc;
    size_t count = p2__mark(st->mask, &st->sc, g, st->n, st->xs, st->xd);
    /* polish 0: refits alone; 1: refit and refinement */
    for (int polish = !refines, round = 0; round < FINAL_ROUNDS; round++) {
        const p2__scorer *sc = polish && refines ? &wide : &st->sc;
        size_t k = p2__gather(st->cs, st->cd, st->cw, st->mask, sc, g, st->n, st->xs,
                              st->xd, 0);
        p2_mat3 f, e;
        if (k <= (size_t)m) {
            *rc = P2_EDEGENERATE;
            return 0;
        }
        if ((*rc = st->mdl->refit(&f, k, st->cs, st->cd, NULL)) != P2_OK)
            return 0;
        (void)p2__orient(&f, k, st->cs);
        if (polish && refines &&
            p2_homography_refine(&e, NULL, NULL, &f, k, st->cs, st->cd, st->set->cost, NULL,
                                 st->refine_work, st->set->refine_bytes) == P2_OK) {
            (void)p2__orient(&e, k, st->cs);
            f = e;
        }
        size_t c = p2__mark(st->mask2, sc, &f, st->n, st->xs, st->xd);
        int same = settled(st->mask, st->mask2, st->n, k);
        unsigned char *t = st->mask;
        st->mask = st->mask2, st->mask2 = t;
        *g = f, count = c;
        if (same || (!polish && round == FINAL_ROUNDS - 1)) {
            if (polish)
                break;
            /* the refits settled: now refine, on the wider set */
            polish = 1, round = -1;
            if (refines) {
                wide.t2 = st->sc.t2 * wide_factor(st, g);
                count = p2__mark(st->mask, &wide, g, st->n, st->xs, st->xd);
            }
        }
    }
    if (refines) /* the inliers: within t of the result */
        count = p2__mark(st->mask, &st->sc, g, st->n, st->xs, st->xd);
    if (count <= (size_t)m) {
        *rc = P2_EDEGENERATE;
        return 0;
    }
    if (st->mdl->off_line > 0) {
        /* the inliers in the first image's conditioned frame, where the
         * threshold counts as much of the spread as in the second's */
        size_t k = p2__gather(st->cs, st->cd, st->cw, st->mask, &st->sc, g, st->n, st->xs,
                              st->xd, 0);
        p2__rng r;
        p2__rng_seed(&r, st->set->seed);
        if (p2__on_one_line(&r, k, st->cs, st->t_src, (size_t)st->mdl->off_line)) {
            *rc = P2_EDEGENERATE;
            return 0;
        }
    }
    *rc = P2_OK;
    return count;
}

/*
 * H = Td^-1 G Ts, unit Frobenius norm, with the sign of G: p2__denormalize
 * undoes the frames with a positive factor, making the third row of H a
 * positive multiple of (g20 s, g21 s, g22 - s (g20 cx + g21 cy)), then
 * normalises with a sign rule that may flip it; an entry g20 or g21 that
 * is not zero, or else g22, tells which sign came out.
 */
static int bring_back(p2_mat3 *h, const p2_mat3 *g, const p2__sim2 *ts, const p2__sim2 *td)
{
    int rc = p2__denormalize(h, g, ts, td);
    if (rc != P2_OK)
        return rc;
    int j = fabs(g->m[2][0]) >= fabs(g->m[2][1]) ? 0 : 1;
    if (g->m[2][j] == 0.0)
        j = 2;
    if ((h->m[2][j] > 0.0) != (g->m[2][j] > 0.0))
        p2__negate(&h->m[0][0], 9);
    return P2_OK;
}

static int run(struct state *st, p2_mat3 *h, p2_robust_info *info, unsigned char *inliers,
               const double *src, const double *dst, double threshold)
{
    size_t n = st->n;
    p2__sim2 ts, td;
    int rc;
    if ((rc = p2__sim2_points(&ts, n, src, NULL)) != P2_OK ||
        (rc = p2__sim2_points(&td, n, dst, NULL)) != P2_OK)
        return rc;
    /* x^ = s (x - c) */
    for (size_t i = 0; i < n; i++) {
        st->xs[2 * i] = ts.s * (src[2 * i] - ts.cx);
        st->xs[2 * i + 1] = ts.s * (src[2 * i + 1] - ts.cy);
        st->xd[2 * i] = td.s * (dst[2 * i] - td.cx);
        st->xd[2 * i + 1] = td.s * (dst[2 * i + 1] - td.cy);
    }
    const double ds = td.s;
    p2__scorer_init(&st->sc, st->set->scoring, threshold * ds);
    st->t_src = threshold * ds;
    if (st->order)
        prosac_order(st);

    struct search r;
    search(&r, st);
    if (r.count <= (size_t)st->mdl->m)
        return P2_EDEGENERATE;
    p2_mat3 g = r.g, out;
    size_t count = finish(st, &g, &rc);
    if (rc != P2_OK)
        return rc;
    if ((rc = bring_back(&out, &g, &ts, &td)) != P2_OK)
        return rc;
    *h = out;
    if (inliers)
        memcpy(inliers, st->mask, n);
    if (info) { /* two passes over the matches, only when asked for */
        double rms = p2__inlier_rms(&st->sc, &g, st->mask, n, st->xs, st->xd);
        size_t c;
        double score = p2__score(&c, &st->sc, &g, n, st->xs, st->xd, INFINITY, NULL, 0);
        info->iterations = r.iterations;
        info->degenerate = r.degenerate;
        info->lo_runs = st->lo_runs;
        info->stop = r.stop;
        info->inliers = count;
        info->score = score;
        info->rms = rms / ds;
        info->threshold = threshold;
    }
    return P2_OK;
}

static int robust(const p2__robust_model *mdl, p2_mat3 *h, p2_robust_info *info,
                  unsigned char *inliers, size_t n, const double *src, const double *dst,
                  double threshold, const p2_robust_options *opt, void *work, size_t work_size)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE(!info || info->size >= INFO_SIZE_1_1);
    P2_REQUIRE(n >= (size_t)mdl->m);
    P2_REQUIRE(isfinite(threshold) && threshold > 0.0);
    struct settings set;
    int rc = settings_of(&set, n, opt);
    if (rc != P2_OK)
        return rc;
    P2_REQUIRE(!work || work_size >= set.need);
    /* allocated before the points are read, so that a size the library
     * cannot allocate is P2_ENOMEM whatever the arrays hold */
    void *buf = work ? work : malloc(set.need);
    if (!buf)
        return P2_ENOMEM;
    if (!p2__finite_array(src, 2 * n) || !p2__finite_array(dst, 2 * n) ||
        (set.quality && !p2__finite_array(set.quality, n))) {
        rc = P2_ENONFINITE;
    } else {
        struct state st = {mdl, &set, {0, 0, 0, 0}, n, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        carve(&st, buf);
        rc = run(&st, h, info, inliers, src, dst, threshold);
    }
    if (!work)
        free(buf);
    return rc;
}

P2_API int p2_homography_robust(p2_mat3 *h, p2_robust_info *info, unsigned char *inliers,
                                size_t n, const double *src, const double *dst,
                                double threshold, const p2_robust_options *opt, void *work,
                                size_t work_size)
{
    return robust(&p2__robust_homography, h, info, inliers, n, src, dst, threshold, opt, work,
                  work_size);
}

P2_API int p2_affine_robust(p2_mat3 *h, p2_robust_info *info, unsigned char *inliers, size_t n,
                            const double *src, const double *dst, double threshold,
                            const p2_robust_options *opt, void *work, size_t work_size)
{
    return robust(&p2__robust_affine, h, info, inliers, n, src, dst, threshold, opt, work,
                  work_size);
}

P2_API int p2_similarity_robust(p2_mat3 *h, p2_robust_info *info, unsigned char *inliers,
                                size_t n, const double *src, const double *dst,
                                double threshold, const p2_robust_options *opt, void *work,
                                size_t work_size)
{
    return robust(&p2__robust_similarity, h, info, inliers, n, src, dst, threshold, opt, work,
                  work_size);
}
