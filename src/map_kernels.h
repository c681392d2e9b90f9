/*
 * map_kernels.h — the kernels of the batch maps (map_batch.c) for each
 * level of the dispatch (cpu.h), and the lane rules they implement
 * (private; layer 4, geometry).
 *
 * Each rule is stated once here, as a scalar inline function on one lane;
 * the portable loops of map_batch.c are that function in a loop, and each
 * vector kernel (map_avx2.c, map_avx512.c) does its operations in the
 * same order in every lane, so that all levels give the same bits
 * (tests/map_kernels.c compares every level the machine has with the
 * rule).  No fused multiply-add: the library is built with
 * -ffp-contract=off, and the kernels use separate products and sums.
 */
#ifndef P2_MAP_KERNELS_H
#define P2_MAP_KERNELS_H

#include <float.h>
#include <stddef.h>

#include "internal.h"
#include "cpu.h"

/*
 * The lane rule of p2_map_points: the image (ox, oy) of the point (x, y)
 * by h (H scaled by a power of two, entries of magnitude <= 1; then no
 * product overflows), 1 when it is ideal.  (u, v, w) = h (x, y, 1),
 * (ox, oy) = (u r, v r), r = 1 / w; ideal when |w| <= tol max(|u|, |v|)
 * (p2__ideal: the test of p2_point_is_ideal on (u, v, w)) or ox or oy is
 * not finite (an overflowing quotient), and then ox = oy = NaN.  With
 * d != 0 rows 0-1 of h carry 2^-d times the scale of row 2 and the image
 * is 2^d (ox, oy) (map_batch.c's path for an H of two scales); the
 * kernels have d = 0.  A point with a NaN or infinite coordinate (none
 * reach p2_map_points, which checks them first) has an ideal image by that
 * test (u, v or w is NaN or infinite, and so is a quotient) and the rule
 * returns 2 for it (P2_POINT_NONFINITE): finite when (x - x) + (y - y) is
 * 0, as the vector kernels test it.
 */
P2_INLINE int p2__map_xy_lane(double o[2], const double *h, int d, double x, double y,
                              double tol)
{
    double u = h[0] * x + h[1] * y + h[2];
    double v = h[3] * x + h[4] * y + h[5];
    double w = h[6] * x + h[7] * y + h[8];
    double r = 1.0 / w;
    double ox = u * r, oy = v * r;
    if (d != 0) {
        ox = p2__ldexp(ox, d);
        oy = p2__ldexp(oy, d);
    }
    /* u and v are finite or infinite, never NaN (h has entries below 1,
     * the inputs are finite), so p2__max is the vector max instruction */
    double big = p2__max(fabs(u), fabs(v));
    int ideal = p2__ideal(w, d != 0 ? p2__ldexp(big, d) : big, tol)
              || !(fabs(ox) <= DBL_MAX) || !(fabs(oy) <= DBL_MAX);
    o[0] = ideal ? NAN : ox;
    o[1] = ideal ? NAN : oy;
    double e = (x - x) + (y - y);
    return ideal + (e != e);
}

/* The lane rule of p2_map_points_h: row k of H x, x = (x, y, w). */
P2_INLINE double p2__map_xyw_lane(const double *h, int k, double x, double y, double w)
{
    return h[3 * k] * x + h[3 * k + 1] * y + h[3 * k + 2] * w;
}

/* The lane rule of the finiteness checks: k a is finite (k > 0). */
P2_INLINE int p2__finite_lane(double a, double k)
{
    return isfinite(a * k);
}

/* The rules in loops: the base level's kernels (static inline: a table may
 * point at them), and the tails of the vector kernels. */
static inline size_t p2__map_xy_loop(double *out, unsigned char *flag, const double *h, size_t n,
                                 const double *xy, double tol)
{
    size_t count = 0;
    for (size_t i = 0; i < n; i++) {
        int f = p2__map_xy_lane(out + 2 * i, h, 0, xy[2 * i], xy[2 * i + 1], tol);
        if (flag)
            flag[i] = (unsigned char)f;
        count += (size_t)(f != 0);
    }
    return count;
}

static inline void p2__map_xyw_loop(double *out, const double *h, size_t n, const double *p)
{
    for (size_t i = 0; i < n; i++) {
        double x = p[3 * i], y = p[3 * i + 1], w = p[3 * i + 2];
        for (int k = 0; k < 3; k++)
            out[3 * i + k] = p2__map_xyw_lane(h, k, x, y, w);
    }
}

static inline int p2__finite_loop(const double *a, size_t m, double k)
{
    for (size_t i = 0; i < m; i++)
        if (!p2__finite_lane(a[i], k))
            return 0;
    return 1;
}

/*
 * Outputs of at least this many bytes are written by the vector levels
 * with streaming (non-temporal) stores: an array that large would leave the
 * caches before it is read again, and a streaming store spares the read of
 * each output line that an ordinary store makes first, a third of the
 * memory traffic of the batch.  Below it, ordinary stores keep the output
 * in the caches for the caller.  The bits written are the same.
 */
#define P2_MAP_STREAM_BYTES ((size_t)8 << 20)

/*
 * One level's kernels.  map_xy: the map of n points by a scaled h (d = 0),
 * flags (may be NULL; 0, 1 ideal, 2 not finite) and the number of points
 * flagged, as p2__map_xy_loop;
 * map_xyw: H x of n rows (out may be p), as p2__map_xyw_loop; all_finite:
 * 1 when every k a_i (k > 0) is finite, as p2__finite_loop.
 */
typedef struct p2__map_kernels {
    size_t (*map_xy)(double *out, unsigned char *flag, const double *h, size_t n,
                     const double *xy, double tol);
    void (*map_xyw)(double *out, const double *h, size_t n, const double *p);
    int (*all_finite)(const double *a, size_t m, double k);
} p2__map_kernels;

extern const p2__map_kernels p2__map_kernels_avx2;   /* map_avx2.c */
extern const p2__map_kernels p2__map_kernels_avx512; /* map_avx512.c */

#endif /* P2_MAP_KERNELS_H */
