/*
 * warp_coords.c — stage 1 of p2_warp: the preimages of a chunk of a
 * destination row, in vector lanes.
 *
 * Along row y the preimage of pixel x0 + i is
 *     (X, Y, W) = G (x0 + i, y, 1) = (X0, Y0, W0) + i (g11, g21, g31),
 * an affine function of i: each coordinate is one multiply-add from the
 * row's start (the cost in lanes of the incremental three adds, without
 * their drift along a 1920-pixel row), then one reciprocal r = 1 / W and
 * (u, v) = (X r, Y r); the AVX2 loop takes the products k g from a table
 * made once per map (p2__warp_taps.kg), the same products.  The loop runs
 * over the first n pixels rounded up to 8 (the caller uses the first n),
 * with no epilogue; on x86-64 an AVX2 version is chosen at run time,
 * operation for operation the portable one.
 */
#include <math.h>
#include <string.h>

#include "warp_internal.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#  define P2_WARP_X86 1
#  include <immintrin.h>
#endif
#include "compiler.h"

/* Clamped to [-4, side + 4] (the periodic borders: [-2^29, side + 2^29])
 * before the conversion to int: every tap of a
 * clamped point is still outside when the point was, and the conversion
 * cannot overflow.  A NaN (X = 0 at W = 0) fails both comparisons and
 * becomes lo; such a pixel is marked behind anyway. */
static inline double clamp(double u, double lo, double hi)
{
    u = u > lo ? u : lo;
    return u < hi ? u : hi;
}

static void coords_portable(p2__warp_taps *t, const double g[9], double X0, double Y0,
                            double W0, double ulo, double uhi, double vhi, int round, int count)
{
    const double half = round ? 0.5 : 0.0;
    for (int i = 0; i < count; i++) {
        double k = (double)i;
        double X = X0 + k * g[0], Y = Y0 + k * g[3], W = W0 + k * g[6];
        double r = 1.0 / W;
        double u = clamp(X * r + half, ulo, uhi);
        double v = clamp(Y * r + half, ulo, vhi);
        double fu = floor(u), fv = floor(v);
        /* the orientation: only a preimage in front of the camera */
        t->ix[i] = W > 0.0 ? (int32_t)fu : P2_WARP_BEHIND;
        t->iy[i] = (int32_t)fv;
        t->fx[i] = round ? 0.0f : (float)(u - fu);
        t->fy[i] = round ? 0.0f : (float)(v - fv);
    }
}

#ifdef P2_WARP_X86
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
__attribute__((target("avx2")))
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
__attribute__((target("avx2"), always_inline))
static inline void coords_avx2(p2__warp_taps *t, double X0, double Y0, double W0,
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
    __attribute__((target("avx2"))) static void name(p2__warp_taps *t, double X0, double Y0, \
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
__attribute__((target("avx2")))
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
 * P2_WARP_BLOCK pixels, each its own way. */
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
#endif

/* The cubic convolution weights (a = -0.75, OpenCV's) of the taps -1, 0,
 * 1, 2 at offset t, for the first count (a multiple of 8) pixels of a
 * chunk: w0 + w1 + w2 + w3 = 1, and at t = 0 exactly (0, 1, 0, 0).  Eight
 * pixels a step, so that the loop stays vectorised. */
P2_CLONES
static void cubic_weights(float (*restrict w)[P2_WARP_CHUNK], const float *restrict f, int count)
{
    const float a = -0.75f;
    for (int i8 = 0; i8 < count; i8 += 8) {
        for (int i = i8; i < i8 + 8; i++) {
            float t = f[i], s = t + 1.0f, r = 1.0f - t;
            float w0 = ((a * s - 5.0f * a) * s + 8.0f * a) * s - 4.0f * a;
            float w1 = ((a + 2.0f) * t - (a + 3.0f)) * t * t + 1.0f;
            float w2 = ((a + 2.0f) * r - (a + 3.0f)) * r * r + 1.0f;
            w[0][i] = w0;
            w[1][i] = w1;
            w[2][i] = w2;
            w[3][i] = 1.0f - w0 - w1 - w2;
        }
    }
}

void p2__warp_coords(p2__warp_taps *t, const double g[9], double x0, double y,
                     int32_t sw, int32_t sh, int interp, int border, int simd, int n)
{
    const int round = interp == P2_INTERP_NEAREST;
    const int count = n < P2_WARP_CHUNK - 7 ? (n + 7) & ~7 : P2_WARP_CHUNK;
    const double X0 = g[0] * x0 + g[1] * y + g[2];
    const double Y0 = g[3] * x0 + g[4] * y + g[5];
    const double W0 = g[6] * x0 + g[7] * y + g[8];
    /* the periodic borders read taps at any distance: their clamp is far
     * (2^29, still above P2_WARP_BEHIND and clear of int32 overflow) */
    const int periodic = border == P2_BORDER_REFLECT || border == P2_BORDER_REFLECT101
                      || border == P2_BORDER_WRAP;
    const double reach = periodic ? 0x1p29 : 4.0;
#ifdef P2_WARP_X86
    if (simd && __builtin_cpu_supports("avx2"))
        coords_avx2_chunk(t, g, X0, Y0, W0, sw, sh, reach, round,
                          border == P2_BORDER_CONSTANT || border == P2_BORDER_TRANSPARENT, count);
    else
#else
    (void)simd;
#endif
        coords_portable(t, g, X0, Y0, W0, -reach, (double)sw + reach, (double)sh + reach,
                        round, count);
    if (interp == P2_INTERP_BICUBIC) {
        cubic_weights(t->wx, t->fx, count);
        cubic_weights(t->wy, t->fy, count);
    }
}
