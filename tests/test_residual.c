/* test_residual.c — the error metrics of correspondences. */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

#define N_RANDOM 200

/* H = 2 I + translation (1, 0): affine, so every metric has a closed form. */
static const p2_mat3 h_aff = {{{2, 0, 1}, {0, 2, 0}, {0, 0, 1}}};
static const double src4[8] = {0, 0, 1, 0, 0, 1, 1, 1};
/* H src, the first point moved by d = (0.3, 0.4), |d| = 0.5 */
static const double dst4[8] = {1.3, 0.4, 3, 0, 1, 2, 3, 2};

static void check_metric(int metric, const double *shat, double want0)
{
    double rms, pp[4];
    CU_ASSERT_EQUAL_FATAL(p2_residuals(&rms, pp, &h_aff, 4, src4, dst4, shat, metric), P2_OK);
    /* the closed forms below are computed to rounding: a few ulps */
    CU_ASSERT_DOUBLE_EQUAL(pp[0], want0, 1e-15);
    for (int i = 1; i < 4; i++)
        CU_ASSERT_DOUBLE_EQUAL(pp[i], 0.0, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(rms, want0 / 2.0, 1e-15); /* sqrt(want0^2 / 4) */
}

static void test_exact_vectors(void)
{
    /* transfer: |d| = 0.5 */
    check_metric(P2_METRIC_TRANSFER, NULL, 0.5);
    /* symmetric: H^-1 moves x' back by d / 2, so sqrt(0.5^2 + 0.25^2) */
    check_metric(P2_METRIC_SYMMETRIC, NULL, sqrt(0.3125));
    /* algebraic with H / |H|_F, |H|_F = sqrt(10): e = (0.4, -0.3) / sqrt(10) */
    check_metric(P2_METRIC_ALGEBRAIC, NULL, 0.5 / sqrt(10.0));
    /* Sampson, exact for an affine map: the distance in R^4 from (x, x') to
     * the graph {(p, 2p + t)} is |d| / sqrt(1 + 2^2) */
    check_metric(P2_METRIC_SAMPSON, NULL, 0.5 / sqrt(5.0));
    /* reprojection at the closest point of the graph, p = x + 2 d / 5:
     * |p - x|^2 + |2p + t - x'|^2 = 0.04 + 0.01 = Sampson^2 */
    double shat[8];
    memcpy(shat, src4, sizeof shat);
    shat[0] = 2 * 0.3 / 5;
    shat[1] = 2 * 0.4 / 5;
    check_metric(P2_METRIC_REPROJECTION, shat, sqrt(0.05));
    /* reprojection at x itself is the transfer error */
    check_metric(P2_METRIC_REPROJECTION, src4, 0.5);
}

static void map_point(double out[2], const p2_mat3 *h, const double x[2])
{
    p2_vec3 p = {{x[0], x[1], 1}}, q;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_mul_vec(&q, h, &p), P2_OK);
    out[0] = q.v[0] / q.v[2];
    out[1] = q.v[1] / q.v[2];
}

static void test_exact_data_and_scale(void)
{
    t_rng r = {31};
    const double ks[] = {1.0, -3.0, 1e-100, 1e100};
    for (int t = 0; t < N_RANDOM; t++) {
        p2_mat3 h = t_homography(&r), hinv;
        double src[40], dst[40], rms, pp[20], rms1[5], base[5][20];
        for (int i = 0; i < 20; i++) {
            src[2 * i] = t_uniform(&r, -1, 1);
            src[2 * i + 1] = t_uniform(&r, -1, 1);
            map_point(dst + 2 * i, &h, src + 2 * i);
        }
        /* exact correspondences: every metric is zero to rounding
         * (coordinates O(1), H moderately conditioned: 1e-14) */
        for (int m = P2_METRIC_ALGEBRAIC; m <= P2_METRIC_REPROJECTION; m++) {
            CU_ASSERT_EQUAL_FATAL(p2_residuals(&rms, NULL, &h, 20, src, dst, src, m), P2_OK);
            CU_ASSERT(rms < 1e-14);
        }
        /* noisy: every metric is a function of H as a point of P^8 */
        for (int i = 0; i < 40; i++)
            dst[i] += 0.01 * t_normal(&r);
        for (int m = P2_METRIC_ALGEBRAIC; m <= P2_METRIC_REPROJECTION; m++) {
            CU_ASSERT_EQUAL_FATAL(p2_residuals(&rms1[m], base[m], &h, 20, src, dst, src, m),
                                  P2_OK);
            double s = 0;
            for (int i = 0; i < 20; i++)
                s += base[m][i] * base[m][i];
            CU_ASSERT_DOUBLE_EQUAL(rms1[m], sqrt(s / 20), 1e-15);
            for (size_t k = 0; k < sizeof ks / sizeof ks[0]; k++) {
                p2_mat3 hk = h;
                for (int i = 0; i < 9; i++)
                    hk.m[i / 3][i % 3] *= ks[k];
                CU_ASSERT_EQUAL_FATAL(p2_residuals(&rms, pp, &hk, 20, src, dst, src, m), P2_OK);
                /* only the normalisation by |kH|_F rounds differently */
                CU_ASSERT(fabs(rms - rms1[m]) <= 1e-13 * rms1[m]);
            }
        }
        /* transfer at x̂ = x is the reprojection error, and the symmetric
         * error is symmetric: (H, x, x') and (H^-1, x', x) */
        CU_ASSERT_DOUBLE_EQUAL(rms1[P2_METRIC_REPROJECTION], rms1[P2_METRIC_TRANSFER], 1e-15);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&hinv, &h, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(p2_residuals(&rms, NULL, &hinv, 20, dst, src, NULL, P2_METRIC_SYMMETRIC),
                        P2_OK);
        CU_ASSERT(fabs(rms - rms1[P2_METRIC_SYMMETRIC]) <= 1e-12 * rms);
        /* Sampson is below the transfer error: it lets x move too */
        CU_ASSERT(rms1[P2_METRIC_SAMPSON] <= rms1[P2_METRIC_TRANSFER] * (1 + 1e-12));
    }
}

/*
 * The quick way (plain squares) and the careful way (distances without
 * squares) meet where a residual's square leaves [2^-900, 2^900], i.e. at
 * residuals of 2^+-450.  Data in a frame scaled by k = 2^e puts the
 * residuals of one call on both sides of that line; each metric is a
 * distance, so it scales by k (the algebraic error by k^2 up to the
 * normalisation of H, compared through the rms only): per_point(k) / k
 * must be per_point(1) to the conditioning of the data (coordinates O(1),
 * noise 1e-3..10: 1e-9), and the rms sqrt(mean per_point^2).
 */
static void test_quick_and_careful_agree(void)
{
    t_rng r = {77};
    const int es[] = {-450, -440, -460, -500, 450, 445, 455, 500, -520, 520};
    for (int t = 0; t < 20; t++) {
        p2_mat3 h = t_homography(&r);
        double src[64], dst[64], shat[64];
        for (int i = 0; i < 32; i++) {
            src[2 * i] = t_uniform(&r, -1, 1);
            src[2 * i + 1] = t_uniform(&r, -1, 1);
            map_point(dst + 2 * i, &h, src + 2 * i);
            double noise = pow(10.0, t_uniform(&r, -3, 1));
            dst[2 * i] += noise * t_normal(&r);
            dst[2 * i + 1] += noise * t_normal(&r);
            shat[2 * i] = src[2 * i] + 1e-3 * t_normal(&r);
            shat[2 * i + 1] = src[2 * i + 1] + 1e-3 * t_normal(&r);
        }
        for (int m = P2_METRIC_TRANSFER; m <= P2_METRIC_REPROJECTION; m++) {
            double rms1, pp1[32];
            CU_ASSERT_EQUAL_FATAL(p2_residuals(&rms1, pp1, &h, 32, src, dst, shat, m), P2_OK);
            for (size_t q = 0; q < sizeof es / sizeof es[0]; q++) {
                double k = ldexp(1.0, es[q]), ks[64], kd[64], kh[64], rms, pp[32];
                p2_mat3 hk = h; /* S H S^-1, S = diag(k, k, 1): exact */
                hk.m[0][2] *= k;
                hk.m[1][2] *= k;
                hk.m[2][0] /= k;
                hk.m[2][1] /= k;
                for (int i = 0; i < 64; i++) {
                    ks[i] = k * src[i];
                    kd[i] = k * dst[i];
                    kh[i] = k * shat[i];
                }
                int st = p2_residuals(&rms, pp, &hk, 32, ks, kd, kh, m);
                if (abs(es[q]) > 500) { /* S H S^-1 / |.|_F has entries below DBL_MIN */
                    CU_ASSERT_EQUAL(st, P2_ERANGE);
                    continue;
                }
                CU_ASSERT_EQUAL_FATAL(st, P2_OK);
                long double s2 = 0;
                for (int i = 0; i < 32; i++) {
                    CU_ASSERT(fabs(pp[i] / k - pp1[i]) <= 1e-9 * pp1[i]);
                    s2 += (long double)(pp[i] / k) * (pp[i] / k);
                }
                CU_ASSERT(fabs(rms / k - (double)sqrtl(s2 / 32)) <= 1e-14 * rms1 + 1e-9 * rms1);
                CU_ASSERT(fabs(rms / k - rms1) <= 1e-9 * rms1);
            }
        }
    }
}

static void test_ideal_images(void)
{
    /* h33 = 0: the origin maps to the ideal point (1, 0, 0) */
    const p2_mat3 h0 = {{{1, 0, 1}, {0, 1, 0}, {1, 0, 0}}};
    double src[8] = {0, 0, 1, 0, 2, 1, 1, 3}, dst[8], rms = 42, pp[4] = {7, 7, 7, 7};
    double keep_pp[4];
    memcpy(keep_pp, pp, sizeof pp);
    for (int i = 1; i < 4; i++)
        map_point(dst + 2 * i, &h0, src + 2 * i);
    dst[0] = dst[1] = 5;
    const int ideal_metrics[] = {P2_METRIC_TRANSFER, P2_METRIC_SYMMETRIC, P2_METRIC_SAMPSON,
                                 P2_METRIC_REPROJECTION};
    for (int k = 0; k < 4; k++) {
        T_STATUS(p2_residuals(&rms, pp, &h0, 4, src, dst, src, ideal_metrics[k]), P2_EIDEAL);
        CU_ASSERT_EQUAL(rms, 42);
        CU_ASSERT(memcmp(pp, keep_pp, sizeof pp) == 0);
    }
    /* the algebraic error stays finite; without the first point all is fine */
    CU_ASSERT_EQUAL(p2_residuals(&rms, pp, &h0, 4, src, dst, NULL, P2_METRIC_ALGEBRAIC), P2_OK);
    CU_ASSERT(isfinite(rms));
    CU_ASSERT_EQUAL(p2_residuals(&rms, pp, &h0, 3, src + 2, dst + 2, src + 2,
                                 P2_METRIC_TRANSFER), P2_OK);
    CU_ASSERT(rms < 1e-15);
    /* the second image's point at the image of infinity: H^-1 x' is ideal */
    const p2_mat3 hs = {{{1, 0, 0}, {0, 1, 0}, {1, 0, 1}}}; /* x = -1 maps to infinity */
    double s1[8] = {0, 0, 1, 0, 0, 1, 1, 1}, d1[8];
    for (int i = 0; i < 4; i++)
        map_point(d1 + 2 * i, &hs, s1 + 2 * i);
    /* hs^-1 maps x' with x' = 1 (so that 1 - x' = 0) to infinity */
    d1[0] = 1.0;
    d1[1] = 0.5;
    T_STATUS(p2_residuals(&rms, NULL, &hs, 4, s1, d1, NULL, P2_METRIC_SYMMETRIC), P2_EIDEAL);
    CU_ASSERT_EQUAL(p2_residuals(&rms, NULL, &hs, 4, s1, d1, NULL, P2_METRIC_TRANSFER), P2_OK);
}

static void test_errors(void)
{
    double rms = 42, pp[4] = {7, 7, 7, 7}, bad[8];
    const double keep = 42;
    const int M = P2_METRIC_TRANSFER;
    T_STATUS(p2_residuals(NULL, pp, &h_aff, 4, src4, dst4, NULL, M), P2_EINVAL);
    T_STATUS(p2_residuals(&rms, pp, NULL, 4, src4, dst4, NULL, M), P2_EINVAL);
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 4, NULL, dst4, NULL, M), P2_EINVAL);
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 4, src4, NULL, NULL, M), P2_EINVAL);
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 0, src4, dst4, NULL, M), P2_EINVAL);
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 4, src4, dst4, NULL, -1), P2_EINVAL);
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 4, src4, dst4, NULL, 5), P2_EINVAL);
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 4, src4, dst4, NULL, P2_METRIC_REPROJECTION),
             P2_EINVAL);
    CU_ASSERT_EQUAL(rms, keep);

    p2_mat3 hn = h_aff;
    hn.m[2][1] = NAN;
    T_STATUS(p2_residuals(&rms, pp, &hn, 4, src4, dst4, NULL, M), P2_ENONFINITE);
    memcpy(bad, src4, sizeof bad);
    bad[7] = INFINITY;
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 4, bad, dst4, NULL, M), P2_ENONFINITE);
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 4, src4, bad, NULL, M), P2_ENONFINITE);
    T_STATUS(p2_residuals(&rms, pp, &h_aff, 4, src4, dst4, bad, P2_METRIC_REPROJECTION),
             P2_ENONFINITE);
    /* src_hat is used by the reprojection error only, but when given it is
     * an input like any other: refused with a NaN or an infinity */
    CU_ASSERT_EQUAL(p2_residuals(&rms, NULL, &h_aff, 4, src4, dst4, bad, M), P2_ENONFINITE);
    CU_ASSERT_EQUAL(p2_residuals(&rms, NULL, &h_aff, 4, src4, dst4, NULL, M), P2_OK);
    rms = keep;

    const p2_mat3 zero = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    for (int m = P2_METRIC_ALGEBRAIC; m <= P2_METRIC_REPROJECTION; m++)
        T_STATUS(p2_residuals(&rms, pp, &zero, 4, src4, dst4, src4, m), P2_EDEGENERATE);
    /* symmetric transfer needs H^-1 */
    const p2_mat3 sing = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}};
    T_STATUS(p2_residuals(&rms, pp, &sing, 4, src4, dst4, NULL, P2_METRIC_SYMMETRIC),
             P2_EDEGENERATE);
    CU_ASSERT_EQUAL(rms, keep);
    for (int i = 0; i < 4; i++)
        CU_ASSERT_EQUAL(pp[i], 7);
}

static CU_TestInfo tests[] = {
    {"exact vectors", test_exact_vectors},
    {"exact data, scale invariance, symmetry", test_exact_data_and_scale},
    {"the quick and the careful way agree across the range", test_quick_and_careful_agree},
    {"ideal images are reported", test_ideal_images},
    {"error codes", test_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_residual = {"residual", NULL, NULL, NULL, NULL, tests};
