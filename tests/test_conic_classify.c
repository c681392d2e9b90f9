/* test_conic_classify.c — degenerate conics (rank, line pairs, splitting,
 * vertex), the projective and affine classes, centre and axes. */
#include <float.h>
#include <stdio.h>

#include "conic_testutil.h"

#define N_RANDOM 500
#define TOL 1e-12
/* the tolerance of the perturbation tests: large enough that rounding
 * (~1e-16) is far below it, so below/above are decided by the perturbation */
#define PTOL 1e-8

typedef struct {
    const char *name;
    p2_mat3 c;     /* exact construction */
    int proj, aff; /* its classes */
    p2_mat3 away;  /* a unit direction that leaves the class */
    int shape;     /* the boundary is one of shape, decided by tol (else by rounding) */
} conic_case;

static p2_mat3 coeffs(double a, double b, double c, double d, double e, double f)
{
    const double k[6] = {a, b, c, d, e, f};
    p2_mat3 m;
    CU_ASSERT_FATAL(p2_conic_from_coeffs(&m, k) == P2_OK);
    return m;
}

static p2_mat3 lines(double a, double b, double c, double d, double e, double f)
{
    p2_vec3 l = {{a, b, c}}, m = {{d, e, f}};
    p2_mat3 r;
    CU_ASSERT_FATAL(p2_conic_from_lines(&r, &l, &m) == P2_OK);
    return r;
}

static p2_mat3 outer(double a, double b, double c)
{
    double v[3] = {a, b, c}, n = sqrt(a * a + b * b + c * c);
    p2_mat3 m;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m.m[i][j] = v[i] * v[j] / (n * n);
    return m;
}

static int make_cases(conic_case *k)
{
    int n = 0;
    /* away = 0: an open class, no boundary within reach */
    const p2_mat3 none = {{{0}}};
    k[n++] = (conic_case){"ellipse", coeffs(0.25, 0, 1, 0, 0, -1), P2_CONIC_PROJ_REAL,
                          P2_CONIC_ELLIPSE, none, 0};
    k[n++] = (conic_case){"circle", coeffs(1, 0, 1, 0, 0, -1), P2_CONIC_PROJ_REAL,
                          P2_CONIC_CIRCLE, outer(1, 0, 0), 1};
    k[n++] = (conic_case){"parabola", coeffs(1, 0, 0, 0, -1, 0), P2_CONIC_PROJ_REAL,
                          P2_CONIC_PARABOLA, outer(0, 1, 0), 0};
    k[n++] = (conic_case){"hyperbola", coeffs(1, 0, -1, 0, 0, -1), P2_CONIC_PROJ_REAL,
                          P2_CONIC_HYPERBOLA, none, 0};
    k[n++] = (conic_case){"imaginary", coeffs(0.25, 0, 1, 0, 0, 1), P2_CONIC_PROJ_IMAGINARY,
                          P2_CONIC_IMAGINARY, none, 0};
    k[n++] = (conic_case){"imaginary circle", coeffs(1, 0, 1, 0, 0, 1), P2_CONIC_PROJ_IMAGINARY,
                          P2_CONIC_IMAGINARY_CIRCLE, outer(1, 0, 0), 1};
    k[n++] = (conic_case){"crossing lines", lines(1, 0, -1, 0, 1, -2), P2_CONIC_PROJ_LINE_PAIR,
                          P2_CONIC_LINES_CROSSING, outer(1, 2, 1), 0};
    k[n++] = (conic_case){"parallel lines", lines(1, 0, -1, 1, 0, 1), P2_CONIC_PROJ_LINE_PAIR,
                          P2_CONIC_LINES_PARALLEL, outer(0, 1, 0), 1};
    k[n++] = (conic_case){"line and l_inf", lines(1, -1, 2, 0, 0, 1), P2_CONIC_PROJ_LINE_PAIR,
                          P2_CONIC_LINE_AND_INFINITY, outer(1, 1, 0), 0};
    k[n++] = (conic_case){"complex lines, finite point", coeffs(1, 0, 2, 0, 0, 0),
                          P2_CONIC_PROJ_COMPLEX_PAIR, P2_CONIC_COMPLEX_LINES_CROSSING,
                          outer(0, 0, 1), 0};
    k[n++] = (conic_case){"complex lines, ideal point", coeffs(1, 0, 0, 0, 0, 1),
                          P2_CONIC_PROJ_COMPLEX_PAIR, P2_CONIC_COMPLEX_LINES_PARALLEL,
                          outer(0, 1, 0), 1};
    k[n++] = (conic_case){"repeated line", lines(1, 2, -1, 1, 2, -1), P2_CONIC_PROJ_REPEATED_LINE,
                          P2_CONIC_REPEATED_LINE, outer(2, -1, 0), 0};
    k[n++] = (conic_case){"repeated l_inf", outer(0, 0, 1), P2_CONIC_PROJ_REPEATED_LINE,
                          P2_CONIC_REPEATED_INFINITY, outer(1, 0, 0), 0};
    return n;
}

/* a random symmetric matrix of unit Frobenius norm */
static p2_mat3 random_sym(t_rng *r)
{
    p2_mat3 e;
    for (int i = 0; i < 3; i++)
        for (int j = i; j < 3; j++)
            e.m[i][j] = e.m[j][i] = t_normal(r);
    return tc_scale(&e, 1.0 / t_norm_mat3(&e));
}

static void test_exact_classes(void)
{
    conic_case k[16];
    int n = make_cases(k);
    const double scales[] = {1.0, -1.0, 1e-150, -1e150};
    for (int i = 0; i < n; i++)
        for (int s = 0; s < 4; s++) {
            p2_mat3 c = tc_scale(&k[i].c, scales[s]);
            int proj = 0, aff = 0;
            CU_ASSERT_EQUAL_FATAL(p2_conic_classify(&proj, &aff, &c, TOL), P2_OK);
            CU_ASSERT_EQUAL(proj, k[i].proj);
            CU_ASSERT_EQUAL(aff, k[i].aff);
            if (proj != k[i].proj || aff != k[i].aff)
                fprintf(stderr, "%s: %d %d\n", k[i].name, proj, aff);
        }
}

/*
 * The classes are read in the conic's frame (conic_frame.h): tol decides
 * the boundaries of shape (roundness, a thin central conic against two
 * parallel lines, two lines at a small angle against one line twice);
 * the exact facts (a singular block A, a vanishing centred constant, l_inf
 * a component, so also a line twice against two parallel lines) are
 * decided at rounding, as no similarity changes them.
 * So a perturbation E of relative Frobenius size rho = 0.4 tol keeps the
 * open classes (ellipse, hyperbola, imaginary) and the shape classes, and
 * one of a few eps of each entry (the rounding of a computed C) keeps
 * every class.  Along the direction `away` with
 * rho = 100 tol the class changes, and for a shape boundary a tolerance
 * 1000x larger takes it back.
 */
static void test_perturbed_classes(void)
{
    t_rng r = {21};
    conic_case k[16];
    int n = make_cases(k);
    for (int i = 0; i < n; i++) {
        p2_mat3 c = tc_scale(&k[i].c, 1.0 / t_norm_mat3(&k[i].c));
        int open_class = t_norm_mat3(&k[i].away) == 0.0;
        int by_tol = open_class || k[i].shape;
        for (int t = 0; t < 200; t++) {
            p2_mat3 e = random_sym(&r);
            if (!by_tol) /* relative to each entry */
                for (int a = 0; a < 9; a++)
                    e.m[a / 3][a % 3] = 10.0 * e.m[a / 3][a % 3] * fabs(c.m[a / 3][a % 3]);
            p2_mat3 below = tc_add(&c, &e, by_tol ? 0.4 * PTOL : 4 * DBL_EPSILON);
            int proj = 0, aff = 0;
            CU_ASSERT_EQUAL_FATAL(p2_conic_classify(&proj, &aff, &below, PTOL), P2_OK);
            CU_ASSERT_EQUAL(proj, k[i].proj);
            CU_ASSERT_EQUAL(aff, k[i].aff);
            if (aff != k[i].aff && t < 2)
                fprintf(stderr, "%s: below gives %d\n", k[i].name, aff);
        }
        p2_mat3 above = tc_add(&c, &k[i].away, 100 * PTOL);
        int proj = 0, aff = 0;
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &above, PTOL), P2_OK);
        CU_ASSERT(open_class || aff != k[i].aff);
        if (!open_class && aff == k[i].aff)
            fprintf(stderr, "%s: still %d above tol\n", k[i].name, aff);
        /* and a shape perturbation is still below a tolerance 1000x larger */
        CU_ASSERT_EQUAL(p2_conic_classify(&proj, &aff, &above, 1000 * PTOL), P2_OK);
        CU_ASSERT(!(open_class || k[i].shape) || aff == k[i].aff);
    }
}

static void test_rank(void)
{
    conic_case k[16];
    int n = make_cases(k), rank = -1;
    for (int i = 0; i < n; i++) {
        int want = k[i].proj <= 2 ? 3 : k[i].proj <= 4 ? 2 : 1;
        CU_ASSERT_EQUAL(p2_conic_rank(&rank, &k[i].c, TOL), P2_OK);
        CU_ASSERT_EQUAL(rank, want);
    }
    /* below and above the tolerance, whatever the scale of C and of the
     * plane: a thin ellipse x^2 + 1e-9 y^2 = 1 is two parallel lines to
     * tol 1e-8, an ellipse to 1e-10; a small hyperbola x^2 - y^2 = 1e-9 is
     * a hyperbola to every tol (its shape is that of x^2 - y^2 = 1) */
    for (int e = -100; e <= 100; e += 50) {
        double s = pow(10.0, e);
        for (int ep = -50; ep <= 50; ep += 25) {
            double k = pow(10.0, ep), k2 = k * k;
            p2_mat3 thin = {{{s * k2, 0, 0}, {0, s * k2 * 1e-9, 0}, {0, 0, -s}}};
            p2_mat3 hyp = {{{s * k2, 0, 0}, {0, -s * k2, 0}, {0, 0, s * 1e-9}}};
            CU_ASSERT_EQUAL(p2_conic_rank(&rank, &thin, 1e-8), P2_OK);
            CU_ASSERT_EQUAL(rank, 2);
            CU_ASSERT_EQUAL(p2_conic_rank(&rank, &thin, 1e-10), P2_OK);
            CU_ASSERT_EQUAL(rank, 3);
            CU_ASSERT_EQUAL(p2_conic_rank(&rank, &hyp, 1e-8), P2_OK);
            CU_ASSERT_EQUAL(rank, 3);
            CU_ASSERT_EQUAL(p2_conic_rank(&rank, &hyp, 0.1), P2_OK);
            CU_ASSERT_EQUAL(rank, 3);
        }
    }
}

static void test_split(void)
{
    t_rng r = {22};
    for (int t = 0; t < N_RANDOM; t++) {
        p2_vec3 l = t_vec3(&r), m = t_vec3(&r), a, b, x;
        p2_mat3 c, back;
        int kind = 0;
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&c, &l, &m), P2_OK);
        c = tc_scale(&c, t_uniform(&r, -1e3, 1e3));
        CU_ASSERT_EQUAL_FATAL(p2_conic_split(&kind, &a, &b, &c, TOL), P2_OK);
        CU_ASSERT_EQUAL(kind, P2_CONIC_PROJ_LINE_PAIR);
        /* the same two lines, in some order: the error of an eigenvector is
         * eps |C| / gap; the gap of random lines is rarely below 1e-3 */
        double d1 = fmax(T_PROJ_DIST_VEC3(&a, &l), T_PROJ_DIST_VEC3(&b, &m));
        double d2 = fmax(T_PROJ_DIST_VEC3(&a, &m), T_PROJ_DIST_VEC3(&b, &l));
        CU_ASSERT(fmin(d1, d2) < 1e-10);
        CU_ASSERT_EQUAL(p2_conic_from_lines(&back, &a, &b), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&back, &c) < 1e-12);
        /* the null vector is the meet l x m (HZ example 2.8) */
        p2_vec3 lm = {{l.v[1] * m.v[2] - l.v[2] * m.v[1], l.v[2] * m.v[0] - l.v[0] * m.v[2],
                       l.v[0] * m.v[1] - l.v[1] * m.v[0]}};
        CU_ASSERT_EQUAL(p2_conic_vertex(&x, &c, TOL), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&x, &lm) < 1e-10);

        /* complex pair a a^T + b b^T: lines a +- i b meeting in a x b */
        p2_mat3 cc;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                cc.m[i][j] = l.v[i] * l.v[j] + m.v[i] * m.v[j];
        CU_ASSERT_EQUAL_FATAL(p2_conic_split(&kind, &a, &b, &cc, TOL), P2_OK);
        CU_ASSERT_EQUAL(kind, P2_CONIC_PROJ_COMPLEX_PAIR);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                back.m[i][j] = a.v[i] * a.v[j] + b.v[i] * b.v[j];
        CU_ASSERT(T_PROJ_DIST_MAT3(&back, &cc) < 1e-12);
        p2_vec3 ab = {{a.v[1] * b.v[2] - a.v[2] * b.v[1], a.v[2] * b.v[0] - a.v[0] * b.v[2],
                       a.v[0] * b.v[1] - a.v[1] * b.v[0]}};
        CU_ASSERT(T_PROJ_DIST_VEC3(&ab, &lm) < 1e-10);
        CU_ASSERT_EQUAL(p2_conic_vertex(&x, &cc, TOL), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&x, &lm) < 1e-10);

        /* rank 1: the repeated line */
        CU_ASSERT_EQUAL(p2_conic_from_lines(&c, &l, &l), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_split(&kind, &a, &b, &c, TOL), P2_OK);
        CU_ASSERT_EQUAL(kind, P2_CONIC_PROJ_REPEATED_LINE);
        CU_ASSERT(T_PROJ_DIST_VEC3(&a, &l) < 1e-14);
        CU_ASSERT(T_PROJ_DIST_VEC3(&b, &l) < 1e-14);
    }
}

/* A line pair perturbed at rounding still splits into two lines, each
 * moved by about rho / gap (gap = |w2| of the pair, >= 0.1 here); moved
 * off its vertex by 100 tol it is a hyperbola and no longer splits. */
static void test_split_perturbed(void)
{
    t_rng r = {24};
    for (int t = 0; t < N_RANDOM; t++) {
        p2_vec3 l = {{1, 0.2, -0.5}}, m = {{-0.3, 1, 0.4}}, a, b;
        p2_mat3 c, e = random_sym(&r);
        CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&c, &l, &m), P2_OK);
        c = tc_scale(&c, 1.0 / t_norm_mat3(&c));
        p2_mat3 cp = tc_add(&c, &e, 4 * DBL_EPSILON);
        int kind = 0;
        CU_ASSERT_EQUAL_FATAL(p2_conic_split(&kind, &a, &b, &cp, PTOL), P2_OK);
        CU_ASSERT_EQUAL(kind, P2_CONIC_PROJ_LINE_PAIR);
        double d1 = fmax(T_PROJ_DIST_VEC3(&a, &l), T_PROJ_DIST_VEC3(&b, &m));
        double d2 = fmax(T_PROJ_DIST_VEC3(&a, &m), T_PROJ_DIST_VEC3(&b, &l));
        CU_ASSERT(fmin(d1, d2) < 1e-13);
        /* above the tolerance it has rank 3 and no longer splits */
        p2_vec3 v;
        CU_ASSERT_EQUAL(p2_conic_vertex(&v, &c, PTOL), P2_OK);
        p2_mat3 vv;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                vv.m[i][j] = v.v[i] * v.v[j];
        p2_mat3 up = tc_add(&c, &vv, 100 * PTOL);
        T_STATUS(p2_conic_split(&kind, &a, &b, &up, PTOL), P2_EDEGENERATE);
    }
}

static void test_center_axes(void)
{
    t_rng r = {23};
    for (int t = 0; t < N_RANDOM; t++) {
        int hyp = t % 2, kind = 0;
        double p[5] = {t_uniform(&r, -2, 2), t_uniform(&r, -2, 2), t_uniform(&r, 0.5, 2),
                       t_uniform(&r, 0.5, 2), t_uniform(&r, -1.5, 1.5)}, q[5];
        if (!hyp && p[2] < p[3]) { /* the major axis first */
            double s = p[2];
            p[2] = p[3];
            p[3] = s;
        }
        p2_mat3 c, back;
        CU_ASSERT_EQUAL_FATAL(
            p2_conic_from_axes(&c, hyp ? P2_CONIC_HYPERBOLA : P2_CONIC_ELLIPSE, p), P2_OK);
        c = tc_scale(&c, t_uniform(&r, -10, 10));
        CU_ASSERT_EQUAL_FATAL(p2_conic_axes(&kind, q, &c, TOL), P2_OK);
        CU_ASSERT_EQUAL(kind, hyp ? P2_CONIC_HYPERBOLA : P2_CONIC_ELLIPSE);
        /* well-conditioned (axes in [0.5, 2]): a few hundred eps */
        for (int i = 0; i < 4; i++)
            CU_ASSERT_DOUBLE_EQUAL(q[i], p[i], 1e-12 * 4);
        double dth = remainder(q[4] - p[4], 3.14159265358979323846);
        /* the angle is ill-determined as the axes tend to equal: its error is
         * eps / |a - b| relative */
        CU_ASSERT(fabs(dth) < 1e-13 / fabs(p[2] - p[3]) + 1e-13);
        CU_ASSERT(q[4] > -1.5707963267948966 && q[4] <= 1.5707963267948966);
        CU_ASSERT_EQUAL(p2_conic_from_axes(&back, kind, q), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&back, &c) < 1e-11);
        p2_vec3 x, want = {{p[0], p[1], 1}};
        CU_ASSERT_EQUAL(p2_conic_center(&x, &c, TOL), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&x, &want) < 1e-13);
        /* points of the curve are on the conic */
        p2_vec3 on = tc_on_axes(p, t_uniform(&r, -1, 1), hyp);
        CU_ASSERT(tc_residual(&c, &on) < 1e-14);
    }
    /* circle: angle 0 */
    double p[5] = {1, -2, 3, 3, 0.7}, q[5];
    p2_mat3 c;
    int kind;
    CU_ASSERT_EQUAL(p2_conic_from_axes(&c, P2_CONIC_CIRCLE, p), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_axes(&kind, q, &c, TOL), P2_OK);
    CU_ASSERT_EQUAL(kind, P2_CONIC_CIRCLE);
    CU_ASSERT_DOUBLE_EQUAL(q[2], 3.0, 1e-14);
    CU_ASSERT_DOUBLE_EQUAL(q[3], 3.0, 1e-14);
    CU_ASSERT_EQUAL(q[4], 0.0);
    /* parabola: its centre is the ideal point of its axis, exactly ideal */
    p2_mat3 par = coeffs(1, 0, 0, 0, -1, 0);
    p2_vec3 x, keep;
    CU_ASSERT_EQUAL(p2_conic_center(&x, &par, TOL), P2_OK);
    CU_ASSERT_EQUAL(x.v[2], 0.0);
    CU_ASSERT_EQUAL(x.v[0], 0.0);
    CU_ASSERT_DOUBLE_EQUAL(fabs(x.v[1]), 1.0, 1e-15);
    memset(q, 0x5a, sizeof q);
    double qkeep[5];
    memcpy(qkeep, q, sizeof q);
    kind = 42;
    T_STATUS(p2_conic_axes(&kind, q, &par, TOL), P2_EIDEAL);
    /* no axes for degenerate and imaginary conics */
    p2_mat3 img = coeffs(1, 0, 1, 0, 0, 1), pair = lines(1, 0, 0, 0, 1, 0), zero = {{{0}}};
    T_STATUS(p2_conic_axes(&kind, q, &img, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_axes(&kind, q, &pair, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_axes(&kind, q, &zero, TOL), P2_EDEGENERATE);
    CU_ASSERT(memcmp(q, qkeep, sizeof q) == 0);
    CU_ASSERT_EQUAL(kind, 42);
    memset(&x, 0x5a, sizeof x);
    keep = x;
    T_STATUS(p2_conic_center(&x, &pair, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_center(&x, &zero, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&x, &keep);
}

static void test_errors(void)
{
    const p2_mat3 c = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, zero = {{{0}}};
    const p2_vec3 l = {{1, 0, 0}}, o = {{0, 0, 0}};
    const double p[5] = {0, 0, 2, 1, 0};
    p2_mat3 out, keep;
    p2_vec3 a, b, akeep;
    double q[5];
    int kind = 42, rank = 42, proj = 42, aff = 42;
    memset(&out, 0x5a, sizeof out);
    keep = out;
    memset(&a, 0x5a, sizeof a);
    akeep = a;
    b = a;

    T_STATUS(p2_conic_from_lines(NULL, &l, &l), P2_EINVAL);
    T_STATUS(p2_conic_from_lines(&out, NULL, &l), P2_EINVAL);
    T_STATUS(p2_conic_from_lines(&out, &l, NULL), P2_EINVAL);
    T_STATUS(p2_conic_from_lines(&out, &o, &l), P2_EDEGENERATE);
    T_STATUS(p2_conic_from_lines(&out, &l, &o), P2_EDEGENERATE);
    T_STATUS(p2_conic_rank(NULL, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_rank(&rank, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_rank(&rank, &c, -1), P2_EINVAL);
    T_STATUS(p2_conic_rank(&rank, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_split(NULL, &a, &b, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_split(&kind, NULL, &b, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_split(&kind, &a, NULL, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_split(&kind, &a, &b, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_split(&kind, &a, &b, &c, NAN), P2_EINVAL);
    T_STATUS(p2_conic_split(&kind, &a, &b, &c, TOL), P2_EDEGENERATE); /* rank 3 */
    T_STATUS(p2_conic_split(&kind, &a, &b, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_vertex(NULL, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_vertex(&a, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_vertex(&a, &c, -1), P2_EINVAL);
    T_STATUS(p2_conic_vertex(&a, &c, TOL), P2_EDEGENERATE); /* rank 3 */
    p2_mat3 twice = lines(1, 0, 0, 1, 0, 0);
    T_STATUS(p2_conic_vertex(&a, &twice, TOL), P2_EDEGENERATE); /* rank 1 */
    T_STATUS(p2_conic_classify(NULL, &aff, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_classify(&proj, NULL, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_classify(&proj, &aff, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_classify(&proj, &aff, &c, -1), P2_EINVAL);
    T_STATUS(p2_conic_classify(&proj, &aff, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_center(NULL, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_center(&a, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_center(&a, &c, INFINITY), P2_EINVAL);
    T_STATUS(p2_conic_axes(NULL, q, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_axes(&kind, NULL, &c, TOL), P2_EINVAL);
    T_STATUS(p2_conic_axes(&kind, q, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_axes(&kind, q, &c, -1), P2_EINVAL);
    T_STATUS(p2_conic_from_axes(NULL, P2_CONIC_ELLIPSE, p), P2_EINVAL);
    T_STATUS(p2_conic_from_axes(&out, P2_CONIC_ELLIPSE, NULL), P2_EINVAL);
    T_STATUS(p2_conic_from_axes(&out, P2_CONIC_PARABOLA, p), P2_EINVAL);
    T_STATUS(p2_conic_from_axes(&out, 0, p), P2_EINVAL);
    T_STATUS(p2_conic_from_axes(&out, P2_CONIC_CIRCLE, p), P2_EINVAL); /* a != b */
    double pbad[5] = {0, 0, 0, 1, 0};
    T_STATUS(p2_conic_from_axes(&out, P2_CONIC_ELLIPSE, pbad), P2_EINVAL);
    pbad[2] = 1;
    pbad[3] = -1;
    T_STATUS(p2_conic_from_axes(&out, P2_CONIC_HYPERBOLA, pbad), P2_EINVAL);
    /* axes so small that 1/a^2 overflows */
    double ptiny[5] = {0, 0, 1e-200, 1e-200, 0};
    T_STATUS(p2_conic_from_axes(&out, P2_CONIC_ELLIPSE, ptiny), P2_EDEGENERATE);

    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int s = 0; s < 3; s++) {
        for (int i = 0; i < 9; i++) {
            p2_mat3 n = c;
            n.m[i / 3][i % 3] = bad[s];
            T_STATUS(p2_conic_rank(&rank, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_split(&kind, &a, &b, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_vertex(&a, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_classify(&proj, &aff, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_center(&a, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_axes(&kind, q, &n, TOL), P2_ENONFINITE);
        }
        for (int i = 0; i < 3; i++) {
            p2_vec3 n = l;
            n.v[i] = bad[s];
            T_STATUS(p2_conic_from_lines(&out, &n, &l), P2_ENONFINITE);
            T_STATUS(p2_conic_from_lines(&out, &l, &n), P2_ENONFINITE);
        }
        for (int i = 0; i < 5; i++) {
            double pn[5];
            memcpy(pn, p, sizeof pn);
            pn[i] = bad[s];
            T_STATUS(p2_conic_from_axes(&out, P2_CONIC_ELLIPSE, pn), P2_ENONFINITE);
        }
    }
    T_UNTOUCHED(&out, &keep);
    T_UNTOUCHED(&a, &akeep);
    T_UNTOUCHED(&b, &akeep);
    CU_ASSERT_EQUAL(kind, 42);
    CU_ASSERT_EQUAL(rank, 42);
    CU_ASSERT_EQUAL(proj, 42);
    CU_ASSERT_EQUAL(aff, 42);
}

static CU_TestInfo tests[] = {
    {"every class from an exact construction, any scale", test_exact_classes},
    {"perturbed below the tolerance: same class; above: not", test_perturbed_classes},
    {"rank, below and above the tolerance", test_rank},
    {"split: line pairs, complex pairs, repeated lines; vertex", test_split},
    {"split a perturbed line pair, below and above tol", test_split_perturbed},
    {"centre, semi-axes, orientation and back", test_center_axes},
    {"NULL, NaN, Inf, bad tolerances, degenerate input", test_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic_classify = {"conic_classify", NULL, NULL, NULL, NULL, tests};
