/* test_robust_args.c — every bad argument of the robust estimators and
 * its exact status code, with the outputs untouched. */
#include <float.h>
#include <string.h>

#include "robust_testutil.h"

enum { N = 60 };
static double src[2 * N], dst[2 * N];
static unsigned char truth[N];

#define HR(...) p2_homography_robust(__VA_ARGS__)
#define AR(...) p2_affine_robust(__VA_ARGS__)
#define SR(...) p2_similarity_robust(__VA_ARGS__)
#define ER(...) p2_euclidean_robust(__VA_ARGS__)
#define WS(...) p2_robust_work_size(__VA_ARGS__)

static p2_mat3 out, keep;
static p2_robust_info info, info_keep;
static unsigned char mask[N], mask_keep[N];

static void data(void)
{
    t_rng r = {931};
    p2_mat3 h = r_homography(&r);
    r_matches(&r, &h, N, 0.3, 0.0, 20.0, src, dst, truth);
    memset(&out, 0x5a, sizeof out);
    keep = out;
    memset(&info, 0x33, sizeof info);
    info.size = sizeof info;
    info_keep = info;
    memset(mask, 9, N);
    memcpy(mask_keep, mask, N);
}

static int untouched(void)
{
    return memcmp(&out, &keep, sizeof out) == 0 && memcmp(&info, &info_keep, sizeof info) == 0 &&
           memcmp(mask, mask_keep, N) == 0;
}

/* one call of each estimator with these options: all P2_EINVAL */
#define ALL_EINVAL(o)                                                                    \
    do {                                                                                 \
        T_STATUS(HR(&out, &info, mask, N, src, dst, 2.0, &(o), NULL, 0), P2_EINVAL);     \
        T_STATUS(AR(&out, &info, mask, N, src, dst, 2.0, &(o), NULL, 0), P2_EINVAL);     \
        T_STATUS(SR(&out, &info, mask, N, src, dst, 2.0, &(o), NULL, 0), P2_EINVAL);     \
        T_STATUS(ER(&out, &info, mask, N, src, dst, 2.0, &(o), NULL, 0), P2_EINVAL);     \
        size_t b_ = 77;                                                                  \
        T_STATUS(WS(&b_, N, &(o)), P2_EINVAL);                                           \
        CU_ASSERT_EQUAL(b_, 77);                                                         \
        CU_ASSERT(untouched());                                                          \
    } while (0)

static void test_options_size(void)
{
    data();
    p2_robust_options o = opts();
    o.size = offsetof(p2_robust_options, seed);
    ALL_EINVAL(o);
}

static void test_options_confidence(void)
{
    data();
    static const double bad[] = {-0.5, 1.0, 1.5, NAN, INFINITY, -DBL_MIN};
    for (int i = 0; i < 6; i++) {
        p2_robust_options o = opts();
        o.confidence = bad[i];
        ALL_EINVAL(o);
    }
}

static void test_options_max_iter(void)
{
    data();
    p2_robust_options o = opts();
    o.max_iter = -1;
    ALL_EINVAL(o);
}

static void test_options_min_iter(void)
{
    data();
    p2_robust_options o = opts();
    o.min_iter = -1;
    ALL_EINVAL(o);
    o.min_iter = 100001; /* above the default cap */
    ALL_EINVAL(o);
    o.min_iter = 11, o.max_iter = 10;
    ALL_EINVAL(o);
}

static void test_options_scoring(void)
{
    data();
    p2_robust_options o = opts();
    o.scoring = -1;
    ALL_EINVAL(o);
    o.scoring = P2_SCORE_LMEDS + 1;
    ALL_EINVAL(o);
}

static void test_options_lo_iter(void)
{
    data();
    p2_robust_options o = opts();
    o.lo_iter = P2_ROBUST_OFF - 1;
    ALL_EINVAL(o);
    o.lo_iter = 101;
    ALL_EINVAL(o);
}

static void test_options_refine(void)
{
    data();
    p2_robust_options o = opts();
    o.refine = P2_ROBUST_IRLS - 1;
    ALL_EINVAL(o);
    o.refine = P2_COST_GOLD + 1;
    ALL_EINVAL(o);
}

static void test_options_quality(void)
{
    data();
    static double q[N];
    for (int i = 0; i < N; i++)
        q[i] = i;
    p2_robust_options o = opts();
    o.quality = q;
    q[N - 1] = NAN;
    T_STATUS(HR(&out, &info, mask, N, src, dst, 2.0, &o, NULL, 0), P2_ENONFINITE);
    q[N - 1] = -INFINITY;
    T_STATUS(AR(&out, &info, mask, N, src, dst, 2.0, &o, NULL, 0), P2_ENONFINITE);
    T_STATUS(SR(&out, &info, mask, N, src, dst, 2.0, &o, NULL, 0), P2_ENONFINITE);
    T_STATUS(ER(&out, &info, mask, N, src, dst, 2.0, &o, NULL, 0), P2_ENONFINITE);
    CU_ASSERT(untouched());
}

static void test_threshold(void)
{
    data();
    static const double bad[] = {0.0, -1.0, NAN, INFINITY, -INFINITY};
    for (int i = 0; i < 5; i++) {
        T_STATUS(HR(&out, &info, mask, N, src, dst, bad[i], NULL, NULL, 0), P2_EINVAL);
        T_STATUS(AR(&out, &info, mask, N, src, dst, bad[i], NULL, NULL, 0), P2_EINVAL);
        T_STATUS(SR(&out, &info, mask, N, src, dst, bad[i], NULL, NULL, 0), P2_EINVAL);
        T_STATUS(ER(&out, &info, mask, N, src, dst, bad[i], NULL, NULL, 0), P2_EINVAL);
    }
    CU_ASSERT(untouched());
}

static void test_pointers_and_sizes(void)
{
    data();
    T_STATUS(HR(NULL, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(HR(&out, &info, mask, N, NULL, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(AR(&out, &info, mask, N, src, NULL, 2.0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(SR(NULL, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(ER(NULL, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    /* n below the sample size */
    T_STATUS(HR(&out, &info, mask, 3, src, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(AR(&out, &info, mask, 2, src, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(SR(&out, &info, mask, 1, src, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(ER(&out, &info, mask, 1, src, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    /* an info struct older than 1.1 */
    p2_robust_info small = info;
    small.size = offsetof(p2_robust_info, threshold);
    T_STATUS(HR(&out, &small, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_EINVAL);
    /* a workspace smaller than the query says */
    size_t bytes = 0;
    CU_ASSERT_EQUAL_FATAL(WS(&bytes, N, NULL), P2_OK);
    static double work[16 * N];
    CU_ASSERT_FATAL(bytes <= sizeof work);
    T_STATUS(HR(&out, &info, mask, N, src, dst, 2.0, NULL, work, bytes - 1), P2_EINVAL);
    T_STATUS(SR(&out, &info, mask, N, src, dst, 2.0, NULL, work, bytes - 1), P2_EINVAL);
    T_STATUS(ER(&out, &info, mask, N, src, dst, 2.0, NULL, work, bytes - 1), P2_EINVAL);
    p2_mat3 fine;
    CU_ASSERT_EQUAL(AR(&fine, NULL, NULL, N, src, dst, 2.0, NULL, work, bytes), P2_OK);
    CU_ASSERT(untouched());
    /* the work size query */
    T_STATUS(WS(NULL, N, NULL), P2_EINVAL);
    T_STATUS(WS(&bytes, 1, NULL), P2_EINVAL);
    T_STATUS(WS(&bytes, (size_t)-1 / 8, NULL), P2_EINVAL);
    /* a workspace the library cannot allocate (checked before the points
     * are read, so that the short arrays are not overrun) */
    T_STATUS(HR(&out, &info, mask, (size_t)-1 / 128, src, dst, 2.0, NULL, NULL, 0), P2_ENOMEM);
    T_STATUS(AR(&out, &info, mask, (size_t)-1 / 128, src, dst, 2.0, NULL, NULL, 0), P2_ENOMEM);
    T_STATUS(SR(&out, &info, mask, (size_t)-1 / 128, src, dst, 2.0, NULL, NULL, 0), P2_ENOMEM);
    T_STATUS(ER(&out, &info, mask, (size_t)-1 / 128, src, dst, 2.0, NULL, NULL, 0), P2_ENOMEM);
    CU_ASSERT(untouched());
}

static void test_nonfinite(void)
{
    data();
    src[7] = NAN;
    T_STATUS(HR(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_ENONFINITE);
    T_STATUS(AR(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_ENONFINITE);
    src[7] = 1;
    dst[2 * N - 1] = -INFINITY;
    T_STATUS(SR(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_ENONFINITE);
    T_STATUS(ER(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_ENONFINITE);
    T_STATUS(HR(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_ENONFINITE);
    CU_ASSERT(untouched());
}

/* all points of one image coincide: nothing is determined */
static void test_coincident(void)
{
    data();
    for (int i = 0; i < N; i++)
        src[2 * i] = 3, src[2 * i + 1] = -4;
    T_STATUS(HR(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_EDEGENERATE);
    T_STATUS(AR(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_EDEGENERATE);
    T_STATUS(SR(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_EDEGENERATE);
    T_STATUS(ER(&out, &info, mask, N, src, dst, 2.0, NULL, NULL, 0), P2_EDEGENERATE);
    /* h and the mask untouched; the info names the image */
    CU_ASSERT(memcmp(&out, &keep, sizeof out) == 0 && memcmp(mask, mask_keep, N) == 0);
    CU_ASSERT_EQUAL(info.failure, P2_ROBUST_FAIL_COLLINEAR_SRC);
    CU_ASSERT_EQUAL(info.iterations, 0);
    CU_ASSERT(isnan(info.score));
}

static CU_TestInfo tests[] = {
    {"options: size", test_options_size},
    {"options: confidence", test_options_confidence},
    {"options: max_iter", test_options_max_iter},
    {"options: min_iter", test_options_min_iter},
    {"options: scoring", test_options_scoring},
    {"options: lo_iter", test_options_lo_iter},
    {"options: refine", test_options_refine},
    {"options: quality", test_options_quality},
    {"threshold", test_threshold},
    {"pointers and sizes", test_pointers_and_sizes},
    {"NaN and Inf", test_nonfinite},
    {"coincident points", test_coincident},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_robust_args = {"robust_args", NULL, NULL, NULL, NULL, tests};
