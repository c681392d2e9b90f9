/*
 * internal_svd.c — the private SVD door and streaming QR (src/svd.h),
 * linked against the static archive, where the hidden helpers are visible.
 * LAPACK's info > 0 (P2_ENOCONV) cannot be provoked from here: dgesvd
 * converges on every finite matrix of these sizes.
 */
#include <string.h>
#include <CUnit/Basic.h>

#include "testutil.h"
#include "../src/svd.h"

static void test_svd_values_vectors(void)
{
    /* a permuted diagonal: singular values 3, 2, 1, vectors the axes */
    const double a[9] = {0, 2, 0, 0, 0, 1, 3, 0, 0}, copy[9] = {0, 2, 0, 0, 0, 1, 3, 0, 0};
    double s[3], vt[9], v[3], sa[3], basis[6];
    CU_ASSERT_EQUAL_FATAL(p2__svd(s, vt, 3, 3, a), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(s[0], 3, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(s[1], 2, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(s[2], 1, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(fabs(vt[0]), 1, 1e-15);  /* s = 3 along x */
    CU_ASSERT_DOUBLE_EQUAL(fabs(vt[4]), 1, 1e-15);  /* s = 2 along y */
    CU_ASSERT_DOUBLE_EQUAL(fabs(vt[8]), 1, 1e-15);  /* s = 1 along z */
    CU_ASSERT(memcmp(a, copy, sizeof a) == 0);      /* input untouched */
    CU_ASSERT_EQUAL(p2__svd_smallest(v, sa, 3, 3, a), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(fabs(v[2]), 1, 1e-15);
    /* m < n: the null space of [1 0 0; 0 1 0] is the z axis */
    const double b[6] = {1, 0, 0, 0, 1, 0};
    CU_ASSERT_EQUAL(p2__svd_smallest(v, sa, 2, 3, b), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(fabs(v[2]), 1, 1e-15);
    CU_ASSERT_EQUAL(sa[2], 0.0);
    /* a two-dimensional null space */
    const double c[3] = {0, 0, 5};
    CU_ASSERT_EQUAL(p2__svd_null(basis, sa, 2, 1, 3, c), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(basis[2], 0, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(basis[5], 0, 1e-15);
}

static void test_svd_codes(void)
{
    double a[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, s[3], vt[9], v[3];
    memset(s, 0x5a, sizeof s);
    double keep[3];
    memcpy(keep, s, sizeof s);
    T_STATUS(p2__svd(s, vt, 0, 3, a), P2_EINVAL);
    T_STATUS(p2__svd(s, vt, 3, P2_SVD_MAX + 1, a), P2_EINVAL);
    T_STATUS(p2__svd(NULL, vt, 3, 3, a), P2_EINVAL);
    T_STATUS(p2__svd(s, vt, 3, 3, NULL), P2_EINVAL);
    T_STATUS(p2__svd_null(v, NULL, 4, 3, 3, a), P2_EINVAL);
    a[4] = NAN;
    T_STATUS(p2__svd(s, vt, 3, 3, a), P2_ENONFINITE);
    a[4] = -INFINITY;
    T_STATUS(p2__svd_smallest(v, NULL, 3, 3, a), P2_ENONFINITE);
    T_STATUS(p2__svd_smallest_tri(v, s, 3, a, 0.0), P2_ENONFINITE);
    CU_ASSERT(memcmp(s, keep, sizeof s) == 0);
}

/* inverse iteration and the full SVD agree on the vector, up to sign */
static void test_smallest_tri(void)
{
    t_rng r = {301};
    for (int k = 0; k < 500; k++) {
        double a[81] = {0}, v1[9], v2[9], s1[9], s2[9];
        for (int i = 0; i < 9; i++)
            for (int j = i; j < 9; j++)
                a[9 * i + j] = t_uniform(&r, -1, 1);
        /* every third one nearly singular, every fifth one exactly */
        if (k % 3 == 0)
            a[80] = 1e-9 * a[80];
        if (k % 5 == 0)
            a[40] = 0.0;
        CU_ASSERT_EQUAL_FATAL(p2__svd_smallest_tri(v1, s1, 9, a, 0.0), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2__svd_smallest(v2, s2, 9, 9, a), P2_OK);
        /* values with and without vectors take different LAPACK paths:
         * equal to a few eps s_1 */
        for (int i = 0; i < 9; i++)
            CU_ASSERT(fabs(s1[i] - s2[i]) <= 1e-14 * s1[0]);
        /* the vector is determined to eps s_1 / (s_8 - s_9) */
        double gap = s1[7] - s1[8], tol = 1e-13 * s1[0] / gap;
        CU_ASSERT(t_proj_dist(v1, v2, 9) <= tol);
    }
}

/*
 * The certified path (tol > 0) against the full SVD (tol = 0): where it
 * skips the SVD (s[0] = s[1] = |R|_F, which LAPACK's distinct values never
 * give), its vector is the smallest singular vector of a matrix within
 * beta = 32 n eps |R|_F of R, so both vectors lie within (beta + the SVD's
 * own 1e-13 s_1) / (s_8 - s_9) of the true one (Wedin), and its values
 * bound the true ones: s[0] >= s_1, s[7] <= s_8, |s[8] - s_9| <= beta.
 * Three families: random R; exactly singular R (s_9 = 0); and a nearly
 * repeated smallest pair, s_8 = s_9 (1 + 1e-9), where the iteration does
 * not settle and the path must fall back to LAPACK's values.
 */
static void reflect_rows(double *a, int n, t_rng *r)
{
    /* a <- a (I - 2 u u^T / u^T u): an orthogonal mixing of the columns */
    double u[9], uu = 0;
    for (int j = 0; j < n; j++) {
        u[j] = t_uniform(r, -1, 1);
        uu += u[j] * u[j];
    }
    for (int i = 0; i < n; i++) {
        double d = 0;
        for (int j = 0; j < n; j++)
            d += a[n * i + j] * u[j];
        for (int j = 0; j < n; j++)
            a[n * i + j] -= 2.0 * d / uu * u[j];
    }
}

static void test_smallest_tri_certified(void)
{
    t_rng r = {303};
    const double eps = 2.220446049250313e-16;
    int fast[3] = {0, 0, 0};
    for (int k = 0; k < 600; k++) {
        int family = k % 3;
        double a[81] = {0}, v1[9], v2[9], s1[9], s2[9];
        if (family < 2) {
            for (int i = 0; i < 9; i++)
                for (int j = i; j < 9; j++)
                    a[9 * i + j] = t_uniform(&r, -1, 1);
            if (family == 1)
                a[9 * (k % 9) + k % 9] = 0.0; /* a zero pivot: exactly singular */
        } else {
            /* R of D G, D = diag(1, .., 1e-3, 1e-3 (1 - 1e-9)), G orthogonal */
            double m[81] = {0};
            for (int i = 0; i < 9; i++)
                m[10 * i] = i < 7 ? t_uniform(&r, 0.5, 2) : (i == 7 ? 1e-3 : 1e-3 * (1 - 1e-9));
            for (int t = 0; t < 3; t++)
                reflect_rows(m, 9, &r);
            p2__qr q;
            p2__qr_init(&q, 9);
            for (int i = 0; i < 9; i++)
                p2__qr_add(&q, m + 9 * i);
            p2__qr_flush(&q);
            for (int i = 0; i < 9; i++)
                memcpy(a + 9 * i, q.r[i], sizeof q.r[i]);
        }
        CU_ASSERT_EQUAL_FATAL(p2__svd_smallest_tri(v1, s1, 9, a, 1e-12), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2__svd_smallest_tri(v2, s2, 9, a, 0.0), P2_OK);
        double gap = s2[7] - s2[8];
        if (s1[0] != s1[1]) {
            /* fell back: LAPACK's values, the vector as before */
            for (int i = 0; i < 9; i++)
                CU_ASSERT_EQUAL(s1[i], s2[i]);
            CU_ASSERT(t_proj_dist(v1, v2, 9) <= 2e-13 * s2[0] / gap);
            continue;
        }
        fast[family]++;
        double fro = s1[0], beta = 32.0 * 9 * eps * fro;
        CU_ASSERT(fro >= s2[0] * (1 - 1e-15));
        CU_ASSERT(s1[7] <= s2[7] * (1 + 1e-14));
        CU_ASSERT(s1[7] > s1[8]);
        CU_ASSERT(fabs(s1[8] - s2[8]) <= beta + 1e-14 * s2[0]);
        CU_ASSERT(t_proj_dist(v1, v2, 9) <= 2.0 * (beta + 1e-13 * s2[0]) / gap);
    }
    /* the random and the singular R certify almost always, the repeated
     * pair never */
    CU_ASSERT(fast[0] >= 180);
    CU_ASSERT(fast[1] >= 180);
    CU_ASSERT_EQUAL(fast[2], 0);
}

/* R^T R = A^T A after streaming any number of rows */
static void test_streaming_qr(void)
{
    t_rng r = {302};
    const int counts[] = {1, 9, 63, 64, 65, 200, 1000};
    for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
        static double rows[1000][9];
        double ata[9][9] = {{0}};
        p2__qr q;
        p2__qr_init(&q, 9);
        for (int i = 0; i < counts[c]; i++) {
            for (int j = 0; j < 9; j++)
                rows[i][j] = t_uniform(&r, -1, 1);
            p2__qr_add(&q, rows[i]);
            for (int j = 0; j < 9; j++)
                for (int l = 0; l < 9; l++)
                    ata[j][l] += rows[i][j] * rows[i][l];
        }
        p2__qr_flush(&q);
        double worst = 0, scale = 0;
        for (int j = 0; j < 9; j++)
            for (int l = 0; l < 9; l++) {
                double rtr = 0;
                for (int k = 0; k < 9; k++)
                    rtr += q.r[k][j] * q.r[k][l];
                worst = fmax(worst, fabs(rtr - ata[j][l]));
                scale = fmax(scale, fabs(ata[j][l]));
                if (j > l)
                    CU_ASSERT_EQUAL(q.r[j][l], 0.0); /* upper triangular */
            }
        /* Householder QR is backward stable: R^T R = A^T A + O(eps |A|^2) */
        CU_ASSERT(worst <= 1e-13 * scale);
    }
}

static CU_TestInfo tests[] = {
    {"SVD: values, vectors, null spaces; input untouched", test_svd_values_vectors},
    {"SVD: EINVAL and ENONFINITE before LAPACK", test_svd_codes},
    {"inverse iteration = SVD vector", test_smallest_tri},
    {"certified smallest pair = SVD's, or the SVD", test_smallest_tri_certified},
    {"streaming QR: R^T R = A^T A", test_streaming_qr},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_svd_internal = {"svd_internal", NULL, NULL, NULL, NULL, tests};
