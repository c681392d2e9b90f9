/* test_vanishing.c — the ML vanishing point of segments (exact data, the
 * Cramer-Rao bound on noisy data, finite and ideal points, frames and
 * weights) and the robust search for the dominant ones (labels, outliers,
 * determinism, frames); every error code of both. */
#include <float.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "vanishing_testutil.h"

/* ---- the fit ----------------------------------------------------------- */

static void test_fit_exact(void)
{
    t_rng r = {11};
    const p2_vec3 vs[3] = {{{900.0, -400.0, 1.0}}, {{0.6, 0.8, 0.0}}, {{300.0, 200.0, 1.0}}};
    for (int c = 0; c < 3; c++) {
        double seg[4 * 12];
        t_segments_to(seg, 12, &vs[c], 640, 480, 0.0, &r);
        p2_vec3 v;
        p2_mat3 cov;
        double rms = -1;
        CU_ASSERT_EQUAL_FATAL(p2_vanishing_point_fit(&v, &cov, &rms, 12, seg, NULL, 1e-10), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&v, &vs[c]) < 1e-9);
        CU_ASSERT(rms < 1e-9);
        /* unit, covariance symmetric and tangent to v (v^T C v = 0) */
        CU_ASSERT(fabs(v.v[0] * v.v[0] + v.v[1] * v.v[1] + v.v[2] * v.v[2] - 1) < 1e-14);
        double vcv = 0, tr = cov.m[0][0] + cov.m[1][1] + cov.m[2][2];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                vcv += v.v[i] * cov.m[i][j] * v.v[j];
        CU_ASSERT(tr > 0 && fabs(vcv) < 1e-9 * tr);
        CU_ASSERT(fabs(cov.m[0][1] - cov.m[1][0]) <= 1e-12 * tr);
    }
    /* two segments: the meet of their lines */
    const double two[8] = {0, 0, 10, 1, 0, 10, 10, 9};
    p2_vec3 v;
    CU_ASSERT_EQUAL_FATAL(p2_vanishing_point_fit(&v, NULL, NULL, 2, two, NULL, 1e-10), P2_OK);
    const p2_vec3 meet = {{50, 5, 1}};
    CU_ASSERT(T_PROJ_DIST_VEC3(&v, &meet) < 1e-12);
}

/*
 * At the ML bound: endpoint noise sigma, M trials; the sample covariance
 * of the estimate in the tangent plane of the true v against the
 * function's own covariance (the inverse Fisher information at the
 * estimate, times sigma^2).  Its trace is within 3 standard errors of a
 * sample trace of M draws (about sqrt(2 / M) relative, 0.1 for M = 800 with
 * the 2-d spread).  The algebraic start, not ML, is worse by more than that
 * on this configuration (segments of unequal lengths): the test could fail.
 */
static void test_fit_ml_bound(void)
{
    t_rng r = {12};
    const p2_vec3 truth = {{1500.0, -300.0, 1.0}};
    enum { N = 20, M = 800 };
    double base[4 * N], seg[4 * N];
    t_segments_to(base, N, &truth, 800, 600, 0.0, &r);
    double u[3];
    t_unit(u, truth.v);
    double b[2][3];
    t_tangent(b, u);
    const double sigma = 0.5;
    double s11 = 0, s12 = 0, s22 = 0, c11 = 0, c22 = 0, c12 = 0;
    for (int t = 0; t < M; t++) {
        for (int i = 0; i < 4 * N; i++)
            seg[i] = base[i] + sigma * t_normal(&r);
        p2_vec3 v;
        p2_mat3 cov;
        CU_ASSERT_EQUAL_FATAL(p2_vanishing_point_fit(&v, &cov, NULL, N, seg, NULL, 1e-10), P2_OK);
        double w[3];
        t_unit(w, v.v);
        if (w[0] * u[0] + w[1] * u[1] + w[2] * u[2] < 0)
            for (int j = 0; j < 3; j++)
                w[j] = -w[j];
        double e1 = 0, e2 = 0;
        for (int j = 0; j < 3; j++)
            e1 += b[0][j] * (w[j] - u[j]), e2 += b[1][j] * (w[j] - u[j]);
        s11 += e1 * e1, s12 += e1 * e2, s22 += e2 * e2;
        double p11 = 0, p22 = 0, p12 = 0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                p11 += b[0][i] * cov.m[i][j] * b[0][j];
                p22 += b[1][i] * cov.m[i][j] * b[1][j];
                p12 += b[0][i] * cov.m[i][j] * b[1][j];
            }
        c11 += p11, c22 += p22, c12 += p12;
    }
    double emp = (s11 + s22) / M, bound = sigma * sigma * (c11 + c22) / M;
    CU_ASSERT(fabs(emp / bound - 1.0) < 0.15);
    if (getenv("T_VERBOSE"))
        printf("ML bound: empirical / bound %.3f\n", emp / bound);
    (void)s12, (void)c12;
}

/* a seeded similarity x -> k R x + t of the plane, and its action on
 * segments and homogeneous points */
static void sim_segments(double *out, const double *seg, size_t n, double k, double th,
                         const double t[2])
{
    double c = cos(th), s = sin(th);
    for (size_t i = 0; i < 2 * n; i++) {
        double x = seg[2 * i], y = seg[2 * i + 1];
        out[2 * i] = k * (c * x - s * y) + t[0];
        out[2 * i + 1] = k * (s * x + c * y) + t[1];
    }
}

static void sim_point(p2_vec3 *out, const p2_vec3 *v, double k, double th, const double t[2])
{
    double c = cos(th), s = sin(th);
    double x = v->v[0], y = v->v[1], w = v->v[2];
    /* scaled to stay in range: (R x + t w / k, w / k) */
    p2_vec3 r = {{c * x - s * y + t[0] * (w / k), s * x + c * y + t[1] * (w / k), w / k}};
    t_unit(out->v, r.v);
}

static void test_fit_frames(void)
{
    t_rng r = {13};
    const p2_vec3 vs[2] = {{{-700.0, 300.0, 1.0}}, {{1.0, 0.2, 0.0}}};
    const double ks[4] = {1e100, 1e-100, 3.7, 1e-3};
    for (int c = 0; c < 2; c++) {
        double seg[4 * 15], moved[4 * 15];
        t_segments_to(seg, 15, &vs[c], 640, 480, 0.3, &r);
        p2_vec3 v0;
        p2_mat3 cov0;
        double rms0;
        CU_ASSERT_EQUAL_FATAL(p2_vanishing_point_fit(&v0, &cov0, &rms0, 15, seg, NULL, 1e-10), P2_OK);
        for (int f = 0; f < 4; f++) {
            double k = ks[f], th = t_uniform(&r, -3, 3);
            /* a translation of 1e8 times the segments' size */
            const double t[2] = {1e8 * 640 * k, -1e8 * 480 * k};
            sim_segments(moved, seg, 15, k, th, t);
            p2_vec3 v, want;
            double rms;
            CU_ASSERT_EQUAL_FATAL(p2_vanishing_point_fit(&v, NULL, &rms, 15, moved, NULL, 1e-10), P2_OK);
            sim_point(&want, &v0, k, th, t);
            /* 1e8 of translation costs 8 digits of the endpoints */
            CU_ASSERT(T_PROJ_DIST_VEC3(&v, &want) < 1e-6);
            CU_ASSERT(fabs(rms / (k * rms0) - 1) < 1e-5);
        }
        /* weights: k w gives the answer of w */
        double w[15], w2[15];
        for (int i = 0; i < 15; i++)
            w[i] = t_uniform(&r, 0.5, 2), w2[i] = 1e-300 * w[i];
        p2_vec3 a, b;
        double ra, rb;
        CU_ASSERT_EQUAL_FATAL(p2_vanishing_point_fit(&a, NULL, &ra, 15, seg, w, 1e-10), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_vanishing_point_fit(&b, NULL, &rb, 15, seg, w2, 1e-10), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&a, &b) < 1e-13);
        CU_ASSERT(fabs(ra - rb) <= 1e-12 * ra);
    }
}

static void test_fit_errors(void)
{
    const double seg[12] = {0, 0, 10, 1, 0, 10, 10, 9, 5, 20, 30, 21};
    p2_vec3 v, v0 = {{7, 7, 7}};
    p2_mat3 cov;
    double rms;
    v = v0;
    T_STATUS(p2_vanishing_point_fit(NULL, NULL, NULL, 3, seg, NULL, 1e-10), P2_EINVAL);
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, NULL, NULL, 1e-10), P2_EINVAL);
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 1, seg, NULL, 1e-10), P2_EINVAL);
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, seg, NULL, -1), P2_EINVAL);
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, seg, NULL, NAN), P2_EINVAL);
    const double wneg[3] = {1, -1, 1}, wnan[3] = {1, NAN, 1}, wzero[3] = {1, 0, 0};
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, seg, wneg, 1e-10), P2_EINVAL);
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, seg, wnan, 1e-10), P2_ENONFINITE);
    double bad[12];
    memcpy(bad, seg, sizeof bad);
    bad[5] = INFINITY;
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, bad, NULL, 1e-10), P2_ENONFINITE);
    /* one segment of positive weight */
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, seg, wzero, 1e-10), P2_EDEGENERATE);
    /* a segment of zero length */
    memcpy(bad, seg, sizeof bad);
    bad[6] = bad[4], bad[7] = bad[5];
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, bad, NULL, 1e-10), P2_EDEGENERATE);
    /* all segments on one line: v free along it */
    const double line[12] = {0, 0, 1, 1, 3, 3, 5, 5, 10, 10, 12, 12};
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 3, line, NULL, 1e-10), P2_EDEGENERATE);
    /* all endpoints one point */
    const double point[8] = {2, 2, 2, 2, 2, 2, 2, 2};
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, 2, point, NULL, 1e-10), P2_EDEGENERATE);
    /* parallel segments 1e-200 long: the covariance of the ideal point for
     * 1-pixel noise is beyond a double */
    const double par[12] = {0, 0, 10, 0, 0, 5, 10, 5, 1, 9, 8, 9};
    double tiny[12];
    for (int i = 0; i < 12; i++)
        tiny[i] = 1e-200 * par[i];
    T_STATUS(p2_vanishing_point_fit(&v, &cov, NULL, 3, tiny, NULL, 1e-10), P2_ERANGE);
    CU_ASSERT_EQUAL(p2_vanishing_point_fit(&v, NULL, &rms, 3, tiny, NULL, 1e-10), P2_OK);
    /* a count that cannot be allocated */
    v = v0;
    T_STATUS(p2_vanishing_point_fit(&v, NULL, NULL, (size_t)-1 / 256, seg, NULL, 1e-10), P2_ENOMEM);
    T_UNTOUCHED(&v, &v0);
}

/* ---- the search -------------------------------------------------------- */

static void test_search_families(void)
{
    t_rng r = {21};
    const p2_vec3 vs[3] = {{{320.0, -2500.0, 1.0}}, {{3000.0, 260.0, 1.0}}, {{-0.8, 0.1, 0.0}}};
    const size_t per[3] = {60, 40, 25};
    enum { N = 160 };
    double seg[4 * N];
    int truth[N];
    size_t n = t_families(seg, truth, vs, per, 3, 35, 640, 480, 0.3, &r);
    CU_ASSERT_EQUAL_FATAL(n, (size_t)N);
    size_t count = 0;
    p2_vec3 vps[8];
    int lab[N];
    const p2_vp_options opt = {sizeof opt, 0, 0, 0.0, 7};
    CU_ASSERT_EQUAL_FATAL(p2_vanishing_points(&count, vps, lab, n, seg, 4, 1.5, &opt), P2_OK);
    CU_ASSERT_FATAL(count >= 3);
    /* the three families in order of support, each within its noise */
    for (int c = 0; c < 3; c++) {
        CU_ASSERT(t_vp_angle(&vps[c], &vs[c], 640, 480) < 0.01);
        size_t right = 0, wrong = 0;
        for (size_t i = 0; i < n; i++) {
            if (truth[i] == c)
                right += lab[i] == c;
            else
                wrong += lab[i] == c;
        }
        CU_ASSERT(right >= per[c] * 95 / 100);
        /* a random segment 5 to 25 long passes within t of a far point
         * with probability about t / (its half length): 35 outliers give a
         * few such per family, consistent by every measure */
        CU_ASSERT(wrong <= 8);
        if (getenv("T_VERBOSE"))
            printf("family %d: right %zu of %zu, wrong %zu, angle %g\n", c, right, per[c], wrong,
                   t_vp_angle(&vps[c], &vs[c], 640, 480));
    }
    /* the same seed, the same bytes */
    size_t count2 = 0;
    p2_vec3 vps2[8];
    int lab2[N];
    CU_ASSERT_EQUAL_FATAL(p2_vanishing_points(&count2, vps2, lab2, n, seg, 4, 1.5, &opt), P2_OK);
    CU_ASSERT(count2 == count && memcmp(vps, vps2, count * sizeof *vps) == 0);
    CU_ASSERT(memcmp(lab, lab2, sizeof lab) == 0);
    /* frames: the same families, and the same labels */
    const double ks[2] = {1e100, 1e-100};
    for (int f = 0; f < 2; f++) {
        double k = ks[f], th = t_uniform(&r, -3, 3);
        const double t[2] = {1e8 * 640 * k, 1e8 * 480 * k};
        double moved[4 * N];
        sim_segments(moved, seg, n, k, th, t);
        CU_ASSERT_EQUAL_FATAL(p2_vanishing_points(&count2, vps2, lab2, n, moved, 4, 1.5 * k, &opt), P2_OK);
        CU_ASSERT(count2 == count);
        size_t same = 0;
        for (size_t i = 0; i < n; i++)
            same += lab2[i] == lab[i];
        CU_ASSERT(same >= n - 2);
        for (size_t c = 0; c < 3 && c < count2; c++) {
            p2_vec3 want;
            sim_point(&want, &vps[c], k, th, t);
            CU_ASSERT(T_PROJ_DIST_VEC3(&vps2[c], &want) < 1e-4);
        }
    }
    /* one family asked: the best supported one */
    CU_ASSERT_EQUAL(p2_vanishing_points(&count2, vps2, NULL, n, seg, 1, 1.5, &opt), P2_OK);
    CU_ASSERT(count2 == 1 && t_vp_angle(&vps2[0], &vs[0], 640, 480) < 0.01);
}

static void test_search_errors(void)
{
    double seg[4 * 8];
    t_rng r = {22};
    const p2_vec3 v = {{100, 100, 1}};
    t_segments_to(seg, 8, &v, 640, 480, 0.0, &r);
    size_t count = 99;
    p2_vec3 vps[8];
    int lab[8];
    p2_vp_options opt = {sizeof opt, 0, 0, 0.0, 0};
    T_STATUS(p2_vanishing_points(NULL, vps, lab, 8, seg, 2, 1.0, NULL), P2_EINVAL);
    T_STATUS(p2_vanishing_points(&count, NULL, lab, 8, seg, 2, 1.0, NULL), P2_EINVAL);
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, NULL, 2, 1.0, NULL), P2_EINVAL);
    T_STATUS(p2_vanishing_points(&count, vps, lab, 1, seg, 2, 1.0, NULL), P2_EINVAL);
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, seg, 0, 1.0, NULL), P2_EINVAL);
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, seg, 9, 1.0, NULL), P2_EINVAL);
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, seg, 2, 0.0, NULL), P2_EINVAL);
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, seg, 2, INFINITY, NULL), P2_EINVAL);
    opt.size = 4;
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, seg, 2, 1.0, &opt), P2_EINVAL);
    opt.size = sizeof opt;
    opt.max_iter = -1;
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, seg, 2, 1.0, &opt), P2_EINVAL);
    opt.max_iter = 0, opt.min_support = 1;
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, seg, 2, 1.0, &opt), P2_EINVAL);
    opt.min_support = 0, opt.confidence = 1.0;
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, seg, 2, 1.0, &opt), P2_EINVAL);
    double bad[4 * 8];
    memcpy(bad, seg, sizeof bad);
    bad[9] = NAN;
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, bad, 2, 1.0, NULL), P2_ENONFINITE);
    for (int i = 0; i < 32; i++)
        bad[i] = 3.0;
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, bad, 2, 1.0, NULL), P2_EDEGENERATE);
    /* a threshold beyond a double in the segments' frame */
    double tiny[4 * 8];
    for (int i = 0; i < 32; i++)
        tiny[i] = 1e-200 * seg[i];
    T_STATUS(p2_vanishing_points(&count, vps, lab, 8, tiny, 2, 1e200, NULL), P2_ERANGE);
    T_STATUS(p2_vanishing_points(&count, vps, lab, (size_t)-1 / 256, seg, 2, 1.0, NULL), P2_ENOMEM);
    CU_ASSERT_EQUAL(count, 99u);
    /* too few segments for a family: none found, all outliers */
    opt.confidence = 0, opt.min_support = 20;
    CU_ASSERT_EQUAL(p2_vanishing_points(&count, vps, lab, 8, seg, 2, 1.0, &opt), P2_OK);
    CU_ASSERT(count == 0 && lab[0] == -1 && lab[7] == -1);
}

static CU_TestInfo tests[] = {
    {"fit: exact segments, finite and ideal", test_fit_exact},
    {"fit: at the ML bound", test_fit_ml_bound},
    {"fit: frames and weights", test_fit_frames},
    {"fit: errors", test_fit_errors},
    {"search: three families with outliers", test_search_families},
    {"search: errors", test_search_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_vanishing = {"vanishing", NULL, NULL, NULL, NULL, tests};
