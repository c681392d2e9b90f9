/*
 * map_batch.c — applying a homography to arrays of points.
 *
 * p2_map_points maps n inhomogeneous points (x, y) to (x', y') =
 * (u/w, v/w), (u, v, w) = H (x, y, 1) (HZ (2.5) in inhomogeneous form,
 * HZ example 2.12), and reports the images at infinity; p2_map_points_h maps n
 * homogeneous points (an AVX-512 version of it too).
 *
 * Every input is validated before anything is written (outputs untouched on
 * failure, and out may be the input array), so the finiteness check is a
 * pass of its own over the input: the contract of 1.1, which a single pass
 * cannot keep (it would have written part of the output when it meets a
 * NaN).  p2_map_points_flagged is that single pass: a point that is not
 * finite is no failure but a flag of its own (P2_POINT_NONFINITE), which
 * the lane rule computes in the same loop.  What the batch saves besides
 * is the read of each output line that an ordinary store makes first:
 * past P2_MAP_STREAM_BYTES the vector
 * levels write with streaming stores, so that the batch moves 48 bytes a
 * point (16 read twice, 16 written), as many as a memcpy that writes
 * through the caches.  The map itself is branch-free, one reciprocal per
 * point.  The kernels of each level (cpu.h: map_avx2.c, map_avx512.c)
 * do the operations of the lane rules of map_kernels.h in every lane (no
 * fused multiply-add in the map, a true division), so the results are the
 * same bit for bit at every level and on every machine
 * (tests/map_kernels.c compares each level with the rules).
 */
#include <stdint.h>
#include <stdlib.h>

#include "map_kernels.h"

/* p2__map_xy_loop for an H of two scales (d != 0), which no level
 * vectorises */
static size_t map_xy_scaled(double *out, unsigned char *flag, const double *h, int d,
                            size_t n, const double *xy, double tol)
{
    size_t count = 0;
    for (size_t i = 0; i < n; i++) {
        int f = p2__map_xy_lane(out + 2 * i, h, d, xy[2 * i], xy[2 * i + 1], tol);
        if (flag)
            flag[i] = (unsigned char)f;
        count += (size_t)(f != 0);
    }
    return count;
}

/* the base level: the lane rules' loops themselves */
static const p2__map_kernels map_base = {p2__map_xy_loop, p2__map_xyw_loop, p2__finite_loop};

static const p2__map_kernels *const levels[P2_LEVELS] = {
    &map_base, P2_AVX2(&p2__map_kernels_avx2), P2_AVX512(&p2__map_kernels_avx512)};

/* every H x of the array is finite, computed as p2__map_xyw_lane does */
static int images_finite(const double *h, size_t n, const double *p)
{
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            if (!isfinite(p2__map_xyw_lane(h, k, p[3 * i], p[3 * i + 1], p[3 * i + 2])))
                return 0;
    return 1;
}

/*
 * For tests/map_kernels.c only (hidden, reached through the static
 * archive): the kernels of one level (cpu.h), or NULL when this build or
 * processor lacks it or P2GEOM_DISABLE takes it away.
 */
const p2__map_kernels *p2__map_kernels_at(int level);
const p2__map_kernels *p2__map_kernels_at(int level)
{
    return P2_KERNELS_AT(levels, level);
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
    return P2_KERNELS(levels)->map_xy(out, ideal, hs, n, xy, tol);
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
    if (n != 0 && k != 0 && !P2_KERNELS(levels)->all_finite(xy, 2 * n * k, 1.0))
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

/* one pass: the points' finiteness is flagged by the map's own loop */
P2_API int p2_map_points_flagged(double *out, size_t *n_flagged, unsigned char *flags,
                                 const p2_mat3 *h, size_t n, const double *xy, double tol)
{
    P2_REQUIRE(n_flagged && h);
    P2_REQUIRE(n == 0 || (out && xy));
    P2_REQUIRE(n <= SIZE_MAX / (2 * sizeof(double)));
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    if (p2__is_zero(&h->m[0][0], 9))
        return P2_EDEGENERATE;
    *n_flagged = map_xy_checked(out, flags, h, n, xy, tol);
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
    if (n != 0 && !P2_KERNELS(levels)->all_finite(xyw, 3 * n, k)) {
        if (!p2__finite_loop(xyw, 3 * n, 1.0))
            return P2_ENONFINITE;
        if (hmax != 0.0 && !images_finite(&h->m[0][0], n, xyw))
            return P2_ERANGE;
    }
    if (hmax == 0.0)
        return P2_EDEGENERATE;
    if (n != 0) /* the arrays may be NULL: no pointer arithmetic on them */
        P2_KERNELS(levels)->map_xyw(out, &h->m[0][0], n, xyw);
    return P2_OK;
}
