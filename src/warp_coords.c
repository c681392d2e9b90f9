/*
 * warp_coords.c — stage 1 of p2_warp: the preimages of a chunk of a
 * destination row, in vector lanes.
 *
 * Along row y the preimage of pixel x0 + i is
 *     (X, Y, W) = G (x0 + i, y, 1) = (X0, Y0, W0) + i (g11, g21, g31),
 * an affine function of i: each coordinate is one multiply-add from the
 * row's start (the cost in lanes of the incremental three adds, without
 * their drift along a 1920-pixel row), then one reciprocal r = 1 / W and
 * (u, v) = (X r, Y r).  The loop always runs P2_WARP_CHUNK times (the
 * caller uses the first n), with no epilogue; on x86-64 an AVX2 version is
 * chosen at run time, operation for operation the portable one.
 */
#include <math.h>

#include "warp_internal.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#  define P2_WARP_X86 1
#  include <immintrin.h>
#endif
#include "compiler.h"

/* Clamped to [-4, side + 4] before the conversion to int: every tap of a
 * clamped point is still outside when the point was, and the conversion
 * cannot overflow.  A NaN (X = 0 at W = 0) fails both comparisons and
 * becomes lo; such a pixel is marked behind anyway. */
static inline double clamp(double u, double lo, double hi)
{
    u = u > lo ? u : lo;
    return u < hi ? u : hi;
}

static void coords_portable(p2__warp_taps *t, const double g[9], double X0, double Y0,
                            double W0, double uhi, double vhi, int round)
{
    const double half = round ? 0.5 : 0.0;
    for (int i = 0; i < P2_WARP_CHUNK; i++) {
        double k = (double)i;
        double X = X0 + k * g[0], Y = Y0 + k * g[3], W = W0 + k * g[6];
        double r = 1.0 / W;
        double u = clamp(X * r + half, -4.0, uhi);
        double v = clamp(Y * r + half, -4.0, vhi);
        double fu = floor(u), fv = floor(v);
        /* the orientation: only a preimage in front of the camera */
        t->ix[i] = W > 0.0 ? (int32_t)fu : P2_WARP_BEHIND;
        t->iy[i] = (int32_t)fv;
        t->fx[i] = round ? 0.0f : (float)(u - fu);
        t->fy[i] = round ? 0.0f : (float)(v - fv);
    }
}

#ifdef P2_WARP_X86
/* The same operations, four lanes at a time (no fused multiply-add: the
 * bits are the portable loop's); nearest (round) stores no fractions. */
__attribute__((target("avx2"), always_inline))
static inline void coords_avx2(p2__warp_taps *t, const double g[9], double X0, double Y0,
                               double W0, double uhi, double vhi, const int round)
{
    const __m256d gx = _mm256_set1_pd(g[0]), gy = _mm256_set1_pd(g[3]), gw = _mm256_set1_pd(g[6]);
    const __m256d x0 = _mm256_set1_pd(X0), y0 = _mm256_set1_pd(Y0), w0 = _mm256_set1_pd(W0);
    const __m256d half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0);
    const __m256d lo = _mm256_set1_pd(-4.0), uh = _mm256_set1_pd(uhi), vh = _mm256_set1_pd(vhi);
    const __m256d behind = _mm256_set1_pd((double)P2_WARP_BEHIND), zero = _mm256_setzero_pd();
    const __m256d four = _mm256_set1_pd(4.0);
    __m256d k = _mm256_set_pd(3.0, 2.0, 1.0, 0.0);
    for (int i = 0; i < P2_WARP_CHUNK; i += 4, k = _mm256_add_pd(k, four)) {
        __m256d X = _mm256_add_pd(x0, _mm256_mul_pd(k, gx));
        __m256d Y = _mm256_add_pd(y0, _mm256_mul_pd(k, gy));
        __m256d W = _mm256_add_pd(w0, _mm256_mul_pd(k, gw));
        __m256d r = _mm256_div_pd(one, W);
        __m256d u = _mm256_mul_pd(X, r), v = _mm256_mul_pd(Y, r);
        if (round) {
            u = _mm256_add_pd(u, half);
            v = _mm256_add_pd(v, half);
        }
        /* max(a, lo) gives lo for a NaN a, as clamp() does */
        u = _mm256_min_pd(_mm256_max_pd(u, lo), uh);
        v = _mm256_min_pd(_mm256_max_pd(v, lo), vh);
        __m256d fu = _mm256_floor_pd(u), fv = _mm256_floor_pd(v);
        __m256d front = _mm256_cmp_pd(W, zero, _CMP_GT_OQ);
        _mm_storeu_si128((__m128i *)(t->ix + i), _mm256_cvttpd_epi32(_mm256_blendv_pd(behind, fu, front)));
        _mm_storeu_si128((__m128i *)(t->iy + i), _mm256_cvttpd_epi32(fv));
        if (!round) {
            _mm_storeu_ps(t->fx + i, _mm256_cvtpd_ps(_mm256_sub_pd(u, fu)));
            _mm_storeu_ps(t->fy + i, _mm256_cvtpd_ps(_mm256_sub_pd(v, fv)));
        }
    }
}

__attribute__((target("avx2")))
static void coords_avx2_nearest(p2__warp_taps *t, const double g[9], double X0, double Y0,
                                double W0, double uhi, double vhi)
{
    coords_avx2(t, g, X0, Y0, W0, uhi, vhi, 1);
}

__attribute__((target("avx2")))
static void coords_avx2_linear(p2__warp_taps *t, const double g[9], double X0, double Y0,
                               double W0, double uhi, double vhi)
{
    coords_avx2(t, g, X0, Y0, W0, uhi, vhi, 0);
}
#endif

/* The cubic convolution weights (a = -0.75, OpenCV's) of the taps -1, 0,
 * 1, 2 at offset t, a chunk at a time: w0 + w1 + w2 + w3 = 1, and at t = 0
 * exactly (0, 1, 0, 0). */
P2_CLONES
static void cubic_weights(float (*restrict w)[P2_WARP_CHUNK], const float *restrict f)
{
    const float a = -0.75f;
    for (int i = 0; i < P2_WARP_CHUNK; i++) {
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

void p2__warp_coords(p2__warp_taps *t, const double g[9], double x0, double y,
                     int32_t sw, int32_t sh, int interp, int simd)
{
    const int round = interp == P2_INTERP_NEAREST;
    const double X0 = g[0] * x0 + g[1] * y + g[2];
    const double Y0 = g[3] * x0 + g[4] * y + g[5];
    const double W0 = g[6] * x0 + g[7] * y + g[8];
    const double uhi = (double)sw + 4.0, vhi = (double)sh + 4.0;
#ifdef P2_WARP_X86
    if (simd && __builtin_cpu_supports("avx2")) {
        if (round)
            coords_avx2_nearest(t, g, X0, Y0, W0, uhi, vhi);
        else
            coords_avx2_linear(t, g, X0, Y0, W0, uhi, vhi);
    }
    else
#else
    (void)simd;
#endif
        coords_portable(t, g, X0, Y0, W0, uhi, vhi, round);
    if (interp == P2_INTERP_BICUBIC) {
        cubic_weights(t->wx, t->fx);
        cubic_weights(t->wy, t->fy);
    }
}
