/*
 * map_avx2.c — the batch maps' kernels of the AVX2 level (map_kernels.h;
 * compiled with -mavx2 -mfma, reached only through the dispatch of
 * cpu.h).  Each lane does the operations of the scalar rule it cites.
 */
#include <stdint.h>
#include <immintrin.h>

#include "map_kernels.h"

/*
 * p2__finite_lane over an array.  k = 1: s = s + a 0 in one fused
 * operation (exact: a 0 is 0 or NaN), 0 while every a is finite and NaN
 * for good once an infinity or a NaN is seen.  k != 1: rounding is
 * monotone, so k a is finite exactly for the a with |a| <= t, t the
 * largest double with k t finite: one compare a value, no product.  No
 * branch but one every block of 1024 values.
 */
static int all_finite(const double *a, size_t m, double k)
{
    const __m256d zero = _mm256_setzero_pd();
    const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const int scaled = k != 1.0;
    double t = 0.0;
    if (scaled) {
        if (!isfinite(k) || !(k > 0.0))
            return p2__finite_loop(a, m, k);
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
    return p2__finite_loop(a + i, m - i, k);
}

/*
 * p2__map_xy_lane, four points a step: (x0 y0 x1 y1) (x2 y2 x3 y3) become
 * the lanes x = (x0 x2 x1 x3), y = (y0 y2 y1 y3); unpacking (x' y') back
 * undoes it.  stream: streaming stores (out 32-byte aligned).
 */
P2_INLINE size_t map_xy_run(double *out, unsigned char *flag, const double *h, size_t n,
                            const double *xy, double tol, const int stream)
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
        __m256d e = _mm256_add_pd(_mm256_sub_pd(x, x), _mm256_sub_pd(y, y));
        int nf = _mm256_movemask_pd(_mm256_cmp_pd(e, e, _CMP_UNORD_Q)); /* 2: not finite */
        if (stream) {
            _mm256_stream_pd(out + 2 * i, _mm256_unpacklo_pd(ox, oy));
            _mm256_stream_pd(out + 2 * i + 4, _mm256_unpackhi_pd(ox, oy));
        } else {
            _mm256_storeu_pd(out + 2 * i, _mm256_unpacklo_pd(ox, oy));
            _mm256_storeu_pd(out + 2 * i + 4, _mm256_unpackhi_pd(ox, oy));
        }
        int bits = _mm256_movemask_pd(ideal); /* lanes hold points 0 2 1 3 */
        if (flag) {
            flag[i] = (unsigned char)((bits & 1) + (nf & 1));
            flag[i + 1] = (unsigned char)(((bits >> 2) & 1) + ((nf >> 2) & 1));
            flag[i + 2] = (unsigned char)(((bits >> 1) & 1) + ((nf >> 1) & 1));
            flag[i + 3] = (unsigned char)(((bits >> 3) & 1) + ((nf >> 3) & 1));
        }
        count += (size_t)((bits & 1) + ((bits >> 1) & 1) + ((bits >> 2) & 1) + ((bits >> 3) & 1));
    }
    return count + p2__map_xy_loop(out + 2 * i, flag ? flag + i : NULL, h, n - i, xy + 2 * i, tol);
}

/* the point before out + 2 i is 32-byte aligned, by the lane rule, then
 * the rest with streaming stores (P2_MAP_STREAM_BYTES) */
static size_t map_xy(double *out, unsigned char *flag, const double *h, size_t n,
                     const double *xy, double tol)
{
    if (n < P2_MAP_STREAM_BYTES / 16 || ((uintptr_t)out & 15) != 0)
        return map_xy_run(out, flag, h, n, xy, tol, 0);
    size_t head = ((uintptr_t)out & 31) != 0;
    size_t count = p2__map_xy_loop(out, flag, h, head, xy, tol);
    count += map_xy_run(out + 2 * head, flag ? flag + head : NULL, h, n - head, xy + 2 * head,
                        tol, 1);
    _mm_sfence(); /* the streamed lines in order before the caller's stores */
    return count;
}

/* the homogeneous map: the lane rule's loop, as the compiler writes it for
 * AVX2 (no hand-written kernel does better at this level) */
const p2__map_kernels p2__map_kernels_avx2 = {map_xy, p2__map_xyw_loop, all_finite};
