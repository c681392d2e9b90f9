/* test_invariant.c — cross ratios (HZ §2.5), ratios of lengths and areas,
 * angles, and HZ table 2.1: what each class preserves and what the next one
 * up breaks. */
#include <float.h>
#include <string.h>

#include "hier_testutil.h"

#define TOL 1e-9
#define N_RANDOM 300
/* preserved: the invariants below are O(1)-conditioned functions of points
 * in [-0.5, 0.5]^2 mapped by O(1)-conditioned maps: 1e-9 is far above
 * rounding (1e-14) */
#define TOL_PRESERVED 1e-9
/* broken: a generic member of the next class changes them by O(1); 1e-6 is
 * far below that and far above TOL_PRESERVED */
#define TOL_BROKEN 1e-6

static p2_vec3 pt(double x, double y, double w)
{
    p2_vec3 p = {{x, y, w}};
    return p;
}

static void cross(p2_vec3 *out, const p2_vec3 *a, const p2_vec3 *b)
{
    p2_vec3 c = {{a->v[1] * b->v[2] - a->v[2] * b->v[1], a->v[2] * b->v[0] - a->v[0] * b->v[2],
                  a->v[0] * b->v[1] - a->v[1] * b->v[0]}};
    *out = c;
}

static void scale3(p2_vec3 *x, double k)
{
    for (int i = 0; i < 3; i++)
        x->v[i] *= k;
}

static void test_cross_ratio_exact(void)
{
    /* x = 0, 1, 2, 3 on the line y = 0: (-1)(-1) / ((-2)(-2)) = 1/4 */
    p2_vec3 x[4] = {pt(0, 0, 1), pt(1, 0, 1), pt(2, 0, 1), pt(3, 0, 1)};
    double cr = 0;
    CU_ASSERT_EQUAL(p2_cross_ratio(&cr, x, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(cr, 0.25, 1e-15);
    /* any scale of any point, negative included */
    scale3(&x[1], -3e50);
    scale3(&x[2], 1e-80);
    CU_ASSERT_EQUAL(p2_cross_ratio(&cr, x, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(cr, 0.25, 1e-15);
    /* x4 ideal: the plain ratio (x1 - x2) / (x1 - x3) = 1/2 */
    p2_vec3 y[4] = {pt(0, 0, 1), pt(1, 0, 1), pt(2, 0, 1), pt(-7, 0, 0)};
    CU_ASSERT_EQUAL(p2_cross_ratio(&cr, y, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(cr, 0.5, 1e-15);
    /* four points on the line at infinity are collinear too */
    p2_vec3 z[4] = {pt(1, 0, 0), pt(1, 1, 0), pt(1, 2, 0), pt(1, 3, 0)};
    CU_ASSERT_EQUAL(p2_cross_ratio(&cr, z, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(cr, 0.25, 1e-15);
    /* the same points on P^1 */
    double p1[8] = {0, 1, 1, 1, 2, 1, 3, 1}, q1[8] = {0, 1, 1, 1, 2, 1, 1, 0};
    CU_ASSERT_EQUAL(p2_p1_cross_ratio(&cr, p1, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(cr, 0.25, 1e-15);
    CU_ASSERT_EQUAL(p2_p1_cross_ratio(&cr, q1, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(cr, 0.5, 1e-15);
    /* four lines through p = (0, 1): their cross ratio is that of their
     * meets with y = 0 (duality) */
    p2_vec3 l[4], p = pt(0, 1, 1);
    for (int k = 0; k < 4; k++)
        cross(&l[k], &p, &x[k]);
    CU_ASSERT_EQUAL(p2_cross_ratio_lines(&cr, l, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(cr, 0.25, 1e-15);
}

static void test_ratios_exact(void)
{
    double r = 0;
    /* |(0,0)(3,4)| / |(1,1)(2,1)| = 5 */
    p2_vec3 x[4] = {pt(0, 0, 1), pt(6, 8, 2), pt(-1, -1, -1), pt(2, 1, 1)};
    CU_ASSERT_EQUAL(p2_length_ratio(&r, x, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(r, 5.0, 1e-15);
    /* areas 1/2 and 2; the reversed triangle gives the opposite sign */
    p2_vec3 t[6] = {pt(0, 0, 1), pt(1, 0, 1), pt(0, 1, 1), pt(0, 0, 1), pt(2, 0, 1), pt(0, -4, -2)};
    CU_ASSERT_EQUAL(p2_area_ratio(&r, t, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(r, 0.25, 1e-15);
    p2_vec3 tmp = t[4];
    t[4] = t[5];
    t[5] = tmp;
    CU_ASSERT_EQUAL(p2_area_ratio(&r, t, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(r, -0.25, 1e-15);
    /* y = 0 and y = x: pi/4; y = 0 and x = 3: pi/2; lines are not oriented */
    p2_vec3 l = pt(0, 1, 0), m = pt(1, -1, 0), n = pt(-2, 0, 6), mm = pt(-1, 1, 5);
    CU_ASSERT_EQUAL(p2_angle(&r, &l, &m, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(r, T_PI / 4, 1e-15);
    CU_ASSERT_EQUAL(p2_angle(&r, &l, &mm, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(r, T_PI / 4, 1e-15);
    CU_ASSERT_EQUAL(p2_angle(&r, &l, &n, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(r, T_PI / 2, 1e-15);
}

/* ---- HZ table 2.1 --------------------------------------------------------- */

static p2_vec3 map(const p2_mat3 *h, const p2_vec3 *x)
{
    p2_vec3 y;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_mul_vec(&y, h, x), P2_OK);
    return y;
}

/* l' = H^-T l HZ (2.6) */
static p2_vec3 map_line(const p2_mat3 *h, const p2_vec3 *l)
{
    p2_mat3 inv, invt;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&inv, h, 1e-12), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_mat3_transpose(&invt, &inv), P2_OK);
    return map(&invt, l);
}

static p2_vec3 rand_pt(t_rng *r)
{
    double w = t_uniform(r, 0.5, 2) * (t_next(r) & 1 ? -1 : 1);
    return pt(w * t_uniform(r, -0.5, 0.5), w * t_uniform(r, -0.5, 0.5), w);
}

static p2_vec3 comb(double a, const p2_vec3 *x, double b, const p2_vec3 *y)
{
    return pt(a * x->v[0] + b * y->v[0], a * x->v[1] + b * y->v[1], a * x->v[2] + b * y->v[2]);
}

static double rel(double before, double after)
{
    return fabs(after - before) / fmax(fabs(before), 1e-300);
}

static double dist(const p2_vec3 *a, const p2_vec3 *b)
{
    return hypot(a->v[0] / a->v[2] - b->v[0] / b->v[2], a->v[1] / a->v[2] - b->v[1] / b->v[2]);
}

static double tri_area(const p2_vec3 *a, const p2_vec3 *b, const p2_vec3 *c)
{
    double ax = a->v[0] / a->v[2], ay = a->v[1] / a->v[2];
    double bx = b->v[0] / b->v[2] - ax, by = b->v[1] / b->v[2] - ay;
    double cx = c->v[0] / c->v[2] - ax, cy = c->v[1] / c->v[2] - ay;
    return fabs(bx * cy - by * cx) / 2;
}

/* |det[x y z]| / (|x| |y| |z|): 0 when collinear (or concurrent lines) */
static double flatness(const p2_vec3 *x, const p2_vec3 *y, const p2_vec3 *z)
{
    p2_vec3 c;
    cross(&c, x, y);
    double d = c.v[0] * z->v[0] + c.v[1] * z->v[1] + c.v[2] * z->v[2];
    double nx = sqrt(x->v[0] * x->v[0] + x->v[1] * x->v[1] + x->v[2] * x->v[2]);
    double ny = sqrt(y->v[0] * y->v[0] + y->v[1] * y->v[1] + y->v[2] * y->v[2]);
    double nz = sqrt(z->v[0] * z->v[0] + z->v[1] * z->v[1] + z->v[2] * z->v[2]);
    return fabs(d) / (nx * ny * nz);
}

/*
 * How much H changes the invariant of one flag on a random configuration:
 * a relative change for the numbers, a distance from the property (0 when
 * it holds) for the incidences.  P2_INV_ORDER_OF_CONTACT is not measured
 * here (it needs conics): -1.
 */
static double change(unsigned flag, const p2_mat3 *h, t_rng *r)
{
    p2_vec3 x[6], y[6];
    for (int k = 0; k < 6; k++) {
        x[k] = rand_pt(r);
        y[k] = map(h, &x[k]);
    }
    double a, b;
    switch (flag) {
    case P2_INV_CONCURRENCY: {
        /* three lines through x0 */
        p2_vec3 l[3], m[3];
        for (int k = 0; k < 3; k++) {
            cross(&l[k], &x[0], &x[k + 1]);
            m[k] = map_line(h, &l[k]);
        }
        return flatness(&m[0], &m[1], &m[2]);
    }
    case P2_INV_COLLINEARITY: {
        p2_vec3 z = comb(0.3, &x[0], 0.7, &x[1]), w = map(h, &z);
        return flatness(&y[0], &y[1], &w);
    }
    case P2_INV_CROSS_RATIO: {
        p2_vec3 c[4], d[4];
        const double s[4] = {0.0, 1.0, 0.3, 0.7};
        for (int k = 0; k < 4; k++) {
            c[k] = comb(1 - s[k], &x[0], s[k], &x[1]);
            d[k] = map(h, &c[k]);
        }
        CU_ASSERT_EQUAL_FATAL(p2_cross_ratio(&a, c, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_cross_ratio(&b, d, TOL), P2_OK);
        return rel(a, b);
    }
    case P2_INV_PARALLELISM: {
        /* x0 x1 and x2 x3 with x3 - x2 = x1 - x0 */
        p2_vec3 x3 = pt(x[2].v[0] / x[2].v[2] + x[1].v[0] / x[1].v[2] - x[0].v[0] / x[0].v[2],
                        x[2].v[1] / x[2].v[2] + x[1].v[1] / x[1].v[2] - x[0].v[1] / x[0].v[2], 1);
        p2_vec3 l, m, y3 = map(h, &x3), p;
        cross(&l, &y[0], &y[1]);
        cross(&m, &y[2], &y3);
        cross(&p, &l, &m); /* their meet: ideal when parallel */
        return fabs(p.v[2]) / sqrt(p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2]);
    }
    case P2_INV_AREA_RATIO:
        CU_ASSERT_EQUAL_FATAL(p2_area_ratio(&a, x, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_area_ratio(&b, y, TOL), P2_OK);
        return rel(a, b);
    case P2_INV_PARALLEL_LENGTH_RATIO: {
        /* x0 x1 and x2 (x2 + 2.7 (x1 - x0)) */
        p2_vec3 c[4] = {x[0], x[1], x[2], x[2]}, d[4];
        for (int i = 0; i < 2; i++)
            c[3].v[i] = x[2].v[i] / x[2].v[2] + 2.7 * (x[1].v[i] / x[1].v[2] - x[0].v[i] / x[0].v[2]);
        c[3].v[2] = 1;
        for (int k = 0; k < 4; k++)
            d[k] = map(h, &c[k]);
        CU_ASSERT_EQUAL_FATAL(p2_length_ratio(&a, c, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_length_ratio(&b, d, TOL), P2_OK);
        return rel(a, b);
    }
    case P2_INV_CENTROID: {
        p2_vec3 g = pt(0, 0, 1), gy = pt(0, 0, 1);
        for (int i = 0; i < 2; i++) {
            g.v[i] = (x[0].v[i] / x[0].v[2] + x[1].v[i] / x[1].v[2] + x[2].v[i] / x[2].v[2]) / 3;
            gy.v[i] = (y[0].v[i] / y[0].v[2] + y[1].v[i] / y[1].v[2] + y[2].v[i] / y[2].v[2]) / 3;
        }
        p2_vec3 hg = map(h, &g);
        return dist(&hg, &gy) / dist(&y[0], &y[1]);
    }
    case P2_INV_LINE_AT_INFINITY: {
        p2_vec3 i1 = pt(1, 0, 0), i2 = pt(0.3, 1, 0), j1 = map(h, &i1), j2 = map(h, &i2);
        return fabs(j1.v[2]) / hypot(j1.v[0], j1.v[1]) + fabs(j2.v[2]) / hypot(j2.v[0], j2.v[1]);
    }
    case P2_INV_LENGTH_RATIO:
        CU_ASSERT_EQUAL_FATAL(p2_length_ratio(&a, x, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_length_ratio(&b, y, TOL), P2_OK);
        return rel(a, b);
    case P2_INV_ANGLE: {
        p2_vec3 l, m;
        cross(&l, &x[0], &x[1]);
        cross(&m, &x[2], &x[3]);
        p2_vec3 l2 = map_line(h, &l), m2 = map_line(h, &m);
        CU_ASSERT_EQUAL_FATAL(p2_angle(&a, &l, &m, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_angle(&b, &l2, &m2, TOL), P2_OK);
        return rel(a, b);
    }
    case P2_INV_CIRCULAR_POINTS: {
        /* I = (1, i, 0) maps to (h11 + i h12, h21 + i h22, h31 + i h32):
         * proportional to I or J = (1, -i, 0) when y2 = +-i y1 and y3 = 0 */
        double y1r = h->m[0][0], y1i = h->m[0][1], y2r = h->m[1][0], y2i = h->m[1][1];
        double n = hypot(hypot(y1r, y1i), hypot(y2r, y2i));
        double to_i = hypot(y2r + y1i, y2i - y1r), to_j = hypot(y2r - y1i, y2i + y1r);
        return (fmin(to_i, to_j) + hypot(h->m[2][0], h->m[2][1])) / n;
    }
    case P2_INV_LENGTH:
        return rel(dist(&x[0], &x[1]), dist(&y[0], &y[1]));
    case P2_INV_AREA:
        return rel(tri_area(&x[0], &x[1], &x[2]), tri_area(&y[0], &y[1], &y[2]));
    default:
        return -1;
    }
}

static void test_table_2_1(void)
{
    t_rng r = {61};
    const int classes[] = {P2_CLASS_EUCLIDEAN, P2_CLASS_ISOMETRY, P2_CLASS_SIMILARITY,
                           P2_CLASS_AFFINE, P2_CLASS_PROJECTIVE};
    for (int c = 0; c < 5; c++) {
        unsigned mine, up = 0;
        CU_ASSERT_EQUAL_FATAL(p2_invariants_preserved(&mine, classes[c]), P2_OK);
        if (c < 4)
            CU_ASSERT_EQUAL_FATAL(p2_invariants_preserved(&up, classes[c] == P2_CLASS_EUCLIDEAN
                                                          ? P2_CLASS_SIMILARITY : classes[c] + 1), P2_OK);
        int broken_ok = 0;
        for (int k = 0; k < N_RANDOM; k++) {
            p2_mat3 h = t_member(&r, classes[c]);
            t_scale_mat3(&h, t_scale(&r));
            for (unsigned f = 1; f <= P2_INV_AREA; f <<= 1) {
                if (!(mine & f))
                    continue;
                double d = change(f, &h, &r);
                CU_ASSERT(d <= TOL_PRESERVED);
            }
            if (c == 4)
                continue;
            /* a member of the next class up breaks at least one */
            p2_mat3 g = t_member(&r, classes[c] == P2_CLASS_EUCLIDEAN ? P2_CLASS_SIMILARITY
                                                                     : classes[c] + 1);
            double worst = 0;
            for (unsigned f = 1; f <= P2_INV_AREA; f <<= 1)
                if ((mine & f) && !(up & f))
                    worst = fmax(worst, change(f, &g, &r));
            broken_ok += worst > TOL_BROKEN;
        }
        if (c < 4)
            CU_ASSERT_EQUAL(broken_ok, N_RANDOM);
    }
}

static void test_bad_input(void)
{
    p2_vec3 x[6] = {pt(0, 0, 1), pt(1, 0, 1), pt(2, 0, 1), pt(3, 0, 1), pt(0, 1, 1), pt(1, 1, 1)};
    p2_vec3 l = pt(0, 1, 0), m = pt(1, 1, 0);
    double r = 42, p1[8] = {0, 1, 1, 1, 2, 1, 3, 1};
    /* NULL and tolerances */
    T_STATUS(p2_cross_ratio(NULL, x, TOL), P2_EINVAL);
    T_STATUS(p2_cross_ratio(&r, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_cross_ratio_lines(NULL, x, TOL), P2_EINVAL);
    T_STATUS(p2_cross_ratio_lines(&r, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_p1_cross_ratio(NULL, p1, TOL), P2_EINVAL);
    T_STATUS(p2_p1_cross_ratio(&r, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_length_ratio(NULL, x, TOL), P2_EINVAL);
    T_STATUS(p2_length_ratio(&r, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_area_ratio(NULL, x, TOL), P2_EINVAL);
    T_STATUS(p2_area_ratio(&r, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_angle(NULL, &l, &m, TOL), P2_EINVAL);
    T_STATUS(p2_angle(&r, NULL, &m, TOL), P2_EINVAL);
    T_STATUS(p2_angle(&r, &l, NULL, TOL), P2_EINVAL);
    const double badtol[] = {-1.0, NAN, INFINITY};
    for (int b = 0; b < 3; b++) {
        T_STATUS(p2_cross_ratio(&r, x, badtol[b]), P2_EINVAL);
        T_STATUS(p2_cross_ratio_lines(&r, x, badtol[b]), P2_EINVAL);
        T_STATUS(p2_p1_cross_ratio(&r, p1, badtol[b]), P2_EINVAL);
        T_STATUS(p2_length_ratio(&r, x, badtol[b]), P2_EINVAL);
        T_STATUS(p2_area_ratio(&r, x, badtol[b]), P2_EINVAL);
        T_STATUS(p2_angle(&r, &l, &m, badtol[b]), P2_EINVAL);
    }
    /* non-finite, in every coordinate */
    for (int k = 0; k < 18; k++) {
        p2_vec3 n[6];
        memcpy(n, x, sizeof n);
        n[k / 3].v[k % 3] = k & 1 ? NAN : -INFINITY;
        if (k < 12) {
            T_STATUS(p2_cross_ratio(&r, n, TOL), P2_ENONFINITE);
            T_STATUS(p2_cross_ratio_lines(&r, n, TOL), P2_ENONFINITE);
            T_STATUS(p2_length_ratio(&r, n, TOL), P2_ENONFINITE);
        }
        T_STATUS(p2_area_ratio(&r, n, TOL), P2_ENONFINITE);
        if (k < 3) {
            T_STATUS(p2_angle(&r, &n[0], &m, TOL), P2_ENONFINITE);
            T_STATUS(p2_angle(&r, &l, &n[0], TOL), P2_ENONFINITE);
        }
        if (k < 8) {
            double q[8];
            memcpy(q, p1, sizeof q);
            q[k] = INFINITY;
            T_STATUS(p2_p1_cross_ratio(&r, q, TOL), P2_ENONFINITE);
        }
    }
    /* not collinear, scale-invariantly: 1e-6 off the line is refused at
     * tol 1e-9 whatever the scale of the points, accepted at tol 1e-3 */
    p2_vec3 off[4] = {pt(0, 0, 1), pt(1, 0, 1), pt(2, 1e-6, 1), pt(3, 0, 1)};
    for (int e = -100; e <= 100; e += 100) {
        p2_vec3 o[4];
        memcpy(o, off, sizeof o);
        for (int k = 0; k < 4; k++)
            scale3(&o[k], pow(10.0, e) * (k & 1 ? -1 : 1));
        T_STATUS(p2_cross_ratio(&r, o, TOL), P2_EDEGENERATE);
        T_STATUS(p2_cross_ratio_lines(&r, o, TOL), P2_EDEGENERATE);
        CU_ASSERT_EQUAL(p2_cross_ratio(&r, o, 1e-3), P2_OK);
        r = 42;
    }
    /* x1 = x3 (infinite), all coincident, zero vectors */
    p2_vec3 same13[4] = {pt(0, 0, 1), pt(1, 0, 1), pt(0, 0, 5), pt(3, 0, 1)};
    p2_vec3 all[4] = {pt(1, 2, 1), pt(2, 4, 2), pt(-1, -2, -1), pt(1, 2, 1)};
    p2_vec3 zero[4] = {pt(0, 0, 1), pt(0, 0, 0), pt(2, 0, 1), pt(3, 0, 1)};
    T_STATUS(p2_cross_ratio(&r, same13, TOL), P2_EDEGENERATE);
    T_STATUS(p2_cross_ratio(&r, all, TOL), P2_EDEGENERATE);
    T_STATUS(p2_cross_ratio(&r, zero, TOL), P2_EDEGENERATE);
    double p1same[8] = {0, 1, 1, 1, 0, 2, 3, 1}, p1zero[8] = {0, 0, 1, 1, 2, 1, 3, 1};
    T_STATUS(p2_p1_cross_ratio(&r, p1same, TOL), P2_EDEGENERATE);
    T_STATUS(p2_p1_cross_ratio(&r, p1zero, TOL), P2_EDEGENERATE);
    /* ratios: ideal points, zero length, flat triangle, zero vectors */
    p2_vec3 ideal[6] = {pt(0, 0, 1), pt(1, 0, 0), pt(2, 0, 1), pt(3, 0, 1), pt(0, 1, 1), pt(1, 1, 1)};
    p2_vec3 nearideal[4] = {pt(0, 0, 1), pt(1, 0, 1e-12), pt(2, 0, 1), pt(3, 0, 1)};
    T_STATUS(p2_length_ratio(&r, ideal, TOL), P2_EIDEAL);
    T_STATUS(p2_length_ratio(&r, nearideal, TOL), P2_EIDEAL);
    T_STATUS(p2_area_ratio(&r, ideal, TOL), P2_EIDEAL);
    /* with tol = 0 only x3 = 0 is ideal, and x1/x3 = 1e10/1e-310 is a
     * finite point whose coordinate exceeds DBL_MAX: out of range, not
     * ideal (p2geom(3), Range) */
    p2_vec3 far[6] = {pt(1e10, 0, 1e-310), pt(0, 0, 1), pt(1, 0, 1), pt(0, 0, 1), pt(0, 1, 1),
                      pt(1, 1, 1)};
    T_STATUS(p2_length_ratio(&r, far, 0.0), P2_ERANGE);
    T_STATUS(p2_area_ratio(&r, far, 0.0), P2_ERANGE);
    p2_vec3 far2[6] = {pt(0, 0, 1), pt(1, 0, 1), pt(0, 1, 1), pt(1e10, 0, 1e-310), pt(0, 0, 1),
                       pt(0, 1, 1)};
    T_STATUS(p2_length_ratio(&r, far2 + 2, 0.0), P2_ERANGE);
    T_STATUS(p2_area_ratio(&r, far2, 0.0), P2_ERANGE);
    p2_vec3 flat[6] = {pt(0, 0, 1), pt(1, 0, 1), pt(0, 1, 1), pt(0, 0, 1), pt(1, 1, 1), pt(2, 2, 1)};
    T_STATUS(p2_area_ratio(&r, flat, TOL), P2_EDEGENERATE);
    p2_vec3 zl[4] = {pt(0, 0, 1), pt(1, 0, 1), pt(2, 1, 1), pt(4, 2, 2)};
    T_STATUS(p2_length_ratio(&r, zl, TOL), P2_EDEGENERATE);
    T_STATUS(p2_length_ratio(&r, zero, TOL), P2_EDEGENERATE);
    p2_vec3 zero6[6] = {pt(0, 0, 1), pt(0, 0, 0), pt(2, 0, 1), pt(3, 0, 1), pt(0, 1, 1), pt(1, 1, 1)};
    T_STATUS(p2_area_ratio(&r, zero6, TOL), P2_EDEGENERATE);
    /* angle: the line at infinity has no direction; (0,0,0) is no line */
    p2_vec3 linf = pt(0, 0, 3), z = pt(0, 0, 0);
    T_STATUS(p2_angle(&r, &linf, &m, TOL), P2_EIDEAL);
    T_STATUS(p2_angle(&r, &l, &linf, TOL), P2_EIDEAL);
    T_STATUS(p2_angle(&r, &z, &m, TOL), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(r, 42);
}

/* The one test of the line at infinity: p2_angle and p2_line_angle give
 * one answer (code and bits) for every input, l and k l alike */
static void test_one_ideal_line_test(void)
{
    /* l = (0.9e-12, 0.9e-12, 1): at infinity at tol = 1e-12 (its direction
     * is 0.9e-12 of c), a line at pi/4 at tol = 0 and at tol = 1e-13 */
    p2_vec3 l = pt(0.9e-12, 0.9e-12, 1), m = pt(1, 0, 0);
    double a = 42, b = 43;
    T_STATUS(p2_angle(&a, &l, &m, 1e-12), P2_EIDEAL);
    T_STATUS(p2_line_angle(&b, &l, &m, 1e-12), P2_EIDEAL);
    CU_ASSERT(a == 42 && b == 43);
    T_STATUS(p2_angle(&a, &m, &l, 1e-12), P2_EIDEAL);
    T_STATUS(p2_line_angle(&b, &m, &l, 1e-12), P2_EIDEAL);
    const double tols[] = {0.0, 1e-13};
    for (int t = 0; t < 2; t++) {
        T_STATUS(p2_angle(&a, &l, &m, tols[t]), P2_OK);
        T_STATUS(p2_line_angle(&b, &l, &m, tols[t]), P2_OK);
        CU_ASSERT(a == b && fabs(a - atan(1.0)) <= 2e-16);
    }
    /* a seeded sweep across the boundary: directions 10^-16..10^-8 of c,
     * either sign, scaled by k = +-2^+-300 and +-1e+-100, three tolerances */
    t_rng r = {2101};
    const double ks[] = {1.0, -1.0, 0x1p300, -0x1p-300, 1e100, -1e-100};
    const double ts[] = {0.0, 1e-12, 1e-9};
    int ideal = 0, finite = 0;
    for (int i = 0; i < 3000; i++) {
        double e = pow(10.0, t_uniform(&r, -16, -8)), th = t_uniform(&r, -3.2, 3.2);
        double c = t_uniform(&r, -1, 1);
        p2_vec3 u = pt(e * cos(th) * c, e * sin(th) * c, c);
        p2_vec3 v = pt(t_uniform(&r, -1, 1), t_uniform(&r, -1, 1), t_uniform(&r, -1e3, 1e3));
        double tol = ts[i % 3];
        int ra = p2_angle(&a, &u, &v, tol), rb = p2_line_angle(&b, &u, &v, tol);
        CU_ASSERT_EQUAL(ra, rb);
        CU_ASSERT(ra != P2_OK || memcmp(&a, &b, sizeof a) == 0);
        ideal += ra == P2_EIDEAL;
        finite += ra == P2_OK;
        for (size_t k = 0; k < sizeof ks / sizeof ks[0]; k++) {
            p2_vec3 ku = pt(ks[k] * u.v[0], ks[k] * u.v[1], ks[k] * u.v[2]);
            double x = 44;
            int rk = p2_angle(&x, &ku, &v, tol);
            CU_ASSERT_EQUAL(rk, ra);
            /* bits for a power of 2 (the direction is scaled exactly), the
             * rounding of k u otherwise */
            if (rk == P2_OK && ra == P2_OK)
                CU_ASSERT(k < 4 ? x == a : fabs(x - a) <= 4e-16 * (1 + a));
        }
    }
    /* both sides of the boundary were met */
    CU_ASSERT(ideal > 100 && finite > 100);
}

static CU_TestInfo tests[] = {
    {"one ideal-line test: p2_angle and p2_line_angle agree", test_one_ideal_line_test},
    {"cross ratio: points, ideal points, P^1, lines", test_cross_ratio_exact},
    {"length ratio, area ratio, angle", test_ratios_exact},
    {"table 2.1: preserved by the class, broken by the next", test_table_2_1},
    {"NULL, NaN, tolerances, degenerate, ideal", test_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_invariant = {"invariant", NULL, NULL, NULL, NULL, tests};
