/* test_robust_range.c — the estimators far from the origin and at extreme
 * thresholds: the right answer or P2_ERANGE, never a wrong H with P2_OK;
 * finite info at any threshold; scores that are never negative. */
#include <float.h>
#include <string.h>

#include "robust_testutil.h"

enum { N = 60 };
static double src[2 * N], dst[2 * N];
static unsigned char truth[N], mask[N];

/* the largest |H x - x'| over the matches, evaluated in long double: the
 * error of H itself, not of the evaluation */
static double image_error(const p2_mat3 *h, size_t n, const double *s, const double *d)
{
    long double worst = 0;
    for (size_t i = 0; i < n; i++) {
        long double x = s[2 * i], y = s[2 * i + 1], v[3];
        for (int r = 0; r < 3; r++)
            v[r] = h->m[r][0] * x + h->m[r][1] * y + (long double)h->m[r][2];
        long double ex = v[0] / v[2] - d[2 * i], ey = v[1] / v[2] - d[2 * i + 1];
        long double e = ex * ex + ey * ey;
        worst = e > worst ? e : worst;
    }
    return (double)sqrtl(worst);
}

/*
 * 900-pixel data with a perspective of 2e-4 per pixel at offsets 1e6 ...
 * 1e15 (exact matches, a third of them outliers for the robust fit): each
 * of the DLT, the ML estimate and the robust fit returns P2_ERANGE, or an
 * H whose images are right to 2e-6 of the spread (the promise is 1e-6, at
 * the data's centre); near the origin, all three succeed.
 */
static void test_offsets(void)
{
    t_rng r = {1951};
    p2_mat3 g = {{{1.05, 0.03, 20}, {-0.02, 0.97, -10}, {2e-4, -1e-4, 1.0}}};
    double local[2 * N], limg[2 * N];
    for (size_t i = 0; i < N; i++) {
        local[2 * i] = t_uniform(&r, 0, 900);
        local[2 * i + 1] = t_uniform(&r, 0, 900);
        r_map(limg + 2 * i, &g, local + 2 * i);
        truth[i] = i % 3 != 0;
        if (!truth[i])
            limg[2 * i] += 50.0 + t_uniform(&r, 0, 100);
    }
    int ok_near = 0, erange_far = 0;
    for (int e = 0; e <= 15; e++) {
        if (e > 0 && e < 6)
            continue;
        double off = e ? pow(10.0, e) : 0.0;
        for (size_t i = 0; i < 2 * N; i++) {
            src[i] = local[i] + off;
            dst[i] = limg[i] + off;
        }
        size_t k = 0;
        static double is[2 * N], id[2 * N];
        for (size_t i = 0; i < N; i++)
            if (truth[i]) {
                memcpy(is + 2 * k, src + 2 * i, 2 * sizeof *is);
                memcpy(id + 2 * k, dst + 2 * i, 2 * sizeof *id);
                k++;
            }
        p2_mat3 h;
        int rc[3];
        double err[3] = {0, 0, 0};
        rc[0] = p2_homography_dlt(&h, NULL, k, is, id, NULL, 1e-12);
        if (rc[0] == P2_OK)
            err[0] = image_error(&h, k, is, id);
        rc[1] = p2_homography_estimate(&h, NULL, NULL, k, is, id, P2_COST_TRANSFER, NULL, 1e-12,
                                       NULL, 0);
        if (rc[1] == P2_OK)
            err[1] = image_error(&h, k, is, id);
        rc[2] = p2_homography_robust(&h, NULL, mask, N, src, dst, 1.0, NULL, NULL, 0);
        if (rc[2] == P2_OK) {
            err[2] = image_error(&h, k, is, id);
            CU_ASSERT(memcmp(mask, truth, N) == 0);
        }
        for (int f = 0; f < 3; f++) {
            CU_ASSERT(rc[f] == P2_OK || rc[f] == P2_ERANGE);
            if (rc[f] == P2_OK)
                CU_ASSERT(err[f] <= 2e-6 * 900);
            ok_near += e <= 6 && rc[f] == P2_OK;
            erange_far += e >= 10 && rc[f] == P2_ERANGE;
        }
    }
    CU_ASSERT_EQUAL(ok_near, 6);     /* at the origin and at 1e6 */
    CU_ASSERT_EQUAL(erange_far, 18); /* 1e10 ... 1e15: 5.5 px and worse */
}

/* a threshold of 1e200 px: every match in front is an inlier, the info finite */
static void test_huge_threshold(void)
{
    t_rng r = {1952};
    p2_mat3 h = {{{0.8, -0.6, 10}, {0.6, 0.8, -3}, {0, 0, 1}}}, e;
    r_matches(&r, &h, N, 0.3, 0.5, 20.0, src, dst, truth);
    static const double ts[] = {1e200, DBL_MAX};
    for (int k = 0; k < 2; k++) {
        p2_robust_info info;
        memset(&info, 0, sizeof info);
        info.size = sizeof info;
        T_STATUS(p2_similarity_robust(&e, &info, mask, N, src, dst, ts[k], NULL, NULL, 0), P2_OK);
        CU_ASSERT(isfinite(info.rms) && info.rms > 0);
        CU_ASSERT(isfinite(info.score) && info.score >= 0);
        CU_ASSERT_EQUAL(info.inliers, N);
    }
}

/* exact data under MAGSAC scoring: a score of exactly 0 or more, never -1e-15 */
static void test_magsac_score_sign(void)
{
    t_rng r = {1953};
    for (int trial = 0; trial < 10; trial++) {
        p2_mat3 h = r_homography(&r), e;
        r_matches(&r, &h, N, 0.0, 0.0, 20.0, src, dst, truth);
        p2_robust_options o;
        memset(&o, 0, sizeof o);
        o.size = sizeof o;
        o.scoring = P2_SCORE_MAGSAC;
        p2_robust_info info;
        memset(&info, 0, sizeof info);
        info.size = sizeof info;
        T_STATUS(p2_homography_robust(&e, &info, NULL, N, src, dst, 2.0, &o, NULL, 0), P2_OK);
        CU_ASSERT(info.score >= 0.0 && info.score < 1e-12);
    }
}

/* a rigid motion of points 1e-310 apart: the conditioning's P2_ERANGE */
static void test_euclidean_subnormal(void)
{
    for (int i = 0; i < N; i++) {
        src[2 * i] = (i % 3) * 1e-310;
        src[2 * i + 1] = (i / 3 + i % 2) * 1e-310;
        dst[2 * i] = 2.0 * i;
        dst[2 * i + 1] = 1.0 + i * i;
    }
    p2_mat3 h, keep;
    memset(&h, T_CANARY, sizeof h);
    keep = h;
    T_STATUS(p2_euclidean_robust(&h, NULL, NULL, N, src, dst, 1.0, NULL, NULL, 0), P2_ERANGE);
    T_UNTOUCHED(&h, &keep);
}

static CU_TestInfo tests[] = {
    {"offsets 1e6 ... 1e15: right, or P2_ERANGE", test_offsets},
    {"threshold 1e200 and DBL_MAX: finite info", test_huge_threshold},
    {"MAGSAC score of exact data is >= 0", test_magsac_score_sign},
    {"Euclidean: a subnormal spread is P2_ERANGE", test_euclidean_subnormal},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_robust_range = {"robust_range", NULL, NULL, NULL, NULL, tests};
