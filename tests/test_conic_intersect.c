/* test_conic_intersect.c — conic-line intersections, tangents from a point,
 * and conic-conic intersections by the pencil method. */
#include <float.h>

#include "conic_testutil.h"

#define N_RANDOM 500
#define TOL 1e-12
/* the tolerance for two conics: the degenerate members come from the roots
 * of a cubic, and a double root (a tangency) is known to sqrt(eps) only */
#define ITOL 1e-9

static p2_mat3 coeffs(double a, double b, double c, double d, double e, double f)
{
    const double k[6] = {a, b, c, d, e, f};
    p2_mat3 m;
    CU_ASSERT_FATAL(p2_conic_from_coeffs(&m, k) == P2_OK);
    return m;
}

static void test_line(void)
{
    p2_mat3 c = coeffs(1, 0, 1, 0, 0, -1); /* the unit circle */
    p2_vec3 x[2], y0 = {{0, 1, 0}}, y1 = {{0, 1, -1}}, y2 = {{0, 1, -2}}, inf = {{0, 0, 1}};
    int count = -1;
    CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, x, &c, &y0, TOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 2);
    CU_ASSERT_DOUBLE_EQUAL(fabs(x[0].v[0] / x[0].v[2]), 1.0, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(x[0].v[0] / x[0].v[2] + x[1].v[0] / x[1].v[2], 0.0, 1e-15);
    CU_ASSERT_EQUAL(x[0].v[1], 0.0);
    CU_ASSERT(x[0].v[2] > 0 && x[1].v[2] > 0); /* the sign rule */
    CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, x, &c, &y1, TOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 1);
    p2_vec3 top = {{0, 1, 1}};
    CU_ASSERT(T_PROJ_DIST_VEC3(&x[0], &top) < 1e-15);
    CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, x, &c, &y2, TOL), P2_OK);
    CU_ASSERT_EQUAL(count, 0);
    /* the line at infinity meets a hyperbola in its two ideal points */
    p2_mat3 h = coeffs(1, 0, -4, 0, 0, -1);
    CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, x, &h, &inf, TOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 2);
    CU_ASSERT_EQUAL(x[0].v[2], 0.0);
    CU_ASSERT_EQUAL(x[1].v[2], 0.0);
    /* below and above the tolerance: y = 1 + e, m2 of the restricted form
     * is about 2e / sqrt(3 (2 + 2e)) ~ 0.8 e, so e = 1e-9 is a tangency
     * at tol 1e-8 and two points at tol 1e-10 */
    p2_vec3 near = {{0, 1, -(1 - 1e-9)}};
    CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, x, &c, &near, 1e-8), P2_OK);
    CU_ASSERT_EQUAL(count, 1);
    CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, x, &c, &near, 1e-10), P2_OK);
    CU_ASSERT_EQUAL(count, 2);
    /* random secants of random ellipses: both points on both */
    t_rng r = {41};
    for (int t = 0; t < N_RANDOM; t++) {
        double p[5];
        p2_mat3 e = tc_ellipse(&r, p);
        p2_vec3 a = tc_on_axes(p, t_uniform(&r, 0, 3), 0), b = tc_on_axes(p, t_uniform(&r, 3.2, 6), 0);
        p2_vec3 l = {{a.v[1] * b.v[2] - a.v[2] * b.v[1], a.v[2] * b.v[0] - a.v[0] * b.v[2],
                      a.v[0] * b.v[1] - a.v[1] * b.v[0]}};
        e = tc_scale(&e, t_uniform(&r, -100, 100));
        CU_ASSERT_EQUAL_FATAL(p2_conic_intersect_line(&count, x, &e, &l, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(count, 2);
        double d1 = fmax(T_PROJ_DIST_VEC3(&x[0], &a), T_PROJ_DIST_VEC3(&x[1], &b));
        double d2 = fmax(T_PROJ_DIST_VEC3(&x[0], &b), T_PROJ_DIST_VEC3(&x[1], &a));
        /* well-separated roots of a well-conditioned quadratic */
        CU_ASSERT(fmin(d1, d2) < 1e-12);
        for (int i = 0; i < 2; i++) {
            CU_ASSERT(tc_residual(&e, &x[i]) < 1e-14);
            CU_ASSERT(fabs(tc_dot(&l, &x[i])) / tc_norm(&l) < 1e-15);
        }
    }
}

static void test_tangents_from_point(void)
{
    p2_mat3 c = coeffs(1, 0, 1, 0, 0, -1);
    p2_vec3 out = {{2, 0, 1}}, on = {{0, -3, -3}}, in = {{0.5, 0, 1}}, l[2];
    int count = -1;
    CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, l, &c, &out, TOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 2);
    /* x/2 +- (sqrt 3 / 2) y = 1 */
    p2_vec3 t1 = {{0.5, 0.8660254037844386, -1}}, t2 = {{0.5, -0.8660254037844386, -1}};
    double d1 = fmax(T_PROJ_DIST_VEC3(&l[0], &t1), T_PROJ_DIST_VEC3(&l[1], &t2));
    double d2 = fmax(T_PROJ_DIST_VEC3(&l[0], &t2), T_PROJ_DIST_VEC3(&l[1], &t1));
    CU_ASSERT(fmin(d1, d2) < 1e-15);
    CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, l, &c, &on, TOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 1);
    p2_vec3 top = {{0, 1, -1}};
    CU_ASSERT(T_PROJ_DIST_VEC3(&l[0], &top) < 1e-15);
    CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, l, &c, &in, TOL), P2_OK);
    CU_ASSERT_EQUAL(count, 0);
    /* from an ideal point: the two tangents parallel to its direction */
    p2_vec3 dir = {{0, 1, 0}};
    CU_ASSERT_EQUAL(p2_conic_tangents_from_point(&count, l, &c, &dir, TOL), P2_OK);
    CU_ASSERT_EQUAL(count, 2);
    t_rng r = {42};
    for (int t = 0; t < N_RANDOM; t++) {
        double p[5];
        p2_mat3 e = tc_ellipse(&r, p);
        p2_vec3 x = {{p[0] + 10 * t_uniform(&r, -1, 1), p[1] + 10 * t_uniform(&r, -1, 1), 1}};
        double v;
        CU_ASSERT_EQUAL(p2_conic_eval(&v, &e, &x), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_tangents_from_point(&count, l, &e, &x, TOL), P2_OK);
        /* outside (x^T C x > 0 for this sign of C): two tangents, else none */
        CU_ASSERT_EQUAL(count, v > 0 ? 2 : 0);
        for (int i = 0; i < count; i++) {
            int tangent = 0;
            CU_ASSERT(fabs(tc_dot(&l[i], &x)) / tc_norm(&x) < 1e-14);
            CU_ASSERT_EQUAL(p2_conic_is_tangent_line(&tangent, &e, &l[i], 1e-10), P2_OK);
            CU_ASSERT_EQUAL(tangent, 1);
        }
    }
}

/* every reported point is on both conics, the multiplicities add up */
static void check_points(int count, const p2_vec3 *x, const int *mult, const p2_mat3 *a,
                         const p2_mat3 *b, double res_tol, int total)
{
    int sum = 0;
    for (int i = 0; i < count; i++) {
        CU_ASSERT(tc_residual(a, &x[i]) < res_tol);
        CU_ASSERT(tc_residual(b, &x[i]) < res_tol);
        sum += mult[i];
    }
    CU_ASSERT_EQUAL(sum, total);
}

static int has_point(int count, const p2_vec3 *x, const p2_vec3 *want, double tol)
{
    for (int i = 0; i < count; i++)
        if (T_PROJ_DIST_VEC3(&x[i], want) < tol)
            return 1;
    return 0;
}

static void test_conics_random_four(void)
{
    t_rng r = {43};
    for (int t = 0; t < N_RANDOM; t++) {
        double p[5];
        p2_mat3 c1 = tc_ellipse(&r, p), c2;
        p2_vec3 y[5], x[4];
        for (int i = 0; i < 4; i++)
            y[i] = tc_on_axes(p, 1.5707963 * i + t_uniform(&r, 0.1, 1.4), 0);
        y[4].v[0] = p[0] + t_uniform(&r, -0.3, 0.3);
        y[4].v[1] = p[1] + t_uniform(&r, -0.3, 0.3);
        y[4].v[2] = 1.0;
        CU_ASSERT_EQUAL_FATAL(p2_conic_through_points(&c2, y, TOL), P2_OK);
        /* a random homography: intersections are projectively invariant */
        p2_mat3 h = t_homography(&r), hi, hit, tmp, d1, d2;
        CU_ASSERT_EQUAL(p2_mat3_inverse(&hi, &h, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_transpose(&hit, &hi), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&tmp, &hit, &c1), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&d1, &tmp, &hi), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&tmp, &hit, &c2), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&d2, &tmp, &hi), P2_OK);
        int count = -1, mult[4];
        CU_ASSERT_EQUAL_FATAL(p2_conic_intersect(&count, x, mult, &d1, &d2, ITOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(count, 4);
        /* transversal intersections: simple roots, full precision up to the
         * conditioning of the line pair (random, moderate) */
        check_points(count, x, mult, &d1, &d2, 1e-11, 4);
        for (int i = 0; i < 4; i++) {
            p2_vec3 hy;
            CU_ASSERT_EQUAL(p2_mat3_mul_vec(&hy, &h, &y[i]), P2_OK);
            CU_ASSERT(has_point(count, x, &hy, 1e-9));
        }
    }
}

/*
 * Random tangencies: C2 = C1 + s (t m^T + m t^T), t the tangent at P, m the
 * secant QR (Q, R well away from P): the pencil of C1 and the line pair, so
 * the base points are P (twice), Q and R.  A double point is the double root
 * of a quadratic: known to about sqrt(eps) times the conditioning, so its
 * residual bound is 1e-8; the simple points are polished to full precision.
 */
static void test_conics_random_tangency(void)
{
    t_rng r = {44};
    for (int k = 0; k < N_RANDOM; k++) {
        double p[5], tp = t_uniform(&r, 0, 6.28);
        p2_mat3 c1 = tc_ellipse(&r, p), pair;
        p2_vec3 P = tc_on_axes(p, tp, 0), t, x[4];
        p2_vec3 Q = tc_on_axes(p, tp + t_uniform(&r, 0.3, 2.8), 0);
        p2_vec3 R = tc_on_axes(p, tp + t_uniform(&r, 3.4, 6.0), 0);
        p2_vec3 m = {{Q.v[1] * R.v[2] - Q.v[2] * R.v[1], Q.v[2] * R.v[0] - Q.v[0] * R.v[2],
                      Q.v[0] * R.v[1] - Q.v[1] * R.v[0]}};
        CU_ASSERT_EQUAL_FATAL(p2_conic_tangent(&t, &c1, &P, 1e-9), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&pair, &t, &m), P2_OK);
        double s = (k % 2 ? 1 : -1) * t_uniform(&r, 0.1, 2) * t_norm_mat3(&c1);
        p2_mat3 c2 = tc_add(&c1, &pair, s);
        int count = -1, mult[4];
        CU_ASSERT_EQUAL_FATAL(p2_conic_intersect(&count, x, mult, &c1, &c2, ITOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(count, 3);
        int sum = 0;
        for (int i = 0; i < count; i++) {
            double bound = mult[i] == 2 ? 1e-8 : 1e-12;
            CU_ASSERT(tc_residual(&c1, &x[i]) < bound);
            CU_ASSERT(tc_residual(&c2, &x[i]) < bound);
            sum += mult[i];
            if (mult[i] == 2)
                CU_ASSERT(T_PROJ_DIST_VEC3(&x[i], &P) < 1e-7);
        }
        CU_ASSERT_EQUAL(sum, 4);
        CU_ASSERT(has_point(count, x, &Q, 1e-10));
        CU_ASSERT(has_point(count, x, &R, 1e-10));
    }
}

/*
 * Higher contact: C2 = C1 + s (t m^T + m t^T), m through P and Q, has base
 * points P (three times: osculating conics) and Q; C2 = C1 + s t t^T touches
 * C1 four times at P.  The pencil's cubic has a triple root, perturbed by
 * about eps^(1/3); merged into its exact mean, the member is exact.
 */
static void test_conics_higher_contact(void)
{
    t_rng r = {45};
    for (int k = 0; k < N_RANDOM; k++) {
        double p[5], tp = t_uniform(&r, 0, 6.28);
        p2_mat3 c1 = tc_ellipse(&r, p), tm, tt;
        p2_vec3 P = tc_on_axes(p, tp, 0), t, x[4];
        p2_vec3 Q = tc_on_axes(p, tp + t_uniform(&r, 0.5, 5.8), 0);
        p2_vec3 m = {{P.v[1] * Q.v[2] - P.v[2] * Q.v[1], P.v[2] * Q.v[0] - P.v[0] * Q.v[2],
                      P.v[0] * Q.v[1] - P.v[1] * Q.v[0]}};
        CU_ASSERT_EQUAL_FATAL(p2_conic_tangent(&t, &c1, &P, 1e-9), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&tm, &t, &m), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&tt, &t, &t), P2_OK);
        double s = (k % 2 ? 1 : -1) * t_uniform(&r, 0.1, 2) * t_norm_mat3(&c1);
        p2_mat3 osc = tc_add(&c1, &tm, s), hyp = tc_add(&c1, &tt, s);
        int count = -1, mult[4];
        CU_ASSERT_EQUAL_FATAL(p2_conic_intersect(&count, x, mult, &c1, &osc, ITOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(count, 2);
        for (int i = 0; i < 2; i++) {
            const p2_vec3 *want = mult[i] == 3 ? &P : &Q;
            CU_ASSERT(mult[i] == 3 || mult[i] == 1);
            CU_ASSERT(T_PROJ_DIST_VEC3(&x[i], want) < 1e-9);
        }
        CU_ASSERT_EQUAL(mult[0] + mult[1], 4);
        CU_ASSERT_EQUAL_FATAL(p2_conic_intersect(&count, x, mult, &c1, &hyp, ITOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(count, 1);
        CU_ASSERT_EQUAL(mult[0], 4);
        CU_ASSERT(T_PROJ_DIST_VEC3(&x[0], &P) < 1e-7);
    }
}

static void test_conics_constructed(void)
{
    p2_vec3 x[4];
    int count = -1, mult[4];
    p2_mat3 unit = coeffs(1, 0, 1, 0, 0, -1);
    /* 4: the circle of radius 2 and x^2/9 + y^2 = 1: x^2 = 27/8 */
    p2_mat3 a = coeffs(1, 0, 1, 0, 0, -4), b = coeffs(1.0 / 9, 0, 1, 0, 0, -1);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &a, &b, ITOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 4);
    check_points(count, x, mult, &a, &b, 1e-15, 4);
    p2_vec3 q = {{sqrt(27.0 / 8), sqrt(4 - 27.0 / 8), 1}};
    CU_ASSERT(has_point(count, x, &q, 1e-15));
    /* 2: two unit circles at distance 1, (1/2, +-sqrt 3 / 2); the other two
     * intersections are the circular points */
    b = coeffs(1, 0, 1, -2, 0, 0);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &unit, &b, ITOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 2);
    check_points(count, x, mult, &unit, &b, 1e-15, 2);
    p2_vec3 up = {{0.5, 0.8660254037844386, 1}};
    CU_ASSERT(has_point(count, x, &up, 1e-15));
    /* 3 with a tangency: C2 = C1 + t m^T + m t^T, t the tangent x = 1 at
     * P = (1, 0), m the line y = 1/2 through Q, R = (+-sqrt 3/2, 1/2) */
    p2_vec3 t = {{1, 0, -1}}, m = {{0, 1, -0.5}};
    p2_mat3 pair;
    CU_ASSERT_EQUAL(p2_conic_from_lines(&pair, &t, &m), P2_OK);
    b = tc_add(&unit, &pair, 0.7);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &unit, &b, ITOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 3);
    /* the tangency point is a double root: known to sqrt(eps) */
    check_points(count, x, mult, &unit, &b, 1e-12, 4);
    p2_vec3 pp = {{1, 0, 1}};
    for (int i = 0; i < count; i++)
        if (T_PROJ_DIST_VEC3(&x[i], &pp) < 1e-7)
            CU_ASSERT_EQUAL(mult[i], 2);
    CU_ASSERT(has_point(count, x, &pp, 1e-7));
    /* 1 point of contact: external tangency of two unit circles */
    b = coeffs(1, 0, 1, -4, 0, 3);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &unit, &b, ITOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 1);
    CU_ASSERT_EQUAL(mult[0], 2);
    CU_ASSERT(has_point(count, x, &pp, 1e-7));
    /* double contact: x^2 + y^2 = 1 and x^2/4 + y^2 = 1 touch at (0, +-1) */
    b = coeffs(0.25, 0, 1, 0, 0, -1);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &unit, &b, ITOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 2);
    CU_ASSERT_EQUAL(mult[0] + mult[1], 4);
    /* 0: concentric circles, disjoint circles, nested ellipses */
    b = coeffs(1, 0, 1, 0, 0, -4);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &unit, &b, ITOL), P2_OK);
    CU_ASSERT_EQUAL(count, 0);
    b = coeffs(1, 0, 1, -10, 0, 24);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &unit, &b, ITOL), P2_OK);
    CU_ASSERT_EQUAL(count, 0);
    b = coeffs(0.5, 0.1, 0.8, 0.05, 0, -0.1);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &unit, &b, ITOL), P2_OK);
    CU_ASSERT_EQUAL(count, 0);
    /* ideal intersections: hyperbolas with the same asymptotes touch at
     * their two ideal points; y = x^2 and y = x^2 - 1 meet only at (0, 1, 0),
     * four times; x^2 - y^2 = 1 and x^2 - 4 y^2 = 1 touch at (+-1, 0) */
    p2_mat3 h1 = coeffs(1, 0, -1, 0, 0, -1), h2 = coeffs(1, 0, -1, 0, 0, -4);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &h1, &h2, ITOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 2);
    p2_vec3 i1 = {{1, 1, 0}}, i2 = {{1, -1, 0}};
    CU_ASSERT(has_point(count, x, &i1, 1e-7) && has_point(count, x, &i2, 1e-7));
    CU_ASSERT(mult[0] == 2 && mult[1] == 2);
    p2_mat3 pa = coeffs(1, 0, 0, 0, -1, 0), pb = coeffs(1, 0, 0, 0, -1, -1);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &pa, &pb, ITOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 1);
    CU_ASSERT_EQUAL(mult[0], 4);
    p2_vec3 iy = {{0, 1, 0}};
    CU_ASSERT(T_PROJ_DIST_VEC3(&x[0], &iy) < 1e-7);
    p2_mat3 h3 = coeffs(1, 0, -4, 0, 0, -1);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &h1, &h3, ITOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(count, 2);
    CU_ASSERT(mult[0] == 2 && mult[1] == 2);
    /* the same answer for k1 C1 and k2 C2, any scales and signs */
    const double ks[] = {1.0, -1e-100, 1e100, -3.0};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            p2_mat3 sa = tc_scale(&a, ks[i]), sb = tc_scale(&unit, ks[j]);
            CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &sa, &sb, ITOL), P2_OK);
            CU_ASSERT_EQUAL(count, 0); /* radius 2 and radius 1, concentric */
            sb = tc_scale(&b, ks[j]);
            CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &sb, &sa, ITOL), P2_OK);
        }
    a = coeffs(1, 0, 1, 0, 0, -4);
    b = coeffs(1.0 / 9, 0, 1, 0, 0, -1);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            p2_mat3 sa = tc_scale(&a, ks[i]), sb = tc_scale(&b, ks[j]);
            CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &sa, &sb, ITOL), P2_OK);
            CU_ASSERT_EQUAL(count, 4);
            check_points(count, x, mult, &a, &b, 1e-15, 4);
        }
    /* a conic and a line pair: the lines' points */
    p2_vec3 l1 = {{1, 0, 0}}, l2 = {{0, 1, 0}};
    CU_ASSERT_EQUAL(p2_conic_from_lines(&pair, &l1, &l2), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_intersect(&count, x, mult, &unit, &pair, ITOL), P2_OK);
    CU_ASSERT_EQUAL(count, 4);
    check_points(count, x, mult, &unit, &pair, 1e-15, 4);
}

static void test_conics_degenerate(void)
{
    p2_mat3 unit = coeffs(1, 0, 1, 0, 0, -1), zero = {{{0}}};
    p2_vec3 x[4], keep[4];
    int count = 42, mult[4], mkeep[4];
    memset(x, 0x5a, sizeof x);
    memcpy(keep, x, sizeof x);
    memset(mult, 0x5a, sizeof mult);
    memcpy(mkeep, mult, sizeof mult);
    /* coincident: C and -3 C */
    p2_mat3 neg = tc_scale(&unit, -3);
    T_STATUS(p2_conic_intersect(&count, x, mult, &unit, &neg, ITOL), P2_EDEGENERATE);
    /* a common component: two line pairs sharing x = 0 */
    p2_vec3 a = {{1, 0, 0}}, b = {{0, 1, 0}}, c = {{1, 1, -1}};
    p2_mat3 p1, p2;
    CU_ASSERT_EQUAL(p2_conic_from_lines(&p1, &a, &b), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_from_lines(&p2, &a, &c), P2_OK);
    T_STATUS(p2_conic_intersect(&count, x, mult, &p1, &p2, ITOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_intersect(&count, x, mult, &zero, &unit, ITOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_intersect(&count, x, mult, &unit, &zero, ITOL), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(count, 42);
    CU_ASSERT(memcmp(x, keep, sizeof x) == 0);
    CU_ASSERT(memcmp(mult, mkeep, sizeof mult) == 0);
}

static void test_errors(void)
{
    const p2_mat3 c = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, zero = {{{0}}};
    const p2_vec3 l = {{0, 1, 0}}, o = {{0, 0, 0}};
    p2_vec3 x[4], keep[4];
    int count = 42, mult[4], flag = 42;
    memset(x, 0x5a, sizeof x);
    memcpy(keep, x, sizeof x);
    T_STATUS(p2_conic_intersect_line(NULL, x, &c, &l, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect_line(&count, NULL, &c, &l, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect_line(&count, x, NULL, &l, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect_line(&count, x, &c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect_line(&count, x, &c, &l, -1), P2_EINVAL);
    T_STATUS(p2_conic_intersect_line(&count, x, &zero, &l, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_intersect_line(&count, x, &c, &o, TOL), P2_EDEGENERATE);
    /* a line of a line pair lies in it */
    p2_mat3 pair;
    p2_vec3 m = {{1, 0, 0}};
    CU_ASSERT_EQUAL(p2_conic_from_lines(&pair, &l, &m), P2_OK);
    T_STATUS(p2_conic_intersect_line(&count, x, &pair, &l, TOL), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(p2_conic_is_tangent_line(&flag, &pair, &l, TOL), P2_OK);
    CU_ASSERT_EQUAL(flag, 1);
    flag = 42;
    T_STATUS(p2_conic_is_tangent_line(NULL, &c, &l, TOL), P2_EINVAL);
    T_STATUS(p2_conic_is_tangent_line(&flag, NULL, &l, TOL), P2_EINVAL);
    T_STATUS(p2_conic_is_tangent_line(&flag, &c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_is_tangent_line(&flag, &c, &l, NAN), P2_EINVAL);
    T_STATUS(p2_conic_is_tangent_line(&flag, &zero, &l, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_is_tangent_line(&flag, &c, &o, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_tangents_from_point(NULL, x, &c, &l, TOL), P2_EINVAL);
    T_STATUS(p2_conic_tangents_from_point(&count, NULL, &c, &l, TOL), P2_EINVAL);
    T_STATUS(p2_conic_tangents_from_point(&count, x, NULL, &l, TOL), P2_EINVAL);
    T_STATUS(p2_conic_tangents_from_point(&count, x, &c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_tangents_from_point(&count, x, &c, &l, -1), P2_EINVAL);
    T_STATUS(p2_conic_tangents_from_point(&count, x, &zero, &l, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_tangents_from_point(&count, x, &c, &o, TOL), P2_EDEGENERATE);
    /* a line twice: every line through a point off it is tangent */
    const p2_mat3 twice = {{{1, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    const p2_vec3 off = {{1, 0, 1}};
    T_STATUS(p2_conic_tangents_from_point(&count, x, &twice, &off, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_intersect(NULL, x, mult, &c, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect(&count, NULL, mult, &c, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect(&count, x, NULL, &c, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect(&count, x, mult, NULL, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect(&count, x, mult, &c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_intersect(&count, x, mult, &c, &c, -1), P2_EINVAL);
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++) {
        for (int i = 0; i < 9; i++) {
            p2_mat3 n = c;
            n.m[i / 3][i % 3] = bad[b];
            T_STATUS(p2_conic_intersect_line(&count, x, &n, &l, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_is_tangent_line(&flag, &n, &l, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_tangents_from_point(&count, x, &n, &l, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_intersect(&count, x, mult, &n, &c, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_intersect(&count, x, mult, &c, &n, TOL), P2_ENONFINITE);
        }
        for (int i = 0; i < 3; i++) {
            p2_vec3 n = l;
            n.v[i] = bad[b];
            T_STATUS(p2_conic_intersect_line(&count, x, &c, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_is_tangent_line(&flag, &c, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_tangents_from_point(&count, x, &c, &n, TOL), P2_ENONFINITE);
        }
    }
    CU_ASSERT_EQUAL(count, 42);
    CU_ASSERT_EQUAL(flag, 42);
    CU_ASSERT(memcmp(x, keep, sizeof x) == 0);
}

static CU_TestInfo tests[] = {
    {"a line meets a conic in 0, 1 or 2 points", test_line},
    {"tangents from outside, on and inside", test_tangents_from_point},
    {"4 points: random conics through 4 common points, under H", test_conics_random_four},
    {"random tangencies: 3 points, one double", test_conics_random_tangency},
    {"osculating and 4-fold contact", test_conics_higher_contact},
    {"constructed cases: 4, 2, 3 (tangency), 1, double contact, 0", test_conics_constructed},
    {"coincident conics and common components", test_conics_degenerate},
    {"NULL, NaN, Inf, bad tolerances, degenerate input", test_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic_intersect = {"conic_intersect", NULL, NULL, NULL, NULL, tests};
