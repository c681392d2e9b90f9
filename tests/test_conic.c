/* test_conic.c — representation, evaluation, tangents, polarity, duality. */
#include <float.h>

#include "conic_testutil.h"

#define N_RANDOM 500
#define TOL 1e-12 /* the scale-invariant tolerance passed to the calls */

static void test_coeffs(void)
{
    const double k[6] = {1, 2, 3, 4, 5, 6};
    p2_mat3 c, s;
    double back[6];
    CU_ASSERT_EQUAL(p2_conic_from_coeffs(&c, k), P2_OK);
    const p2_mat3 want = {{{1, 1, 2}, {1, 3, 2.5}, {2, 2.5, 6}}};
    CU_ASSERT(memcmp(&c, &want, sizeof c) == 0);
    CU_ASSERT_EQUAL(p2_conic_to_coeffs(back, &c), P2_OK);
    CU_ASSERT(memcmp(back, k, sizeof back) == 0);
    /* a non-symmetric matrix: its symmetric part is what is read */
    p2_mat3 a = {{{1, 3, 0}, {-1, 3, 5}, {4, 0, 6}}};
    CU_ASSERT_EQUAL(p2_conic_to_coeffs(back, &a), P2_OK);
    CU_ASSERT_EQUAL(back[1], 2.0);
    CU_ASSERT_EQUAL(back[3], 4.0);
    CU_ASSERT_EQUAL(back[4], 5.0);
    CU_ASSERT_EQUAL(p2_conic_symmetrize(&s, &a), P2_OK);
    CU_ASSERT(memcmp(&s, &want, sizeof s) == 0);
    CU_ASSERT_EQUAL(p2_conic_symmetrize(&a, &a), P2_OK); /* aliasing */
    CU_ASSERT(memcmp(&a, &want, sizeof a) == 0);
}

static void test_eval_contains(void)
{
    /* the unit circle x^2 + y^2 - 1 = 0 */
    const double k[6] = {1, 0, 1, 0, 0, -1};
    p2_mat3 c;
    CU_ASSERT_EQUAL(p2_conic_from_coeffs(&c, k), P2_OK);
    p2_vec3 on = {{0.6, 0.8, 1}}, centre = {{0, 0, 1}};
    double v;
    CU_ASSERT_EQUAL(p2_conic_eval(&v, &c, &on), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(v, 0.0, 4 * DBL_EPSILON);
    CU_ASSERT_EQUAL(p2_conic_eval(&v, &c, &centre), P2_OK);
    CU_ASSERT_EQUAL(v, -1.0);
    /* the same answer for kC and kx, k over 300 decades and both signs */
    const double ks[] = {1e-150, -1e-8, 1, -3, 1e150};
    for (size_t a = 0; a < 5; a++)
        for (size_t b = 0; b < 5; b++) {
            p2_mat3 kc = tc_scale(&c, ks[a]);
            p2_vec3 kx = {{on.v[0] * ks[b], on.v[1] * ks[b], ks[b]}};
            p2_vec3 ko = {{0, 0, ks[b]}};
            int is_on = -1;
            CU_ASSERT_EQUAL(p2_conic_contains(&is_on, &kc, &kx, TOL), P2_OK);
            CU_ASSERT_EQUAL(is_on, 1);
            CU_ASSERT_EQUAL(p2_conic_contains(&is_on, &kc, &ko, TOL), P2_OK);
            CU_ASSERT_EQUAL(is_on, 0);
        }
    /* below and above the tolerance: x = (1 + e, 0, 1) gives
     * |x^T C^ x| / |x|^2 = (2e + e^2) / (sqrt 3 (2 + 2e + e^2)) ~ e / sqrt 3 */
    p2_vec3 near = {{1 + 1e-9, 0, 1}};
    int is_on;
    CU_ASSERT_EQUAL(p2_conic_contains(&is_on, &c, &near, 1e-9), P2_OK);
    CU_ASSERT_EQUAL(is_on, 1);
    CU_ASSERT_EQUAL(p2_conic_contains(&is_on, &c, &near, 1e-10), P2_OK);
    CU_ASSERT_EQUAL(is_on, 0);
    /* ideal points: the hyperbola x^2 - y^2 = 1 passes through (1, 1, 0) */
    const double h[6] = {1, 0, -1, 0, 0, -1};
    p2_vec3 ideal = {{1, 1, 0}};
    CU_ASSERT_EQUAL(p2_conic_from_coeffs(&c, h), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_contains(&is_on, &c, &ideal, TOL), P2_OK);
    CU_ASSERT_EQUAL(is_on, 1);
}

static void test_tangent(void)
{
    t_rng r = {11};
    for (int n = 0; n < N_RANDOM; n++) {
        double p[5];
        p2_mat3 c = tc_ellipse(&r, p);
        p2_vec3 x = tc_on_axes(p, t_uniform(&r, 0, 6.283), 0), l, pts[2];
        /* x from the parametrisation is on C to a few eps; 1e-10 leaves room
         * and is far below the residual of any point off C by > 1e-9 */
        CU_ASSERT_EQUAL_FATAL(p2_conic_tangent(&l, &c, &x, 1e-10), P2_OK);
        /* the tangent passes through x, is tangent (l^T C* l = 0) and meets
         * C only at x; the double point is the eigenvector of a simple
         * eigenvalue, accurate to a few eps times the condition of C */
        CU_ASSERT(fabs(tc_dot(&l, &x)) / tc_norm(&x) < 1e-14);
        int tangent = 0, count = -1;
        CU_ASSERT_EQUAL(p2_conic_is_tangent_line(&tangent, &c, &l, 1e-10), P2_OK);
        CU_ASSERT_EQUAL(tangent, 1);
        CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, pts, &c, &l, 1e-10), P2_OK);
        CU_ASSERT_EQUAL_FATAL(count, 1);
        CU_ASSERT(T_PROJ_DIST_VEC3(&pts[0], &x) < 1e-10);
        /* l = C x (HZ result 2.7) up to scale */
        p2_vec3 cx;
        CU_ASSERT_EQUAL(p2_mat3_mul_vec(&cx, &c, &x), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&cx, &l) < 1e-14);
    }
}

static void test_pole_polar(void)
{
    t_rng r = {12};
    for (int n = 0; n < N_RANDOM; n++) {
        p2_mat3 c = tc_real_conic(&r);
        p2_vec3 x = t_vec3(&r), l, y, m;
        CU_ASSERT_EQUAL_FATAL(p2_conic_polar(&l, &c, &x, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_conic_pole(&y, &c, &l, TOL), P2_OK);
        /* C has condition <= ~30 (eigenvalues in [0.5, 1.5], H near I):
         * the round trip loses a few hundred eps at most */
        CU_ASSERT(T_PROJ_DIST_VEC3(&x, &y) < 1e-12);
        CU_ASSERT_DOUBLE_EQUAL(tc_norm(&l), 1.0, 4 * DBL_EPSILON);
        /* a negative multiple of C, a tiny multiple of x: the same polar */
        p2_mat3 kc = tc_scale(&c, -1e-200);
        p2_vec3 kx = {{x.v[0] * 1e200, x.v[1] * 1e200, x.v[2] * 1e200}};
        CU_ASSERT_EQUAL(p2_conic_polar(&m, &kc, &kx, TOL), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&m, &l) < 1e-14);
    }
    /* exact: the polar of the centre of a circle is the line at infinity */
    const double k[6] = {1, 0, 1, -2, 0, -3}; /* (x - 1)^2 + y^2 = 4 */
    p2_mat3 c;
    p2_vec3 centre = {{1, 0, 1}}, l, inf = {{0, 0, 1}}, back;
    CU_ASSERT_EQUAL(p2_conic_from_coeffs(&c, k), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_polar(&l, &c, &centre, TOL), P2_OK);
    CU_ASSERT(T_PROJ_DIST_VEC3(&l, &inf) < 1e-15);
    CU_ASSERT_EQUAL(p2_conic_pole(&back, &c, &inf, TOL), P2_OK);
    CU_ASSERT(T_PROJ_DIST_VEC3(&back, &centre) < 1e-15);
}

static p2_mat3 mul3(const p2_mat3 *a, const p2_mat3 *b, const p2_mat3 *c)
{
    p2_mat3 ab, abc;
    CU_ASSERT(p2_mat3_mul(&ab, a, b) == P2_OK);
    CU_ASSERT(p2_mat3_mul(&abc, &ab, c) == P2_OK);
    return abc;
}

static void test_dual(void)
{
    t_rng r = {13};
    for (int n = 0; n < N_RANDOM; n++) {
        p2_mat3 c = tc_real_conic(&r), d, prod;
        CU_ASSERT_EQUAL_FATAL(p2_conic_dual(&d, &c), P2_OK);
        /* C C* = det(C^) I, a multiple of I: C* = C^-1 up to scale; the
         * cofactors of a matrix of condition <= ~30 carry ~30 eps */
        CU_ASSERT_EQUAL(p2_mat3_mul(&prod, &c, &d), P2_OK);
        const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
        CU_ASSERT(T_PROJ_DIST_MAT3(&prod, &eye) < 1e-13);
        /* under x' = Hx: C' = H^-T C H^-1 (HZ result 2.13), C*' = H C* H^T
         * (HZ result 2.14), and C*' ~ adj(C'); H has condition <= ~3 and
         * enters twice on each side: a few hundred eps */
        p2_mat3 h = t_homography(&r), hi, hit, ht;
        CU_ASSERT_EQUAL(p2_mat3_inverse(&hi, &h, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_transpose(&hit, &hi), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_transpose(&ht, &h), P2_OK);
        p2_mat3 c2 = mul3(&hit, &c, &hi), d2 = mul3(&h, &d, &ht), dual2;
        CU_ASSERT_EQUAL(p2_conic_dual(&dual2, &c2), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&dual2, &d2) < 1e-12);
        /* a tangent line of C is a point of C*: l^T C* l = 0 */
        p2_vec3 x = t_vec3(&r), l, pts[2];
        int count, tangent;
        CU_ASSERT_EQUAL(p2_conic_polar(&l, &c, &x, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_conic_intersect_line(&count, pts, &c, &l, TOL), P2_OK);
        for (int i = 0; i < count; i++) {
            p2_vec3 t;
            CU_ASSERT_EQUAL(p2_conic_tangent(&t, &c, &pts[i], 1e-10), P2_OK);
            CU_ASSERT(tc_residual(&d, &t) < 1e-12);
            CU_ASSERT_EQUAL(p2_conic_is_tangent_line(&tangent, &c, &t, 1e-10), P2_OK);
            CU_ASSERT_EQUAL(tangent, 1);
        }
    }
    /* degenerate: the dual of a line pair is the rank-1 x x^T of its vertex,
     * and the dual of that is 0: (C*)* != C */
    p2_vec3 l = {{1, 0, -1}}, m = {{0, 1, -2}}, v = {{1, 2, 1}};
    p2_mat3 c, d, dd, vv;
    CU_ASSERT_EQUAL(p2_conic_from_lines(&c, &l, &m), P2_OK);
    CU_ASSERT_EQUAL(p2_conic_dual(&d, &c), P2_OK);
    CU_ASSERT_EQUAL(p2_dual_conic_from_points(&vv, &v, &v), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&d, &vv) < 1e-15);
    CU_ASSERT_EQUAL(p2_conic_dual(&dd, &d), P2_OK);
    CU_ASSERT(t_norm_mat3(&dd) < 1e-15);
}

static void test_degenerate_duals(void)
{
    /* x y^T + y x^T: the lines through x or through y */
    p2_vec3 x = {{1, 2, 1}}, y = {{-1, 0, 1}}, other = {{3, 3, 1}}, l;
    p2_mat3 d;
    CU_ASSERT_EQUAL(p2_dual_conic_from_points(&d, &x, &y), P2_OK);
    int rank;
    CU_ASSERT_EQUAL(p2_conic_rank(&rank, &d, TOL), P2_OK);
    CU_ASSERT_EQUAL(rank, 2);
    double val;
    l.v[0] = x.v[1] * other.v[2] - x.v[2] * other.v[1];
    l.v[1] = x.v[2] * other.v[0] - x.v[0] * other.v[2];
    l.v[2] = x.v[0] * other.v[1] - x.v[1] * other.v[0];
    CU_ASSERT_EQUAL(p2_conic_eval(&val, &d, &l), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(val, 0.0, 1e-15);
    p2_vec3 miss = {{1, 1, -5}};
    CU_ASSERT_EQUAL(p2_conic_eval(&val, &d, &miss), P2_OK);
    CU_ASSERT(fabs(val) > 0.1);
    /* C*_inf = diag(1, 1, 0); a circle passes through the circular points
     * (1, +-i, 0): a - c = 0 and b = 0 */
    p2_mat3 ci;
    const p2_mat3 want = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}};
    CU_ASSERT_EQUAL(p2_dual_conic_circular_points(&ci), P2_OK);
    CU_ASSERT(memcmp(&ci, &want, sizeof ci) == 0);
    CU_ASSERT_EQUAL(p2_conic_rank(&rank, &ci, TOL), P2_OK);
    CU_ASSERT_EQUAL(rank, 2);
}

static void test_errors(void)
{
    const p2_mat3 c = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, zero = {{{0}}};
    const p2_vec3 x = {{1, 0, 1}}, o = {{0, 0, 0}}, off = {{0, 0, 1}};
    const double k[6] = {1, 0, 1, 0, 0, -1};
    p2_mat3 out, keep;
    p2_vec3 vout, vkeep;
    double coef[6], ckeep[6], val = 42;
    int flag = 42;
    memset(&out, 0x5a, sizeof out);
    keep = out;
    memset(&vout, 0x5a, sizeof vout);
    vkeep = vout;
    memset(coef, 0x5a, sizeof coef);
    memcpy(ckeep, coef, sizeof coef);

    T_STATUS(p2_conic_from_coeffs(NULL, k), P2_EINVAL);
    T_STATUS(p2_conic_from_coeffs(&out, NULL), P2_EINVAL);
    T_STATUS(p2_conic_to_coeffs(NULL, &c), P2_EINVAL);
    T_STATUS(p2_conic_to_coeffs(coef, NULL), P2_EINVAL);
    T_STATUS(p2_conic_symmetrize(NULL, &c), P2_EINVAL);
    T_STATUS(p2_conic_symmetrize(&out, NULL), P2_EINVAL);
    T_STATUS(p2_conic_eval(NULL, &c, &x), P2_EINVAL);
    T_STATUS(p2_conic_eval(&val, NULL, &x), P2_EINVAL);
    T_STATUS(p2_conic_eval(&val, &c, NULL), P2_EINVAL);
    T_STATUS(p2_conic_contains(NULL, &c, &x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_contains(&flag, NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_contains(&flag, &c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_contains(&flag, &c, &x, -1), P2_EINVAL);
    T_STATUS(p2_conic_contains(&flag, &c, &x, NAN), P2_EINVAL);
    T_STATUS(p2_conic_polar(NULL, &c, &x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_polar(&vout, NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_polar(&vout, &c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_polar(&vout, &c, &x, INFINITY), P2_EINVAL);
    T_STATUS(p2_conic_tangent(NULL, &c, &x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_tangent(&vout, NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_tangent(&vout, &c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_tangent(&vout, &c, &x, -1), P2_EINVAL);
    T_STATUS(p2_conic_pole(NULL, &c, &x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_pole(&vout, NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_conic_pole(&vout, &c, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_conic_pole(&vout, &c, &x, -1), P2_EINVAL);
    T_STATUS(p2_conic_dual(NULL, &c), P2_EINVAL);
    T_STATUS(p2_conic_dual(&out, NULL), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_points(NULL, &x, &x), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_points(&out, NULL, &x), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_points(&out, &x, NULL), P2_EINVAL);
    T_STATUS(p2_dual_conic_circular_points(NULL), P2_EINVAL);

    /* the zero conic, the zero vector, off-conic points, singular points */
    T_STATUS(p2_conic_contains(&flag, &zero, &x, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_contains(&flag, &c, &o, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_polar(&vout, &zero, &x, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_polar(&vout, &c, &o, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_tangent(&vout, &c, &off, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_tangent(&vout, &zero, &x, TOL), P2_EDEGENERATE);
    p2_vec3 l1 = {{1, 0, 0}}, l2 = {{0, 1, 0}}, vertex = {{0, 0, 1}};
    p2_mat3 pair;
    CU_ASSERT_EQUAL(p2_conic_from_lines(&pair, &l1, &l2), P2_OK);
    T_STATUS(p2_conic_polar(&vout, &pair, &vertex, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_tangent(&vout, &pair, &vertex, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_pole(&vout, &pair, &l1, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_pole(&vout, &zero, &l1, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_pole(&vout, &c, &o, TOL), P2_EDEGENERATE);
    T_STATUS(p2_conic_dual(&out, &zero), P2_EDEGENERATE);
    T_STATUS(p2_dual_conic_from_points(&out, &o, &x), P2_EDEGENERATE);
    T_STATUS(p2_dual_conic_from_points(&out, &x, &o), P2_EDEGENERATE);
    /* an antisymmetric matrix is the zero conic */
    p2_mat3 anti = {{{0, 1, 0}, {-1, 0, 0}, {0, 0, 0}}};
    T_STATUS(p2_conic_dual(&out, &anti), P2_EDEGENERATE);

    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++) {
        for (int i = 0; i < 9; i++) {
            p2_mat3 n = c;
            n.m[i / 3][i % 3] = bad[b];
            T_STATUS(p2_conic_to_coeffs(coef, &n), P2_ENONFINITE);
            T_STATUS(p2_conic_symmetrize(&out, &n), P2_ENONFINITE);
            T_STATUS(p2_conic_eval(&val, &n, &x), P2_ENONFINITE);
            T_STATUS(p2_conic_contains(&flag, &n, &x, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_polar(&vout, &n, &x, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_tangent(&vout, &n, &x, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_pole(&vout, &n, &x, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_dual(&out, &n), P2_ENONFINITE);
        }
        for (int i = 0; i < 6; i++) {
            double kk[6];
            memcpy(kk, k, sizeof kk);
            kk[i] = bad[b];
            T_STATUS(p2_conic_from_coeffs(&out, kk), P2_ENONFINITE);
        }
        for (int i = 0; i < 3; i++) {
            p2_vec3 n = x;
            n.v[i] = bad[b];
            T_STATUS(p2_conic_eval(&val, &c, &n), P2_ENONFINITE);
            T_STATUS(p2_conic_contains(&flag, &c, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_polar(&vout, &c, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_tangent(&vout, &c, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_conic_pole(&vout, &c, &n, TOL), P2_ENONFINITE);
            T_STATUS(p2_dual_conic_from_points(&out, &n, &x), P2_ENONFINITE);
            T_STATUS(p2_dual_conic_from_points(&out, &x, &n), P2_ENONFINITE);
        }
    }
    T_UNTOUCHED(&out, &keep);
    T_UNTOUCHED(&vout, &vkeep);
    CU_ASSERT(memcmp(coef, ckeep, sizeof coef) == 0);
    CU_ASSERT_EQUAL(val, 42);
    CU_ASSERT_EQUAL(flag, 42);
}

/* Conics, points and lines are homogeneous: at a subnormal scale
 * (small integers times 2^-1070, exact) they are the same, and so are the
 * unit outputs, up to the rounding of the unit representative (8 eps). */
static void test_subnormal_scale(void)
{
    const double u = 0x1p-1070;
    const p2_mat3 c = {{{1, 0, 0}, {0, 2, 0}, {0, 0, -3}}};
    const p2_vec3 l = {{1, 2, 3}}, m = {{-2, 1, 1}};
    p2_mat3 ct;
    p2_vec3 lt, mt;
    for (int i = 0; i < 9; i++)
        ct.m[i / 3][i % 3] = c.m[i / 3][i % 3] * u;
    for (int i = 0; i < 3; i++) {
        lt.v[i] = -l.v[i] * u;
        mt.v[i] = m.v[i] * u;
    }
    p2_mat3 d0, d1;
    CU_ASSERT_EQUAL_FATAL(p2_conic_dual(&d0, &c), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_conic_dual(&d1, &ct), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&d0, &d1) < 8 * DBL_EPSILON);
    p2_vec3 x0, x1;
    CU_ASSERT_EQUAL_FATAL(p2_conic_pole(&x0, &c, &l, TOL), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_conic_pole(&x1, &c, &lt, TOL), P2_OK);
    CU_ASSERT(T_PROJ_DIST_VEC3(&x0, &x1) < 8 * DBL_EPSILON);
    CU_ASSERT_EQUAL_FATAL(p2_conic_pole(&x1, &ct, &l, TOL), P2_OK);
    CU_ASSERT(T_PROJ_DIST_VEC3(&x0, &x1) < 8 * DBL_EPSILON);
    CU_ASSERT_EQUAL_FATAL(p2_dual_conic_from_points(&d0, &l, &m), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_dual_conic_from_points(&d1, &lt, &mt), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&d0, &d1) < 8 * DBL_EPSILON);
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&d0, &l, &m), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_conic_from_lines(&d1, &lt, &mt), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&d0, &d1) < 8 * DBL_EPSILON);
}

static CU_TestInfo tests[] = {
    {"coefficients a..f and back, symmetric part", test_coeffs},
    {"x^T C x and the scale-invariant point test", test_eval_contains},
    {"the tangent at a point is tangent and meets C once", test_tangent},
    {"pole-polar round trips", test_pole_polar},
    {"C* = adj C, and C, C* under H", test_dual},
    {"x y^T + y x^T and C*_inf", test_degenerate_duals},
    {"conics, points and lines at a subnormal scale", test_subnormal_scale},
    {"NULL, NaN, Inf, bad tolerances, degenerate input", test_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_conic = {"conic", NULL, NULL, NULL, NULL, tests};
