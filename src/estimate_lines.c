/*
 * estimate_lines.c — homographies from line correspondences, and from a mix
 * of point and line correspondences, by the normalised DLT.
 *
 * A line maps as l' = H^-T l HZ (2.6), that is l ~ H^T l': each line pair
 * gives l x (H^T l') = 0, two independent equations linear in the entries
 * of H, as each point pair gives x' x (H x) = 0.  Both kinds of rows are
 * written in one conditioned frame (points x^ = T x, lines l^ = T^-T l) and
 * folded into one streaming QR, whose R has the singular values of the
 * whole system.
 */
#include "internal.h"
#include "estimate_dlt.h"
#include "orient.h"

/*
 * The two independent rows of a x (H^T b) = 0 in the entries h_ij of H
 * (row-major): (H^T b)_j = sum_i h_ij b_i, and component k of the cross
 * product is a_p g_q - a_q g_p, (p, q) = (k+1, k+2) mod 3.  Row m, for m the
 * largest |a_m|, is the one dropped: the other two involve a_m and are
 * independent.
 */
static void line_rows(p2__qr *q, const double a[3], const double b[3])
{
    int m = p2__argmax_abs(a, 3);
    for (int k = 0; k < 3; k++) {
        if (k == m)
            continue;
        int p = (k + 1) % 3, r = (k + 2) % 3;
        double row[9] = {0};
        for (int i = 0; i < 3; i++) {
            row[3 * i + r] += a[p] * b[i];
            row[3 * i + p] -= a[r] * b[i];
        }
        p2__qr_add(q, row);
    }
}

/* [p 0 -u p] and [0 p -v p] for the conditioned pair (x, y) -> (u, v) */
static void point_rows(p2__qr *q, double x, double y, double u, double v)
{
    double r1[9] = {x, y, 1.0, 0.0, 0.0, 0.0, -u * x, -u * y, -u};
    double r2[9] = {0.0, 0.0, 0.0, x, y, 1.0, -v * x, -v * y, -v};
    p2__qr_add(q, r1);
    p2__qr_add(q, r2);
}

/* the correspondence i: a point pair (i < n) or a line pair */
static int mixed_rows(p2__qr *q, const p2__dlt *d, size_t lo, size_t hi)
{
    const p2__sim2 *ts = &d->ts, *td = &d->td;
    for (size_t k = lo; k < hi; k++) {
        size_t i = p2__sel_at(&d->sel, k);
        if (i < d->n) {
            point_rows(q, ts->s * (d->src[2 * i] - ts->cx), ts->s * (d->src[2 * i + 1] - ts->cy),
                       td->s * (d->dst[2 * i] - td->cx), td->s * (d->dst[2 * i + 1] - td->cy));
            continue;
        }
        double a[3], b[3];
        i -= d->n;
        /* a zero vector is not a line */
        if (p2__sim2_apply_line(a, d->src2 + 3 * i, ts) != P2_OK
            || p2__sim2_apply_line(b, d->dst2 + 3 * i, td) != P2_OK)
            return P2_EDEGENERATE;
        line_rows(q, a, b); /* l^ ~ H^^T l^' */
    }
    return P2_OK;
}

/* the union of the points and of the feet of the lines (condition.h) */
static int mixed_condition(p2__sim2 *t, const p2__dlt *d, int side)
{
    return p2__sim2_points_lines(t, d->n, side ? d->dst : d->src, d->n2,
                                 side ? d->dst2 : d->src2);
}

const p2__dlt_model p2__dlt_mixed = {2, 3, 9, mixed_condition, mixed_rows, NULL};

/* the natural form's scale for lines alone: h33 judged at the corners
 * c + (+-1, +-1) / s of their conditioning t (the feet of the lines: the
 * data's own place and size, so the rule moves with the frame as it does
 * for points) */
static int natural_scale_lines(p2_mat3 *h, const p2__sim2 *t, double tol)
{
    const double k = 1.0 / t->s;
    const double corners[8] = {t->cx - k, t->cy - k, t->cx + k, t->cy - k,
                               t->cx - k, t->cy + k, t->cx + k, t->cy + k};
    return p2__natural_scale(h, 4, corners, tol);
}

P2_API int p2_homography_mixed(p2_mat3 *h, p2_dlt_info *info,
                               size_t np, const double *src_xy, const double *dst_xy,
                               size_t nl, const double *src_lines, const double *dst_lines,
                               double tol)
{
    P2_REQUIRE(h);
    P2_REQUIRE(np == 0 || (src_xy && dst_xy));
    P2_REQUIRE(nl == 0 || (src_lines && dst_lines));
    P2_REQUIRE(np + nl >= 4);
    P2_REQUIRE(!info || info->size >= P2_DLT_INFO_V1_SIZE);
    P2_REQUIRE_TOL(tol);
    p2__dlt d = {src_xy, dst_xy, src_lines, dst_lines, np, nl, {np + nl, NULL, NULL, 0}, 0,
                 {0, 0, 1}, {0, 0, 1}};
    double sv[9], v[9];
    p2_mat3 r;
    int rc = p2__dlt_solve(v, sv, &d, &p2__dlt_mixed, info ? 0.0 : tol);
    /* oriented by the finish (points and lines), then the natural form's
     * scale (orient.h), for the points or for the lines' conditioning */
    if (rc == P2_OK && (rc = p2__dlt_finish(&r, info, sv, v, 9, tol, &d)) == P2_OK &&
        (rc = np > 0 ? p2__natural_scale(&r, np, src_xy, tol)
                     : natural_scale_lines(&r, &d.ts, tol)) == P2_OK)
        *h = r;
    return rc;
}

P2_API int p2_homography_lines(p2_mat3 *h, p2_dlt_info *info, size_t n,
                               const double *src, const double *dst, double tol)
{
    P2_REQUIRE(src && dst);
    return p2_homography_mixed(h, info, 0, NULL, NULL, n, src, dst, tol);
}
