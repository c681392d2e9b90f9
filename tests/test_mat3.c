/* test_mat3.c — 3x3 algebra. */
#include <float.h>
#include <string.h>

#include "testutil.h"

#define N_RANDOM 1000
#define TOL_INV 1e-12 /* singularity threshold used for the inverse */

static const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

static void test_identity(void)
{
    p2_mat3 a;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_identity(&a), P2_OK);
    CU_ASSERT(memcmp(&a, &eye, sizeof a) == 0);
    T_STATUS(p2_mat3_identity(NULL), P2_EINVAL);
}

static void test_mul_and_transpose(void)
{
    t_rng r = {1};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 a = t_mat3(&r), b = t_mat3(&r), ab, bt, at, abt, btat;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_mul(&ab, &a, &b), P2_OK);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double s = 0;
                for (int l = 0; l < 3; l++)
                    s += a.m[i][l] * b.m[l][j];
                CU_ASSERT_DOUBLE_EQUAL(ab.m[i][j], s, 4 * DBL_EPSILON * 3);
            }
        /* (ab)^T = b^T a^T */
        CU_ASSERT_EQUAL(p2_mat3_transpose(&abt, &ab), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_transpose(&bt, &b), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_transpose(&at, &a), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&btat, &bt, &at), P2_OK);
        CU_ASSERT(t_rel_diff_mat3(&abt, &btat) < 1e-15);
        /* aliasing: out == a */
        p2_mat3 c = a;
        CU_ASSERT_EQUAL(p2_mat3_mul(&c, &c, &b), P2_OK);
        CU_ASSERT(memcmp(&c, &ab, sizeof c) == 0);
        c = a;
        CU_ASSERT_EQUAL(p2_mat3_transpose(&c, &c), P2_OK);
        CU_ASSERT(memcmp(&c, &at, sizeof c) == 0);
    }
}

static void test_det_adjugate(void)
{
    t_rng r = {2};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 a = t_mat3(&r), adj, prod;
        double det;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_det(&det, &a), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_adjugate(&adj, &a), P2_OK);
        /* a adj(a) = det(a) I */
        CU_ASSERT_EQUAL(p2_mat3_mul(&prod, &a, &adj), P2_OK);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                CU_ASSERT_DOUBLE_EQUAL(prod.m[i][j], i == j ? det : 0.0, 1e-14);
    }
    /* exact figures */
    p2_mat3 b = {{{2, 0, 1}, {1, 3, 2}, {1, 1, 2}}}, adj;
    const p2_mat3 adj_b = {{{4, 1, -3}, {0, 3, -3}, {-2, -2, 6}}};
    double det;
    CU_ASSERT_EQUAL(p2_mat3_det(&det, &b), P2_OK);
    CU_ASSERT_EQUAL(det, 6.0);
    CU_ASSERT_EQUAL(p2_mat3_adjugate(&adj, &b), P2_OK);
    CU_ASSERT(memcmp(&adj, &adj_b, sizeof adj) == 0);
    /* rank 2: adj has rank 1, det 0 */
    p2_mat3 s = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}};
    CU_ASSERT_EQUAL(p2_mat3_det(&det, &s), P2_OK);
    CU_ASSERT_EQUAL(det, 0.0);
}

static void test_inverse_random(void)
{
    t_rng r = {3};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 h = t_homography(&r), inv, prod;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&inv, &h, TOL_INV), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&prod, &h, &inv), P2_OK);
        /* well conditioned: H H^-1 = I to a few ulps times the condition */
        CU_ASSERT(t_rel_diff_mat3(&prod, &eye) < 1e-13);
    }
}

static void test_inverse_scale_invariant(void)
{
    t_rng r = {4};
    const double scales[] = {1e-150, 1e-8, -3.0, 1e8, 1e150};
    for (int k = 0; k < 100; k++) {
        p2_mat3 h = t_homography(&r), inv1;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&inv1, &h, TOL_INV), P2_OK);
        for (size_t s = 0; s < sizeof scales / sizeof scales[0]; s++) {
            p2_mat3 hs = h, invs, back;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    hs.m[i][j] *= scales[s];
            CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&invs, &hs, TOL_INV), P2_OK);
            /* (kH)^-1 = H^-1 / k */
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    back.m[i][j] = invs.m[i][j] * scales[s];
            CU_ASSERT(t_rel_diff_mat3(&back, &inv1) < 1e-14);
        }
    }
}

static void test_inverse_singular(void)
{
    p2_mat3 s = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}}, out, keep;
    memset(&out, 0x5a, sizeof out);
    keep = out;
    T_STATUS(p2_mat3_inverse(&out, &s, TOL_INV), P2_EDEGENERATE);
    T_UNTOUCHED(&out, &keep);
    /* a nearly singular matrix below tol is refused, above tol accepted,
     * whatever its scale */
    for (int e = -100; e <= 100; e += 50) {
        double k = pow(10.0, e);
        p2_mat3 n = {{{k, 0, 0}, {0, k, 0}, {0, 0, k * 1e-9}}};
        T_STATUS(p2_mat3_inverse(&out, &n, 1e-8), P2_EDEGENERATE);
        CU_ASSERT_EQUAL(p2_mat3_inverse(&out, &n, 1e-10), P2_OK);
    }
    p2_mat3 zero = {{{0}}};
    T_STATUS(p2_mat3_inverse(&out, &zero, 0.0), P2_EDEGENERATE);
    /* entries near 1e-320: the inverse, near 1e320, is not a double, and
     * that is an overflow, not a singular matrix (whatever tol), the
     * output untouched */
    p2_mat3 sub = {{{1e-320, 0, 0}, {0, 1e-320, 0}, {0, 0, 1e-320}}};
    keep = out;
    T_STATUS(p2_mat3_inverse(&out, &sub, 1e-12), P2_ERANGE);
    T_STATUS(p2_mat3_inverse(&out, &sub, 0.0), P2_ERANGE);
    T_UNTOUCHED(&out, &keep);
    /* a subnormal multiple of the identity at every subnormal exponent:
     * ERANGE exactly where 1/k is not a double */
    for (int e = -1074; e <= -1022; e += 4) {
        p2_mat3 ki = {{{ldexp(1.0, e), 0, 0}, {0, ldexp(1.0, e), 0}, {0, 0, ldexp(1.0, e)}}};
        T_STATUS(p2_mat3_inverse(&out, &ki, 1e-12), e <= -1024 ? P2_ERANGE : P2_OK);
    }
    /* entries near 1e-300: the inverse, near 1e300, is */
    p2_mat3 tiny = {{{1e-300, 0, 0}, {0, 2e-300, 0}, {0, 0, 4e-300}}}, tinv;
    CU_ASSERT_EQUAL(p2_mat3_inverse(&tinv, &tiny, 1e-12), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(tinv.m[2][2] * 4e-300, 1.0, 1e-15);
    /* tol = 0 still refuses an exactly singular matrix */
    T_STATUS(p2_mat3_inverse(&out, &s, 0.0), P2_EDEGENERATE);
}

static void test_normalize(void)
{
    t_rng r = {5};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 h = t_mat3(&r), n1, n2, hk = h;
        double scale = t_uniform(&r, -1e6, 1e6);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                hk.m[i][j] *= scale;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_normalize(&n1, &h), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_normalize(&n2, &hk), P2_OK);
        CU_ASSERT_DOUBLE_EQUAL(t_norm_mat3(&n1), 1.0, 4 * DBL_EPSILON);
        /* H and kH give the same representative */
        CU_ASSERT(t_rel_diff_mat3(&n1, &n2) < 1e-15);
    }
    /* h33 = 0 is a valid homography: normalising it works */
    p2_mat3 h0 = {{{0, 1, 0}, {1, 0, 0}, {0, -1, 0}}}, n;
    p2_mat3 h0neg = {{{0, -1, 0}, {-1, 0, 0}, {0, 1, 0}}}, nneg;
    CU_ASSERT_EQUAL(p2_mat3_normalize(&n, &h0), P2_OK);
    CU_ASSERT_EQUAL(p2_mat3_normalize(&nneg, &h0neg), P2_OK);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            CU_ASSERT_EQUAL(n.m[i][j], nneg.m[i][j]);
    CU_ASSERT(n.m[0][1] > 0); /* the first of the largest entries is positive */
    p2_mat3 zero = {{{0}}}, keep;
    keep = n;
    T_STATUS(p2_mat3_normalize(&n, &zero), P2_EDEGENERATE);
    T_UNTOUCHED(&n, &keep);
}

static void test_normalize_h33(void)
{
    p2_mat3 h = {{{2, 4, 6}, {8, 10, 12}, {1, 3, -2}}}, v, keep;
    CU_ASSERT_EQUAL(p2_mat3_normalize_h33(&v, &h, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(v.m[2][2], 1.0);
    CU_ASSERT_EQUAL(v.m[0][0], -1.0);
    CU_ASSERT_EQUAL(v.m[2][1], -1.5);
    /* h33 = 0, or negligible relative to |H|: no h33 = 1 view */
    p2_mat3 h0 = {{{0, 1, 0}, {1, 0, 0}, {0, -1, 0}}};
    keep = v;
    T_STATUS(p2_mat3_normalize_h33(&v, &h0, 0.0), P2_EIDEAL);
    T_UNTOUCHED(&v, &keep);
    p2_mat3 tiny = {{{1e10, 0, 0}, {0, 1e10, 0}, {0, 0, 1}}};
    T_STATUS(p2_mat3_normalize_h33(&v, &tiny, 1e-9), P2_EIDEAL);
    CU_ASSERT_EQUAL(p2_mat3_normalize_h33(&v, &tiny, 1e-11), P2_OK);
    p2_mat3 zero = {{{0}}};
    T_STATUS(p2_mat3_normalize_h33(&v, &zero, 0.0), P2_EDEGENERATE);
}

static void test_proportional(void)
{
    t_rng r = {6};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 a = t_mat3(&r), b = a, c = a;
        double s = t_uniform(&r, 0.5, 2.0) * (k % 2 ? -1 : 1) * pow(10, k % 7 - 3);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                b.m[i][j] *= s;
        c.m[k % 3][(k / 3) % 3] += 1e-6 * t_norm_mat3(&a);
        int eq = -1;
        CU_ASSERT_EQUAL(p2_mat3_proportional(&eq, &a, &b, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(eq, 1);
        CU_ASSERT_EQUAL(p2_mat3_proportional(&eq, &a, &c, 1e-8), P2_OK);
        CU_ASSERT_EQUAL(eq, 0);
        CU_ASSERT_EQUAL(p2_mat3_proportional(&eq, &a, &c, 1e-4), P2_OK);
        CU_ASSERT_EQUAL(eq, 1);
    }
    p2_mat3 zero = {{{0}}};
    int eq = 7;
    T_STATUS(p2_mat3_proportional(&eq, &eye, &zero, 1e-9), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(eq, 7);
}

static void test_mul_vec(void)
{
    p2_mat3 a = {{{1, 2, 3}, {4, 5, 6}, {7, 8, 10}}};
    p2_vec3 x = {{1, -1, 2}}, y;
    CU_ASSERT_EQUAL(p2_mat3_mul_vec(&y, &a, &x), P2_OK);
    CU_ASSERT_EQUAL(y.v[0], 5.0);
    CU_ASSERT_EQUAL(y.v[1], 11.0);
    CU_ASSERT_EQUAL(y.v[2], 19.0);
    CU_ASSERT_EQUAL(p2_mat3_mul_vec(&x, &a, &x), P2_OK); /* aliasing */
    CU_ASSERT(memcmp(&x, &y, sizeof x) == 0);
}

static void test_bad_input(void)
{
    p2_mat3 a = eye, out, keep;
    p2_vec3 x = {{1, 2, 3}}, y, ykeep;
    double d = 42.0;
    int eq = 42;
    memset(&out, 0x33, sizeof out);
    keep = out;
    memset(&y, 0x33, sizeof y);
    ykeep = y;

    T_STATUS(p2_mat3_mul(NULL, &a, &a), P2_EINVAL);
    T_STATUS(p2_mat3_mul(&out, NULL, &a), P2_EINVAL);
    T_STATUS(p2_mat3_mul(&out, &a, NULL), P2_EINVAL);
    T_STATUS(p2_mat3_transpose(NULL, &a), P2_EINVAL);
    T_STATUS(p2_mat3_transpose(&out, NULL), P2_EINVAL);
    T_STATUS(p2_mat3_det(NULL, &a), P2_EINVAL);
    T_STATUS(p2_mat3_det(&d, NULL), P2_EINVAL);
    T_STATUS(p2_mat3_adjugate(NULL, &a), P2_EINVAL);
    T_STATUS(p2_mat3_adjugate(&out, NULL), P2_EINVAL);
    T_STATUS(p2_mat3_inverse(NULL, &a, 0), P2_EINVAL);
    T_STATUS(p2_mat3_inverse(&out, NULL, 0), P2_EINVAL);
    T_STATUS(p2_mat3_inverse(&out, &a, -1.0), P2_EINVAL);
    T_STATUS(p2_mat3_inverse(&out, &a, NAN), P2_EINVAL);
    T_STATUS(p2_mat3_inverse(&out, &a, INFINITY), P2_EINVAL);
    T_STATUS(p2_mat3_normalize(NULL, &a), P2_EINVAL);
    T_STATUS(p2_mat3_normalize(&out, NULL), P2_EINVAL);
    T_STATUS(p2_mat3_normalize_h33(NULL, &a, 0), P2_EINVAL);
    T_STATUS(p2_mat3_normalize_h33(&out, NULL, 0), P2_EINVAL);
    T_STATUS(p2_mat3_normalize_h33(&out, &a, -1), P2_EINVAL);
    T_STATUS(p2_mat3_proportional(NULL, &a, &a, 0), P2_EINVAL);
    T_STATUS(p2_mat3_proportional(&eq, NULL, &a, 0), P2_EINVAL);
    T_STATUS(p2_mat3_proportional(&eq, &a, NULL, 0), P2_EINVAL);
    T_STATUS(p2_mat3_proportional(&eq, &a, &a, NAN), P2_EINVAL);
    T_STATUS(p2_mat3_mul_vec(NULL, &a, &x), P2_EINVAL);
    T_STATUS(p2_mat3_mul_vec(&y, NULL, &x), P2_EINVAL);
    T_STATUS(p2_mat3_mul_vec(&y, &a, NULL), P2_EINVAL);

    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++)
        for (int k = 0; k < 9; k++) {
            p2_mat3 n = eye;
            n.m[k / 3][k % 3] = bad[b];
            T_STATUS(p2_mat3_mul(&out, &n, &a), P2_ENONFINITE);
            T_STATUS(p2_mat3_mul(&out, &a, &n), P2_ENONFINITE);
            T_STATUS(p2_mat3_transpose(&out, &n), P2_ENONFINITE);
            T_STATUS(p2_mat3_det(&d, &n), P2_ENONFINITE);
            T_STATUS(p2_mat3_adjugate(&out, &n), P2_ENONFINITE);
            T_STATUS(p2_mat3_inverse(&out, &n, 1e-12), P2_ENONFINITE);
            T_STATUS(p2_mat3_normalize(&out, &n), P2_ENONFINITE);
            T_STATUS(p2_mat3_normalize_h33(&out, &n, 1e-12), P2_ENONFINITE);
            T_STATUS(p2_mat3_proportional(&eq, &n, &a, 1e-12), P2_ENONFINITE);
            T_STATUS(p2_mat3_proportional(&eq, &a, &n, 1e-12), P2_ENONFINITE);
            T_STATUS(p2_mat3_mul_vec(&y, &n, &x), P2_ENONFINITE);
            if (k < 3) {
                p2_vec3 xn = x;
                xn.v[k] = bad[b];
                T_STATUS(p2_mat3_mul_vec(&y, &a, &xn), P2_ENONFINITE);
            }
        }
    T_UNTOUCHED(&out, &keep);
    T_UNTOUCHED(&y, &ykeep);
    CU_ASSERT_EQUAL(d, 42.0);
    CU_ASSERT_EQUAL(eq, 42);
}

/* A homogeneous matrix at a subnormal scale is the same element of P^8:
 * small integers times 2^-1070 are exact subnormals, and the normalised
 * result is that of the integers up to the rounding of a division per
 * entry (4 eps). */
static void test_normalize_subnormal(void)
{
    const p2_mat3 a = {{{3, -1, 2}, {0, 5, -4}, {1, 1, -7}}};
    p2_mat3 tiny, n0, n1;
    for (int k = -1; k <= 1; k += 2) {
        for (int i = 0; i < 9; i++)
            tiny.m[i / 3][i % 3] = k * a.m[i / 3][i % 3] * 0x1p-1070;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_normalize(&n0, &a), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_normalize(&n1, &tiny), P2_OK);
        CU_ASSERT(t_rel_diff_mat3(&n0, &n1) < 4 * DBL_EPSILON);
    }
}

static CU_TestInfo tests[] = {
    {"identity", test_identity},
    {"product and transpose, aliasing", test_mul_and_transpose},
    {"a adj(a) = det(a) I", test_det_adjugate},
    {"H H^-1 = I on random H", test_inverse_random},
    {"(kH)^-1 = H^-1/k for k over 300 decades", test_inverse_scale_invariant},
    {"singular and nearly singular H", test_inverse_singular},
    {"Frobenius normalisation and sign rule", test_normalize},
    {"h33 = 1 view and P2_EIDEAL", test_normalize_h33},
    {"normalisation at a subnormal scale", test_normalize_subnormal},
    {"equality up to scale", test_proportional},
    {"matrix-vector product", test_mul_vec},
    {"NULL, NaN, Inf and bad tolerances", test_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_mat3 = {"mat3", NULL, NULL, NULL, NULL, tests};
