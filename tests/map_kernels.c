/*
 * map_kernels.c — every level of the batch maps' kernels (src/cpu.h) that
 * this processor runs gives the lane rules' results (src/map_kernels.h)
 * bit for bit, flags and counts included.  A level that the build, the
 * processor or P2GEOM_DISABLE lacks is named on the output as skipped, and
 * its tests are not counted.  Linked against the static archive to reach
 * the hidden kernels.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <CUnit/Basic.h>

#include "testutil.h"
#include "../src/map_kernels.h"
#include "../src/orient.h"

const p2__map_kernels *p2__map_kernels_at(int level);

/* the levels to test: the usable ones; the others are reported once */
static int levels_run(const p2__map_kernels *k[P2_LEVELS])
{
    static int reported;
    int ran = 0;
    for (int l = 0; l < P2_LEVELS; l++) {
        k[l] = p2__map_kernels_at(l);
        if (k[l])
            ran++;
        else if (!reported)
            printf("\n  SKIPPED: level %s (not built, not on this processor, or in "
                   "P2GEOM_DISABLE)\n", p2__cpu_name(l));
    }
    reported = 1;
    return ran;
}

static void test_homogeneous_kernels(void)
{
    const p2__map_kernels *k[P2_LEVELS];
    levels_run(k);
    t_rng r = {302};
    for (int trial = 0; trial < 200; trial++) {
        size_t n = (size_t)(t_next(&r) % 70);
        double h[9], *p = malloc(24 * n + 8), *ref = malloc(24 * n + 8), *out = malloc(24 * n + 8);
        CU_ASSERT_FATAL(p && ref && out);
        for (int j = 0; j < 9; j++)
            h[j] = t_uniform(&r, -2, 2);
        for (size_t i = 0; i < 3 * n; i++)
            p[i] = t_uniform(&r, -3, 3);
        for (size_t i = 0; i < n; i++) /* the rule, lane by lane */
            for (int c = 0; c < 3; c++)
                ref[3 * i + c] = p2__map_xyw_lane(h, c, p[3 * i], p[3 * i + 1], p[3 * i + 2]);
        for (int l = 0; l < P2_LEVELS; l++) {
            if (!k[l])
                continue;
            k[l]->map_xyw(out, h, n, p);
            CU_ASSERT(memcmp(out, ref, 24 * n) == 0);
        }
        /* in place, at the highest level */
        for (int l = P2_LEVELS - 1; l >= 0; l--)
            if (k[l]) {
                memcpy(out, p, 24 * n);
                k[l]->map_xyw(out, h, n, out);
                CU_ASSERT(memcmp(out, ref, 24 * n) == 0);
                break;
            }
        free(p);
        free(ref);
        free(out);
    }
}

static void test_finite_check(void)
{
    const p2__map_kernels *k[P2_LEVELS];
    levels_run(k);
    enum { M = 150 };
    double a[M];
    const double bad[] = {NAN, INFINITY, -INFINITY};
    const double scale[] = {1.0, 4.0, 0x1p-600, 0x1p600, 3.7};
    for (int l = 0; l < P2_LEVELS; l++) {
        if (!k[l])
            continue;
        for (size_t len = 0; len <= M; len += 7) {
            for (size_t i = 0; i < M; i++)
                a[i] = (double)i - 70.0;
            CU_ASSERT_EQUAL(k[l]->all_finite(a, len, 1.0), 1);
            for (size_t pos = 0; pos < len; pos++)
                for (int b = 0; b < 3; b++) {
                    a[pos] = bad[b];
                    CU_ASSERT_EQUAL(k[l]->all_finite(a, len, 1.0), 0);
                    a[pos] = 1.0;
                }
            /* DBL_MAX and subnormals are finite; k a is tested as the lane
             * rule says, at the edge of overflow too */
            if (len > 0) {
                a[len - 1] = DBL_MAX;
                a[0] = 0x1p-1070;
                CU_ASSERT_EQUAL(k[l]->all_finite(a, len, 1.0), 1);
                for (int j = 0; j < 5; j++) {
                    double t = DBL_MAX / scale[j];
                    for (int e = -2; e <= 2; e++) {
                        double v = t;
                        for (int s = 0; s < abs(e); s++)
                            v = nextafter(v, e < 0 ? 0.0 : INFINITY);
                        a[len / 2] = v;
                        CU_ASSERT_EQUAL(k[l]->all_finite(a, len, scale[j]),
                                        p2__finite_loop(a, len, scale[j]));
                    }
                }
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
    const p2__map_kernels *k[P2_LEVELS];
    levels_run(k);
    t_rng r = {301};
    int ran[P2_LEVELS] = {0};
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
        /* and points that are not finite (p2_map_points_flagged's flag 2):
         * NaN, +-infinity in x, in y, in both */
        if (trial % 2)
            for (size_t i = 1; i < n; i += 7)
                xy[2 * i + (i / 7) % 2] = (i / 7) % 3 == 0 ? NAN : (i % 2 ? INFINITY : -INFINITY);
        double tol = trial % 3 == 0 ? 0.0 : 1e-12;
        long cref = 0; /* the rule, lane by lane */
        for (size_t i = 0; i < n; i++) {
            fref[i] = (unsigned char)p2__map_xy_lane(ref + 2 * i, h, 0, xy[2 * i], xy[2 * i + 1], tol);
            CU_ASSERT((fref[i] == 2) == !(isfinite(xy[2 * i]) && isfinite(xy[2 * i + 1])));
            cref += fref[i] != 0;
        }
        for (int l = 0; l < P2_LEVELS; l++) {
            if (!k[l])
                continue;
            memset(out, 0, 16 * n);
            memset(f, 9, n);
            long c = (long)k[l]->map_xy(out, f, h, n, xy, tol);
            ran[l]++;
            CU_ASSERT_EQUAL(c, cref);
            CU_ASSERT(memcmp(f, fref, n) == 0);
            for (size_t i = 0; i < 2 * n; i++)
                CU_ASSERT(same(out[i], ref[i]));
            /* no flags */
            CU_ASSERT_EQUAL((long)k[l]->map_xy(out, NULL, h, n, xy, tol), cref);
        }
        free(xy);
        free(ref);
        free(out);
        free(fref);
        free(f);
    }
    printf("(trials run: base %d, avx2 %d, avx512 %d) ", ran[0], ran[1], ran[2]);
}

/* the vector sign counts of orient.h / orient.c = the lane rule
 * p2__front_point summed, with points on the line w = 0 and behind */
static void test_orient_counts(void)
{
    t_rng r = {303};
    for (int trial = 0; trial < 300; trial++) {
        size_t n = (size_t)(t_next(&r) % 40);
        double xy[80];
        p2_mat3 h = t_homography(&r), out;
        for (size_t i = 0; i < 2 * n; i++)
            xy[i] = t_uniform(&r, -3, 3);
        if (trial % 2 == 0) { /* w = x/2 + y/4 - 1: every third point on w = 0 */
            h.m[2][0] = 0.5, h.m[2][1] = 0.25, h.m[2][2] = -1.0;
            for (size_t i = 0; i < n; i += 3)
                xy[2 * i] = 1.0, xy[2 * i + 1] = 2.0;
        }
        long ref = 0;
        for (size_t i = 0; i < n; i++)
            ref += p2__front_point(&h, xy[2 * i], xy[2 * i + 1]);
        CU_ASSERT_EQUAL(p2__orient_balance(&h, n, xy), ref);
        if (n >= 4) {
            long ref4 = 0;
            for (size_t i = 0; i < 4; i++)
                ref4 += p2__front_point(&h, xy[2 * i], xy[2 * i + 1]);
            p2__orient_put4(&out, &h, xy);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    CU_ASSERT_EQUAL(out.m[a][b], ref4 < 0 ? -h.m[a][b] : h.m[a][b]);
        }
    }
}

/* arrays past P2_MAP_STREAM_BYTES (streaming stores), the output at each
 * alignment of a double, and in place: the lane rule's bits at every level */
static void test_streamed(void)
{
    const p2__map_kernels *k[P2_LEVELS];
    levels_run(k);
    const size_t n = P2_MAP_STREAM_BYTES / 16 + 37;
    double *xy = malloc(24 * n + 64), *ref = malloc(24 * n), *buf = malloc(24 * n + 64);
    unsigned char *fref = malloc(n), *f = malloc(n);
    CU_ASSERT_FATAL(xy && ref && buf && fref && f);
    t_rng r = {304};
    p2_mat3 hm = t_homography(&r);
    double h[9];
    memcpy(h, hm.m, sizeof h);
    for (size_t i = 0; i < 3 * n; i++)
        xy[i] = t_uniform(&r, -3, 3);
    for (size_t i = 0; i < n; i += 1001) /* on the vanishing line */
        xy[2 * i + 1] = -(h[6] * xy[2 * i] + h[8]) / h[7];
    size_t cref = 0;
    for (size_t i = 0; i < n; i++) {
        fref[i] = (unsigned char)p2__map_xy_lane(ref + 2 * i, h, 0, xy[2 * i], xy[2 * i + 1], 1e-12);
        cref += fref[i];
    }
    for (int l = 0; l < P2_LEVELS; l++) {
        if (!k[l])
            continue;
        for (int off = 0; off < 8; off++) { /* out at 8 off bytes past 64 */
            double *out = (double *)(((uintptr_t)buf + 63) & ~(uintptr_t)63) + off;
            if (off == 7) { /* in place */
                memcpy(out, xy, 16 * n);
                CU_ASSERT_EQUAL(k[l]->map_xy(out, f, h, n, out, 1e-12), cref);
            } else
                CU_ASSERT_EQUAL(k[l]->map_xy(out, f, h, n, xy, 1e-12), cref);
            CU_ASSERT(memcmp(f, fref, n) == 0);
            size_t bad = 0;
            for (size_t i = 0; i < 2 * n; i++)
                bad += !same(out[i], ref[i]);
            CU_ASSERT_EQUAL(bad, 0);
        }
    }
    /* the (n, 3) map */
    const size_t m = P2_MAP_STREAM_BYTES / 24 + 13;
    for (size_t i = 0; i < m; i++)
        for (int c = 0; c < 3; c++)
            ref[3 * i + c] = p2__map_xyw_lane(h, c, xy[3 * i], xy[3 * i + 1], xy[3 * i + 2]);
    for (int l = 0; l < P2_LEVELS; l++) {
        if (!k[l])
            continue;
        for (int off = 0; off < 8; off++) {
            double *out = (double *)(((uintptr_t)buf + 63) & ~(uintptr_t)63) + off;
            k[l]->map_xyw(out, h, m, xy);
            CU_ASSERT(memcmp(out, ref, 24 * m) == 0);
        }
    }
    free(xy);
    free(ref);
    free(buf);
    free(fref);
    free(f);
}

/* the levels of cpu.h: the base level always, each level only with the one
 * below it, none that P2GEOM_DISABLE names (or above one it names); the
 * run says which it found */
static void test_levels(void)
{
    const char *env = getenv("P2GEOM_DISABLE");
    int named_avx2 = env && strstr(env, "avx2"), named_avx512 = env && strstr(env, "avx512");
    printf("(P2GEOM_DISABLE=%s; usable:", env ? env : "");
    for (int l = 0; l < P2_LEVELS; l++)
        if (p2__cpu_usable(l))
            printf(" %s", p2__cpu_name(l));
    printf(") ");
    CU_ASSERT(p2__cpu_usable(P2_LEVEL_BASE));
    for (int l = 1; l < P2_LEVELS; l++)
        CU_ASSERT(!p2__cpu_usable(l) || p2__cpu_usable(l - 1));
    if (named_avx2)
        CU_ASSERT(!p2__cpu_usable(P2_LEVEL_AVX2) && !p2__cpu_usable(P2_LEVEL_AVX512));
    if (named_avx512)
        CU_ASSERT(!p2__cpu_usable(P2_LEVEL_AVX512));
    CU_ASSERT(!p2__cpu_usable(-1) && !p2__cpu_usable(P2_LEVELS));
    CU_ASSERT_PTR_NULL(p2__cpu_name(P2_LEVELS));
    /* P2_KERNELS picks the highest usable level that has a table */
    static const int t0 = 0, t1 = 1, t2 = 2;
    const int *const all[P2_LEVELS] = {&t0, &t1, &t2}, *const low[P2_LEVELS] = {&t0, &t1, NULL};
    int best = p2__cpu_usable(2) ? 2 : p2__cpu_usable(1) ? 1 : 0;
    CU_ASSERT_EQUAL(*P2_KERNELS(all), best);
    CU_ASSERT_EQUAL(*P2_KERNELS(low), best > 1 ? 1 : best);
}

static CU_TestInfo tests[] = {
    {"the levels: base always, a chain, P2GEOM_DISABLE obeyed", test_levels},
    {"every level past the streaming size, every alignment, in place", test_streamed},
    {"the sign counts of orient = the lane rule", test_orient_counts},
    {"every level's map = the lane rule, bit for bit", test_kernels_agree},
    {"every level's finiteness check, every position", test_finite_check},
    {"every level's (n, 3) map = the lane rule, bit for bit, in place", test_homogeneous_kernels},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_map_kernels = {"map_kernels", NULL, NULL, NULL, NULL, tests};
