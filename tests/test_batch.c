/* test_batch.c — the batch entry points: k 4-point solves and k point sets
 * mapped by k homographies in one call, each bit for bit the k single
 * calls. */
#include <float.h>
#include <stdint.h>
#include <string.h>

#include "testutil.h"

#define K 64
#define NPT 5
#define TOL 1e-10

/* k random quadruples, every 8th one degenerate (three points collinear) */
static void quadruples(t_rng *r, double *src, double *dst, size_t k)
{
    for (size_t j = 0; j < k; j++) {
        for (int i = 0; i < 8; i++) {
            src[8 * j + i] = t_uniform(r, -100.0, 100.0);
            dst[8 * j + i] = t_uniform(r, -100.0, 100.0);
        }
        if (j % 8 == 3) { /* x3 = (x1 + x2) / 2 on the source side */
            src[8 * j + 4] = 0.5 * (src[8 * j] + src[8 * j + 2]);
            src[8 * j + 5] = 0.5 * (src[8 * j + 1] + src[8 * j + 3]);
        }
    }
}

static void test_4pt_batch_equals_singles(void)
{
    t_rng r = {20261216};
    double src[8 * K], dst[8 * K];
    quadruples(&r, src, dst, K);
    p2_mat3 h[K], one;
    int status[K];
    memset(h, 0x5a, sizeof h);
    const p2_mat3 canary = h[0];
    T_STATUS(p2_homography_4pt_batch(h, status, K, src, dst, TOL), P2_OK);
    int degenerate = 0;
    for (size_t j = 0; j < K; j++) {
        int rc = p2_homography_4pt(&one, src + 8 * j, dst + 8 * j, TOL);
        CU_ASSERT_EQUAL(status[j], rc);
        if (rc == P2_OK) {
            CU_ASSERT(memcmp(&one, &h[j], sizeof one) == 0);
        } else {
            T_UNTOUCHED(&h[j], &canary);
        }
        degenerate += rc == P2_EDEGENERATE;
    }
    CU_ASSERT_EQUAL(degenerate, K / 8);
}

/* H_j x_ij ~ x'_ij for every solved quadruple, at every scale: data scaled
 * by 10^+-100 give the same H up to the scale of the data */
static void test_4pt_batch_scales(void)
{
    t_rng r = {7};
    const double scales[] = {1e-100, 1.0, 1e100};
    double src[8 * K], dst[8 * K];
    quadruples(&r, src, dst, K);
    for (int s = 0; s < 3; s++) {
        double a[8 * K], b[8 * K];
        for (size_t i = 0; i < 8 * K; i++) {
            a[i] = scales[s] * src[i];
            b[i] = dst[i];
        }
        p2_mat3 h[K];
        int status[K];
        T_STATUS(p2_homography_4pt_batch(h, status, K, a, b, TOL), P2_OK);
        for (size_t j = 0; j < K; j++) {
            if (status[j] != P2_OK)
                continue;
            for (int i = 0; i < 4; i++) {
                p2_vec3 x = {{a[8 * j + 2 * i], a[8 * j + 2 * i + 1], 1.0}}, y;
                T_STATUS(p2_mat3_mul_vec(&y, &h[j], &x), P2_OK);
                p2_vec3 want = {{b[8 * j + 2 * i], b[8 * j + 2 * i + 1], 1.0}};
                /* a 4-point solve is exact to rounding, amplified by the
                 * conditioning of the random quadruple */
                CU_ASSERT(T_PROJ_DIST_VEC3(&y, &want) < 1e-8);
            }
        }
    }
}

static void test_4pt_batch_errors(void)
{
    double src[16] = {0, 0, 1, 0, 1, 1, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1};
    double dst[16] = {0, 0, 2, 0, 2, 2, 0, 2, 0, 0, 2, 0, 2, 2, 0, 2};
    p2_mat3 h[2], keep[2];
    int status[2] = {7, 7}, skeep[2] = {7, 7};
    memset(h, 0x5a, sizeof h);
    memcpy(keep, h, sizeof h);
    T_STATUS(p2_homography_4pt_batch(NULL, status, 2, src, dst, TOL), P2_EINVAL);
    T_STATUS(p2_homography_4pt_batch(h, NULL, 2, src, dst, TOL), P2_EINVAL);
    T_STATUS(p2_homography_4pt_batch(h, status, 2, NULL, dst, TOL), P2_EINVAL);
    T_STATUS(p2_homography_4pt_batch(h, status, 2, src, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_homography_4pt_batch(h, status, SIZE_MAX / 8, src, dst, TOL), P2_EINVAL);
    const double bad_tol[] = {-1e-12, NAN, INFINITY};
    for (int b = 0; b < 3; b++)
        T_STATUS(p2_homography_4pt_batch(h, status, 2, src, dst, bad_tol[b]), P2_EINVAL);
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++)
        for (int i = 0; i < 16; i++) { /* the second quadruple too: nothing written */
            double s[16], d[16];
            memcpy(s, src, sizeof s);
            memcpy(d, dst, sizeof d);
            s[i] = bad[b];
            T_STATUS(p2_homography_4pt_batch(h, status, 2, s, dst, TOL), P2_ENONFINITE);
            d[i] = bad[b];
            T_STATUS(p2_homography_4pt_batch(h, status, 2, src, d, TOL), P2_ENONFINITE);
        }
    CU_ASSERT(memcmp(h, keep, sizeof h) == 0);
    CU_ASSERT(memcmp(status, skeep, sizeof status) == 0);
    /* k = 0: an empty batch, NULL arrays allowed */
    T_STATUS(p2_homography_4pt_batch(NULL, NULL, 0, NULL, NULL, TOL), P2_OK);
}

static void random_stack(t_rng *r, p2_mat3 *h, double *xy, size_t k, size_t n)
{
    for (size_t j = 0; j < k; j++)
        h[j] = t_homography(r);
    for (size_t i = 0; i < 2 * k * n; i++)
        xy[i] = t_uniform(r, -2.0, 2.0);
}

static void test_map_stack_equals_singles(void)
{
    t_rng r = {99};
    p2_mat3 h[K];
    double xy[2 * K * NPT], out[2 * K * NPT], one[2 * NPT];
    unsigned char ideal[K * NPT], one_ideal[NPT];
    random_stack(&r, h, xy, K, NPT);
    /* set 5 has its first point on the vanishing line of h[5]: ideal */
    p2_mat3 *v = &h[5];
    xy[2 * NPT * 5] = 0.0;
    xy[2 * NPT * 5 + 1] = v->m[2][1] != 0.0 ? -v->m[2][2] / v->m[2][1] : 0.0;
    v->m[2][0] = 0.0;
    size_t n_ideal = 0, total = 0, ni;
    T_STATUS(p2_map_points_stack(out, &n_ideal, ideal, K, h, NPT, xy, TOL), P2_OK);
    for (size_t j = 0; j < K; j++) {
        T_STATUS(p2_map_points(one, &ni, one_ideal, &h[j], NPT, xy + 2 * NPT * j, TOL), P2_OK);
        CU_ASSERT(memcmp(one, out + 2 * NPT * j, sizeof one) == 0);
        CU_ASSERT(memcmp(one_ideal, ideal + NPT * j, sizeof one_ideal) == 0);
        total += ni;
    }
    CU_ASSERT_EQUAL(n_ideal, total);
    CU_ASSERT(ideal[NPT * 5] == 1);
    /* in place: out may be xy itself */
    T_STATUS(p2_map_points_stack(xy, &n_ideal, NULL, K, h, NPT, xy, TOL), P2_OK);
    CU_ASSERT(memcmp(xy, out, sizeof out) == 0);
    /* empty batches: NULL arrays allowed */
    T_STATUS(p2_map_points_stack(NULL, &n_ideal, NULL, 0, NULL, NPT, NULL, TOL), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 0);
    T_STATUS(p2_map_points_stack(NULL, &n_ideal, NULL, K, h, 0, NULL, TOL), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 0);
}

/* the images do not depend on the scale of each H: k H_j, k = 10^+-100 */
static void test_map_stack_scale_invariant(void)
{
    t_rng r = {5};
    p2_mat3 h[K], hk[K];
    double xy[2 * K * NPT], out[2 * K * NPT], outk[2 * K * NPT];
    random_stack(&r, h, xy, K, NPT);
    size_t ni, nik;
    T_STATUS(p2_map_points_stack(out, &ni, NULL, K, h, NPT, xy, TOL), P2_OK);
    const double ks[] = {1e-100, -3.0, 1e100};
    for (int s = 0; s < 3; s++) {
        for (size_t j = 0; j < K; j++)
            for (int i = 0; i < 9; i++)
                (&hk[j].m[0][0])[i] = ks[s] * (&h[j].m[0][0])[i];
        T_STATUS(p2_map_points_stack(outk, &nik, NULL, K, hk, NPT, xy, TOL), P2_OK);
        CU_ASSERT_EQUAL(ni, nik);
        /* x' = u/w with u = h1 . (x, y, 1): k H rounds each entry once and
         * the map rounds 3 products and 2 sums of u and of w, so
         * |dx'| <= 6 eps (a_u + |x'| a_w) / |w|, a = sum of |h_i x_i| */
        for (size_t j = 0; j < K; j++)
            for (size_t i = 0; i < NPT; i++) {
                const double *p = xy + 2 * (NPT * j + i);
                const p2_mat3 *hj = &h[j];
                double w = hj->m[2][0] * p[0] + hj->m[2][1] * p[1] + hj->m[2][2];
                double aw = fabs(hj->m[2][0] * p[0]) + fabs(hj->m[2][1] * p[1]) + fabs(hj->m[2][2]);
                for (int c = 0; c < 2; c++) {
                    double au = fabs(hj->m[c][0] * p[0]) + fabs(hj->m[c][1] * p[1]) + fabs(hj->m[c][2]);
                    double o = out[2 * (NPT * j + i) + c], ok = outk[2 * (NPT * j + i) + c];
                    CU_ASSERT(fabs(o - ok) <= 6 * DBL_EPSILON * (au + fabs(o) * aw) / fabs(w));
                }
            }
    }
}

static void test_map_stack_errors(void)
{
    t_rng r = {3};
    p2_mat3 h[3];
    double xy[2 * 3 * NPT], out[2 * 3 * NPT], okeep[2 * 3 * NPT];
    unsigned char ideal[3 * NPT], ikeep[3 * NPT];
    random_stack(&r, h, xy, 3, NPT);
    memset(out, 0x5a, sizeof out);
    memset(ideal, 0x5a, sizeof ideal);
    memcpy(okeep, out, sizeof out);
    memcpy(ikeep, ideal, sizeof ideal);
    size_t ni = 777;
    T_STATUS(p2_map_points_stack(out, NULL, ideal, 3, h, NPT, xy, TOL), P2_EINVAL);
    T_STATUS(p2_map_points_stack(out, &ni, ideal, 3, NULL, NPT, xy, TOL), P2_EINVAL);
    T_STATUS(p2_map_points_stack(NULL, &ni, ideal, 3, h, NPT, xy, TOL), P2_EINVAL);
    T_STATUS(p2_map_points_stack(out, &ni, ideal, 3, h, NPT, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_map_points_stack(out, &ni, ideal, 3, h, SIZE_MAX / 32, xy, TOL), P2_EINVAL);
    T_STATUS(p2_map_points_stack(out, &ni, ideal, SIZE_MAX / 32, h, 1, xy, TOL), P2_EINVAL);
    const double bad_tol[] = {-1e-12, NAN, INFINITY};
    for (int b = 0; b < 3; b++)
        T_STATUS(p2_map_points_stack(out, &ni, ideal, 3, h, NPT, xy, bad_tol[b]), P2_EINVAL);
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++) {
        p2_mat3 hb[3];
        memcpy(hb, h, sizeof h);
        hb[2].m[1][1] = bad[b]; /* the last H: nothing may be written first */
        T_STATUS(p2_map_points_stack(out, &ni, ideal, 3, hb, NPT, xy, TOL), P2_ENONFINITE);
        double xb[2 * 3 * NPT];
        memcpy(xb, xy, sizeof xy);
        xb[2 * 3 * NPT - 1] = bad[b];
        T_STATUS(p2_map_points_stack(out, &ni, ideal, 3, h, NPT, xb, TOL), P2_ENONFINITE);
    }
    p2_mat3 hz[3];
    memcpy(hz, h, sizeof h);
    memset(&hz[1], 0, sizeof hz[1]);
    T_STATUS(p2_map_points_stack(out, &ni, ideal, 3, hz, NPT, xy, TOL), P2_EDEGENERATE);
    CU_ASSERT(memcmp(out, okeep, sizeof out) == 0);
    CU_ASSERT(memcmp(ideal, ikeep, sizeof ideal) == 0);
    CU_ASSERT_EQUAL(ni, 777);
}

static CU_TestInfo tests[] = {
    {"4pt batch: bit for bit the single solves, degenerate ones flagged", test_4pt_batch_equals_singles},
    {"4pt batch: exact at data scales 10^+-100", test_4pt_batch_scales},
    {"4pt batch: NULL, size, tol, NaN, Inf, untouched", test_4pt_batch_errors},
    {"map stack: bit for bit the single maps, in place, empty", test_map_stack_equals_singles},
    {"map stack: the same images for k H", test_map_stack_scale_invariant},
    {"map stack: NULL, size, tol, NaN, Inf, zero H, untouched", test_map_stack_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_batch = {"batch", NULL, NULL, NULL, NULL, tests};
