/* test_robust_geometry.c — what the geometry allows, the robust estimators
 * accept: small and minimal n, samples refused by their own shape (not by
 * the threshold), the maximum consensus on hard data, very high outlier
 * shares with the defaults, LMedS, and the info that says why a set of
 * matches was refused. */
#include <stdlib.h>
#include <string.h>

#include "robust_testutil.h"

#define NMAX 3000
/* exact data: the solve's rounding, ~1e-15 relative, times the condition
 * of these small point sets (< 1e4) */
#define TOL_EXACT 1e-10

static double src[2 * NMAX], dst[2 * NMAX];
static unsigned char truth[NMAX], mask[NMAX];

static void map_all(const p2_mat3 *h, size_t n)
{
    for (size_t i = 0; i < n; i++)
        r_map(dst + 2 * i, h, src + 2 * i);
}

/* ---- small n ------------------------------------------------------- */

/* six exact matches, three of them nearly collinear (2 px off the line of
 * two others, at threshold 3): the geometry determines H */
static void test_six_matches(void)
{
    static const double s6[12] = {0, 0, 100, 0, 50, 2, 0, 100, 100, 100, 30, 75};
    p2_mat3 h = {{{1.1, 0.05, 10}, {-0.04, 0.95, 20}, {1e-4, 2e-4, 1}}}, e;
    memcpy(src, s6, sizeof s6);
    map_all(&h, 6);
    static const double thresholds[] = {1.0, 3.0, 10.0};
    for (int k = 0; k < 3; k++) {
        p2_robust_info info = info0();
        memset(mask, 7, 6);
        CU_ASSERT_EQUAL_FATAL(
            p2_homography_robust(&e, &info, mask, 6, src, dst, thresholds[k], NULL, NULL, 0),
            P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
        CU_ASSERT_EQUAL(info.inliers, 6);
        for (int i = 0; i < 6; i++)
            CU_ASSERT_EQUAL(mask[i], 1);
        CU_ASSERT_EQUAL(info.flags, 0);
        CU_ASSERT_EQUAL(info.failure, P2_ROBUST_FAIL_NONE);
    }
}

/* the 4 exact corners of a square under an affinity: 3-point samples,
 * each supported by the fourth corner */
static void test_square_affine(void)
{
    static const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    p2_mat3 a = {{{2, 0.5, 3}, {-0.25, 1.5, 4}, {0, 0, 1}}}, e;
    memcpy(src, sq, sizeof sq);
    map_all(&a, 4);
    p2_robust_info info = info0();
    CU_ASSERT_EQUAL_FATAL(p2_affine_robust(&e, &info, mask, 4, src, dst, 0.1, NULL, NULL, 0),
                          P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &a) < TOL_EXACT);
    CU_ASSERT_EQUAL(info.inliers, 4);
    CU_ASSERT_EQUAL(info.flags, 0);
}

/*
 * OpenCV's accuracy setting for N = 4, 5, 6: random points in a 100-pixel
 * square, a random H, exact images, threshold 3: H to rounding, all inliers
 * (N = 4 the minimal sample, flagged).
 */
static void test_small_n(void)
{
    t_rng r = {1901};
    for (size_t n = 4; n <= 6; n++)
        for (int trial = 0; trial < 50; trial++) {
            p2_mat3 h = r_homography(&r), e;
            for (size_t i = 0; i < 2 * n; i++)
                src[i] = t_uniform(&r, 0, 100);
            map_all(&h, n);
            p2_robust_info info = info0();
            p2_robust_options o = opts();
            o.seed = (unsigned long long)trial;
            int rc = p2_homography_robust(&e, &info, mask, n, src, dst, 3.0, &o, NULL, 0);
            /* a random quadruple is degenerate only when three points are
             * collinear or it folds: far from these draws, so any
             * refusal is a failure */
            CU_ASSERT_EQUAL(rc, P2_OK);
            if (rc != P2_OK)
                continue;
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
            CU_ASSERT_EQUAL(info.inliers, n);
            CU_ASSERT_EQUAL(info.flags, n == 4 ? P2_ROBUST_MINIMAL : 0);
            CU_ASSERT_EQUAL(info.stop,
                            n == 4 ? P2_ROBUST_STOP_MINIMAL : P2_ROBUST_STOP_CONFIDENCE);
        }
}

/* n = the minimal sample of each model: the exact model, all inliers, the flag */
static void test_minimal(void)
{
    t_rng r = {1902};
    static const robust_fn fns[] = {p2_homography_robust, p2_affine_robust,
                                    p2_similarity_robust, p2_euclidean_robust};
    static const size_t ms[] = {4, 3, 2, 2};
    for (int f = 0; f < 4; f++)
        for (int trial = 0; trial < 10; trial++) {
            double th = t_uniform(&r, -3, 3), s = f == 3 ? 1.0 : t_uniform(&r, 0.5, 2);
            p2_mat3 h = {{{s * cos(th), -s * sin(th), t_uniform(&r, -100, 100)},
                          {s * sin(th), s * cos(th), t_uniform(&r, -100, 100)}, {0, 0, 1}}}, e;
            if (f <= 1)
                h.m[0][1] += 0.2, h.m[1][0] -= 0.1;
            if (f == 0)
                h.m[2][0] = 1e-4, h.m[2][1] = -2e-4;
            size_t m = ms[f];
            for (size_t i = 0; i < 2 * m; i++)
                src[i] = t_uniform(&r, 0, 1000);
            map_all(&h, m);
            p2_robust_info info = info0();
            memset(mask, 0, m);
            CU_ASSERT_EQUAL_FATAL(fns[f](&e, &info, mask, m, src, dst, 1.0, NULL, NULL, 0),
                                  P2_OK);
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
            CU_ASSERT_EQUAL(info.flags, P2_ROBUST_MINIMAL);
            CU_ASSERT_EQUAL(info.stop, P2_ROBUST_STOP_MINIMAL);
            CU_ASSERT_EQUAL(info.inliers, m);
            CU_ASSERT_EQUAL(info.iterations, 0);
            CU_ASSERT(info.rms < 1e-9);
            for (size_t i = 0; i < m; i++)
                CU_ASSERT_EQUAL(mask[i], 1);
        }
}

/* three collinear points among four: P2_EDEGENERATE, the image named */
static void test_minimal_collinear(void)
{
    static const double line4[8] = {0, 0, 1, 1, 3, 3, 0, 5};
    static const double good4[8] = {0, 0, 10, 0, 10, 10, 0, 10};
    p2_mat3 e, keep;
    memset(&e, 0x5a, sizeof e);
    keep = e;
    p2_robust_info info = info0();
    memcpy(src, line4, sizeof line4);
    memcpy(dst, good4, sizeof good4);
    memset(mask, 7, 4);
    T_STATUS(p2_homography_robust(&e, &info, mask, 4, src, dst, 1.0, NULL, NULL, 0),
             P2_EDEGENERATE);
    T_UNTOUCHED(&e, &keep);
    CU_ASSERT_EQUAL(mask[0], 7);
    CU_ASSERT_EQUAL(info.failure, P2_ROBUST_FAIL_COLLINEAR_SRC);
    memcpy(src, good4, sizeof good4);
    memcpy(dst, line4, sizeof line4);
    info = info0();
    T_STATUS(p2_homography_robust(&e, &info, mask, 4, src, dst, 1.0, NULL, NULL, 0),
             P2_EDEGENERATE);
    CU_ASSERT_EQUAL(info.failure, P2_ROBUST_FAIL_COLLINEAR_DST);
    /* three collinear of an affinity's three; two coincident of a similarity's two */
    info = info0();
    memcpy(src, line4, sizeof line4);
    T_STATUS(p2_affine_robust(&e, &info, mask, 3, src, good4, 1.0, NULL, NULL, 0),
             P2_EDEGENERATE);
    CU_ASSERT_EQUAL(info.failure, P2_ROBUST_FAIL_COLLINEAR_SRC);
    static const double two[4] = {5, 5, 5, 5};
    info = info0();
    T_STATUS(p2_similarity_robust(&e, &info, mask, 2, good4, two, 1.0, NULL, NULL, 0),
             P2_EDEGENERATE);
    CU_ASSERT_EQUAL(info.failure, P2_ROBUST_FAIL_COLLINEAR_DST);
    /* a quadrilateral folded: one point mapped behind the camera */
    static const double fold[8] = {0, 0, 10, 0, 0, 10, 10, 10};
    info = info0();
    T_STATUS(p2_homography_robust(&e, &info, mask, 4, good4, fold, 1.0, NULL, NULL, 0),
             P2_EDEGENERATE);
    CU_ASSERT_EQUAL(info.failure, P2_ROBUST_FAIL_FOLDED);
    T_UNTOUCHED(&e, &keep);
}

/* n = 5 with one gross outlier: no model is supported beyond its sample */
static void test_five_one_outlier(void)
{
    t_rng r = {1903};
    p2_mat3 h = r_homography(&r), e;
    for (size_t i = 0; i < 10; i++)
        src[i] = t_uniform(&r, 0, 1000);
    map_all(&h, 5);
    dst[8] += 200;
    p2_robust_info info = info0();
    T_STATUS(p2_homography_robust(&e, &info, mask, 5, src, dst, 1.0, NULL, NULL, 0),
             P2_EDEGENERATE);
    CU_ASSERT_EQUAL(info.failure, P2_ROBUST_FAIL_SUPPORT);
    CU_ASSERT_EQUAL(info.inliers, 4);
    CU_ASSERT(info.iterations > 0);
}

/*
 * The inliers on one line with noise (sigma 0.3 px over 800 px), and gross
 * outliers: a sample of three nearly collinear inliers and one outlier
 * fits the line's matches and nothing off it.  The line rule, relative to
 * the inliers' extent, refuses it; with a few true inliers off the line the
 * same data give H.
 */
static void test_noisy_line(void)
{
    t_rng r = {1904};
    for (int off = 0; off <= 1; off++)
        for (int trial = 0; trial < 3; trial++) {
            size_t n = 200;
            p2_mat3 h = r_homography(&r), e;
            r_matches(&r, &h, n, 0.5, 0.0, 30.0, src, dst, truth);
            size_t k = 0;
            for (size_t i = 0; i < n; i++)
                if (truth[i]) {
                    if (!off || k++ % 10) { /* one in ten off the line */
                        double t = t_uniform(&r, 0, 1);
                        src[2 * i] = 100 + 800 * t;
                        src[2 * i + 1] = 200 + 500 * t;
                    }
                    r_map(dst + 2 * i, &h, src + 2 * i);
                    dst[2 * i] += 0.3 * t_normal(&r);
                    dst[2 * i + 1] += 0.3 * t_normal(&r);
                }
            p2_robust_info info = info0();
            p2_robust_options o = opts();
            o.seed = (unsigned long long)trial;
            int rc = p2_homography_robust(&e, &info, mask, n, src, dst, 1.5, &o, NULL, 0);
            if (!off) {
                T_STATUS(rc, P2_EDEGENERATE);
                CU_ASSERT(info.failure == P2_ROBUST_FAIL_LINE ||
                          info.failure == P2_ROBUST_FAIL_SUPPORT);
            } else {
                T_STATUS(rc, P2_OK);
                if (rc == P2_OK)
                    CU_ASSERT(r_rms_to_truth(&e, &h, n, src, truth) < 1.0);
            }
        }
}

/* ---- maximum consensus --------------------------------------------- */

/*
 * Data like OpenCV's EKcase: 29 matches in unit coordinates, threshold
 * 0.01; 9 inliers in a 0.1 x 0.35 strip and 1 far from it (noise 0.001),
 * 19 outliers spread over a 20-unit square, at least 1 (100 thresholds)
 * from the true images, as the real data's are hundreds of thresholds
 * off.  A model from the strip misses the far inlier by up to a hundred
 * thresholds; only a sample holding it, or local optimisation widening
 * its band that far, reaches it.
 */
static void ekcase(t_rng *r)
{
    const p2_mat3 h = {{{0.9, 0.1, 0.05}, {-0.05, 1.05, -0.02}, {0.3, -0.2, 1.0}}};
    for (size_t i = 0; i < 29; i++) {
        double *x = src + 2 * i, *y = dst + 2 * i;
        if (i < 9) {
            x[0] = 0.3 + 0.1 * t_uniform(r, 0, 1);
            x[1] = 0.2 + 0.35 * t_uniform(r, 0, 1);
        } else if (i == 9) {
            x[0] = 0.9;
            x[1] = -0.4;
        } else {
            x[0] = t_uniform(r, -1, 1);
            x[1] = t_uniform(r, -1, 1);
        }
        r_map(y, &h, x);
        if (i < 10) {
            y[0] += 0.001 * t_normal(r);
            y[1] += 0.001 * t_normal(r);
        } else {
            double e[2] = {y[0], y[1]};
            do {
                y[0] = t_uniform(r, -10, 10);
                y[1] = t_uniform(r, -10, 10);
            } while (hypot(y[0] - e[0], y[1] - e[1]) < 1.0);
        }
    }
}

/* the largest support, within t, of the model of any 4 of the n matches:
 * the maximum consensus a sampler can reach, by exhaustion */
static size_t max_consensus(size_t n, double t)
{
    size_t best = 0;
    for (size_t a = 0; a < n; a++)
        for (size_t b = a + 1; b < n; b++)
            for (size_t c = b + 1; c < n; c++)
                for (size_t d = c + 1; d < n; d++) {
                    size_t q[4] = {a, b, c, d};
                    double s4[8], d4[8];
                    for (int k = 0; k < 4; k++) {
                        memcpy(s4 + 2 * k, src + 2 * q[k], 2 * sizeof *s4);
                        memcpy(d4 + 2 * k, dst + 2 * q[k], 2 * sizeof *d4);
                    }
                    p2_mat3 g;
                    if (p2_homography_4pt(&g, s4, d4, 1e-7) != P2_OK)
                        continue;
                    size_t k = 0;
                    for (size_t i = 0; i < n; i++) {
                        double y[2];
                        double w = g.m[2][0] * src[2 * i] + g.m[2][1] * src[2 * i + 1] + g.m[2][2];
                        if (w == 0.0)
                            continue;
                        r_map(y, &g, src + 2 * i);
                        k += hypot(y[0] - dst[2 * i], y[1] - dst[2 * i + 1]) < t;
                    }
                    best = k > best ? k : best;
                }
    return best;
}

/* 4 such data sets, 25 seeds each: the maximum consensus (by exhaustion)
 * with the defaults on at least 99 of the 100 runs.  A data set where an
 * outlier joins some model's consensus (11) is drawn again: its maximum
 * consensus is its 10 inliers. */
static void test_ekcase(void)
{
    t_rng r = {1905};
    int found = 0;
    for (int set = 0; set < 4; set++) {
        size_t best;
        do
            ekcase(&r);
        while ((best = max_consensus(29, 0.01)) != 10);
        for (unsigned long long seed = 0; seed < 25; seed++) {
            p2_robust_options o = opts();
            p2_robust_info info = info0();
            p2_mat3 e;
            o.seed = seed;
            int rc = p2_homography_robust(&e, &info, mask, 29, src, dst, 0.01, &o, NULL, 0);
            found += rc == P2_OK && info.inliers >= best;
        }
    }
    CU_ASSERT(found >= 99);
}

/*
 * Real-like matches with 92-95 % outliers, solved with the defaults:
 * 1500 matches, 75-120 inliers with sigma 0.7 px; of the outliers, as in
 * real matches (repeated texture, a keypoint's neighbour), half are near
 * misses 5-40 px from the true image and half uniform.  The result within
 * 2 px of the truth at the inliers.  (With uniform outliers alone, 95 %
 * needs 1.1e6 samples for the 0.999 confidence, beyond the default cap:
 * info.stop then says so.)
 */
static void test_high_outliers(void)
{
    t_rng r = {1906};
    static const double ratios[] = {0.92, 0.94, 0.95};
    for (int k = 0; k < 3; k++)
        for (int trial = 0; trial < 2; trial++) {
            size_t n = 1500;
            p2_mat3 h = r_homography(&r), e;
            r_matches(&r, &h, n, ratios[k], 0.7, 5.0, src, dst, truth);
            for (size_t i = 0; i < n; i++)
                if (!truth[i] && t_uniform(&r, 0, 1) < 0.5) {
                    double a = t_uniform(&r, 0, 6.283185307179586), d = t_uniform(&r, 5, 40);
                    r_map(dst + 2 * i, &h, src + 2 * i);
                    dst[2 * i] += d * cos(a);
                    dst[2 * i + 1] += d * sin(a);
                }
            p2_robust_options o = opts();
            p2_robust_info info = info0();
            o.seed = (unsigned long long)trial;
            int rc = p2_homography_robust(&e, &info, mask, n, src, dst, 3.0, &o, NULL, 0);
            CU_ASSERT_EQUAL(rc, P2_OK);
            if (rc != P2_OK)
                continue;
            CU_ASSERT(r_rms_to_truth(&e, &h, n, src, truth) < 2.0);
        }
}

/* ---- LMedS --------------------------------------------------------- */

/* 30 % outliers, sigma 1 px, no threshold: the threshold the median gives
 * (3.03 sigma, within 25 %), the fit near the ML bound */
static void test_lmeds(void)
{
    t_rng r = {1907};
    for (int trial = 0; trial < 3; trial++) {
        size_t n = 400;
        p2_mat3 h = r_homography(&r), e;
        r_matches(&r, &h, n, 0.3, 1.0, 20.0, src, dst, truth);
        p2_robust_options o = opts();
        p2_robust_info info = info0();
        o.scoring = P2_SCORE_LMEDS;
        o.seed = (unsigned long long)trial;
        T_STATUS(p2_homography_robust(&e, &info, mask, n, src, dst, 0.0, &o, NULL, 0), P2_OK);
        /* 3.03 sigma from the median of all: with 30 % outliers it is the
         * inliers' 71 % quantile, 1.57 sigma, not their median, 1.18 sigma */
        CU_ASSERT(info.threshold > 0.75 * 3.03 && info.threshold < 1.5 * 3.03);
        /* the median r of the inliers: sigma sqrt(2 ln 2), about 1.18 px,
         * raised by the outliers' share above the median */
        CU_ASSERT(info.score > 1.0 && info.score < 2.0);
        CU_ASSERT(r_rms_to_truth(&e, &h, n, src, truth) < 0.5);
    }
    /* exact inliers: H to rounding */
    p2_mat3 h = r_homography(&r), e;
    r_matches(&r, &h, 300, 0.4, 0.0, 20.0, src, dst, truth);
    p2_robust_options o = opts();
    o.scoring = P2_SCORE_LMEDS;
    T_STATUS(p2_homography_robust(&e, NULL, mask, 300, src, dst, 0.0, &o, NULL, 0), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
    CU_ASSERT(memcmp(mask, truth, 300) == 0);
    /* a threshold of 0 is LMedS's alone */
    o.scoring = P2_SCORE_MSAC;
    T_STATUS(p2_homography_robust(&e, NULL, mask, 300, src, dst, 0.0, &o, NULL, 0), P2_EINVAL);
}

/* ---- the robust final fit ----------------------------------------- */

/*
 * sigma = 1 px and 20 % of the inliers with a heavy tail (sigma 3 px): the
 * reweighted fit over the wider band is closer to the truth than the
 * Gaussian fit of the hard inliers, on average over the trials.
 */
static void test_irls_heavy_tail(void)
{
    t_rng r = {1908};
    double robust = 0.0, gauss = 0.0;
    for (int trial = 0; trial < 20; trial++) {
        size_t n = 600;
        p2_mat3 h = r_homography(&r), e;
        r_matches(&r, &h, n, 0.4, 1.0, 20.0, src, dst, truth);
        for (size_t i = 0; i < n; i++)
            if (truth[i] && t_uniform(&r, 0, 1) < 0.2) {
                dst[2 * i] += 3.0 * t_normal(&r);
                dst[2 * i + 1] += 3.0 * t_normal(&r);
            }
        p2_robust_options o = opts();
        o.seed = (unsigned long long)trial;
        T_STATUS(p2_homography_robust(&e, NULL, NULL, n, src, dst, 3.0, &o, NULL, 0), P2_OK);
        robust += r_rms_to_truth(&e, &h, n, src, truth);
        o.refine = P2_COST_TRANSFER;
        T_STATUS(p2_homography_robust(&e, NULL, NULL, n, src, dst, 3.0, &o, NULL, 0), P2_OK);
        gauss += r_rms_to_truth(&e, &h, n, src, truth);
    }
    CU_ASSERT(robust < gauss);
}

static CU_TestInfo tests[] = {
    {"six exact matches, three nearly collinear", test_six_matches},
    {"the 4 corners of a square, affine", test_square_affine},
    {"n = 4, 5, 6 exact (OpenCV's accuracy setting)", test_small_n},
    {"minimal n: the exact model, flagged", test_minimal},
    {"degenerate minimal samples: which rule", test_minimal_collinear},
    {"n = 5 with an outlier: no support", test_five_one_outlier},
    {"inliers on a noisy line", test_noisy_line},
    {"EKcase-like: the maximum consensus on 99 of 100 seeds", test_ekcase},
    {"92-95 % outliers with the defaults", test_high_outliers},
    {"LMedS: no threshold", test_lmeds},
    {"robust final fit: heavy-tailed inliers", test_irls_heavy_tail},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_robust_geometry = {"robust_geometry", NULL, NULL, NULL, NULL, tests};
