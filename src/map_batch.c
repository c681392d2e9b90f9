/*
 * map_batch.c — applying a homography to arrays of points.
 *
 * p2_map_points maps n inhomogeneous points (x, y) to (x', y') =
 * (u/w, v/w), (u, v, w) = H (x, y, 1) (2.5 in inhomogeneous form, example
 * 2.12), and reports the images at infinity; p2_map_points_h maps n
 * homogeneous points (an AVX-512 version of it too).
 *
 * Every input is validated before anything is written (outputs untouched on
 * failure, and out may be the input array), so the finiteness check is a
 * pass of its own over the input.  That pass costs a read of the input:
 * for arrays larger than the caches the batch moves 48 bytes a point where
 * a memcpy moves 32, which bounds it at about 1.5 times a memcpy.  The map
 * itself is branch-free, one reciprocal per point.  On x86-64 an AVX-512 or
 * AVX2 version of both passes is chosen at run time; its arithmetic is the
 * portable loop's, operation for operation (no fused multiply-add in the
 * map, a true division), so the results are the same bit for bit on every
 * machine (tests/map_kernels.c checks each kernel against the portable
 * loop).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Bit-for-bit results need a x + b y + c rounded after each operation:
 * GCC does not contract in ISO C mode, clang must be told. */
#if defined(__clang__)
#  pragma STDC FP_CONTRACT OFF
#endif

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#  define P2_X86_DISPATCH 1
#  include <immintrin.h>
#endif

/* (k a_i) 0 is NaN exactly when k a_i is not finite: the test of the vector
 * kernels below, written the same way */
static int all_finite_times(const double *a, size_t m, double k)
{
    for (size_t i = 0; i < m; i++)
        if (!isfinite(a[i] * k))
            return 0;
    return 1;
}

/*
 * One point: the ideal test |w| <= tol max(|u|, |v|) (or an overflowing
 * quotient) is the one of p2_point_is_ideal on (u, v, w).  With d != 0
 * (map_xy_rows) rows 0-1 of h carry 2^-d times the scale of row 2, and
 * (x', y') = 2^d (u/w, v/w); d = 0 is the portable loop, which the vector
 * kernels follow operation for operation.
 */
P2_INLINE size_t map_xy_scaled(double *out, unsigned char *flag, const double *h, int d,
                               size_t n, const double *xy, double tol)
{
    size_t count = 0;
    for (size_t i = 0; i < n; i++) {
        double x = xy[2 * i], y = xy[2 * i + 1];
        double u = h[0] * x + h[1] * y + h[2];
        double v = h[3] * x + h[4] * y + h[5];
        double w = h[6] * x + h[7] * y + h[8];
        double r = 1.0 / w;
        double ox = u * r, oy = v * r;
        if (d != 0) {
            ox = p2__ldexp(ox, d);
            oy = p2__ldexp(oy, d);
        }
        /* u and v are finite or infinite, never NaN (H is scaled to entries
         * below 1, the inputs are finite), so p2__max agrees with the
         * vector max instructions */
        double big = p2__max(fabs(u), fabs(v));
        int ideal = p2__ideal(w, d != 0 ? p2__ldexp(big, d) : big, tol)
                  || !(fabs(ox) <= DBL_MAX) || !(fabs(oy) <= DBL_MAX);
        if (ideal)
            ox = oy = NAN;
        out[2 * i] = ox;
        out[2 * i + 1] = oy;
        if (flag)
            flag[i] = (unsigned char)ideal;
        count += (size_t)ideal;
    }
    return count;
}

static size_t map_xy_portable(double *out, unsigned char *flag, const double *h,
                              size_t n, const double *xy, double tol)
{
    return map_xy_scaled(out, flag, h, 0, n, xy, tol);
}

/* every H x of the array is finite, computed as map_xyw_portable does */
static int images_finite(const double *h, size_t n, const double *p)
{
    for (size_t i = 0; i < n; i++) {
        double x = p[3 * i], y = p[3 * i + 1], w = p[3 * i + 2];
        for (int r = 0; r < 3; r++)
            if (!isfinite(h[3 * r] * x + h[3 * r + 1] * y + h[3 * r + 2] * w))
                return 0;
    }
    return 1;
}

static void map_xyw_portable(double *out, const double *h, size_t n, const double *p)
{
    for (size_t i = 0; i < n; i++) {
        double x = p[3 * i], y = p[3 * i + 1], w = p[3 * i + 2];
        double u = h[0] * x + h[1] * y + h[2] * w;
        double v = h[3] * x + h[4] * y + h[5] * w;
        double t = h[6] * x + h[7] * y + h[8] * w;
        out[3 * i] = u;
        out[3 * i + 1] = v;
        out[3 * i + 2] = t;
    }
}

#ifdef P2_X86_DISPATCH

/*
 * The finiteness check of every k a (k > 0), for a processor with AVX2 and
 * fused multiply-adds.  k = 1: s = s + a 0 in one operation (exact: a 0 is
 * 0 or NaN), 0 while every a is finite and NaN for good once an infinity
 * or a NaN is seen; k != 1: a compare a value (below).  No branch but one
 * every block of 1024 values.
 */
__attribute__((target("avx2,fma")))
static int all_finite_avx2(const double *a, size_t m, double k)
{
    const __m256d zero = _mm256_setzero_pd();
    const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const int scaled = k != 1.0;
    /* k != 1: rounding is monotone, so k a is finite exactly for the a
     * with |a| <= t, t the largest double with k t finite: one compare a
     * value, no product */
    double t = 0.0;
    if (scaled) {
        if (!isfinite(k) || !(k > 0.0))
            return all_finite_times(a, m, k);
        t = DBL_MAX / k;
        if (!(t <= DBL_MAX))
            t = DBL_MAX;
        while (!isfinite(t * k))
            t = nextafter(t, 0.0);
        while (t < DBL_MAX && isfinite(nextafter(t, INFINITY) * k))
            t = nextafter(t, INFINITY);
    }
    const __m256d tv = _mm256_set1_pd(t);
    size_t i = 0;
    while (i + 16 <= m) {
        __m256d s0 = zero, s1 = zero, s2 = zero, s3 = zero;
        size_t end = m - i > 1024 ? i + 1024 : m;
        if (scaled) /* s0 collects the lanes with |a| beyond t (or NaN) */
            for (; i + 16 <= end; i += 16) {
                s0 = _mm256_or_pd(s0, _mm256_cmp_pd(_mm256_and_pd(_mm256_loadu_pd(a + i), abs_mask), tv, _CMP_NLE_UQ));
                s1 = _mm256_or_pd(s1, _mm256_cmp_pd(_mm256_and_pd(_mm256_loadu_pd(a + i + 4), abs_mask), tv, _CMP_NLE_UQ));
                s2 = _mm256_or_pd(s2, _mm256_cmp_pd(_mm256_and_pd(_mm256_loadu_pd(a + i + 8), abs_mask), tv, _CMP_NLE_UQ));
                s3 = _mm256_or_pd(s3, _mm256_cmp_pd(_mm256_and_pd(_mm256_loadu_pd(a + i + 12), abs_mask), tv, _CMP_NLE_UQ));
            }
        else
            for (; i + 16 <= end; i += 16) {
                s0 = _mm256_fmadd_pd(_mm256_loadu_pd(a + i), zero, s0);
                s1 = _mm256_fmadd_pd(_mm256_loadu_pd(a + i + 4), zero, s1);
                s2 = _mm256_fmadd_pd(_mm256_loadu_pd(a + i + 8), zero, s2);
                s3 = _mm256_fmadd_pd(_mm256_loadu_pd(a + i + 12), zero, s3);
            }
        if (scaled) {
            if (_mm256_movemask_pd(_mm256_or_pd(_mm256_or_pd(s0, s1), _mm256_or_pd(s2, s3))))
                return 0;
            continue;
        }
        __m256d s = _mm256_add_pd(_mm256_add_pd(s0, s1), _mm256_add_pd(s2, s3));
        if (_mm256_movemask_pd(_mm256_cmp_pd(s, s, _CMP_UNORD_Q)))
            return 0;
    }
    return all_finite_times(a + i, m - i, k);
}

/*
 * Four points a step: (x0 y0 x1 y1) (x2 y2 x3 y3) become the lanes
 * x = (x0 x2 x1 x3), y = (y0 y2 y1 y3); unpacking (x' y') back undoes it.
 */
__attribute__((target("avx2")))
static size_t map_xy_avx2(double *out, unsigned char *flag, const double *h,
                          size_t n, const double *xy, double tol)
{
    const __m256d h0 = _mm256_set1_pd(h[0]), h1 = _mm256_set1_pd(h[1]), h2 = _mm256_set1_pd(h[2]);
    const __m256d h3 = _mm256_set1_pd(h[3]), h4 = _mm256_set1_pd(h[4]), h5 = _mm256_set1_pd(h[5]);
    const __m256d h6 = _mm256_set1_pd(h[6]), h7 = _mm256_set1_pd(h[7]), h8 = _mm256_set1_pd(h[8]);
    const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const __m256d vtol = _mm256_set1_pd(tol), one = _mm256_set1_pd(1.0);
    const __m256d big = _mm256_set1_pd(DBL_MAX), nan = _mm256_set1_pd(NAN);
    size_t count = 0, i = 0;
    for (; i + 4 <= n; i += 4) {
        __m256d p01 = _mm256_loadu_pd(xy + 2 * i), p23 = _mm256_loadu_pd(xy + 2 * i + 4);
        __m256d x = _mm256_unpacklo_pd(p01, p23), y = _mm256_unpackhi_pd(p01, p23);
        __m256d u = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(h0, x), _mm256_mul_pd(h1, y)), h2);
        __m256d v = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(h3, x), _mm256_mul_pd(h4, y)), h5);
        __m256d w = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(h6, x), _mm256_mul_pd(h7, y)), h8);
        __m256d r = _mm256_div_pd(one, w);
        __m256d ox = _mm256_mul_pd(u, r), oy = _mm256_mul_pd(v, r);
        __m256d m = _mm256_max_pd(_mm256_and_pd(u, abs_mask), _mm256_and_pd(v, abs_mask));
        __m256d ideal = _mm256_cmp_pd(_mm256_and_pd(w, abs_mask), _mm256_mul_pd(vtol, m), _CMP_NGT_UQ);
        ideal = _mm256_or_pd(ideal, _mm256_cmp_pd(_mm256_and_pd(ox, abs_mask), big, _CMP_NLE_UQ));
        ideal = _mm256_or_pd(ideal, _mm256_cmp_pd(_mm256_and_pd(oy, abs_mask), big, _CMP_NLE_UQ));
        ox = _mm256_blendv_pd(ox, nan, ideal);
        oy = _mm256_blendv_pd(oy, nan, ideal);
        _mm256_storeu_pd(out + 2 * i, _mm256_unpacklo_pd(ox, oy));
        _mm256_storeu_pd(out + 2 * i + 4, _mm256_unpackhi_pd(ox, oy));
        int bits = _mm256_movemask_pd(ideal); /* lanes hold points 0 2 1 3 */
        if (flag) {
            flag[i] = (unsigned char)(bits & 1);
            flag[i + 1] = (unsigned char)((bits >> 2) & 1);
            flag[i + 2] = (unsigned char)((bits >> 1) & 1);
            flag[i + 3] = (unsigned char)((bits >> 3) & 1);
        }
        count += (size_t)((bits & 1) + ((bits >> 1) & 1) + ((bits >> 2) & 1) + ((bits >> 3) & 1));
    }
    _mm256_zeroupper(); /* the portable loop and the caller: SSE code */
    return count + map_xy_portable(out + 2 * i, flag ? flag + i : NULL, h, n - i,
                                   xy + 2 * i, tol);
}

/* The same with eight points a step: unpacking (x0 y0 .. x3 y3) and
 * (x4 y4 .. x7 y7) within 128-bit lanes gives x = (x0 x4 x1 x5 x2 x6 x3 x7). */
__attribute__((target("avx512f,bmi2")))
static int all_finite_avx512(const double *a, size_t m, double k)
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
    return all_finite_times(a + i, m - i, k);
}

__attribute__((target("avx512f,bmi2")))
static size_t map_xy_avx512(double *out, unsigned char *flag, const double *h,
                            size_t n, const double *xy, double tol)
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
        _mm512_storeu_pd(out + 2 * i, _mm512_unpacklo_pd(ox, oy));
        _mm512_storeu_pd(out + 2 * i + 8, _mm512_unpackhi_pd(ox, oy));
        unsigned bits = ideal; /* lane 2k holds point k, lane 2k + 1 point k + 4 */
        if (flag) {
            unsigned in_order = _pext_u32(bits, 0x55) | (_pext_u32(bits, 0xAA) << 4);
            uint64_t bytes = _pdep_u64(in_order, 0x0101010101010101ull);
            memcpy(flag + i, &bytes, 8);
        }
        count += (size_t)__builtin_popcount(bits);
    }
    return count + map_xy_portable(out + 2 * i, flag ? flag + i : NULL, h, n - i,
                                   xy + 2 * i, tol);
}

/*
 * (n, 3) rows, eight points (24 doubles, three vectors a, b, c) a step:
 * lane l of output vector j is coordinate k = (8j + l) mod 3 of point
 * (8j + l) / 3, so it needs that point's x, y, w (gathered by permutes) and
 * row k of H (constant vectors).
 */
__attribute__((target("avx512f")))
static void map_xyw_avx512(double *out, const double *h, size_t n, const double *p)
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
        _mm512_storeu_pd(out + 3 * i, r0);
        _mm512_storeu_pd(out + 3 * i + 8, r1);
        _mm512_storeu_pd(out + 3 * i + 16, r2);
    }
#undef P2_ROW3
    map_xyw_portable(out + 3 * i, h, n - i, p + 3 * i);
}

static int have_avx512(void)
{
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("bmi2");
}

static int have_avx2(void)
{
    return __builtin_cpu_supports("avx2");
}

static int have_fma(void)
{
    return __builtin_cpu_supports("fma");
}

#endif /* P2_X86_DISPATCH */

/* the kernel of this processor: 2 AVX-512, 1 AVX2, 0 the portable loop */
static int best_kernel(void)
{
#ifdef P2_X86_DISPATCH
    if (have_avx512())
        return 2;
    if (have_avx2())
        return 1;
#endif
    return 0;
}

/* every k a_i is finite (k > 0) by one kernel (as p2__map_xy_kernel): for
 * k = 1 the inputs are finite; for k = 4 max |h_ij| no entry of H x can
 * overflow either */
static int finite_kernel(int kernel, const double *a, size_t m, double k)
{
    switch (kernel) {
    case 0:
        return all_finite_times(a, m, k);
#ifdef P2_X86_DISPATCH
    case 1:
        if (!have_avx2())
            return -1;
        return have_fma() ? all_finite_avx2(a, m, k) : all_finite_times(a, m, k);
    case 2:
        return have_avx512() ? all_finite_avx512(a, m, k) : -1;
#endif
    default:
        return -1;
    }
}

/*
 * For tests/map_kernels.c only (hidden, reached through the static
 * archive): run one kernel, 0 the portable loop, 1 AVX2, 2 AVX-512, on a
 * scaled h[9]; the number of ideal images, or -1 when this processor (or
 * build) lacks the kernel.
 */
long p2__map_xy_kernel(int kernel, double *out, unsigned char *flag, const double *h,
                       size_t n, const double *xy, double tol);
long p2__map_xy_kernel(int kernel, double *out, unsigned char *flag, const double *h,
                       size_t n, const double *xy, double tol)
{
    switch (kernel) {
    case 0:
        return (long)map_xy_portable(out, flag, h, n, xy, tol);
#ifdef P2_X86_DISPATCH
    case 1:
        return have_avx2() ? (long)map_xy_avx2(out, flag, h, n, xy, tol) : -1;
    case 2:
        return have_avx512() ? (long)map_xy_avx512(out, flag, h, n, xy, tol) : -1;
#endif
    default:
        return -1;
    }
}

/* For tests/map_kernels.c: the (n, 3) map of one kernel (0 portable,
 * 2 AVX-512); 0, or -1 when the kernel is not available. */
int p2__map_xyw_kernel(int kernel, double *out, const double *h, size_t n, const double *p);
int p2__map_xyw_kernel(int kernel, double *out, const double *h, size_t n, const double *p)
{
    switch (kernel) {
    case 0:
        map_xyw_portable(out, h, n, p);
        return 0;
#ifdef P2_X86_DISPATCH
    case 2:
        if (!have_avx512())
            return -1;
        map_xyw_avx512(out, h, n, p);
        return 0;
#endif
    default:
        return -1;
    }
}

/* For tests/map_kernels.c: the finiteness check of one kernel; 1 all
 * finite, 0 not, -1 kernel not available. */
int p2__all_finite_kernel(int kernel, const double *a, size_t m);
int p2__all_finite_kernel(int kernel, const double *a, size_t m)
{
    return finite_kernel(kernel, a, m, 1.0);
}

/* The map of n points by a checked H (finite, not zero): the number of ideal
 * images.  The one dispatch of p2_map_points and p2_map_points_stack. */
static size_t map_xy_checked(double *out, unsigned char *ideal, const p2_mat3 *h, size_t n,
                             const double *xy, double tol)
{
    /* H scaled by a power of two: exact, and the quotients u/w, v/w are
     * unchanged bit for bit, but no product overflows */
    double hs[9];
    const double *hm = &h->m[0][0];
    /* H is finite: the largest |entry| of rows 0-1 and of all of H are
     * those of the rows' largest, found independently of one another */
    double r0 = p2__maxabs(hm, 3), r1 = p2__maxabs(hm + 3, 3), m2 = p2__maxabs(hm + 6, 3);
    double m01 = p2__max(r0, r1);
    p2__scale_down(hs, hm, 9, p2__exponent_of(p2__max(m01, m2)));
    if (n == 0)
        return 0; /* out and xy may be NULL: no pointer arithmetic on them */
    int e01 = p2__exponent_of(m01), e2 = p2__exponent_of(m2);
    if (m01 != 0.0 && m2 != 0.0 && abs(e01 - e2) > 64) {
        /* one scale cannot hold H (rows 0-1 and row 2 more than 2^64
         * apart: a single scale would flush the small entries and their
         * products): rows 0-1 by 2^-e01, row 2 by 2^-e2 */
        p2__scale_down(hs, hm, 6, e01);
        p2__scale_down(hs + 6, hm + 6, 3, e2);
        return map_xy_scaled(out, ideal, hs, e01 - e2, n, xy, tol);
    }
    return (size_t)p2__map_xy_kernel(best_kernel(), out, ideal, hs, n, xy, tol);
}

P2_API int p2_map_points(double *out, size_t *n_ideal, unsigned char *ideal,
                         const p2_mat3 *h, size_t n, const double *xy, double tol)
{
    return p2_map_points_stack(out, n_ideal, ideal, 1, h, n, xy, tol);
}

/* set j, the n points xy[2 n j ...], by h[j]: out[2 n j ...] */
P2_API int p2_map_points_stack(double *out, size_t *n_ideal, unsigned char *ideal, size_t k,
                               const p2_mat3 *h, size_t n, const double *xy, double tol)
{
    P2_REQUIRE(n_ideal && (k == 0 || h));
    P2_REQUIRE(n == 0 || k == 0 || (out && xy));
    P2_REQUIRE(k == 0 || n <= SIZE_MAX / (2 * sizeof(double)) / k);
    P2_REQUIRE(k <= SIZE_MAX / sizeof(p2_mat3));
    P2_REQUIRE_TOL(tol);
    /* every input is checked before anything is written: out may be xy */
    P2_REQUIRE_FINITE(h, 9 * k);
    /* k = 0 or n = 0: xy may be NULL, no pointer arithmetic on it */
    if (n != 0 && k != 0 && !finite_kernel(best_kernel(), xy, 2 * n * k, 1.0))
        return P2_ENONFINITE;
    for (size_t j = 0; j < k; j++)
        if (p2__is_zero(&h[j].m[0][0], 9))
            return P2_EDEGENERATE;
    size_t count = 0;
    for (size_t j = 0; j < k; j++)
        count += map_xy_checked(n ? out + 2 * n * j : out, ideal ? ideal + n * j : ideal, h + j,
                                n, n ? xy + 2 * n * j : xy, tol);
    *n_ideal = count;
    return P2_OK;
}

P2_API int p2_map_points_h(double *out, const p2_mat3 *h, size_t n, const double *xyw)
{
    P2_REQUIRE(h);
    P2_REQUIRE(n == 0 || (out && xyw));
    P2_REQUIRE(n <= SIZE_MAX / (3 * sizeof(double)));
    P2_REQUIRE_FINITE(h->m, 9);
    double hmax = p2__maxabs(&h->m[0][0], 9);
    /* |(H x)_i| <= 3 max|h| max|x| (4 with the roundings): when that bound
     * passes no image overflows; otherwise each image is tried first */
    double k = 4.0 * hmax > 0.0 ? 4.0 * hmax : 1.0;
    if (n != 0 && !finite_kernel(best_kernel(), xyw, 3 * n, k)) {
        if (!all_finite_times(xyw, 3 * n, 1.0))
            return P2_ENONFINITE;
        if (hmax != 0.0 && !images_finite(&h->m[0][0], n, xyw))
            return P2_ERANGE;
    }
    if (hmax == 0.0)
        return P2_EDEGENERATE;
    if (n != 0) /* the arrays may be NULL: no pointer arithmetic on them */
        (void)p2__map_xyw_kernel(best_kernel() == 2 ? 2 : 0, out, &h->m[0][0], n, xyw);
    return P2_OK;
}
