/* test_conic_frame.c — conics that hold in every frame: the class, rank,
 * centre, axes, split and vertex of C and of the conic moved by a random
 * similarity (scale 10^U(-100, 100), any rotation, translation up to 1e8
 * times the conic's size) agree; the 4K blob and the far-shifted ellipse. */
#include <float.h>
#include <stdio.h>

#include "conic_testutil.h"

#define N_TRIALS 400
#define PI 3.14159265358979323846

/* x = s R(th) u + t */
typedef struct {
    double s, th, t[2];
    double rho; /* |t| / (s * size): the translation in sizes of the conic */
} sim;

static sim random_sim(t_rng *r, double max_log_rho)
{
    sim g;
    g.s = pow(10.0, t_uniform(r, -100, 100));
    g.th = t_uniform(r, -PI, PI);
    g.rho = pow(10.0, t_uniform(r, 0, max_log_rho));
    double a = t_uniform(r, -PI, PI);
    g.t[0] = g.s * g.rho * cos(a);
    g.t[1] = g.s * g.rho * sin(a);
    return g;
}

static void sim_point(double out[2], const sim *g, const double u[2])
{
    double c = cos(g->th), s = sin(g->th);
    out[0] = g->s * (c * u[0] - s * u[1]) + g->t[0];
    out[1] = g->s * (s * u[0] + c * u[1]) + g->t[1];
}

/* ellipse or hyperbola parameters moved by g */
static void sim_params(double out[5], const sim *g, const double p[5])
{
    sim_point(out, g, p);
    out[2] = g->s * p[2];
    out[3] = g->s * p[3];
    out[4] = remainder(p[4] + g->th, PI);
}

/* the line through u with direction angle phi, moved by g: (n, -n.x) */
static p2_vec3 sim_line(const sim *g, const double u[2], double phi)
{
    double x[2];
    sim_point(x, g, u);
    double a = phi + g->th, n[2] = {-sin(a), cos(a)};
    p2_vec3 l = {{n[0], n[1], -(n[0] * x[0] + n[1] * x[1])}};
    return l;
}

static int rank_of_proj(int proj) { return proj <= 2 ? 3 : proj <= 4 ? 2 : 1; }

/* ellipses and hyperbolas: class, rank, centre, axes */
static void test_central_every_frame(void)
{
    t_rng r = {1101};
    const double tol = 1e-9;
    for (int t = 0; t < N_TRIALS; t++) {
        int hyp = t % 2, want = hyp ? P2_CONIC_HYPERBOLA : P2_CONIC_ELLIPSE;
        double p[5] = {0, 0, t_uniform(&r, 0.5, 2), t_uniform(&r, 0.5, 2),
                       t_uniform(&r, -1.5, 1.5)}, pm[5], q[5];
        if (!hyp && p[2] < p[3]) {
            double s = p[2];
            p[2] = p[3];
            p[3] = s;
        }
        sim g = random_sim(&r, 8);
        sim_params(pm, &g, p);
        p2_mat3 c;
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&c, want, pm), P2_OK);
        int proj = 0, aff = 0, rank = 0, kind = 0;
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &c, tol), P2_OK);
        CU_ASSERT_EQUAL(p2_conic_rank(&rank, &c, tol), P2_OK);
        /* up to 1e5 sizes away the class is certain; beyond, the centred
         * constant may be lost in rounding: the matrix is then within
         * rounding of the line pair at the centre, of lower rank */
        if (g.rho <= 1e5) {
            CU_ASSERT_EQUAL(aff, want);
            CU_ASSERT_EQUAL(rank, 3);
        } else {
            CU_ASSERT(aff == want || rank_of_proj(proj) < 3);
        }
        CU_ASSERT_EQUAL(rank, rank_of_proj(proj));
        /* centre: -A^-1 b, error ~ eps |x0| */
        p2_vec3 x, want_x = {{pm[0], pm[1], 1.0}};
        int rc = p2_conic_center(&x, &c, tol);
        /* far: the matrix may be within rounding of the point (or line
         * pair) at the centre, P2_ERANGE, or exactly it, P2_EDEGENERATE */
        CU_ASSERT(rc == P2_OK || (g.rho > 1e5 && (rc == P2_ERANGE || rc == P2_EDEGENERATE)));
        if (rc == P2_OK)
            CU_ASSERT(T_PROJ_DIST_VEC3(&x, &want_x) < 1e-13);
        /* axes: f' has relative rounding ~ 32 eps (1 + rho)^2 (a / b)^2, held
         * to 2^-20 (P2_ERANGE beyond), and the axes half of it */
        rc = p2_conic_axes(&kind, q, &c, tol);
        CU_ASSERT(rc == P2_OK || (g.rho > 1e3 && rc == P2_ERANGE)
                  || (g.rho > 1e5 && rc == P2_EDEGENERATE));
        if (rc != P2_OK)
            continue;
        CU_ASSERT_EQUAL(kind, want);
        double bound = 64 * DBL_EPSILON * (1 + g.rho) * (1 + g.rho) * 16 + 1e-13;
        CU_ASSERT(fabs(q[0] - pm[0]) <= 1e-13 * g.s * (1 + g.rho));
        CU_ASSERT(fabs(q[1] - pm[1]) <= 1e-13 * g.s * (1 + g.rho));
        CU_ASSERT(fabs(q[2] / pm[2] - 1) <= bound);
        CU_ASSERT(fabs(q[3] / pm[3] - 1) <= bound);
        double dth = remainder(q[4] - pm[4], PI);
        CU_ASSERT(fabs(dth) <= bound / fabs(p[2] - p[3]) + 1e-12);
        if (fabs(q[2] / pm[2] - 1) > bound)
            fprintf(stderr, "axes: rho %g rel %g bound %g\n", g.rho, q[2] / pm[2] - 1, bound);
    }
}

/* line pairs, complex pairs (a point), parallel lines, a line twice */
static void test_degenerate_every_frame(void)
{
    t_rng r = {1102};
    const double tol = 1e-9;
    for (int t = 0; t < N_TRIALS; t++) {
        sim g = random_sim(&r, 8);
        double u[2] = {t_uniform(&r, -1, 1), t_uniform(&r, -1, 1)}, w[2] = {0, 1};
        double phi = t_uniform(&r, -PI, PI), psi = phi + t_uniform(&r, 0.3, PI - 0.3);
        p2_vec3 l = sim_line(&g, u, phi), m = sim_line(&g, u, psi), l2 = sim_line(&g, w, phi);
        p2_mat3 cross, par, twice, point;
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&cross, &l, &m), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&par, &l, &l2), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&twice, &l, &l), P2_OK);
        /* the point = l x m: l l^T + m m^T */
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                point.m[i][j] = l.v[i] * l.v[j] + m.v[i] * m.v[j];
        int proj, aff, kind;
        p2_vec3 a, b, x;
        /* crossing lines: exact in every frame */
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &cross, tol), P2_OK);
        CU_ASSERT_EQUAL(aff, P2_CONIC_LINES_CROSSING);
        CU_ASSERT_EQUAL(p2_conic_split(&kind, &a, &b, &cross, tol), P2_OK);
        CU_ASSERT_EQUAL(kind, P2_CONIC_PROJ_LINE_PAIR);
        double d1 = fmax(T_PROJ_DIST_VEC3(&a, &l), T_PROJ_DIST_VEC3(&b, &m));
        double d2 = fmax(T_PROJ_DIST_VEC3(&a, &m), T_PROJ_DIST_VEC3(&b, &l));
        CU_ASSERT(fmin(d1, d2) < 1e-12);
        p2_vec3 lm = {{l.v[1] * m.v[2] - l.v[2] * m.v[1], l.v[2] * m.v[0] - l.v[0] * m.v[2],
                       l.v[0] * m.v[1] - l.v[1] * m.v[0]}};
        CU_ASSERT_EQUAL(p2_conic_vertex(&x, &cross, tol), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&x, &lm) < 1e-12);
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &point, tol), P2_OK);
        CU_ASSERT_EQUAL(aff, P2_CONIC_COMPLEX_LINES_CROSSING);
        CU_ASSERT_EQUAL(p2_conic_vertex(&x, &point, tol), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&x, &lm) < 1e-12);
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &twice, tol), P2_OK);
        CU_ASSERT_EQUAL(aff, P2_CONIC_REPEATED_LINE);
        /* parallel lines 1 apart, rho away, written with unit line vectors
         * (n, c) / |(n, c)|: their separation is a difference of 1 / c1 and
         * 1 / c2 of order 1 / rho^2, lost to rounding beyond ~1e4 (then the
         * matrix is a line twice) */
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &par, tol), P2_OK);
        CU_ASSERT(aff == P2_CONIC_LINES_PARALLEL || (g.rho > 1e4 && aff == P2_CONIC_REPEATED_LINE));
        if (aff == P2_CONIC_LINES_PARALLEL) {
            CU_ASSERT_EQUAL(p2_conic_split(&kind, &a, &b, &par, tol), P2_OK);
            d1 = fmax(T_PROJ_DIST_VEC3(&a, &l), T_PROJ_DIST_VEC3(&b, &l2));
            d2 = fmax(T_PROJ_DIST_VEC3(&a, &l2), T_PROJ_DIST_VEC3(&b, &l));
            CU_ASSERT(fmin(d1, d2) < 1e-12 * (1 + g.rho));
        }
    }
}

/* parabolas from vertex, axis and focal length, moved */
static void test_parabola_every_frame(void)
{
    t_rng r = {1103};
    for (int t = 0; t < N_TRIALS; t++) {
        sim g = random_sim(&r, 8);
        double v0[2] = {t_uniform(&r, -1, 1), t_uniform(&r, -1, 1)}, v[2];
        double phi = t_uniform(&r, -PI, PI) + g.th, f = g.s * t_uniform(&r, 0.2, 2);
        sim_point(v, &g, v0);
        const double d[2] = {cos(phi), sin(phi)};
        p2_mat3 c;
        CU_ASSERT_EQUAL_FATAL(p2_conic_parabola(&c, v, d, f), P2_OK);
        int proj, aff;
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &c, 1e-9), P2_OK);
        CU_ASSERT(aff == P2_CONIC_PARABOLA || (g.rho > 1e5 && aff == P2_CONIC_REPEATED_LINE));
        p2_vec3 x, axis = {{d[0], d[1], 0}};
        if (aff == P2_CONIC_PARABOLA) {
            CU_ASSERT_EQUAL(p2_conic_center(&x, &c, 1e-9), P2_OK);
            CU_ASSERT_EQUAL(x.v[2], 0.0);
            CU_ASSERT(T_PROJ_DIST_VEC3(&x, &axis) < 1e-12 * (1 + g.rho));
        }
    }
}

/* An ellipse with semi-axes 10 and 5 centred at (3000, 2000): a blob in a
 * 4K image.  The unit-Frobenius matrix has eigenvalues 1, ~1e-9, ~1e-9;
 * in its frame the ellipse is x^2 / 4 + y^2 = 1. */
static void test_4k_blob(void)
{
    const double p[5] = {3000, 2000, 10, 5, 0};
    p2_mat3 c;
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&c, P2_CONIC_ELLIPSE, p), P2_OK);
    for (int k = 0; k < 3; k++) {
        const double tols[3] = {0.0, 1e-12, 1e-8};
        double tol = tols[k], q[5];
        int proj, aff, rank, kind;
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &c, tol), P2_OK);
        CU_ASSERT_EQUAL(proj, P2_CONIC_PROJ_REAL);
        CU_ASSERT_EQUAL(aff, P2_CONIC_ELLIPSE);
        CU_ASSERT_EQUAL(p2_conic_rank(&rank, &c, tol), P2_OK);
        CU_ASSERT_EQUAL(rank, 3);
        p2_vec3 x, want = {{3000, 2000, 1}};
        CU_ASSERT_EQUAL(p2_conic_center(&x, &c, tol), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&x, &want) < 1e-15);
        CU_ASSERT_EQUAL(p2_conic_axes(&kind, q, &c, tol), P2_OK);
        CU_ASSERT_EQUAL(kind, P2_CONIC_ELLIPSE);
        /* f' is known to ~32 eps (3600 / 5)^2 ~ 4e-9 relative */
        CU_ASSERT_DOUBLE_EQUAL(q[0], 3000, 1e-9);
        CU_ASSERT_DOUBLE_EQUAL(q[1], 2000, 1e-9);
        CU_ASSERT_DOUBLE_EQUAL(q[2], 10, 10 * 4e-9);
        CU_ASSERT_DOUBLE_EQUAL(q[3], 5, 5 * 4e-9);
        CU_ASSERT_DOUBLE_EQUAL(q[4], 0, 1e-12);
    }
}

/* Semi-axes 0.5 and 0.1 at (1e6, 2e6): the constant term of the matrix is
 * ~4e14 and the centred constant -1 is below its rounding.  The matrix is
 * within rounding of the point at the centre, and says so; the axes and
 * the centre of an ellipse cannot be read from it: P2_ERANGE. */
static void test_far_shifted_ellipse(void)
{
    const double p[5] = {1e6, 2e6, 0.5, 0.1, 0.3};
    p2_mat3 c;
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&c, P2_CONIC_ELLIPSE, p), P2_OK);
    int proj, aff, kind = 42;
    double q[5] = {0}, qkeep[5] = {0};
    CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &c, 1e-9), P2_OK);
    CU_ASSERT(aff == P2_CONIC_ELLIPSE || aff == P2_CONIC_COMPLEX_LINES_CROSSING);
    T_STATUS(p2_conic_axes(&kind, q, &c, 1e-9), P2_ERANGE);
    CU_ASSERT_EQUAL(kind, 42);
    CU_ASSERT(memcmp(q, qkeep, sizeof q) == 0);
    p2_vec3 x, keep;
    memset(&x, 0x5a, sizeof x);
    keep = x;
    if (aff != P2_CONIC_ELLIPSE) {
        T_STATUS(p2_conic_center(&x, &c, 1e-9), P2_ERANGE);
        T_UNTOUCHED(&x, &keep);
    }
    /* 1e3 sizes nearer it holds again */
    const double pn[5] = {1e2, 2e2, 0.5, 0.1, 0.3};
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&c, P2_CONIC_ELLIPSE, pn), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_axes(&kind, q, &c, 1e-9), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(q[2], 0.5, 0.5 * 1e-7);
    CU_ASSERT_DOUBLE_EQUAL(q[3], 0.1, 0.1 * 1e-7);
}

/* the parabola constructor; and centres beyond the doubles */
static void test_parabola_and_range(void)
{
    const double v[2] = {0, 0}, d[2] = {0, 2}, zero[2] = {0, 0}, huge[2] = {1e300, 1e300};
    p2_mat3 c, keep;
    memset(&c, 0x5a, sizeof c);
    keep = c;
    T_STATUS(p2_conic_parabola(NULL, v, d, 1), P2_EINVAL);
    T_STATUS(p2_conic_parabola(&c, NULL, d, 1), P2_EINVAL);
    T_STATUS(p2_conic_parabola(&c, v, NULL, 1), P2_EINVAL);
    T_STATUS(p2_conic_parabola(&c, v, d, 0), P2_EINVAL);
    T_STATUS(p2_conic_parabola(&c, v, d, -1), P2_EINVAL);
    T_STATUS(p2_conic_parabola(&c, v, d, NAN), P2_ENONFINITE);
    const double nan2[2] = {NAN, 0}, inf2[2] = {0, INFINITY};
    T_STATUS(p2_conic_parabola(&c, nan2, d, 1), P2_ENONFINITE);
    T_STATUS(p2_conic_parabola(&c, v, inf2, 1), P2_ENONFINITE);
    T_STATUS(p2_conic_parabola(&c, v, zero, 1), P2_EDEGENERATE);
    T_STATUS(p2_conic_parabola(&c, huge, d, 1), P2_ERANGE);
    T_UNTOUCHED(&c, &keep);
    /* x^2 = 4 y: focus (0, 1), the curve through (2, 1) */
    CU_ASSERT_EQUAL_FATAL(p2_conic_parabola(&c, v, d, 1.0), P2_OK);
    const p2_mat3 want = {{{1, 0, 0}, {0, 0, -2}, {0, -2, 0}}};
    CU_ASSERT(T_PROJ_DIST_MAT3(&c, &want) < 1e-16);

    /* a centre beyond the doubles: block diag(1e-300, 1e-309), b = (0, 0.5) */
    p2_mat3 far = {{{1e-300, 0, 0}, {0, 1e-309, 0.5}, {0, 0.5, 1}}};
    int proj, aff, rank, kind;
    double q[5];
    p2_vec3 a, b;
    T_STATUS(p2_conic_classify(&proj, &aff, &far, 1e-9), P2_ERANGE);
    T_STATUS(p2_conic_rank(&rank, &far, 1e-9), P2_ERANGE);
    T_STATUS(p2_conic_center(&a, &far, 1e-9), P2_ERANGE);
    T_STATUS(p2_conic_axes(&kind, q, &far, 1e-9), P2_ERANGE);
    T_STATUS(p2_conic_split(&kind, &a, &b, &far, 1e-9), P2_ERANGE);
    T_STATUS(p2_conic_vertex(&a, &far, 1e-9), P2_ERANGE);
}

static CU_TestInfo tests[] = {
    {"the parabola constructor; centres beyond the doubles", test_parabola_and_range},
    {"ellipses and hyperbolas: the same class, centre, axes in every frame",
     test_central_every_frame},
    {"line pairs, points, parallel lines, a line twice in every frame",
     test_degenerate_every_frame},
    {"parabolas in every frame", test_parabola_every_frame},
    {"the 4K blob: semi-axes 10, 5 at (3000, 2000)", test_4k_blob},
    {"the far-shifted 0.5 x 0.1 ellipse: P2_ERANGE", test_far_shifted_ellipse},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic_frame = {"conic_frame", NULL, NULL, NULL, NULL, tests};
