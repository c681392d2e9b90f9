/*
 * map_batch.c — applying a homography to arrays of points.
 *
 * p2_map_points maps n inhomogeneous points (x, y) to (x', y') =
 * (u/w, v/w), (u, v, w) = H (x, y, 1) (2.5 in inhomogeneous form, example
 * 2.12), and reports the images at infinity; p2_map_points_h maps n
 * homogeneous points.
 *
 * Every input is validated before anything is written (outputs untouched on
 * failure, and out may be the input array), so the finiteness check is a
 * pass of its own over the input; it reads the input once more but keeps the
 * map itself free of branches.  The map is memory-bound: one reciprocal per
 * point, no branch but the loop's.  On x86-64 an AVX2 version of both
 * passes is chosen at run time; its arithmetic is the portable loop's,
 * operation for operation (no fused multiply-add), so the results are the
 * same bit for bit on every machine.
 */
#include <stdint.h>
#include <string.h>

#include "internal.h"
#include "scale.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#  define P2_X86_DISPATCH 1
#  include <immintrin.h>
#endif

/*
 * One point: the ideal test |w| <= tol max(|u|, |v|) (or an overflowing
 * quotient) is the one of p2_point_is_ideal on (u, v, w).
 */
static size_t map_xy_portable(double *out, unsigned char *flag, const double *h,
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
        int ideal = !(fabs(w) > tol * fmax(fabs(u), fabs(v)))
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

__attribute__((target("avx2")))
static int all_finite_avx2(const double *a, size_t m)
{
    const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const __m256d inf = _mm256_set1_pd(INFINITY);
    size_t i = 0;
    for (; i + 16 <= m; i += 16) {
        __m256d a0 = _mm256_and_pd(_mm256_loadu_pd(a + i), abs_mask);
        __m256d a1 = _mm256_and_pd(_mm256_loadu_pd(a + i + 4), abs_mask);
        __m256d a2 = _mm256_and_pd(_mm256_loadu_pd(a + i + 8), abs_mask);
        __m256d a3 = _mm256_and_pd(_mm256_loadu_pd(a + i + 12), abs_mask);
        /* not (|a| < inf): NaN or infinite */
        __m256d bad = _mm256_or_pd(
            _mm256_or_pd(_mm256_cmp_pd(a0, inf, _CMP_NLT_UQ), _mm256_cmp_pd(a1, inf, _CMP_NLT_UQ)),
            _mm256_or_pd(_mm256_cmp_pd(a2, inf, _CMP_NLT_UQ), _mm256_cmp_pd(a3, inf, _CMP_NLT_UQ)));
        if (_mm256_movemask_pd(bad))
            return 0;
    }
    return p2__all_finite(a + i, m - i);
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
    return count + map_xy_portable(out + 2 * i, flag ? flag + i : NULL, h, n - i,
                                   xy + 2 * i, tol);
}

static int have_avx2(void)
{
    return __builtin_cpu_supports("avx2");
}

#endif /* P2_X86_DISPATCH */

static int inputs_finite(const double *a, size_t m)
{
#ifdef P2_X86_DISPATCH
    if (have_avx2())
        return all_finite_avx2(a, m);
#endif
    return p2__all_finite(a, m);
}

/* H scaled by a power of two into row-major h[9]: exact, and the quotients
 * u/w, v/w are unchanged bit for bit, but no product overflows. */
static int scaled_h(double h[9], const p2_mat3 *hm)
{
    if (p2__maxabs(&hm->m[0][0], 9) == 0.0)
        return P2_EDEGENERATE;
    p2__scale_down(h, &hm->m[0][0], 9, p2__exponent(&hm->m[0][0], 9));
    return P2_OK;
}

P2_API int p2_map_points(double *out, size_t *n_ideal, unsigned char *ideal,
                         const p2_mat3 *h, size_t n, const double *xy, double tol)
{
    P2_REQUIRE(n_ideal && h);
    P2_REQUIRE(n == 0 || (out && xy));
    P2_REQUIRE(n <= SIZE_MAX / (2 * sizeof(double)));
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    double hs[9];
    int rc = scaled_h(hs, h);
    if (rc != P2_OK)
        return rc;
    if (!inputs_finite(xy, 2 * n))
        return P2_ENONFINITE;
    size_t count;
#ifdef P2_X86_DISPATCH
    if (have_avx2())
        count = map_xy_avx2(out, ideal, hs, n, xy, tol);
    else
#endif
        count = map_xy_portable(out, ideal, hs, n, xy, tol);
    *n_ideal = count;
    return P2_OK;
}

P2_API int p2_map_points_h(double *out, const p2_mat3 *h, size_t n, const double *xyw)
{
    P2_REQUIRE(h);
    P2_REQUIRE(n == 0 || (out && xyw));
    P2_REQUIRE(n <= SIZE_MAX / (3 * sizeof(double)));
    P2_REQUIRE_FINITE(h->m, 9);
    if (p2__maxabs(&h->m[0][0], 9) == 0.0)
        return P2_EDEGENERATE;
    if (!inputs_finite(xyw, 3 * n))
        return P2_ENONFINITE;
    map_xyw_portable(out, &h->m[0][0], n, xyw);
    return P2_OK;
}
