/*
 * robust.c — models from matches with outliers: one driver over the model
 * table of robust.h (RANSAC with MSAC, MAGSAC++-style or LMedS scoring,
 * PROSAC ordering, the SPRT, LO+ local optimisation, a robust final fit),
 * and the public entry points.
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
/* high enough not to bind before the confidence at 95 % outliers with
 * 4-point samples (log(1e-3) / log(1 - 0.05^4) = 110 000 samples for the
 * 0.999 of one all-inlier sample, but the first good model's support
 * usually ends the search far earlier) */
#define DEFAULT_MAX_ITER 100000
#define DEFAULT_LO_ITER 8
#define MAX_LO_ITER 100
/* refit, re-mark, refit until the inlier set stops changing, at most */
#define FINAL_ROUNDS 4
/* the band about a line, as a share of the inliers' RMS radius, within
 * which they count as on it (p2__on_one_line) */
#define TOL_LINE 1e-2

#define OPTIONS_SIZE_1_1 (offsetof(p2_robust_options, seed) + sizeof(unsigned long long))
#define INFO_SIZE_1_1 (offsetof(p2_robust_info, threshold) + sizeof(double))
#define INFO_SIZE_1_2 (offsetof(p2_robust_info, failure) + sizeof(int))

/* the final fit (settings.fit) */
enum { FIT_NONE, FIT_ML, FIT_IRLS };

struct settings {
    double confidence;
    int max_iter, min_iter, scoring, lo_iter, cost, fit;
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
    a->cost = P2_COST_NONE;
    a->fit = FIT_IRLS;
    a->quality = NULL;
    a->seed = 0;
    if (opt) {
        P2_REQUIRE(opt->size >= OPTIONS_SIZE_1_1);
        P2_REQUIRE(opt->confidence == 0.0 || (opt->confidence > 0.0 && opt->confidence < 1.0));
        P2_REQUIRE(opt->max_iter >= 0 && opt->min_iter >= 0);
        P2_REQUIRE(opt->scoring >= 0 && opt->scoring <= P2_SCORE_LMEDS);
        P2_REQUIRE(opt->lo_iter >= P2_ROBUST_OFF && opt->lo_iter <= MAX_LO_ITER);
        P2_REQUIRE(opt->refine >= P2_ROBUST_IRLS && opt->refine <= P2_COST_GOLD);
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
        if (opt->refine == P2_ROBUST_OFF)
            a->fit = FIT_NONE;
        else if (opt->refine > 0)
            a->fit = FIT_ML, a->cost = opt->refine;
        a->quality = opt->quality;
        a->seed = (uint64_t)opt->seed;
    }
    a->refine_bytes = 0;
    if (a->fit == FIT_ML && n >= 4) {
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

/* the refits of local optimisation by their inlier sets (lo_refit) */
#define MEMO 8

struct memo {
    unsigned char *bits; /* cap slots of `bytes` each, in mask2 */
    size_t bytes;
    int cap, used, next;
    uint64_t key[MEMO];
    int ok[MEMO];
    p2_mat3 f[MEMO];
};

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
    p2__rng lo_rng;           /* the inner RANSAC's subsets */
    /* the last local optimisation's refits (none before the first; finish
     * reads it once, before its marks overwrite mask2) */
    struct memo memo;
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
 * (It counts on local optimisation to take an all-inlier sample's model
 * to the whole consensus, which the wide bands of LO+ do for far inliers.)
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
 * The refits of local optimisation take at most LO_FIT of the inliers,
 * evenly spaced in the input's order (p2__gather_thin): a least-squares fit
 * to LO_FIT inliers is within sigma sqrt(8 / LO_FIT) (0.18 sigma) of the
 * fit to all, far below any threshold, so the inlier sets it marks are
 * those of the fit to all, at a fraction of its cost when k is large.  The
 * final refit uses every inlier.
 */
#define LO_FIT 256

/*
 * LO-RANSAC's local optimisation of a new best model.  First the refit to
 * its inliers (weighted by W(r) under MAGSAC scoring; thinned to LO_FIT),
 * kept while it scores better, at most lo_iter times, until its support
 * settles.  Then LO+ (after Lebeda, Matas and Chum 2012, "Fixing the
 * locally optimized RANSAC"): least squares over the matches within k t,
 * k shrinking geometrically from LO_WIDE to 1 in LO_STEPS steps, the best
 * scoring model kept, and the whole again from it while its support grows.  The wide band takes in the inliers that the model from a
 * clustered sample extrapolates badly to (the far ones), the narrow ones
 * drop the outliers it took in; a plain refit at t never reaches them.
 */
#define LO_WIDE 32.0
#define LO_FAR 128.0
#define LO_STEPS 4
#define LO_PASSES 2

/*
 * The unweighted refits of one local optimisation, remembered by their
 * inlier sets: the refit is a function of the set alone (thinned by a
 * rule of the set alone), so a set seen before gives the model it gave
 * then, without the fit.  Nor need that model be scored again: it was
 * scored against a bound at least the current best's (the best only
 * improves within one optimisation), so it cannot beat it now.  The sets
 * are kept as bits in mask2 (free until finish), MEMO of them at most,
 * the oldest replaced first; a hit is an exact comparison of the bits.
 * (Measured on bench_robust_opencv's grid: 5 to 40 % of LO's refits
 * repeat a set, most at 200 matches with 30 % outliers.)
 */

static void memo_init(struct memo *mm, struct state *st)
{
    mm->bits = st->mask2;
    mm->bytes = (st->n + 7) / 8;
    size_t cap = st->n / mm->bytes;
    mm->cap = cap < MEMO ? (int)cap : MEMO;
    mm->used = mm->next = 0;
}

/* the slot of the set in mask, packed into slot `next`; -1 when new (it
 * then stays in `next`, to be filled by memo_keep).  The flags are 0 or 1:
 * the product gathers eight of them into the top byte without carries
 * (flag j to bit j). */
static int memo_find(struct memo *mm, const unsigned char *mask, size_t n)
{
    unsigned char *b = mm->bits + (size_t)mm->next * mm->bytes;
    uint64_t h = 1469598103934665603ull; /* FNV-1a of the bytes */
    size_t i = 0, j = 0;
    for (; i + 8 <= n; i += 8, j++) {
        uint64_t x;
        memcpy(&x, mask + i, 8);
        b[j] = (unsigned char)((x * 0x0102040810204080ull) >> 56);
        h = (h ^ b[j]) * 1099511628211ull;
    }
    if (i < n) {
        unsigned char last = 0;
        for (int l = 0; i < n; i++, l++)
            last |= (unsigned char)(mask[i] << l);
        b[j] = last;
        h = (h ^ last) * 1099511628211ull;
    }
    mm->key[mm->next] = h;
    for (int k = 0; k < mm->used; k++)
        if (k != mm->next && mm->key[k] == h &&
            memcmp(mm->bits + (size_t)k * mm->bytes, b, mm->bytes) == 0)
            return k;
    return -1;
}

static void memo_keep(struct memo *mm, const p2_mat3 *f, int ok)
{
    mm->f[mm->next] = *f;
    mm->ok[mm->next] = ok;
    if (mm->used < mm->cap)
        mm->used++;
    mm->next = (mm->next + 1) % mm->cap;
}

/* the refit to the inliers of g under sc: 1 for a new model f, 2 for the
 * model of a set already fitted (mm, NULL for none: f not to be scored
 * again), 0 for none */
static int lo_refit(struct state *st, p2_mat3 *f, const p2__scorer *sc, const p2_mat3 *g,
                    int weighted, struct memo *mm)
{
    size_t k = p2__mark(st->mask, sc, g, st->n, st->xs, st->xd);
    if (k <= (size_t)st->mdl->m)
        return 0;
    if (mm && mm->cap > 0) {
        int j = memo_find(mm, st->mask, st->n);
        if (j >= 0) {
            *f = mm->f[j];
            return mm->ok[j] ? 2 : 0;
        }
    }
    /* thinned as it is gathered: no copy of the matches left out */
    k = p2__gather_thin(st->cs, st->cd, st->cw, st->mask, k, LO_FIT, sc, g, st->n, st->xs,
                        st->xd, weighted);
    int ok = st->mdl->refit(f, k, st->cs, st->cd, weighted ? st->cw : NULL) == P2_OK;
    if (ok)
        (void)p2__orient(f, k, st->cs);
    if (mm && mm->cap > 0)
        memo_keep(mm, f, ok);
    return ok;
}

/*
 * LO-RANSAC's inner RANSAC (Chum, Matas and Kittler 2003): least-squares
 * fits to LO_INNER random subsets of LO_SUBSET of the matches within
 * LO_WIDE t of the model, the best scoring kept.  A wide band holds the far
 * inliers a clustered model missed, and outliers nearer than they are; a
 * subset without those outliers fits the far inliers, which neither the
 * fit to the whole band nor the narrower ones reach.
 */
#define LO_INNER 4
#define LO_SUBSET 12

static void inner_ransac(struct state *st, p2_mat3 *g, double *cost, size_t *count)
{
    const int m = st->mdl->m;
    p2__scorer wide = st->sc;
    wide.t2 = st->sc.t2 * LO_WIDE * LO_WIDE;
    p2__mark(st->mask, &wide, g, st->n, st->xs, st->xd);
    size_t k = p2__gather(st->cs, st->cd, st->cw, st->mask, &wide, g, st->n, st->xs, st->xd, 0);
    size_t size = k / 2 < LO_SUBSET ? k / 2 : LO_SUBSET;
    if (size <= (size_t)m)
        return;
    for (int it = 0; it < LO_INNER; it++) {
        size_t idx[LO_SUBSET];
        double ss[2 * LO_SUBSET], sd[2 * LO_SUBSET];
        for (size_t i = 0; i < size; i++) {
            int again;
            do {
                idx[i] = p2__rng_below(&st->lo_rng, k);
                again = 0;
                for (size_t j = 0; j < i; j++)
                    again |= idx[j] == idx[i];
            } while (again);
            memcpy(ss + 2 * i, st->cs + 2 * idx[i], 2 * sizeof *ss);
            memcpy(sd + 2 * i, st->cd + 2 * idx[i], 2 * sizeof *sd);
        }
        p2_mat3 f;
        if (st->mdl->refit(&f, size, ss, sd, NULL) != P2_OK)
            continue;
        (void)p2__orient(&f, size, ss);
        size_t c;
        double s = p2__score(&c, &st->sc, &f, st->n, st->xs, st->xd, *cost, NULL, 0);
        if (s < *cost)
            *g = f, *cost = s, *count = c;
    }
}

static void local_opt(struct state *st, p2_mat3 *g, double *cost, size_t *count)
{
    const int weighted = st->sc.scoring == P2_SCORE_MAGSAC;
    struct memo *mm = &st->memo;
    memo_init(mm, st);
    st->lo_runs++;
    for (int it = 0; it < st->set->lo_iter; it++) {
        p2_mat3 f;
        /* a set fitted before: its model cannot beat the best */
        if (lo_refit(st, &f, &st->sc, g, weighted, weighted ? NULL : mm) != 1)
            break;
        size_t c;
        double s = p2__score(&c, &st->sc, &f, st->n, st->xs, st->xd, *cost, NULL, 0);
        if (!(s < *cost))
            break;
        /* the same support again: the next refit would fit the same
         * matches (unweighted), or barely move (weighted) */
        int same = c == *count;
        *g = f, *cost = s, *count = c;
        if (same)
            break;
    }
    inner_ransac(st, g, cost, count);
    /* again from the result while it gains support (more than 1 %): the
     * model that took in one far inlier reaches the next */
    for (int pass = 0; pass < LO_PASSES; pass++) {
        size_t before = *count;
        const p2_mat3 start = *g;
        /* two schedules from the same start: from LO_WIDE, and from
         * LO_FAR for far inliers where the band there holds no outlier;
         * a pass after the first, from a model that already reached
         * them, only from LO_WIDE */
        for (int sched = 0; sched < (pass ? 1 : 2); sched++) {
            double top = sched ? LO_FAR : LO_WIDE;
            p2_mat3 cur = start;
            for (int j = 0; j < LO_STEPS; j++) {
                double k = pow(top, 1.0 - (double)j / (LO_STEPS - 1));
                p2__scorer wide = st->sc;
                wide.t2 = st->sc.t2 * k * k;
                p2_mat3 f;
                int got = lo_refit(st, &f, &wide, &cur, 0, mm);
                if (!got)
                    break;
                /* scored against the best: the schedule goes on from f
                 * whatever its score, which counts only when lower (a
                 * model met before cannot be) */
                size_t c;
                double s = got == 1 ? p2__score(&c, &st->sc, &f, st->n, st->xs, st->xd, *cost,
                                                NULL, 0)
                                    : INFINITY;
                if (s < *cost)
                    *g = f, *cost = s, *count = c;
                cur = f;
            }
        }
        /* a gain of 1 % or less is the noise at the band's edge: no far
         * inliers left to reach */
        if (*count <= before + before / 100)
            break;
    }
}

struct search {
    p2_mat3 g;
    double cost;
    size_t count;
    int iterations, degenerate, stop, failure;
    double med; /* LMEDS: the best model's median r^2 */
};

/* the rule most samples broke, when no sample gave a model */
static int main_failure(const int *why)
{
    int best = P2_ROBUST_FAIL_SUPPORT, most = 0;
    for (int k = P2_ROBUST_FAIL_COLLINEAR_SRC; k <= P2_ROBUST_FAIL_SINGULAR; k++)
        if (why[k] > most)
            most = why[k], best = k;
    return best;
}

/*
 * LMedS (Rousseeuw 1984): the inlier threshold from the median r of the
 * best model, sigma = (1 + 5 / (n - m)) med r / sqrt(2 ln 2) (r Rayleigh,
 * the factor the small-sample correction of Rousseeuw and Leroy), t =
 * 3.03 sigma (the 99 % quantile, as MAGSAC's), at least LMEDS_FLOOR of
 * the conditioned spread (exact data).
 */
#define LMEDS_FLOOR 1e-10

static double lmeds_threshold(double med_r2, size_t n, int m)
{
    double sigma = (1.0 + 5.0 / (double)(n - (size_t)m)) * sqrt(med_r2) / 1.1774100225154747;
    double t = 3.0348542587702925 * sigma;
    return t > LMEDS_FLOOR ? t : LMEDS_FLOOR;
}

/* the model of the t-th sample, or the rule that refused it (named 0: any
 * nonzero rule) */
static int draw_model(p2_mat3 *g, p2__sampler *smp, const struct state *st, int t, int named)
{
    const int m = st->mdl->m;
    size_t idx[4];
    double ss[8], sd[8];
    p2__sampler_draw(smp, idx, t);
    for (int j = 0; j < m; j++) {
        memcpy(ss + 2 * j, st->xs + 2 * idx[j], 2 * sizeof *ss);
        memcpy(sd + 2 * j, st->xd + 2 * idx[j], 2 * sizeof *sd);
    }
    return st->mdl->minimal(g, ss, sd, named);
}

/* the hypothesise-and-verify loop */
static void search(struct search *r, struct state *st)
{
    const struct settings *set = st->set;
    const int m = st->mdl->m, lmeds = set->scoring == P2_SCORE_LMEDS;
    const size_t half = st->n / 2 + 1; /* LMEDS: matches below the median, itself included */
    p2__sampler smp;
    p2__sampler_init(&smp, set->seed, st->n, m, st->order, set->max_iter);
    p2__sprt test;
    p2__sprt_init(&test);
    int why[P2_ROBUST_FAIL_SINGULAR + 1] = {0};
    r->cost = INFINITY;
    r->med = INFINITY;
    r->count = 0;
    r->degenerate = 0;
    r->stop = P2_ROBUST_STOP_MAXITER;
    int needed = set->max_iter, t;
    for (t = 1; t <= set->max_iter; t++) {
        if (t > needed && t > set->min_iter) {
            r->stop = P2_ROBUST_STOP_CONFIDENCE;
            break;
        }
        p2_mat3 g;
        if (draw_model(&g, &smp, st, t, 0)) {
            r->degenerate++;
            continue;
        }
        size_t count;
        if (lmeds) {
            /* better than the best median only with `half` matches below it */
            if (r->med < INFINITY) {
                p2__scorer below;
                p2__scorer_init(&below, P2_SCORE_COUNT, sqrt(r->med));
                double out = p2__score(&count, &below, &g, st->n, st->xs, st->xd,
                                       (double)(st->n - half), NULL, 0);
                if (out > (double)(st->n - half))
                    continue;
            }
            double med = p2__median_r2(st->cw, &g, st->n, st->xs, st->xd);
            if (!(med < r->med))
                continue;
            p2__scorer at;
            p2__scorer_init(&at, P2_SCORE_COUNT, lmeds_threshold(med, st->n, m));
            count = p2__mark(st->mask, &at, &g, st->n, st->xs, st->xd);
            r->g = g, r->med = med, r->count = count, r->cost = med;
            /* LMedS's own assumption, at least half the matches inliers,
             * sets the samples: the share within a threshold derived from
             * a median would flatter a bad model */
            needed = samples_needed(half, st->n, m, set->confidence, 1.0, set->max_iter);
            continue;
        }
        /* the test visits the matches from a random start: a bad model is
         * judged on a random subset, whatever the order of the input */
        size_t start = p2__rng_below(&smp.rng, st->n);
        p2__scorer sc = st->sc;
        sc.keep_out = r->count > 0 ? st->n - r->count - 1 : 0;
        double cost = p2__score(&count, &sc, &g, st->n, st->xs, st->xd, r->cost, &test, start);
        /* a model with more support than any before it is optimised even
         * when it scores worse: MSAC prefers 8 tight inliers to 9 loose
         * ones, and the refit of the 9 may be the best of all (a far
         * inlier that a clustered sample's model missed) */
        int more = count > r->count && cost < INFINITY;
        if (!(cost < r->cost) && !more)
            continue;
        if (more && count > (size_t)m && set->lo_iter > 0)
            local_opt(st, &g, &cost, &count);
        if (!(cost < r->cost))
            continue;
        r->g = g, r->cost = cost, r->count = count;
        p2__sprt_good(&test, (double)count / (double)st->n);
        needed = samples_needed(count, st->n, m, set->confidence, p2__sprt_keep(&test),
                                set->max_iter);
    }
    r->iterations = t - 1;
    r->failure = P2_ROBUST_FAIL_SUPPORT;
    if (r->degenerate == r->iterations) {
        /* every sample refused: the same samples again (the draws of a
         * search without a model are its samples alone), each named */
        p2__sampler_init(&smp, set->seed, st->n, m, st->order, set->max_iter);
        for (t = 1; t <= r->iterations; t++) {
            p2_mat3 g;
            why[draw_model(&g, &smp, st, t, 1)]++;
        }
        r->failure = main_failure(why);
    }
}

/*
 * An inlier set has settled when at most 1 in 256 of its k matches changed
 * side under the refit (none, for fewer than 256): the matches that still
 * flip lie at the threshold, and a few of them move a least-squares fit
 * over hundreds by a small fraction of the noise.  (The mask returned is
 * always exactly the inliers of the H returned.)
 */
static int settled(const unsigned char *a, const unsigned char *b, size_t n, size_t k)
{
    size_t changed = 0, allow = k / 256;
    for (size_t i = 0; i < n && changed <= allow; i++)
        changed += a[i] != b[i];
    return changed <= allow;
}

/*
 * The wider set of the ML refinement: a cut at t ~ 3 sigma drops the 1.1 %
 * of the inliers in the noise's tail, and they are the ones the current
 * model fits worst, so the cut pulls the fit toward itself.  So the
 * refinement takes the matches within w t, w t = 4.5 sigma (sigma from the
 * inliers' median residual), w in [1, WIDE] (measured: bench/README.md).
 */
#define WIDE 1.5

/* w^2, w = 4.5 sigma / t from the inliers of g (st->mask), within [1, WIDE] */
static double wide_factor(struct state *st, const p2_mat3 *g)
{
    double sigma = p2__inlier_sigma(st->cw, &st->sc, g, st->mask, st->n, st->xs, st->xd);
    double w = 4.5 * sigma / sqrt(st->sc.t2);
    w = w < 1.0 ? 1.0 : w > WIDE ? WIDE : w;
    return w * w;
}

/*
 * The robust final fit: iteratively reweighted least squares over every
 * match within IRLS_BAND t of the current model, with the weights of the
 * Cauchy loss rho(r) = c^2/2 log(1 + r^2/c^2), W(r) = rho'(r)/r =
 * 1 / (1 + r^2/c^2), c = IRLS_SCALE t.  The hard inliers (within t) keep
 * the threshold's meaning; the fit weighs every match by how well it
 * agrees, so the heavy-tailed localisation errors that any hard set still
 * holds pull it less, and the near misses that are inliers still count a
 * little (measured against the Gaussian fit: bench/bench_robust_features.py).
 * For a homography the fit is the weighted DLT, each row scaled by 1 / w
 * (its algebraic residual is w times the transfer error, w = (H x)_3), so
 * that at its fixed point it weighs the transfer errors themselves.
 * The reweighting stops when a round moves H (at unit norm, in the
 * conditioned frames, where the points are O(1)) by less than IRLS_STOP c:
 * the images then move by a small fraction of the noise, far below what
 * the fit can resolve, so further rounds change nothing that matters
 * (measured: RMS on bench_robust_opencv's grid unchanged at 3 decimals
 * against a stop at 1e-7, with 1 to 3 fewer weighted fits).
 */
#define IRLS_BAND 3.0
#define IRLS_TUNE 2.385
#define IRLS_MIN 1e-3
#define IRLS_ROUNDS 5
#define IRLS_STOP 2e-3

/* st->mask holds the inliers of g within t (finish's refits leave them) */
static int irls(struct state *st, p2_mat3 *g)
{
    const int m = st->mdl->m;
    const double band2 = IRLS_BAND * IRLS_BAND * st->sc.t2;
    double sigma = p2__inlier_sigma(st->cw, &st->sc, g, st->mask, st->n, st->xs, st->xd);
    double c = IRLS_TUNE * sigma, t = sqrt(st->sc.t2);
    c = c < IRLS_MIN * t ? IRLS_MIN * t : c > t ? t : c;
    const double c2 = c * c, stop2 = IRLS_STOP * IRLS_STOP * c2;
    for (int round = 0; round < IRLS_ROUNDS; round++) {
        double hm[9], k9 = 1.0 / p2__max_abs9(g);
        for (int i = 0; i < 9; i++)
            hm[i] = (&g->m[0][0])[i] * k9;
        size_t k = 0;
        for (size_t i = 0; i < st->n; i++) {
            const double *x = st->xs + 2 * i, *y = st->xd + 2 * i;
            double u = hm[0] * x[0] + hm[1] * x[1] + hm[2];
            double v = hm[3] * x[0] + hm[4] * x[1] + hm[5];
            double w = hm[6] * x[0] + hm[7] * x[1] + hm[8];
            if (!(w > 0.0))
                continue;
            double du = u / w - y[0], dv = v / w - y[1], r2 = du * du + dv * dv;
            if (!(r2 < band2))
                continue;
            double wt = 1.0 / (1.0 + r2 / c2);
            if (st->mdl->projective)
                wt /= w * w;
            memcpy(st->cs + 2 * k, x, 2 * sizeof *x);
            memcpy(st->cd + 2 * k, y, 2 * sizeof *y);
            st->cw[k++] = wt;
        }
        if (k <= (size_t)m)
            return P2_EDEGENERATE;
        if (st->mdl->projective) { /* weights of order 1 for the DLT's rank test */
            double top = 0.0;
            for (size_t i = 0; i < k; i++)
                top = st->cw[i] > top ? st->cw[i] : top;
            for (size_t i = 0; i < k; i++)
                st->cw[i] /= top;
        }
        p2_mat3 f;
        int rc = st->mdl->refit(&f, k, st->cs, st->cd, st->cw);
        if (rc != P2_OK)
            return rc;
        (void)p2__orient(&f, k, st->cs);
        /* the step, H and f at unit norm with their signs */
        double nf = p2__norm(&f.m[0][0], 9), ng = p2__norm(&g->m[0][0], 9), step = 0.0;
        for (int i = 0; i < 9; i++) {
            double d = (&f.m[0][0])[i] / nf - (&g->m[0][0])[i] / ng;
            step += d * d;
        }
        *g = f;
        if (step < stop2)
            break;
    }
    return P2_OK;
}

/*
 * The final model: the refit to all the inliers (the DLT, or the fit),
 * and the inliers of the result, until they no longer change; then the
 * final fit: the robust one (irls above), or for a homography the
 * P2_COST_* refinement after each refit, over the matches within the
 * wider band, until they no longer change again.  The cheap refits settle
 * the inlier set that local optimisation (on a thinned set) left.
 * mask holds the inliers (within t) of *g on return, and their count is
 * returned (0 on failure, with *rc set and *failure the rule).
 */
static size_t finish(struct state *st, p2_mat3 *g, int *rc, int *failure)
{
    const int m = st->mdl->m;
    const int refines = st->mdl->refines && st->set->fit == FIT_ML;
    p2__scorer wide = st->sc;
    size_t count = p2__mark(st->mask, &st->sc, g, st->n, st->xs, st->xd);
    *failure = P2_ROBUST_FAIL_SUPPORT;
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
        /* the first set may be one local optimisation fitted whole (k <=
         * LO_FIT): its model, as the refit would give it again */
        int j = round == 0 && st->memo.cap > 0 && k <= LO_FIT
                    ? memo_find(&st->memo, st->mask, st->n) : -1;
        st->memo.cap = 0; /* mask2 is marked below */
        if (j >= 0 && st->memo.ok[j]) {
            f = st->memo.f[j];
        } else {
            if ((*rc = st->mdl->refit(&f, k, st->cs, st->cd, NULL)) != P2_OK)
                return 0;
            (void)p2__orient(&f, k, st->cs);
        }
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
    if (st->set->fit == FIT_IRLS) {
        p2_mat3 f = *g;
        if (irls(st, &f) == P2_OK)
            *g = f;
    }
    /* the inliers: within t of the result */
    count = p2__mark(st->mask, &st->sc, g, st->n, st->xs, st->xd);
    if (count <= (size_t)m) {
        *rc = P2_EDEGENERATE;
        return 0;
    }
    if (st->mdl->line_rule) {
        size_t k = p2__gather(st->cs, st->cd, st->cw, st->mask, &st->sc, g, st->n, st->xs,
                              st->xd, 0);
        p2__rng r;
        p2__rng_seed(&r, st->set->seed);
        if (p2__on_one_line(&r, k, st->cs, TOL_LINE, 2)) {
            *failure = P2_ROBUST_FAIL_LINE;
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

/* what the search and the final fit found, for the info struct */
struct outcome {
    int iterations, degenerate, stop, flags, failure;
    size_t count;
    double score, rms, threshold;
};

static void put_info(p2_robust_info *info, const struct outcome *o, int lo_runs)
{
    if (!info)
        return;
    info->iterations = o->iterations;
    info->degenerate = o->degenerate;
    info->lo_runs = lo_runs;
    info->stop = o->stop;
    info->inliers = o->count;
    info->score = o->score;
    info->rms = o->rms;
    info->threshold = o->threshold;
    if (info->size >= INFO_SIZE_1_2) {
        info->flags = o->flags;
        info->failure = o->failure;
    }
}

/* a threshold so large that every match in front is an inlier; capped so
 * that t^2 and the scores stay finite (the conditioned points are O(1)) */
#define MAX_THRESHOLD 1e100

static int run(struct state *st, p2_mat3 *h, p2_robust_info *info, unsigned char *inliers,
               const double *src, const double *dst, double threshold)
{
    size_t n = st->n;
    const int m = st->mdl->m, lmeds = st->set->scoring == P2_SCORE_LMEDS;
    p2__sim2 ts, td;
    struct outcome o = {0, 0, 0, 0, 0, 0, NAN, NAN, threshold};
    int rc;
    /* the points of one image all coincide: that image named, no sample drawn */
    if ((rc = p2__sim2_points(&ts, n, src, NULL)) != P2_OK) {
        o.failure = P2_ROBUST_FAIL_COLLINEAR_SRC;
        if (rc == P2_EDEGENERATE)
            put_info(info, &o, 0);
        return rc;
    }
    if ((rc = p2__sim2_points(&td, n, dst, NULL)) != P2_OK) {
        o.failure = P2_ROBUST_FAIL_COLLINEAR_DST;
        if (rc == P2_EDEGENERATE)
            put_info(info, &o, 0);
        return rc;
    }
    if (st->mdl->rigid) /* one scale for both, the smaller: no overflow */
        ts.s = td.s = ts.s < td.s ? ts.s : td.s;
    /* x^ = s (x - c) */
    for (size_t i = 0; i < n; i++) {
        st->xs[2 * i] = ts.s * (src[2 * i] - ts.cx);
        st->xs[2 * i + 1] = ts.s * (src[2 * i + 1] - ts.cy);
        st->xd[2 * i] = td.s * (dst[2 * i] - td.cx);
        st->xd[2 * i + 1] = td.s * (dst[2 * i + 1] - td.cy);
    }
    const double ds = td.s;
    double tc = threshold * ds;
    tc = tc < MAX_THRESHOLD ? tc : MAX_THRESHOLD;
    p2__scorer_init(&st->sc, lmeds ? P2_SCORE_MSAC : st->set->scoring, tc);
    if (st->order)
        prosac_order(st);
    p2__rng_seed(&st->lo_rng, st->set->seed ^ 0x6c6f72616e736163ull);

    o.stop = P2_ROBUST_STOP_MINIMAL;
    p2_mat3 g, out;
    size_t count;
    if (n == (size_t)m) {
        /* no redundancy: the exact model through the sample, all inliers */
        o.failure = st->mdl->minimal(&g, st->xs, st->xd, 1);
        if (o.failure) {
            put_info(info, &o, 0);
            return P2_EDEGENERATE;
        }
        memset(st->mask, 1, n);
        count = n;
        o.flags = P2_ROBUST_MINIMAL;
    } else {
        struct search r;
        search(&r, st);
        o.iterations = r.iterations, o.degenerate = r.degenerate, o.stop = r.stop;
        o.count = r.count;
        if (lmeds && r.count > 0) {
            /* the threshold the median gives, unless one was given */
            if (!(threshold > 0.0)) {
                tc = lmeds_threshold(r.med, n, m);
                o.threshold = tc / ds;
            }
            p2__scorer_init(&st->sc, P2_SCORE_MSAC, tc);
            double cost = p2__score(&r.count, &st->sc, &r.g, n, st->xs, st->xd, INFINITY,
                                    NULL, 0);
            if (r.count > (size_t)m && st->set->lo_iter > 0)
                local_opt(st, &r.g, &cost, &r.count);
            /* the optimised model's median, when lower, sets the threshold
             * (a sample's model is noisier than the fit to its inliers) */
            double med = p2__median_r2(st->cw, &r.g, n, st->xs, st->xd);
            if (!(threshold > 0.0) && med < r.med) {
                tc = lmeds_threshold(med, n, m);
                o.threshold = tc / ds;
                p2__scorer_init(&st->sc, P2_SCORE_MSAC, tc);
                (void)p2__score(&r.count, &st->sc, &r.g, n, st->xs, st->xd, INFINITY, NULL, 0);
            }
        }
        if (r.count <= (size_t)m) {
            o.failure = r.failure;
            put_info(info, &o, st->lo_runs);
            return P2_EDEGENERATE;
        }
        g = r.g;
        count = finish(st, &g, &rc, &o.failure);
        if (rc != P2_OK) {
            o.count = count;
            put_info(info, &o, st->lo_runs);
            return rc;
        }
        o.failure = 0;
    }
    if ((rc = bring_back(&out, &g, &ts, &td)) != P2_OK)
        return rc;
    /* oriented on the inliers, then the natural form's scale (orient.h) */
    if ((rc = p2__natural_scale(&out, n, src, P2_TOL_DEFAULT)) != P2_OK)
        return rc;
    *h = out;
    if (inliers)
        memcpy(inliers, st->mask, n);
    if (info) { /* two passes over the matches, only when asked for */
        o.count = count;
        o.rms = p2__inlier_rms(&st->sc, &g, st->mask, n, st->xs, st->xd) / ds;
        if (lmeds) {
            o.score = sqrt(p2__median_r2(st->cw, &g, n, st->xs, st->xd)) / ds;
        } else {
            size_t c;
            o.score = p2__score(&c, &st->sc, &g, n, st->xs, st->xd, INFINITY, NULL, 0);
        }
        put_info(info, &o, st->lo_runs);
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
    struct settings set;
    int rc = settings_of(&set, n, opt);
    if (rc != P2_OK)
        return rc;
    /* LMedS needs no threshold: 0 takes the one its median gives */
    P2_REQUIRE(isfinite(threshold) &&
               (threshold > 0.0 || (threshold == 0.0 && set.scoring == P2_SCORE_LMEDS)));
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
        struct state st;
        memset(&st, 0, sizeof st);
        st.mdl = mdl, st.set = &set, st.n = n;
        carve(&st, buf);
        rc = run(&st, h, info, inliers, src, dst, threshold);
    }
    if (!work)
        free(buf);
    return rc;
}

#define ENTRY(name, model)                                                                    \
    P2_API int name(p2_mat3 *h, p2_robust_info *info, unsigned char *mask, size_t n,          \
                    const double *src, const double *dst, double threshold,                   \
                    const p2_robust_options *opt, void *work, size_t work_size)               \
    {                                                                                         \
        return robust(&model, h, info, mask, n, src, dst, threshold, opt, work, work_size);   \
    }

ENTRY(p2_homography_robust, p2__robust_homography)
ENTRY(p2_affine_robust, p2__robust_affine)
ENTRY(p2_similarity_robust, p2__robust_similarity)
ENTRY(p2_euclidean_robust, p2__robust_euclidean)
