/*
 * test_warp_simd.c — the vector paths of p2_warp against the portable
 * ones (src/warp_internal.h: p2__warp_run with the AVX2 level's kernels
 * and with the base level's, the lane rule), linked
 * against the static archive.  The vector coordinates do the portable
 * loop's operations in lanes and the vector samplers bilinear_pixel's and
 * cubic_combine's in the same order, with no fused multiply-add, so the
 * two must agree bit for bit: for every sample type, channel count,
 * interpolation and border, on noise (every tap matters), under a map that
 * puts the source's edges, a corner and the horizon inside the output (so
 * that the vector groups mix inside and outside lanes), at an odd stride.
 * Where the AVX2 level is not usable (not built, not on this processor, or
 * taken away by P2GEOM_DISABLE) the tests say SKIPPED and assert nothing.
 */
#include <stdlib.h>
#include <string.h>
#include <CUnit/Basic.h>

#include "testutil.h"
#include "../src/cpu.h"
#include "../src/warp_internal.h"

/* The AVX2 level's kernels, or NULL, reported (once) as a skip. */
static const p2__warp_kernels *vector_level(void)
{
    static int reported;
    const p2__warp_kernels *k = p2__warp_kernels_at(P2_LEVEL_AVX2);
    if (!k && !reported)
        printf("\n  SKIPPED: level %s (not built, not on this processor, or in "
               "P2GEOM_DISABLE): the vector warp is not compared\n", p2__cpu_name(P2_LEVEL_AVX2));
    reported = 1;
    return k;
}

enum { SW = 83, SH = 61, DW = 97, DH = 71, PAD = 5 };

static size_t sample_size(int type)
{
    return type == P2_SAMPLE_U8 ? 1 : type == P2_SAMPLE_U16 ? 2 : 4;
}

#define LEVELS                                                                  \
    const p2__warp_kernels *vec = vector_level(), *base = p2__warp_kernels_at(P2_LEVEL_BASE); \
    CU_ASSERT_PTR_NOT_NULL_FATAL(base);                                         \
    if (!vec)                                                                   \
        return

/* noise over the sample type's whole range (f32: [-1, 2]) */
static void fill_noise(unsigned char *p, size_t n, int type, t_rng *r)
{
    for (size_t k = 0; k < n; k++) {
        double u = t_uniform(r, 0, 1);
        if (type == P2_SAMPLE_U8) {
            p[k] = (unsigned char)(u * 255.999);
        } else if (type == P2_SAMPLE_U16) {
            uint16_t s = (uint16_t)(u * 65535.999);
            memcpy(p + 2 * k, &s, 2);
        } else {
            float f = (float)(3 * u - 1);
            memcpy(p + 4 * k, &f, 4);
        }
    }
}

/* a rotation with perspective whose horizon crosses the output, and a
 * near-identity that keeps most groups inside */
static const p2_mat3 maps[2] = {
    {{{0.8, -0.35, 30.5}, {0.3, 0.9, -8.25}, {2.5e-3, -1.5e-3, 1.0}}},
    {{{1.03, 0.02, -3.3}, {-0.01, 0.98, 2.7}, {1e-4, 5e-5, 1.0}}},
};

static void test_vector_equals_portable(void)
{
    LEVELS;
    t_rng r = {1017};
    const int types[3] = {P2_SAMPLE_U8, P2_SAMPLE_U16, P2_SAMPLE_F32};
    int cases = 0, differ = 0;
    for (int ti = 0; ti < 3; ti++)
        for (int C = 1; C <= 4; C++) {
            const int type = types[ti];
            const size_t px = sample_size(type) * (size_t)C;
            const size_t sstride = (SW + PAD) * px, dstride = (DW + PAD) * px;
            unsigned char *src = malloc(sstride * SH);
            unsigned char *a = malloc(dstride * DH), *b = malloc(dstride * DH);
            CU_ASSERT_PTR_NOT_NULL_FATAL(src);
            CU_ASSERT_PTR_NOT_NULL_FATAL(a);
            CU_ASSERT_PTR_NOT_NULL_FATAL(b);
            fill_noise(src, sstride * SH / sample_size(type), type, &r);
            p2_image si = {SW, SH, sstride, C, type, src};
            p2_image ai = {DW, DH, dstride, C, type, a}, bi = {DW, DH, dstride, C, type, b};
            for (int m = 0; m < 2; m++)
                for (int interp = P2_INTERP_NEAREST; interp <= P2_INTERP_BICUBIC; interp++)
                    for (int border = P2_BORDER_CONSTANT; border <= P2_BORDER_WRAP; border++) {
                        const int f32 = type == P2_SAMPLE_F32;
                        const p2_warp_options o = {
                            .size = sizeof o, .interpolation = interp, .border = border,
                            .fill = {f32 ? 0 : 17, f32 ? 0.25 : 34, f32 ? 0.5 : 51, f32 ? 0.75 : 68}};
                        /* the same bytes under both, padding included:
                         * transparent leaves them */
                        fill_noise(a, dstride * DH / sample_size(type), type, &r);
                        memcpy(b, a, dstride * DH);
                        CU_ASSERT_EQUAL_FATAL(p2__warp_run(&ai, &si, &maps[m], &o, vec), P2_OK);
                        CU_ASSERT_EQUAL_FATAL(p2__warp_run(&bi, &si, &maps[m], &o, base), P2_OK);
                        cases++;
                        if (memcmp(a, b, dstride * DH) != 0) {
                            differ++;
                            fprintf(stderr, "vector != portable: type %d, %d channels, interp %d, border %d, map %d\n",
                                    type, C, interp, border, m);
                        }
                    }
            free(src);
            free(a);
            free(b);
        }
    CU_ASSERT_EQUAL(cases, 3 * 4 * 2 * 3 * 6);
    CU_ASSERT_EQUAL(differ, 0);
}

/* Small and narrow sources with no padding, each in a buffer of exactly
 * (h - 1) stride + w px bytes (under the address sanitizer a read past
 * the last pixel of the last row is a failure), under a stretch that puts
 * every column and row of the source, its right and bottom edges and
 * their last interior taps under vector groups that are otherwise
 * inside, and a shift by less than a pixel that keeps whole groups inside
 * up to the last column: the vector samplers' loads, as wide as 16 bytes,
 * must stay in the row, and their pixels must be the portable ones. */
static void test_vector_edges(void)
{
    LEVELS;
    t_rng r = {2029};
    const int types[3] = {P2_SAMPLE_U8, P2_SAMPLE_U16, P2_SAMPLE_F32};
    const int widths[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 13, 17, 40};
    const int heights[] = {1, 2, 3, 4, 5, 9};
    enum { EW = 45, EH = 13 };
    int cases = 0, differ = 0;
    for (int ti = 0; ti < 3; ti++)
        for (int C = 1; C <= 4; C++)
            for (size_t wi = 0; wi < sizeof widths / sizeof widths[0]; wi++)
                for (size_t hi = 0; hi < sizeof heights / sizeof heights[0]; hi++) {
                    const int type = types[ti], sw = widths[wi], sh = heights[hi];
                    const size_t px = sample_size(type) * (size_t)C, row = (size_t)sw * px;
                    const size_t dstride = EW * px;
                    unsigned char *src = malloc(row * (size_t)sh);
                    unsigned char *a = malloc(dstride * EH), *b = malloc(dstride * EH);
                    CU_ASSERT_PTR_NOT_NULL_FATAL(src);
                    CU_ASSERT_PTR_NOT_NULL_FATAL(a);
                    CU_ASSERT_PTR_NOT_NULL_FATAL(b);
                    fill_noise(src, row * (size_t)sh / sample_size(type), type, &r);
                    p2_image si = {(size_t)sw, (size_t)sh, row, C, type, src};
                    p2_image ai = {EW, EH, dstride, C, type, a}, bi = {EW, EH, dstride, C, type, b};
                    /* src -> dst: the source stretched over the output
                     * with a margin, and a shift by (0.3, 0.45) */
                    const p2_mat3 hs[2] = {
                        {{{(EW - 3.0) / sw, 0.01, 1.3}, {-0.01, (EH - 2.0) / sh, 0.9}, {0, 0, 1}}},
                        {{{1, 0, -0.3}, {0, 1, -0.45}, {0, 0, 1}}},
                    };
                    for (int m = 0; m < 2; m++)
                        for (int interp = P2_INTERP_NEAREST; interp <= P2_INTERP_BICUBIC; interp++)
                            for (int border = P2_BORDER_CONSTANT; border <= P2_BORDER_WRAP; border++) {
                                const p2_warp_options o = {
                                    .size = sizeof o, .interpolation = interp, .border = border,
                                    .fill = {7, 8, 9, 10}};
                                fill_noise(a, dstride * EH / sample_size(type), type, &r);
                                memcpy(b, a, dstride * EH);
                                CU_ASSERT_EQUAL_FATAL(p2__warp_run(&ai, &si, &hs[m], &o, vec), P2_OK);
                                CU_ASSERT_EQUAL_FATAL(p2__warp_run(&bi, &si, &hs[m], &o, base), P2_OK);
                                cases++;
                                if (memcmp(a, b, dstride * EH) != 0) {
                                    differ++;
                                    fprintf(stderr, "vector != portable: type %d, %d channels, %dx%d source, "
                                            "interp %d, border %d, map %d\n", type, C, sw, sh, interp, border, m);
                                }
                            }
                    free(src);
                    free(a);
                    free(b);
                }
    CU_ASSERT_EQUAL(cases, 3 * 4 * 13 * 6 * 2 * 3 * 6);
    CU_ASSERT_EQUAL(differ, 0);
}

/* Destinations several chunks wide and many blocks of the coordinate
 * stage long, under maps whose rows run into, across and out of the source
 * (a mild perspective like the benchmark's, one whose horizon crosses the
 * output, a zoom, and a mirror whose taps run right to left): the vector
 * coordinates' blocks with no clamp, the blocks marked behind and the
 * samplers' windows of one-byte pixels, each next to the general path,
 * must give the portable pixels bit for bit. */
static void test_vector_wide(void)
{
    LEVELS;
    t_rng r = {3049};
    const int types[3] = {P2_SAMPLE_U8, P2_SAMPLE_U16, P2_SAMPLE_F32};
    enum { WSW = 301, WSH = 203, WDW = 700, WDH = 23 };
    const p2_mat3 hs[4] = {
        {{{0.93, 0.08, 40.0}, {-0.05, 0.97, -60.0}, {4e-5, 6e-5, 1.0}}},
        {{{0.8, -0.35, 30.5}, {0.3, 0.9, -8.25}, {1.5e-3, -1.5e-3, 1.0}}},
        {{{3.7, 0.1, -250.0}, {-0.2, 3.1, -300.0}, {0, 0, 1.0}}},
        {{{-1.02, 0.01, 500.0}, {0.03, 0.99, -80.0}, {-2e-5, 1e-5, 1.0}}},
    };
    int cases = 0, differ = 0;
    for (int ti = 0; ti < 3; ti++)
        for (int C = 1; C <= 4; C++) {
            const int type = types[ti];
            const size_t px = sample_size(type) * (size_t)C, row = WSW * px;
            const size_t dstride = WDW * px;
            unsigned char *src = malloc(row * WSH);
            unsigned char *a = malloc(dstride * WDH), *b = malloc(dstride * WDH);
            CU_ASSERT_PTR_NOT_NULL_FATAL(src);
            CU_ASSERT_PTR_NOT_NULL_FATAL(a);
            CU_ASSERT_PTR_NOT_NULL_FATAL(b);
            fill_noise(src, row * WSH / sample_size(type), type, &r);
            p2_image si = {WSW, WSH, row, C, type, src};
            p2_image ai = {WDW, WDH, dstride, C, type, a}, bi = {WDW, WDH, dstride, C, type, b};
            for (int m = 0; m < 4; m++)
                for (int interp = P2_INTERP_NEAREST; interp <= P2_INTERP_BICUBIC; interp++)
                    for (int border = P2_BORDER_CONSTANT; border <= P2_BORDER_TRANSPARENT; border++) {
                        const p2_warp_options o = {
                            .size = sizeof o, .interpolation = interp, .border = border,
                            .fill = {3, 4, 5, 6}};
                        fill_noise(a, dstride * WDH / sample_size(type), type, &r);
                        memcpy(b, a, dstride * WDH);
                        CU_ASSERT_EQUAL_FATAL(p2__warp_run(&ai, &si, &hs[m], &o, vec), P2_OK);
                        CU_ASSERT_EQUAL_FATAL(p2__warp_run(&bi, &si, &hs[m], &o, base), P2_OK);
                        cases++;
                        if (memcmp(a, b, dstride * WDH) != 0) {
                            differ++;
                            fprintf(stderr, "vector != portable: type %d, %d channels, interp %d, "
                                    "border %d, wide map %d\n", type, C, interp, border, m);
                        }
                    }
            free(src);
            free(a);
            free(b);
        }
    CU_ASSERT_EQUAL(cases, 3 * 4 * 4 * 3 * 3);
    CU_ASSERT_EQUAL(differ, 0);
}

/* whether a pixel with these portable taps has no tap in a sw x sh source
 * (or is behind): what lets the vector coordinates mark it behind */
static int no_tap_inside(const p2__warp_taps *t, int i, int interp, int32_t sw, int32_t sh)
{
    const int K = interp == P2_INTERP_BICUBIC ? 4 : interp == P2_INTERP_BILINEAR ? 2 : 1;
    const int32_t x0 = t->ix[i] - (K == 4), y0 = t->iy[i] - (K == 4);
    return t->ix[i] == P2_WARP_BEHIND || x0 >= sw || y0 >= sh || x0 + K <= 0 || y0 + K <= 0;
}

/* The coordinate stage alone, vector against portable, on random maps and
 * chunks whose preimages cross the source's edges, the clamp's bounds and
 * the horizon at random places, for every n: the same taps (and weights),
 * but where a border that does not replicate lets the vector path mark a
 * pixel with no tap in the source behind, and behind a pixel's other taps
 * (which no sampler reads). */
static void test_vector_coords(void)
{
    LEVELS;
    t_rng r = {4051};
    static p2__warp_taps ta, tb;
    const int32_t sw = 211, sh = 157;
    int cases = 0, differ = 0, marked = 0;
    for (int trial = 0; trial < 3000; trial++) {
        double g[9];
        double s = t_uniform(&r, 0.2, 3.0) * (t_uniform(&r, 0, 1) < 0.2 ? -1 : 1);
        g[0] = s;
        g[1] = t_uniform(&r, -0.4, 0.4);
        g[2] = t_uniform(&r, -400, 300);
        g[3] = t_uniform(&r, -0.4, 0.4);
        g[4] = t_uniform(&r, 0.2, 3.0);
        g[5] = t_uniform(&r, -300, 200);
        double p = trial % 3 == 0 ? 0.0 : trial % 3 == 1 ? 2e-4 : 4e-3;
        g[6] = t_uniform(&r, -p, p);
        g[7] = t_uniform(&r, -p, p);
        g[8] = 1.0;
        const double x0 = 256.0 * (double)(int)t_uniform(&r, 0, 4), y = (double)(int)t_uniform(&r, 0, 300);
        const int n = 1 + (int)t_uniform(&r, 0, P2_WARP_CHUNK - 0.001);
        const int interp = P2_INTERP_NEAREST + trial % 3;
        const int border = P2_BORDER_CONSTANT + (trial / 3) % 6;
        memset(&ta, 0, sizeof ta);
        memset(&tb, 0, sizeof tb);
        p2__warp_coords(&ta, vec, g, x0, y, sw, sh, interp, border, n);
        p2__warp_coords(&tb, base, g, x0, y, sw, sh, interp, border, n);
        cases++;
        int bad = 0;
        for (int i = 0; i < n; i++) {
            int same = ta.ix[i] == tb.ix[i] && ta.iy[i] == tb.iy[i]
                    && memcmp(&ta.fx[i], &tb.fx[i], sizeof(float)) == 0
                    && memcmp(&ta.fy[i], &tb.fy[i], sizeof(float)) == 0;
            for (int k = 0; k < 4 && interp == P2_INTERP_BICUBIC; k++)
                same = same && memcmp(&ta.wx[k][i], &tb.wx[k][i], sizeof(float)) == 0
                            && memcmp(&ta.wy[k][i], &tb.wy[k][i], sizeof(float)) == 0;
            if (!same && ta.ix[i] == P2_WARP_BEHIND && tb.ix[i] == P2_WARP_BEHIND)
                continue; /* behind: the samplers read no other tap */
            if (!same && ta.ix[i] == P2_WARP_BEHIND
                && (border == P2_BORDER_CONSTANT || border == P2_BORDER_TRANSPARENT)
                && no_tap_inside(&tb, i, interp, sw, sh)) {
                marked++;
                continue;
            }
            bad += !same;
        }
        if (bad) {
            differ++;
            if (differ < 5)
                fprintf(stderr, "vector coords != portable: trial %d, interp %d, border %d, n %d: %d pixels\n",
                        trial, interp, border, n, bad);
        }
    }
    CU_ASSERT_EQUAL(cases, 3000);
    CU_ASSERT_EQUAL(differ, 0);
    CU_ASSERT(marked > 0); /* the case was met */
}

static CU_TestInfo tests[] = {
    {"vector samplers and coordinates = the portable ones, bit for bit", test_vector_equals_portable},
    {"vector samplers at the edges of small unpadded sources, bit for bit", test_vector_edges},
    {"vector samplers and coordinates on wide outputs, bit for bit", test_vector_wide},
    {"vector coordinates = the portable ones, tap for tap", test_vector_coords},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_warp_simd = {"warp_simd", NULL, NULL, NULL, NULL, tests};
