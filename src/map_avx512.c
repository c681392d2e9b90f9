/*
 * map_avx512.c — the batch maps' kernels of the AVX-512 level
 * (map_kernels.h; compiled with the AVX-512 flags of src/meson.build,
 * reached only through the dispatch of cpu.h).  Each lane does the
 * operations of the scalar rule it cites.
 */
#include <stdint.h>
#include <string.h>
#include <immintrin.h>

#include "map_kernels.h"

/* p2__finite_lane over an array: s = (k a) 0 + s, NaN for good once some
 * k a is not finite; one branch every block of 1024 values */
static int all_finite(const double *a, size_t m, double k)
{
    const __m512d zero = _mm512_setzero_pd(), kv = _mm512_set1_pd(k);
    size_t i = 0;
    while (i + 32 <= m) {
        __m512d s0 = zero, s1 = zero, s2 = zero, s3 = zero;
        size_t end = m - i > 1024 ? i + 1024 : m;
        for (; i + 32 <= end; i += 32) {
            s0 = _mm512_fmadd_pd(_mm512_mul_pd(_mm512_loadu_pd(a + i), kv), zero, s0);
            s1 = _mm512_fmadd_pd(_mm512_mul_pd(_mm512_loadu_pd(a + i + 8), kv), zero, s1);
            s2 = _mm512_fmadd_pd(_mm512_mul_pd(_mm512_loadu_pd(a + i + 16), kv), zero, s2);
            s3 = _mm512_fmadd_pd(_mm512_mul_pd(_mm512_loadu_pd(a + i + 24), kv), zero, s3);
        }
        __m512d s = _mm512_add_pd(_mm512_add_pd(s0, s1), _mm512_add_pd(s2, s3));
        if (_mm512_cmp_pd_mask(s, s, _CMP_UNORD_Q))
            return 0;
    }
    return p2__finite_loop(a + i, m - i, k);
}

/* p2__map_xy_lane, eight points a step: unpacking (x0 y0 .. x3 y3) and
 * (x4 y4 .. x7 y7) within 128-bit lanes gives x = (x0 x4 x1 x5 x2 x6 x3 x7);
 * stream: streaming stores (out 64-byte aligned) */
P2_INLINE size_t map_xy_run(double *out, unsigned char *flag, const double *h, size_t n,
                            const double *xy, double tol, const int stream)
{
    const __m512d h0 = _mm512_set1_pd(h[0]), h1 = _mm512_set1_pd(h[1]), h2 = _mm512_set1_pd(h[2]);
    const __m512d h3 = _mm512_set1_pd(h[3]), h4 = _mm512_set1_pd(h[4]), h5 = _mm512_set1_pd(h[5]);
    const __m512d h6 = _mm512_set1_pd(h[6]), h7 = _mm512_set1_pd(h[7]), h8 = _mm512_set1_pd(h[8]);
    const __m512d vtol = _mm512_set1_pd(tol), one = _mm512_set1_pd(1.0);
    const __m512d big = _mm512_set1_pd(DBL_MAX), nan = _mm512_set1_pd(NAN);
    size_t count = 0, i = 0;
    for (; i + 8 <= n; i += 8) {
        __m512d pa = _mm512_loadu_pd(xy + 2 * i), pb = _mm512_loadu_pd(xy + 2 * i + 8);
        __m512d x = _mm512_unpacklo_pd(pa, pb), y = _mm512_unpackhi_pd(pa, pb);
        __m512d u = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(h0, x), _mm512_mul_pd(h1, y)), h2);
        __m512d v = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(h3, x), _mm512_mul_pd(h4, y)), h5);
        __m512d w = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(h6, x), _mm512_mul_pd(h7, y)), h8);
        __m512d r = _mm512_div_pd(one, w);
        __m512d ox = _mm512_mul_pd(u, r), oy = _mm512_mul_pd(v, r);
        __m512d m = _mm512_max_pd(_mm512_abs_pd(u), _mm512_abs_pd(v));
        __mmask8 ideal = _mm512_cmp_pd_mask(_mm512_abs_pd(w), _mm512_mul_pd(vtol, m), _CMP_NGT_UQ)
                       | _mm512_cmp_pd_mask(_mm512_abs_pd(ox), big, _CMP_NLE_UQ)
                       | _mm512_cmp_pd_mask(_mm512_abs_pd(oy), big, _CMP_NLE_UQ);
        ox = _mm512_mask_mov_pd(ox, ideal, nan);
        oy = _mm512_mask_mov_pd(oy, ideal, nan);
        __m512d e = _mm512_add_pd(_mm512_sub_pd(x, x), _mm512_sub_pd(y, y));
        unsigned nf = _mm512_cmp_pd_mask(e, e, _CMP_UNORD_Q); /* 2: not finite */
        if (stream) {
            _mm512_stream_pd(out + 2 * i, _mm512_unpacklo_pd(ox, oy));
            _mm512_stream_pd(out + 2 * i + 8, _mm512_unpackhi_pd(ox, oy));
        } else {
            _mm512_storeu_pd(out + 2 * i, _mm512_unpacklo_pd(ox, oy));
            _mm512_storeu_pd(out + 2 * i + 8, _mm512_unpackhi_pd(ox, oy));
        }
        unsigned bits = ideal; /* lane 2k holds point k, lane 2k + 1 point k + 4 */
        if (flag) {
            unsigned in_order = _pext_u32(bits, 0x55) | (_pext_u32(bits, 0xAA) << 4);
            unsigned nf_order = _pext_u32(nf, 0x55) | (_pext_u32(nf, 0xAA) << 4);
            uint64_t bytes = _pdep_u64(in_order, 0x0101010101010101ull)
                           + _pdep_u64(nf_order, 0x0101010101010101ull);
            memcpy(flag + i, &bytes, 8);
        }
        count += (size_t)__builtin_popcount(bits);
    }
    return count + p2__map_xy_loop(out + 2 * i, flag ? flag + i : NULL, h, n - i, xy + 2 * i, tol);
}

/* the points before out + 2 i is 64-byte aligned, by the lane rule, then
 * the rest with streaming stores (P2_MAP_STREAM_BYTES) */
static size_t map_xy(double *out, unsigned char *flag, const double *h, size_t n,
                     const double *xy, double tol)
{
    if (n < P2_MAP_STREAM_BYTES / 16 || ((uintptr_t)out & 15) != 0)
        return map_xy_run(out, flag, h, n, xy, tol, 0);
    size_t head = ((64 - ((uintptr_t)out & 63)) & 63) / 16;
    size_t count = p2__map_xy_loop(out, flag, h, head, xy, tol);
    count += map_xy_run(out + 2 * head, flag ? flag + head : NULL, h, n - head, xy + 2 * head,
                        tol, 1);
    _mm_sfence(); /* the streamed lines in order before the caller's stores */
    return count;
}

/*
 * p2__map_xyw_lane on (n, 3) rows, eight points (24 doubles, three vectors
 * a, b, c) a step: lane l of output vector j is coordinate k = (8j + l)
 * mod 3 of point (8j + l) / 3, so it needs that point's x, y, w (gathered
 * by permutes) and row k of H (constant vectors).
 */
P2_INLINE void map_xyw_run(double *out, const double *h, size_t n, const double *p,
                           const int stream)
{
    static const int64_t ix[3][8] = {{0, 0, 0, 3, 3, 3, 6, 6},    /* a */
                                     {6, 9, 9, 9, 12, 12, 12, 15}, /* a:b */
                                     {7, 7, 10, 10, 10, 13, 13, 13}}; /* b:c */
    static const int64_t iy[3][8] = {{1, 1, 1, 4, 4, 4, 7, 7},    /* a */
                                     {0, 2, 2, 2, 5, 5, 5, 8},    /* b:c, lane 0 from a */
                                     {0, 0, 3, 3, 3, 6, 6, 6}};   /* c */
    static const int64_t iw[3][8] = {{2, 2, 2, 5, 5, 5, 8, 8},    /* a:b */
                                     {0, 3, 3, 3, 6, 6, 6, 9},    /* b:c */
                                     {1, 1, 4, 4, 4, 7, 7, 7}};   /* c */
    double lane[3][3][8];
    for (int j = 0; j < 3; j++)
        for (int col = 0; col < 3; col++)
            for (int l = 0; l < 8; l++)
                lane[j][col][l] = h[3 * ((8 * j + l) % 3) + col];
    const __m512d c00 = _mm512_loadu_pd(lane[0][0]), c01 = _mm512_loadu_pd(lane[0][1]);
    const __m512d c02 = _mm512_loadu_pd(lane[0][2]), c10 = _mm512_loadu_pd(lane[1][0]);
    const __m512d c11 = _mm512_loadu_pd(lane[1][1]), c12 = _mm512_loadu_pd(lane[1][2]);
    const __m512d c20 = _mm512_loadu_pd(lane[2][0]), c21 = _mm512_loadu_pd(lane[2][1]);
    const __m512d c22 = _mm512_loadu_pd(lane[2][2]);
    const __m512i x0 = _mm512_loadu_si512((const void *)ix[0]);
    const __m512i x1 = _mm512_loadu_si512((const void *)ix[1]);
    const __m512i x2 = _mm512_loadu_si512((const void *)ix[2]);
    const __m512i y0 = _mm512_loadu_si512((const void *)iy[0]);
    const __m512i y1 = _mm512_loadu_si512((const void *)iy[1]);
    const __m512i y2 = _mm512_loadu_si512((const void *)iy[2]);
    const __m512i w0 = _mm512_loadu_si512((const void *)iw[0]);
    const __m512i w1 = _mm512_loadu_si512((const void *)iw[1]);
    const __m512i w2 = _mm512_loadu_si512((const void *)iw[2]);
    const __m512i seven = _mm512_set1_epi64(7);
    size_t i = 0;
#define P2_ROW3(c0, c1, c2, x, y, w) \
    _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(c0, x), _mm512_mul_pd(c1, y)), _mm512_mul_pd(c2, w))
    for (; i + 8 <= n; i += 8) {
        const double *q = p + 3 * i;
        __m512d a = _mm512_loadu_pd(q), b = _mm512_loadu_pd(q + 8), c = _mm512_loadu_pd(q + 16);
        __m512d r0 = P2_ROW3(c00, c01, c02, _mm512_permutexvar_pd(x0, a),
                             _mm512_permutexvar_pd(y0, a), _mm512_permutex2var_pd(a, w0, b));
        __m512d yb = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(b, y1, c), 1, seven, a);
        __m512d r1 = P2_ROW3(c10, c11, c12, _mm512_permutex2var_pd(a, x1, b), yb,
                             _mm512_permutex2var_pd(b, w1, c));
        __m512d r2 = P2_ROW3(c20, c21, c22, _mm512_permutex2var_pd(b, x2, c),
                             _mm512_permutexvar_pd(y2, c), _mm512_permutexvar_pd(w2, c));
        if (stream) {
            _mm512_stream_pd(out + 3 * i, r0);
            _mm512_stream_pd(out + 3 * i + 8, r1);
            _mm512_stream_pd(out + 3 * i + 16, r2);
        } else {
            _mm512_storeu_pd(out + 3 * i, r0);
            _mm512_storeu_pd(out + 3 * i + 8, r1);
            _mm512_storeu_pd(out + 3 * i + 16, r2);
        }
    }
#undef P2_ROW3
    p2__map_xyw_loop(out + 3 * i, h, n - i, p + 3 * i);
}

/* the rows before out + 3 i is 64-byte aligned (at most 7: 24 bytes a row),
 * then the rest with streaming stores (P2_MAP_STREAM_BYTES) */
static void map_xyw(double *out, const double *h, size_t n, const double *p)
{
    if (n < P2_MAP_STREAM_BYTES / 24 || ((uintptr_t)out & 7) != 0) {
        map_xyw_run(out, h, n, p, 0);
        return;
    }
    size_t head = 0;
    while (((uintptr_t)(out + 3 * head) & 63) != 0)
        head++;
    p2__map_xyw_loop(out, h, head, p);
    map_xyw_run(out + 3 * head, h, n - head, p + 3 * head, 1);
    _mm_sfence();
}

const p2__map_kernels p2__map_kernels_avx512 = {map_xy, map_xyw, all_finite};
