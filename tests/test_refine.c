/* test_refine.c — maximum-likelihood refinement and p2_homography_estimate. */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

#define TOL 1e-12 /* rank threshold of the DLT start */

static void map_point(double out[2], const p2_mat3 *h, const double x[2])
{
    double a = h->m[0][0] * x[0] + h->m[0][1] * x[1] + h->m[0][2];
    double b = h->m[1][0] * x[0] + h->m[1][1] * x[1] + h->m[1][2];
    double c = h->m[2][0] * x[0] + h->m[2][1] * x[1] + h->m[2][2];
    out[0] = a / c;
    out[1] = b / c;
}

/* n points uniform in [-1, 1]^2 and their exact images under h */
static void exact_data(t_rng *r, const p2_mat3 *h, size_t n, double *src, double *dst)
{
    for (size_t i = 0; i < n; i++) {
        src[2 * i] = t_uniform(r, -1, 1);
        src[2 * i + 1] = t_uniform(r, -1, 1);
        map_point(dst + 2 * i, h, src + 2 * i);
    }
}

static void add_noise(t_rng *r, double *xy, size_t n, double sigma)
{
    for (size_t i = 0; i < 2 * n; i++)
        xy[i] += sigma * t_normal(r);
}

/* sum over the true points of |H_est x - H_true x|^2 */
static double error_to_truth(const p2_mat3 *he, const p2_mat3 *ht, size_t n, const double *x)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) {
        double a[2], b[2];
        map_point(a, he, x + 2 * i);
        map_point(b, ht, x + 2 * i);
        s += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
    }
    return s;
}

/*
 * Noise of standard deviation sigma in the second image only: the
 * maximum-likelihood estimate (the transfer-error minimiser) reaches the
 * bound E[sum_i |H_est x_i - H_true x_i|^2] = 8 sigma^2 (8 parameters; to
 * first order in sigma, exactly a chi^2 with 8 degrees of freedom), i.e. an
 * RMS over the points of sigma sqrt(8 / n).  The statistic over T trials has
 * a relative standard deviation of sqrt(2/8) / sqrt(T) / 2 (the square root
 * halves it): 0.8% for T = 1000, 1.25% for T = 400, so 5% is 4 to 6
 * standard deviations; sigma = 1e-3 keeps the second-order bias O(sigma)
 * below 0.1%.
 */
static void ml_bound(size_t n, int trials, uint64_t seed)
{
    t_rng r = {seed};
    const double sigma = 1e-3;
    double *src = malloc(2 * n * sizeof *src), *dst = malloc(2 * n * sizeof *dst);
    CU_ASSERT_FATAL(src && dst);
    double acc = 0, acc_dlt = 0;
    int converged = 0;
    for (int t = 0; t < trials; t++) {
        p2_mat3 h = t_homography(&r), he, hd;
        exact_data(&r, &h, n, src, dst);
        add_noise(&r, dst, n, sigma);
        p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
        CU_ASSERT_EQUAL_FATAL(p2_homography_estimate(&he, NULL, &info, n, src, dst,
                                                     P2_COST_TRANSFER, NULL, TOL, NULL, 0),
                              P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&hd, NULL, n, src, dst, NULL, TOL), P2_OK);
        converged += info.converged;
        /* the refinement never increases the cost it minimises */
        CU_ASSERT(info.final_rms <= info.initial_rms);
        acc += error_to_truth(&he, &h, n, src) / (double)n;
        acc_dlt += error_to_truth(&hd, &h, n, src) / (double)n;
    }
    double rms = sqrt(acc / trials), bound = sigma * sqrt(8.0 / (double)n);
    CU_ASSERT(fabs(rms / bound - 1.0) < 0.05);
    /* the DLT is not the ML estimate; it cannot do better than the bound
     * by more than the statistic's own spread */
    CU_ASSERT(sqrt(acc_dlt / trials) > 0.95 * bound);
    CU_ASSERT_EQUAL(converged, trials);
    free(src);
    free(dst);
}

static void test_ml_bound_20(void) { ml_bound(20, 1000, 101); }
static void test_ml_bound_100(void) { ml_bound(100, 1000, 102); }
static void test_ml_bound_1000(void) { ml_bound(1000, 400, 103); }

/*
 * Noise in both images: the transfer refinement takes x as exact, so the
 * noise of x enters H as errors in the variables (an attenuation bias and
 * more variance); the Sampson and gold-standard costs model it.  With
 * sigma = 0.05 on the unit square the bias is about sigma^2 / var(x) = 0.75%
 * of H, well above the spread of the average of 200 trials.
 */
static void test_both_images(void)
{
    t_rng r = {104};
    enum { N = 200, T = 200 };
    static double src[2 * N], dst[2 * N], truth[2 * N];
    double acc[4] = {0, 0, 0, 0};
    for (int t = 0; t < T; t++) {
        p2_mat3 h = t_homography(&r), he;
        exact_data(&r, &h, N, truth, dst);
        memcpy(src, truth, sizeof src);
        add_noise(&r, src, N, 0.05);
        add_noise(&r, dst, N, 0.05);
        for (int c = P2_COST_TRANSFER; c <= P2_COST_GOLD; c++) {
            p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
            CU_ASSERT_EQUAL_FATAL(p2_homography_estimate(&he, NULL, &info, N, src, dst, c, NULL,
                                                         TOL, NULL, 0), P2_OK);
            CU_ASSERT(info.converged);
            CU_ASSERT(info.final_rms <= info.initial_rms);
            acc[c] += error_to_truth(&he, &h, N, truth);
        }
    }
    CU_ASSERT(acc[P2_COST_SAMPSON] < acc[P2_COST_TRANSFER]);
    CU_ASSERT(acc[P2_COST_GOLD] < acc[P2_COST_TRANSFER]);
}

/* Exact data, from a start off by 1%: every cost finds H to rounding, and
 * the gold standard's corrected points are the points themselves. */
static void test_exact_recovery(void)
{
    t_rng r = {105};
    enum { N = 30 };
    double src[2 * N], dst[2 * N], shat[2 * N];
    for (int t = 0; t < 50; t++) {
        p2_mat3 h = t_homography(&r), h0 = h, he;
        for (int i = 0; i < 9; i++)
            h0.m[i / 3][i % 3] += 0.01 * t_uniform(&r, -1, 1);
        exact_data(&r, &h, N, src, dst);
        for (int c = P2_COST_TRANSFER; c <= P2_COST_GOLD; c++) {
            p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
            CU_ASSERT_EQUAL_FATAL(p2_homography_refine(&he, shat, &info, &h0, N, src, dst, c,
                                                       NULL, NULL, 0), P2_OK);
            /* Gauss-Newton converges quadratically on a zero-residual problem:
             * H to a few hundred ulps of its condition */
            CU_ASSERT(T_PROJ_DIST_MAT3(&he, &h) < 1e-10);
            CU_ASSERT(info.final_rms < 1e-10);
            CU_ASSERT(info.converged);
            for (int i = 0; i < 2 * N; i++)
                CU_ASSERT_DOUBLE_EQUAL(shat[i], src[i], 1e-9);
        }
    }
}

/* h33 = 0 (the origin maps to infinity) is an ordinary point of the
 * parametrisation |H|_F = 1 and is reached; coordinates at 1e8 and 1e-6
 * give the same relative answer as at unit scale. */
static void test_h33_zero_and_scale(void)
{
    t_rng r = {106};
    enum { N = 40 };
    const p2_mat3 h = {{{1, 0.2, 0.5}, {0.1, 1, -0.3}, {0.4, 0.6, 0}}};
    double src[2 * N], dst[2 * N];
    for (int i = 0; i < N; i++) {
        /* away from the vanishing line 0.4 x + 0.6 y = 0 */
        src[2 * i] = t_uniform(&r, 1, 3);
        src[2 * i + 1] = t_uniform(&r, 1, 3);
        map_point(dst + 2 * i, &h, src + 2 * i);
    }
    for (int c = P2_COST_NONE; c <= P2_COST_GOLD; c++) {
        p2_mat3 he;
        CU_ASSERT_EQUAL_FATAL(p2_homography_estimate(&he, NULL, NULL, N, src, dst, c, NULL, TOL,
                                                     NULL, 0), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&he, &h) < 1e-9);
        CU_ASSERT(fabs(he.m[2][2]) < 1e-9);
    }
    /* noisy data at three scales: the refined H, conjugated back to unit
     * scale, is the same to rounding (the conditioning absorbs the scale) */
    const double scales[] = {1.0, 1e8, 1e-6};
    double ss[2 * N], ds[2 * N];
    for (int i = 0; i < 2 * N; i++)
        dst[i] += 1e-3 * t_normal(&r);
    p2_mat3 ref;
    for (int k = 0; k < 3; k++) {
        double s = scales[k];
        for (int i = 0; i < 2 * N; i++) {
            ss[i] = s * src[i];
            ds[i] = s * dst[i];
        }
        for (int c = P2_COST_TRANSFER; c <= P2_COST_GOLD; c++) {
            p2_mat3 he, back;
            p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
            CU_ASSERT_EQUAL_FATAL(p2_homography_estimate(&he, NULL, &info, N, ss, ds, c, NULL,
                                                         TOL, NULL, 0), P2_OK);
            /* H_unit = S^-1 H_s S with S = diag(s, s, 1) */
            back = he;
            for (int i = 0; i < 2; i++)
                back.m[i][2] /= s;
            for (int j = 0; j < 2; j++)
                back.m[2][j] *= s;
            if (k == 0 && c == P2_COST_TRANSFER)
                ref = back;
            if (c == P2_COST_TRANSFER)
                /* the same minimum, reached to the stopping tolerances */
                CU_ASSERT(T_PROJ_DIST_MAT3(&back, &ref) < 1e-8);
            CU_ASSERT(info.final_rms / s < 2e-3);
        }
    }
}

/* The cost never increases, the iteration cap is honoured and reported,
 * and the best estimate so far is returned. */
static void test_nonconvergence(void)
{
    t_rng r = {107};
    enum { N = 50 };
    double src[2 * N], dst[2 * N];
    p2_mat3 h = t_homography(&r), h0 = h, he1, he;
    exact_data(&r, &h, N, src, dst);
    add_noise(&r, dst, N, 0.01);
    for (int i = 0; i < 9; i++)
        h0.m[i / 3][i % 3] += 0.2 * t_uniform(&r, -1, 1);
    for (int c = P2_COST_TRANSFER; c <= P2_COST_GOLD; c++) {
        p2_refine_options opt = {sizeof opt, 1, 0, 0};
        p2_refine_info info1 = {sizeof info1, 0, 0, 0, 0, 0}, info = info1;
        CU_ASSERT_EQUAL(p2_homography_refine(&he1, NULL, &info1, &h0, N, src, dst, c, &opt,
                                             NULL, 0), P2_OK);
        CU_ASSERT_EQUAL(info1.iterations, 1);
        CU_ASSERT_EQUAL(info1.stop, P2_STOP_MAXITER);
        CU_ASSERT_EQUAL(info1.converged, 0);
        CU_ASSERT(info1.final_rms <= info1.initial_rms);
        CU_ASSERT_EQUAL(p2_homography_refine(&he, NULL, &info, &h0, N, src, dst, c, NULL, NULL,
                                             0), P2_OK);
        CU_ASSERT(info.converged);
        CU_ASSERT(info.stop == P2_STOP_FTOL || info.stop == P2_STOP_XTOL ||
                  info.stop == P2_STOP_STALLED);
        CU_ASSERT(info.final_rms <= info1.final_rms);
        CU_ASSERT(info.iterations > 1 && info.iterations <= 100);
        /* the residuals agree with the reported cost */
        double rms, shat[2 * N];
        const int metric[] = {0, P2_METRIC_TRANSFER, P2_METRIC_SAMPSON, P2_METRIC_REPROJECTION};
        CU_ASSERT_EQUAL(p2_homography_refine(&he, shat, &info, &h0, N, src, dst, c, NULL, NULL,
                                             0), P2_OK);
        CU_ASSERT_EQUAL(p2_residuals(&rms, NULL, &he, N, src, dst, shat, metric[c]), P2_OK);
        /* the same sums in other coordinates: rounding */
        CU_ASSERT(fabs(rms - info.final_rms) <= 1e-9 * rms);
    }
    /* a caller's workspace gives the same answer as the library's */
    size_t bytes = 0;
    CU_ASSERT_EQUAL(p2_homography_refine_work_size(&bytes, N, P2_COST_GOLD), P2_OK);
    CU_ASSERT_EQUAL(bytes, 4 * N * sizeof(double));
    CU_ASSERT_EQUAL(p2_homography_refine_work_size(&bytes, N, P2_COST_TRANSFER), P2_OK);
    CU_ASSERT_EQUAL(bytes, 0);
    double work[4 * N];
    CU_ASSERT_EQUAL(p2_homography_refine(&he1, NULL, NULL, &h0, N, src, dst, P2_COST_GOLD, NULL,
                                         work, sizeof work), P2_OK);
    CU_ASSERT_EQUAL(p2_homography_refine(&he, NULL, NULL, &h0, N, src, dst, P2_COST_GOLD, NULL,
                                         NULL, 0), P2_OK);
    CU_ASSERT(memcmp(&he1, &he, sizeof he) == 0);
}

/*
 * The result is a stationary point of the cost it reports, measured
 * independently through p2_residuals: along random directions D of P^8,
 * with f(t) = n rms(H + t D)^2, the central difference f(e) - f(-e) (the
 * gradient, times 2e) is negligible against f(e) + f(-e) - 2 f(0) (the
 * curvature, times e^2): at an exact minimum their ratio is of order e
 * times the third derivative over the second, ~1e-5 here; ftol = 1e-15
 * makes the iteration run to rounding.  A wrong Jacobian stops it
 * elsewhere, where the ratio is |grad| / (e curvature), of order 1 or more.
 * (And rounding: f^2 to 1e-16 against a curvature term of 1e-10 f^2.)
 */
static void test_stationary(void)
{
    t_rng r = {110};
    enum { N = 60 };
    double src[2 * N], dst[2 * N], shat[2 * N];
    const int metric[] = {0, P2_METRIC_TRANSFER, P2_METRIC_SAMPSON, P2_METRIC_REPROJECTION};
    for (int t = 0; t < 20; t++) {
        p2_mat3 h = t_homography(&r), he;
        exact_data(&r, &h, N, src, dst);
        add_noise(&r, src, N, 0.05);
        add_noise(&r, dst, N, 0.05);
        for (int c = P2_COST_TRANSFER; c <= P2_COST_GOLD; c++) {
            p2_refine_options opt = {sizeof opt, 0, 1e-15, 1e-15};
            CU_ASSERT_EQUAL_FATAL(p2_homography_estimate(&he, shat, NULL, N, src, dst, c, &opt,
                                                         TOL, NULL, 0), P2_OK);
            for (int d = 0; d < 4; d++) {
                p2_mat3 dir = t_mat3(&r), hp = he, hm = he;
                const double e = 1e-5;
                double f0, fp, fm;
                for (int i = 0; i < 9; i++) {
                    hp.m[i / 3][i % 3] += e * dir.m[i / 3][i % 3];
                    hm.m[i / 3][i % 3] -= e * dir.m[i / 3][i % 3];
                }
                CU_ASSERT_EQUAL_FATAL(p2_residuals(&f0, NULL, &he, N, src, dst, shat, metric[c]),
                                      P2_OK);
                CU_ASSERT_EQUAL_FATAL(p2_residuals(&fp, NULL, &hp, N, src, dst, shat, metric[c]),
                                      P2_OK);
                CU_ASSERT_EQUAL_FATAL(p2_residuals(&fm, NULL, &hm, N, src, dst, shat, metric[c]),
                                      P2_OK);
                double grad = fabs(fp * fp - fm * fm), curv = fp * fp + fm * fm - 2 * f0 * f0;
                CU_ASSERT(curv > 0);
                CU_ASSERT(grad < 1e-3 * curv);
            }
        }
    }
}

static void test_errors(void)
{
    t_rng r = {108};
    enum { N = 10 };
    double src[2 * N], dst[2 * N], bad[2 * N], shat[2 * N], work[4 * N];
    p2_mat3 h = t_homography(&r), out, keep;
    exact_data(&r, &h, N, src, dst);
    memset(&out, 0x5a, sizeof out);
    keep = out;
    p2_refine_info info, info_keep;
    memset(&info, 0, sizeof info); /* padding too: compared bytewise below */
    info.size = sizeof info;
    memcpy(&info_keep, &info, sizeof info);
    p2_refine_options opt = {sizeof opt, 0, 0, 0};
    const int G = P2_COST_GOLD;
#define REF(...) p2_homography_refine(__VA_ARGS__)
    T_STATUS(REF(NULL, NULL, &info, &h, N, src, dst, G, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(REF(&out, NULL, &info, NULL, N, src, dst, G, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(REF(&out, NULL, &info, &h, N, NULL, dst, G, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(REF(&out, NULL, &info, &h, N, src, NULL, G, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(REF(&out, NULL, &info, &h, 3, src, dst, G, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(REF(&out, NULL, &info, &h, N, src, dst, P2_COST_NONE, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(REF(&out, NULL, &info, &h, N, src, dst, 4, NULL, NULL, 0), P2_EINVAL);
    /* the gold standard's workspace is 4 n doubles */
    T_STATUS(REF(&out, NULL, &info, &h, N, src, dst, G, NULL, work, sizeof work - 1), P2_EINVAL);
    p2_refine_info small = {sizeof small - 1, 0, 0, 0, 0, 0};
    T_STATUS(REF(&out, NULL, &small, &h, N, src, dst, G, NULL, NULL, 0), P2_EINVAL);
    opt.size = 1;
    T_STATUS(REF(&out, NULL, &info, &h, N, src, dst, G, &opt, NULL, 0), P2_EINVAL);
    opt.size = sizeof opt;
    opt.max_iter = -1;
    T_STATUS(REF(&out, NULL, &info, &h, N, src, dst, G, &opt, NULL, 0), P2_EINVAL);
    opt.max_iter = 0;
    opt.ftol = -1;
    T_STATUS(REF(&out, NULL, &info, &h, N, src, dst, G, &opt, NULL, 0), P2_EINVAL);
    opt.ftol = NAN;
    T_STATUS(REF(&out, NULL, &info, &h, N, src, dst, G, &opt, NULL, 0), P2_EINVAL);
    opt.ftol = 0;
    opt.xtol = INFINITY;
    T_STATUS(REF(&out, NULL, &info, &h, N, src, dst, G, &opt, NULL, 0), P2_EINVAL);
    opt.xtol = 0;

    p2_mat3 hn = h;
    hn.m[1][1] = NAN;
    T_STATUS(REF(&out, NULL, &info, &hn, N, src, dst, G, NULL, NULL, 0), P2_ENONFINITE);
    memcpy(bad, src, sizeof bad);
    bad[5] = -INFINITY;
    T_STATUS(REF(&out, NULL, &info, &h, N, bad, dst, G, NULL, NULL, 0), P2_ENONFINITE);
    T_STATUS(REF(&out, NULL, &info, &h, N, src, bad, G, NULL, NULL, 0), P2_ENONFINITE);

    /* coincident points in either image */
    for (int i = 0; i < 2 * N; i++)
        bad[i] = i % 2 ? 1e8 : -3e7;
    T_STATUS(REF(&out, NULL, &info, &h, N, bad, dst, G, NULL, NULL, 0), P2_EDEGENERATE);
    T_STATUS(REF(&out, NULL, &info, &h, N, src, bad, G, NULL, NULL, 0), P2_EDEGENERATE);
    const p2_mat3 zero = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    T_STATUS(REF(&out, NULL, &info, &zero, N, src, dst, G, NULL, NULL, 0), P2_EDEGENERATE);

    /* a start that maps a point to infinity has no finite cost */
    p2_mat3 hi = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}};
    hi.m[2][0] = -src[1];
    hi.m[2][1] = src[0]; /* h3 . (x0, y0, 1) = 0 */
    for (int c = P2_COST_TRANSFER; c <= G; c++)
        T_STATUS(REF(&out, shat, &info, &hi, N, src, dst, c, NULL, NULL, 0), P2_EIDEAL);
    T_UNTOUCHED(&out, &keep);
    CU_ASSERT(memcmp(&info, &info_keep, sizeof info) == 0);

    size_t bytes = 7;
    T_STATUS(p2_homography_refine_work_size(NULL, N, G), P2_EINVAL);
    T_STATUS(p2_homography_refine_work_size(&bytes, 3, G), P2_EINVAL);
    T_STATUS(p2_homography_refine_work_size(&bytes, N, -1), P2_EINVAL);
    T_STATUS(p2_homography_refine_work_size(&bytes, (size_t)-1 / 8, G), P2_EINVAL);
    CU_ASSERT_EQUAL(bytes, 7);

    /* a workspace the library cannot allocate (checked before the points
     * are read, so that a short array is not overrun) */
    size_t huge = (size_t)-1 / 64;
    T_STATUS(REF(&out, NULL, &info, &h, huge, src, dst, G, NULL, NULL, 0), P2_ENOMEM);
    T_UNTOUCHED(&out, &keep);
#undef REF
}

static void test_estimate_errors(void)
{
    t_rng r = {109};
    enum { N = 10 };
    double src[2 * N], dst[2 * N], bad[2 * N];
    p2_mat3 h = t_homography(&r), out, keep;
    exact_data(&r, &h, N, src, dst);
    memset(&out, 0x5a, sizeof out);
    keep = out;
    p2_refine_info info, small = {1, 0, 0, 0, 0, 0}, info_keep;
    memset(&info, 0, sizeof info); /* padding too: compared bytewise below */
    info.size = sizeof info;
    memcpy(&info_keep, &info, sizeof info);
    const int T1 = P2_COST_TRANSFER;
    T_STATUS(p2_homography_estimate(NULL, NULL, &info, N, src, dst, T1, NULL, TOL, NULL, 0),
             P2_EINVAL);
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, NULL, dst, T1, NULL, TOL, NULL, 0),
             P2_EINVAL);
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, src, NULL, T1, NULL, TOL, NULL, 0),
             P2_EINVAL);
    T_STATUS(p2_homography_estimate(&out, NULL, &info, 3, src, dst, T1, NULL, TOL, NULL, 0),
             P2_EINVAL);
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, src, dst, 7, NULL, TOL, NULL, 0),
             P2_EINVAL);
    T_STATUS(p2_homography_estimate(&out, NULL, &small, N, src, dst, T1, NULL, TOL, NULL, 0),
             P2_EINVAL);
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, src, dst, T1, NULL, -1, NULL, 0),
             P2_EINVAL);
    memcpy(bad, src, sizeof bad);
    bad[0] = NAN;
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, bad, dst, T1, NULL, TOL, NULL, 0),
             P2_ENONFINITE);
    /* all points on one line: the DLT's rank test */
    for (int i = 0; i < N; i++) {
        bad[2 * i] = i;
        bad[2 * i + 1] = 2.0 * i + 1.0;
    }
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, bad, dst, T1, NULL, TOL, NULL, 0),
             P2_EDEGENERATE);
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, src, dst, T1, NULL, NAN, NULL, 0),
             P2_EINVAL);
    /* the refinement's arguments are checked before the DLT runs: a bad
     * option is P2_EINVAL even when the points are degenerate too */
    p2_refine_options opt = {sizeof opt, 0, NAN, 0};
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, bad, dst, T1, &opt, TOL, NULL, 0),
             P2_EINVAL);
    opt.ftol = 0;
    opt.size = 1;
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, bad, dst, T1, &opt, TOL, NULL, 0),
             P2_EINVAL);
    double work[4 * N];
    T_STATUS(p2_homography_estimate(&out, NULL, &info, N, bad, dst, P2_COST_GOLD, NULL, TOL,
                                    work, sizeof work - 1), P2_EINVAL);

    /* A DLT that maps a point to infinity: exact data of
     * G = [1 0 0; 0 1 0; 1 0 -1], which sends the line x = 1 to infinity,
     * with one point an ulp off that line (its image near 4.5e15, finite).
     * The DLT recovers G to rounding, so h3 . x of that point is a few
     * ulps of its terms: ideal to the refinement's test (8 eps).  The rank
     * test is off (tol = 0): conditioned with the far image, the others
     * nearly coincide. */
    double fs[16] = {0, 0, 3, 0, 0, 3, 3, 3, -2, 1, 2, -3, 0.5, 2, 1 + DBL_EPSILON, 0.25}, fd[16];
    for (int i = 0; i < 8; i++) {
        double w = fs[2 * i] - 1.0;
        fd[2 * i] = fs[2 * i] / w;
        fd[2 * i + 1] = fs[2 * i + 1] / w;
    }
    double fshat[16];
    memset(fshat, 0x33, sizeof fshat);
    double fshat_keep[16];
    memcpy(fshat_keep, fshat, sizeof fshat);
    for (int c = P2_COST_TRANSFER; c <= P2_COST_GOLD; c++)
        T_STATUS(p2_homography_estimate(&out, fshat, &info, 8, fs, fd, c, NULL, 0.0, NULL, 0),
                 P2_EIDEAL);
    CU_ASSERT(memcmp(fshat, fshat_keep, sizeof fshat) == 0);
    T_UNTOUCHED(&out, &keep);
    CU_ASSERT(memcmp(&info, &info_keep, sizeof info) == 0);
    /* the DLT alone reports its transfer error and no iteration */
    double shat[2 * N];
    CU_ASSERT_EQUAL(p2_homography_estimate(&out, shat, &info, N, src, dst, P2_COST_NONE, NULL,
                                           TOL, NULL, 0), P2_OK);
    CU_ASSERT_EQUAL(info.iterations, 0);
    CU_ASSERT_EQUAL(info.stop, P2_STOP_NONE);
    CU_ASSERT(info.final_rms < 1e-12);
    CU_ASSERT(memcmp(shat, src, sizeof shat) == 0);
}

static CU_TestInfo tests[] = {
    {"ML bound sigma sqrt(8/n), n = 20", test_ml_bound_20},
    {"ML bound sigma sqrt(8/n), n = 100", test_ml_bound_100},
    {"ML bound sigma sqrt(8/n), n = 1000", test_ml_bound_1000},
    {"noise in both images: Sampson and gold beat transfer", test_both_images},
    {"exact data: every cost recovers H", test_exact_recovery},
    {"h33 = 0, and coordinates at 1e8 and 1e-6", test_h33_zero_and_scale},
    {"iteration cap, monotone cost, workspace", test_nonconvergence},
    {"the result is a stationary point of its cost", test_stationary},
    {"refine: every error code", test_errors},
    {"estimate: every error code", test_estimate_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_refine = {"refine", NULL, NULL, NULL, NULL, tests};
