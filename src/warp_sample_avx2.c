/*
 * warp_sample_avx2.c — the AVX2 samplers of p2_warp, chosen at run time
 * (p2__warp_sampler_avx2): eight pixels a step, the taps fetched with
 * plain loads of 64 or 128 bits (not gathers: microcoded on some CPUs,
 * and slow where a mitigation serialises them) and put in lanes by
 * shuffles, the arithmetic of warp_pixel.h's scalar template lane by lane
 * with the same operations in the same order (no fused multiply-add), so
 * that the pixels are the scalar path's bit for bit (tests/test_warp_simd.c).
 * Lanes outside the interior go to the scalar template.
 */
#include "warp_pixel.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>

/* the loops over channels, taps and tap rows unrolled, so that the vectors
 * stay in registers (GCC does not peel them at -O2) */
#define P2_UNROLL _Pragma("GCC unroll 4")

/* the lanes whose tap origin (ix, iy) lies outside [0, xmax] x [0, ymax]:
 * those go to the scalar path */
__attribute__((target("avx2"), always_inline))
static inline __m256i outside_avx2(__m256i ix, __m256i iy, __m256i xmax, __m256i ymax)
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
__attribute__((target("avx2"), always_inline))
static inline int lanes_avx2(__m256i *ix, __m256i *iy, __m256i bad, const p2__warp_job *j)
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

/* The lanes of group i set in m through the scalar template (m = 0xff:
 * the whole group), over whatever the vector store wrote there. */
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
__attribute__((target("avx2"), always_inline))
static inline int far_avx2(unsigned char *o, __m256i x0, __m256i y0, const p2__warp_job *j,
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
__attribute__((target("avx2"), always_inline))
static inline void store8_u8_avx2(unsigned char *o, __m256i w, const int C)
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
__attribute__((target("avx2"), always_inline))
static inline void byte_picks_avx2(__m256i pick[4])
{
    const __m256i base = _mm256_setr_epi32(
        (int)0x80808000, (int)0x80808004, (int)0x80808008, (int)0x8080800C,
        (int)0x80808000, (int)0x80808004, (int)0x80808008, (int)0x8080800C);
    for (int b = 0; b < 4; b++)
        pick[b] = _mm256_add_epi32(base, _mm256_set1_epi32(b));
}

/* The channel values v[0 .. C) of eight pixels rounded to nearest and
 * saturated as store() does, packed and stored (store8_u8_avx2). */
__attribute__((target("avx2"), always_inline))
static inline void store8_u8_ps_avx2(unsigned char *o, const __m256 v[4], const int C)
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
__attribute__((target("avx2"), always_inline))
static inline __m256 byte_ps_avx2(__m256i g, const __m256i pick[4], int b)
{
    return _mm256_cvtepi32_ps(_mm256_shuffle_epi8(g, pick[b]));
}

/*
 * u8, C = 1 to 4 channels, bilinear, eight pixels a step when all eight
 * are interior with room for the loads: the two taps of a tap row,
 * 2 C <= 8 bytes, are one 64-bit load at ix C, which must lie in the row
 * (ix C + 8 <= w C; for four channels that is the interior).  Two pixels'
 * rows in a 128-bit half, one pshufb puts the taps in dwords (for one
 * channel, the byte zero-extended) and an unpack of two such vectors gives
 * the taps p00 (p10) of the eight pixels, pixel k in dword k.  Then the
 * arithmetic of bilinear_pixel and store, lane by lane, with the same
 * operations in the same order (no fused multiply-add), so the pixels are
 * the scalar path's bit for bit.  The offsets iy stride + ix C are 32-bit:
 * the caller checks that they fit.
 */
/* the 64-bit words at b + off[k0], b + off[k1] (low half) and b + off[k2],
 * b + off[k3] (high half) */
__attribute__((target("avx2"), always_inline))
static inline __m256i load_q4_avx2(const unsigned char *b, const int32_t *off, int k0, int k1,
                                   int k2, int k3)
{
    __m128i lo = _mm_loadl_epi64((const __m128i *)(const void *)(b + off[k0]));
    __m128i hi = _mm_loadl_epi64((const __m128i *)(const void *)(b + off[k2]));
    lo = _mm_castpd_si128(_mm_loadh_pd(_mm_castsi128_pd(lo), (const double *)(const void *)(b + off[k1])));
    hi = _mm_castpd_si128(_mm_loadh_pd(_mm_castsi128_pd(hi), (const double *)(const void *)(b + off[k3])));
    return _mm256_inserti128_si256(_mm256_castsi128_si256(lo), hi, 1);
}

__attribute__((target("avx2"), always_inline))
static inline void bilinear_u8_avx2(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t,
                                    int n, const int C)
{
    frame f;
    frame_of(&f, j, P2_SAMPLE_U8, C, 2);
    unsigned char fill8[32];
    fill8_of(fill8, &f, (size_t)C);
    const unsigned char *b0 = j->src, *b1 = j->src + j->src_stride;
    /* the last byte read, ix C + 7, in the row */
    const int32_t room = j->sw * C - 8;
    const int32_t last = room < 0 ? -1 : room / C;
    const __m256i xmax = _mm256_set1_epi32(last), ymax = _mm256_set1_epi32(j->sh - 2);
    const __m256i stride = _mm256_set1_epi32((int)j->src_stride), cc = _mm256_set1_epi32(C);
    /* a 64-bit word's taps p0 (bytes 0 .. C) and p1 (bytes C .. 2 C), each
     * into a dword, zeros above: dwords (p0 of word 0, of word 1, p1 of
     * word 0, of word 1) in each half */
    const __m256i split = C == 1
        ? _mm256_setr_epi8(0, -1, -1, -1, 8, -1, -1, -1, 1, -1, -1, -1, 9, -1, -1, -1,
                           0, -1, -1, -1, 8, -1, -1, -1, 1, -1, -1, -1, 9, -1, -1, -1)
        : C == 2
        ? _mm256_setr_epi8(0, 1, -1, -1, 8, 9, -1, -1, 2, 3, -1, -1, 10, 11, -1, -1,
                           0, 1, -1, -1, 8, 9, -1, -1, 2, 3, -1, -1, 10, 11, -1, -1)
        : C == 3
        ? _mm256_setr_epi8(0, 1, 2, -1, 8, 9, 10, -1, 3, 4, 5, -1, 11, 12, 13, -1,
                           0, 1, 2, -1, 8, 9, 10, -1, 3, 4, 5, -1, 11, 12, 13, -1)
        : _mm256_setr_epi8(0, 1, 2, 3, 8, 9, 10, 11, 4, 5, 6, 7, 12, 13, 14, 15,
                           0, 1, 2, 3, 8, 9, 10, 11, 4, 5, 6, 7, 12, 13, 14, 15);
    __m256i pick[4];
    byte_picks_avx2(pick);
    int32_t off[8] __attribute__((aligned(32)));
    int i = 0;
    for (; i + 8 <= n; i += 8) {
        __m256i ix = _mm256_loadu_si256((const __m256i *)(const void *)(t->ix + i));
        __m256i iy = _mm256_loadu_si256((const __m256i *)(const void *)(t->iy + i));
        __m256i bad = outside_avx2(ix, iy, xmax, ymax);
        int m = last < 0 ? 0xff : lanes_avx2(&ix, &iy, bad, j);
        if (m == 0xff) {
            if (!far_avx2(o + (size_t)i * (size_t)C, ix, iy, j, fill8, 2, (size_t)C))
                scalar_lanes(o, j, t, i, m, &f, P2_SAMPLE_U8, C, P2_INTERP_BILINEAR);
            continue;
        }
        _mm256_store_si256((__m256i *)(void *)off,
                           _mm256_add_epi32(_mm256_mullo_epi32(iy, stride), _mm256_mullo_epi32(ix, cc)));
        /* pixels (0, 1 | 4, 5) and (2, 3 | 6, 7), split: the taps of
         * pixels 0 .. 3 | 4 .. 7 come out of the unpacks in order */
        __m256i r0 = _mm256_shuffle_epi8(load_q4_avx2(b0, off, 0, 1, 4, 5), split);
        __m256i r0b = _mm256_shuffle_epi8(load_q4_avx2(b0, off, 2, 3, 6, 7), split);
        __m256i r1 = _mm256_shuffle_epi8(load_q4_avx2(b1, off, 0, 1, 4, 5), split);
        __m256i r1b = _mm256_shuffle_epi8(load_q4_avx2(b1, off, 2, 3, 6, 7), split);
        __m256i g0 = _mm256_unpacklo_epi64(r0, r0b), h0 = _mm256_unpackhi_epi64(r0, r0b);
        __m256i g1 = _mm256_unpacklo_epi64(r1, r1b), h1 = _mm256_unpackhi_epi64(r1, r1b);
        __m256 fx = _mm256_loadu_ps(t->fx + i), fy = _mm256_loadu_ps(t->fy + i);
        __m256 v[4];
        P2_UNROLL
        for (int c = 0; c < C; c++) {
            __m256 a, bb, d, e;
            if (C == 1) { /* the split taps are the bytes, zero-extended */
                a = _mm256_cvtepi32_ps(g0);
                bb = _mm256_cvtepi32_ps(h0);
                d = _mm256_cvtepi32_ps(g1);
                e = _mm256_cvtepi32_ps(h1);
            } else {
                a = byte_ps_avx2(g0, pick, c);
                bb = byte_ps_avx2(h0, pick, c);
                d = byte_ps_avx2(g1, pick, c);
                e = byte_ps_avx2(h1, pick, c);
            }
            __m256 tt = _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(bb, a), fx));
            __m256 uu = _mm256_add_ps(d, _mm256_mul_ps(_mm256_sub_ps(e, d), fx));
            v[c] = _mm256_add_ps(tt, _mm256_mul_ps(_mm256_sub_ps(uu, tt), fy));
        }
        store8_u8_ps_avx2(o + (size_t)i * C, v, C);
        scalar_lanes(o, j, t, i, m, &f, P2_SAMPLE_U8, C, P2_INTERP_BILINEAR); /* the lanes outside */
    }
    for (; i < n; i++)
        one(o + (size_t)i * C, j, t, i, &f, P2_SAMPLE_U8, C, P2_INTERP_BILINEAR);
}

/*
 * Nearest, eight pixels a step when all eight are inside (u8 with 1 to 4
 * channels, f32 with 1), with plain loads in place of a gather: a copy of
 * the pixel's bytes, as the scalar path's memcpy.  One byte: eight byte
 * loads and a 64-bit store.  Two to four: the pixel's bytes the low ones
 * of a 64-bit load at ix px, which must lie in the row
 * (ix px + 8 <= w px), two pixels to a 128-bit half and a shufps to put
 * pixel k in dword k.
 */
__attribute__((target("avx2"), always_inline))
static inline void nearest_avx2(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t,
                                int n, const int type, const int C)
{
    frame f;
    frame_of(&f, j, type, C, 1);
    const int px = C * (int)sample_size(type);
    unsigned char fill8[32];
    fill8_of(fill8, &f, (size_t)px);
    const int32_t room = px == 1 ? j->sw - 1 : j->sw * px - 8;
    const int32_t last = room < 0 ? -1 : room / px;
    const __m256i xmax = _mm256_set1_epi32(last), ymax = _mm256_set1_epi32(j->sh - 1);
    const __m256i stride = _mm256_set1_epi32((int)j->src_stride), pp = _mm256_set1_epi32(px);
    int32_t off[8] __attribute__((aligned(32)));
    int i = 0;
    for (; i + 8 <= n; i += 8) {
        __m256i ix = _mm256_loadu_si256((const __m256i *)(const void *)(t->ix + i));
        __m256i iy = _mm256_loadu_si256((const __m256i *)(const void *)(t->iy + i));
        __m256i bad = outside_avx2(ix, iy, xmax, ymax);
        int m = last < 0 ? 0xff : lanes_avx2(&ix, &iy, bad, j);
        if (m == 0xff) {
            if (!far_avx2(o + (size_t)i * (size_t)px, ix, iy, j, fill8, 1, (size_t)px))
                scalar_lanes(o, j, t, i, m, &f, type, C, P2_INTERP_NEAREST);
            continue;
        }
        _mm256_store_si256((__m256i *)(void *)off,
                           _mm256_add_epi32(_mm256_mullo_epi32(iy, stride), _mm256_mullo_epi32(ix, pp)));
        if (px == 1) {
            uint64_t w = 0;
            _Pragma("GCC unroll 8") /* constant shifts, not a shift by cl */
            for (int k = 0; k < 8; k++)
                w |= (uint64_t)j->src[off[k]] << (8 * k);
            memcpy(o + i, &w, 8);
            scalar_lanes(o, j, t, i, m, &f, type, C, P2_INTERP_NEAREST);
            continue;
        }
        /* (0, 1 | 4, 5) and (2, 3 | 6, 7): their low dwords, 0 .. 3 | 4 .. 7 */
        __m256 x = _mm256_castsi256_ps(load_q4_avx2(j->src, off, 0, 1, 4, 5));
        __m256 y = _mm256_castsi256_ps(load_q4_avx2(j->src, off, 2, 3, 6, 7));
        __m256i g = _mm256_castps_si256(_mm256_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0)));
        store8_u8_avx2(o + (size_t)i * px, g, px);
        scalar_lanes(o, j, t, i, m, &f, type, C, P2_INTERP_NEAREST); /* the lanes outside */
    }
    for (; i < n; i++)
        one(o + (size_t)i * px, j, t, i, &f, type, C, P2_INTERP_NEAREST);
}

#define NEAREST_AVX2(tn, type, C)                                                          \
    __attribute__((target("avx2"))) static void nearest_##tn##_##C##_avx2(                 \
        void *o, const p2__warp_job *j, const p2__warp_taps *t, int n)                     \
    {                                                                                      \
        nearest_avx2(o, j, t, n, type, C);                                                 \
    }
NEAREST_AVX2(u8, P2_SAMPLE_U8, 1)
NEAREST_AVX2(u8, P2_SAMPLE_U8, 2)
NEAREST_AVX2(u8, P2_SAMPLE_U8, 3)
NEAREST_AVX2(u8, P2_SAMPLE_U8, 4)
NEAREST_AVX2(f32, P2_SAMPLE_F32, 1)

/*
 * Bicubic, u8 with C = 1 to 4 channels and f32 with one, eight pixels a
 * step when all eight are interior with room for the loads: the 4 px <=
 * 16 bytes of a tap row (px the pixel's bytes) are one 128-bit load at
 * (ix - 1) px (for one or two bytes a 64-bit load), which must lie in the
 * row ((ix - 1) px + 16 <= w px, or + 8; for two and four bytes that is
 * the interior).  Pixels k and k + 4 in the halves of a vector, a 4 x 4
 * transpose of dwords (for one or two bytes shufps) gives word w of the
 * tap row of the eight pixels, pixel k in dword k: for f32 the tap w
 * itself, for u8 byte i C + c (tap i, channel c) is byte (i C + c) & 3 of
 * word (i C + c) / 4.  The weights are the chunk's (warp_coords.c), the
 * sums cubic_combine's, in its order: a tap row at a time, across, then
 * added down; so the pixels are the scalar path's bit for bit.
 */
/* g[w], dword k: word w of the tap row of pixel k, the 4 px bytes at
 * row + off[k] (words 0 .. (4 px - 1) / 4; px, the bytes of a pixel, is
 * 1 to 4) */
__attribute__((target("avx2"), always_inline))
static inline void tap_row_words_avx2(__m256i g[4], const unsigned char *row, const int32_t *off,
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

__attribute__((target("avx2"), always_inline))
static inline void bicubic_avx2(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t,
                                int n, const int type, const int C)
{
    const int px = C * (int)sample_size(type), f32 = type == P2_SAMPLE_F32;
    /* the interior and the room: tap origins (ix - 1, iy - 1) in
     * [0, last] x [0, h - 4] */
    const int32_t room = j->sw * px - (px <= 2 ? 8 : 16);
    const int32_t last = room < 0 || j->sh < 4 ? -1 : room / px;
    const __m256i xmax = _mm256_set1_epi32(last), ymax = _mm256_set1_epi32(j->sh - 4);
    const __m256i one1 = _mm256_set1_epi32(1);
    frame f;
    frame_of(&f, j, type, C, 4);
    unsigned char fill8[32];
    fill8_of(fill8, &f, (size_t)px);
    const unsigned char *base = j->src;
    const size_t sstride = j->src_stride;
    __m256i pick[4];
    byte_picks_avx2(pick);
    const __m256i stride = _mm256_set1_epi32((int)j->src_stride), pp = _mm256_set1_epi32(px);
    const __m256 fzero = _mm256_setzero_ps();
    int32_t off[8] __attribute__((aligned(32)));
    int i = 0;
    for (; i + 8 <= n; i += 8) {
        __m256i ix = _mm256_sub_epi32(_mm256_loadu_si256((const __m256i *)(const void *)(t->ix + i)), one1);
        __m256i iy = _mm256_sub_epi32(_mm256_loadu_si256((const __m256i *)(const void *)(t->iy + i)), one1);
        __m256i bad = outside_avx2(ix, iy, xmax, ymax);
        int m = last < 0 ? 0xff : lanes_avx2(&ix, &iy, bad, j);
        if (m == 0xff) {
            if (!far_avx2(o + (size_t)i * (size_t)px, ix, iy, j, fill8, 4, (size_t)px))
                scalar_lanes(o, j, t, i, m, &f, type, C, P2_INTERP_BICUBIC);
            continue;
        }
        _mm256_store_si256((__m256i *)(void *)off,
                           _mm256_add_epi32(_mm256_mullo_epi32(iy, stride), _mm256_mullo_epi32(ix, pp)));
        __m256 wx[4];
        P2_UNROLL
        for (int k = 0; k < 4; k++)
            wx[k] = _mm256_loadu_ps(t->wx[k] + i);
        /* cubic_combine's order: acc_c = (((wy0 h0 + wy1 h1) + wy2 h2) + wy3 h3),
         * h_r = (((wx0 p_r0 + wx1 p_r1) + wx2 p_r2) + wx3 p_r3) */
        __m256 acc[4] = {fzero, fzero, fzero, fzero};
        P2_UNROLL
        for (int r = 0; r < 4; r++) {
            __m256i g[4];
            tap_row_words_avx2(g, base + (size_t)r * sstride, off, px);
            __m256 wy = _mm256_loadu_ps(t->wy[r] + i);
            P2_UNROLL
            for (int c = 0; c < C; c++) {
                __m256 p[4];
                P2_UNROLL
                for (int a = 0; a < 4; a++) {
                    int q = a * C + c; /* byte q of the tap row: byte q & 3 of word q >> 2 */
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
            _mm256_storeu_ps((float *)(void *)(o + (size_t)i * 4), acc[0]);
        else
            store8_u8_ps_avx2(o + (size_t)i * C, acc, C);
        scalar_lanes(o, j, t, i, m, &f, type, C, P2_INTERP_BICUBIC); /* the lanes outside */
    }
    for (; i < n; i++)
        one(o + (size_t)i * px, j, t, i, &f, type, C, P2_INTERP_BICUBIC);
}

/* the u8 and f32 instances */
__attribute__((target("avx2"), always_inline))
static inline void bicubic_u8_avx2(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t,
                                   int n, const int C)
{
    bicubic_avx2(o, j, t, n, P2_SAMPLE_U8, C);
}

__attribute__((target("avx2")))
static void bicubic_f32_1_avx2(void *o, const p2__warp_job *j, const p2__warp_taps *t, int n)
{
    bicubic_avx2(o, j, t, n, P2_SAMPLE_F32, 1);
}

/*
 * f32, one channel, bilinear, eight pixels a step when all eight are
 * interior: the two taps of a tap row are one 64-bit load at 4 ix (in the
 * row: the interior), two pixels to a 128-bit half, and two shufps give
 * the taps p00 and p10 of the eight pixels, pixel k in lane k; then
 * bilinear_pixel's arithmetic, lane by lane, in its order.
 */
__attribute__((target("avx2")))
static void bilinear_f32_1_avx2(void *out, const p2__warp_job *j, const p2__warp_taps *t, int n)
{
    frame f;
    frame_of(&f, j, P2_SAMPLE_F32, 1, 2);
    unsigned char fill8[32];
    fill8_of(fill8, &f, sizeof(float));
    float *o = out;
    const unsigned char *b0 = j->src, *b1 = j->src + j->src_stride;
    const int32_t last = j->sw < 2 || j->sh < 2 ? -1 : j->sw - 2;
    const __m256i xmax = _mm256_set1_epi32(last), ymax = _mm256_set1_epi32(j->sh - 2);
    const __m256i stride = _mm256_set1_epi32((int)j->src_stride), four = _mm256_set1_epi32(4);
    int32_t off[8] __attribute__((aligned(32)));
    int i = 0;
    for (; i + 8 <= n; i += 8) {
        __m256i ix = _mm256_loadu_si256((const __m256i *)(const void *)(t->ix + i));
        __m256i iy = _mm256_loadu_si256((const __m256i *)(const void *)(t->iy + i));
        __m256i bad = outside_avx2(ix, iy, xmax, ymax);
        int m = last < 0 ? 0xff : lanes_avx2(&ix, &iy, bad, j);
        if (m == 0xff) {
            if (!far_avx2((unsigned char *)(o + i), ix, iy, j, fill8, 2, sizeof(float)))
                scalar_lanes((unsigned char *)o, j, t, i, m, &f, P2_SAMPLE_F32, 1, P2_INTERP_BILINEAR);
            continue;
        }
        _mm256_store_si256((__m256i *)(void *)off,
                           _mm256_add_epi32(_mm256_mullo_epi32(iy, stride), _mm256_mullo_epi32(ix, four)));
        /* (0, 1 | 4, 5) and (2, 3 | 6, 7): the even floats p00, the odd p10 */
        __m256 x0 = _mm256_castsi256_ps(load_q4_avx2(b0, off, 0, 1, 4, 5));
        __m256 z0 = _mm256_castsi256_ps(load_q4_avx2(b0, off, 2, 3, 6, 7));
        __m256 x1 = _mm256_castsi256_ps(load_q4_avx2(b1, off, 0, 1, 4, 5));
        __m256 z1 = _mm256_castsi256_ps(load_q4_avx2(b1, off, 2, 3, 6, 7));
        __m256 a = _mm256_shuffle_ps(x0, z0, _MM_SHUFFLE(2, 0, 2, 0));
        __m256 b = _mm256_shuffle_ps(x0, z0, _MM_SHUFFLE(3, 1, 3, 1));
        __m256 d = _mm256_shuffle_ps(x1, z1, _MM_SHUFFLE(2, 0, 2, 0));
        __m256 e = _mm256_shuffle_ps(x1, z1, _MM_SHUFFLE(3, 1, 3, 1));
        __m256 fx = _mm256_loadu_ps(t->fx + i), fy = _mm256_loadu_ps(t->fy + i);
        __m256 tt = _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(b, a), fx));
        __m256 uu = _mm256_add_ps(d, _mm256_mul_ps(_mm256_sub_ps(e, d), fx));
        _mm256_storeu_ps(o + i, _mm256_add_ps(tt, _mm256_mul_ps(_mm256_sub_ps(uu, tt), fy)));
        scalar_lanes((unsigned char *)o, j, t, i, m, &f, P2_SAMPLE_F32, 1, P2_INTERP_BILINEAR); /* the lanes outside */
    }
    for (; i < n; i++)
        one((unsigned char *)(o + i), j, t, i, &f, P2_SAMPLE_F32, 1, P2_INTERP_BILINEAR);
}

/* the instances: one function a channel count, as the dispatch takes them */
#define VECTOR_SAMPLER(kernel, C)                                                         \
    __attribute__((target("avx2"))) static void kernel##_##C(                             \
        void *o, const p2__warp_job *j, const p2__warp_taps *t, int n)                    \
    {                                                                                     \
        kernel(o, j, t, n, C);                                                            \
    }
VECTOR_SAMPLER(bicubic_u8_avx2, 1)
VECTOR_SAMPLER(bicubic_u8_avx2, 2)
VECTOR_SAMPLER(bicubic_u8_avx2, 3)
VECTOR_SAMPLER(bicubic_u8_avx2, 4)
VECTOR_SAMPLER(bilinear_u8_avx2, 1)
VECTOR_SAMPLER(bilinear_u8_avx2, 2)
VECTOR_SAMPLER(bilinear_u8_avx2, 3)
VECTOR_SAMPLER(bilinear_u8_avx2, 4)

p2__warp_sampler p2__warp_sampler_avx2(int type, int channels, int interp)
{
    if (!__builtin_cpu_supports("avx2"))
        return NULL;
    if (type == P2_SAMPLE_U8) {
        static const p2__warp_sampler u8[3][4] = {
            {nearest_u8_1_avx2, nearest_u8_2_avx2, nearest_u8_3_avx2, nearest_u8_4_avx2},
            {bilinear_u8_avx2_1, bilinear_u8_avx2_2, bilinear_u8_avx2_3, bilinear_u8_avx2_4},
            {bicubic_u8_avx2_1, bicubic_u8_avx2_2, bicubic_u8_avx2_3, bicubic_u8_avx2_4}};
        return u8[interp - P2_INTERP_NEAREST][channels - 1];
    }
    if (type == P2_SAMPLE_F32 && channels == 1 && interp == P2_INTERP_NEAREST)
        return nearest_f32_1_avx2;
    if (type == P2_SAMPLE_F32 && channels == 1 && interp == P2_INTERP_BILINEAR)
        return bilinear_f32_1_avx2;
    if (type == P2_SAMPLE_F32 && channels == 1 && interp == P2_INTERP_BICUBIC)
        return bicubic_f32_1_avx2;
    return NULL;
}
#else
p2__warp_sampler p2__warp_sampler_avx2(int type, int channels, int interp)
{
    (void)type;
    (void)channels;
    (void)interp;
    return NULL;
}
#endif
