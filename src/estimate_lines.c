/*
 * estimate_lines.c — homographies from line correspondences, and from a mix
 * of point and line correspondences, by the normalised DLT.
 *
 * A line maps as l' = H^-T l (2.6), that is l ~ H^T l': each line pair
 * gives l x (H^T l') = 0, two independent equations linear in the entries
 * of H, as each point pair gives x' x (H x) = 0.  Both kinds of rows are
 * written in one conditioned frame (points x^ = T x, lines l^ = T^-T l) and
 * folded into one streaming QR, whose R has the singular values of the
 * whole system.
 */
#include <float.h>
#include <string.h>

#include "internal.h"
#include "estimate_internal.h"
#include "scale.h"
#include "svd.h"

/* A line is homogeneous: l and k l are the same line.  Each one is used
 * scaled by a power of two (exact) to a largest entry in [0.5, 1), so that
 * a^2 + b^2 and the conditioned line neither overflow nor underflow at any
 * scale of the input. */
static void line_scaled(double out[3], const double *l)
{
    p2__scale_down(out, l, 3, p2__exponent(l, 3));
}

/* The foot of the perpendicular from the origin to l = (a, b, c); 0 if l is
 * the line at infinity (or the zero vector, already refused). */
static int foot(double *x, double *y, const double *l)
{
    double n2 = l[0] * l[0] + l[1] * l[1];
    if (n2 == 0.0)
        return 0;
    *x = -l[2] * l[0] / n2;
    *y = -l[2] * l[1] / n2;
    return isfinite(*x) && isfinite(*y);
}

/*
 * Hartley conditioning of the union of the points and of the feet of the
 * lines (the point of each line nearest the origin stands for it): the
 * centroid c and the scale s of the mean distance sqrt(2).
 */
int p2__condition_mixed(double *cx, double *cy, double *s, size_t np, const double *xy,
                        size_t nl, const double *l)
{
    double sx = 0.0, sy = 0.0, x, y;
    size_t count = 0;
    for (size_t i = 0; i < np; i++, count++) {
        sx += xy[2 * i];
        sy += xy[2 * i + 1];
    }
    double ls[3];
    for (size_t i = 0; i < nl; i++) {
        line_scaled(ls, l + 3 * i);
        if (foot(&x, &y, ls)) {
            sx += x;
            sy += y;
            count++;
        }
    }
    if (count == 0)
        return P2_EDEGENERATE;
    double mx = sx / (double)count, my = sy / (double)count, dist = 0.0;
    if (!isfinite(mx) || !isfinite(my))
        return P2_EDEGENERATE;
    for (size_t i = 0; i < np; i++)
        dist += hypot(xy[2 * i] - mx, xy[2 * i + 1] - my);
    for (size_t i = 0; i < nl; i++) {
        line_scaled(ls, l + 3 * i);
        if (foot(&x, &y, ls))
            dist += hypot(x - mx, y - my);
    }
    dist /= (double)count;
    if (!(dist > 8.0 * DBL_EPSILON * fmax(fabs(mx), fabs(my))) || !isfinite(dist))
        return P2_EDEGENERATE;
    *cx = mx;
    *cy = my;
    *s = sqrt(2.0) / dist;
    return P2_OK;
}

/* l^ = T^-T l for T = [s 0 -s cx; 0 s -s cy; 0 0 1], scaled to unit norm:
 * T^-T = [1/s 0 0; 0 1/s 0; cx cy 1], and s T^-T l = (a, b, s (a cx + b cy + c)). */
int p2__condition_line(double out[3], const double *line, double cx, double cy, double s)
{
    double l[3];
    line_scaled(l, line);
    double m[3] = {l[0], l[1], s * (l[0] * cx + l[1] * cy + l[2])};
    double norm = p2__norm3(m);
    if (norm == 0.0)
        return P2_EDEGENERATE;
    for (int k = 0; k < 3; k++)
        out[k] = m[k] / norm;
    return P2_OK;
}

/*
 * The two independent rows of a x (H^T b) = 0 in the entries h_ij of H
 * (row-major): (H^T b)_j = sum_i h_ij b_i, and component k of the cross
 * product is a_p g_q - a_q g_p, (p, q) = (k+1, k+2) mod 3.  Row m, for m the
 * largest |a_m|, is the one dropped: the other two involve a_m and are
 * independent.
 */
static void line_rows(p2__qr *q, const double a[3], const double b[3])
{
    int m = 0;
    for (int k = 1; k < 3; k++)
        if (fabs(a[k]) > fabs(a[m]))
            m = k;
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
    if (np) {
        P2_REQUIRE_FINITE_ARRAY(src_xy, 2 * np);
        P2_REQUIRE_FINITE_ARRAY(dst_xy, 2 * np);
    }
    if (nl) {
        P2_REQUIRE_FINITE_ARRAY(src_lines, 3 * nl);
        P2_REQUIRE_FINITE_ARRAY(dst_lines, 3 * nl);
    }
    double cx, cy, s, dcx, dcy, ds;
    int rc;
    if ((rc = p2__condition_mixed(&cx, &cy, &s, np, src_xy, nl, src_lines)) != P2_OK)
        return rc;
    if ((rc = p2__condition_mixed(&dcx, &dcy, &ds, np, dst_xy, nl, dst_lines)) != P2_OK)
        return rc;
    p2__qr q;
    p2__qr_init(&q, 9);
    for (size_t i = 0; i < np; i++)
        point_rows(&q, s * (src_xy[2 * i] - cx), s * (src_xy[2 * i + 1] - cy),
                   ds * (dst_xy[2 * i] - dcx), ds * (dst_xy[2 * i + 1] - dcy));
    for (size_t i = 0; i < nl; i++) {
        double a[3], b[3];
        /* a zero vector is not a line */
        if (p2__condition_line(a, src_lines + 3 * i, cx, cy, s) != P2_OK
            || p2__condition_line(b, dst_lines + 3 * i, dcx, dcy, ds) != P2_OK)
            return P2_EDEGENERATE;
        line_rows(&q, a, b); /* l^ ~ H^^T l^' */
    }
    p2__qr_flush(&q);
    double sv[9], v[9];
    if ((rc = p2__svd_smallest_tri(v, sv, 9, &q.r[0][0])) != P2_OK)
        return rc;
    return p2__dlt_finish(h, info, sv, v, 9, tol, cx, cy, s, dcx, dcy, ds);
}

P2_API int p2_homography_lines(p2_mat3 *h, p2_dlt_info *info, size_t n,
                               const double *src, const double *dst, double tol)
{
    P2_REQUIRE(src && dst);
    return p2_homography_mixed(h, info, 0, NULL, NULL, n, src, dst, tol);
}
