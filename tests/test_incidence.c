/* test_incidence.c — points and lines: join, meet, ideal points, incidence,
 * distances, angles, parallels. */
#include <float.h>
#include <string.h>

#include "testutil.h"

#define N_RANDOM 1000
#define TOL 1e-12 /* the relative tolerance the tests pass to the library */

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * x . (x × y) = 0 computed in double precision (unit roundoff u): each entry
 * of l = x × y is a difference of two products, off by at most
 * 2u (|x_j y_k| + |x_k y_j|), so |x . dl| <= 4 sqrt(3) u |x|^2 |y|; the dot
 * product adds 3u |x| |l|.  Relative to |x| |l| = |x|^2 |y| sin(x, y) that is
 * (4 sqrt(3) / sin + 3) u, below 76 u = 38 eps for sin >= 0.1 (the loops
 * skip draws closer than that); the unit vectors p2_incident forms add a few
 * u more.  64 eps bounds it all.
 */
#define TOL_INCIDENT (64 * DBL_EPSILON)

static double dot(const p2_vec3 *a, const p2_vec3 *b)
{
    return a->v[0] * b->v[0] + a->v[1] * b->v[1] + a->v[2] * b->v[2];
}

static double norm(const p2_vec3 *a)
{
    return sqrt(dot(a, a));
}

static p2_vec3 scaled(const p2_vec3 *a, double k)
{
    p2_vec3 r = {{k * a->v[0], k * a->v[1], k * a->v[2]}};
    return r;
}

/* T_PROJ_DIST_VEC3 after scaling both by their largest entry, so that
 * vectors near the ends of the double range compare too */
static double proj_dist_any_scale(const p2_vec3 *a, const p2_vec3 *b)
{
    double ma = fmax(fabs(a->v[0]), fmax(fabs(a->v[1]), fabs(a->v[2])));
    double mb = fmax(fabs(b->v[0]), fmax(fabs(b->v[1]), fabs(b->v[2])));
    p2_vec3 as = scaled(a, 1.0 / ma), bs = scaled(b, 1.0 / mb);
    return T_PROJ_DIST_VEC3(&as, &bs);
}

static p2_vec3 combo(double s, const p2_vec3 *a, double t, const p2_vec3 *b)
{
    p2_vec3 r;
    for (int i = 0; i < 3; i++)
        r.v[i] = s * a->v[i] + t * b->v[i];
    return r;
}

/* a finite point drawn in [-1, 1]^2 with x3 of either sign */
static p2_vec3 finite_point(t_rng *r)
{
    double w = t_uniform(r, 0.5, 2.0) * (t_next(r) & 1 ? -1.0 : 1.0);
    p2_vec3 x = {{w * t_uniform(r, -1, 1), w * t_uniform(r, -1, 1), w}};
    return x;
}

static void test_exact_vectors(void)
{
    /* the lines x = 1 and y = 1 meet at (1, 1) */
    p2_vec3 l = {{-1, 0, 1}}, m = {{0, -1, 1}}, x, want = {{1, 1, 1}};
    CU_ASSERT_EQUAL(p2_meet(&x, &l, &m, TOL), P2_OK);
    CU_ASSERT(memcmp(&x, &want, sizeof x) == 0);
    /* x = 1 and x = 2 meet at infinity, in the direction of the y axis */
    p2_vec3 l2 = {{-1, 0, 2}}, want_ideal = {{0, 1, 0}};
    CU_ASSERT_EQUAL(p2_meet(&x, &l, &l2, TOL), P2_OK);
    CU_ASSERT(memcmp(&x, &want_ideal, sizeof x) == 0);
    /* the line through (0, 0) and (1, 1) is y = x: (-1, 1, 0) */
    p2_vec3 o = {{0, 0, 1}}, p = {{1, 1, 1}}, j, want_j = {{-1, 1, 0}};
    CU_ASSERT_EQUAL(p2_join(&j, &o, &p, TOL), P2_OK);
    CU_ASSERT(memcmp(&j, &want_j, sizeof j) == 0);
    /* the line at infinity */
    p2_vec3 linf, want_linf = {{0, 0, 1}};
    CU_ASSERT_EQUAL(p2_line_at_infinity(&linf), P2_OK);
    CU_ASSERT(memcmp(&linf, &want_linf, sizeof linf) == 0);
    T_STATUS(p2_line_at_infinity(NULL), P2_EINVAL);
    /* two ideal points join in the line at infinity */
    p2_vec3 d1 = {{1, 0, 0}}, d2 = {{0, 1, 0}};
    CU_ASSERT_EQUAL(p2_join(&j, &d1, &d2, TOL), P2_OK);
    CU_ASSERT(memcmp(&j, &want_linf, sizeof j) == 0);
}

static void test_join_meet_random(void)
{
    t_rng r = {101};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_vec3 x = t_vec3(&r), y = t_vec3(&r), l, m, z;
        if (T_PROJ_DIST_VEC3(&x, &y) < 0.1)
            continue; /* nearly coincident: the bound above does not hold */
        CU_ASSERT_EQUAL_FATAL(p2_join(&l, &x, &y, TOL), P2_OK);
        int on = 0;
        CU_ASSERT_EQUAL(p2_incident(&on, &x, &l, TOL_INCIDENT), P2_OK);
        CU_ASSERT_EQUAL(on, 1);
        CU_ASSERT_EQUAL(p2_incident(&on, &y, &l, TOL_INCIDENT), P2_OK);
        CU_ASSERT_EQUAL(on, 1);
        /* meet of two lines through x is x again */
        p2_vec3 y2 = t_vec3(&r);
        CU_ASSERT_EQUAL_FATAL(p2_join(&m, &x, &y2, TOL), P2_OK);
        if (T_PROJ_DIST_VEC3(&l, &m) < 0.1)
            continue;
        CU_ASSERT_EQUAL_FATAL(p2_meet(&z, &l, &m, TOL), P2_OK);
        /* conditioning: both lines are well separated, so the meet is x to
         * a few hundred ulps */
        CU_ASSERT(T_PROJ_DIST_VEC3(&z, &x) < 1e-13);
        /* join(x, y) = -join(y, x) exactly */
        p2_vec3 lr;
        CU_ASSERT_EQUAL(p2_join(&lr, &y, &x, TOL), P2_OK);
        for (int i = 0; i < 3; i++)
            CU_ASSERT_EQUAL(lr.v[i], -l.v[i]);
    }
}

static void test_join_scale_invariant(void)
{
    t_rng r = {102};
    const double scales[] = {1e-300, 1e-150, -3.0, 0.1, 1e150, 1e300};
    for (int k = 0; k < 100; k++) {
        p2_vec3 x = t_vec3(&r), y = t_vec3(&r), l1;
        CU_ASSERT_EQUAL_FATAL(p2_join(&l1, &x, &y, TOL), P2_OK);
        for (size_t s = 0; s < sizeof scales / sizeof scales[0]; s++) {
            p2_vec3 xs = scaled(&x, scales[s]), ls;
            CU_ASSERT_EQUAL_FATAL(p2_join(&ls, &xs, &y, TOL), P2_OK);
            CU_ASSERT(proj_dist_any_scale(&ls, &l1) < 1e-15);
            CU_ASSERT(ls.v[0] != 0.0 || ls.v[1] != 0.0 || ls.v[2] != 0.0);
            CU_ASSERT(isfinite(ls.v[0]) && isfinite(ls.v[1]) && isfinite(ls.v[2]));
        }
        /* scaling by a power of two scales the join exactly */
        p2_vec3 x2 = scaled(&x, 0x1p-100), l2;
        CU_ASSERT_EQUAL(p2_join(&l2, &x2, &y, TOL), P2_OK);
        for (int i = 0; i < 3; i++)
            CU_ASSERT_EQUAL(l2.v[i], l1.v[i] * 0x1p-100);
    }
}

static void test_coincident(void)
{
    p2_vec3 x = {{1, 2, 3}}, xk = {{-3, -6, -9}}, out = {{7, 7, 7}}, keep = out;
    T_STATUS(p2_join(&out, &x, &xk, 0.0), P2_EDEGENERATE);
    T_STATUS(p2_meet(&out, &x, &xk, 0.0), P2_EDEGENERATE);
    T_STATUS(p2_join(&out, &x, &x, TOL), P2_EDEGENERATE);
    p2_vec3 zero = {{0, 0, 0}};
    T_STATUS(p2_join(&out, &x, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_meet(&out, &zero, &x, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&out, &keep);
    /* points 1e-9 apart (relative) are one point at tol 1e-8, two at 1e-10,
     * whatever their scale: |x × y| / (|x| |y|) is the sine of their angle */
    for (int e = -200; e <= 200; e += 100) {
        double k = pow(10.0, e);
        p2_vec3 a = {{k, 0, 0}}, b = {{k, k * 1e-9, 0}};
        T_STATUS(p2_join(&out, &a, &b, 1e-8), P2_EDEGENERATE);
        T_STATUS(p2_meet(&out, &a, &b, 1e-8), P2_EDEGENERATE);
        CU_ASSERT_EQUAL(p2_join(&out, &a, &b, 1e-10), P2_OK);
    }
}

static void test_point_normalize(void)
{
    p2_vec3 x = {{2, 4, -2}}, out, want = {{-1, -2, 1}};
    CU_ASSERT_EQUAL(p2_point_normalize(&out, &x, TOL), P2_OK);
    CU_ASSERT(memcmp(&out, &want, sizeof out) == 0);
    CU_ASSERT_EQUAL(p2_point_normalize(&x, &x, TOL), P2_OK); /* aliasing */
    CU_ASSERT(memcmp(&x, &want, sizeof x) == 0);
    p2_vec3 keep = out;
    p2_vec3 ideal = {{1, 2, 0}}, near = {{1e10, 0, 1}}, zero = {{0, 0, 0}};
    T_STATUS(p2_point_normalize(&out, &ideal, 0.0), P2_EIDEAL);
    T_STATUS(p2_point_normalize(&out, &near, 1e-9), P2_EIDEAL);
    T_STATUS(p2_point_normalize(&out, &zero, TOL), P2_EDEGENERATE);
    /* tol = 0 and x3 so small that x1/x3 overflows: still no infinity out */
    p2_vec3 huge = {{1e300, 0, 1e-300}};
    T_STATUS(p2_point_normalize(&out, &huge, 0.0), P2_EIDEAL);
    T_UNTOUCHED(&out, &keep);
    CU_ASSERT_EQUAL(p2_point_normalize(&out, &near, 1e-11), P2_OK);
    CU_ASSERT_EQUAL(out.v[0], 1e10);
}

static void test_line_normalize(void)
{
    p2_vec3 l = {{3, 4, 10}}, out;
    CU_ASSERT_EQUAL(p2_line_normalize(&out, &l, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(out.v[0], 0.6, DBL_EPSILON);
    CU_ASSERT_DOUBLE_EQUAL(out.v[1], 0.8, DBL_EPSILON);
    CU_ASSERT_DOUBLE_EQUAL(out.v[2], 2.0, 2 * DBL_EPSILON);
    /* the orientation of the normal is kept: -l gives -out */
    p2_vec3 ln = scaled(&l, -1e200), outn;
    CU_ASSERT_EQUAL(p2_line_normalize(&outn, &ln, TOL), P2_OK);
    for (int i = 0; i < 3; i++)
        CU_ASSERT_DOUBLE_EQUAL(outn.v[i], -out.v[i], 4 * DBL_EPSILON);
    p2_vec3 keep = out;
    p2_vec3 linf = {{0, 0, 5}}, near = {{1e-10, 0, 1}}, zero = {{0, 0, 0}};
    T_STATUS(p2_line_normalize(&out, &linf, 0.0), P2_EIDEAL);
    T_STATUS(p2_line_normalize(&out, &near, 1e-9), P2_EIDEAL);
    T_STATUS(p2_line_normalize(&out, &zero, TOL), P2_EDEGENERATE);
    p2_vec3 huge = {{1e-300, 0, 1e300}};
    T_STATUS(p2_line_normalize(&out, &huge, 0.0), P2_EIDEAL);
    T_UNTOUCHED(&out, &keep);
    CU_ASSERT_EQUAL(p2_line_normalize(&out, &near, 1e-11), P2_OK);
}

static void test_is_ideal(void)
{
    const double scales[] = {1e-300, -1.0, 7.0, 1e300};
    for (size_t s = 0; s < 4; s++) {
        double k = scales[s];
        p2_vec3 ideal = {{k, 2 * k, 0}}, near = {{k, 2 * k, k * 1e-20}}, fin = {{k, 2 * k, k}};
        int yes = -1;
        CU_ASSERT_EQUAL(p2_point_is_ideal(&yes, &ideal, 0.0), P2_OK);
        CU_ASSERT_EQUAL(yes, 1);
        CU_ASSERT_EQUAL(p2_point_is_ideal(&yes, &near, TOL), P2_OK);
        CU_ASSERT_EQUAL(yes, 1);
        CU_ASSERT_EQUAL(p2_point_is_ideal(&yes, &near, 0.0), P2_OK);
        CU_ASSERT_EQUAL(yes, 0);
        CU_ASSERT_EQUAL(p2_point_is_ideal(&yes, &fin, TOL), P2_OK);
        CU_ASSERT_EQUAL(yes, 0);
    }
    /* the boundary: |x3| <= tol max(|x1|, |x2|) */
    p2_vec3 edge = {{-4, 1, 1}};
    int yes = -1;
    CU_ASSERT_EQUAL(p2_point_is_ideal(&yes, &edge, 0.25), P2_OK);
    CU_ASSERT_EQUAL(yes, 1);
    CU_ASSERT_EQUAL(p2_point_is_ideal(&yes, &edge, 0.2499), P2_OK);
    CU_ASSERT_EQUAL(yes, 0);
    p2_vec3 zero = {{0, 0, 0}};
    yes = 42;
    T_STATUS(p2_point_is_ideal(&yes, &zero, TOL), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(yes, 42);
}

static void test_incident_collinear_concurrent(void)
{
    t_rng r = {103};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_vec3 x = t_vec3(&r), y = t_vec3(&r), z, l, m, n;
        if (T_PROJ_DIST_VEC3(&x, &y) < 0.1)
            continue;
        double s = t_uniform(&r, -1, 1), t = t_uniform(&r, -1, 1);
        z = combo(s, &x, t, &y); /* on the line through x and y */
        if (norm(&z) < 0.1)
            continue;
        int yes = -1;
        CU_ASSERT_EQUAL(p2_collinear(&yes, &x, &y, &z, TOL_INCIDENT), P2_OK);
        CU_ASSERT_EQUAL(yes, 1);
        CU_ASSERT_EQUAL_FATAL(p2_join(&l, &x, &y, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_incident(&yes, &z, &l, TOL_INCIDENT), P2_OK);
        CU_ASSERT_EQUAL(yes, 1);
        /* scale invariance, negative scales included */
        p2_vec3 zk = scaled(&z, -1e120), lk = scaled(&l, 1e-120);
        CU_ASSERT_EQUAL(p2_incident(&yes, &zk, &lk, TOL_INCIDENT), P2_OK);
        CU_ASSERT_EQUAL(yes, 1);
        /* a random third point is off the line: |det| of three random unit
         * vectors is below 1e-6 with probability ~1e-6 */
        p2_vec3 w = t_vec3(&r);
        CU_ASSERT_EQUAL(p2_collinear(&yes, &x, &y, &w, TOL), P2_OK);
        CU_ASSERT_EQUAL(yes, 0);
        CU_ASSERT_EQUAL(p2_incident(&yes, &w, &l, TOL), P2_OK);
        CU_ASSERT_EQUAL(yes, 0);
        /* three lines through z are concurrent; three random ones are not */
        p2_vec3 a = t_vec3(&r), b = t_vec3(&r), c = t_vec3(&r);
        if (T_PROJ_DIST_VEC3(&a, &z) < 0.1 || T_PROJ_DIST_VEC3(&b, &z) < 0.1
            || T_PROJ_DIST_VEC3(&c, &z) < 0.1)
            continue;
        CU_ASSERT_EQUAL_FATAL(p2_join(&l, &z, &a, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_join(&m, &z, &b, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_join(&n, &z, &c, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_concurrent(&yes, &l, &m, &n, 1e-13), P2_OK);
        CU_ASSERT_EQUAL(yes, 1);
        CU_ASSERT_EQUAL(p2_concurrent(&yes, &a, &b, &c, TOL), P2_OK);
        CU_ASSERT_EQUAL(yes, 0);
    }
    /* every ideal point is on the line at infinity, exactly */
    p2_vec3 linf, d = {{3, -5, 0}};
    int yes = -1;
    CU_ASSERT_EQUAL(p2_line_at_infinity(&linf), P2_OK);
    CU_ASSERT_EQUAL(p2_incident(&yes, &d, &linf, 0.0), P2_OK);
    CU_ASSERT_EQUAL(yes, 1);
    /* the zero vector */
    p2_vec3 x = {{1, 2, 3}}, zero = {{0, 0, 0}};
    yes = 42;
    T_STATUS(p2_incident(&yes, &zero, &x, TOL), P2_EDEGENERATE);
    T_STATUS(p2_incident(&yes, &x, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_collinear(&yes, &x, &x, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_concurrent(&yes, &zero, &x, &x, TOL), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(yes, 42);
    /* two equal points are collinear with any third */
    p2_vec3 y = {{0, 1, 7}};
    CU_ASSERT_EQUAL(p2_collinear(&yes, &x, &x, &y, 0.0), P2_OK);
    CU_ASSERT_EQUAL(yes, 1);
}

static void test_distance_angle(void)
{
    /* 3x + 4y - 5 = 0: the origin is at -1, (3, 4) at +4, whatever the
     * scale of the point; -l flips the sign */
    p2_vec3 l = {{3, 4, -5}}, o = {{0, 0, 1}}, p = {{-6, -8, -2}}, ln = {{-6, -8, 10}};
    double d = 0;
    CU_ASSERT_EQUAL(p2_point_line_distance(&d, &o, &l, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(d, -1.0, 2 * DBL_EPSILON);
    CU_ASSERT_EQUAL(p2_point_line_distance(&d, &p, &l, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(d, 4.0, 8 * DBL_EPSILON);
    CU_ASSERT_EQUAL(p2_point_line_distance(&d, &p, &ln, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(d, -4.0, 8 * DBL_EPSILON);
    /* angles: the x axis and y = x, perpendicular and parallel lines */
    p2_vec3 xaxis = {{0, 1, 0}}, diag = {{1, -1, 0}}, yaxis = {{1, 0, 0}}, para = {{0, -2, 5}};
    double th = -1;
    CU_ASSERT_EQUAL(p2_line_angle(&th, &xaxis, &diag, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(th, M_PI / 4, 2 * DBL_EPSILON);
    CU_ASSERT_EQUAL(p2_line_angle(&th, &xaxis, &yaxis, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(th, M_PI / 2, 2 * DBL_EPSILON);
    CU_ASSERT_EQUAL(p2_line_angle(&th, &xaxis, &para, TOL), P2_OK);
    CU_ASSERT_EQUAL(th, 0.0);
    /* the angle is unoriented: in [0, pi/2], the same for -m */
    t_rng r = {104};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_vec3 a = t_vec3(&r), b = t_vec3(&r), bn = scaled(&b, -1e-100);
        double t1, t2;
        if (fabs(a.v[0]) + fabs(a.v[1]) < 0.1 || fabs(b.v[0]) + fabs(b.v[1]) < 0.1)
            continue;
        CU_ASSERT_EQUAL_FATAL(p2_line_angle(&t1, &a, &b, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_line_angle(&t2, &a, &bn, TOL), P2_OK);
        CU_ASSERT(t1 >= 0.0 && t1 <= M_PI / 2);
        CU_ASSERT_DOUBLE_EQUAL(t1, t2, 4 * DBL_EPSILON);
    }
    /* errors: ideal point, line at infinity, zero vectors */
    p2_vec3 ideal = {{1, 1, 0}}, linf = {{0, 0, 2}}, zero = {{0, 0, 0}};
    d = 42;
    th = 42;
    T_STATUS(p2_point_line_distance(&d, &ideal, &l, TOL), P2_EIDEAL);
    T_STATUS(p2_point_line_distance(&d, &o, &linf, TOL), P2_EIDEAL);
    T_STATUS(p2_point_line_distance(&d, &zero, &l, TOL), P2_EDEGENERATE);
    T_STATUS(p2_point_line_distance(&d, &o, &zero, TOL), P2_EDEGENERATE);
    p2_vec3 far = {{1e300, 0, 1e-300}};
    T_STATUS(p2_point_line_distance(&d, &far, &l, 0.0), P2_EIDEAL); /* overflow */
    T_STATUS(p2_line_angle(&th, &linf, &l, TOL), P2_EIDEAL);
    T_STATUS(p2_line_angle(&th, &l, &linf, TOL), P2_EIDEAL);
    T_STATUS(p2_line_angle(&th, &zero, &l, TOL), P2_EDEGENERATE);
    T_STATUS(p2_line_angle(&th, &l, &zero, TOL), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(d, 42);
    CU_ASSERT_EQUAL(th, 42);
}

static void test_direction_parallel_perpendicular(void)
{
    p2_vec3 l = {{1, 2, 3}}, d, want = {{2, -1, 0}};
    CU_ASSERT_EQUAL(p2_line_direction(&d, &l, TOL), P2_OK);
    CU_ASSERT(memcmp(&d, &want, sizeof d) == 0);
    t_rng r = {105};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_vec3 a = t_vec3(&r), x = finite_point(&r), dir, dir2, linf, meet, par, per;
        if (fabs(a.v[0]) + fabs(a.v[1]) < 0.1)
            continue;
        /* the direction is the meet with the line at infinity */
        CU_ASSERT_EQUAL_FATAL(p2_line_direction(&dir, &a, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_line_at_infinity(&linf), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_meet(&meet, &a, &linf, TOL), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&meet, &dir) < 1e-15);
        /* the parallel through x passes through x, has the same direction,
         * and the same orientation of its normal */
        CU_ASSERT_EQUAL_FATAL(p2_line_parallel_through(&par, &a, &x, TOL), P2_OK);
        int on = -1;
        CU_ASSERT_EQUAL(p2_incident(&on, &x, &par, TOL_INCIDENT), P2_OK);
        CU_ASSERT_EQUAL(on, 1);
        CU_ASSERT_EQUAL_FATAL(p2_line_direction(&dir2, &par, TOL), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&dir2, &dir) < 1e-15);
        CU_ASSERT(par.v[0] * a.v[0] + par.v[1] * a.v[1] > 0);
        double th = -1, dist = -1;
        CU_ASSERT_EQUAL(p2_line_angle(&th, &a, &par, TOL), P2_OK);
        CU_ASSERT(th <= 4 * DBL_EPSILON);
        CU_ASSERT_EQUAL(p2_point_line_distance(&dist, &x, &par, TOL), P2_OK);
        CU_ASSERT(fabs(dist) < 1e-14);
        /* the perpendicular through x passes through x at a right angle */
        CU_ASSERT_EQUAL_FATAL(p2_line_perpendicular_through(&per, &a, &x, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_incident(&on, &x, &per, TOL_INCIDENT), P2_OK);
        CU_ASSERT_EQUAL(on, 1);
        CU_ASSERT_EQUAL(p2_line_angle(&th, &a, &per, TOL), P2_OK);
        CU_ASSERT_DOUBLE_EQUAL(th, M_PI / 2, 4 * DBL_EPSILON);
        /* independent of the scale of x (sign included) and of l */
        p2_vec3 xk = scaled(&x, -0x1p-600), ak = scaled(&a, 0x1p+500), park;
        CU_ASSERT_EQUAL_FATAL(p2_line_parallel_through(&park, &ak, &xk, TOL), P2_OK);
        for (int i = 0; i < 3; i++)
            CU_ASSERT_EQUAL(park.v[i], par.v[i] * 0x1p-100);
    }
    /* through a point of l: l itself, up to a positive factor */
    p2_vec3 on_l = {{1, 1, -1}}, par;
    CU_ASSERT_EQUAL(p2_line_parallel_through(&par, &l, &on_l, TOL), P2_OK);
    for (int i = 0; i < 3; i++)
        CU_ASSERT_EQUAL(par.v[i], l.v[i]);
    /* errors */
    p2_vec3 linf = {{0, 0, 1}}, ideal = {{1, 0, 0}}, zero = {{0, 0, 0}}, x = {{1, 1, 1}};
    p2_vec3 out = {{5, 5, 5}}, keep = out;
    T_STATUS(p2_line_direction(&out, &linf, TOL), P2_EIDEAL);
    T_STATUS(p2_line_direction(&out, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_line_parallel_through(&out, &linf, &x, TOL), P2_EIDEAL);
    T_STATUS(p2_line_parallel_through(&out, &l, &ideal, TOL), P2_EIDEAL);
    T_STATUS(p2_line_parallel_through(&out, &zero, &x, TOL), P2_EDEGENERATE);
    T_STATUS(p2_line_parallel_through(&out, &l, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_line_perpendicular_through(&out, &linf, &x, TOL), P2_EIDEAL);
    T_STATUS(p2_line_perpendicular_through(&out, &l, &ideal, TOL), P2_EIDEAL);
    T_STATUS(p2_line_perpendicular_through(&out, &zero, &x, TOL), P2_EDEGENERATE);
    T_STATUS(p2_line_perpendicular_through(&out, &l, &zero, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&out, &keep);
}

static void test_bad_input(void)
{
    p2_vec3 x = {{1, 2, 3}}, y = {{3, 1, 2}}, z = {{2, 3, 1}}, out = {{9, 9, 9}}, keep = out;
    int yes = 42;
    double d = 42;
    /* NULL pointers, each in turn */
    T_STATUS(p2_join(NULL, &x, &y, TOL), P2_EINVAL);
    T_STATUS(p2_join(&out, NULL, &y, TOL), P2_EINVAL);
    T_STATUS(p2_join(&out, &x, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_meet(NULL, &x, &y, TOL), P2_EINVAL);
    T_STATUS(p2_meet(&out, NULL, &y, TOL), P2_EINVAL);
    T_STATUS(p2_meet(&out, &x, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_point_normalize(NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_point_normalize(&out, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_line_normalize(NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_line_normalize(&out, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_point_is_ideal(NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_point_is_ideal(&yes, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_incident(NULL, &x, &y, TOL), P2_EINVAL);
    T_STATUS(p2_incident(&yes, NULL, &y, TOL), P2_EINVAL);
    T_STATUS(p2_incident(&yes, &x, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_collinear(NULL, &x, &y, &z, TOL), P2_EINVAL);
    T_STATUS(p2_collinear(&yes, NULL, &y, &z, TOL), P2_EINVAL);
    T_STATUS(p2_collinear(&yes, &x, NULL, &z, TOL), P2_EINVAL);
    T_STATUS(p2_collinear(&yes, &x, &y, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_concurrent(NULL, &x, &y, &z, TOL), P2_EINVAL);
    T_STATUS(p2_concurrent(&yes, NULL, &y, &z, TOL), P2_EINVAL);
    T_STATUS(p2_concurrent(&yes, &x, NULL, &z, TOL), P2_EINVAL);
    T_STATUS(p2_concurrent(&yes, &x, &y, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_point_line_distance(NULL, &x, &y, TOL), P2_EINVAL);
    T_STATUS(p2_point_line_distance(&d, NULL, &y, TOL), P2_EINVAL);
    T_STATUS(p2_point_line_distance(&d, &x, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_line_angle(NULL, &x, &y, TOL), P2_EINVAL);
    T_STATUS(p2_line_angle(&d, NULL, &y, TOL), P2_EINVAL);
    T_STATUS(p2_line_angle(&d, &x, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_line_direction(NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_line_direction(&out, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_line_parallel_through(NULL, &x, &y, TOL), P2_EINVAL);
    T_STATUS(p2_line_parallel_through(&out, NULL, &y, TOL), P2_EINVAL);
    T_STATUS(p2_line_parallel_through(&out, &x, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_line_perpendicular_through(NULL, &x, &y, TOL), P2_EINVAL);
    T_STATUS(p2_line_perpendicular_through(&out, NULL, &y, TOL), P2_EINVAL);
    T_STATUS(p2_line_perpendicular_through(&out, &x, NULL, TOL), P2_EINVAL);

    /* bad tolerances */
    const double bad_tol[] = {-1.0, -0.0 - 1e-300, NAN, INFINITY, -INFINITY};
    for (size_t b = 0; b < sizeof bad_tol / sizeof bad_tol[0]; b++) {
        double t = bad_tol[b];
        T_STATUS(p2_join(&out, &x, &y, t), P2_EINVAL);
        T_STATUS(p2_meet(&out, &x, &y, t), P2_EINVAL);
        T_STATUS(p2_point_normalize(&out, &x, t), P2_EINVAL);
        T_STATUS(p2_line_normalize(&out, &x, t), P2_EINVAL);
        T_STATUS(p2_point_is_ideal(&yes, &x, t), P2_EINVAL);
        T_STATUS(p2_incident(&yes, &x, &y, t), P2_EINVAL);
        T_STATUS(p2_collinear(&yes, &x, &y, &z, t), P2_EINVAL);
        T_STATUS(p2_concurrent(&yes, &x, &y, &z, t), P2_EINVAL);
        T_STATUS(p2_point_line_distance(&d, &x, &y, t), P2_EINVAL);
        T_STATUS(p2_line_angle(&d, &x, &y, t), P2_EINVAL);
        T_STATUS(p2_line_direction(&out, &x, t), P2_EINVAL);
        T_STATUS(p2_line_parallel_through(&out, &x, &y, t), P2_EINVAL);
        T_STATUS(p2_line_perpendicular_through(&out, &x, &y, t), P2_EINVAL);
    }

    /* NaN and infinities in each coordinate of each input */
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++)
        for (int i = 0; i < 3; i++) {
            p2_vec3 n = x;
            n.v[i] = bad[b];
            T_STATUS(p2_join(&out, &n, &y, TOL), P2_ENONFINITE);
            T_STATUS(p2_join(&out, &y, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_meet(&out, &n, &y, TOL), P2_ENONFINITE);
            T_STATUS(p2_meet(&out, &y, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_point_normalize(&out, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_line_normalize(&out, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_point_is_ideal(&yes, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_incident(&yes, &n, &y, TOL), P2_ENONFINITE);
            T_STATUS(p2_incident(&yes, &y, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_collinear(&yes, &n, &y, &z, TOL), P2_ENONFINITE);
            T_STATUS(p2_collinear(&yes, &y, &n, &z, TOL), P2_ENONFINITE);
            T_STATUS(p2_collinear(&yes, &y, &z, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_concurrent(&yes, &n, &y, &z, TOL), P2_ENONFINITE);
            T_STATUS(p2_concurrent(&yes, &y, &n, &z, TOL), P2_ENONFINITE);
            T_STATUS(p2_concurrent(&yes, &y, &z, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_point_line_distance(&d, &n, &y, TOL), P2_ENONFINITE);
            T_STATUS(p2_point_line_distance(&d, &y, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_line_angle(&d, &n, &y, TOL), P2_ENONFINITE);
            T_STATUS(p2_line_angle(&d, &y, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_line_direction(&out, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_line_parallel_through(&out, &n, &y, TOL), P2_ENONFINITE);
            T_STATUS(p2_line_parallel_through(&out, &y, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_line_perpendicular_through(&out, &n, &y, TOL), P2_ENONFINITE);
            T_STATUS(p2_line_perpendicular_through(&out, &y, &n, TOL), P2_ENONFINITE);
        }
    T_UNTOUCHED(&out, &keep);
    CU_ASSERT_EQUAL(yes, 42);
    CU_ASSERT_EQUAL(d, 42);
}

static CU_TestInfo tests[] = {
    {"exact joins and meets, the line at infinity", test_exact_vectors},
    {"x . (x × y) = 0 and meet(join, join) on random data", test_join_meet_random},
    {"join of k x over 600 decades", test_join_scale_invariant},
    {"coincident points and lines: P2_EDEGENERATE", test_coincident},
    {"point normalisation and P2_EIDEAL", test_point_normalize},
    {"line normalisation and the line at infinity", test_line_normalize},
    {"ideal points to a relative tolerance", test_is_ideal},
    {"incidence, collinearity, concurrency", test_incident_collinear_concurrent},
    {"signed distance and angle", test_distance_angle},
    {"direction, parallel and perpendicular through a point", test_direction_parallel_perpendicular},
    {"NULL, NaN, Inf and bad tolerances", test_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_incidence = {"incidence", NULL, NULL, NULL, NULL, tests};
