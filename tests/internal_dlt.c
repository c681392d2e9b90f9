/*
 * internal_dlt.c — the DLT driver's selections (src/estimate_dlt.h) and the
 * conditioning object (src/condition.h), linked against the static
 * archive: a run over an index subset or a 0/1 mask is the run over the
 * copied subset, without a copy; the constructors' one degeneracy rule.
 */
#include <string.h>
#include <CUnit/Basic.h>

#include "testutil.h"
#include "../src/estimate_dlt.h"
#include "../src/orient.h"

/* |a - b| <= tol max|a| for the representatives of unit norm, largest entry > 0 */
static int same_h(const p2_mat3 *a, const p2_mat3 *b, double tol)
{
    double m = 0, d = 0;
    for (int k = 0; k < 9; k++) {
        m = fmax(m, fabs(a->m[k / 3][k % 3]));
        d = fmax(d, fabs(a->m[k / 3][k % 3] - b->m[k / 3][k % 3]));
    }
    return d <= tol * m;
}

static void test_dlt_selection(void)
{
    t_rng r = {811};
    enum { N = 150 };
    double src[2 * N], dst[2 * N], sub_s[2 * N], sub_d[2 * N], mask[N];
    size_t idx[N], m = 0;
    p2_mat3 h = {{{1.2, 0.1, 30}, {-0.05, 0.9, -12}, {3e-4, -2e-4, 1}}};
    for (int i = 0; i < N; i++) {
        double x = t_uniform(&r, 0, 640), y = t_uniform(&r, 0, 480);
        double w = h.m[2][0] * x + h.m[2][1] * y + h.m[2][2];
        src[2 * i] = x;
        src[2 * i + 1] = y;
        dst[2 * i] = (h.m[0][0] * x + h.m[0][1] * y + h.m[0][2]) / w + t_uniform(&r, -1, 1);
        dst[2 * i + 1] = (h.m[1][0] * x + h.m[1][1] * y + h.m[1][2]) / w + t_uniform(&r, -1, 1);
        mask[i] = (i % 3 != 1) ? 1.0 : 0.0;
        if (mask[i] != 0.0) {
            memcpy(sub_s + 2 * m, src + 2 * i, 2 * sizeof(double));
            memcpy(sub_d + 2 * m, dst + 2 * i, 2 * sizeof(double));
            idx[m++] = (size_t)i;
        }
    }
    p2_mat3 ref, a, b;
    CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&ref, NULL, m, sub_s, sub_d, NULL, 1e-12), P2_OK);
    const p2__dlt_model *models[1] = {&p2__dlt_points};
    for (int k = 0; k < 1; k++) {
        double v[9], sv[9];
        /* the index subset */
        p2__dlt d = p2__dlt_all(N, src, dst, NULL);
        d.sel.m = m;
        d.sel.idx = idx;
        CU_ASSERT_EQUAL_FATAL(p2__dlt_solve(v, sv, &d, models[k], 0.0), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2__dlt_finish(&a, NULL, sv, v, 9, 1e-12, &d), P2_OK);
        CU_ASSERT_EQUAL(p2__natural_scale(&a, m, sub_s, 1e-12), P2_OK); /* p2_homography_dlt's natural form */
        CU_ASSERT(same_h(&a, &ref, 1e-10));
        /* the mask over all N */
        d = p2__dlt_all(N, src, dst, mask);
        CU_ASSERT_EQUAL_FATAL(p2__dlt_solve(v, sv, &d, models[k], 0.0), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2__dlt_finish(&b, NULL, sv, v, 9, 1e-12, &d), P2_OK);
        CU_ASSERT_EQUAL(p2__natural_scale(&b, m, sub_s, 1e-12), P2_OK);
        CU_ASSERT(same_h(&b, &ref, 1e-10));
        /* a sample of 4, known good arrays: the driver as a minimal solver */
        d = p2__dlt_all(N, src, dst, NULL);
        d.sel.m = 4;
        d.sel.idx = idx + 10;
        d.checked = 1;
        CU_ASSERT_EQUAL(p2__dlt_solve(v, sv, &d, models[k], 0.0), P2_OK);
    }
}

/*
 * The DLT's certified path (tol > 0: no info wanted) against the full SVD
 * (tol 0), n = 4 .. 20, exact and noisy data, in the frames x -> k x + t
 * with k = 10^(+-100) and t = 1e8 image sizes (the conditioned problem is
 * the same in each).  p2__svd_smallest_tri's guarantee: the vectors agree
 * to 2 (32 n eps |R|_F + 1e-13 s_1) / (s_8 - s_9), |R|_F <= 3 s_1; and the
 * public DLT with and without an info struct then maps the points to
 * within that times 100 of the destination's spread (the conditioned
 * image's sensitivity |p| (1 + |x|) / |w| to H is below 100 here).
 */
static void test_dlt_certified_path(void)
{
    t_rng r = {812};
    const double eps = 2.220446049250313e-16, frames[3][2] = {{1, 0}, {1e100, 1e8}, {1e-100, -1e8}};
    int fast = 0, runs = 0;
    for (int trial = 0; trial < 60; trial++) {
        size_t n = 4 + (size_t)trial % 17;
        double noise = trial % 2 ? 1.0 : 0.0, src[40], dst[40];
        p2_mat3 h = {{{1 + t_uniform(&r, -0.2, 0.2), t_uniform(&r, -0.2, 0.2), t_uniform(&r, -50, 50)},
                      {t_uniform(&r, -0.2, 0.2), 1 + t_uniform(&r, -0.2, 0.2), t_uniform(&r, -50, 50)},
                      {t_uniform(&r, -5e-4, 5e-4), t_uniform(&r, -5e-4, 5e-4), 1}}};
        double base_s[40], base_d[40];
        for (size_t i = 0; i < n; i++) {
            double x = t_uniform(&r, 0, 640), y = t_uniform(&r, 0, 480);
            double w = h.m[2][0] * x + h.m[2][1] * y + h.m[2][2];
            base_s[2 * i] = x;
            base_s[2 * i + 1] = y;
            base_d[2 * i] = (h.m[0][0] * x + h.m[0][1] * y + h.m[0][2]) / w + noise * t_normal(&r);
            base_d[2 * i + 1] = (h.m[1][0] * x + h.m[1][1] * y + h.m[1][2]) / w + noise * t_normal(&r);
        }
        for (int f = 0; f < 3; f++) {
            double k = frames[f][0], t = frames[f][1] * 640;
            for (size_t i = 0; i < 2 * n; i++) {
                src[i] = k * (base_s[i] + t);
                dst[i] = k * (base_d[i] + t);
            }
            double v1[9], v2[9], s1[9], s2[9];
            p2__dlt d = p2__dlt_all(n, src, dst, NULL);
            CU_ASSERT_EQUAL_FATAL(p2__dlt_solve(v1, s1, &d, &p2__dlt_points, 1e-12), P2_OK);
            d = p2__dlt_all(n, src, dst, NULL);
            CU_ASSERT_EQUAL_FATAL(p2__dlt_solve(v2, s2, &d, &p2__dlt_points, 0.0), P2_OK);
            double gap = s2[7] - s2[8];
            double bound = 2.0 * (32.0 * 9 * eps * 3 * s2[0] + 1e-13 * s2[0]) / gap;
            CU_ASSERT(t_proj_dist(v1, v2, 9) <= bound);
            fast += s1[0] == s1[1];
            runs++;
            /* the public call, with (full SVD) and without (certified) info */
            p2_mat3 a, b;
            p2_dlt_info info = {sizeof info, 0, 0, 0, 0};
            int rca = p2_homography_dlt(&a, NULL, n, src, dst, NULL, 1e-12);
            int rcb = p2_homography_dlt(&b, &info, n, src, dst, NULL, 1e-12);
            CU_ASSERT_EQUAL(rca, rcb);
            /* 6.4e10 from the origin, H at unit norm cannot carry the map
             * to a millipixel (p2_homography_dlt(3), Range): P2_ERANGE */
            CU_ASSERT(rca == P2_OK || (t != 0.0 && rca == P2_ERANGE));
            if (rca != P2_OK || rcb != P2_OK)
                continue;
            double worst = 0, spread = k * 300.0;
            for (size_t i = 0; i < n; i++) {
                double x[3] = {src[2 * i], src[2 * i + 1], 1}, ya[3], yb[3];
                for (int c = 0; c < 3; c++) {
                    ya[c] = a.m[c][0] * x[0] + a.m[c][1] * x[1] + a.m[c][2];
                    yb[c] = b.m[c][0] * x[0] + b.m[c][1] * x[1] + b.m[c][2];
                }
                for (int c = 0; c < 2; c++)
                    worst = fmax(worst, fabs(ya[c] / ya[2] - yb[c] / yb[2]));
            }
            CU_ASSERT(worst <= 100.0 * bound * spread + 4 * eps * fabs(k * t));
        }
    }
    /* the data are generic: the certificate holds in nearly every run */
    CU_ASSERT(fast >= runs * 9 / 10);
}

static void test_sim2_rule(void)
{
    p2__sim2 t = {7, 7, 7};
    const double same[6] = {3, 4, 3, 4, 3, 4}, two[4] = {1, 1, 3, 1};
    /* coincident points: P2_EDEGENERATE, t untouched */
    CU_ASSERT_EQUAL(p2__sim2_points(&t, 3, same, NULL), P2_EDEGENERATE);
    CU_ASSERT(t.cx == 7 && t.cy == 7 && t.s == 7);
    /* weights 0 leave points out: the one point left coincides with itself */
    const double w1[2] = {1, 0};
    CU_ASSERT_EQUAL(p2__sim2_points(&t, 2, two, w1), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(p2__sim2_points(&t, 2, two, NULL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(t.cx, 2, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(t.cy, 1, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(t.s, sqrt(2.0), 1e-15); /* mean distance 1 -> sqrt(2) */
    /* homogeneous: the ideal point is left out */
    const double hx[9] = {2, 2, 2, 6, 2, 2, 5, 1, 0};
    CU_ASSERT_EQUAL(p2__sim2_homogeneous(&t, 3, hx, 1e-9), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(t.cx, 2, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(t.cy, 1, 1e-15);
    /* P^1: mean distance 1 */
    const double x1[2] = {10, 14};
    CU_ASSERT_EQUAL(p2__sim2_line(&t, 2, x1, NULL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(t.cx, 12, 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(t.s, 0.5, 1e-15);
    CU_ASSERT_EQUAL(t.cy, 0.0);
    /* unmap of the identity between the frames is Td^-1 Ts, up to a factor */
    p2__sim2 ts = {1, 2, 4}, td = {-3, 5, 0.5};
    double id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, out[9];
    p2__sim2_unmap(out, id, &ts, &td);
    /* Td^-1 Ts x for x = (1, 2) (the centre of Ts) is the centre of Td */
    double X = out[0] * 1 + out[1] * 2 + out[2], Y = out[3] * 1 + out[4] * 2 + out[5];
    double W = out[6] * 1 + out[7] * 2 + out[8];
    CU_ASSERT_DOUBLE_EQUAL(X / W, -3, 1e-14);
    CU_ASSERT_DOUBLE_EQUAL(Y / W, 5, 1e-14);
}

static CU_TestInfo tests[] = {
    {"DLT driver: index subset and 0/1 mask = the copied subset", test_dlt_selection},
    {"DLT driver: certified smallest pair = full SVD's, every frame", test_dlt_certified_path},
    {"p2__sim2: the one degeneracy rule, constructors, unmap", test_sim2_rule},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_dlt_internal = {"dlt_internal", NULL, NULL, NULL, NULL, tests};
