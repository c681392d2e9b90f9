/* orient.c — the sign rule's count over many points, and the natural
 * form of an estimated H (orient.h). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "orient.h"

/* p2__front_point summed over the n points xy, 4 at a time in the lanes of
 * a vector (each lane the operations of p2__front_point, so the same w) */
P2_CLONES long p2__orient_balance(const p2_mat3 *h, size_t n, const double *xy)
{
    size_t i = 0;
    long b = 0;
    const double h0 = h->m[2][0], h1 = h->m[2][1], h2 = h->m[2][2];
    p2_v4l acc = {0, 0, 0, 0};
    for (; i + 4 <= n; i += 4) {
        p2_v4d a, c;
        memcpy(&a, xy + 2 * i, sizeof a);
        memcpy(&c, xy + 2 * i + 4, sizeof c);
        /* lanes: points 0, 2, 1, 3 */
        p2_v4d x = P2_SHUFFLE4(a, c, 0, 4, 2, 6), y = P2_SHUFFLE4(a, c, 1, 5, 3, 7);
        p2_v4d w = h0 * x + h1 * y + h2;
        acc += (w < 0.0) - (w > 0.0); /* a true comparison is -1 */
    }
    b = (long)((acc[0] + acc[1]) + (acc[2] + acc[3]));
    for (; i < n; i++)
        b += p2__front_point(h, xy[2 * i], xy[2 * i + 1]);
    return b;
}

/* h 2^-e with max |h_ij| 2^-e in [1/2, 1): exact but for entries that
 * become subnormal, which are below 2^-1021 of the largest */
static void scaled(p2_mat3 *u, const p2_mat3 *h)
{
    p2__scale_down(&u->m[0][0], &h->m[0][0], 9, p2__exponent(&h->m[0][0], 9));
}

/* |u33| <= tol max_i (|u31 x_i| + |u32 y_i| + |u33|): the origin's w is
 * negligible beside the w of the points (itself alone for n = 0); an
 * overflow of those terms (coordinates near DBL_MAX) says negligible */
static int origin_ideal(const p2_mat3 *u, size_t n, const double *xy, double tol)
{
    double d = fabs(u->m[2][2]), big = d;
    for (size_t i = 0; i < n; i++)
        big = p2__max(big, fabs(u->m[2][0] * xy[2 * i]) + fabs(u->m[2][1] * xy[2 * i + 1]) + d);
    return !(d > tol * big) || !isfinite(big);
}

int p2__natural_scale(p2_mat3 *h, size_t n, const double *xy, double tol)
{
    p2_mat3 u;
    scaled(&u, h);
    double *a = &h->m[0][0];
    const double *b = &u.m[0][0];
    if (!origin_ideal(&u, n, xy, tol)) {
        /* h_ij times 1 / |h33| (one division; 1.5 ulps each), h33 = +-1
         * exactly: the same bits on h and on h 2^-e, whose reciprocal is
         * 2^e times h's */
        double q[9], r = 1.0 / fabs(b[8]);
        for (int i = 0; i < 8; i++)
            q[i] = b[i] * r;
        q[8] = b[8] > 0.0 ? 1.0 : -1.0;
        if (isfinite(r) && p2__all_finite(q, 9)) {
            memcpy(a, q, sizeof q);
            return P2_OK;
        }
    }
    double s = 0.0, q[9]; /* s >= 1/4: no underflow, no overflow */
    for (int i = 0; i < 9; i++)
        s += b[i] * b[i];
    double norm = sqrt(s);
    for (int i = 0; i < 9; i++) {
        q[i] = b[i] / norm;
        if (q[i] == 0.0 && a[i] != 0.0)
            return P2_ERANGE; /* neither form holds h: 1e300 beside 1e-300 */
    }
    memcpy(a, q, sizeof q);
    return P2_OK;
}

int p2__natural(p2_mat3 *h, size_t n, const double *xy, double tol)
{
    if (p2__max_abs9(h) == 0.0)
        return P2_EDEGENERATE;
    p2_mat3 u, r = *h;
    scaled(&u, h);
    if (n > 0 && p2__orient_balance(&u, n, xy) < 0)
        p2__negate(&r.m[0][0], 9);
    int rc = p2__natural_scale(&r, n, xy, tol);
    if (rc == P2_OK)
        *h = r;
    return rc;
}

P2_API int p2_homography_natural(p2_mat3 *h, size_t n, const double *src, double tol)
{
    P2_REQUIRE(h && (n == 0 || src));
    P2_REQUIRE(n <= SIZE_MAX / (2 * sizeof(double)));
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(src, 2 * n);
    return p2__natural(h, n, src, tol);
}
