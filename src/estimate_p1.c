/*
 * estimate_p1.c — the homography of the projective line P^1 (section 2.5)
 * from n >= 3 correspondences of finite points x -> x', by the normalised
 * DLT; exact for n = 3.
 */
#include <string.h>

#include "internal.h"
#include "estimate_internal.h"
#include "svd.h"

/*
 * x' = (h11 x + h12) / (h21 x + h22) gives, for the conditioned pair
 * (x, u), one row  [x  1  -u x  -u] h = 0  in h = (h11, h12, h21, h22).
 * The 4-column streaming QR keeps memory O(1); the SVD of its R gives the
 * singular values of the whole n x 4 system.
 */
P2_API int p2_p1_homography_dlt(p2_mat2 *h, p2_dlt_info *info, size_t n,
                                const double *src, const double *dst, const double *w,
                                double tol)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE(n >= 3);
    P2_REQUIRE(!info || info->size >= P2_DLT_INFO_V1_SIZE);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE_ARRAY(src, n);
    P2_REQUIRE_FINITE_ARRAY(dst, n);
    int rc = p2__check_weights(n, w);
    if (rc != P2_OK)
        return rc;
    double c, s, dc, ds;
    if ((rc = p2__condition1(&c, &s, n, src, w)) != P2_OK)
        return rc;
    if ((rc = p2__condition1(&dc, &ds, n, dst, w)) != P2_OK)
        return rc;
    p2__qr q;
    p2__qr_init(&q, 4);
    for (size_t i = 0; i < n; i++) {
        double sw = 1.0;
        if (w) {
            if (w[i] == 0.0)
                continue;
            sw = sqrt(w[i]);
        }
        double x = s * (src[i] - c), u = ds * (dst[i] - dc);
        double row[4] = {sw * x, sw, -sw * u * x, -sw * u};
        p2__qr_add(&q, row);
    }
    p2__qr_flush(&q);
    double r[16], sv[4], v[4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r[4 * i + j] = q.r[i][j];
    if ((rc = p2__svd_smallest_tri(v, sv, 4, r)) != P2_OK)
        return rc;
    /* a pencil of solutions (rank < 3), or only a singular map */
    if (!(sv[0] > 0.0) || !(sv[2] > tol * sv[0]))
        return P2_EDEGENERATE;
    /* 2 |det| / |H|_F^2 = 2 s1 s2 / (s1^2 + s2^2), in [0, 1] */
    double det = v[0] * v[3] - v[1] * v[2];
    double fro2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3];
    if (!(2.0 * fabs(det) > tol * fro2) || det == 0.0)
        return P2_EDEGENERATE;
    /* H = Td^-1 H^ Ts, Ts ~ [1 -c; 0 1/s], ds Td^-1 = [1 ds dc; 0 ds] */
    double a[2][2] = {{v[0], v[1] / s - c * v[0]}, {v[2], v[3] / s - c * v[2]}};
    double b[2][2] = {{a[0][0] + ds * dc * a[1][0], a[0][1] + ds * dc * a[1][1]},
                      {ds * a[1][0], ds * a[1][1]}};
    /* unit Frobenius norm, the entry of largest magnitude positive */
    double norm = p2__norm(&b[0][0], 4);
    int big = 0;
    for (int k = 1; k < 4; k++)
        if (fabs(b[k / 2][k % 2]) > fabs(b[big / 2][big % 2]))
            big = k;
    double k = (b[big / 2][big % 2] < 0.0 ? -1.0 : 1.0) / norm;
    if (info) {
        int rank = 0;
        for (int i = 0; i < 4; i++)
            rank += sv[i] > tol * sv[0];
        info->sigma_min = sv[3];
        info->sigma_next = sv[2];
        info->sigma_max = sv[0];
        info->rank = rank;
    }
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            h->m[i][j] = b[i][j] * k;
    return P2_OK;
}
