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
#include "condition.h"
#include "svd.h"

P2_API int p2_dual_conic_from_orthogonal_lines(p2_mat3 *dual, size_t n, const double *lines,
                                               double tol)
{
    P2_REQUIRE(dual && lines && n >= 5);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(lines, 6 * n);
    /* a line at infinity has no foot to condition it by */
    for (size_t i = 0; i < 2 * n; i++)
        if (p2__ideal_line(lines + 3 * i, 0.0))
            return P2_EIDEAL;
    p2__sim2 t;
    int rc = p2__sim2_points_lines(&t, 0, NULL, 2 * n, lines);
    if (rc != P2_OK)
        return rc;
    p2__qr q;
    p2__qr_init(&q, 6);
    for (size_t i = 0; i < n; i++) {
        double l[3], m[3];
        if (p2__sim2_apply_line(l, lines + 6 * i, &t) != P2_OK
            || p2__sim2_apply_line(m, lines + 6 * i + 3, &t) != P2_OK)
            return P2_EIDEAL; /* unreachable: l1 = l2 = 0 was refused */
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
    /* C*' = T^-1 C*_T T^-T */
    p2__sim2 inv = p2__sim2_inverse(&t);
    p2_mat3 ti, tit, a, c;
    p2__sim2_matrix(&ti, &inv);
    p2__transpose3(&tit.m[0][0], &ti.m[0][0]);
    p2__congruence3(&c.m[0][0], &tit.m[0][0], &ct.m[0][0]);
    /* unit Frobenius norm, the sign of positive trace (positive
     * semi-definite for exact data) */
    rc = p2_mat3_normalize(&a, &c);
    if (rc != P2_OK)
        return rc;
    if (a.m[0][0] + a.m[1][1] + a.m[2][2] < 0.0)
        p2__negate(&a.m[0][0], 9);
    *dual = a;
    return P2_OK;
}

/*
 * After an affine rectification (the imaged line at infinity back at
 * (0, 0, 1), p2_rectify_affine) the dual conic is C*' = [S 0; 0^T 0], S = K K^T
 * the symmetric 2 x 2 of the remaining affinity K, and a pair l, m
 * orthogonal in the world gives
 *     (l1, l2) S (m1, m2)^T = 0:  (l1 m1, l1 m2 + l2 m1, l2 m2) . (s11, s12, s22) = 0,
 * which only the directions (l1, l2) and (m1, m2) enter: two pairs give S
 * as the null vector of the 2 x 3 system, more the least-squares one.
 * Each direction is scaled to unit length (the equation is homogeneous in
 * each line), so the rows are O(1) whatever the image's scale or position.
 */
static int unit_direction(double d[2], const double *l)
{
    double s = fmax(fabs(l[0]), fabs(l[1]));
    if (s == 0.0)
        return P2_EIDEAL;
    double a = l[0] / s, b = l[1] / s, r = sqrt(a * a + b * b);
    d[0] = a / r;
    d[1] = b / r;
    return P2_OK;
}

P2_API int p2_dual_conic_from_orthogonal_lines_affine(p2_mat3 *dual, size_t n,
                                                      const double *lines, double tol)
{
    P2_REQUIRE(dual && lines && n >= 2);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(lines, 6 * n);
    p2__qr q;
    p2__qr_init(&q, 3);
    for (size_t i = 0; i < n; i++) {
        double l[2], m[2];
        if (unit_direction(l, lines + 6 * i) != P2_OK || unit_direction(m, lines + 6 * i + 3) != P2_OK)
            return P2_EIDEAL; /* a line at infinity has no direction */
        const double row[3] = {l[0] * m[0], l[0] * m[1] + l[1] * m[0], l[1] * m[1]};
        p2__qr_add(&q, row);
    }
    p2__qr_flush(&q);
    double rr[9], v[3], s[3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            rr[3 * i + j] = q.r[i][j];
    int rc = p2__svd_smallest(v, s, 3, 3, rr);
    if (rc != P2_OK)
        return rc;
    /* a second null direction: the pairs do not determine S */
    if (!(s[1] > tol * s[0]))
        return P2_EDEGENERATE;
    /* S positive definite, its smaller eigenvalue above tol times the
     * larger: det S > tol (trace S)^2 bounds it (det = l1 l2,
     * trace = l1 + l2), else no affinity K K^T = S exists */
    double tr = v[0] + v[2], det = v[0] * v[2] - v[1] * v[1];
    if (!(det > tol * tr * tr))
        return P2_EDEGENERATE;
    double k = (tr > 0.0 ? 1.0 : -1.0) / sqrt(v[0] * v[0] + 2.0 * v[1] * v[1] + v[2] * v[2]);
    p2_mat3 c = {{{k * v[0], k * v[1], 0.0}, {k * v[1], k * v[2], 0.0}, {0.0, 0.0, 0.0}}};
    *dual = c;
    return P2_OK;
}
