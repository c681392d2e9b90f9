/* test_conic_ellipse.c — the ellipse and circle fits that return
 * parameters (computed in the data's frame), the ellipse from five points,
 * and point-ellipse distances against a dense sampling. */
#include <float.h>
#include <stdio.h>
#include <stdlib.h>

#include "conic_testutil.h"

#define PI 3.14159265358979323846

static void ellipse_points(double *xy, int n, const double p[5], double t0, double span,
                           double noise, t_rng *r)
{
    double cs = cos(p[4]), sn = sin(p[4]);
    for (int i = 0; i < n; i++) {
        double t = t0 + span * i / n, u = p[2] * cos(t), v = p[3] * sin(t);
        xy[2 * i] = p[0] + cs * u - sn * v + noise * (r ? t_normal(r) : 0);
        xy[2 * i + 1] = p[1] + sn * u + cs * v + noise * (r ? t_normal(r) : 0);
    }
}

/* theta of an axis: a direction, compared modulo pi */
static double angle_err(double a, double b) { return fabs(remainder(a - b, PI)); }

/* The case: semi-axes 0.5 and 0.1 centred at (1e6, 2e6), where the
 * conic's matrix cannot hold the ellipse (p2_conic_axes says P2_ERANGE):
 * the parametric fits give centre and axes to 1e-7 relative (to b). */
static void test_far_shifted_fit(void)
{
    const double p[5] = {1e6, 2e6, 0.5, 0.1, 0.3};
    double xy[2 * 24], q[5], g[5], rms = -1;
    ellipse_points(xy, 24, p, 0.1, 2 * PI, 0, NULL);
    CU_ASSERT_EQUAL_FATAL(p2_ellipse_fit(q, 24, xy, 1e-12), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_ellipse_fit_geometric(g, &rms, 24, xy, 1e-12), P2_OK);
    for (int k = 0; k < 2; k++) {
        const double *r = k ? g : q;
        CU_ASSERT(fabs(r[0] - p[0]) <= 1e-7 * p[3]);
        CU_ASSERT(fabs(r[1] - p[1]) <= 1e-7 * p[3]);
        CU_ASSERT(fabs(r[2] / p[2] - 1) <= 1e-7);
        CU_ASSERT(fabs(r[3] / p[3] - 1) <= 1e-7);
        CU_ASSERT(angle_err(r[4], p[4]) <= 1e-7);
    }
    /* the points carry rounding of eps 2e6 ~ 4e-10 */
    CU_ASSERT(rms >= 0 && rms < 1e-9);
    /* and the 5-point ellipse there too */
    ellipse_points(xy, 5, p, 0.1, 2 * PI, 0, NULL);
    CU_ASSERT_EQUAL(p2_ellipse_fit(q, 5, xy, 1e-12), P2_OK);
    CU_ASSERT(fabs(q[2] / p[2] - 1) <= 1e-7);
}

/* A fit of the moved points is the moved fit: random similarities of
 * scale 10^U(-100, 100), translation up to 1e8 sizes. */
static void test_fit_every_frame(void)
{
    t_rng r = {1201};
    for (int t = 0; t < 200; t++) {
        double s = pow(10.0, t_uniform(&r, -100, 100)), th = t_uniform(&r, -PI, PI);
        double rho = pow(10.0, t_uniform(&r, 0, 8)), a = t_uniform(&r, -PI, PI);
        double p[5] = {s * rho * cos(a), s * rho * sin(a), s * t_uniform(&r, 1.2, 2),
                       s * t_uniform(&r, 0.5, 1), th};
        double xy[2 * 30], q[5], g[5], c[3], cg[3];
        ellipse_points(xy, 30, p, t_uniform(&r, 0, 6), 2 * PI, 0, NULL);
        /* the data's own rounding: eps (1 + rho) sizes */
        double e = 1e-13 * (1 + rho * 1e-3) + 64 * DBL_EPSILON * rho;
        CU_ASSERT_EQUAL_FATAL(p2_ellipse_fit(q, 30, xy, 1e-12), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_ellipse_fit_geometric(g, NULL, 30, xy, 1e-12), P2_OK);
        for (int k = 0; k < 2; k++) {
            const double *f = k ? g : q;
            CU_ASSERT(fabs(f[0] - p[0]) <= 1e3 * e * p[3]);
            CU_ASSERT(fabs(f[1] - p[1]) <= 1e3 * e * p[3]);
            CU_ASSERT(fabs(f[2] / p[2] - 1) <= 1e3 * e);
            CU_ASSERT(fabs(f[3] / p[3] - 1) <= 1e3 * e);
            CU_ASSERT(angle_err(f[4], p[4]) <= 1e4 * e);
        }
        /* circles: the same with a = b */
        p[3] = p[2];
        ellipse_points(xy, 30, p, t_uniform(&r, 0, 6), t_uniform(&r, 0.5, 6), 0, NULL);
        CU_ASSERT_EQUAL_FATAL(p2_circle_fit(c, 30, xy, 1e-12), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_circle_fit_geometric(cg, NULL, 30, xy, 1e-12), P2_OK);
        for (int k = 0; k < 2; k++) {
            const double *f = k ? cg : c;
            CU_ASSERT(fabs(f[0] - p[0]) <= 1e3 * e * p[2]);
            CU_ASSERT(fabs(f[1] - p[1]) <= 1e3 * e * p[2]);
            CU_ASSERT(fabs(f[2] / p[2] - 1) <= 1e3 * e);
        }
    }
}

/* five points: the ellipse through them; a hyperbola's five points are no
 * ellipse */
static void test_five_points(void)
{
    const double p[5] = {1, -2, 3, 1, 0.4};
    double xy[10], q[5];
    ellipse_points(xy, 5, p, 0.3, 2 * PI, 0, NULL);
    p2_mat3 c;
    CU_ASSERT_EQUAL_FATAL(p2_conic_fit_ellipse(&c, 5, xy, 1e-12), P2_OK);
    for (int i = 0; i < 5; i++) {
        p2_vec3 x = {{xy[2 * i], xy[2 * i + 1], 1}};
        CU_ASSERT(tc_residual(&c, &x) < 1e-14);
    }
    CU_ASSERT_EQUAL(p2_ellipse_fit(q, 5, xy, 1e-12), P2_OK);
    for (int i = 0; i < 4; i++)
        CU_ASSERT_DOUBLE_EQUAL(q[i], p[i], 1e-12);
    /* x y = 1 */
    const double hyp[10] = {1, 1, 2, 0.5, 4, 0.25, -1, -1, -2, -0.5};
    p2_mat3 keep;
    memset(&c, 0x5a, sizeof c);
    keep = c;
    T_STATUS(p2_conic_fit_ellipse(&c, 5, hyp, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_ellipse_fit(q, 5, hyp, 1e-12), P2_EDEGENERATE);
    T_UNTOUCHED(&c, &keep);
}

/* the distance to dense samples of the ellipse, refined by a parabola
 * through the best three: exact to ~(a dt)^4, far below 1e-9 */
static double brute_distance(const double p[5], const double x[2])
{
    const int m = 400000;
    double cs = cos(p[4]), sn = sin(p[4]), best = HUGE_VAL;
    int ib = 0;
    for (int i = 0; i < m; i++) {
        double t = 2 * PI * i / m, u = p[2] * cos(t), v = p[3] * sin(t);
        double dx = p[0] + cs * u - sn * v - x[0], dy = p[1] + sn * u + cs * v - x[1];
        double d2 = dx * dx + dy * dy;
        if (d2 < best) {
            best = d2;
            ib = i;
        }
    }
    /* golden-section on the bracket around the best sample */
    double lo = 2 * PI * (ib - 1) / m, hi = 2 * PI * (ib + 1) / m;
    for (int k = 0; k < 100; k++) {
        double t1 = lo + (hi - lo) * 0.381966, t2 = lo + (hi - lo) * 0.618034, d[2];
        for (int j = 0; j < 2; j++) {
            double t = j ? t2 : t1, u = p[2] * cos(t), v = p[3] * sin(t);
            double dx = p[0] + cs * u - sn * v - x[0], dy = p[1] + sn * u + cs * v - x[1];
            d[j] = dx * dx + dy * dy;
        }
        if (d[0] < d[1])
            hi = t2;
        else
            lo = t1;
    }
    double t = 0.5 * (lo + hi), u = p[2] * cos(t), v = p[3] * sin(t);
    return hypot(p[0] + cs * u - sn * v - x[0], p[1] + sn * u + cs * v - x[1]);
}

static void test_distances(void)
{
    t_rng r = {1202};
    for (int t = 0; t < 40; t++) {
        double p[5] = {t_uniform(&r, -2, 2), t_uniform(&r, -2, 2), t_uniform(&r, 0.5, 2),
                       t_uniform(&r, 0.2, 2), t_uniform(&r, -1.5, 1.5)};
        if (t % 10 == 0)
            p[3] = p[2]; /* circles: exact */
        double x[2] = {p[0] + t_uniform(&r, -4, 4), p[1] + t_uniform(&r, -4, 4)};
        if (t % 7 == 0) { /* inside */
            x[0] = p[0] + 0.3 * p[3] * cos(t);
            x[1] = p[1] + 0.3 * p[3] * sin(t);
        }
        double d, foot[2];
        CU_ASSERT_EQUAL_FATAL(p2_ellipse_distances(&d, foot, 1, x, p), P2_OK);
        double bd = brute_distance(p, x);
        CU_ASSERT(fabs(fabs(d) - bd) <= 1e-9 * fmax(bd, p[3]));
        if (fabs(fabs(d) - bd) > 1e-9 * fmax(bd, p[3]))
            fprintf(stderr, "distance %.17g brute %.17g\n", d, bd);
        CU_ASSERT_DOUBLE_EQUAL(hypot(foot[0] - x[0], foot[1] - x[1]), fabs(d), 1e-12);
        /* the same through the conic's matrix */
        p2_mat3 c;
        double dc, fc[2];
        CU_ASSERT_EQUAL_FATAL(
            p2_conic_from_axes(&c, p[2] == p[3] ? P2_CONIC_CIRCLE : P2_CONIC_ELLIPSE, p), P2_OK);
        CU_ASSERT_EQUAL(p2_conic_distance(&dc, fc, &c, x, 1e-12), P2_OK);
        CU_ASSERT(fabs(dc - d) <= 1e-9 * fmax(bd, p[3]));
    }
    /* a circle is exact; the centre of a circle is at distance r */
    const double circle[5] = {1, 2, 3, 3, 0}, at[2] = {1, 2}, out[2] = {1, 7};
    double d[2], xy[4] = {at[0], at[1], out[0], out[1]};
    CU_ASSERT_EQUAL(p2_ellipse_distances(d, NULL, 2, xy, circle), P2_OK);
    CU_ASSERT_EQUAL(d[0], -3.0);
    CU_ASSERT_EQUAL(d[1], 2.0);
}

static void test_errors(void)
{
    double xy[12] = {0, 0, 1, 0, 2, 0, 3, 0, 4, 0, 5, 0}, q[5], c[3], d[6];
    const double p[5] = {0, 0, 2, 1, 0};
    T_STATUS(p2_ellipse_fit(NULL, 6, xy, 0), P2_EINVAL);
    T_STATUS(p2_ellipse_fit(q, 6, NULL, 0), P2_EINVAL);
    T_STATUS(p2_ellipse_fit(q, 4, xy, 0), P2_EINVAL);
    T_STATUS(p2_ellipse_fit(q, 6, xy, -1), P2_EINVAL);
    T_STATUS(p2_ellipse_fit(q, 6, xy, 0), P2_EDEGENERATE); /* collinear */
    T_STATUS(p2_ellipse_fit_geometric(NULL, NULL, 6, xy, 0), P2_EINVAL);
    T_STATUS(p2_ellipse_fit_geometric(q, NULL, 6, NULL, 0), P2_EINVAL);
    T_STATUS(p2_ellipse_fit_geometric(q, NULL, 4, xy, 0), P2_EINVAL);
    T_STATUS(p2_ellipse_fit_geometric(q, NULL, 6, xy, NAN), P2_EINVAL);
    T_STATUS(p2_ellipse_fit_geometric(q, NULL, 6, xy, 0), P2_EDEGENERATE);
    T_STATUS(p2_circle_fit(NULL, 6, xy, 0), P2_EINVAL);
    T_STATUS(p2_circle_fit(c, 6, NULL, 0), P2_EINVAL);
    T_STATUS(p2_circle_fit(c, 2, xy, 0), P2_EINVAL);
    T_STATUS(p2_circle_fit(c, 6, xy, -1), P2_EINVAL);
    T_STATUS(p2_circle_fit(c, 6, xy, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_circle_fit_geometric(NULL, NULL, 6, xy, 0), P2_EINVAL);
    T_STATUS(p2_circle_fit_geometric(c, NULL, 6, NULL, 0), P2_EINVAL);
    T_STATUS(p2_circle_fit_geometric(c, NULL, 2, xy, 0), P2_EINVAL);
    T_STATUS(p2_circle_fit_geometric(c, NULL, 6, xy, -1), P2_EINVAL);
    T_STATUS(p2_circle_fit_geometric(c, NULL, 6, xy, 1e-12), P2_EDEGENERATE);
    double same[6] = {1, 1, 1, 1, 1, 1};
    T_STATUS(p2_circle_fit(c, 3, same, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_ellipse_distances(NULL, NULL, 6, xy, p), P2_EINVAL);
    T_STATUS(p2_ellipse_distances(d, NULL, 6, NULL, p), P2_EINVAL);
    T_STATUS(p2_ellipse_distances(d, NULL, 6, xy, NULL), P2_EINVAL);
    const double pbad[5] = {0, 0, 0, 1, 0}, pnan[5] = {0, 0, NAN, 1, 0};
    T_STATUS(p2_ellipse_distances(d, NULL, 6, xy, pbad), P2_EINVAL);
    T_STATUS(p2_ellipse_distances(d, NULL, 6, xy, pnan), P2_ENONFINITE);
    p2_mat3 ell, hyp = {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}}, par = {{{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}};
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&ell, P2_CONIC_ELLIPSE, p), P2_OK);
    double dd, f[2];
    T_STATUS(p2_conic_distance(NULL, f, &ell, xy, 0), P2_EINVAL);
    T_STATUS(p2_conic_distance(&dd, f, NULL, xy, 0), P2_EINVAL);
    T_STATUS(p2_conic_distance(&dd, f, &ell, NULL, 0), P2_EINVAL);
    T_STATUS(p2_conic_distance(&dd, f, &ell, xy, -1), P2_EINVAL);
    /* a line pair x^2 - y^2 = 0 has no distance of its own (a hyperbola
     * and a parabola do: test_conic_distance.c) */
    p2_mat3 pair = {{{1, 0, 0}, {0, -1, 0}, {0, 0, 0}}};
    T_STATUS(p2_conic_distance(&dd, f, &pair, xy, 0), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(p2_conic_distance(&dd, f, &hyp, xy, 0), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_distance(&dd, f, &par, xy, 0), P2_OK);
    const double pfar[5] = {1e6, 2e6, 0.5, 0.1, 0.3};
    p2_mat3 far;
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&far, P2_CONIC_ELLIPSE, pfar), P2_OK);
    T_STATUS(p2_conic_distance(&dd, f, &far, xy, 0), P2_ERANGE);
    const double bad[] = {NAN, INFINITY};
    for (int b = 0; b < 2; b++) {
        double xn[12];
        memcpy(xn, xy, sizeof xn);
        xn[3] = bad[b];
        T_STATUS(p2_ellipse_fit(q, 6, xn, 0), P2_ENONFINITE);
        T_STATUS(p2_ellipse_fit_geometric(q, NULL, 6, xn, 0), P2_ENONFINITE);
        T_STATUS(p2_circle_fit(c, 6, xn, 0), P2_ENONFINITE);
        T_STATUS(p2_circle_fit_geometric(c, NULL, 6, xn, 0), P2_ENONFINITE);
        T_STATUS(p2_ellipse_distances(d, NULL, 6, xn, p), P2_ENONFINITE);
        T_STATUS(p2_conic_distance(&dd, f, &ell, xn + 2, 0), P2_ENONFINITE);
        p2_mat3 en = ell;
        en.m[1][1] = bad[b];
        T_STATUS(p2_conic_distance(&dd, f, &en, xy, 0), P2_ENONFINITE);
    }
}

/* noisy arcs: the geometric fits never do worse than their start on the
 * geometric cost */
static void test_geometric_improves(void)
{
    t_rng r = {1203};
    const double p[5] = {10, -5, 3, 1, 0.6};
    for (int t = 0; t < 20; t++) {
        double xy[2 * 40], q[5], g[5], rms, d[40];
        ellipse_points(xy, 40, p, t_uniform(&r, 0, 6), t < 10 ? PI / 2 : 2 * PI, 0.01, &r);
        CU_ASSERT_EQUAL_FATAL(p2_ellipse_fit(q, 40, xy, 1e-12), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_ellipse_fit_geometric(g, &rms, 40, xy, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(p2_ellipse_distances(d, NULL, 40, xy, q), P2_OK);
        double s = 0;
        for (int i = 0; i < 40; i++)
            s += d[i] * d[i];
        CU_ASSERT(rms <= sqrt(s / 40) * (1 + 1e-12));
        double c[3], cg[3], crms;
        CU_ASSERT_EQUAL_FATAL(p2_circle_fit(c, 40, xy, 1e-12), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_circle_fit_geometric(cg, &crms, 40, xy, 1e-12), P2_OK);
        double sc = 0;
        for (int i = 0; i < 40; i++) {
            double e = hypot(xy[2 * i] - c[0], xy[2 * i + 1] - c[1]) - c[2];
            sc += e * e;
        }
        CU_ASSERT(crms <= sqrt(sc / 40) * (1 + 1e-12));
    }
}

static CU_TestInfo tests[] = {
    {"the far-shifted 0.5 x 0.1 ellipse: fits to 1e-7", test_far_shifted_fit},
    {"fits of moved points are the moved fits", test_fit_every_frame},
    {"the ellipse through 5 points; 5 points of a hyperbola", test_five_points},
    {"distances against a dense sampling, to 1e-9", test_distances},
    {"geometric fits do not increase the geometric cost", test_geometric_improves},
    {"NULL, sizes, NaN, collinear and non-ellipses", test_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic_ellipse = {"conic_ellipse", NULL, NULL, NULL, NULL, tests};
