/*
 * map_kernels.c — every vector kernel of p2_map_points that this processor
 * can run gives the portable loop's results bit for bit, flags and counts
 * included, whatever the dispatcher would choose.  Linked against the static
 * archive to reach the hidden p2__map_xy_kernel.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <CUnit/Basic.h>

#include "testutil.h"

long p2__map_xy_kernel(int kernel, double *out, unsigned char *flag, const double *h,
                       size_t n, const double *xy, double tol);

int p2__all_finite_kernel(int kernel, const double *a, size_t m);
int p2__map_xyw_kernel(int kernel, double *out, const double *h, size_t n, const double *p);

static void test_homogeneous_kernels(void)
{
    t_rng r = {302};
    for (int trial = 0; trial < 200; trial++) {
        size_t n = (size_t)(t_next(&r) % 70);
        double h[9], *p = malloc(24 * n + 8), *ref = malloc(24 * n + 8), *out = malloc(24 * n + 8);
        CU_ASSERT_FATAL(p && ref && out);
        for (int k = 0; k < 9; k++)
            h[k] = t_uniform(&r, -2, 2);
        for (size_t i = 0; i < 3 * n; i++)
            p[i] = t_uniform(&r, -3, 3);
        CU_ASSERT_EQUAL(p2__map_xyw_kernel(0, ref, h, n, p), 0);
        if (p2__map_xyw_kernel(2, out, h, n, p) == 0) {
            CU_ASSERT(memcmp(out, ref, 24 * n) == 0);
            /* in place */
            CU_ASSERT_EQUAL(p2__map_xyw_kernel(2, p, h, n, p), 0);
            CU_ASSERT(memcmp(p, ref, 24 * n) == 0);
        }
        free(p);
        free(ref);
        free(out);
    }
}

static void test_finite_check(void)
{
    enum { M = 150 };
    double a[M];
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int k = 0; k <= 2; k++) {
        for (size_t len = 0; len <= M; len += 7) {
            for (size_t i = 0; i < M; i++)
                a[i] = (double)i - 70.0;
            int all = p2__all_finite_kernel(k, a, len);
            if (all < 0)
                break;
            CU_ASSERT_EQUAL(all, 1);
            for (size_t pos = 0; pos < len; pos++)
                for (int b = 0; b < 3; b++) {
                    a[pos] = bad[b];
                    CU_ASSERT_EQUAL(p2__all_finite_kernel(k, a, len), 0);
                    a[pos] = 1.0;
                }
            /* DBL_MAX and subnormals are finite */
            if (len > 0) {
                a[len - 1] = DBL_MAX;
                a[0] = 0x1p-1070;
                CU_ASSERT_EQUAL(p2__all_finite_kernel(k, a, len), 1);
            }
        }
    }
}

static int same(double a, double b)
{
    return a == b || (isnan(a) && isnan(b));
}

static void test_kernels_agree(void)
{
    t_rng r = {301};
    int ran[3] = {0, 0, 0};
    for (int trial = 0; trial < 200; trial++) {
        size_t n = 1 + (size_t)(t_next(&r) % 70);
        double h[9], *xy = malloc(16 * n), *ref = malloc(16 * n), *out = malloc(16 * n);
        unsigned char *fref = malloc(n), *f = malloc(n);
        CU_ASSERT_FATAL(xy && ref && out && fref && f);
        p2_mat3 hm = t_homography(&r);
        memcpy(h, hm.m, sizeof h);
        for (size_t i = 0; i < 2 * n; i++)
            xy[i] = t_uniform(&r, -3, 3);
        /* some points on the vanishing line, some exactly at w = 0 */
        for (size_t i = 0; i < n; i += 5)
            xy[2 * i + 1] = -(h[6] * xy[2 * i] + h[8]) / h[7];
        if (trial % 4 == 0) {
            h[6] = 1;
            h[7] = 0;
            h[8] = -1; /* w = x - 1 */
            for (size_t i = 0; i < n; i += 3)
                xy[2 * i] = 1.0;
        }
        double tol = trial % 3 == 0 ? 0.0 : 1e-12;
        long cref = p2__map_xy_kernel(0, ref, fref, h, n, xy, tol);
        CU_ASSERT(cref >= 0);
        for (int k = 1; k <= 2; k++) {
            memset(out, 0, 16 * n);
            memset(f, 9, n);
            long c = p2__map_xy_kernel(k, out, f, h, n, xy, tol);
            if (c < 0)
                continue; /* not on this processor */
            ran[k]++;
            CU_ASSERT_EQUAL(c, cref);
            CU_ASSERT(memcmp(f, fref, n) == 0);
            for (size_t i = 0; i < 2 * n; i++)
                CU_ASSERT(same(out[i], ref[i]));
            /* no flags */
            CU_ASSERT_EQUAL(p2__map_xy_kernel(k, out, NULL, h, n, xy, tol), cref);
        }
        free(xy);
        free(ref);
        free(out);
        free(fref);
        free(f);
    }
    printf("(kernels run: avx2 %d, avx512 %d) ", ran[1], ran[2]);
}

static CU_TestInfo tests[] = {
    {"vector kernels = portable loop, bit for bit", test_kernels_agree},
    {"finiteness check of every kernel, every position", test_finite_check},
    {"(n, 3) kernels = portable loop, bit for bit, in place", test_homogeneous_kernels},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_map_kernels = {"map_kernels", NULL, NULL, NULL, NULL, tests};
