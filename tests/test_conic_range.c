/* test_conic_range.c — the conic calls at the edges of the range: each
 * input the fuzzer found (tests/fuzz/corpus holds them too) as a named
 * test of the code or the finite result its page promises. */
#include <float.h>

#include "conic_testutil.h"

static int finite_n(const double *a, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(a[i]))
            return 0;
    return 1;
}

/* Three points on a line to far below the rounding of their conditioned
 * coordinates (x spread 1e99 beside y spread 1e232): collinear, not a
 * circle of infinite radius, for both fits. */
static void test_circle_collinear_at_rounding(void)
{
    const double xy[10] = {1.401207495564117e+99, 1.401207495564117e+99, 1.401207495564117e+99,
                           -9.9361157907245372e+232, 0, 0, 0, 0, 0, 0};
    const double xy3[6] = {0, 0, 0, 2.473897944003799e+149, -9.9221801757812501e-07, 0};
    double c[3], keep[3], rms = -1;
    memset(c, 0x5a, sizeof c);
    memcpy(keep, c, sizeof c);
    T_STATUS(p2_circle_fit(c, 5, xy, 0), P2_EDEGENERATE);
    T_STATUS(p2_circle_fit_geometric(c, &rms, 5, xy, 0), P2_EDEGENERATE);
    T_STATUS(p2_circle_fit(c, 3, xy3, 0), P2_EDEGENERATE);
    T_STATUS(p2_circle_fit_geometric(c, &rms, 3, xy3, 0), P2_EDEGENERATE);
    CU_ASSERT(memcmp(c, keep, sizeof c) == 0);
    CU_ASSERT_EQUAL(rms, -1);
}

/* A circle whose radius exceeds DBL_MAX: three points 1e300 apart with a
 * sagitta of 1e290 (far above rounding), r = L^2 / 2h ~ 5e309. */
static void test_circle_beyond_range(void)
{
    const double xy[6] = {-1e300, 0, 0, 1e290, 1e300, 0};
    double c[3], keep[3], rms = -1;
    memset(c, 0x5a, sizeof c);
    memcpy(keep, c, sizeof c);
    T_STATUS(p2_circle_fit(c, 3, xy, 0), P2_ERANGE);
    T_STATUS(p2_circle_fit_geometric(c, &rms, 3, xy, 0), P2_ERANGE);
    CU_ASSERT(memcmp(c, keep, sizeof c) == 0);
    CU_ASSERT_EQUAL(rms, -1);
    /* the same shape at 1e200 is in range: r = 5e209 */
    const double ok[6] = {-1e200, 0, 0, 1e190, 1e200, 0};
    CU_ASSERT_EQUAL_FATAL(p2_circle_fit(c, 3, ok, 0), P2_OK);
    CU_ASSERT(fabs(c[2] / 5e209 - 1) < 1e-12);
    CU_ASSERT_EQUAL_FATAL(p2_circle_fit_geometric(c, &rms, 3, ok, 0), P2_OK);
    CU_ASSERT(fabs(c[2] / 5e209 - 1) < 1e-12);
}

/* Points of subnormal spread: the conditioning cannot hold them
 * (P2_ERANGE, never P2_EDEGENERATE), for the four fits. */
static void test_fits_subnormal_spread(void)
{
    const double xy[10] = {-3.4090529563046012e-322, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    double tiny[12];
    for (int i = 0; i < 6; i++) {
        tiny[2 * i] = 1e-320 * cos(i);
        tiny[2 * i + 1] = 5e-321 * sin(i);
    }
    double p[5], c[3], rms;
    T_STATUS(p2_ellipse_fit(p, 5, xy, 0.5), P2_ERANGE);
    T_STATUS(p2_ellipse_fit_geometric(p, &rms, 5, xy, 0.5), P2_ERANGE);
    T_STATUS(p2_ellipse_fit(p, 6, tiny, 1e-12), P2_ERANGE);
    T_STATUS(p2_ellipse_fit_geometric(p, &rms, 6, tiny, 1e-12), P2_ERANGE);
    T_STATUS(p2_circle_fit(c, 6, tiny, 1e-12), P2_ERANGE);
    T_STATUS(p2_circle_fit_geometric(c, &rms, 6, tiny, 1e-12), P2_ERANGE);
}

/* A point near the centre of an ellipse 1e6 times longer than wide, far
 * below the resolution of its eccentric angle near pi/2: the foot and the
 * distance stay finite and right (-(b - |y1|), up to rounding). */
static void test_distance_deep_inside(void)
{
    const p2_mat3 c = {{{-1.9537595174180271e-286, -1.9537595174048111e-286,
                         -1.9537595174180271e-286},
                        {-1.9537595174180271e-286, -1.9537595174180271e-286, 0},
                        {0, 0, 9.75}}};
    const double x[2] = {-1.6301582033249998e-192, -20};
    double d, f[2], p[5];
    int kind;
    CU_ASSERT_EQUAL_FATAL(p2_conic_distance(&d, f, &c, x, 0), P2_OK);
    CU_ASSERT(isfinite(d) && finite_n(f, 2));
    CU_ASSERT_EQUAL_FATAL(p2_conic_axes(&kind, p, &c, 0), P2_OK);
    CU_ASSERT(d < 0 && fabs(-d / p[3] - 1) < 1e-9);
    /* the same point through the parametric call */
    double d2, f2[2];
    CU_ASSERT_EQUAL(p2_ellipse_distances(&d2, f2, 1, x, p), P2_OK);
    CU_ASSERT_EQUAL(d2, d);
}

/* Parallel lines whose offset gamma / mu1 and gap sqrt(-f'' / mu1)
 * overflow although the lines do not: finite unit lines, for the split and
 * for the tangents from a point (its component line). */
static void test_split_parallel_far(void)
{
    const p2_mat3 s = {{{0, 0, 0}, {0, -8.25, -8.9151762342055815e+255}, {-8.25, 0, 0}}};
    int kind;
    p2_vec3 l, m;
    CU_ASSERT_EQUAL_FATAL(p2_conic_split(&kind, &l, &m, &s, 1e-9), P2_OK);
    CU_ASSERT(finite_n(l.v, 3) && finite_n(m.v, 3));
    CU_ASSERT_EQUAL(kind, P2_CONIC_PROJ_LINE_PAIR);
    /* y = 0 and y = -2 * 4.4576e255 / 8.25 */
    CU_ASSERT(fabs(fabs(l.v[1]) - 1) < 1e-15 || fabs(fabs(m.v[1]) - 1) < 1e-15);
    const p2_mat3 t = {{{0, 0, -3.6363231533915746e-321},
                        {-1.4821969375237396e-323, 2.5, -1.4821969375237396e-323},
                        {-5.1382827167489641e-322, -7.8459100953961679e+298, 8}}};
    const p2_vec3 x = {{195.220947265625, -3.5054150506212227e-190, -3.4502345406850251e-190}};
    p2_vec3 tl[2];
    int count = 0;
    CU_ASSERT_EQUAL_FATAL(p2_conic_tangents_from_point(&count, tl, &t, &x, 1e-9), P2_OK);
    for (int i = 0; i < count; i++)
        CU_ASSERT(finite_n(tl[i].v, 3) && fabs(sqrt(tc_dot(&tl[i], &tl[i])) - 1) < 1e-15);
}

/* 26 + 2 k x y with a subnormal k (1.7e-316 in the unit matrix): a
 * hyperbola whose block A / |mu1| must be formed by division (1 / |mu1|
 * overflows); its tangents from a far point are finite. */
static void test_subnormal_block(void)
{
    const p2_mat3 c = {{{0, 8.6543238742526961e-315, 0},
                        {0, -1.4821969375237396e-323, 1.288523204353971e-320},
                        {-1.4821969375237396e-323, 0, 26}}};
    const p2_vec3 x = {{-1.0403586141764412e-253, 5.9800821597338637e+197,
                        -1.2769366091297192e+296}};
    const double tol = 1.288523204353971e-320;
    int proj, aff, count = -1;
    CU_ASSERT_EQUAL_FATAL(p2_conic_classify(&proj, &aff, &c, tol), P2_OK);
    CU_ASSERT_EQUAL(aff, P2_CONIC_HYPERBOLA);
    p2_vec3 l[2];
    CU_ASSERT_EQUAL_FATAL(p2_conic_tangents_from_point(&count, l, &c, &x, tol), P2_OK);
    for (int i = 0; i < count; i++)
        CU_ASSERT(finite_n(l[i].v, 3) && fabs(sqrt(tc_dot(&l[i], &l[i])) - 1) < 1e-15);
}

/* A failed pole leaves its output untouched (the conic is singular to
 * tol = 0 only by its rounding: adj C^ l is zero). */
static void test_pole_untouched(void)
{
    const p2_mat3 c = {{{2, -3.75, -3.75}, {-3.75, -3.75, -3.75}, {-3.75, -3.75, -3.75}}};
    const p2_vec3 l = {{-3.75, -3.75, -3.75}};
    p2_vec3 x, keep;
    memset(&x, 0x5a, sizeof x);
    keep = x;
    T_STATUS(p2_conic_pole(&x, &c, &l, 0), P2_EDEGENERATE);
    T_UNTOUCHED(&x, &keep);
}

/* d the same object as params (n = 5) and foot as xy: the result of
 * separate arrays (p2geom(3): outputs may alias inputs of their type). */
static void test_distances_aliasing(void)
{
    const double xy[10] = {0, 0, 0, 0, 0, 0, 0, 24.25, 24.25, 24.25};
    const double p[5] = {24.25, 24.25, 24.25, 24.25, 24.25};
    double d[5], foot[10], a[10], q[5];
    CU_ASSERT_EQUAL_FATAL(p2_ellipse_distances(d, foot, 5, xy, p), P2_OK);
    memcpy(q, p, sizeof q);
    memcpy(a, xy, sizeof a);
    CU_ASSERT_EQUAL_FATAL(p2_ellipse_distances(q, a, 5, a, q), P2_OK);
    CU_ASSERT(memcmp(q, d, sizeof d) == 0);
    CU_ASSERT(memcmp(a, foot, sizeof foot) == 0);
}

static CU_TestInfo tests[] = {
    {"circle fits: collinear at rounding is P2_EDEGENERATE", test_circle_collinear_at_rounding},
    {"circle fits: a radius beyond DBL_MAX is P2_ERANGE", test_circle_beyond_range},
    {"fits: a subnormal spread is P2_ERANGE", test_fits_subnormal_spread},
    {"distance: deep inside a thin ellipse, finite", test_distance_deep_inside},
    {"split and tangents: far parallel lines, finite", test_split_parallel_far},
    {"a subnormal quadratic block: a hyperbola, finite tangents", test_subnormal_block},
    {"pole: untouched on failure", test_pole_untouched},
    {"ellipse distances: outputs aliasing inputs", test_distances_aliasing},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic_range = {"conic_range", NULL, NULL, NULL, NULL, tests};
