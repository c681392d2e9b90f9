/* test_decompose.c — the affine decomposition HZ (2.12) and the projective
 * ones (2.16, 2.17). */
#include <float.h>
#include <string.h>

#include "hier_testutil.h"

#define N_RANDOM 1000
#define TOL 1e-12
/* recomposition: a few products of O(1) well-conditioned factors, each
 * exact to a few ulps; 1e-12 leaves room for the condition of K */
#define TOL_RECOMPOSE 1e-12

static p2_mat3 mul3(const p2_mat3 *a, const p2_mat3 *b)
{
    p2_mat3 c;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_mul(&c, a, b), P2_OK);
    return c;
}

static void check_parts_convention(const p2_affine_parts *p, double det_a)
{
    CU_ASSERT(p->theta > -T_PI && p->theta <= T_PI);
    CU_ASSERT(p->phi >= 0.0 && p->phi < T_PI);
    CU_ASSERT(p->lambda1 >= fabs(p->lambda2));
    CU_ASSERT(fabs(p->lambda2) > 0.0);
    CU_ASSERT((p->lambda2 > 0) == (det_a > 0));
}

static void test_affine_random(void)
{
    t_rng r = {51};
    int n_ok = 0;
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat2 a = {{{t_uniform(&r, -2, 2), t_uniform(&r, -2, 2)},
                      {t_uniform(&r, -2, 2), t_uniform(&r, -2, 2)}}};
        double t[2] = {t_uniform(&r, -5, 5), t_uniform(&r, -5, 5)};
        double det = a.m[0][0] * a.m[1][1] - a.m[0][1] * a.m[1][0];
        if (fabs(det) < 0.05)
            continue; /* keep A away from singular: cond(A) < 200 */
        p2_mat3 h, hk, back;
        CU_ASSERT_EQUAL_FATAL(p2_affine_make(&h, &a, t), P2_OK);
        hk = h;
        t_scale_mat3(&hk, t_scale(&r));
        p2_affine_parts p = {sizeof p, 0, 0, 0, 0, {0, 0}};
        CU_ASSERT_EQUAL_FATAL(p2_affine_decompose(&p, &hk, TOL), P2_OK);
        CU_ASSERT_EQUAL(p.size, sizeof p);
        check_parts_convention(&p, det);
        /* the product of the singular values is |det A| */
        CU_ASSERT_DOUBLE_EQUAL(p.lambda1 * p.lambda2, det, 1e-13 * 16);
        CU_ASSERT_EQUAL(p2_affine_compose(&back, &p), P2_OK);
        CU_ASSERT(t_rel_diff_mat3(&back, &h) < TOL_RECOMPOSE);
        n_ok++;
    }
    CU_ASSERT(n_ok > N_RANDOM / 2);
}

/* parts -> compose -> decompose gives the same parts when they follow the
 * convention and lambda1 > |lambda2| (else phi is not determined) */
static void test_affine_parts_round_trip(void)
{
    t_rng r = {52};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_affine_parts p = {sizeof p, t_uniform(&r, -T_PI, T_PI), t_uniform(&r, 0, T_PI),
                             t_uniform(&r, 0.5, 3), 0, {t_uniform(&r, -1, 1), 1}};
        p.lambda2 = p.lambda1 * t_uniform(&r, 0.1, 0.9) * (k & 1 ? -1 : 1);
        p2_mat3 h;
        CU_ASSERT_EQUAL_FATAL(p2_affine_compose(&h, &p), P2_OK);
        p2_affine_parts q = {sizeof q, 0, 0, 0, 0, {0, 0}};
        CU_ASSERT_EQUAL_FATAL(p2_affine_decompose(&q, &h, TOL), P2_OK);
        /* angles: the condition of phi is lambda1 / (lambda1 - |lambda2|) <= 10 */
        CU_ASSERT_DOUBLE_EQUAL(q.theta, p.theta, 1e-13);
        double dphi = remainder(q.phi - p.phi, T_PI);
        CU_ASSERT_DOUBLE_EQUAL(dphi, 0.0, 1e-13);
        CU_ASSERT_DOUBLE_EQUAL(q.lambda1, p.lambda1, 1e-14 * 8);
        CU_ASSERT_DOUBLE_EQUAL(q.lambda2, p.lambda2, 1e-14 * 8);
        CU_ASSERT_DOUBLE_EQUAL(q.t[0], p.t[0], 1e-15);
    }
}

static void test_affine_exact(void)
{
    double t0[2] = {0, 0};
    p2_affine_parts p = {sizeof p, 9, 9, 9, 9, {9, 9}};
    p2_mat2 a = {{{3, 0}, {0, 2}}};
    p2_mat3 h;
    CU_ASSERT_EQUAL(p2_affine_make(&h, &a, t0), P2_OK);
    CU_ASSERT_EQUAL(p2_affine_decompose(&p, &h, TOL), P2_OK);
    CU_ASSERT_EQUAL(p.theta, 0.0);
    CU_ASSERT_EQUAL(p.phi, 0.0);
    CU_ASSERT_EQUAL(p.lambda1, 3.0);
    CU_ASSERT_EQUAL(p.lambda2, 2.0);
    /* diag(2, 3): the larger scaling is along y, phi = pi/2 */
    p2_mat2 b = {{{2, 0}, {0, 3}}};
    CU_ASSERT_EQUAL(p2_affine_make(&h, &b, t0), P2_OK);
    CU_ASSERT_EQUAL(p2_affine_decompose(&p, &h, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(p.theta, 0.0, 1e-16);
    CU_ASSERT_DOUBLE_EQUAL(p.phi, T_PI / 2, 1e-15);
    CU_ASSERT_EQUAL(p.lambda1, 3.0);
    CU_ASSERT_EQUAL(p.lambda2, 2.0);
    /* the reflection diag(-1, 1): lambda2 = -1 carries det A < 0 */
    p2_mat2 m = {{{-1, 0}, {0, 1}}};
    CU_ASSERT_EQUAL(p2_affine_make(&h, &m, t0), P2_OK);
    CU_ASSERT_EQUAL(p2_affine_decompose(&p, &h, TOL), P2_OK);
    CU_ASSERT_EQUAL(p.theta, 0.0);
    CU_ASSERT_DOUBLE_EQUAL(p.phi, T_PI / 2, 1e-15);
    CU_ASSERT_EQUAL(p.lambda1, 1.0);
    CU_ASSERT_EQUAL(p.lambda2, -1.0);
    /* -I with a negative zero: theta = pi, not -pi */
    p2_mat3 mi = {{{-1, -0.0, 0}, {0.0, -1, 0}, {0, 0, 1}}};
    CU_ASSERT_EQUAL(p2_affine_decompose(&p, &mi, TOL), P2_OK);
    CU_ASSERT_EQUAL(p.theta, T_PI);
    mi.m[0][1] = 0.0;
    mi.m[1][0] = -0.0;
    CU_ASSERT_EQUAL(p2_affine_decompose(&p, &mi, TOL), P2_OK);
    CU_ASSERT_EQUAL(p.theta, T_PI);
    /* a similarity: D = 2 I, phi free and set to 0, theta the rotation */
    double t[2] = {1, 2};
    CU_ASSERT_EQUAL(p2_similarity_make(&h, 2.0, 0.5, t, 1), P2_OK);
    CU_ASSERT_EQUAL(p2_affine_decompose(&p, &h, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(p.theta, 0.5, 1e-15);
    CU_ASSERT_EQUAL(p.phi, 0.0);
    CU_ASSERT_DOUBLE_EQUAL(p.lambda1, 2.0, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(p.lambda2, 2.0, 1e-15);
    CU_ASSERT_EQUAL(p.t[0], 1.0);
    CU_ASSERT_EQUAL(p.t[1], 2.0);
}

/* full = 0 for H scaled by 1e+-150: then H_S carries s ~ 1e+-150 and is
 * ill-conditioned as a homography (its classification would say
 * singular), and det H overflows; only the recomposition is checked */
static void check_sap_full(const p2_mat3 *h, int full)
{
    p2_decomposition d;
    memset(&d, 0, sizeof d);
    d.size = sizeof d;
    CU_ASSERT_EQUAL_FATAL(p2_decompose_sap(&d, h, TOL), P2_OK);
    CU_ASSERT_EQUAL(d.size, sizeof d);
    CU_ASSERT_EQUAL(d.scale, 1.0);
    p2_mat3 sa = mul3(&d.hs, &d.ha), sap = mul3(&sa, &d.hp);
    /* H_S H_A H_P = H exactly as given: H_P carries H's own last row */
    CU_ASSERT(t_rel_diff_mat3(&sap, h) < TOL_RECOMPOSE);
    CU_ASSERT(d.s > 0);
    CU_ASSERT(d.theta > -T_PI && d.theta <= T_PI);
    CU_ASSERT_DOUBLE_EQUAL(d.k.m[0][0] * d.k.m[1][1], 1.0, 1e-14);
    CU_ASSERT(d.k.m[0][0] > 0 && d.k.m[1][1] > 0);
    CU_ASSERT_EQUAL(d.k.m[1][0], 0.0);
    CU_ASSERT_EQUAL(d.v33, h->m[2][2]);
    CU_ASSERT_EQUAL(d.v[0], h->m[2][0]);
    CU_ASSERT_EQUAL(d.v[1], h->m[2][1]);
    if (!full)
        return;
    double det;
    CU_ASSERT_EQUAL(p2_mat3_det(&det, h), P2_OK);
    CU_ASSERT_EQUAL(d.eps, det / h->m[2][2] > 0 ? 1 : -1);
    /* the factors are what their names say */
    int cls, o;
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &d.hs, 1e-12), P2_OK);
    CU_ASSERT(cls <= P2_CLASS_SIMILARITY);
    CU_ASSERT_EQUAL(o, d.eps);
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &d.ha, 1e-12), P2_OK);
    CU_ASSERT(cls <= P2_CLASS_AFFINE);
    double v[2], v33;
    CU_ASSERT_EQUAL(p2_elation_params(v, &v33, &d.hp, 1e-12), P2_OK);
}

static void check_sap(const p2_mat3 *h) { check_sap_full(h, 1); }

static void check_pas_full(const p2_mat3 *h, int full)
{
    p2_decomposition d;
    memset(&d, 0, sizeof d);
    d.size = sizeof d;
    CU_ASSERT_EQUAL_FATAL(p2_decompose_pas(&d, h, TOL), P2_OK);
    p2_mat3 pa = mul3(&d.hp, &d.ha), pas = mul3(&pa, &d.hs);
    t_scale_mat3(&pas, d.scale);
    CU_ASSERT(t_rel_diff_mat3(&pas, h) < TOL_RECOMPOSE);
    CU_ASSERT(d.s > 0);
    CU_ASSERT(d.theta > -T_PI && d.theta <= T_PI);
    CU_ASSERT_DOUBLE_EQUAL(d.k.m[0][0] * d.k.m[1][1], 1.0, 1e-14);
    CU_ASSERT(d.k.m[0][0] > 0 && d.k.m[1][1] > 0);
    CU_ASSERT_EQUAL(d.v33, 1.0);
    CU_ASSERT_EQUAL(d.hp.m[2][2], 1.0);
    if (!full)
        return;
    double deta = h->m[0][0] * h->m[1][1] - h->m[0][1] * h->m[1][0], det;
    CU_ASSERT_EQUAL(d.eps, deta > 0 ? 1 : -1);
    CU_ASSERT_EQUAL(p2_mat3_det(&det, h), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(d.scale, det / deta, 1e-13 * fabs(d.scale));
}

static void check_pas(const p2_mat3 *h) { check_pas_full(h, 1); }

static void test_projective_random(void)
{
    t_rng r = {53};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 h = t_member(&r, P2_CLASS_PROJECTIVE);
        if (k % 3 == 0) /* a reflection: det < 0 */
            for (int j = 0; j < 3; j++)
                h.m[0][j] = -h.m[0][j];
        double kk = t_scale(&r);
        t_scale_mat3(&h, kk);
        check_sap(&h);
        check_pas(&h);
        /* uniqueness: K and theta (up to pi for k < 0) do not depend on the
         * representative, s scales with |k| */
        p2_mat3 h1 = h;
        t_scale_mat3(&h1, 1.0 / kk);
        p2_decomposition d = {sizeof d, 0, {{{0}}}, {{{0}}}, {{{0}}}, 0, 0, 0, {0}, {{{0}}}, {0}, 0};
        p2_decomposition d1 = d;
        CU_ASSERT_EQUAL(p2_decompose_sap(&d, &h, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_decompose_sap(&d1, &h1, TOL), P2_OK);
        CU_ASSERT_DOUBLE_EQUAL(d.k.m[0][1], d1.k.m[0][1], 1e-13);
        CU_ASSERT_DOUBLE_EQUAL(d.s, d1.s * fabs(kk), 1e-13 * d.s);
        CU_ASSERT_DOUBLE_EQUAL(remainder(d.theta - d1.theta - (kk < 0 ? T_PI : 0), 2 * T_PI), 0, 1e-13);
    }
    /* over 300 decades: nothing overflows or underflows */
    const double extreme[] = {1e-150, -1e-150, 1e150, -1e150};
    for (int k = 0; k < 100; k++) {
        p2_mat3 h = t_member(&r, P2_CLASS_PROJECTIVE);
        p2_decomposition d = {sizeof d, 0, {{{0}}}, {{{0}}}, {{{0}}}, 0, 0, 0, {0}, {{{0}}}, {0}, 0};
        p2_decomposition d1 = d;
        CU_ASSERT_EQUAL(p2_decompose_sap(&d1, &h, TOL), P2_OK);
        for (int e = 0; e < 4; e++) {
            p2_mat3 hk = h;
            t_scale_mat3(&hk, extreme[e]);
            check_sap_full(&hk, 0);
            check_pas_full(&hk, 0);
            CU_ASSERT_EQUAL(p2_decompose_sap(&d, &hk, TOL), P2_OK);
            CU_ASSERT_DOUBLE_EQUAL(d.s / fabs(extreme[e]), d1.s, 1e-14 * d1.s);
        }
    }
    /* affine H: H_P = I (vector v = 0, v33 = 1) */
    for (int k = 0; k < 100; k++) {
        p2_mat3 h = t_member(&r, P2_CLASS_AFFINE);
        check_sap(&h);
        check_pas(&h);
        p2_decomposition d = {sizeof d, 0, {{{0}}}, {{{0}}}, {{{0}}}, 0, 0, 0, {0}, {{{0}}}, {0}, 0};
        CU_ASSERT_EQUAL(p2_decompose_sap(&d, &h, TOL), P2_OK);
        p2_mat3 eye;
        CU_ASSERT_EQUAL(p2_mat3_identity(&eye), P2_OK);
        CU_ASSERT(memcmp(&d.hp, &eye, sizeof eye) == 0);
    }
}

/* HZ example 2.15.  H is printed to 3 decimals, so its factors agree with the
 * printed ones to half a unit of the third decimal (each factor entry is
 * an O(1)-conditioned function of H's entries). */
static void test_example_2_15(void)
{
    const p2_mat3 h = {{{1.707, 0.586, 1.0}, {2.707, 8.242, 2.0}, {1.0, 2.0, 1.0}}};
    const double c45 = 2.0 * cos(T_PI / 4);
    const p2_mat3 hs = {{{c45, -c45, 1}, {c45, c45, 2}, {0, 0, 1}}};
    const p2_mat3 ha = {{{0.5, 1, 0}, {0, 2, 0}, {0, 0, 1}}};
    const p2_mat3 hp = {{{1, 0, 0}, {0, 1, 0}, {1, 2, 1}}};
    p2_decomposition d = {sizeof d, 0, {{{0}}}, {{{0}}}, {{{0}}}, 0, 0, 0, {0}, {{{0}}}, {0}, 0};
    CU_ASSERT_EQUAL_FATAL(p2_decompose_sap(&d, &h, TOL), P2_OK);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            CU_ASSERT_DOUBLE_EQUAL(d.hs.m[i][j], hs.m[i][j], 5e-4);
            CU_ASSERT_DOUBLE_EQUAL(d.ha.m[i][j], ha.m[i][j], 5e-4);
            CU_ASSERT_EQUAL(d.hp.m[i][j], hp.m[i][j]);
        }
    CU_ASSERT_DOUBLE_EQUAL(d.s, 2.0, 5e-4);
    CU_ASSERT_DOUBLE_EQUAL(d.theta * 180 / T_PI, 45.0, 5e-4);
    CU_ASSERT_EQUAL(d.eps, 1);
    CU_ASSERT_EQUAL(d.t[0], 1.0);
    CU_ASSERT_EQUAL(d.t[1], 2.0);
    p2_mat3 sa = mul3(&d.hs, &d.ha), sap = mul3(&sa, &d.hp);
    CU_ASSERT(t_rel_diff_mat3(&sap, &h) < 1e-15 * 8);
    check_pas(&h);
}

static void test_special(void)
{
    /* h33 = 0: no 2.16; 2.17 exists when det A != 0 */
    p2_mat3 h0 = {{{1, 0, 0}, {0, 1, 1}, {0, 1, 0}}};
    p2_decomposition d = {sizeof d, 0, {{{0}}}, {{{0}}}, {{{0}}}, 0, 0, 0, {0}, {{{0}}}, {0}, 0};
    p2_decomposition keep = d;
    T_STATUS(p2_decompose_sap(&d, &h0, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&d, &keep);
    check_pas(&h0);
    /* det A = 0: no 2.17; 2.16 exists when h33 != 0 */
    p2_mat3 a0 = {{{1, 1, 0}, {1, 1, 1}, {0, 1, 1}}};
    T_STATUS(p2_decompose_pas(&d, &a0, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&d, &keep);
    check_sap(&a0);
    /* relative: |h33| = 1e-13 |H| is zero to tol = 1e-12, whatever the scale */
    p2_mat3 tiny = {{{1, 0, 0}, {0, 1, 0}, {0.5, 0, 1e-13}}};
    t_scale_mat3(&tiny, -1e120);
    T_STATUS(p2_decompose_sap(&d, &tiny, 1e-12), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(p2_decompose_sap(&d, &tiny, 1e-14), P2_OK);
}

static void test_bad_input(void)
{
    p2_mat3 good = {{{1, 0, 0}, {0, 1, 0}, {0.1, 0, 1}}}, sing = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}};
    p2_mat3 proj = good, zero = {{{0}}};
    p2_decomposition d, keep;
    memset(&d, 0x5a, sizeof d);
    d.size = sizeof d;
    keep = d;
    p2_affine_parts p, pkeep;
    memset(&p, 0x5a, sizeof p);
    p.size = sizeof p;
    pkeep = p;
    p2_mat3 h, hkeep;
    memset(&h, 0x5a, sizeof h);
    hkeep = h;

    T_STATUS(p2_decompose_sap(NULL, &good, TOL), P2_EINVAL);
    T_STATUS(p2_decompose_sap(&d, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_decompose_pas(NULL, &good, TOL), P2_EINVAL);
    T_STATUS(p2_decompose_pas(&d, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_affine_decompose(NULL, &good, TOL), P2_EINVAL);
    T_STATUS(p2_affine_decompose(&p, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_affine_compose(NULL, &pkeep), P2_EINVAL);
    T_STATUS(p2_affine_compose(&h, NULL), P2_EINVAL);
    /* a struct of an older, smaller version */
    d.size = sizeof d - 1;
    T_STATUS(p2_decompose_sap(&d, &good, TOL), P2_EINVAL);
    T_STATUS(p2_decompose_pas(&d, &good, TOL), P2_EINVAL);
    d.size = 0;
    T_STATUS(p2_decompose_sap(&d, &good, TOL), P2_EINVAL);
    d.size = sizeof d;
    p.size = sizeof p - 1;
    T_STATUS(p2_affine_decompose(&p, &good, TOL), P2_EINVAL);
    T_STATUS(p2_affine_compose(&h, &p), P2_EINVAL);
    p.size = sizeof p;
    const double badtol[] = {-1.0, NAN, INFINITY};
    for (int b = 0; b < 3; b++) {
        T_STATUS(p2_decompose_sap(&d, &good, badtol[b]), P2_EINVAL);
        T_STATUS(p2_decompose_pas(&d, &good, badtol[b]), P2_EINVAL);
        T_STATUS(p2_affine_decompose(&p, &good, badtol[b]), P2_EINVAL);
    }
    /* a projective H has no affine decomposition */
    T_STATUS(p2_affine_decompose(&p, &proj, TOL), P2_EINVAL);
    for (int k = 0; k < 9; k++) {
        p2_mat3 n = good;
        n.m[k / 3][k % 3] = k & 1 ? NAN : INFINITY;
        T_STATUS(p2_decompose_sap(&d, &n, TOL), P2_ENONFINITE);
        T_STATUS(p2_decompose_pas(&d, &n, TOL), P2_ENONFINITE);
        T_STATUS(p2_affine_decompose(&p, &n, TOL), P2_ENONFINITE);
    }
    p2_affine_parts bad = {sizeof bad, 0, 0, 1, 1, {0, 0}};
    bad.theta = NAN;
    T_STATUS(p2_affine_compose(&h, &bad), P2_ENONFINITE);
    bad.theta = 0;
    bad.phi = INFINITY;
    T_STATUS(p2_affine_compose(&h, &bad), P2_ENONFINITE);
    bad.phi = 0;
    bad.lambda1 = NAN;
    T_STATUS(p2_affine_compose(&h, &bad), P2_ENONFINITE);
    bad.lambda1 = 1;
    bad.lambda2 = -INFINITY;
    T_STATUS(p2_affine_compose(&h, &bad), P2_ENONFINITE);
    bad.lambda2 = 1;
    bad.t[1] = NAN;
    T_STATUS(p2_affine_compose(&h, &bad), P2_ENONFINITE);
    bad.t[1] = 0;
    bad.lambda2 = 0;
    T_STATUS(p2_affine_compose(&h, &bad), P2_EDEGENERATE);
    bad.lambda2 = 1;
    bad.lambda1 = 0;
    T_STATUS(p2_affine_compose(&h, &bad), P2_EDEGENERATE);
    T_STATUS(p2_decompose_sap(&d, &sing, TOL), P2_EDEGENERATE);
    T_STATUS(p2_decompose_pas(&d, &sing, TOL), P2_EDEGENERATE);
    T_STATUS(p2_decompose_sap(&d, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_decompose_pas(&d, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_affine_decompose(&p, &zero, TOL), P2_EDEGENERATE);
    p2_mat3 asing = {{{1, 2, 0}, {2, 4, 0}, {0, 0, 1}}};
    T_STATUS(p2_affine_decompose(&p, &asing, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&d, &keep);
    T_UNTOUCHED(&p, &pkeep);
    T_UNTOUCHED(&h, &hkeep);
}

static CU_TestInfo tests[] = {
    {"affine (2.12): random A recomposes, conventions", test_affine_random},
    {"affine: parts -> H -> parts", test_affine_parts_round_trip},
    {"affine: diagonal, reflection, similarity", test_affine_exact},
    {"2.16 and 2.17 on random H, reflections, uniqueness", test_projective_random},
    {"example 2.15", test_example_2_15},
    {"h33 = 0, det A = 0", test_special},
    {"NULL, size, NaN, tolerances, degenerate", test_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_decompose = {"decompose", NULL, NULL, NULL, NULL, tests};
