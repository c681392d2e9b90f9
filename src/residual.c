/*
 * residual.c — the error of correspondences under a homography.
 *
 * Range (p2geom(3)): each residual is a distance computed without squares
 * (p2__hypot, and the Sampson error on its terms scaled by a power of two), and
 * the RMS is scaled by the largest residual, so that a finite distance is
 * returned as such whatever its size; one beyond DBL_MAX is P2_ERANGE, never
 * Inf, and an overflow or underflow is never taken for an ideal point.
 *
 * Speed: each correspondence is first tried the quick way, its squared
 * residual by plain squares; only one whose square leaves the
 * safe range [2^-900, 2^900], where no square overflowed and an underflowed
 * one is negligible, is computed again the careful way (careful()).  Both
 * apply the same ideal test, so they agree on every decision.
 */
#include <float.h>
#include <string.h>

#include "residual.h"

/* ---- the careful way: distances without squares -------------------------- */

/* Distance from (u, v) to the image (a/c, b/c) of a mapped point. */
static double dist(const double hx[3], double u, double v)
{
    return p2__hypot(hx[0] / hx[2] - u, hx[1] / hx[2] - v);
}

/*
 * The Sampson error sqrt(e^T (J J^T)^-1 e) (residual.h).  Each row i of
 * (e, J) is scaled by its own power of two 2^-k_i: with K = diag(2^-k_i),
 * (K e)^T (K J J^T K)^-1 (K e) = e^T (J J^T)^-1 e, so the error is
 * unchanged, and the entries of J J^T neither overflow for points near
 * 1e154 nor underflow for an H whose rows differ by 1e274; -1 only when
 * J J^T is singular, i.e. H x ideal.
 */
static double sampson(const double h[9], double x, double y, double u, double v)
{
    struct p2__sampson t;
    p2__sampson_terms(&t, h, x, y, u, v);
    /* the rows (e_i, J_i), J_i without its zero: J_1 = (j11, j12, 0, c),
     * J_2 = (j21, j22, -c, 0); M is formed again from the scaled rows */
    double r[2][4] = {{t.e1, t.j11, t.j12, t.c}, {t.e2, t.j21, t.j22, -t.c}};
    if (!p2__all_finite(r[0], 8))
        return INFINITY;
    for (int i = 0; i < 2; i++) /* by the exponent of J_i: e_i may be far larger */
        p2__scale_down(r[i], r[i], 4, p2__exponent(r[i] + 1, 3));
    double m0 = r[0][1] * r[0][1] + r[0][2] * r[0][2] + r[0][3] * r[0][3];
    double m1 = r[0][1] * r[1][1] + r[0][2] * r[1][2];
    double m2 = r[1][1] * r[1][1] + r[1][2] * r[1][2] + r[1][3] * r[1][3];
    double det = m0 * m2 - m1 * m1;
    if (!(det > 0.0))
        return -1.0;
    /* e^T M^-1 e with M^-1 = [m22 -m12; -m12 m11] / det, as a distance,
     * on e scaled by 2^-g (g the exponent of its larger entry): the squares
     * of e, far larger than J's, neither overflow nor underflow */
    double e[2] = {r[0][0], r[1][0]};
    int g = p2__exponent(e, 2);
    p2__scale_down(e, e, 2, g);
    double num = m2 * e[0] * e[0] - 2.0 * m1 * e[0] * e[1] + m0 * e[1] * e[1];
    return p2__ldexp(sqrt(fmax(num, 0.0)) / sqrt(det), g);
}

/* ---- the quick way: squares, no scaling ---------------------------------- */

/* is r2 a square the quick way can be trusted with? (see the top) */
static inline int safe2(double r2) { return r2 >= 0x1p-900 && r2 <= 0x1p900; }

static inline double dist2(const double hx[3], double u, double v)
{
    double du = hx[0] / hx[2] - u, dv = hx[1] / hx[2] - v;
    return du * du + dv * dv;
}

/* is t (>= 0) within [2^-200, 2^200]? */
static inline int moderate(double t) { return t >= 0x1p-200 && t <= 0x1p200; }

/*
 * The squared Sampson error e^T M^-1 e (residual.h), where it can be taken
 * by plain products: M's diagonal and e moderate, det M >= 2^-400, and the
 * numerator >= 2^-600, so that a product that underflowed (at most
 * 2^200 2^-1022) is negligible in it; NaN otherwise (the careful way decides).
 */
static inline double sampson2(const double h[9], double x, double y, double u, double v)
{
    struct p2__sampson t;
    p2__sampson_terms(&t, h, x, y, u, v);
    double det = t.m11 * t.m22 - t.m12 * t.m12;
    double num = t.m22 * t.e1 * t.e1 - 2.0 * t.m12 * t.e1 * t.e2 + t.m11 * t.e2 * t.e2;
    if (!(moderate(t.m11) && moderate(t.m22) && p2__max(fabs(t.e1), fabs(t.e2)) <= 0x1p200
          && det >= 0x1p-400 && num >= 0x1p-600))
        return NAN;
    return num / det;
}

/* ---- both ways ----------------------------------------------------------- */

/*
 * The residual of correspondence i, or -1 when a point it needs is mapped
 * to infinity (one ideal test for both ways).  quick: its square by plain
 * squares, exact to rounding where safe2() holds and anything else where
 * it does not; else the careful way, the distance without squares.  hn is
 * H / |H|_F, adj = adj(H) maps the second image back (adj(H) = det(H) H^-1
 * is H^-1 as a map of P^2).
 */
P2_INLINE double measure(int metric, int quick, const double hn[9], const double adj[9],
                         const double *s, const double *d, const double *shat)
{
    double x = s[0], y = s[1], u = d[0], v = d[1], hx[3], back[3];
    switch (metric) {
    case P2_METRIC_ALGEBRAIC: { /* (e1, e2) of residual.h */
        p2__map_xy(hx, hn, x, y);
        double e1 = v * hx[2] - hx[1], e2 = hx[0] - u * hx[2];
        return quick ? e1 * e1 + e2 * e2 : p2__hypot(e1, e2);
    }
    case P2_METRIC_TRANSFER:
        p2__map_xy(hx, hn, x, y);
        if (p2__ideal_mapped(hx[2], hn + 6, x, y))
            return -1.0;
        return quick ? dist2(hx, u, v) : dist(hx, u, v);
    case P2_METRIC_SYMMETRIC:
        p2__map_xy(hx, hn, x, y);
        p2__map_xy(back, adj, u, v);
        if (p2__ideal_mapped(hx[2], hn + 6, x, y) || p2__ideal_mapped(back[2], adj + 6, u, v))
            return -1.0;
        return quick ? dist2(hx, u, v) + dist2(back, x, y)
                     : p2__hypot(dist(hx, u, v), dist(back, x, y));
    case P2_METRIC_SAMPSON:
        p2__map_xy(hx, hn, x, y);
        if (p2__ideal_mapped(hx[2], hn + 6, x, y))
            return -1.0;
        return quick ? sampson2(hn, x, y, u, v) : sampson(hn, x, y, u, v);
    default: { /* P2_METRIC_REPROJECTION */
        p2__map_xy(hx, hn, shat[0], shat[1]);
        if (p2__ideal_mapped(hx[2], hn + 6, shat[0], shat[1]))
            return -1.0;
        double dx = shat[0] - x, dy = shat[1] - y;
        return quick ? dx * dx + dy * dy + dist2(hx, u, v)
                     : p2__hypot(p2__hypot(dx, dy), dist(hx, u, v));
    }
    }
}

/* the careful way, out of the quick loop */
static P2_COLD double careful(int metric, const double hn[9], const double adj[9],
                              const double *s, const double *d, const double *shat)
{
    return measure(metric, 0, hn, adj, s, d, shat);
}

/*
 * H^-1 must exist.  The determinant ratio 3^(3/2) |det| / |.|_F^3 is
 * 1/cond-like and zero to rounding means singular (p2_mat3_inverse), but
 * taken on H itself it also measures the units: the H of data at scale c,
 * S H' S^-1 with S = diag(c, c, 1), has a ratio near 1/c^2 for a regular
 * H'.  So it is taken on D1 H D2, the rows and then the columns of H scaled
 * by powers of two to a largest entry in [0.5, 1) (exact; det changes by
 * a power of two only), which undoes any such S.
 */
static int balance(p2_mat3 *b, int er[3], int ec[3], const double h[9])
{
    p2_mat3 r, t, a;
    memcpy(a.m, h, sizeof a.m);
    p2__scale_rows3(&r, er, &a);
    p2__transpose3(&t.m[0][0], &r.m[0][0]);
    p2__scale_rows3(&r, ec, &t);
    p2__transpose3(&b->m[0][0], &r.m[0][0]);
    return p2__det_ratio(b) > P2_ROUND_DET3;
}

/*
 * adj(H), up to a positive factor, from the balanced B = D1 H D2
 * (D1 = diag(2^-er_i), D2 = diag(2^-ec_j)): adj(B) = adj(D2) adj(H)
 * adj(D1), so adj(H) ~ D2 adj(B) D1, entry (i, j) = 2^-(ec_i + er_j)
 * adj(B)_ij, brought to a largest entry in [0.5, 1).  The products of H's
 * own entries would underflow for the H of data far from the origin.
 */
static void adj_balanced(double adj[9], const p2_mat3 *b, const int er[3], const int ec[3])
{
    double a[9];
    int k[9], top = INT_MIN;
    p2__adj3(a, &b->m[0][0]);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            k[3 * i + j] = -(ec[i] + er[j]);
            if (a[3 * i + j] != 0.0) {
                int e = p2__exponent(&a[3 * i + j], 1) + k[3 * i + j];
                top = e > top ? e : top;
            }
        }
    for (int q = 0; q < 9; q++)
        adj[q] = top == INT_MIN ? 0.0 : p2__ldexp(a[q], k[q] - top);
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
    if (src_hat) /* given, it is an input of every metric: checked alike */
        P2_REQUIRE_FINITE(src_hat, 2 * n);

    /* every metric is a property of H as a point of P^8: work with H/|H|_F */
    double norm = p2__norm(&h->m[0][0], 9), hn[9], adj[9] = {0};
    if (norm == 0.0)
        return P2_EDEGENERATE;
    for (int k = 0; k < 9; k++) { /* an entry lost below DBL_MIN is a range error */
        hn[k] = h->m[k / 3][k % 3] / norm;
        if (h->m[k / 3][k % 3] != 0.0 && !(fabs(hn[k]) >= DBL_MIN))
            return P2_ERANGE;
    }
    if (metric == P2_METRIC_SYMMETRIC) {
        p2_mat3 b;
        int er[3], ec[3];
        if (!balance(&b, er, ec, hn))
            return P2_EDEGENERATE;
        adj_balanced(adj, &b, er, ec);
    }

    /* RMS = sqrt(sum r_i^2 / n), checked in one pass; per_point is
     * written by a second, only on success, which also gives the RMS as
     * r_max sqrt(sum (r_i / r_max)^2 / n), clear of overflow, when the
     * squares leave the range (r_max beyond 2^+-500, or the sum overflows).
     * A quick square is within [2^-900, 2^900]: r_max is the larger of the
     * careful residuals' maximum and the root of the quick squares'. */
    double big = 0.0, big2 = 0.0, sum = 0.0;
    for (size_t i = 0; i < n; i++) {
        const double *sh = src_hat ? src_hat + 2 * i : NULL;
        double r2 = measure(metric, 1, hn, adj, src + 2 * i, dst + 2 * i, sh);
        if (r2 < 0.0)
            return P2_EIDEAL;
        if (safe2(r2)) {
            big2 = p2__max(big2, r2);
        } else {
            double r = careful(metric, hn, adj, src + 2 * i, dst + 2 * i, sh);
            if (r < 0.0)
                return P2_EIDEAL;
            if (!isfinite(r))
                return P2_ERANGE;
            big = p2__max(big, r);
            r2 = r * r;
        }
        sum += r2;
    }
    big = p2__max(big, sqrt(big2));
    int rescale = !(isfinite(sum) && big <= 0x1p500 && (big >= 0x1p-500 || big == 0.0));
    double out = sqrt(sum / (double)n), ssq = 0.0;
    if (rescale || per_point) {
        for (size_t i = 0; i < n; i++) {
            const double *sh = src_hat ? src_hat + 2 * i : NULL;
            double r2 = measure(metric, 1, hn, adj, src + 2 * i, dst + 2 * i, sh);
            double r = safe2(r2) ? sqrt(r2) : careful(metric, hn, adj, src + 2 * i, dst + 2 * i, sh);
            if (per_point)
                per_point[i] = r;
            if (rescale)
                ssq += (r / big) * (r / big);
        }
        if (rescale)
            out = big * sqrt(ssq / (double)n);
    }
    *rms = out;
    return P2_OK;
}
