/*
 * orient.h — the sign rule of oriented maps: H and -H are one projective
 * map, but only one of them puts a given picture in front of the camera.
 * The image (u, v, w) = H (x, y, 1) of a point is in front when w > 0;
 * p2_warp covers exactly the pixels whose preimage is in front.  Every H
 * the library computes from data goes through p2__orient, the one place
 * where its sign is chosen.  Private: nothing here is part of the ABI.
 */
#ifndef P2_ORIENT_H
#define P2_ORIENT_H

#include <stddef.h>
#include <string.h>

#include "internal.h"

/* The lane rule of the sign count, stated once: +1 when the image of the
 * point (x, y) is in front, w = h3 . (x, y, 1) > 0, -1 when it is behind,
 * 0 when it is ideal.  The vector counts below and in orient.c do its
 * operations in each lane (measured: 2.5-6 times faster than the
 * compiler's code for the loop of it, which GCC -O2 does not vectorise). */
static inline int p2__front_point(const p2_mat3 *h, double x, double y)
{
    double w = h->m[2][0] * x + h->m[2][1] * y + h->m[2][2];
    return (w > 0.0) - (w < 0.0);
}

/*
 * The same for a line correspondence l -> l': +1 when H maps l to a
 * positive multiple of l', H^-T l = k l' with k > 0, i.e. the sign of
 * (H^-T l) . l' = (adj(H)^T l) . l' / det H.  adjt = adj(H)^T and
 * det_sign = the sign of det H, computed once by the caller.
 */
static inline int p2__front_line(const p2_mat3 *adjt, int det_sign, const double *l,
                                 const double *lp)
{
    double d = 0.0;
    for (int i = 0; i < 3; i++)
        d += p2__dot3(adjt->m[i], l) * lp[i];
    d *= det_sign;
    return (d > 0.0) - (d < 0.0);
}

/* (number of points with w > 0) - (number with w < 0), in vector lanes
 * (orient.c) */
long p2__orient_balance(const p2_mat3 *h, size_t n, const double *xy);

/* H -> -H when the images of most of the n points would have w < 0 (a
 * tie keeps H); returns the balance after the choice, >= 0 */
static inline long p2__orient(p2_mat3 *h, size_t n, const double *xy)
{
    long b = p2__orient_balance(h, n, xy);
    if (b < 0)
        p2__negate(&h->m[0][0], 9);
    return b < 0 ? -b : b;
}

/*
 * h = the 4-point solve's r with p2__orient's choice for its 4 points xy
 * (8 doubles, read before h is written: h may alias them), bit for bit:
 * the same w and balance, from r in registers, without a copy of xy, and
 * h written before the choice is known (the negation, when it comes,
 * writes it again).
 */
P2_INLINE void p2__orient_put4(p2_mat3 *h, const p2_mat3 *r, const double *xy)
{
    /* the 4 w two by two, each lane the operations of p2__front_point
     * (the lane rule; tests/map_kernels.c compares the two); 16-byte
     * vectors (32 would realign the stack of the whole solve) */
    p2_v2d p0, p1, p2, p3;
    memcpy(&p0, xy, sizeof p0);
    memcpy(&p1, xy + 2, sizeof p1);
    memcpy(&p2, xy + 4, sizeof p2);
    memcpy(&p3, xy + 6, sizeof p3);
    p2_v2d xa = P2_SHUFFLE2(p0, p1, 0, 2), ya = P2_SHUFFLE2(p0, p1, 1, 3);
    p2_v2d xb = P2_SHUFFLE2(p2, p3, 0, 2), yb = P2_SHUFFLE2(p2, p3, 1, 3);
    p2_v2d wa = r->m[2][0] * xa + r->m[2][1] * ya + r->m[2][2];
    p2_v2d wb = r->m[2][0] * xb + r->m[2][1] * yb + r->m[2][2];
    /* a true comparison is -1: f sums -(w > 0) + (w < 0) */
    p2_v2l f = ((wa < 0.0) - (wa > 0.0)) + ((wb < 0.0) - (wb > 0.0));
    long long b = f[0] + f[1];
    *h = *r;
    if (b < 0) {
        h->m[0][0] = -r->m[0][0], h->m[0][1] = -r->m[0][1], h->m[0][2] = -r->m[0][2];
        h->m[1][0] = -r->m[1][0], h->m[1][1] = -r->m[1][1], h->m[1][2] = -r->m[1][2];
        h->m[2][0] = -r->m[2][0], h->m[2][1] = -r->m[2][1], h->m[2][2] = -r->m[2][2];
    }
}

/*
 * The natural form of an estimated H (p2_homography_natural(3)), the one
 * rule of the library, applied to every H it estimates: its sign chosen by
 * the points (above), then its scale: |h33| = 1, or |H|_F = 1 where the
 * origin maps to the line at infinity to the tolerance, as the points see
 * it, |h33| <= tol max_i (|h31 x_i| + |h32 y_i| + |h33|), or where some
 * h_ij / |h33| overflows.  That test reads only the third row and the
 * points: a similarity of the destination leaves it alone, so does a
 * scaling of the source.  Both scales are ratios of H's own entries: H and
 * kH (k > 0) have one natural form, bit for bit when k is a power of 2.
 * The decision is made on H scaled by a power of 2 into [1/2, 1) (exact:
 * the same signs and ratios, without the overflow of H's own terms).
 */

/* The scale rule on a finite nonzero h, its sign kept; xy (n points) may
 * not alias h.  P2_ERANGE (h untouched) when neither form holds h: h /
 * |h33| overflows and the unit norm flushes a nonzero entry to 0. */
P2_NODISCARD int p2__natural_scale(p2_mat3 *h, size_t n, const double *xy, double tol);

/* p2__natural_scale, its common case inline (the 4-point solve pays one
 * division and 8 products for it): where the terms of the test stay far
 * inside the range of a double and no product overflows, the same
 * decision and the same bits, computed on h itself, which scaling by a
 * power of 2 would not change; elsewhere the general function. */
P2_INLINE int p2__natural_scale_fast(p2_mat3 *h, size_t n, const double *xy, double tol)
{
    double *a = &h->m[0][0];
    double d = fabs(a[8]), big = d;
    for (size_t i = 0; i < n; i++) {
        double t = fabs(a[6] * xy[2 * i]) + fabs(a[7] * xy[2 * i + 1]) + d;
        big = t > big ? t : big;
    }
    if (P2_LIKELY(d > tol * big && big < 0x1p900 && d > 0x1p-900)) {
        double r = 1.0 / d;
        p2_v2d v[4];
        memcpy(v, a, sizeof v);
        for (int i = 0; i < 4; i++)
            v[i] *= r;
        /* all finite: an infinity or a NaN makes the sum's t - t a NaN */
        p2_v2d t = (v[0] + v[1]) + (v[2] + v[3]);
        t -= t;
        if (P2_LIKELY(t[0] == 0.0 && t[1] == 0.0)) {
            memcpy(a, v, sizeof v);
            a[8] = a[8] > 0.0 ? 1.0 : -1.0;
            return P2_OK;
        }
    }
    return p2__natural_scale(h, n, xy, tol);
}

/* The whole rule: the sign by the vote of the n points xy (a tie keeps
 * h's), then the scale.  P2_EDEGENERATE for a zero h, P2_ERANGE as
 * above (h untouched); h finite. */
int p2__natural(p2_mat3 *h, size_t n, const double *xy, double tol);

#endif /* P2_ORIENT_H */
