/*
 * warp_avx2.c — the AVX2 level of p2_warp (src/cpu.h; compiled with -mavx2
 * -mfma and -ffp-contract=off, reached only through p2__warp_kernels_avx2):
 *
 *   - the samplers: eight pixels a step through one group driver
 *     (sample_avx2), which sorts each group of eight into the interior (the
 *     group kernel's arithmetic), the far outside (the constant border's
 *     fill, eight at once) and the rest (the lane rule, warp_pixel.h's
 *     scalar template, lane by lane).  The taps are fetched with plain
 *     loads of 64 or 128 bits (not gathers: microcoded on some CPUs, and
 *     slow where a mitigation serialises them) and put in lanes by
 *     shuffles; each kernel does the lane rule's operations in its order
 *     (no fused multiply-add), so that the pixels are the portable ones bit
 *     for bit (tests/test_warp_simd.c);
 *   - the coordinates: warp_coords.c's loop in lanes, with the blocks it
 *     may leave out found from their two ends; the cubic weights, the lane
 *     rule p2__cubic_weights compiled for AVX2.
 */
#include <immintrin.h>
#include <math.h>
#include <string.h>

#include "warp_pixel.h"

/* the loops over channels, taps and tap rows unrolled, so that the vectors
 * stay in registers (GCC does not peel them at -O2) */
#define P2_UNROLL _Pragma("GCC unroll 4")

/* the lanes whose tap origin (ix, iy) lies outside [0, xmax] x [0, ymax]:
 * those go to the scalar path */
P2_INLINE __m256i outside_avx2(__m256i ix, __m256i iy, __m256i xmax, __m256i ymax)
{
    const __m256i zero = _mm256_setzero_si256();
    return _mm256_or_si256(_mm256_or_si256(_mm256_cmpgt_epi32(zero, ix),
                                           _mm256_cmpgt_epi32(ix, xmax)),
                           _mm256_or_si256(_mm256_cmpgt_epi32(zero, iy),
                                           _mm256_cmpgt_epi32(iy, ymax)));
}

/* The lanes of bad as a bit mask; those lanes' tap origins set to (0, 0),
 * inside whenever some lane is, so that the loads of all eight read the
 * source (the scalar path then overwrites the lanes outside); 0xff for
 * the scalar path on all eight. */
P2_INLINE int lanes_avx2(__m256i *ix, __m256i *iy, __m256i bad, const p2__warp_job *j)
{
    int m = _mm256_movemask_ps(_mm256_castsi256_ps(bad));
    /* a transparent pixel may keep its bytes, which the vector store would
     * have lost: such a group goes to the scalar path whole */
    if (m != 0 && j->border == P2_BORDER_TRANSPARENT)
        return 0xff;
    if (m != 0 && m != 0xff) {
        *ix = _mm256_andnot_si256(bad, *ix);
        *iy = _mm256_andnot_si256(bad, *iy);
    }
    return m;
}

/* The lanes of group i set in m through the lane rule, the scalar template
 * (m = 0xff: the whole group), over whatever the vector store wrote there. */
P2_INLINE void scalar_lanes(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t,
                            int i, int m, const frame *f, int type, int C, int interp)
{
    const size_t px = (size_t)C * sample_size(type);
    for (; m; m &= m - 1) {
        int k = i + __builtin_ctz((unsigned)m);
        one(o + (size_t)k * px, j, t, k, f, type, C, interp);
    }
}

/* eight copies of the constant border's pixel, px <= 4 bytes */
P2_INLINE void fill8_of(unsigned char fill8[32], const frame *f, size_t px)
{
    for (int k = 0; k < 8; k++)
        memcpy(fill8 + (size_t)k * px, f->fill, px);
}

/* A group none of whose pixels has a tap in the source (x0, y0: their
 * first taps, of K x K): under a constant border the fill, one()'s memcpy,
 * eight pixels at once (fill8: fill8_of); under a transparent one nothing,
 * as p2__warp_border_pixel leaves such a pixel.  0 (and nothing written)
 * when some pixel has a tap inside, or the border replicates. */
P2_INLINE int far_avx2(unsigned char *o, __m256i x0, __m256i y0, const p2__warp_job *j,
                           const unsigned char fill8[32], const int K, const size_t px)
{
    if (j->border != P2_BORDER_CONSTANT && j->border != P2_BORDER_TRANSPARENT)
        return 0;
    /* x0 >= w, y0 >= h, x0 + K <= 0 or y0 + K <= 0 (behind: x0 far below 0) */
    const __m256i lo = _mm256_set1_epi32(1 - K);
    __m256i far = _mm256_or_si256(
        _mm256_or_si256(_mm256_cmpgt_epi32(x0, _mm256_set1_epi32(j->sw - 1)),
                        _mm256_cmpgt_epi32(y0, _mm256_set1_epi32(j->sh - 1))),
        _mm256_or_si256(_mm256_cmpgt_epi32(lo, x0), _mm256_cmpgt_epi32(lo, y0)));
    if (_mm256_movemask_ps(_mm256_castsi256_ps(far)) != 0xff)
        return 0;
    if (j->border == P2_BORDER_CONSTANT)
        memcpy(o, fill8, 8 * px);
    return 1;
}

/* The eight pixels of w (pixel k in dword k, its C bytes the low ones) to
 * o[0 .. 8 C): for one or two channels the low bytes packed, for three the
 * 3-byte groups packed a 128-bit half at a time (12 + 12 bytes, never past
 * o + 24), for four the dwords as they are. */
P2_INLINE void store8_u8_avx2(unsigned char *o, __m256i w, const int C)
{
    if (C == 4) {
        _mm256_storeu_si256((__m256i *)(void *)o, w);
        return;
    }
    const __m256i pick = C == 1
        ? _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                           0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1)
        : C == 2
        ? _mm256_setr_epi8(0, 1, 4, 5, 8, 9, 12, 13, -1, -1, -1, -1, -1, -1, -1, -1,
                           0, 1, 4, 5, 8, 9, 12, 13, -1, -1, -1, -1, -1, -1, -1, -1)
        : _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1,
                           0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
    __m256i b = _mm256_shuffle_epi8(w, pick);
    __m128i lo = _mm256_castsi256_si128(b), hi = _mm256_extracti128_si256(b, 1);
    if (C == 1) {
        _mm_storel_epi64((__m128i *)(void *)o, _mm_unpacklo_epi32(lo, hi));
        return;
    }
    if (C == 2) {
        _mm_storeu_si128((__m128i *)(void *)o, _mm_unpacklo_epi64(lo, hi));
        return;
    }
    /* the low half's 16-byte store spills 4 bytes that the high half's
     * bytes then overwrite */
    _mm_storeu_si128((__m128i *)(void *)o, lo);
    _mm_storel_epi64((__m128i *)(void *)(o + 12), hi);
    int32_t last = _mm_extract_epi32(hi, 2);
    memcpy(o + 20, &last, 4);
}

/* the pshufb masks that move byte 4 k + b of each 128-bit half into byte
 * 4 k, zeros above it (b = 0..3) */
P2_INLINE void byte_picks_avx2(__m256i pick[4])
{
    const __m256i base = _mm256_setr_epi32(
        (int)0x80808000, (int)0x80808004, (int)0x80808008, (int)0x8080800C,
        (int)0x80808000, (int)0x80808004, (int)0x80808008, (int)0x8080800C);
    for (int b = 0; b < 4; b++)
        pick[b] = _mm256_add_epi32(base, _mm256_set1_epi32(b));
}

/* The channel values v[0 .. C) of eight pixels rounded to nearest and
 * saturated as store() does, packed and stored (store8_u8_avx2). */
P2_INLINE void store8_u8_ps_avx2(unsigned char *o, const __m256 v[4], const int C)
{
    const __m256 half = _mm256_set1_ps(0.5f), top = _mm256_set1_ps(255.0f);
    __m256i w = _mm256_setzero_si256();
    P2_UNROLL
    for (int c = 0; c < C; c++) {
        __m256 s = _mm256_min_ps(_mm256_max_ps(v[c], _mm256_setzero_ps()), top);
        __m256i q = _mm256_cvttps_epi32(_mm256_add_ps(s, half));
        w = _mm256_or_si256(w, _mm256_slli_epi32(q, 8 * c));
    }
    store8_u8_avx2(o, w, C);
}

/* byte b of every dword of g, zero-extended, as floats (pick: byte_picks_avx2) */
P2_INLINE __m256 byte_ps_avx2(__m256i g, const __m256i pick[4], int b)
{
    return _mm256_cvtepi32_ps(_mm256_shuffle_epi8(g, pick[b]));
}

/* the 64-bit words at b + off[k0], b + off[k1] (low half) and b + off[k2],
 * b + off[k3] (high half) */
P2_INLINE __m256i load_q4_avx2(const unsigned char *b, const int32_t *off, int k0, int k1,
                                   int k2, int k3)
{
    __m128i lo = _mm_loadl_epi64((const __m128i *)(const void *)(b + off[k0]));
    __m128i hi = _mm_loadl_epi64((const __m128i *)(const void *)(b + off[k2]));
    lo = _mm_castpd_si128(_mm_loadh_pd(_mm_castsi128_pd(lo), (const double *)(const void *)(b + off[k1])));
    hi = _mm_castpd_si128(_mm_loadh_pd(_mm_castsi128_pd(hi), (const double *)(const void *)(b + off[k3])));
    return _mm256_inserti128_si256(_mm256_castsi128_si256(lo), hi, 1);
}
/* g[w], dword k: word w of the tap row of pixel k, the 4 px bytes at
 * row + off[k] (words 0 .. (4 px - 1) / 4; px, the bytes of a pixel, is
 * 1 to 4) */
P2_INLINE void tap_row_words_avx2(__m256i g[4], const unsigned char *row, const int32_t *off,
                                      const int px)
{
    if (px <= 2) {
        /* (0, 1 | 4, 5) and (2, 3 | 6, 7): their low dwords (and high
         * ones), 0 .. 3 | 4 .. 7 */
        __m256 x = _mm256_castsi256_ps(load_q4_avx2(row, off, 0, 1, 4, 5));
        __m256 z = _mm256_castsi256_ps(load_q4_avx2(row, off, 2, 3, 6, 7));
        g[0] = _mm256_castps_si256(_mm256_shuffle_ps(x, z, _MM_SHUFFLE(2, 0, 2, 0)));
        if (px == 2)
            g[1] = _mm256_castps_si256(_mm256_shuffle_ps(x, z, _MM_SHUFFLE(3, 1, 3, 1)));
        return;
    }
    /* pixels k and k + 4 in the halves of y[k], then a 4 x 4 transpose */
    __m256i y[4];
    P2_UNROLL
    for (int k = 0; k < 4; k++)
        y[k] = _mm256_inserti128_si256(
            _mm256_castsi128_si256(_mm_loadu_si128((const __m128i *)(const void *)(row + off[k]))),
            _mm_loadu_si128((const __m128i *)(const void *)(row + off[k + 4])), 1);
    __m256i lo01 = _mm256_unpacklo_epi32(y[0], y[1]), lo23 = _mm256_unpacklo_epi32(y[2], y[3]);
    __m256i hi01 = _mm256_unpackhi_epi32(y[0], y[1]), hi23 = _mm256_unpackhi_epi32(y[2], y[3]);
    g[0] = _mm256_unpacklo_epi64(lo01, lo23);
    g[1] = _mm256_unpackhi_epi64(lo01, lo23);
    g[2] = _mm256_unpacklo_epi64(hi01, hi23);
    if (px == 4)
        g[3] = _mm256_unpackhi_epi64(hi01, hi23);
}

/*
 * The group kernels: the eight pixels i .. i + 7 at o, all interior, their
 * tap origins (ix - lo, iy - lo) at the byte offsets off[k] of src (lo = 1
 * for bicubic, else 0), with room in the row for the bytes each reads
 * (sample_avx2's `bytes`).
 */

/* Nearest, a copy of the pixel's bytes (the lane rule's memcpy).  One
 * byte: eight byte loads and a 64-bit store.  Two to four: the pixel's
 * bytes the low ones of a 64-bit load, two pixels to a 128-bit half, and
 * a shufps puts pixel k in dword k. */
P2_INLINE void nearest_group(unsigned char *o, const unsigned char *src, size_t stride,
                             const int32_t *off, const p2__warp_taps *t, int i, const int px)
{
    (void)stride;
    (void)t;
    (void)i;
    if (px == 1) {
        uint64_t w = 0;
        _Pragma("GCC unroll 8") /* constant shifts, not a shift by cl */
        for (int k = 0; k < 8; k++)
            w |= (uint64_t)src[off[k]] << (8 * k);
        memcpy(o, &w, 8);
        return;
    }
    /* (0, 1 | 4, 5) and (2, 3 | 6, 7): their low dwords, 0 .. 3 | 4 .. 7 */
    __m256 x = _mm256_castsi256_ps(load_q4_avx2(src, off, 0, 1, 4, 5));
    __m256 y = _mm256_castsi256_ps(load_q4_avx2(src, off, 2, 3, 6, 7));
    store8_u8_avx2(o, _mm256_castps_si256(_mm256_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0))), px);
}

/* A 64-bit word's taps 0 (bytes 0 .. C) and 1 (bytes C .. 2 C), each into
 * a dword, zeros above: dwords (tap 0 of word 0, of word 1, tap 1 of word
 * 0, of word 1) in each 128-bit half (-1: a zero byte) */
static const signed char split_u8[4][16] = {
    {0, -1, -1, -1, 8, -1, -1, -1, 1, -1, -1, -1, 9, -1, -1, -1},
    {0, 1, -1, -1, 8, 9, -1, -1, 2, 3, -1, -1, 10, 11, -1, -1},
    {0, 1, 2, -1, 8, 9, 10, -1, 3, 4, 5, -1, 11, 12, 13, -1},
    {0, 1, 2, 3, 8, 9, 10, 11, 4, 5, 6, 7, 12, 13, 14, 15}};

/* Bilinear (u8 with 1 to 4 channels, f32 with one): the two taps of a tap
 * row are one 64-bit load (u8: 2 C <= 8 bytes; f32: two floats), two
 * pixels to a 128-bit half; a shuffle and two unpacks (f32: two shufps)
 * give the taps p[r][0], p[r][1] of the eight pixels, pixel k in dword k;
 * then lerp2's operations in its order. */
P2_INLINE void bilinear_group(unsigned char *o, const unsigned char *src, size_t stride,
                              const int32_t *off, const p2__warp_taps *t, int i, const int f32,
                              const int C)
{
    const __m256i split = _mm256_broadcastsi128_si256(
        _mm_loadu_si128((const __m128i *)(const void *)split_u8[C - 1]));
    __m256i pick[4];
    byte_picks_avx2(pick);
    __m256i q[2][2];
    P2_UNROLL
    for (int r = 0; r < 2; r++) {
        const unsigned char *row = src + (size_t)r * stride;
        /* pixels (0, 1 | 4, 5) and (2, 3 | 6, 7) */
        __m256i x = load_q4_avx2(row, off, 0, 1, 4, 5), z = load_q4_avx2(row, off, 2, 3, 6, 7);
        if (f32) { /* the even floats tap 0, the odd tap 1 */
            __m256 xf = _mm256_castsi256_ps(x), zf = _mm256_castsi256_ps(z);
            q[r][0] = _mm256_castps_si256(_mm256_shuffle_ps(xf, zf, _MM_SHUFFLE(2, 0, 2, 0)));
            q[r][1] = _mm256_castps_si256(_mm256_shuffle_ps(xf, zf, _MM_SHUFFLE(3, 1, 3, 1)));
        } else { /* the unpacks put pixels 0 .. 3 | 4 .. 7 in order */
            x = _mm256_shuffle_epi8(x, split);
            z = _mm256_shuffle_epi8(z, split);
            q[r][0] = _mm256_unpacklo_epi64(x, z);
            q[r][1] = _mm256_unpackhi_epi64(x, z);
        }
    }
    const __m256 fx = _mm256_loadu_ps(t->fx + i), fy = _mm256_loadu_ps(t->fy + i);
    __m256 v[4];
    P2_UNROLL
    for (int c = 0; c < C; c++) {
        __m256 p[2][2];
        for (int r = 0; r < 2; r++)
            for (int k = 0; k < 2; k++) /* u8, one channel: the bytes, zero-extended */
                p[r][k] = f32 ? _mm256_castsi256_ps(q[r][k])
                        : C == 1 ? _mm256_cvtepi32_ps(q[r][k]) : byte_ps_avx2(q[r][k], pick, c);
        __m256 tt = _mm256_add_ps(p[0][0], _mm256_mul_ps(_mm256_sub_ps(p[0][1], p[0][0]), fx));
        __m256 bb = _mm256_add_ps(p[1][0], _mm256_mul_ps(_mm256_sub_ps(p[1][1], p[1][0]), fx));
        v[c] = _mm256_add_ps(tt, _mm256_mul_ps(_mm256_sub_ps(bb, tt), fy));
    }
    if (f32)
        _mm256_storeu_ps((float *)(void *)o, v[0]);
    else
        store8_u8_ps_avx2(o, v, C);
}

/* Bicubic (u8 with 1 to 4 channels, f32 with one): a tap row is one load
 * of 4 px bytes (tap_row_words_avx2), byte i C + c (tap i, channel c) of
 * it byte (i C + c) & 3 of word (i C + c) / 4 (f32: word i itself); then
 * cubic_combine's sums in its order, a tap row at a time, across, then
 * added down. */
P2_INLINE void bicubic_group(unsigned char *o, const unsigned char *src, size_t stride,
                             const int32_t *off, const p2__warp_taps *t, int i, const int f32,
                             const int C)
{
    const int px = f32 ? 4 : C;
    __m256i pick[4];
    byte_picks_avx2(pick);
    __m256 wx[4];
    P2_UNROLL
    for (int k = 0; k < 4; k++)
        wx[k] = _mm256_loadu_ps(t->wx[k] + i);
    __m256 acc[4];
    P2_UNROLL
    for (int r = 0; r < 4; r++) {
        __m256i g[4];
        tap_row_words_avx2(g, src + (size_t)r * stride, off, px);
        const __m256 wy = _mm256_loadu_ps(t->wy[r] + i);
        P2_UNROLL
        for (int c = 0; c < C; c++) {
            __m256 p[4];
            P2_UNROLL
            for (int a = 0; a < 4; a++) {
                int q = a * C + c;
                p[a] = f32 ? _mm256_castsi256_ps(g[a]) : byte_ps_avx2(g[q >> 2], pick, q & 3);
            }
            __m256 h = _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(wx[0], p[0]),
                                                                 _mm256_mul_ps(wx[1], p[1])),
                                                   _mm256_mul_ps(wx[2], p[2])),
                                     _mm256_mul_ps(wx[3], p[3]));
            acc[c] = r == 0 ? _mm256_mul_ps(wy, h) : _mm256_add_ps(acc[c], _mm256_mul_ps(wy, h));
        }
    }
    if (f32)
        _mm256_storeu_ps((float *)(void *)o, acc[0]);
    else
        store8_u8_ps_avx2(o, acc, C);
}

/*
 * The group driver of every AVX2 sampler (u8 with 1 to 4 channels, f32
 * with one): a group of eight pixels whose tap origins all lie in the
 * interior with room for the group kernel's loads of `bytes` bytes from
 * the origin (origin x px + bytes <= w px, K rows below it) goes to the
 * kernel; a group with no pixel there to the far test (the fill, or the
 * lane rule); a mixed one to the kernel with the outside lanes' origins
 * moved to (0, 0), then the lane rule over those lanes.  The offsets
 * iy stride + ix px are 32-bit: p2__warp_sampler_for checks that they fit.
 */
P2_INLINE void sample_avx2(void *out, const p2__warp_job *j, const p2__warp_taps *t, int n,
                           const int type, const int C, const int interp)
{
    const int K = taps_of(interp), lo = K == 4 ? 1 : 0, f32 = type == P2_SAMPLE_F32;
    const int px = C * (int)sample_size(type);
    const int bytes = K == 1 ? (px == 1 ? 1 : 8) : K == 2 ? 8 : px <= 2 ? 8 : 16;
    unsigned char *o = out;
    frame f;
    frame_of(&f, j, type, C, K);
    unsigned char fill8[32];
    fill8_of(fill8, &f, (size_t)px);
    const int32_t room = j->sw * px - bytes;
    const int32_t last = room < 0 || j->sh < K ? -1 : room / px;
    const __m256i xmax = _mm256_set1_epi32(last), ymax = _mm256_set1_epi32(j->sh - K);
    const __m256i stride = _mm256_set1_epi32((int)j->src_stride), pp = _mm256_set1_epi32(px);
    const __m256i lov = _mm256_set1_epi32(lo);
    int32_t off[8] __attribute__((aligned(32)));
    int i = 0;
    for (; i + 8 <= n; i += 8) {
        __m256i ix = _mm256_sub_epi32(_mm256_loadu_si256((const __m256i *)(const void *)(t->ix + i)), lov);
        __m256i iy = _mm256_sub_epi32(_mm256_loadu_si256((const __m256i *)(const void *)(t->iy + i)), lov);
        int m = last < 0 ? 0xff : lanes_avx2(&ix, &iy, outside_avx2(ix, iy, xmax, ymax), j);
        unsigned char *og = o + (size_t)i * (size_t)px;
        if (m == 0xff) {
            if (!far_avx2(og, ix, iy, j, fill8, K, (size_t)px))
                scalar_lanes(o, j, t, i, m, &f, type, C, interp);
            continue;
        }
        _mm256_store_si256((__m256i *)(void *)off,
                           _mm256_add_epi32(_mm256_mullo_epi32(iy, stride), _mm256_mullo_epi32(ix, pp)));
        if (K == 1)
            nearest_group(og, j->src, j->src_stride, off, t, i, px);
        else if (K == 2)
            bilinear_group(og, j->src, j->src_stride, off, t, i, f32, C);
        else
            bicubic_group(og, j->src, j->src_stride, off, t, i, f32, C);
        scalar_lanes(o, j, t, i, m, &f, type, C, interp); /* the lanes outside */
    }
    for (; i < n; i++)
        one(o + (size_t)i * (size_t)px, j, t, i, &f, type, C, interp);
}

/* the instances: u8 with 1 to 4 channels and f32 with one, each
 * interpolation */
#define SAMPLER(tn, type, C, in, interp)                                                \
    static void s_##tn##_##C##_##in(void *o, const p2__warp_job *j, const p2__warp_taps *t, \
                                    int n)                                              \
    {                                                                                   \
        sample_avx2(o, j, t, n, type, C, interp);                                       \
    }
#define INTERPS(tn, type, C)                              \
    SAMPLER(tn, type, C, nearest, P2_INTERP_NEAREST)      \
    SAMPLER(tn, type, C, bilinear, P2_INTERP_BILINEAR)    \
    SAMPLER(tn, type, C, bicubic, P2_INTERP_BICUBIC)
INTERPS(u8, P2_SAMPLE_U8, 1)
INTERPS(u8, P2_SAMPLE_U8, 2)
INTERPS(u8, P2_SAMPLE_U8, 3)
INTERPS(u8, P2_SAMPLE_U8, 4)
INTERPS(f32, P2_SAMPLE_F32, 1)

#define ROW(tn, C) {s_##tn##_##C##_nearest, s_##tn##_##C##_bilinear, s_##tn##_##C##_bicubic}

static p2__warp_sampler sampler_avx2(int type, int channels, int interp)
{
    static const p2__warp_sampler u8[4][3] = {ROW(u8, 1), ROW(u8, 2), ROW(u8, 3), ROW(u8, 4)};
    static const p2__warp_sampler f32[3] = ROW(f32, 1);
    if (type == P2_SAMPLE_U8)
        return u8[channels - 1][interp - P2_INTERP_NEAREST];
    if (type == P2_SAMPLE_F32 && channels == 1)
        return f32[interp - P2_INTERP_NEAREST];
    return NULL;
}

/*
 * What the AVX2 loop may leave out on a block of pixels a .. b of the
 * chunk (b - a + 1 a multiple of 8), from the two ends alone:
 *   BLOCK_FREE: no pixel is clamped or behind, so that the clamp and the
 *     orientation's blend would give back every lane unchanged (the same
 *     bits without them);
 *   BLOCK_OUT: no pixel has a tap in the source, or every one is behind:
 *     marked behind (the pixels the border gives the fill or leaves, as
 *     it does a pixel with no tap inside; taken only when the border does
 *     not replicate, or when every pixel is behind);
 *   BLOCK_SLOW: the whole loop.
 * W_c(k) = fl(W0 + fl(k g31)) is monotone in k (rounding is), so ends at
 * W_c <= 0 put every pixel behind.  Otherwise, in exact arithmetic on the
 * doubles X0, g, ..., W(k) = W0 + k g31 is linear and u(k) = X(k) / W(k)
 * monotone in k while W > 0, so the ends bound u.  The computed values are
 * within rounding errors of these: |W_c(k) - W(k)| <= 2.01 eps S for
 * k <= b, S = |W0| + b |g31| >= |W(k)|, eps = 2^-53 (the same for X, with
 * |X0| + b |g11| <= (1 + 2 (a + b) / (b - a)) U S <= 147 U S, U the
 * larger |u| at the ends, as b - a >= 7 and b < 256); ends computed at
 * W >= 2^-12 S keep W(k) and W_c(k) > 0 over the block, and then
 * |u_c(k) - u(k)| <= 2^-32 (U + 1) < 0.3 for U <= 2^30 + 6.  So ends that
 * keep a margin of 1 inside the clamp's bounds put every u_c(k) strictly
 * inside them (the same for v), and ends at -2^30 <= u <= -3 or
 * w + 2 <= u <= 2^30 put every u_c(k) below -2.4 or above w + 1.4, where
 * no tap of any interpolation is in the source.
 * 1 / W < 2^1000 at the ends keeps every r finite.  For nearest (round)
 * the ends of u + 1/2 must keep >= 1 for FREE, so that every u + 1/2 is
 * > 0 and its truncation is its floor.  A block behind needs no other tap
 * (the samplers read none of a pixel behind).
 */
enum { BLOCK_SLOW, BLOCK_FREE, BLOCK_OUT };

/* The kind of block a .. b, both ends in the lanes of 128-bit vectors
 * (the same operations as the loop's, lane by lane). */
static int block_kind(const double g[9], double X0, double Y0, double W0, double sw,
                      double sh, int round, int far_out, int a, int b)
{
    const __m128d k = _mm_set_pd((double)b, (double)a);
    const __m128d X = _mm_add_pd(_mm_set1_pd(X0), _mm_mul_pd(k, _mm_set1_pd(g[0])));
    const __m128d Y = _mm_add_pd(_mm_set1_pd(Y0), _mm_mul_pd(k, _mm_set1_pd(g[3])));
    const __m128d W = _mm_add_pd(_mm_set1_pd(W0), _mm_mul_pd(k, _mm_set1_pd(g[6])));
    const __m128d r = _mm_div_pd(_mm_set1_pd(1.0), W);
    const __m128d u = _mm_mul_pd(X, r), v = _mm_mul_pd(Y, r);
    const double S = fabs(W0) + (double)b * fabs(g[6]);
    const __m128d front = _mm_cmp_pd(W, _mm_setzero_pd(), _CMP_GT_OQ);
    if (_mm_movemask_pd(front) == 0)
        return BLOCK_OUT; /* both ends behind */
    const __m128d strong = _mm_and_pd(_mm_and_pd(front, _mm_cmp_pd(W, _mm_set1_pd(0x1p-12 * S), _CMP_GE_OQ)),
                                      _mm_cmp_pd(r, _mm_set1_pd(0x1p1000), _CMP_LT_OQ));
    if (_mm_movemask_pd(strong) != 3)
        return BLOCK_SLOW;
    const __m128d half = _mm_set1_pd(round ? 0.5 : 0.0), lo = _mm_set1_pd(round ? 1.0 : -3.0);
    const __m128d uh = _mm_add_pd(u, half), vh = _mm_add_pd(v, half);
    const __m128d in = _mm_and_pd(
        _mm_and_pd(_mm_cmp_pd(uh, lo, _CMP_GE_OQ), _mm_cmp_pd(uh, _mm_set1_pd(sw + 3.0), _CMP_LE_OQ)),
        _mm_and_pd(_mm_cmp_pd(vh, lo, _CMP_GE_OQ), _mm_cmp_pd(vh, _mm_set1_pd(sh + 3.0), _CMP_LE_OQ)));
    if (_mm_movemask_pd(in) == 3)
        return BLOCK_FREE;
    if (!far_out)
        return BLOCK_SLOW;
    /* both ends of u or of v on one side, far enough, and at most 2^30 in
     * size (the bound above) */
    const __m128d m3 = _mm_set1_pd(-3.0), big = _mm_set1_pd(0x1p30), nbig = _mm_set1_pd(-0x1p30);
    const __m128d ul = _mm_and_pd(_mm_cmp_pd(u, m3, _CMP_LE_OQ), _mm_cmp_pd(u, nbig, _CMP_GE_OQ));
    const __m128d ur = _mm_and_pd(_mm_cmp_pd(u, _mm_set1_pd(sw + 2.0), _CMP_GE_OQ),
                                  _mm_cmp_pd(u, big, _CMP_LE_OQ));
    const __m128d vl = _mm_and_pd(_mm_cmp_pd(v, m3, _CMP_LE_OQ), _mm_cmp_pd(v, nbig, _CMP_GE_OQ));
    const __m128d vr = _mm_and_pd(_mm_cmp_pd(v, _mm_set1_pd(sh + 2.0), _CMP_GE_OQ),
                                  _mm_cmp_pd(v, big, _CMP_LE_OQ));
    if (_mm_movemask_pd(ul) == 3 || _mm_movemask_pd(ur) == 3 || _mm_movemask_pd(vl) == 3
        || _mm_movemask_pd(vr) == 3)
        return BLOCK_OUT;
    return BLOCK_SLOW;
}

/* The same operations, four lanes at a time (no fused multiply-add: the
 * bits are the portable loop's), over pixels a .. b - 1; nearest (round)
 * stores no fractions; in a BLOCK_FREE block (inside) no clamp and no
 * blend, and for nearest a truncation in place of the floor. */
P2_INLINE void coords_avx2(p2__warp_taps *t, double X0, double Y0, double W0,
                               double ulo, double uhi, double vhi, const int round, const int inside,
                               int a, int b)
{
    const __m256d x0 = _mm256_set1_pd(X0), y0 = _mm256_set1_pd(Y0), w0 = _mm256_set1_pd(W0);
    const __m256d half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0);
    const __m256d lo = _mm256_set1_pd(ulo), uh = _mm256_set1_pd(uhi), vh = _mm256_set1_pd(vhi);
    const __m256d behind = _mm256_set1_pd((double)P2_WARP_BEHIND), zero = _mm256_setzero_pd();
    for (int i = a; i < b; i += 4) {
        /* k g from the table: the products the portable loop forms */
        __m256d X = _mm256_add_pd(x0, _mm256_loadu_pd(t->kg[0] + i));
        __m256d Y = _mm256_add_pd(y0, _mm256_loadu_pd(t->kg[1] + i));
        __m256d W = _mm256_add_pd(w0, _mm256_loadu_pd(t->kg[2] + i));
        __m256d r = _mm256_div_pd(one, W);
        __m256d u = _mm256_mul_pd(X, r), v = _mm256_mul_pd(Y, r);
        if (round) {
            u = _mm256_add_pd(u, half);
            v = _mm256_add_pd(v, half);
        }
        if (inside && round) {
            _mm_storeu_si128((__m128i *)(t->ix + i), _mm256_cvttpd_epi32(u));
            _mm_storeu_si128((__m128i *)(t->iy + i), _mm256_cvttpd_epi32(v));
            continue;
        }
        if (!inside) {
            /* max(a, lo) gives lo for a NaN a, as clamp() does */
            u = _mm256_min_pd(_mm256_max_pd(u, lo), uh);
            v = _mm256_min_pd(_mm256_max_pd(v, lo), vh);
        }
        __m256d fu = _mm256_floor_pd(u), fv = _mm256_floor_pd(v);
        __m256d fi = inside ? fu : _mm256_blendv_pd(behind, fu, _mm256_cmp_pd(W, zero, _CMP_GT_OQ));
        _mm_storeu_si128((__m128i *)(t->ix + i), _mm256_cvttpd_epi32(fi));
        _mm_storeu_si128((__m128i *)(t->iy + i), _mm256_cvttpd_epi32(fv));
        if (!round) {
            _mm_storeu_ps(t->fx + i, _mm256_cvtpd_ps(_mm256_sub_pd(u, fu)));
            _mm_storeu_ps(t->fy + i, _mm256_cvtpd_ps(_mm256_sub_pd(v, fv)));
        }
    }
}

typedef void (*coords_loop)(p2__warp_taps *t, double X0, double Y0, double W0, double ulo,
                            double uhi, double vhi, int a, int b);
#define COORDS_AVX2(name, round, inside)                                                    \
    static void name(p2__warp_taps *t, double X0, double Y0, \
                                                     double W0, double ulo, double uhi,      \
                                                     double vhi, int a, int b)               \
    {                                                                                       \
        coords_avx2(t, X0, Y0, W0, ulo, uhi, vhi, round, inside, a, b);                     \
    }
COORDS_AVX2(coords_avx2_nearest, 1, 0)
COORDS_AVX2(coords_avx2_nearest_free, 1, 1)
COORDS_AVX2(coords_avx2_linear, 0, 0)
COORDS_AVX2(coords_avx2_linear_free, 0, 1)

/* pixels a .. b - 1 behind: the border's pixels (BLOCK_OUT) */
static void mark_behind(p2__warp_taps *t, int a, int b)
{
    const __m256i behind = _mm256_set1_epi32(P2_WARP_BEHIND), zero = _mm256_setzero_si256();
    for (int i = a; i < b; i += 8) {
        _mm256_storeu_si256((__m256i *)(void *)(t->ix + i), behind);
        _mm256_storeu_si256((__m256i *)(void *)(t->iy + i), zero);
        _mm256_storeu_si256((__m256i *)(void *)(t->fx + i), zero);
        _mm256_storeu_si256((__m256i *)(void *)(t->fy + i), zero);
    }
}

#define P2_WARP_BLOCK 64

/* The chunk's pixels 0 .. count - 1 through the AVX2 loops: whole when
 * block_kind() lets all of it go one way, else in blocks of
 * P2_WARP_BLOCK pixels, each its own way (p2__warp_kernels.coords). */
static void coords_avx2_chunk(p2__warp_taps *t, const double g[9], double X0, double Y0,
                              double W0, int32_t sw, int32_t sh, double reach, int round,
                              int far_out, int count)
{
    const double ulo = -reach, uhi = (double)sw + reach, vhi = (double)sh + reach;
    const double gk[3] = {g[0], g[3], g[6]};
    if (memcmp(gk, t->kg_of, sizeof gk) != 0) {
        for (int c = 0; c < 3; c++)
            for (int i = 0; i < P2_WARP_CHUNK; i++)
                t->kg[c][i] = (double)i * gk[c];
        memcpy(t->kg_of, gk, sizeof gk);
    }
    const coords_loop slow = round ? coords_avx2_nearest : coords_avx2_linear;
    const coords_loop fast = round ? coords_avx2_nearest_free : coords_avx2_linear_free;
    int step = count;
    for (int a = 0; a < count;) {
        int b = a + step < count ? a + step : count;
        int kind = block_kind(g, X0, Y0, W0, (double)sw, (double)sh, round, far_out, a, b - 1);
        if (kind == BLOCK_SLOW && step == count && count > P2_WARP_BLOCK) {
            step = P2_WARP_BLOCK; /* again, a block at a time */
            continue;
        }
        if (kind == BLOCK_OUT)
            mark_behind(t, a, b);
        else
            (kind == BLOCK_FREE ? fast : slow)(t, X0, Y0, W0, ulo, uhi, vhi, a, b);
        a = b;
    }
}

/* the cubic weights: the lane rule, compiled for AVX2 */
static void weights_avx2(float (*w)[P2_WARP_CHUNK], const float *f, int count)
{
    p2__cubic_weights(w, f, count);
}

const p2__warp_kernels p2__warp_kernels_avx2 = {sampler_avx2, coords_avx2_chunk, weights_avx2};
