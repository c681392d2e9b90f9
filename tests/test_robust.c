/* test_robust.c — robust estimation: exact and noisy matches with
 * outliers, degenerate inputs, determinism, invariance and orientation. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "robust_testutil.h"

#define NMAX 2000
/* exact inliers: the DLT's rounding, ~1e-15 relative, times the condition
 * of the conditioned system (< 1e3 for these point sets) */
#define TOL_EXACT 1e-10

static double src[2 * NMAX], dst[2 * NMAX];
static unsigned char truth[NMAX], mask[NMAX];

/* the images of the inliers lie in front: w = (H x)_3 > 0 */
static int oriented(const p2_mat3 *h, size_t n, const double *xy, const unsigned char *m)
{
    for (size_t i = 0; i < n; i++)
        if (m[i] && !(h->m[2][0] * xy[2 * i] + h->m[2][1] * xy[2 * i + 1] + h->m[2][2] > 0))
            return 0;
    return 1;
}

/* exact inliers and a share of gross outliers: H to rounding and the exact mask */
static void exact_case(t_rng *r, size_t n, double ratio, int scoring, unsigned long long seed)
{
    p2_mat3 h = r_homography(r), e;
    size_t in = r_matches(r, &h, n, ratio, 0.0, 20.0, src, dst, truth);
    p2_robust_options o = opts();
    p2_robust_info info = info0();
    o.scoring = scoring;
    o.max_iter = 100000; /* 80 % of 300: as few as 16 % inliers, 10^4 samples */
    o.seed = seed;
    CU_ASSERT_EQUAL_FATAL(p2_homography_robust(&e, &info, mask, n, src, dst, 2.0, &o, NULL, 0),
                          P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
    CU_ASSERT(memcmp(mask, truth, n) == 0);
    CU_ASSERT_EQUAL(info.inliers, in);
    CU_ASSERT(info.rms < 1e-9);
    CU_ASSERT_EQUAL(info.stop, P2_ROBUST_STOP_CONFIDENCE);
    CU_ASSERT(info.threshold == 2.0);
    CU_ASSERT(oriented(&e, n, src, mask));
}

/* exact inliers with 30 %, 50 %, 80 % gross outliers */
static void test_exact_outliers(void)
{
    static const double ratios[] = {0.3, 0.5, 0.8};
    static const int scorings[] = {P2_SCORE_MSAC, P2_SCORE_COUNT, P2_SCORE_MAGSAC};
    t_rng r = {901};
    for (int k = 0; k < 3; k++)
        for (int sc = 0; sc < 3; sc++)
            for (int trial = 0; trial < 5; trial++)
                exact_case(&r, 300, ratios[k], scorings[sc], (unsigned long long)trial);
}

/*
 * sigma = 1 px on the inliers' dst, 50 % outliers: the maximum-likelihood
 * estimate has E|H^ x - H x|^2 averaged over the n_in inliers = 8 sigma^2 /
 * n_in (8 parameters, 2 n_in observations), so over T trials the RMS of
 * the RMS is sigma sqrt(8 / n_in) (1 +- sqrt(2 / (8 T)) / 2, 3.2 % for
 * T = 60): within 10 %.  The threshold 3.5 sigma loses e^-6.1 = 0.2 % of
 * the inliers.
 */
static double noise_ratio(t_rng *r, size_t n, int trials)
{
    double sum = 0;
    for (int trial = 0; trial < trials; trial++) {
        p2_mat3 h = r_homography(r), e;
        size_t in = r_matches(r, &h, n, 0.5, 1.0, 20.0, src, dst, truth);
        p2_robust_options o = opts();
        o.seed = (unsigned long long)trial;
        CU_ASSERT_EQUAL_FATAL(p2_homography_robust(&e, NULL, NULL, n, src, dst, 3.5, &o, NULL, 0),
                              P2_OK);
        double rms = r_rms_to_truth(&e, &h, n, src, truth);
        sum += rms * rms / (8.0 / (double)in);
    }
    return sqrt(sum / trials);
}

static void test_noise_bound(void)
{
    t_rng r = {902};
    double ratio = noise_ratio(&r, 400, 60);
    CU_ASSERT(ratio > 0.9 && ratio < 1.1);
}

/* all inliers on one line: no homography is determined */
static void test_collinear(void)
{
    t_rng r = {903};
    for (int trial = 0; trial < 3; trial++) {
        size_t n = 200;
        p2_mat3 h = r_homography(&r), e, keep;
        r_matches(&r, &h, n, 0.5, 0.0, 20.0, src, dst, truth);
        for (size_t i = 0; i < n; i++)
            if (truth[i]) {
                double t = t_uniform(&r, 0, 1);
                src[2 * i] = 100 + 800 * t;
                src[2 * i + 1] = 200 + 500 * t;
                r_map(dst + 2 * i, &h, src + 2 * i);
            }
        memset(&e, 0x5a, sizeof e);
        keep = e;
        p2_robust_info info = info0();
        T_STATUS(p2_homography_robust(&e, &info, NULL, n, src, dst, 1.0, NULL, NULL, 0),
                 P2_EDEGENERATE);
        T_UNTOUCHED(&e, &keep);
        /* the info says why: no model beyond its sample (a sample with
         * three points of the line is refused, one with two supports
         * nothing more), or the inliers on one line */
        CU_ASSERT(info.failure == P2_ROBUST_FAIL_SUPPORT || info.failure == P2_ROBUST_FAIL_LINE);
        CU_ASSERT(isnan(info.score) && isnan(info.rms));
        CU_ASSERT(info.iterations > 0);
    }
}

/* no match agrees with any other's model */
static void test_all_outliers(void)
{
    t_rng r = {904};
    size_t n = 100;
    for (size_t i = 0; i < 2 * n; i++) {
        src[i] = t_uniform(&r, 0, R_SIZE);
        dst[i] = t_uniform(&r, 0, R_SIZE);
    }
    p2_mat3 e, keep;
    memset(&e, 0x5a, sizeof e);
    keep = e;
    memset(mask, 7, n);
    T_STATUS(p2_homography_robust(&e, NULL, mask, n, src, dst, 0.5, NULL, NULL, 0),
             P2_EDEGENERATE);
    T_STATUS(p2_affine_robust(&e, NULL, mask, n, src, dst, 0.5, NULL, NULL, 0), P2_EDEGENERATE);
    T_STATUS(p2_similarity_robust(&e, NULL, mask, n, src, dst, 0.5, NULL, NULL, 0),
             P2_EDEGENERATE);
    T_UNTOUCHED(&e, &keep);
    for (size_t i = 0; i < n; i++)
        CU_ASSERT_EQUAL(mask[i], 7);
}

/* ---- determinism ------------------------------------------------- */

struct job {
    p2_mat3 h;
    p2_robust_info info;
    unsigned char mask[NMAX];
    int rc;
    size_t n;
};

static void *job_run(void *p)
{
    struct job *j = p;
    p2_robust_options o = opts();
    o.seed = 0x0123456789abcdefull;
    o.scoring = P2_SCORE_MAGSAC;
    j->rc = p2_homography_robust(&j->h, &j->info, j->mask, j->n, src, dst, 3.0, &o, NULL, 0);
    return NULL;
}

/* the same seed gives the same bits, from two threads at once */
static void test_threads(void)
{
    t_rng r = {905};
    size_t n = 1000;
    p2_mat3 h = r_homography(&r);
    r_matches(&r, &h, n, 0.6, 1.0, 20.0, src, dst, truth);
    static struct job a, b, c;
    a.n = b.n = c.n = n;
    memset(&a, 0, offsetof(struct job, n));
    memset(&b, 0xff, offsetof(struct job, n));
    a.info.size = b.info.size = sizeof a.info;
    pthread_t ta, tb;
    CU_ASSERT_EQUAL_FATAL(pthread_create(&ta, NULL, job_run, &a), 0);
    CU_ASSERT_EQUAL_FATAL(pthread_create(&tb, NULL, job_run, &b), 0);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    c.info.size = sizeof c.info;
    job_run(&c);
    CU_ASSERT_EQUAL(a.rc, P2_OK);
    CU_ASSERT_EQUAL(b.rc, P2_OK);
    CU_ASSERT(memcmp(&a.h, &b.h, sizeof a.h) == 0 && memcmp(&a.h, &c.h, sizeof a.h) == 0);
    CU_ASSERT(memcmp(a.mask, b.mask, n) == 0 && memcmp(a.mask, c.mask, n) == 0);
    CU_ASSERT(a.info.iterations == b.info.iterations && a.info.score == b.info.score);
}

/* a workspace of the queried size gives the bits of the library's own */
static void test_workspace(void)
{
    t_rng r = {906};
    size_t n = 500;
    p2_mat3 h = r_homography(&r), e1, e2;
    r_matches(&r, &h, n, 0.5, 1.0, 20.0, src, dst, truth);
    for (int cost = P2_ROBUST_OFF; cost <= P2_COST_GOLD; cost++) {
        p2_robust_options o = opts();
        o.refine = cost;
        o.quality = cost == P2_COST_GOLD ? dst : NULL; /* any finite qualities */
        size_t bytes = 0;
        CU_ASSERT_EQUAL_FATAL(p2_robust_work_size(&bytes, n, &o), P2_OK);
        void *w = malloc(bytes);
        unsigned char m2[NMAX];
        CU_ASSERT_EQUAL(p2_homography_robust(&e1, NULL, mask, n, src, dst, 3, &o, NULL, 0), P2_OK);
        CU_ASSERT_EQUAL(p2_homography_robust(&e2, NULL, m2, n, src, dst, 3, &o, w, bytes), P2_OK);
        CU_ASSERT(memcmp(&e1, &e2, sizeof e1) == 0 && memcmp(mask, m2, n) == 0);
        free(w);
    }
}

/* ---- invariance --------------------------------------------------- */

/*
 * A change of frame x -> a x + b in the first image and x' -> c x' + d in
 * the second (c, a = 10^+-100, |b|, |d| up to 1e8 times the data's size)
 * with the threshold scaled by |c|: the same mask, the RMS scaled by c,
 * and without translations H' = Sd H Ss^-1 to rounding.  (With them, the
 * entries of H' mix sizes 1e11 apart, and undoing the frame in double
 * loses those digits in the check itself: the mask and the RMS say it.)
 */
static void test_frame_change(void)
{
    t_rng r = {907};
    static double s2[2 * NMAX], d2[2 * NMAX];
    static const double scales[] = {1e100, 1e-100, 3.0, 1e-3};
    for (int k = 0; k < 8; k++) {
        size_t n = 300;
        int shift = k >= 4;
        p2_mat3 h = r_homography(&r), e, e2;
        r_matches(&r, &h, n, 0.5, 0.5, 20.0, src, dst, truth);
        double a = scales[k % 4] * t_uniform(&r, 0.5, 2), c = scales[3 - k % 4] * t_uniform(&r, 0.5, 2);
        double t = shift ? 1e8 * R_SIZE : 0.0;
        double bx = t * a * t_uniform(&r, -1, 1), by = t * a * t_uniform(&r, -1, 1);
        double dx = t * c * t_uniform(&r, -1, 1), dy = t * c * t_uniform(&r, -1, 1);
        for (size_t i = 0; i < n; i++) {
            s2[2 * i] = a * src[2 * i] + bx, s2[2 * i + 1] = a * src[2 * i + 1] + by;
            d2[2 * i] = c * dst[2 * i] + dx, d2[2 * i + 1] = c * dst[2 * i + 1] + dy;
        }
        unsigned char m2[NMAX];
        p2_robust_info i1 = info0(), i2 = info0();
        CU_ASSERT_EQUAL_FATAL(p2_homography_robust(&e, &i1, mask, n, src, dst, 2.0, NULL, NULL, 0),
                              P2_OK);
        int rc = p2_homography_robust(&e2, &i2, m2, n, s2, d2, 2.0 * c, NULL, NULL, 0);
        /* 1e11 from the origin no H at unit norm carries the perspective:
         * P2_ERANGE, never a wrong H (p2_homography_dlt(3), Range) */
        if (shift) {
            T_STATUS(rc, P2_ERANGE);
            continue;
        }
        CU_ASSERT_EQUAL_FATAL(rc, P2_OK);
        CU_ASSERT(memcmp(mask, m2, n) == 0);
        CU_ASSERT(oriented(&e2, n, s2, m2));
        /* the shifted inputs themselves hold only 1e11 eps = 1e-5 px */
        CU_ASSERT(fabs(i2.rms / (c * i1.rms) - 1) < (shift ? 1e-4 : 1e-9));
        if (!shift) {
            /* Sd^-1 e2 Ss, Sd = diag(c, c, 1), Ss = diag(a, a, 1) */
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    e2.m[i][j] *= (i < 2 ? 1 / c : 1.0) * (j < 2 ? a : 1.0);
            CU_ASSERT(T_PROJ_DIST_MAT3(&e2, &e) < TOL_EXACT);
        }
    }
}

/*
 * PROSAC: qualities scaled by k > 0 give the same order, hence the same
 * bits; with the inliers ranked first it finds the model within a cap of
 * samples (90 % outliers, 1000 samples) that uniform sampling does not
 * reach (it needs log(1e-3) / log(1 - 0.1^4) = 69074).
 */
static void test_prosac(void)
{
    t_rng r = {908};
    size_t n = 1000;
    static double q1[NMAX], q2[NMAX];
    p2_mat3 h = r_homography(&r), e1, e2, e0;
    r_matches(&r, &h, n, 0.9, 0.0, 20.0, src, dst, truth);
    for (size_t i = 0; i < n; i++) {
        q1[i] = (truth[i] ? 1.0 : 0.0) + t_uniform(&r, 0, 1.5); /* inliers rank higher */
        q2[i] = 1e-200 * q1[i];
    }
    p2_robust_options o = opts();
    o.max_iter = 1000;
    p2_robust_info i1 = info0();
    o.quality = q1;
    CU_ASSERT_EQUAL(p2_homography_robust(&e1, &i1, mask, n, src, dst, 1, &o, NULL, 0), P2_OK);
    o.quality = q2;
    CU_ASSERT_EQUAL(p2_homography_robust(&e2, NULL, NULL, n, src, dst, 1, &o, NULL, 0), P2_OK);
    CU_ASSERT(memcmp(&e1, &e2, sizeof e1) == 0);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e1, &h) < TOL_EXACT);
    CU_ASSERT(memcmp(mask, truth, n) == 0);
    CU_ASSERT_EQUAL(i1.stop, P2_ROBUST_STOP_MAXITER);
    /* the same cap without the order: the model is not found */
    o.quality = NULL;
    int rc = p2_homography_robust(&e0, NULL, mask, n, src, dst, 1, &o, NULL, 0);
    CU_ASSERT(rc == P2_EDEGENERATE || memcmp(mask, truth, n) != 0);
}

/* the iteration cap reached with a model found: P2_OK, and the reason */
static void test_maxiter(void)
{
    t_rng r = {909};
    size_t n = 200;
    p2_mat3 h = r_homography(&r), e;
    r_matches(&r, &h, n, 0.1, 0.0, 20.0, src, dst, truth);
    p2_robust_options o = opts();
    p2_robust_info info = info0();
    o.max_iter = o.min_iter = 3;
    CU_ASSERT_EQUAL(p2_homography_robust(&e, &info, mask, n, src, dst, 1, &o, NULL, 0), P2_OK);
    CU_ASSERT_EQUAL(info.iterations, 3);
    CU_ASSERT_EQUAL(info.stop, P2_ROBUST_STOP_MAXITER);
    CU_ASSERT(memcmp(mask, truth, n) == 0);
}

/* ---- the subgroups ------------------------------------------------- */

static void test_subgroups(void)
{
    t_rng r = {910};
    static const robust_fn fns[] = {p2_affine_robust, p2_similarity_robust,
                                    p2_euclidean_robust};
    for (int f = 0; f < 3; f++)
        for (int trial = 0; trial < 5; trial++) {
            size_t n = 300;
            double th = t_uniform(&r, -3, 3), s = f == 2 ? 1.0 : t_uniform(&r, 0.5, 2);
            p2_mat3 h = {{{s * cos(th), -s * sin(th), t_uniform(&r, -100, 100)},
                          {s * sin(th), s * cos(th), t_uniform(&r, -100, 100)}, {0, 0, 1}}}, e;
            if (f == 0) {
                h.m[0][1] += 0.2 * t_uniform(&r, -1, 1);
                h.m[1][0] += 0.2 * t_uniform(&r, -1, 1);
            }
            r_matches(&r, &h, n, 0.6, 0.0, 20.0, src, dst, truth);
            p2_robust_info info = info0();
            CU_ASSERT_EQUAL_FATAL(fns[f](&e, &info, mask, n, src, dst, 2.0, NULL, NULL, 0), P2_OK);
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
            CU_ASSERT(memcmp(mask, truth, n) == 0);
            CU_ASSERT(e.m[2][0] == 0.0 && e.m[2][1] == 0.0 && e.m[2][2] > 0.0);
        }
}

/*
 * Above 512 inliers local optimisation refits a thinned set, and the final
 * refinement takes the matches within w t, 1 <= w <= 1.5: exact inliers
 * (about 1400 and 1000 of 2000) still give H to rounding and the exact
 * mask, and sigma = 1 px
 * (600 inliers of 1200) the ML bound as in test_noise_bound (T = 60: the
 * RMS of the RMS within 3.2 % of the bound, tested to 10 %).
 */
static void test_large_sets(void)
{
    static const double ratios[] = {0.3, 0.5};
    t_rng r = {906};
    for (int k = 0; k < 2; k++)
        for (int trial = 0; trial < 3; trial++)
            exact_case(&r, 2000, ratios[k], P2_SCORE_MSAC, (unsigned long long)trial);
    double ratio = noise_ratio(&r, 1200, 60);
    CU_ASSERT(ratio > 0.9 && ratio < 1.1);
}

static CU_TestInfo tests[] = {
    {"exact inliers, 30/50/80 % outliers", test_exact_outliers},
    {"sigma = 1 px: RMS at the ML bound", test_noise_bound},
    {"large sets: thinned local refits, wider final fit", test_large_sets},
    {"collinear inliers are degenerate", test_collinear},
    {"all outliers are degenerate", test_all_outliers},
    {"same seed, same bits in 2 threads", test_threads},
    {"caller's workspace", test_workspace},
    {"frame change", test_frame_change},
    {"PROSAC ordering", test_prosac},
    {"iteration cap", test_maxiter},
    {"affine and similarity", test_subgroups},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_robust = {"robust", NULL, NULL, NULL, NULL, tests};
