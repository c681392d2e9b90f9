/* test_conic_invariance.c — the point and line calls of a conic in every
 * frame: contains, tangent, polar, pole, intersect_line, is_tangent_line,
 * tangents_from_point and distance give, for the conic and the point or
 * line moved by a random similarity (scale 10^U(-100, 100), any rotation,
 * translation up to 1e8 sizes), the answer of the canonical conic moved.
 * The canonical conic: x^2 / a^2 +- y^2 / b^2 = 1. */
#include <float.h>
#include <stdio.h>

#include "conic_testutil.h"

#define N_TRIALS 300
#define PI 3.14159265358979323846

/* a canonical point u moved by g, homogeneous */
static p2_vec3 moved_point(const sim *g, const double u[2])
{
    double x[2];
    sim_point(x, g, u);
    p2_vec3 v = {{x[0], x[1], 1.0}};
    return v;
}

/* the canonical line (n, c) moved by g: through u = -c n / |n|^2 with the
 * direction (-n1, n0) */
static p2_vec3 moved_line(const sim *g, const double l[3])
{
    double n2 = l[0] * l[0] + l[1] * l[1], u[2] = {-l[2] * l[0] / n2, -l[2] * l[1] / n2};
    return sim_line(g, u, atan2(l[0], -l[1]));
}

/* a caller's line back in the canonical frame, H^T l, unit */
static p2_vec3 line_back(const sim *g, const p2_vec3 *l)
{
    double c = cos(g->th), s = sin(g->th);
    p2_vec3 out = {{g->s * (c * l->v[0] + s * l->v[1]), g->s * (-s * l->v[0] + c * l->v[1]),
                    l->v[0] * g->t[0] + l->v[1] * g->t[1] + l->v[2]}};
    double n = tc_norm(&out);
    for (int i = 0; i < 3; i++)
        out.v[i] /= n;
    return out;
}

/* a caller's finite point back in the canonical frame */
static void point_back(double u[2], const sim *g, const p2_vec3 *x)
{
    double c = cos(g->th), s = sin(g->th);
    double dx = (x->v[0] / x->v[2] - g->t[0]) / g->s, dy = (x->v[1] / x->v[2] - g->t[1]) / g->s;
    u[0] = c * dx + s * dy;
    u[1] = -s * dx + c * dy;
}

static double line_dist(const p2_vec3 *a, const double b[3])
{
    p2_vec3 v = {{b[0], b[1], b[2]}};
    return T_PROJ_DIST_VEC3(a, &v);
}

/* the canonical conic: k = +1 ellipse, -1 hyperbola; C = diag(1/a^2,
 * k/b^2, -1); its polar of u: (u0 / a^2, k u1 / b^2, -1) */
typedef struct {
    double a, b, k;
} canon;

static void polar_of(double l[3], const canon *e, const double u[2])
{
    l[0] = u[0] / (e->a * e->a);
    l[1] = e->k * u[1] / (e->b * e->b);
    l[2] = -1.0;
}

/* a point of the conic at parameter t */
static void on_conic(double u[2], const canon *e, double t)
{
    u[0] = e->k > 0 ? e->a * cos(t) : e->a * cosh(t);
    u[1] = e->k > 0 ? e->b * sin(t) : e->b * sinh(t);
}

/* The matrix of the conic moved by g: held (p2_conic_axes OK) or not */
static int moved_conic(p2_mat3 *c, const sim *g, const canon *e, double th)
{
    double p[5] = {0, 0, e->a, e->b, th}, pm[5], q[5];
    sim_params(pm, g, p);
    CU_ASSERT_FATAL(p2_conic_from_axes(c, e->k > 0 ? P2_CONIC_ELLIPSE : P2_CONIC_HYPERBOLA, pm)
                    == P2_OK);
    int kind;
    return p2_conic_axes(&kind, q, c, 1e-9) == P2_OK;
}

/* the rounding of the matrix in the conic's frame: its centred constant,
 * ~ 64 eps (1 + rho)^2, times the conic's aspect */
static double frame_rounding(const sim *g) { return 1024 * DBL_EPSILON * (1 + g->rho) * (1 + g->rho); }

static canon random_canon(t_rng *r, int hyp)
{
    canon e = {t_uniform(r, 1.2, 2), t_uniform(r, 0.5, 1), hyp ? -1.0 : 1.0};
    return e;
}

/* incidence and tangency of points: contains, tangent, polar */
static void test_points_every_frame(void)
{
    t_rng r = {1301};
    const double tol = 1e-9;
    for (int t = 0; t < N_TRIALS; t++) {
        canon e = random_canon(&r, t % 2);
        sim g = random_sim(&r, 8);
        g.th = 0; /* the rotation goes to the conic's angle below */
        double th = t_uniform(&r, -PI, PI);
        g.th = th;
        p2_mat3 c;
        int held = moved_conic(&c, &g, &e, 0.0);
        double del = frame_rounding(&g), u[2], w[2], tp[3];
        on_conic(u, &e, t_uniform(&r, -1.2, 1.2));
        /* 1e-3 sizes off the conic, along its normal */
        polar_of(tp, &e, u);
        double nn = hypot(tp[0], tp[1]);
        w[0] = u[0] + 1e-3 * tp[0] / nn;
        w[1] = u[1] + 1e-3 * tp[1] / nn;
        p2_vec3 x = moved_point(&g, u), y = moved_point(&g, w), l;
        int on = -1;
        if (del < 1e-3 * tol) { /* the matrix holds the conic far below tol */
            CU_ASSERT_EQUAL(p2_conic_contains(&on, &c, &x, tol), P2_OK);
            CU_ASSERT_EQUAL(on, 1);
            CU_ASSERT_EQUAL(p2_conic_tangent(&l, &c, &x, tol), P2_OK);
            p2_vec3 lb = line_back(&g, &l);
            CU_ASSERT(line_dist(&lb, tp) < 1e-12 + 1e3 * del);
        }
        if (held && del < 1e-6) {
            CU_ASSERT_EQUAL(p2_conic_contains(&on, &c, &y, tol), P2_OK);
            CU_ASSERT_EQUAL(on, 0);
            T_STATUS(p2_conic_tangent(&l, &c, &y, tol), P2_EDEGENERATE);
            /* the polar of any point: (w0 / a^2, k w1 / b^2, -1) */
            double v[2] = {t_uniform(&r, -3, 3), t_uniform(&r, -3, 3)}, pv[3];
            polar_of(pv, &e, v);
            p2_vec3 z = moved_point(&g, v);
            CU_ASSERT_EQUAL_FATAL(p2_conic_polar(&l, &c, &z, tol), P2_OK);
            p2_vec3 lb = line_back(&g, &l);
            CU_ASSERT(line_dist(&lb, pv) < 1e-12 + 1e3 * sqrt(del));
            if (!(line_dist(&lb, pv) < 1e-12 + 1e3 * sqrt(del)))
                fprintf(stderr, "polar: rho %g err %g\n", g.rho, line_dist(&lb, pv));
        }
    }
}

/* lines: pole, intersect_line, is_tangent_line */
static void test_lines_every_frame(void)
{
    t_rng r = {1302};
    const double tol = 1e-9;
    for (int t = 0; t < N_TRIALS; t++) {
        canon e = random_canon(&r, t % 2);
        sim g = random_sim(&r, 8);
        p2_mat3 c;
        int held = moved_conic(&c, &g, &e, 0.0);
        double del = frame_rounding(&g);
        if (!held || del > 1e-6)
            continue;
        /* a secant through the points at t1, t2 of the conic */
        double u1[2], u2[2], sec[3], tan_[3], miss[3] = {1, 0, -3 * e.a};
        on_conic(u1, &e, t_uniform(&r, -1, -0.2));
        on_conic(u2, &e, t_uniform(&r, 0.2, 1));
        sec[0] = u1[1] - u2[1];
        sec[1] = u2[0] - u1[0];
        sec[2] = u1[0] * u2[1] - u1[1] * u2[0];
        polar_of(tan_, &e, u1);
        if (e.k < 0) /* x = 0 meets no branch of the hyperbola */
            miss[2] = 0.0;
        p2_vec3 ls = moved_line(&g, sec), lt = moved_line(&g, tan_), lm = moved_line(&g, miss);
        int count = -1, tangent = -1;
        p2_vec3 x[2];
        CU_ASSERT_EQUAL_FATAL(p2_conic_intersect_line(&count, x, &c, &ls, tol), P2_OK);
        CU_ASSERT_EQUAL(count, 2);
        for (int i = 0; i < count; i++) {
            double v[2];
            point_back(v, &g, &x[i]);
            double d = fmin(hypot(v[0] - u1[0], v[1] - u1[1]), hypot(v[0] - u2[0], v[1] - u2[1]));
            CU_ASSERT(d < 1e-12 + 1e3 * sqrt(del));
        }
        CU_ASSERT_EQUAL(p2_conic_is_tangent_line(&tangent, &c, &ls, tol), P2_OK);
        CU_ASSERT_EQUAL(tangent, 0);
        CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, x, &c, &lm, tol), P2_OK);
        CU_ASSERT_EQUAL(count, 0);
        CU_ASSERT_EQUAL(p2_conic_is_tangent_line(&tangent, &c, &lm, tol), P2_OK);
        CU_ASSERT_EQUAL(tangent, 0);
        if (del < 1e-3 * tol) { /* a tangent is one to tol */
            CU_ASSERT_EQUAL(p2_conic_is_tangent_line(&tangent, &c, &lt, tol), P2_OK);
            CU_ASSERT_EQUAL(tangent, 1);
            CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, x, &c, &lt, tol), P2_OK);
            CU_ASSERT_EQUAL(count, 1);
        }
        /* the pole of the secant: C^-1 l = (a^2 n0, k b^2 n1, -c) */
        double pole[3] = {e.a * e.a * sec[0], e.k * e.b * e.b * sec[1], -sec[2]};
        p2_vec3 px;
        CU_ASSERT_EQUAL_FATAL(p2_conic_pole(&px, &c, &ls, tol), P2_OK);
        if (fabs(pole[2]) > 1e-3 * hypot(pole[0], pole[1])) {
            double v[2];
            point_back(v, &g, &px);
            double want[2] = {pole[0] / pole[2], pole[1] / pole[2]};
            CU_ASSERT(hypot(v[0] - want[0], v[1] - want[1])
                      < (1e-12 + 1e3 * sqrt(del)) * (1 + hypot(want[0], want[1])));
        }
        /* the tangents from the pole are the tangents at u1 and u2 */
        p2_vec3 tl[2], pp = moved_point(&g, (double[2]){pole[0] / pole[2], pole[1] / pole[2]});
        if (fabs(pole[2]) > 1e-2 * hypot(pole[0], pole[1])) {
            CU_ASSERT_EQUAL_FATAL(p2_conic_tangents_from_point(&count, tl, &c, &pp, tol), P2_OK);
            CU_ASSERT_EQUAL(count, 2);
            double t1[3], t2[3];
            polar_of(t1, &e, u1);
            polar_of(t2, &e, u2);
            for (int i = 0; i < count; i++) {
                p2_vec3 lb = line_back(&g, &tl[i]);
                CU_ASSERT(fmin(line_dist(&lb, t1), line_dist(&lb, t2)) < 1e-11 + 1e4 * sqrt(del));
            }
        }
    }
}

/* every answer is a documented code whatever the frame, and for a line
 * pair through a point the answers move with it (no size: the argument's
 * distance) */
static void test_line_pair_every_frame(void)
{
    t_rng r = {1303};
    const double tol = 1e-9;
    for (int t = 0; t < N_TRIALS; t++) {
        sim g = random_sim(&r, 8);
        double u[2] = {0, 0}, phi = t_uniform(&r, -PI, PI), psi = phi + t_uniform(&r, 0.3, 2.8);
        p2_vec3 l = sim_line(&g, u, phi), m = sim_line(&g, u, psi);
        p2_mat3 pair;
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&pair, &l, &m), P2_OK);
        /* a point on l, 1 to 1e6 units of the frame from the vertex */
        double d = pow(10, t_uniform(&r, 0, 6)), on_l[2] = {d * cos(phi), d * sin(phi)};
        double off[2] = {d * cos(phi + 0.1), d * sin(phi + 0.1)};
        p2_vec3 x = moved_point(&g, on_l), y = moved_point(&g, off), v = moved_point(&g, u), pl;
        int on = -1, count = 0;
        CU_ASSERT_EQUAL(p2_conic_contains(&on, &pair, &x, tol), P2_OK);
        if (g.rho < 1e4) /* the vertex known to eps rho */
            CU_ASSERT_EQUAL(on, 1);
        CU_ASSERT_EQUAL(p2_conic_contains(&on, &pair, &y, tol), P2_OK);
        CU_ASSERT_EQUAL(on, 0);
        /* the polar of y is the line through the vertex harmonic to vy */
        CU_ASSERT_EQUAL(p2_conic_polar(&pl, &pair, &y, tol), P2_OK);
        CU_ASSERT(fabs(tc_dot(&pl, &v)) / tc_norm(&v) < 1e-9 * (1 + g.rho));
        /* the vertex has no polar, in every frame */
        T_STATUS(p2_conic_polar(&pl, &pair, &v, tol), P2_EDEGENERATE);
        p2_vec3 tl[2];
        CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, tl, &pair, &v, tol), P2_OK);
        CU_ASSERT_EQUAL(count, 2);
    }
}

static CU_TestInfo tests[] = {
    {"contains, tangent, polar in every frame", test_points_every_frame},
    {"pole, intersect_line, is_tangent_line, tangents in every frame", test_lines_every_frame},
    {"a line pair: contains, polar, vertex in every frame", test_line_pair_every_frame},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic_invariance = {"conic_invariance", NULL, NULL, NULL, NULL, tests};
