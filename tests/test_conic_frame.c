/* test_conic_frame.c — conics that hold in every frame: the class, rank,
 * centre, axes, split and vertex of C and of the conic moved by a random
 * similarity (scale 10^U(-100, 100), any rotation, translation up to 1e8
 * times the conic's size) agree; the 4K blob and the far-shifted ellipse. */
#include <float.h>
#include <stdio.h>

#include "conic_testutil.h"

#define N_TRIALS 400
#define PI 3.14159265358979323846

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
    p2_vec3 two[2], pt = {{0, 0, 1}};
    T_STATUS(p2_conic_tangents_from_point(&kind, two, &far, &pt, 1e-9), P2_ERANGE);
}

/* degenerate conics answered: the tangents from a point to a line pair
 * are its component through the point (both at the vertex), else the line
 * to the vertex; the polar of a point w.r.t. a line pair is the line
 * through the vertex harmonic to it */
static void test_degenerate_answers(void)
{
    const p2_vec3 lx = {{1, 0, -1}}, ly = {{0, 1, -2}}; /* x = 1, y = 2 */
    p2_mat3 pair;
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&pair, &lx, &ly), P2_OK);
    p2_vec3 l[2], on = {{1, 5, 1}}, vtx = {{1, 2, 1}}, off = {{3, 3, 1}};
    int count = 0;
    CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, l, &pair, &on, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(count, 1);
    CU_ASSERT(T_PROJ_DIST_VEC3(&l[0], &lx) < 1e-15);
    CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, l, &pair, &vtx, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(count, 2);
    CU_ASSERT(fmin(T_PROJ_DIST_VEC3(&l[0], &lx), T_PROJ_DIST_VEC3(&l[0], &ly)) < 1e-15);
    CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, l, &pair, &off, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(count, 1);
    /* from (3, 3) to the vertex (1, 2): x - 2y + 3 = 0 */
    const p2_vec3 tv = {{1, -2, 3}}, to_vertex = {{1, 2, -5}};
    CU_ASSERT(T_PROJ_DIST_VEC3(&l[0], &tv) < 1e-15);
    /* polar of (3, 3): C x with C = lx ly^T + ly lx^T: (ly.x) lx + (lx.x) ly
     * = 1 lx + 2 ly = (1, 2, -5): through the vertex (1, 2) */
    p2_vec3 pl;
    CU_ASSERT_EQUAL(p2_conic_polar(&pl, &pair, &off, 1e-12), P2_OK);
    CU_ASSERT(T_PROJ_DIST_VEC3(&pl, &to_vertex) < 1e-15);
    /* the vertex has no polar */
    T_STATUS(p2_conic_polar(&pl, &pair, &vtx, 1e-12), P2_EDEGENERATE);
    /* in another frame, the same answers moved */
    const double s = 1e-40;
    p2_vec3 lx2 = {{1, 0, -1e6}}, ly2 = {{0, 1, -2e6}}, on2 = {{1e6, 5e6, 1}};
    for (int i = 0; i < 3; i++) {
        lx2.v[i] *= s;
        ly2.v[i] *= s;
    }
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&pair, &lx2, &ly2), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, l, &pair, &on2, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(count, 1);
    CU_ASSERT(T_PROJ_DIST_VEC3(&l[0], &lx2) < 1e-15);
}

/* box, curvature and harmonic conjugates */
static void test_tools(void)
{
    t_rng r = {1104};
    for (int t = 0; t < 50; t++) {
        double s = pow(10.0, t_uniform(&r, -50, 50));
        double p[5] = {s * t_uniform(&r, -1e4, 1e4), s * t_uniform(&r, -1e4, 1e4),
                       s * t_uniform(&r, 1, 2), s * t_uniform(&r, 0.2, 1), t_uniform(&r, -3, 3)};
        double box[4], lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
        CU_ASSERT_EQUAL_FATAL(p2_ellipse_bbox(box, p), P2_OK);
        for (int i = 0; i < 20000; i++) {
            double a = 2 * PI * i / 20000, u = p[2] * cos(a), v = p[3] * sin(a);
            double x = p[0] + cos(p[4]) * u - sin(p[4]) * v, y = p[1] + sin(p[4]) * u + cos(p[4]) * v;
            lo[0] = fmin(lo[0], x);
            lo[1] = fmin(lo[1], y);
            hi[0] = fmax(hi[0], x);
            hi[1] = fmax(hi[1], y);
        }
        /* sampling misses the extreme by <= a (pi / 20000)^2 / 2 */
        double e = p[2] * 2e-8 + 1e-12 * (fabs(p[0]) + fabs(p[1]));
        CU_ASSERT(box[0] <= lo[0] + 1e-15 * fabs(p[0]) && box[0] >= lo[0] - e);
        CU_ASSERT(box[3] >= hi[1] - 1e-15 * fabs(p[1]) && box[3] <= hi[1] + e);
        /* curvature at the end of the major axis: a / b^2, of the minor b / a^2 */
        p2_mat3 c;
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&c, P2_CONIC_ELLIPSE, p), P2_OK);
        double k, va[2] = {p[0] + p[2] * cos(p[4]), p[1] + p[2] * sin(p[4])};
        double vb[2] = {p[0] - p[3] * sin(p[4]), p[1] + p[3] * cos(p[4])};
        CU_ASSERT_EQUAL(p2_conic_curvature(&k, &c, va, 1e-12), P2_OK);
        CU_ASSERT(fabs(k * p[3] * p[3] / p[2] - 1) < 1e-9);
        CU_ASSERT_EQUAL(p2_conic_curvature(&k, &c, vb, 1e-12), P2_OK);
        CU_ASSERT(fabs(k * p[2] * p[2] / p[3] - 1) < 1e-9);
    }
    /* a parabola at its vertex: 1 / (2 f) */
    const double v[2] = {3, 4}, d[2] = {1, 1};
    p2_mat3 par;
    double k;
    CU_ASSERT_EQUAL_FATAL(p2_conic_parabola(&par, v, d, 0.25), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_curvature(&k, &par, v, 1e-12), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(k, 2.0, 1e-13);
    /* at the centre there is no tangent */
    const double circ[5] = {1, 1, 2, 2, 0}, ctr[2] = {1, 1};
    p2_mat3 cc;
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&cc, P2_CONIC_CIRCLE, circ), P2_OK);
    T_STATUS(p2_conic_curvature(&k, &cc, ctr, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_conic_curvature(NULL, &cc, ctr, 1e-12), P2_EINVAL);
    T_STATUS(p2_conic_curvature(&k, NULL, ctr, 1e-12), P2_EINVAL);
    T_STATUS(p2_conic_curvature(&k, &cc, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_conic_curvature(&k, &cc, ctr, -1), P2_EINVAL);
    const double nan2[2] = {NAN, 0};
    T_STATUS(p2_conic_curvature(&k, &cc, nan2, 1e-12), P2_ENONFINITE);
    p2_mat3 zero = {{{0}}};
    T_STATUS(p2_conic_curvature(&k, &zero, ctr, 1e-12), P2_EDEGENERATE);
    const p2_mat3 far = {{{1e-300, 0, 0}, {0, 1e-309, 0.5}, {0, 0.5, 1}}};
    T_STATUS(p2_conic_curvature(&k, &far, ctr, 1e-12), P2_ERANGE);
    double box[4];
    const double pbad[5] = {0, 0, -1, 1, 0}, pnan[5] = {0, 0, 1, NAN, 0};
    const double phuge[5] = {1.7e308, 0, 1e308, 1, 0};
    T_STATUS(p2_ellipse_bbox(NULL, circ), P2_EINVAL);
    T_STATUS(p2_ellipse_bbox(box, NULL), P2_EINVAL);
    T_STATUS(p2_ellipse_bbox(box, pbad), P2_EINVAL);
    T_STATUS(p2_ellipse_bbox(box, pnan), P2_ENONFINITE);
    T_STATUS(p2_ellipse_bbox(box, phuge), P2_ERANGE);

    /* (0, 2; 1, d) = -1: d is the ideal point of the line */
    const p2_vec3 a = {{0, 0, 1}}, b = {{4, 0, 2}}, m = {{1, 0, 1}}, q = {{1, 0, 3}}, off = {{1, 1, 1}};
    p2_vec3 h, keep;
    CU_ASSERT_EQUAL(p2_harmonic_conjugate(&h, &a, &b, &m, 1e-12), P2_OK);
    const p2_vec3 ideal = {{1, 0, 0}}, half = {{-1, 0, 2}};
    CU_ASSERT(T_PROJ_DIST_VEC3(&h, &ideal) < 1e-15);
    /* (0, 2; 1/3, d) = -1: (c - a)(d - b) / ((d - a)(c - b)) = -1 gives
     * d = -1/2 */
    CU_ASSERT_EQUAL(p2_harmonic_conjugate(&h, &a, &b, &q, 1e-12), P2_OK);
    CU_ASSERT(T_PROJ_DIST_VEC3(&h, &half) < 1e-15);
    double cr;
    memset(&h, 0x5a, sizeof h);
    keep = h;
    T_STATUS(p2_harmonic_conjugate(&h, &a, &b, &off, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_harmonic_conjugate(&h, &a, &a, &m, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_harmonic_conjugate(NULL, &a, &b, &m, 1e-12), P2_EINVAL);
    T_STATUS(p2_harmonic_conjugate(&h, NULL, &b, &m, 1e-12), P2_EINVAL);
    T_STATUS(p2_harmonic_conjugate(&h, &a, NULL, &m, 1e-12), P2_EINVAL);
    T_STATUS(p2_harmonic_conjugate(&h, &a, &b, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_harmonic_conjugate(&h, &a, &b, &m, -1), P2_EINVAL);
    const p2_vec3 nanv = {{NAN, 0, 1}};
    T_STATUS(p2_harmonic_conjugate(&h, &a, &b, &nanv, 1e-12), P2_ENONFINITE);
    T_UNTOUCHED(&h, &keep);
    /* P^1: (0, 2; 1, d) = -1 gives d = infinity (1, 0) */
    const double pa[2] = {0, 1}, pb[2] = {2, 1}, pm[2] = {1, 1}, pn[2] = {NAN, 1};
    double pd[2];
    CU_ASSERT_EQUAL(p2_p1_harmonic_conjugate(pd, pa, pb, pm, 1e-12), P2_OK);
    CU_ASSERT(fabs(pd[1]) < 1e-15 && fabs(fabs(pd[0]) - 1) < 1e-15);
    T_STATUS(p2_p1_harmonic_conjugate(pd, pa, pa, pm, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_p1_harmonic_conjugate(NULL, pa, pb, pm, 1e-12), P2_EINVAL);
    T_STATUS(p2_p1_harmonic_conjugate(pd, NULL, pb, pm, 1e-12), P2_EINVAL);
    T_STATUS(p2_p1_harmonic_conjugate(pd, pa, NULL, pm, 1e-12), P2_EINVAL);
    T_STATUS(p2_p1_harmonic_conjugate(pd, pa, pb, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_p1_harmonic_conjugate(pd, pa, pb, pm, NAN), P2_EINVAL);
    T_STATUS(p2_p1_harmonic_conjugate(pd, pa, pb, pn, 1e-12), P2_ENONFINITE);
    /* harmonic: Hartley's |ab| |cd| / (|ac| |bd|) of p2_p1_cross_ratio is 2 */
    const double pq[2] = {1, 3};
    CU_ASSERT_EQUAL(p2_p1_harmonic_conjugate(pd, pa, pb, pq, 1e-12), P2_OK);
    double x8[8] = {pa[0], pa[1], pb[0], pb[1], pq[0], pq[1], pd[0], pd[1]};
    CU_ASSERT_EQUAL(p2_p1_cross_ratio(&cr, x8, 1e-12), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(cr, 2.0, 1e-14);
}

/* two ellipses meeting in (+-2/sqrt5, +-2/sqrt5), moved: the same four
 * simple points, moved (translation up to 1e3 sizes, any scale) */
static void test_intersect_every_frame(void)
{
    t_rng r = {1105};
    const double e1[5] = {0, 0, 2, 1, 0}, e2[5] = {0, 0, 1, 2, 0}, k = 2.0 / sqrt(5.0);
    for (int t = 0; t < 200; t++) {
        sim g = random_sim(&r, 3);
        double p1[5], p2[5];
        sim_params(p1, &g, e1);
        sim_params(p2, &g, e2);
        p2_mat3 c1, c2;
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&c1, P2_CONIC_ELLIPSE, p1), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&c2, P2_CONIC_ELLIPSE, p2), P2_OK);
        int count = 0, mult[4];
        p2_vec3 x[4];
        CU_ASSERT_EQUAL_FATAL(p2_conic_intersect(&count, x, mult, &c1, &c2, 1e-9), P2_OK);
        CU_ASSERT_EQUAL(count, 4);
        for (int q = 0; q < 4 && q < count; q++) {
            CU_ASSERT_EQUAL(mult[q], 1);
            double u[2] = {q & 1 ? k : -k, q & 2 ? k : -k}, w[2], best = HUGE_VAL;
            sim_point(w, &g, u);
            for (int i = 0; i < count; i++) {
                if (!(fabs(x[i].v[2]) > 0))
                    continue;
                double dx = x[i].v[0] / x[i].v[2] - w[0], dy = x[i].v[1] / x[i].v[2] - w[1];
                best = fmin(best, hypot(dx, dy));
            }
            /* in sizes of the ellipses: rounding of the matrices, (1 + rho)^2 eps */
            CU_ASSERT(best <= g.s * 1e-9 * (1 + g.rho) * (1 + g.rho));
        }
    }
}

static CU_TestInfo tests[] = {
    {"two ellipses meet in the same 4 points in every frame", test_intersect_every_frame},
    {"box, curvature, harmonic conjugates", test_tools},
    {"degenerate conics answered: tangents, polar", test_degenerate_answers},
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
