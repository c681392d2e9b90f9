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

#include "internal.h"

/* +1 when the image of the point (x, y) is in front, w = h3 . (x, y, 1) > 0,
 * -1 when it is behind, 0 when it is ideal */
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

/* (number of points with w > 0) - (number with w < 0) */
static inline long p2__orient_balance(const p2_mat3 *h, size_t n, const double *xy)
{
    long b = 0;
    for (size_t i = 0; i < n; i++)
        b += p2__front_point(h, xy[2 * i], xy[2 * i + 1]);
    return b;
}

/* H -> -H when the images of most of the n points would have w < 0 (a
 * tie keeps H); returns the balance after the choice, >= 0 */
static inline long p2__orient(p2_mat3 *h, size_t n, const double *xy)
{
    long b = p2__orient_balance(h, n, xy);
    if (b < 0) /* row by row, not p2__negate: the register-tuned 4-point
                * solve (estimate_4pt.c) compiles 20 % slower with a loop of 9 */
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                h->m[i][j] = -h->m[i][j];
    return b < 0 ? -b : b;
}

#endif /* P2_ORIENT_H */
