/* test_conic_distance.c — the orthogonal distance to hyperbolas and
 * parabolas given by their matrices: against a dense sampling of the
 * curve to 1e-9, and the same distance (scaled) for the conic and point
 * moved by random similarities; the bounding box of an elliptic arc. */
#include <float.h>
#include <stdio.h>

#include "conic_testutil.h"

#define PI 3.14159265358979323846

/* the curve of the canonical conic at parameter t: hyperbola (both
 * branches: t in [-T, T] right, beyond T the left one) or parabola
 * y^2 = 4 f x */
typedef struct {
    int parabola;
    double a, b, f;
} curve;

static void at(double x[2], const curve *c, double t, int branch)
{
    if (c->parabola) {
        x[0] = t * t / (4 * c->f);
        x[1] = t;
    } else {
        x[0] = branch * c->a * cosh(t);
        x[1] = c->b * sinh(t);
    }
}

/* the smallest distance over dense samples of [-T, T] (both branches),
 * refined by golden section around the best: exact to ~1e-15 */
static double brute(const curve *c, const double y[2], double T)
{
    const int m = 200000;
    double best = HUGE_VAL, bt = 0;
    int bb = 1;
    for (int br = -1; br <= 1; br += 2) {
        if (c->parabola && br < 0)
            continue;
        for (int i = 0; i <= m; i++) {
            double t = -T + 2 * T * i / m, x[2];
            at(x, c, t, br);
            double d = hypot(x[0] - y[0], x[1] - y[1]);
            if (d < best) {
                best = d;
                bt = t;
                bb = br;
            }
        }
    }
    double lo = bt - 2 * T / m, hi = bt + 2 * T / m;
    for (int k = 0; k < 200; k++) {
        double t1 = lo + (hi - lo) * 0.381966011250105, t2 = lo + (hi - lo) * 0.618033988749895;
        double x1[2], x2[2];
        at(x1, c, t1, bb);
        at(x2, c, t2, bb);
        if (hypot(x1[0] - y[0], x1[1] - y[1]) < hypot(x2[0] - y[0], x2[1] - y[1]))
            hi = t2;
        else
            lo = t1;
    }
    double x[2];
    at(x, c, 0.5 * (lo + hi), bb);
    return hypot(x[0] - y[0], x[1] - y[1]);
}

static p2_mat3 canonical(const curve *c)
{
    p2_mat3 m;
    if (c->parabola) {
        const double v[2] = {0, 0}, ax[2] = {1, 0};
        CU_ASSERT_FATAL(p2_conic_parabola(&m, v, ax, c->f) == P2_OK);
    } else {
        const double p[5] = {0, 0, c->a, c->b, 0};
        CU_ASSERT_FATAL(p2_conic_from_axes(&m, P2_CONIC_HYPERBOLA, p) == P2_OK);
    }
    return m;
}

/* inside: on the side of the foci */
static int inside(const curve *c, const double y[2])
{
    if (c->parabola)
        return y[1] * y[1] < 4 * c->f * y[0];
    return (y[0] / c->a) * (y[0] / c->a) - (y[1] / c->b) * (y[1] / c->b) > 1;
}

static void test_against_sampling(void)
{
    t_rng r = {1401};
    for (int t = 0; t < 60; t++) {
        curve c = {t % 2, t_uniform(&r, 0.5, 2), t_uniform(&r, 0.3, 2), t_uniform(&r, 0.1, 1)};
        double y[2] = {t_uniform(&r, -4, 4), t_uniform(&r, -4, 4)};
        if (t % 5 == 0)
            y[1] = 0.0; /* on the axis, also inside its evolute */
        p2_mat3 m = canonical(&c);
        double d, foot[2];
        CU_ASSERT_EQUAL_FATAL(p2_conic_distance(&d, foot, &m, y, 1e-12), P2_OK);
        double bd = brute(&c, y, c.parabola ? 12.0 : 4.0);
        double scale = c.parabola ? c.f : c.b;
        CU_ASSERT(fabs(fabs(d) - bd) <= 1e-9 * fmax(bd, scale));
        if (fabs(fabs(d) - bd) > 1e-9 * fmax(bd, scale))
            fprintf(stderr, "distance %d: %.17g brute %.17g at (%g, %g)\n", c.parabola, d, bd,
                    y[0], y[1]);
        CU_ASSERT_EQUAL(d < 0, inside(&c, y) && bd > 0);
        /* the foot is on the curve and at distance |d| */
        CU_ASSERT_DOUBLE_EQUAL(hypot(foot[0] - y[0], foot[1] - y[1]), fabs(d), 1e-12);
        p2_vec3 fx = {{foot[0], foot[1], 1}};
        CU_ASSERT(tc_residual(&m, &fx) < 1e-13);
    }
}

/* the distance of the moved point to the moved conic is s d, its foot the
 * moved foot: scale 10^U(-100, 100), any rotation, translation up to 1e3
 * sizes (held to far below 1e-9 there; beyond, P2_ERANGE is allowed) */
static void test_every_frame(void)
{
    t_rng r = {1402};
    for (int t = 0; t < 300; t++) {
        curve c = {t % 2, t_uniform(&r, 0.5, 2), t_uniform(&r, 0.3, 2), t_uniform(&r, 0.1, 1)};
        double y[2] = {t_uniform(&r, -4, 4), t_uniform(&r, -4, 4)}, d0, f0[2];
        p2_mat3 m0 = canonical(&c);
        CU_ASSERT_EQUAL_FATAL(p2_conic_distance(&d0, f0, &m0, y, 1e-12), P2_OK);
        sim g = random_sim(&r, t < 200 ? 3 : 8);
        p2_mat3 m;
        if (c.parabola) {
            double v[2], v0[2] = {0, 0}, ax[2] = {cos(g.th), sin(g.th)};
            sim_point(v, &g, v0);
            CU_ASSERT_EQUAL_FATAL(p2_conic_parabola(&m, v, ax, g.s * c.f), P2_OK);
        } else {
            double p[5] = {0, 0, c.a, c.b, 0}, pm[5];
            sim_params(pm, &g, p);
            CU_ASSERT_EQUAL_FATAL(p2_conic_from_axes(&m, P2_CONIC_HYPERBOLA, pm), P2_OK);
        }
        double x[2], fx[2], d, foot[2];
        sim_point(x, &g, y);
        sim_point(fx, &g, f0);
        int rc = p2_conic_distance(&d, foot, &m, x, 1e-12);
        /* the matrix's rounding in the conic's frame: 1024 eps (1 + rho)^2 */
        double del = 1024 * DBL_EPSILON * (1 + g.rho) * (1 + g.rho);
        CU_ASSERT(rc == P2_OK || (del > 1e-9 && (rc == P2_ERANGE || rc == P2_EDEGENERATE)));
        if (rc != P2_OK)
            continue;
        double e = 1e-9 + 1e3 * sqrt(del);
        CU_ASSERT(fabs(d / g.s - d0) <= e * fmax(1, fabs(d0)));
        CU_ASSERT(hypot(foot[0] - fx[0], foot[1] - fx[1]) <= e * g.s * fmax(1, fabs(d0)));
        if (fabs(d / g.s - d0) > e * fmax(1, fabs(d0)))
            fprintf(stderr, "frame %d: rho %g d %.17g want %.17g\n", c.parabola, g.rho, d / g.s,
                    d0);
    }
}

/* exact cases: the rectangular hyperbola from its centre, the parabola
 * from its focus (distance f, the vertex) */
static void test_exact(void)
{
    const curve h = {0, 1, 1, 0}, p = {1, 0, 0, 0.5};
    p2_mat3 mh = canonical(&h), mp = canonical(&p);
    const double o[2] = {0, 0}, focus[2] = {0.5, 0};
    double d, foot[2];
    CU_ASSERT_EQUAL(p2_conic_distance(&d, foot, &mh, o, 1e-12), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(d, 1.0, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(fabs(foot[0]), 1.0, 1e-15);
    CU_ASSERT_EQUAL(p2_conic_distance(&d, foot, &mp, focus, 1e-12), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(d, -0.5, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(foot[0], 0.0, 1e-15);
    /* a parabola whose vertex the matrix cannot hold: 1e-3 wide, 1e6 away */
    const double v[2] = {1e6, 2e6}, ax[2] = {0.6, 0.8}, x[2] = {1e6, 2e6};
    p2_mat3 far;
    CU_ASSERT_EQUAL_FATAL(p2_conic_parabola(&far, v, ax, 1e-3), P2_OK);
    T_STATUS(p2_conic_distance(&d, foot, &far, x, 1e-12), P2_ERANGE);
}

/* The box of an arc against a dense sampling of it, for arcs of random
 * moved ellipses (scale 10^U(-100, 100), translation up to 1e8 sizes, any
 * angle); the errors of its page. */
static void test_arc_bbox(void)
{
    t_rng r = {1403};
    for (int t = 0; t < 200; t++) {
        sim g = random_sim(&r, 8);
        double p0[5] = {0, 0, t_uniform(&r, 1, 2), t_uniform(&r, 0.3, 1), 0}, p[5], box[4];
        sim_params(p, &g, p0);
        double t0 = t_uniform(&r, -7, 7), t1 = t0 + t_uniform(&r, 0, 7);
        CU_ASSERT_EQUAL_FATAL(p2_ellipse_arc_bbox(box, p, t0, t1), P2_OK);
        double want[4] = {HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
        const double c = cos(p[4]), sn = sin(p[4]);
        for (int i = 0; i <= 20000; i++) {
            double u = t0 + (t1 - t0) * i / 20000.0, a = p[2] * cos(u), b = p[3] * sin(u);
            double x = c * a - sn * b, y = sn * a + c * b; /* relative to the centre */
            want[0] = fmin(want[0], x), want[2] = fmax(want[2], x);
            want[1] = fmin(want[1], y), want[3] = fmax(want[3], y);
        }
        /* the sampling is within (a dt)^2 / 8 ~ 1e-8 a of the extremes */
        for (int k = 0; k < 4; k++)
            CU_ASSERT(fabs((box[k] - p[k % 2]) - want[k]) <= 1e-7 * p[2] + 1e-15 * fabs(p[k % 2]));
    }
    const double e[5] = {1, 2, 2, 1, 0}, bad[5] = {1, 2, 0, 1, 0};
    double box[4], full[4];
    CU_ASSERT_EQUAL(p2_ellipse_arc_bbox(box, e, 0, 7), P2_OK);
    CU_ASSERT_EQUAL(p2_ellipse_bbox(full, e), P2_OK);
    CU_ASSERT(memcmp(box, full, sizeof box) == 0);
    CU_ASSERT_EQUAL(p2_ellipse_arc_bbox(box, e, 0, PI), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(box[1], 2.0, 1e-15); /* the upper half: y from 2 to 3 */
    CU_ASSERT_DOUBLE_EQUAL(box[3], 3.0, 1e-15);
    T_STATUS(p2_ellipse_arc_bbox(NULL, e, 0, 1), P2_EINVAL);
    T_STATUS(p2_ellipse_arc_bbox(box, NULL, 0, 1), P2_EINVAL);
    T_STATUS(p2_ellipse_arc_bbox(box, bad, 0, 1), P2_EINVAL);
    T_STATUS(p2_ellipse_arc_bbox(box, e, 1, 0), P2_EINVAL);
    T_STATUS(p2_ellipse_arc_bbox(box, e, NAN, 0), P2_ENONFINITE);
    T_STATUS(p2_ellipse_arc_bbox(box, e, 0, INFINITY), P2_ENONFINITE);
    /* a parameter of 1e300, where t + pi is t: the arc's ends and extremes
     * are read from cos and sin of t0, in a bounded time */
    CU_ASSERT_EQUAL_FATAL(p2_ellipse_arc_bbox(box, e, 1e300, 1e300 + 1e284), P2_OK);
    CU_ASSERT(box[0] >= -1 && box[2] <= 3 && box[1] >= 1 && box[3] <= 3);
    CU_ASSERT_EQUAL(p2_ellipse_arc_bbox(box, e, 1e300, 1e300), P2_OK);
    const double huge[5] = {1.7e308, 0, 1e308, 1, 0};
    T_STATUS(p2_ellipse_arc_bbox(box, huge, 0, 1), P2_ERANGE);
}

static CU_TestInfo tests[] = {
    {"the box of an elliptic arc against a dense sampling", test_arc_bbox},
    {"hyperbola and parabola distances against a dense sampling", test_against_sampling},
    {"hyperbola and parabola distances in every frame", test_every_frame},
    {"exact distances; a parabola the matrix cannot hold", test_exact},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic_distance = {"conic_distance", NULL, NULL, NULL, NULL, tests};
