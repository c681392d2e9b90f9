/*
 * normalize.c — Hartley conditioning: the similarity that moves a point set's
 * centroid to the origin and its mean distance from it to sqrt(2).  Every
 * linear estimator works on conditioned coordinates, so that the entries of
 * its design matrix are of one magnitude whatever the units of the data.
 */
#include <float.h>

#include "internal.h"
#include "estimate_internal.h"

int p2__check_weights(size_t n, const double *w)
{
    if (!w)
        return P2_OK;
    P2_REQUIRE_FINITE(w, n);
    for (size_t i = 0; i < n; i++)
        if (w[i] < 0.0)
            return P2_EINVAL;
    return P2_OK;
}

/*
 * Two passes: the first sums the weighted coordinates, the second measures
 * the spread around that centroid and corrects the centroid by the weighted
 * mean residual (which removes most of the first pass's rounding).  The
 * points coincide when all of them equal the first one exactly, or when
 * their spread is at the rounding level of their position.
 */
int p2__condition(double *cx, double *cy, double *s,
                  size_t n, const double *xy, const double *w)
{
    double sw = 0.0, sx = 0.0, sy = 0.0;
    size_t first = n;
    for (size_t i = 0; i < n; i++) {
        double wi = w ? w[i] : 1.0;
        if (wi == 0.0)
            continue;
        if (first == n)
            first = i;
        sw += wi;
        sx += wi * xy[2 * i];
        sy += wi * xy[2 * i + 1];
    }
    if (first == n || !(sw > 0.0) || !isfinite(sx) || !isfinite(sy))
        return P2_EDEGENERATE;
    double mx = sx / sw, my = sy / sw;
    double dx = 0.0, dy = 0.0, dist = 0.0;
    int distinct = 0;
    const double fx = xy[2 * first], fy = xy[2 * first + 1];
    for (size_t i = 0; i < n; i++) {
        double wi = w ? w[i] : 1.0;
        if (wi == 0.0)
            continue;
        double ex = xy[2 * i] - mx, ey = xy[2 * i + 1] - my;
        dx += wi * ex;
        dy += wi * ey;
        dist += wi * sqrt(ex * ex + ey * ey);
        distinct |= xy[2 * i] != fx || xy[2 * i + 1] != fy;
    }
    dist /= sw;
    double pos = fmax(fabs(mx), fabs(my));
    if (!distinct || !(dist > 8.0 * DBL_EPSILON * pos) || !isfinite(dist))
        return P2_EDEGENERATE;
    *cx = mx + dx / sw;
    *cy = my + dy / sw;
    *s = sqrt(2.0) / dist;
    return P2_OK;
}

int p2__condition1(double *c, double *s, size_t n, const double *x, const double *w)
{
    double sw = 0.0, sx = 0.0;
    size_t first = n;
    for (size_t i = 0; i < n; i++) {
        double wi = w ? w[i] : 1.0;
        if (wi == 0.0)
            continue;
        if (first == n)
            first = i;
        sw += wi;
        sx += wi * x[i];
    }
    if (first == n || !(sw > 0.0) || !isfinite(sx))
        return P2_EDEGENERATE;
    double m = sx / sw, d = 0.0, dist = 0.0;
    int distinct = 0;
    for (size_t i = 0; i < n; i++) {
        double wi = w ? w[i] : 1.0;
        if (wi == 0.0)
            continue;
        d += wi * (x[i] - m);
        dist += wi * fabs(x[i] - m);
        distinct |= x[i] != x[first];
    }
    dist /= sw;
    if (!distinct || !(dist > 8.0 * DBL_EPSILON * fabs(m)) || !isfinite(dist))
        return P2_EDEGENERATE;
    *c = m + d / sw;
    *s = 1.0 / dist;
    return P2_OK;
}

/* T = [s 0 -s cx; 0 s -s cy; 0 0 1]: x^ = T x */
P2_API int p2_normalize_points(p2_mat3 *t, size_t n, const double *xy, const double *w)
{
    P2_REQUIRE(t && xy && n >= 1);
    P2_REQUIRE_FINITE(xy, 2 * n);
    int rc = p2__check_weights(n, w);
    if (rc != P2_OK)
        return rc;
    double cx, cy, s;
    rc = p2__condition(&cx, &cy, &s, n, xy, w);
    if (rc != P2_OK)
        return rc;
    p2_mat3 r = {{{s, 0.0, -s * cx}, {0.0, s, -s * cy}, {0.0, 0.0, 1.0}}};
    *t = r;
    return P2_OK;
}

double p2__det_ratio(const p2_mat3 *a)
{
    double scale = 0.0;
    for (int k = 0; k < 9; k++)
        scale = fmax(scale, fabs(a->m[k / 3][k % 3]));
    if (scale == 0.0)
        return 0.0;
    p2_mat3 b;
    for (int k = 0; k < 9; k++)
        b.m[k / 3][k % 3] = a->m[k / 3][k % 3] / scale;
    double det;
    if (p2_mat3_det(&det, &b) != P2_OK)
        return 0.0;
    double norm = p2__norm(&b.m[0][0], 9);
    return fabs(det) * 3.0 * sqrt(3.0) / (norm * norm * norm);
}

/*
 * Td^-1 hc Ts with Ts = [s 0 -s cx; 0 s -s cy; 0 0 1] and
 * Td^-1 = [1/ds 0 dcx; 0 1/ds dcy; 0 0 1]; as h is homogeneous, Ts is used
 * as Ts / s = [1 0 -cx; 0 1 -cy; 0 0 1/s] and Td^-1 as ds Td^-1.
 */
int p2__denormalize(p2_mat3 *h, const p2_mat3 *hc,
                    double cx, double cy, double s,
                    double dcx, double dcy, double ds)
{
    p2_mat3 a, b;
    for (int i = 0; i < 3; i++) {
        a.m[i][0] = hc->m[i][0];
        a.m[i][1] = hc->m[i][1];
        a.m[i][2] = hc->m[i][2] / s - cx * hc->m[i][0] - cy * hc->m[i][1];
    }
    for (int j = 0; j < 3; j++) {
        b.m[0][j] = a.m[0][j] + ds * dcx * a.m[2][j];
        b.m[1][j] = a.m[1][j] + ds * dcy * a.m[2][j];
        b.m[2][j] = ds * a.m[2][j];
    }
    return p2_mat3_normalize(h, &b);
}
