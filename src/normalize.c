/*
 * normalize.c — Hartley conditioning: the similarity that moves a point set's
 * centroid to the origin and its mean distance from it to sqrt(2).  Every
 * linear estimator works on conditioned coordinates, so that the entries of
 * its design matrix are of one magnitude whatever the units of the data.
 */
#include <float.h>

#include "internal.h"
#include "estimate_internal.h"


/*
 * x - x is 0 for a finite x and NaN for NaN and infinities, and a sum with
 * a NaN is NaN: eight independent partial sums, no branch per element, so
 * that the check of a long array vectorises.
 */
P2_CLONES int p2__finite_array(const double *a, size_t n)
{
    double s[8] = {0};
    size_t i = 0;
    for (; i + 8 <= n; i += 8)
        for (int l = 0; l < 8; l++)
            s[l] += a[i + l] - a[i + l];
    for (; i < n; i++)
        s[0] += a[i] - a[i];
    return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7])) == 0.0;
}

int p2__check_weights(size_t n, const double *w)
{
    if (!w)
        return P2_OK;
    P2_REQUIRE_FINITE_ARRAY(w, n);
    for (size_t i = 0; i < n; i++)
        if (w[i] < 0.0)
            return P2_EINVAL;
    return P2_OK;
}

/*
 * The weighted mean distance to (mx, my) in units of the largest offset,
 * for spreads where ex^2 + ey^2 overflows (beyond about 1e154) or
 * underflows (below about 1e-154): the slow path of the conditioning.
 */
static double mean_distance_scaled(size_t n, const double *xy, const double *w,
                                   double mx, double my)
{
    double big = 0.0, sw = 0.0, d = 0.0;
    for (size_t i = 0; i < n; i++)
        if (!w || w[i] != 0.0)
            big = p2__max(big, p2__max(fabs(xy[2 * i] - mx), fabs(xy[2 * i + 1] - my)));
    if (!(big > 0.0) || !isfinite(big))
        return big;
    /* a subnormal big is brought up by 2^600 first (exact): 1/big overflows */
    double pre = big < DBL_MIN ? 0x1p600 : 1.0, k = 1.0 / (big * pre);
    for (size_t i = 0; i < n; i++) {
        double wi = w ? w[i] : 1.0;
        if (wi == 0.0)
            continue;
        double ex = (xy[2 * i] - mx) * pre * k, ey = (xy[2 * i + 1] - my) * pre * k;
        d += wi * sqrt(ex * ex + ey * ey);
        sw += wi;
    }
    return d / sw * big;
}

/*
 * Two passes: the first sums the weighted coordinates, the second measures
 * the spread around that centroid and corrects the centroid by the weighted
 * mean residual (which removes most of the first pass's rounding).  The
 * points coincide when all of them equal the first one exactly, or when
 * their spread is at the rounding level of their position.
 */
static int condition_weighted(double *cx, double *cy, double *s,
                              size_t n, const double *xy, const double *w)
{
    double sw = 0.0, sx = 0.0, sy = 0.0;
    size_t first = n;
    for (size_t i = 0; i < n; i++) {
        if (w[i] == 0.0)
            continue;
        if (first == n)
            first = i;
        sw += w[i];
        sx += w[i] * xy[2 * i];
        sy += w[i] * xy[2 * i + 1];
    }
    if (first == n || !(sw > 0.0) || !isfinite(sx) || !isfinite(sy))
        return P2_EDEGENERATE;
    double mx = sx / sw, my = sy / sw;
    double dx = 0.0, dy = 0.0, dist = 0.0, off = 0.0;
    const double fx = xy[2 * first], fy = xy[2 * first + 1];
    for (size_t i = 0; i < n; i++) {
        if (w[i] == 0.0)
            continue;
        double ex = xy[2 * i] - mx, ey = xy[2 * i + 1] - my;
        dx += w[i] * ex;
        dy += w[i] * ey;
        dist += w[i] * sqrt(ex * ex + ey * ey);
        off += fabs(xy[2 * i] - fx) + fabs(xy[2 * i + 1] - fy);
    }
    dist /= sw;
    if (off != 0.0 && !(dist >= DBL_MIN && dist <= DBL_MAX))
        dist = mean_distance_scaled(n, xy, w, mx, my);
    double pos = fabs(mx) > fabs(my) ? fabs(mx) : fabs(my);
    if (off == 0.0 || !(dist > 8.0 * DBL_EPSILON * pos) || !isfinite(dist)
        || !isfinite(sqrt(2.0) / dist))
        return P2_EDEGENERATE;
    *cx = mx + dx / sw;
    *cy = my + dy / sw;
    *s = sqrt(2.0) / dist;
    return P2_OK;
}

/*
 * The same without weights, the hot path of every estimator: the sums are
 * split in four interleaved partial sums (x, y of even and odd points) so
 * that the additions overlap and vectorise.
 */
P2_CLONES int p2__condition(double *cx, double *cy, double *s,
                            size_t n, const double *xy, const double *w)
{
    if (w)
        return condition_weighted(cx, cy, s, n, xy, w);
    if (n == 0)
        return P2_EDEGENERATE;
    double acc[8] = {0};
    size_t m = 2 * n, k = 0;
    for (; k + 8 <= m; k += 8)
        for (int l = 0; l < 8; l++)
            acc[l] += xy[k + l];
    for (; k < m; k++)
        acc[k % 2] += xy[k];
    double mx = ((acc[0] + acc[2]) + (acc[4] + acc[6])) / (double)n;
    double my = ((acc[1] + acc[3]) + (acc[5] + acc[7])) / (double)n;
    if (!isfinite(mx) || !isfinite(my))
        return P2_EDEGENERATE;
    const double fx = xy[0], fy = xy[1];
    double dx[4] = {0}, dy[4] = {0}, dist[4] = {0}, off[4] = {0};
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        /* separate loops of four: each one vectorises (the roots too, as
         * the library is built without errno from libm) */
        double ex[4], ey[4], r[4];
        for (int l = 0; l < 4; l++) {
            ex[l] = xy[2 * (i + l)] - mx;
            ey[l] = xy[2 * (i + l) + 1] - my;
        }
        for (int l = 0; l < 4; l++)
            r[l] = sqrt(ex[l] * ex[l] + ey[l] * ey[l]);
        for (int l = 0; l < 4; l++) {
            dx[l] += ex[l];
            dy[l] += ey[l];
            dist[l] += r[l];
            off[l] += fabs(xy[2 * (i + l)] - fx) + fabs(xy[2 * (i + l) + 1] - fy);
        }
    }
    for (; i < n; i++) {
        double ex = xy[2 * i] - mx, ey = xy[2 * i + 1] - my;
        dx[0] += ex;
        dy[0] += ey;
        dist[0] += sqrt(ex * ex + ey * ey);
        off[0] += fabs(xy[2 * i] - fx) + fabs(xy[2 * i + 1] - fy);
    }
    double d = ((dist[0] + dist[1]) + (dist[2] + dist[3])) / (double)n;
    double spread = (off[0] + off[1]) + (off[2] + off[3]);
    /* the squares overflowed or underflowed: the distances again, scaled */
    if (spread != 0.0 && !(d >= DBL_MIN && d <= DBL_MAX))
        d = mean_distance_scaled(n, xy, NULL, mx, my);
    double pos = fabs(mx) > fabs(my) ? fabs(mx) : fabs(my);
    if (spread == 0.0 || !(d > 8.0 * DBL_EPSILON * pos) || !isfinite(d)
        || !isfinite(sqrt(2.0) / d))
        return P2_EDEGENERATE;
    *cx = mx + ((dx[0] + dx[1]) + (dx[2] + dx[3])) / (double)n;
    *cy = my + ((dy[0] + dy[1]) + (dy[2] + dy[3])) / (double)n;
    *s = sqrt(2.0) / d;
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
    P2_REQUIRE_FINITE_ARRAY(xy, 2 * n);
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
        scale = p2__max(scale, fabs(a->m[k / 3][k % 3]));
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
