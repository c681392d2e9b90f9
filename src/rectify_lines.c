/*
 * rectify_lines.c — the imaged dual conic of the circular points C*' from
 * imaged pairs of lines that are orthogonal in the world plane.
 *
 * Lines l, m orthogonal in the world satisfy l^T C* m = 0 with
 * C* = diag(1, 1, 0); in the image, l'^T C*' m' = 0, one linear equation in
 * the six entries of the symmetric C*' = [a b/2 d/2; b/2 c e/2; d/2 e/2 f]:
 *     (l1 m1, (l1 m2 + l2 m1)/2, l2 m2, (l1 m3 + l3 m1)/2, (l2 m3 + l3 m2)/2,
 *      l3 m3) . (a, b, c, d, e, f) = 0.
 * Five pairs in general position give C*' as the null vector of the 5 x 6
 * system; more give the least-squares one (smallest singular vector).
 *
 * Conditioned: with T the similarity that centres and scales the feet of
 * the lines (the points of each line nearest the origin), lines become
 * T^-T l (each then of unit norm), the solution C*_T = T C*' T^T, and
 * C*' = T^-1 C*_T T^-T.
 */
#include "internal.h"
#include <stdlib.h>

#include "svd.h"

/* the foot of the perpendicular from the origin, -l3 (l1, l2) / (l1^2 + l2^2) */
static int foot(double out[2], const double *l)
{
    double n = hypot(l[0], l[1]);
    if (!(n > 0.0))
        return P2_EIDEAL; /* the line at infinity: no finite point */
    double a = l[0] / n, b = l[1] / n, c = l[2] / n;
    out[0] = -c * a;
    out[1] = -c * b;
    return P2_OK;
}

/* l' = T^-T l for T = [s 0 -s cx; 0 s -s cy; 0 0 1]: T^-T = [1/s 0 0; 0 1/s 0;
 * cx cy 1], scaled by s, then l' / |l'| */
static void condition_line(double out[3], const p2_mat3 *t, const double *l)
{
    double s = t->m[0][0], cx = -t->m[0][2] / s, cy = -t->m[1][2] / s;
    double r[3] = {l[0], l[1], s * (cx * l[0] + cy * l[1] + l[2])};
    double n = p2__norm3(r);
    for (int i = 0; i < 3; i++)
        out[i] = r[i] / n;
}

P2_API int p2_dual_conic_from_orthogonal_lines(p2_mat3 *dual, size_t n, const double *lines,
                                               double tol)
{
    P2_REQUIRE(dual && lines && n >= 5);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(lines, 6 * n);
    /* the feet, for the conditioning similarity */
    double *feet = malloc(4 * n * sizeof *feet);
    if (!feet)
        return P2_ENOMEM;
    int rc = P2_OK;
    for (size_t i = 0; i < 2 * n && rc == P2_OK; i++)
        rc = foot(feet + 2 * i, lines + 3 * i);
    p2_mat3 t;
    if (rc == P2_OK)
        rc = p2_normalize_points(&t, 2 * n, feet, NULL);
    free(feet);
    if (rc != P2_OK)
        return rc;
    p2__qr q;
    p2__qr_init(&q, 6);
    for (size_t i = 0; i < n; i++) {
        double l[3], m[3];
        condition_line(l, &t, lines + 6 * i);
        condition_line(m, &t, lines + 6 * i + 3);
        const double row[6] = {l[0] * m[0], 0.5 * (l[0] * m[1] + l[1] * m[0]), l[1] * m[1],
                               0.5 * (l[0] * m[2] + l[2] * m[0]),
                               0.5 * (l[1] * m[2] + l[2] * m[1]), l[2] * m[2]};
        p2__qr_add(&q, row);
    }
    p2__qr_flush(&q);
    double v[6], s[6];
    /* the full SVD of R: with five pairs R is exactly singular */
    double rr[36];
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            rr[6 * i + j] = q.r[i][j];
    rc = p2__svd_smallest(v, s, 6, 6, rr);
    if (rc != P2_OK)
        return rc;
    /* a second null direction: the pairs do not determine C*' */
    if (!(s[4] > tol * s[0]))
        return P2_EDEGENERATE;
    p2_mat3 ct;
    rc = p2_conic_from_coeffs(&ct, v);
    if (rc != P2_OK)
        return rc;
    /* C*' = T^-1 C*_T T^-T, T^-1 = [1/s 0 cx; 0 1/s cy; 0 0 1] */
    double sc = t.m[0][0], cx = -t.m[0][2] / sc, cy = -t.m[1][2] / sc;
    const p2_mat3 ti = {{{1.0 / sc, 0, cx}, {0, 1.0 / sc, cy}, {0, 0, 1}}};
    p2_mat3 tit, a, c;
    if (p2_mat3_transpose(&tit, &ti) != P2_OK || p2_mat3_mul(&a, &ti, &ct) != P2_OK
        || p2_mat3_mul(&c, &a, &tit) != P2_OK)
        return P2_EDEGENERATE;
    /* unit Frobenius norm, the sign of positive trace (positive
     * semi-definite for exact data) */
    rc = p2_mat3_normalize(&a, &c);
    if (rc != P2_OK)
        return rc;
    if (a.m[0][0] + a.m[1][1] + a.m[2][2] < 0.0)
        for (int i = 0; i < 9; i++)
            (&a.m[0][0])[i] = -(&a.m[0][0])[i];
    *dual = a;
    return P2_OK;
}
