/*
 * normalize.c — Hartley conditioning (condition.h): the similarity that
 * moves a point set's centroid to the origin and its mean distance from it
 * to sqrt(2), for every kind of point set the estimators condition, with
 * one degeneracy rule and one overflow-safe slow path.
 */
#include "internal.h"
#include "condition.h"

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
 * The general path, over any point set: point k of m is (x, y) of weight
 * the return of at(ctx, k, &x, &y) (0: left out).  Inlined into each
 * constructor, at() with it.
 */
typedef double point_at(const void *ctx, size_t k, double *x, double *y);

/*
 * The weighted mean distance to (mx, my) in units of the largest offset,
 * for spreads where ex^2 + ey^2 overflows (beyond about 1e154) or
 * underflows (below about 1e-154): the one slow path of the conditioning.
 */
P2_INLINE double mean_distance_scaled(point_at *at, const void *ctx, size_t m,
                                      double mx, double my)
{
    double big = 0.0, sw = 0.0, d = 0.0, x, y;
    for (size_t k = 0; k < m; k++)
        if (at(ctx, k, &x, &y) != 0.0)
            big = p2__max(big, p2__max(fabs(x - mx), fabs(y - my)));
    if (!(big > 0.0) || !isfinite(big))
        return big;
    double pre = p2__prescale(big), inv = 1.0 / (big * pre);
    for (size_t k = 0; k < m; k++) {
        double wk = at(ctx, k, &x, &y);
        if (wk == 0.0)
            continue;
        double ex = (x - mx) * pre * inv, ey = (y - my) * pre * inv;
        d += wk * sqrt(ex * ex + ey * ey);
        sw += wk;
    }
    return d / sw * big;
}

/*
 * The rule of condition.h, for the mean distance d of the points to the
 * centroid (mx, my), spread the sum of their offsets from the first point:
 * *s = target / d, P2_EDEGENERATE when the points coincide, P2_ERANGE when
 * they are distinct but s is beyond the range of a double (a spread of
 * subnormal size) or d is (a spread beyond DBL_MAX).
 */
static inline int scale_of(double *s, double d, double spread, double mx, double my,
                           double target)
{
    double pos = p2__max(fabs(mx), fabs(my));
    if (spread == 0.0 || !(d > P2_ROUND_SUM * pos))
        return P2_EDEGENERATE;
    if (!isfinite(d) || !isfinite(target / d))
        return P2_ERANGE;
    *s = target / d;
    return P2_OK;
}

/*
 * The weighted centroid when the plain sums overflow (coordinates near
 * DBL_MAX): the sums of 2^-e x, e the exponent of the largest coordinate,
 * scaled back.  P2_ERANGE if the centroid itself is not finite.
 */
static int centroid_scaled(double *mx, double *my, point_at *at, const void *ctx, size_t m)
{
    double big = 0.0, x, y, sw = 0.0, sx = 0.0, sy = 0.0;
    for (size_t k = 0; k < m; k++)
        if (at(ctx, k, &x, &y) != 0.0)
            big = p2__max(big, p2__max(fabs(x), fabs(y)));
    int e = p2__exponent(&big, 1);
    for (size_t k = 0; k < m; k++) {
        double wk = at(ctx, k, &x, &y);
        sw += wk;
        sx += wk * p2__ldexp(x, -e);
        sy += wk * p2__ldexp(y, -e);
    }
    *mx = p2__ldexp(sx / sw, e);
    *my = p2__ldexp(sy / sw, e);
    return isfinite(*mx) && isfinite(*my) ? P2_OK : P2_ERANGE;
}

/*
 * Two passes: the first sums the weighted coordinates, the second measures
 * the spread around that centroid and corrects the centroid by the weighted
 * mean residual (which removes most of the first pass's rounding).  line:
 * points of P^1 (y = 0), whose distances are |x - c|, brought to 1.
 */
P2_INLINE int condition_general(p2__sim2 *t, point_at *at, const void *ctx, size_t m,
                                int line)
{
    const double target = line ? 1.0 : sqrt(2.0);
    double sw = 0.0, sx = 0.0, sy = 0.0, x, y, fx = 0.0, fy = 0.0;
    int any = 0;
    for (size_t k = 0; k < m; k++) {
        double wk = at(ctx, k, &x, &y);
        if (wk == 0.0)
            continue;
        if (!any)
            fx = x, fy = y, any = 1;
        sw += wk;
        sx += wk * x;
        sy += wk * y;
    }
    if (!any || !(sw > 0.0))
        return P2_EDEGENERATE;
    double mx = sx / sw, my = line ? 0.0 : sy / sw;
    int rc;
    if ((!isfinite(mx) || !isfinite(my))
        && (rc = centroid_scaled(&mx, &my, at, ctx, m)) != P2_OK)
        return rc;
    double dx = 0.0, dy = 0.0, dist = 0.0, off = 0.0;
    for (size_t k = 0; k < m; k++) {
        double wk = at(ctx, k, &x, &y);
        if (wk == 0.0)
            continue;
        double ex = x - mx, ey = line ? 0.0 : y - my;
        dx += wk * ex;
        dy += wk * ey;
        dist += wk * (line ? fabs(ex) : sqrt(ex * ex + ey * ey));
        off += line ? fabs(x - fx) : fabs(x - fx) + fabs(y - fy);
    }
    dist /= sw;
    if (off != 0.0 && !(dist >= DBL_MIN && dist <= DBL_MAX))
        dist = mean_distance_scaled(at, ctx, m, mx, my);
    double s;
    if ((rc = scale_of(&s, dist, off, mx, my, target)) != P2_OK)
        return rc;
    t->cx = mx + dx / sw;
    t->cy = my + dy / sw;
    t->s = s;
    return P2_OK;
}

/* the weights are used as w 2^-wexp (p2__weights_exponent) */
struct points { const double *xy, *w; const size_t *idx; int wexp; };

static inline double at_point(const void *ctx, size_t k, double *x, double *y)
{
    const struct points *p = ctx;
    size_t i = p->idx ? p->idx[k] : k;
    *x = p->xy[2 * i];
    *y = p->xy[2 * i + 1];
    return p->w ? p2__ldexp(p->w[i], -p->wexp) : 1.0;
}

static inline double at_p1(const void *ctx, size_t k, double *x, double *y)
{
    const struct points *p = ctx;
    *x = p->xy[k];
    *y = 0.0;
    return p->w ? p2__ldexp(p->w[k], -p->wexp) : 1.0;
}

/*
 * The unweighted (n, 2) points, the hot path of every estimator: the rule
 * and the passes of condition_general, with the sums split in four
 * interleaved partial sums (x, y of even and odd points) so that the
 * additions overlap and vectorise.
 */
P2_CLONES static int condition_plain(p2__sim2 *t, size_t n, const double *xy)
{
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
    struct points all = {xy, NULL, NULL, 0};
    int rc;
    if ((!isfinite(mx) || !isfinite(my))
        && (rc = centroid_scaled(&mx, &my, at_point, &all, n)) != P2_OK)
        return rc;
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
    if (spread != 0.0 && !(d >= DBL_MIN && d <= DBL_MAX))
        d = mean_distance_scaled(at_point, &all, n, mx, my);
    double s;
    if ((rc = scale_of(&s, d, spread, mx, my, sqrt(2.0))) != P2_OK)
        return rc;
    t->cx = mx + ((dx[0] + dx[1]) + (dx[2] + dx[3])) / (double)n;
    t->cy = my + ((dy[0] + dy[1]) + (dy[2] + dy[3])) / (double)n;
    t->s = s;
    return P2_OK;
}

int p2__sim2_points(p2__sim2 *t, size_t n, const double *xy, const double *w)
{
    if (!w)
        return condition_plain(t, n, xy);
    struct points p = {xy, w, NULL, p2__weights_exponent(n, w)};
    return condition_general(t, at_point, &p, n, 0);
}

int p2__sim2_select(p2__sim2 *t, const p2__sel *sel, const double *xy)
{
    if (!sel->idx)
        return p2__sim2_points(t, sel->m, xy, sel->w);
    int e = sel->wexp;
    if (sel->w && !e) /* the largest selected weight */
        for (size_t k = 0; k < sel->m; k++) {
            int ek = p2__exponent(&sel->w[sel->idx[k]], 1);
            e = k == 0 || ek > e ? ek : e;
        }
    struct points p = {xy, sel->w, sel->idx, e};
    return condition_general(t, at_point, &p, sel->m, 0);
}

int p2__sim2_line(p2__sim2 *t, size_t n, const double *x, const double *w)
{
    struct points p = {x, w, NULL, p2__weights_exponent(n, w)};
    p2__sim2 r;
    int rc = condition_general(&r, at_p1, &p, n, 1);
    if (rc == P2_OK)
        r.cy = 0.0, *t = r;
    return rc;
}

struct homogeneous { const double *x; double tol; };

static inline double at_homogeneous(const void *ctx, size_t k, double *x, double *y)
{
    const struct homogeneous *p = ctx;
    const double *u = p->x + 3 * k;
    if (p2__ideal_point(u, p->tol))
        return *x = *y = 0.0;
    *x = u[0] / u[2];
    *y = u[1] / u[2];
    return isfinite(*x) && isfinite(*y) ? 1.0 : 0.0;
}

int p2__sim2_homogeneous(p2__sim2 *t, size_t n, const double *x, double tol)
{
    struct homogeneous p = {x, tol};
    return condition_general(t, at_homogeneous, &p, n, 0);
}

struct mixed { const double *xy, *l; size_t np; };

/* A point, or the foot of the perpendicular from the origin to a line
 * l = (a, b, c), l first scaled by a power of two (exact) to a largest
 * entry in [0.5, 1) so that a^2 + b^2 neither overflows nor underflows;
 * none (weight 0) for the line at infinity (or the zero vector). */
static inline double at_mixed(const void *ctx, size_t k, double *x, double *y)
{
    const struct mixed *p = ctx;
    if (k < p->np) {
        *x = p->xy[2 * k];
        *y = p->xy[2 * k + 1];
        return 1.0;
    }
    double l[3];
    p2__scale_down(l, p->l + 3 * (k - p->np), 3, p2__exponent(p->l + 3 * (k - p->np), 3));
    double n2 = l[0] * l[0] + l[1] * l[1];
    *x = *y = 0.0;
    if (n2 == 0.0)
        return 0.0;
    *x = -l[2] * l[0] / n2;
    *y = -l[2] * l[1] / n2;
    return isfinite(*x) && isfinite(*y) ? 1.0 : 0.0;
}

int p2__sim2_points_lines(p2__sim2 *t, size_t np, const double *xy, size_t nl,
                          const double *l)
{
    struct mixed p = {xy, l, np};
    return condition_general(t, at_mixed, &p, np + nl, 0);
}

/* l^ = T^-T l for T = [s 0 -s cx; 0 s -s cy; 0 0 1], scaled to unit norm:
 * T^-T = [1/s 0 0; 0 1/s 0; cx cy 1], and s T^-T l = (a, b, s (a cx + b cy + c)). */
int p2__sim2_apply_line(double out[3], const double *line, const p2__sim2 *t)
{
    double l[3];
    p2__scale_down(l, line, 3, p2__exponent(line, 3));
    double m[3] = {l[0], l[1], t->s * (l[0] * t->cx + l[1] * t->cy + l[2])};
    double norm = p2__norm3(m);
    if (norm == 0.0)
        return P2_EDEGENERATE;
    for (int k = 0; k < 3; k++)
        out[k] = m[k] / norm;
    return P2_OK;
}

void p2__sim2_unmap(double *out, const double *hc, const p2__sim2 *ts,
                    const p2__sim2 *td)
{
    double a[9];
    for (int i = 0; i < 3; i++) {
        a[3 * i] = hc[3 * i];
        a[3 * i + 1] = hc[3 * i + 1];
        a[3 * i + 2] = hc[3 * i + 2] / ts->s - ts->cx * hc[3 * i] - ts->cy * hc[3 * i + 1];
    }
    for (int j = 0; j < 3; j++) {
        out[j] = a[j] + td->s * td->cx * a[6 + j];
        out[3 + j] = a[3 + j] + td->s * td->cy * a[6 + j];
        out[6 + j] = td->s * a[6 + j];
    }
}

/*
 * Does h = b / |b| (b = Td^-1 hc Ts as computed) still hold hc at unit
 * norm?  Where the data lie far from the origin, or very near it at a tiny
 * scale, the entries of b span more than the doubles hold at unit norm and
 * the smallest become subnormal or zero (p2_homography_dlt(3), Range).
 * The part lost, L_k = |b_k - |b| h_k| over those entries, is weighed
 * against b itself in the conditioned frame, both carried there by the
 * frames' absolute values (no cancellation, so the frames' own condition
 * does not count): P2_ERANGE when |Td| L |Ts^-1| exceeds HOLD_TOL times
 * |Td| |b| |Ts^-1|.  An entry that is rounding noise of the solve weighs
 * about DBL_EPSILON; a vanishing line or a translation lost weighs O(1).
 */
#define HOLD_TOL 0x1p-26 /* sqrt(DBL_EPSILON) */
static int holds(const p2_mat3 *h, const double b[9], double norm, const p2__sim2 *ts,
                 const p2__sim2 *td)
{
    double lost[9], mag[9];
    int any = 0;
    for (int k = 0; k < 9; k++) {
        double hk = (&h->m[0][0])[k];
        lost[k] = fabs(hk) < DBL_MIN ? fabs(b[k] - hk * norm) : 0.0;
        any |= lost[k] > 0.0;
        mag[k] = fabs(b[k]);
    }
    if (!any)
        return 1;
    /* |Td| M |Ts^-1| for M >= 0: the inverse frames with centres of the
     * signs that make every term of p2__sim2_unmap add */
    p2__sim2 its = p2__sim2_inverse(ts), itd = p2__sim2_inverse(td);
    its.cx = -fabs(its.cx), its.cy = -fabs(its.cy);
    itd.cx = fabs(itd.cx), itd.cy = fabs(itd.cy);
    p2__sim2_unmap(lost, lost, &its, &itd);
    p2__sim2_unmap(mag, mag, &its, &itd);
    return p2__maxabs(lost, 9) <= HOLD_TOL * p2__maxabs(mag, 9);
}

/*
 * Can H = b / |b| carry the map to the precision asked?  Each entry of H is
 * rounded (relative DBL_EPSILON / 2), and so, when the data lie far from
 * the origin, are the large terms h_i1 x + h_i2 y + h_i3 and w whose
 * difference is the image: at a point x of the data (the source centre, 2
 * RMS radii out) the image x' = u / w moves by about
 *     eps (|h_1| |x| + |x'| |h_3| |x|) / |w|,
 * |h_k| |x| = |h_k1| |x| + |h_k2| |y| + |h_k3|, whatever the arithmetic
 * that evaluates it (the rounding is in H itself).  w and x' at the centre
 * are exact from the conditioned hc: b (cs) = (s' / s) (hc_13 / s' +
 * cx' hc_33, ..., hc_33).  P2_ERANGE when that motion exceeds RANGE_TOL of the
 * second image's spread (a millipixel on a 1000-pixel image): the data
 * 900 pixels wide at an offset of 1e9 with a perspective of 1e-4 per
 * pixel, where H at unit norm is wrong by 0.05 pixel (p2_homography_dlt(3),
 * Range).  A centre mapped near the line at infinity (hc_33 ~ 0) is not
 * judged here.
 */
#define RANGE_TOL 1e-6
static int carries(const p2_mat3 *bm, const p2_mat3 *hc, const p2__sim2 *ts, const p2__sim2 *td)
{
    const double *b = &bm->m[0][0];
    double g33 = hc->m[2][2];
    if (!(fabs(g33) > 1e-3 * p2__maxabs(&hc->m[0][0], 9)))
        return 1;
    double r = 2.0 / ts->s;
    double x = fabs(ts->cx) + r, y = fabs(ts->cy) + r;
    double row[3];
    for (int i = 0; i < 3; i++)
        row[i] = fabs(b[3 * i]) * x + fabs(b[3 * i + 1]) * y + fabs(b[3 * i + 2]);
    double w = td->s * g33 / ts->s; /* b's w at the centre */
    double xc = fabs(td->cx) + fabs(hc->m[0][2] / (td->s * g33));
    double yc = fabs(td->cy) + fabs(hc->m[1][2] / (td->s * g33));
    double ex = (row[0] + xc * row[2]) / fabs(w), ey = (row[1] + yc * row[2]) / fabs(w);
    double e = DBL_EPSILON * (ex > ey ? ex : ey);
    return e <= RANGE_TOL / td->s;
}

int p2__denormalize(p2_mat3 *h, const p2_mat3 *hc, const p2__sim2 *ts, const p2__sim2 *td)
{
    p2_mat3 b, out;
    p2__sim2_unmap(&b.m[0][0], &hc->m[0][0], ts, td);
    /* the canonical representative (kernel3.h; p2_mat3_normalize's rule,
     * without a call up to the geometry layer) */
    if (!p2__all_finite(&b.m[0][0], 9))
        return P2_ENONFINITE;
    if (!carries(&b, hc, ts, td))
        return P2_ERANGE;
    if (!p2__normalize_n(&out.m[0][0], &b.m[0][0], 9))
        return P2_EDEGENERATE;
    /* out = +-b / |b|: the sign is p2__normalize_n's */
    double norm = p2__norm(&b.m[0][0], 9);
    if ((&b.m[0][0])[p2__argmax_abs(&b.m[0][0], 9)] < 0.0)
        norm = -norm;
    if (!holds(&out, (const double *)b.m, norm, ts, td))
        return P2_ERANGE;
    *h = out;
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
    p2__sim2 r;
    if ((rc = p2__sim2_points(&r, n, xy, w)) != P2_OK)
        return rc;
    p2__sim2_matrix(t, &r);
    return P2_OK;
}
