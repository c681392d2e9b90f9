/* residual.c — the error of correspondences under a homography. */
#include <string.h>

#include "residual.h"

/* Squared distance from (u, v) to the image (a/c, b/c) of a mapped point. */
static double dist2(const double hx[3], double u, double v)
{
    double du = hx[0] / hx[2] - u, dv = hx[1] / hx[2] - v;
    return du * du + dv * dv;
}

/*
 * The squared residual of correspondence i, or -1 when a point it needs
 * is mapped to infinity.  hn is H / |H|_F, adj = adj(H) maps the second
 * image back (adj(H) = det(H) H^-1 is H^-1 as a map of P^2).
 */
static double residual2(int metric, const double hn[9], const double adj[9],
                        const double *s, const double *d, const double *shat)
{
    double x = s[0], y = s[1], u = d[0], v = d[1], hx[3], back[3], r2;
    struct p2__sampson t;
    switch (metric) {
    case P2_METRIC_ALGEBRAIC:
        p2__sampson_terms(&t, hn, x, y, u, v);
        return t.e1 * t.e1 + t.e2 * t.e2;
    case P2_METRIC_TRANSFER:
        p2__map_xy(hx, hn, x, y);
        return p2__ideal_mapped(hx[2], hn + 6, x, y) ? -1.0 : dist2(hx, u, v);
    case P2_METRIC_SYMMETRIC:
        p2__map_xy(hx, hn, x, y);
        p2__map_xy(back, adj, u, v);
        if (p2__ideal_mapped(hx[2], hn + 6, x, y) || p2__ideal_mapped(back[2], adj + 6, u, v))
            return -1.0;
        return dist2(hx, u, v) + dist2(back, x, y);
    case P2_METRIC_SAMPSON:
        p2__map_xy(hx, hn, x, y);
        if (p2__ideal_mapped(hx[2], hn + 6, x, y))
            return -1.0;
        r2 = p2__sampson2(hn, x, y, u, v);
        return r2;
    default: /* P2_METRIC_REPROJECTION */
        p2__map_xy(hx, hn, shat[0], shat[1]);
        if (p2__ideal_mapped(hx[2], hn + 6, shat[0], shat[1]))
            return -1.0;
        return (shat[0] - x) * (shat[0] - x) + (shat[1] - y) * (shat[1] - y)
             + dist2(hx, u, v);
    }
}

P2_API int p2_residuals(double *rms, double *per_point, const p2_mat3 *h, size_t n,
                        const double *src, const double *dst, const double *src_hat,
                        int metric)
{
    P2_REQUIRE(rms && h && src && dst && n >= 1);
    P2_REQUIRE(metric >= P2_METRIC_ALGEBRAIC && metric <= P2_METRIC_REPROJECTION);
    P2_REQUIRE(metric != P2_METRIC_REPROJECTION || src_hat);
    P2_REQUIRE(n <= ((size_t)-1) / (2 * sizeof(double)));
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(src, 2 * n);
    P2_REQUIRE_FINITE(dst, 2 * n);
    if (metric == P2_METRIC_REPROJECTION)
        P2_REQUIRE_FINITE(src_hat, 2 * n);

    /* every metric is a property of H as a point of P^8: work with H/|H|_F */
    double norm = p2__norm(&h->m[0][0], 9), hn[9], adj[9];
    if (norm == 0.0)
        return P2_EDEGENERATE;
    for (int k = 0; k < 9; k++)
        hn[k] = h->m[k / 3][k % 3] / norm;
    p2__adj3(adj, hn);
    if (metric == P2_METRIC_SYMMETRIC) {
        /* H^-1 must exist: 3^(3/2) |det| / |H|_F^3 (= |det hn| scaled) is
         * 1/cond-like and zero to rounding means singular (p2_mat3_inverse) */
        double det = hn[0] * adj[0] + hn[1] * adj[3] + hn[2] * adj[6];
        if (!(fabs(det) * 3.0 * sqrt(3.0) > P2_ROUND_DET3))
            return P2_EDEGENERATE;
    }

    /* two passes, so that per_point is written only on success */
    double sum = 0.0;
    for (size_t i = 0; i < n; i++) {
        double r2 = residual2(metric, hn, adj, src + 2 * i, dst + 2 * i,
                              src_hat ? src_hat + 2 * i : NULL);
        if (r2 < 0.0)
            return P2_EIDEAL;
        sum += r2;
    }
    if (per_point)
        for (size_t i = 0; i < n; i++)
            per_point[i] = sqrt(residual2(metric, hn, adj, src + 2 * i, dst + 2 * i,
                                          src_hat ? src_hat + 2 * i : NULL));
    *rms = sqrt(sum / (double)n);
    return P2_OK;
}
