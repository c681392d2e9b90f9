/* test_conic_fit.c — the conic through five points, the dual conic tangent
 * to five lines, the least-squares fit and the direct ellipse fit. */
#include <float.h>

#include "conic_testutil.h"

#define N_RANDOM 500
#define TOL 1e-12

static void test_five_points(void)
{
    t_rng r = {31};
    const double spans[] = {1.0, 1000.0, 1e-6};
    for (int t = 0; t < N_RANDOM; t++) {
        double span = spans[t % 3], off = t % 3 == 1 ? 500.0 : 0.0;
        p2_vec3 x[5];
        for (int i = 0; i < 5; i++) {
            double w = t_uniform(&r, 0.5, 2) * (i % 2 ? -1 : 1);
            x[i].v[0] = (off + span * t_uniform(&r, -1, 1)) * w;
            x[i].v[1] = (off + span * t_uniform(&r, -1, 1)) * w;
            x[i].v[2] = w;
        }
        p2_mat3 c;
        CU_ASSERT_EQUAL_FATAL(p2_conic_through_points(&c, x, TOL), P2_OK);
        CU_ASSERT_DOUBLE_EQUAL(t_norm_mat3(&c), 1.0, 4 * DBL_EPSILON);
        /* the figure: each point on C to 1e-12 relative */
        for (int i = 0; i < 5; i++)
            CU_ASSERT(tc_residual(&c, &x[i]) < 1e-12);
    }
    /* five points of the unit circle, one of them ideal-free, give it exactly */
    p2_vec3 x[5] = {{{1, 0, 1}}, {{0, 1, 1}}, {{-1, 0, 1}}, {{0, 2, -2}}, {{0.6, 0.8, 1}}};
    p2_mat3 c;
    const p2_mat3 circle = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}};
    CU_ASSERT_EQUAL(p2_conic_through_points(&c, x, TOL), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&c, &circle) < 1e-15);
    /* ideal points: the hyperbola x y = 1 through its asymptotic directions */
    p2_vec3 h[5] = {{{1, 0, 0}}, {{0, 1, 0}}, {{1, 1, 1}}, {{2, 0.5, 1}}, {{-1, -1, 1}}};
    const p2_mat3 xy1 = {{{0, 0.5, 0}, {0.5, 0, 0}, {0, 0, -1}}};
    CU_ASSERT_EQUAL(p2_conic_through_points(&c, h, TOL), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&c, &xy1) < 1e-15);
    /* three collinear points: the unique conic is a line pair, y (y - x - 1),
     * to rounding (its noise is of eps |C|; p2_conic_rank decides exact
     * zeros relative to the entries, so it is checked here directly) */
    p2_vec3 y[5] = {{{0, 0, 1}}, {{1, 0, 1}}, {{2, 0, 1}}, {{0, 1, 1}}, {{1, 2, 1}}};
    const p2_mat3 pair = {{{0, -0.5, 0}, {-0.5, 1, -0.5}, {0, -0.5, 0}}};
    CU_ASSERT_EQUAL(p2_conic_through_points(&c, y, TOL), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&c, &pair) < 1e-14);
}

static void test_five_points_degenerate(void)
{
    p2_mat3 c, keep;
    memset(&c, 0x5a, sizeof c);
    keep = c;
    /* four collinear points: a one-parameter family of line pairs */
    p2_vec3 a[5] = {{{0, 0, 1}}, {{1, 1, 1}}, {{2, 2, 1}}, {{-3, -3, 1}}, {{1, 0, 1}}};
    T_STATUS(p2_conic_through_points(&c, a, TOL), P2_EDEGENERATE);
    /* two coincident points (one of them scaled) */
    p2_vec3 b[5] = {{{0, 0, 1}}, {{1, 2, 1}}, {{-2, -4, -2}}, {{3, -1, 1}}, {{1, 5, 1}}};
    T_STATUS(p2_conic_through_points(&c, b, TOL), P2_EDEGENERATE);
    /* a zero vector is no point */
    p2_vec3 z[5] = {{{0, 0, 0}}, {{1, 2, 1}}, {{-2, 4, 1}}, {{3, -1, 1}}, {{1, 5, 1}}};
    T_STATUS(p2_conic_through_points(&c, z, TOL), P2_EDEGENERATE);
    T_STATUS(p2_dual_conic_through_lines(&c, z, TOL), P2_EDEGENERATE);
    /* four concurrent lines */
    p2_vec3 l[5] = {{{1, 0, 0}}, {{0, 1, 0}}, {{1, 1, 0}}, {{1, -2, 0}}, {{1, 1, 1}}};
    T_STATUS(p2_dual_conic_through_lines(&c, l, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&c, &keep);
}

/* Four points collinear up to an offset d: the fifth pivot of the system is
 * of the order of d, so the call refuses it for tol well above d and
 * accepts it below, and the conic found still contains the five points to
 * rounding (the null vector is backward stable whatever the conditioning). */
static void test_five_points_near_degenerate(void)
{
    const double ds[] = {1e-4, 1e-7};
    for (int k = 0; k < 2; k++) {
        double d = ds[k];
        p2_vec3 x[5] = {{{0, 0, 1}}, {{1, d, 1}}, {{2, -d, 1}}, {{3, 0.5 * d, 1}}, {{1, 1, 1}}};
        p2_mat3 c, keep;
        memset(&c, 0x5a, sizeof c);
        keep = c;
        T_STATUS(p2_conic_through_points(&c, x, 1e3 * d), P2_EDEGENERATE);
        T_UNTOUCHED(&c, &keep);
        CU_ASSERT_EQUAL_FATAL(p2_conic_through_points(&c, x, 1e-3 * d), P2_OK);
        for (int i = 0; i < 5; i++)
            CU_ASSERT(tc_residual(&c, &x[i]) < 1e-14);
    }
}

static void test_five_lines(void)
{
    t_rng r = {32};
    for (int t = 0; t < N_RANDOM; t++) {
        double p[5];
        p2_mat3 c = tc_ellipse(&r, p), dual, adj;
        p2_vec3 l[5];
        for (int i = 0; i < 5; i++) {
            p2_vec3 x = tc_on_axes(p, 1.2566 * i + t_uniform(&r, 0, 0.6), 0);
            CU_ASSERT_EQUAL_FATAL(p2_conic_tangent(&l[i], &c, &x, 1e-9), P2_OK);
        }
        CU_ASSERT_EQUAL_FATAL(p2_dual_conic_through_lines(&dual, l, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_conic_dual(&adj, &c), P2_OK);
        /* tangents of well-spread points of a moderate ellipse: the system
         * is well conditioned, a few hundred eps */
        CU_ASSERT(T_PROJ_DIST_MAT3(&dual, &adj) < 1e-11);
    }
}

static void sample_ellipse(double *xy, size_t n, const double p[5], double noise, t_rng *r,
                           double arc)
{
    for (size_t i = 0; i < n; i++) {
        p2_vec3 x = tc_on_axes(p, arc * (double)i / (double)n, 0);
        xy[2 * i] = x.v[0] + noise * t_normal(r);
        xy[2 * i + 1] = x.v[1] + noise * t_normal(r);
    }
}

static void test_fit(void)
{
    t_rng r = {33};
    double xy[2 * 200];
    for (int t = 0; t < 200; t++) {
        double p[5];
        p2_mat3 c = tc_ellipse(&r, p), f, e;
        size_t n = 6 + (size_t)(t % 50);
        sample_ellipse(xy, n, p, 0.0, &r, 6.2831853);
        CU_ASSERT_EQUAL_FATAL(p2_conic_fit(&f, n, xy, TOL), P2_OK);
        /* exact points: the conic itself, to the conditioning of the
         * squared (scatter) problem, cond^2 eps with cond ~ 100 */
        CU_ASSERT(T_PROJ_DIST_MAT3(&f, &c) < 1e-10);
        CU_ASSERT_EQUAL_FATAL(p2_conic_fit_ellipse(&e, n, xy, TOL), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&e, &c) < 1e-9);
        /* translating and scaling the data by a similarity changes nothing
         * but the coordinates (Hartley conditioning) */
        double xy2[2 * 200];
        for (size_t i = 0; i < 2 * n; i++)
            xy2[i] = 1000.0 + 250.0 * xy[i];
        CU_ASSERT_EQUAL(p2_conic_fit(&f, n, xy2, TOL), P2_OK);
        for (size_t i = 0; i < n; i++) {
            p2_vec3 x = {{xy2[2 * i], xy2[2 * i + 1], 1}};
            CU_ASSERT(tc_residual(&f, &x) < 1e-12);
        }
    }
    /* n = 5 exact points: the same conic as p2_conic_through_points */
    p2_vec3 x[5] = {{{1, 0, 1}}, {{0, 1, 1}}, {{-1, 0, 1}}, {{0, -1, 1}}, {{0.6, 0.8, 1}}};
    double pts[10];
    for (int i = 0; i < 5; i++) {
        pts[2 * i] = x[i].v[0];
        pts[2 * i + 1] = x[i].v[1];
    }
    p2_mat3 a, b;
    CU_ASSERT_EQUAL(p2_conic_fit(&a, 5, pts, TOL), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_through_points(&b, x, TOL), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&a, &b) < 1e-13);
}

static void test_fit_ellipse_is_ellipse(void)
{
    t_rng r = {34};
    double xy[2 * 100];
    for (int t = 0; t < 300; t++) {
        size_t n = 6 + (size_t)(t % 90);
        if (t % 3 == 0) { /* random clouds */
            for (size_t i = 0; i < 2 * n; i++)
                xy[i] = t_uniform(&r, -1, 1) * (i % 2 ? 1 : 5);
        } else if (t % 3 == 1) { /* a hyperbola branch, noisy */
            double p[5] = {1, 2, 1, 0.5, 0.3};
            for (size_t i = 0; i < n; i++) {
                p2_vec3 x = tc_on_axes(p, -1.5 + 3.0 * (double)i / (double)n, 1);
                xy[2 * i] = x.v[0] + 0.01 * t_normal(&r);
                xy[2 * i + 1] = x.v[1] + 0.01 * t_normal(&r);
            }
        } else { /* a short noisy arc of an ellipse */
            double p[5];
            tc_ellipse(&r, p);
            sample_ellipse(xy, n, p, 0.05, &r, 1.0);
        }
        p2_mat3 e, f;
        int proj = 0, aff = 0;
        CU_ASSERT_EQUAL_FATAL(p2_conic_fit_ellipse(&e, n, xy, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &e, 1e-14), P2_OK);
        CU_ASSERT(aff == P2_CONIC_ELLIPSE || aff == P2_CONIC_CIRCLE);
        CU_ASSERT_EQUAL(p2_conic_fit(&f, n, xy, TOL), P2_OK);
    }
}

static void test_fit_errors(void)
{
    double line[20], same[20], ok[12] = {1, 0, 0, 1, -1, 0, 0, -1, 0.6, 0.8, -0.8, 0.6};
    for (int i = 0; i < 10; i++) {
        line[2 * i] = i;
        line[2 * i + 1] = 2.0 * i + 1;
        same[2 * i] = 3;
        same[2 * i + 1] = -1;
    }
    p2_mat3 c, keep;
    memset(&c, 0x5a, sizeof c);
    keep = c;
    T_STATUS(p2_conic_fit(NULL, 6, ok, TOL), P2_EINVAL);
    T_STATUS(p2_conic_fit(&c, 6, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_fit(&c, 4, ok, TOL), P2_EINVAL);
    T_STATUS(p2_conic_fit(&c, 6, ok, -1), P2_EINVAL);
    T_STATUS(p2_conic_fit(&c, 10, line, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_fit(&c, 10, same, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_fit_ellipse(NULL, 6, ok, TOL), P2_EINVAL);
    T_STATUS(p2_conic_fit_ellipse(&c, 6, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_fit_ellipse(&c, 4, ok, TOL), P2_EINVAL); /* 5 is the ellipse through them */
    T_STATUS(p2_conic_fit_ellipse(&c, 6, ok, NAN), P2_EINVAL);
    T_STATUS(p2_conic_fit_ellipse(&c, 10, line, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_fit_ellipse(&c, 10, same, TOL), P2_EDEGENERATE);
    /* finite points whose conic a double cannot hold: x^2 + y^2 = r^2 has
     * r^2 / 1 beyond the range for r = 1e200 or 1e-200 (1e100 is fine) */
    const double scales[] = {1e100, 1e-100, 1e200, 1e-200};
    for (int k = 0; k < 4; k++) {
        double circ[16];
        for (int i = 0; i < 8; i++) {
            circ[2 * i] = scales[k] * cos(0.785398163397448 * i);
            circ[2 * i + 1] = scales[k] * sin(0.785398163397448 * i);
        }
        if (k < 2) {
            /* exact points: the circle to the rounding of the fit (1e-9,
             * the tolerance of the exact-data tests of this suite) */
            const p2_mat3 want = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -scales[k] * scales[k]}}};
            p2_mat3 f;
            int eq = 0;
            CU_ASSERT_EQUAL(p2_conic_fit(&f, 8, circ, TOL), P2_OK);
            CU_ASSERT(p2_mat3_proportional(&eq, &f, &want, 1e-9) == P2_OK && eq);
            CU_ASSERT_EQUAL(p2_conic_fit_ellipse(&f, 8, circ, TOL), P2_OK);
            CU_ASSERT(p2_mat3_proportional(&eq, &f, &want, 1e-9) == P2_OK && eq);
        } else {
            T_STATUS(p2_conic_fit(&c, 8, circ, TOL), P2_EDEGENERATE);
            T_STATUS(p2_conic_fit_ellipse(&c, 8, circ, TOL), P2_EDEGENERATE);
        }
    }
    p2_vec3 x[5] = {{{1, 0, 1}}, {{0, 1, 1}}, {{-1, 0, 1}}, {{0, -1, 1}}, {{0.6, 0.8, 1}}};
    T_STATUS(p2_conic_through_points(NULL, x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_through_points(&c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_through_points(&c, x, -1), P2_EINVAL);
    T_STATUS(p2_dual_conic_through_lines(NULL, x, TOL), P2_EINVAL);
    T_STATUS(p2_dual_conic_through_lines(&c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_dual_conic_through_lines(&c, x, INFINITY), P2_EINVAL);
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++) {
        for (int i = 0; i < 12; i++) {
            double pts[12];
            memcpy(pts, ok, sizeof pts);
            pts[i] = bad[b];
            T_STATUS(p2_conic_fit(&c, 6, pts, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_fit_ellipse(&c, 6, pts, TOL), P2_ENONFINITE);
        }
        for (int i = 0; i < 15; i++) {
            p2_vec3 y[5];
            memcpy(y, x, sizeof y);
            y[i / 3].v[i % 3] = bad[b];
            T_STATUS(p2_conic_through_points(&c, y, TOL), P2_ENONFINITE);
            T_STATUS(p2_dual_conic_through_lines(&c, y, TOL), P2_ENONFINITE);
        }
    }
    T_UNTOUCHED(&c, &keep);
}

static CU_TestInfo tests[] = {
    {"the conic through 5 points contains them to 1e-12", test_five_points},
    {"4 collinear or coincident points are degenerate", test_five_points_degenerate},
    {"near-collinear points below and above the tolerance", test_five_points_near_degenerate},
    {"the dual conic tangent to 5 lines is adj C", test_five_lines},
    {"least-squares fits recover exact conics", test_fit},
    {"the direct fit is always an ellipse", test_fit_ellipse_is_ellipse},
    {"NULL, n, NaN, Inf, bad tolerances, degenerate data", test_fit_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic_fit = {"conic_fit", NULL, NULL, NULL, NULL, tests};
