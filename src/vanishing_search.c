/*
 * vanishing_search.c — up to k dominant vanishing points of a segment set,
 * robustly: sequential MSAC.  For each vanishing point in turn, among the
 * segments not yet labelled: hypotheses from pairs of segments (the meet
 * of their lines, HZ (2.3)), drawn with probability proportional to their
 * lengths; each scored by the truncated quadratic of the segments' ML
 * residual (vanishing.h) weighted by length,
 *     sum_i len_i min(r_i^2 / t^2, 1),
 * a segment that holds the hypothesis between its endpoints counting as an
 * outlier (its line cannot reach its vanishing point); the samples stop by
 * the confidence rule of RANSAC (HZ §4.7.1, (4.18)) on the length-weighted
 * inlier share.  The best is refitted by p2_vanishing_point_fit on its
 * inliers (weighted by length: a detector's line is the finer the longer),
 * which are marked again, three times at most; then once more on the
 * inliers grouped by line (group_lines); it is kept when it has
 * min_support inliers, and its segments take its label.
 *
 * The models are points, not maps between matches, so the search does not
 * run on the robust driver's table (robust.h); it uses the driver's seeded
 * generator, so the same seed gives the same result on every machine.
 * Everything happens in the conditioned frame of the endpoints: the answer
 * is the same in every frame, the threshold scaled with the data.
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "condition.h"
#include "robust.h" /* p2__rng */
#include "vanishing.h"

#define DEFAULT_MAX_ITER 2000
#define MAX_MAX_ITER 1000000
#define DEFAULT_MIN_SUPPORT 5
#define DEFAULT_CONFIDENCE 0.999
#define REFIT_ROUNDS 3
/* two lines whose unit meet is below this are one line: no hypothesis */
#define TOL_MEET P2_TOL_CLASSIFY

#define VP_OPTIONS_SIZE (offsetof(p2_vp_options, seed) + sizeof(unsigned long long))

struct keyed { double key; size_t i; };

struct search {
    size_t n;
    const double *segments;  /* the data */
    p2__seg *s;              /* conditioned */
    double *len, *cum, *gw;  /* lengths, cumulative lengths of the pool, */
                             /* the gathered inliers' lengths            */
    size_t *pool;            /* the unlabelled segments */
    size_t *idx;             /* the gathered inliers' indices */
    struct keyed *keys;      /* the inliers by their line through the point */
    double *gather;          /* inliers' segments for the refit, 4 per segment */
    int *lab;
    size_t np;
    double t2, total;
    p2__rng rng;
};

/* a pool segment, with probability proportional to its length */
static size_t draw(struct search *q)
{
    double u = (double)p2__rng_below(&q->rng, (size_t)1 << 53) * 0x1p-53 * q->total;
    size_t lo = 0, hi = q->np - 1;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (q->cum[mid] > u)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

/* the length-weighted MSAC score of v over the pool, stopped above bound;
 * *in the inliers' length */
static double score(const struct search *q, const double v[3], double bound, double *in)
{
    double sum = 0.0, w_in = 0.0;
    for (size_t k = 0; k < q->np && sum <= bound; k++) {
        size_t i = q->pool[k];
        double r = p2__seg_residual(q->s + i, v, NULL), e = r * r / q->t2;
        if (e < 1.0 && !p2__seg_contains(q->s + i, v)) {
            sum += q->len[i] * e;
            w_in += q->len[i];
        } else {
            sum += q->len[i];
        }
    }
    *in = w_in;
    return sum;
}

/* the pool's inliers of v: their count, their data segments gathered */
static size_t inliers(struct search *q, const double v[3], int mark)
{
    size_t m = 0;
    for (size_t k = 0; k < q->np; k++) {
        size_t i = q->pool[k];
        double r = p2__seg_residual(q->s + i, v, NULL);
        if (r * r < q->t2 && !p2__seg_contains(q->s + i, v)) {
            memcpy(q->gather + 4 * m, q->segments + 4 * i, 4 * sizeof(double));
            q->gw[m] = q->len[i];
            q->idx[m] = i;
            m++;
            if (mark >= 0)
                q->lab[i] = mark;
        }
    }
    return m;
}

static int samples_needed(double share, double p, int cap)
{
    double good = share * share;
    if (good >= 1.0)
        return 1;
    if (good <= 0.0)
        return cap;
    double k = log1p(-p) / log1p(-good);
    return k < (double)cap ? (int)ceil(k) : cap;
}

/* the best hypothesis over the pool, in v (conditioned); 0 if none */
static int hypothesis(struct search *q, double v[3], int max_iter, double confidence)
{
    double best = INFINITY;
    int found = 0, needed = max_iter;
    for (int it = 0; it < needed; it++) {
        size_t a = q->pool[draw(q)], b = q->pool[draw(q)];
        if (a == b)
            continue;
        double c[3];
        p2__cross3(c, q->s[a].g, q->s[b].g);
        double la = p2__norm3(q->s[a].g), lb = p2__norm3(q->s[b].g);
        if (!(p2__norm3(c) > TOL_MEET * la * lb))
            continue; /* one line */
        p2__unit3(c, c);
        if (p2__seg_contains(q->s + a, c) || p2__seg_contains(q->s + b, c))
            continue;
        double w_in;
        double sc = score(q, c, best, &w_in);
        if (sc < best) {
            best = sc;
            memcpy(v, c, sizeof c);
            found = 1;
            int k = samples_needed(w_in / q->total, confidence, max_iter);
            needed = k < needed ? k : needed;
        }
    }
    return found;
}

static int by_key(const void *pa, const void *pb)
{
    const struct keyed *a = pa, *b = pb;
    if (a->key != b->key)
        return a->key < b->key ? -1 : 1;
    return (a->i > b->i) - (a->i < b->i);
}

/* the line through v and the midpoint of segment s, |l12| = 1 */
static void line_through(double l[3], const p2__seg *s, const double v[3])
{
    const double m[3] = {0.5 * (s->x1[0] + s->x2[0]), 0.5 * (s->x1[1] + s->x2[1]), 1.0};
    p2__cross3(l, m, v);
    double k = hypot(l[0], l[1]);
    for (int j = 0; j < 3; j++)
        l[j] /= k;
}

/*
 * The m gathered inliers of v grouped by line: the pieces of one edge
 * (segments whose endpoints lie within the threshold of the line through v
 * and another's midpoint, next to it in the pencil of lines through v) are
 * one line, the total-least-squares line of all their endpoints, whose
 * extreme projections make one segment, of the group's total length as
 * its weight.  A detector's pieces of an edge cut at junctions are tilted
 * about their midpoints by the junctions, alternately; their union is not.
 * The groups go to the gather area; returns their count.
 */
static size_t group_lines(struct search *q, const double v[3], size_t m, const p2__sim2 *t)
{
    double b[2][3];
    p2__tangent_basis(b, v);
    for (size_t k = 0; k < m; k++) {
        double l[3];
        line_through(l, q->s + q->idx[k], v);
        double a = atan2(p2__dot3(l, b[1]), p2__dot3(l, b[0]));
        q->keys[k].key = a < 0.0 ? a + P2_PI : a >= P2_PI ? a - P2_PI : a;
        q->keys[k].i = q->idx[k];
    }
    qsort(q->keys, m, sizeof *q->keys, by_key);
    const double tc = sqrt(q->t2);
    size_t ng = 0;
    for (size_t k = 0; k < m;) {
        double l[3];
        line_through(l, q->s + q->keys[k].i, v);
        size_t e = k + 1;
        for (; e < m; e++) {
            const p2__seg *s = q->s + q->keys[e].i;
            if (!(fabs(l[0] * s->x1[0] + l[1] * s->x1[1] + l[2]) < tc
                  && fabs(l[0] * s->x2[0] + l[1] * s->x2[1] + l[2]) < tc))
                break;
        }
        /* the endpoints of keys k .. e: centroid, scatter, major axis */
        double cx = 0.0, cy = 0.0, w = 0.0;
        for (size_t j = k; j < e; j++) {
            const p2__seg *s = q->s + q->keys[j].i;
            cx += s->x1[0] + s->x2[0];
            cy += s->x1[1] + s->x2[1];
            w += q->len[q->keys[j].i];
        }
        cx /= (double)(2 * (e - k)), cy /= (double)(2 * (e - k));
        double sxx = 0.0, sxy = 0.0, syy = 0.0;
        for (size_t j = k; j < e; j++) {
            const p2__seg *s = q->s + q->keys[j].i;
            const double *x[2] = {s->x1, s->x2};
            for (int c = 0; c < 2; c++) {
                double dx = x[c][0] - cx, dy = x[c][1] - cy;
                sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
            }
        }
        double th = 0.5 * atan2(2.0 * sxy, sxx - syy), ux = cos(th), uy = sin(th);
        double lo = INFINITY, hi = -INFINITY;
        for (size_t j = k; j < e; j++) {
            const p2__seg *s = q->s + q->keys[j].i;
            const double *x[2] = {s->x1, s->x2};
            for (int c = 0; c < 2; c++) {
                double u = (x[c][0] - cx) * ux + (x[c][1] - cy) * uy;
                lo = fmin(lo, u), hi = fmax(hi, u);
            }
        }
        /* back to the data's frame: x / s + c */
        double *g = q->gather + 4 * ng;
        g[0] = (cx + lo * ux) / t->s + t->cx, g[1] = (cy + lo * uy) / t->s + t->cy;
        g[2] = (cx + hi * ux) / t->s + t->cx, g[3] = (cy + hi * uy) / t->s + t->cy;
        q->gw[ng++] = w;
        k = e;
    }
    return ng;
}

P2_API int p2_vanishing_points(size_t *count, p2_vec3 vps[8], int *labels, size_t n,
                               const double *segments, size_t max_vps, double threshold,
                               const p2_vp_options *opt)
{
    P2_REQUIRE(count && vps && segments && n >= 2);
    P2_REQUIRE(max_vps >= 1 && max_vps <= P2_VP_MAX);
    P2_REQUIRE(isfinite(threshold) && threshold > 0.0);
    int max_iter = DEFAULT_MAX_ITER, min_support = DEFAULT_MIN_SUPPORT;
    double confidence = DEFAULT_CONFIDENCE;
    uint64_t seed = 0;
    if (opt) {
        P2_REQUIRE(opt->size >= VP_OPTIONS_SIZE);
        P2_REQUIRE(opt->max_iter >= 0 && opt->max_iter <= MAX_MAX_ITER);
        P2_REQUIRE(opt->min_support == 0 || opt->min_support >= 2);
        P2_REQUIRE(opt->confidence == 0.0 || (opt->confidence > 0.0 && opt->confidence < 1.0));
        if (opt->max_iter > 0)
            max_iter = opt->max_iter;
        if (opt->min_support > 0)
            min_support = opt->min_support;
        if (opt->confidence > 0.0)
            confidence = opt->confidence;
        seed = (uint64_t)opt->seed;
    }
    const size_t per = sizeof(p2__seg) + 7 * sizeof(double) + 2 * sizeof(size_t)
                       + sizeof(struct keyed) + sizeof(int);
    P2_REQUIRE(n <= SIZE_MAX / per);
    struct search q;
    memset(&q, 0, sizeof q);
    q.n = n;
    q.segments = segments;
    char *buf = malloc(n * per);
    if (!buf)
        return P2_ENOMEM;
    q.s = (p2__seg *)(void *)buf;
    q.len = (double *)(void *)(q.s + n);
    q.cum = q.len + n;
    q.gw = q.cum + n;
    q.gather = q.gw + n;
    q.pool = (size_t *)(void *)(q.gather + 4 * n);
    q.idx = q.pool + n;
    q.keys = (struct keyed *)(void *)(q.idx + n);
    q.lab = (int *)(void *)(q.keys + n);
    p2__sim2 t;
    int rc = P2_ENONFINITE;
    if (!p2__finite_array(segments, 4 * n))
        goto out;
    rc = p2__segs_condition(q.s, &t, n, segments);
    if (rc != P2_OK)
        goto out;
    double tc = threshold * t.s;
    q.t2 = tc * tc;
    if (!(q.t2 > 0.0) || !isfinite(q.t2)) {
        rc = P2_ERANGE; /* the threshold leaves a double's range in the data's frame */
        goto out;
    }
    for (size_t i = 0; i < n; i++) {
        q.len[i] = hypot(q.s[i].g[0], q.s[i].g[1]);
        q.lab[i] = -1;
    }
    p2__rng_seed(&q.rng, seed);
    p2_vec3 found[P2_VP_MAX];
    size_t k = 0;
    for (; k < max_vps; k++) {
        q.np = 0;
        q.total = 0.0;
        for (size_t i = 0; i < n; i++)
            if (q.lab[i] < 0 && q.len[i] > 0.0) {
                q.pool[q.np] = i;
                q.total += q.len[i];
                q.cum[q.np++] = q.total;
            }
        if (q.np < (size_t)min_support || q.np < 2)
            break;
        double v[3];
        if (!hypothesis(&q, v, max_iter, confidence))
            break;
        /* the ML refit on the inliers, which are marked again, until they
         * stop changing; a refit that loses half of them is refused (the
         * inliers of a bad hypothesis) */
        size_t m = inliers(&q, v, -1);
        for (int round = 0; round < REFIT_ROUNDS && m >= 2; round++) {
            p2_vec3 fit;
            if (p2_vanishing_point_fit(&fit, NULL, NULL, m, q.gather, q.gw, P2_TOL_DEFAULT) != P2_OK)
                break;
            double vc[3];
            p2__vp_to_frame(vc, fit.v, &t);
            size_t m2 = inliers(&q, vc, -1);
            if (2 * m2 < m)
                break;
            memcpy(v, vc, sizeof vc);
            if (m2 == m)
                break;
            m = m2;
        }
        /* the pieces of one edge as one line, fitted once more */
        m = inliers(&q, v, -1);
        size_t ng = m >= 2 ? group_lines(&q, v, m, &t) : 0;
        p2_vec3 fit;
        if (ng >= 2 && p2_vanishing_point_fit(&fit, NULL, NULL, ng, q.gather, q.gw, P2_TOL_DEFAULT) == P2_OK) {
            double vc[3];
            p2__vp_to_frame(vc, fit.v, &t);
            if (2 * inliers(&q, vc, -1) >= m)
                memcpy(v, vc, sizeof vc);
        }
        m = inliers(&q, v, -1);
        if (m < (size_t)min_support)
            break;
        inliers(&q, v, (int)k);
        p2__vp_from_frame(found[k].v, v, &t);
        if (p2__is_zero(found[k].v, 3)) {
            rc = P2_ERANGE;
            goto out;
        }
    }
    for (size_t j = 0; j < k; j++)
        vps[j] = found[j];
    *count = k;
    if (labels)
        memcpy(labels, q.lab, n * sizeof *labels);
    rc = P2_OK;
out:
    free(buf);
    return rc;
}
