/*
 * estimate.c — homographies from point correspondences: the exact
 * 4-point solve and the normalised direct linear transformation (DLT).
 */
#include <string.h>

#include "internal.h"
#include "estimate_internal.h"
#include "svd.h"

/* ---- the exact 4-point homography: projective bases ----------------- */

/* det [a b c] of three points (x, y, 1): twice the signed triangle area */
static double area2(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/*
 * The frame of four points p (8 doubles): their centroid c and spread sp
 * (largest coordinate distance to c), the conditioned points
 * q_i = (p_i - c) / sp, and the matrix F = X diag(l) that maps the
 * canonical frame e1, e2, e3, (1, 1, 1) to q1..q4 (up to scale), where
 * X = [q1 q2 q3] and l = adj(X) q4 (Cramer's rule).
 * l_i and det X are the doubled areas of the four triangles of the
 * quadruple; it is in general position when none of them vanishes.  The
 * test compares the smallest with the largest: a ratio of areas, invariant
 * under every affinity, hence under scale and translation.
 */
static int frame(double f[3][3], double adjx[3][3], double *cx, double *cy, double *sp,
                 const double *p, double tol, int want_adj)
{
    double mx = 0.25 * (p[0] + p[2] + p[4] + p[6]);
    double my = 0.25 * (p[1] + p[3] + p[5] + p[7]);
    double s = 0.0;
    for (int i = 0; i < 4; i++)
        s = fmax(s, fmax(fabs(p[2 * i] - mx), fabs(p[2 * i + 1] - my)));
    if (!(s > 0.0))
        return P2_EDEGENERATE;
    double q[8], k = 1.0 / s;
    for (int i = 0; i < 4; i++) {
        q[2 * i] = (p[2 * i] - mx) * k;
        q[2 * i + 1] = (p[2 * i + 1] - my) * k;
    }
    const double *q1 = q, *q2 = q + 2, *q3 = q + 4, *q4 = q + 6;
    double d = area2(q1, q2, q3);
    double l1 = area2(q4, q2, q3), l2 = area2(q1, q4, q3), l3 = area2(q1, q2, q4);
    double lo = fmin(fmin(fabs(d), fabs(l1)), fmin(fabs(l2), fabs(l3)));
    double hi = fmax(fmax(fabs(d), fabs(l1)), fmax(fabs(l2), fabs(l3)));
    if (!(lo > tol * hi) || lo == 0.0)
        return P2_EDEGENERATE;
    if (want_adj) {
        /* adj(F) = adj(diag l) adj(X) ∝ diag(l2 l3, l1 l3, l1 l2) adj(X):
         * the inverse of F up to scale, no division */
        const double n1 = l2 * l3, n2 = l1 * l3, n3 = l1 * l2;
        /* row i of adj X is the cross product of the other two columns
         * of X, (q_j, 1) x (q_k, 1), in cyclic order */
        double c23[3] = {q2[1] - q3[1], q3[0] - q2[0], q2[0] * q3[1] - q3[0] * q2[1]};
        double c31[3] = {q3[1] - q1[1], q1[0] - q3[0], q3[0] * q1[1] - q1[0] * q3[1]};
        double c12[3] = {q1[1] - q2[1], q2[0] - q1[0], q1[0] * q2[1] - q2[0] * q1[1]};
        for (int j = 0; j < 3; j++) {
            adjx[0][j] = n1 * c23[j];
            adjx[1][j] = n2 * c31[j];
            adjx[2][j] = n3 * c12[j];
        }
    } else {
        const double l[3] = {l1, l2, l3};
        const double *col[3] = {q1, q2, q3};
        for (int j = 0; j < 3; j++) {
            f[0][j] = col[j][0] * l[j];
            f[1][j] = col[j][1] * l[j];
            f[2][j] = l[j];
        }
    }
    *cx = mx;
    *cy = my;
    *sp = s;
    return P2_OK;
}

/*
 * H = B A^-1 (the projective-basis method): A and B map the canonical frame
 * to the source and the destination quadruples; computed on the
 * conditioned quadruples and denormalised.  No allocation, no LAPACK.
 */
P2_API int p2_homography_4pt(p2_mat3 *h, const double *src, const double *dst, double tol)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(src, 8);
    P2_REQUIRE_FINITE(dst, 8);
    double a_inv[3][3], b[3][3], unused[3][3];
    double cx, cy, s, dcx, dcy, ds;
    int rc = frame(unused, a_inv, &cx, &cy, &s, src, tol, 1);
    if (rc != P2_OK)
        return rc;
    rc = frame(b, unused, &dcx, &dcy, &ds, dst, tol, 0);
    if (rc != P2_OK)
        return rc;
    p2_mat3 hc;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            hc.m[i][j] = b[i][0] * a_inv[0][j] + b[i][1] * a_inv[1][j] + b[i][2] * a_inv[2][j];
    /* conditioned x^ = (x - c) / s: the scale of Ts is 1/s */
    return p2__denormalize(h, &hc, cx, cy, 1.0 / s, dcx, dcy, 1.0 / ds);
}

/* ---- the normalised DLT ------------------------------------------- */

/*
 * x'_i = H x_i gives, for the conditioned pair (x, y, 1) -> (x', y', 1),
 * the two rows of section 2.3's equations
 *     [p^T  0^T  -x' p^T]  h = 0,     [0^T  p^T  -y' p^T]  h = 0,
 * with p = (x, y, 1) and h the rows of H.  Both rows share p, so the
 * 2n x 9 matrix A = [P 0 -XP; 0 P -YP] (X, Y the diagonals of x', y') is
 * determined by the n x 9 matrix B = [P  -XP  -YP].  Its streaming QR gives
 * R = [R11 R12 R13; 0 R22 R23; 0 0 R33], and since P, -XP, -YP are
 * Q [R11; 0; 0], Q [R12; R22; 0], Q [R13; R23; R33],
 *     A^T A = M^T M,   M = [R11 0 R12; 0 0 R22; 0 R11 R13; 0 0 R23; 0 0 R33]
 * (15 x 9): the singular values and vectors of A are those of M.  Time
 * O(n), memory O(1), and no normal equations.
 */
static void dlt_rows(p2__qr *q, size_t n, const double *src, const double *dst,
                     const double *w, double cx, double cy, double s,
                     double dcx, double dcy, double ds)
{
    for (size_t i = 0; i < n; i++) {
        double sw = 1.0;
        if (w) {
            if (w[i] == 0.0)
                continue;
            sw = sqrt(w[i]);
        }
        double x = s * (src[2 * i] - cx), y = s * (src[2 * i + 1] - cy);
        double u = ds * (dst[2 * i] - dcx), v = ds * (dst[2 * i + 1] - dcy);
        double px = sw * x, py = sw * y;
        const int r = q->rows;
        q->blk[0][r] = px;
        q->blk[1][r] = py;
        q->blk[2][r] = sw;
        q->blk[3][r] = -u * px;
        q->blk[4][r] = -u * py;
        q->blk[5][r] = -u * sw;
        q->blk[6][r] = -v * px;
        q->blk[7][r] = -v * py;
        q->blk[8][r] = -v * sw;
        if (++q->rows == P2_QR_BLOCK)
            p2__qr_flush(q);
    }
    p2__qr_flush(q);
}

static void dlt_system(double m[15][9], const p2__qr *q)
{
    memset(m, 0, 15 * 9 * sizeof m[0][0]);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            m[i][j] = q->r[i][j];              /* R11 */
            m[i][6 + j] = q->r[i][3 + j];      /* R12 */
            m[3 + i][6 + j] = q->r[3 + i][3 + j]; /* R22 */
            m[6 + i][3 + j] = q->r[i][j];      /* R11 */
            m[6 + i][6 + j] = q->r[i][6 + j];  /* R13 */
            m[9 + i][6 + j] = q->r[3 + i][6 + j]; /* R23 */
            m[12 + i][6 + j] = q->r[6 + i][6 + j]; /* R33 */
        }
}

/*
 * The common end of the homography DLTs: sv are the 9 singular values of
 * the conditioned system, v the singular vector of the smallest.  A second
 * vanishing singular value (rank < 8) means the data leave a pencil of
 * solutions; a singular conditioned H means they admit only a degenerate
 * map (e.g. three collinear points sent to non-collinear ones).
 */
int p2__dlt_finish(p2_mat3 *h, p2_dlt_info *info, const double *sv, const double *v,
                   int unknowns, double tol,
                   double cx, double cy, double s, double dcx, double dcy, double ds)
{
    if (!(sv[0] > 0.0) || !(sv[unknowns - 2] > tol * sv[0]))
        return P2_EDEGENERATE;
    p2_mat3 hc;
    memcpy(&hc.m[0][0], v, 9 * sizeof *v);
    double r = p2__det_ratio(&hc);
    if (!(r > tol) || r == 0.0)
        return P2_EDEGENERATE;
    p2_mat3 out;
    int rc = p2__denormalize(&out, &hc, cx, cy, s, dcx, dcy, ds);
    if (rc != P2_OK)
        return rc;
    if (info) {
        int rank = 0;
        for (int i = 0; i < unknowns; i++)
            rank += sv[i] > tol * sv[0];
        info->sigma_min = sv[unknowns - 1];
        info->sigma_next = sv[unknowns - 2];
        info->sigma_max = sv[0];
        info->rank = rank;
    }
    *h = out;
    return P2_OK;
}

P2_API int p2_homography_dlt(p2_mat3 *h, p2_dlt_info *info, size_t n,
                             const double *src, const double *dst, const double *w, double tol)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE(n >= 4);
    P2_REQUIRE(!info || info->size >= P2_DLT_INFO_V1_SIZE);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(src, 2 * n);
    P2_REQUIRE_FINITE(dst, 2 * n);
    int rc = p2__check_weights(n, w);
    if (rc != P2_OK)
        return rc;
    double cx, cy, s, dcx, dcy, ds;
    if ((rc = p2__condition(&cx, &cy, &s, n, src, w)) != P2_OK)
        return rc;
    if ((rc = p2__condition(&dcx, &dcy, &ds, n, dst, w)) != P2_OK)
        return rc;
    p2__qr q;
    p2__qr_init(&q, 9);
    dlt_rows(&q, n, src, dst, w, cx, cy, s, dcx, dcy, ds);
    double m[15][9], sv[9], v[9];
    dlt_system(m, &q);
    if ((rc = p2__svd_smallest(v, sv, 15, 9, &m[0][0])) != P2_OK)
        return rc;
    return p2__dlt_finish(h, info, sv, v, 9, tol, cx, cy, s, dcx, dcy, ds);
}
