/*
 * estimate_dlt.c — the one driver of the normalised DLTs (estimate_dlt.h),
 * its finish for the homographies of P^2, and its first model: the
 * homography from point correspondences.
 */
#include <string.h>

#include "internal.h"
#include "estimate_dlt.h"
#include "orient.h"
#include "svd.h"

/* Step 1: everything finite, the weights >= 0 */
static int check(const p2__dlt *d, const p2__dlt_model *m)
{
    /* n = 0 reads nothing: the arrays may then be NULL */
    P2_REQUIRE_FINITE(d->src, (size_t)m->dim * d->n);
    P2_REQUIRE_FINITE(d->dst, (size_t)m->dim * d->n);
    P2_REQUIRE_FINITE(d->src2, (size_t)m->dim2 * d->n2);
    P2_REQUIRE_FINITE(d->dst2, (size_t)m->dim2 * d->n2);
    return p2__check_weights(d->n + d->n2, d->sel.w);
}

int p2__dlt_run(p2__qr *q, p2__dlt *d, const p2__dlt_model *m)
{
    int rc;
    if (!d->checked && (rc = check(d, m)) != P2_OK)
        return rc;
    if (!d->sel.wexp) /* relative weights (condition.h) */
        d->sel.wexp = p2__weights_exponent(d->n + d->n2, d->sel.w);
    for (int side = 0; side < 2; side++) {
        p2__sim2 *t = side ? &d->td : &d->ts;
        rc = m->condition ? m->condition(t, d, side)
                          : p2__sim2_select(t, &d->sel, side ? d->dst : d->src);
        if (rc != P2_OK)
            return rc;
    }
    p2__qr_init(q, m->cols);
    for (size_t lo = 0; lo < d->sel.m; lo += P2_QR_BLOCK) {
        size_t hi = d->sel.m - lo < P2_QR_BLOCK ? d->sel.m : lo + P2_QR_BLOCK;
        if ((rc = m->rows(q, d, lo, hi)) != P2_OK)
            return rc;
    }
    p2__qr_flush(q);
    if (m->reduce)
        m->reduce(q);
    return P2_OK;
}

int p2__dlt_solve(double *v, double *sv, p2__dlt *d, const p2__dlt_model *m, double tol)
{
    p2__qr q;
    int rc = p2__dlt_run(&q, d, m);
    if (rc != P2_OK)
        return rc;
    /* R (n x n, packed) has the singular values of the whole system */
    int n = q.n;
    double r[P2_QR_MAXCOL * P2_QR_MAXCOL];
    for (int i = 0; i < n; i++)
        memcpy(r + n * i, q.r[i], (size_t)n * sizeof r[0]);
    return p2__svd_smallest_tri(v, sv, n, r, tol);
}

void p2__dlt_info_fill(p2_dlt_info *info, const double *sv, int unknowns, double tol)
{
    int rank = 0;
    for (int i = 0; i < unknowns; i++)
        rank += sv[i] > tol * sv[0];
    info->sigma_min = sv[unknowns - 1];
    info->sigma_next = sv[unknowns - 2];
    info->sigma_max = sv[0];
    info->rank = rank;
}

/*
 * A second vanishing singular value (rank < 8) means the data leave a
 * pencil of solutions; a singular conditioned H means they admit only a
 * degenerate map (e.g. three collinear points sent to non-collinear ones).
 */
/*
 * The sign rule (orient.h): H -> -H when most of the correspondences the
 * run used (weight > 0) would be behind: points whose image has w < 0,
 * lines mapped to a negative multiple of theirs.  A tie keeps H.
 */
static void dlt_orient(p2_mat3 *h, const p2__dlt *d)
{
    if (!d->sel.idx && !d->sel.w && d->n2 == 0) {
        /* every point, weight 1: the common case, in one pass */
        if (p2__orient_balance(h, d->sel.m, d->src) < 0)
            p2__negate(&h->m[0][0], 9);
        return;
    }
    p2_mat3 adj, adjt;
    int det_sign = 0;
    if (d->n2 > 0) {
        p2__adj3(&adj.m[0][0], &h->m[0][0]);
        p2__transpose3(&adjt.m[0][0], &adj.m[0][0]);
        double det = p2__det3(h);
        det_sign = (det > 0.0) - (det < 0.0);
    }
    long b = 0;
    for (size_t k = 0; k < d->sel.m; k++) {
        size_t i = p2__sel_at(&d->sel, k);
        if (!(p2__sel_w(&d->sel, i) > 0.0))
            continue;
        if (i < d->n)
            b += p2__front_point(h, d->src[2 * i], d->src[2 * i + 1]);
        else
            b += p2__front_line(&adjt, det_sign, d->src2 + 3 * (i - d->n),
                                d->dst2 + 3 * (i - d->n));
    }
    if (b < 0)
        p2__negate(&h->m[0][0], 9);
}

int p2__dlt_finish(p2_mat3 *h, p2_dlt_info *info, const double *sv, const double *v,
                   int unknowns, double tol, const p2__dlt *d)
{
    const p2__sim2 *ts = &d->ts, *td = &d->td;
    if (!(sv[0] > 0.0) || !(sv[unknowns - 2] > tol * sv[0]))
        return P2_EDEGENERATE;
    p2_mat3 hc;
    memcpy(&hc.m[0][0], v, 9 * sizeof *v);
    double r = p2__det_ratio(&hc);
    if (!(r > tol) || r == 0.0)
        return P2_EDEGENERATE;
    p2_mat3 out;
    int rc = p2__denormalize(&out, &hc, ts, td);
    if (rc != P2_OK)
        return rc;
    dlt_orient(&out, d);
    if (info)
        p2__dlt_info_fill(info, sv, unknowns, tol);
    *h = out;
    return P2_OK;
}

/* ---- the model of point correspondences ----------------------------- */

/*
 * x'_i = H x_i gives, for the conditioned pair (x, y, 1) -> (x', y', 1),
 * the two rows of HZ §2.3's equations
 *     [p^T  0^T  -x' p^T]  h = 0,     [0^T  p^T  -y' p^T]  h = 0,
 * with p = (x, y, 1) and h the rows of H.  Both rows share p, so the
 * 2n x 9 matrix A = [P 0 -XP; 0 P -YP] (X, Y the diagonals of x', y') is
 * determined by the n x 9 matrix B = [P  -XP  -YP]: the rows emitted are
 * B's, and point_reduce turns B's R into the system of A.
 */
/*
 * A full block of consecutive weighted points, all of positive weight (the
 * robust final fit's): the rows of the general loop below, the same
 * products in the same order, one column at a time so that the loops
 * vectorise.  0 (q untouched but for its buffer) when a weight is 0.
 */
static inline int weighted_block(p2__qr *q, const p2__dlt *d, size_t lo)
{
    const p2__sim2 ts = d->ts, td = d->td;
    const double *a = d->src + 2 * lo, *b = d->dst + 2 * lo;
    double sw[P2_QR_BLOCK], u[P2_QR_BLOCK], v[P2_QR_BLOCK];
    int zero = 0;
    for (int i = 0; i < P2_QR_BLOCK; i++) {
        sw[i] = p2__sel_sqrtw(&d->sel, lo + (size_t)i);
        zero |= sw[i] == 0.0;
    }
    if (zero)
        return 0;
    for (int i = 0; i < P2_QR_BLOCK; i++) {
        q->blk[0][i] = sw[i] * (ts.s * (a[2 * i] - ts.cx));
        q->blk[1][i] = sw[i] * (ts.s * (a[2 * i + 1] - ts.cy));
        q->blk[2][i] = sw[i];
        u[i] = -(td.s * (b[2 * i] - td.cx));
        v[i] = -(td.s * (b[2 * i + 1] - td.cy));
    }
    for (int i = 0; i < P2_QR_BLOCK; i++) {
        q->blk[3][i] = u[i] * q->blk[0][i];
        q->blk[4][i] = u[i] * q->blk[1][i];
        q->blk[5][i] = u[i] * sw[i];
        q->blk[6][i] = v[i] * q->blk[0][i];
        q->blk[7][i] = v[i] * q->blk[1][i];
        q->blk[8][i] = v[i] * sw[i];
    }
    return 1;
}

P2_CLONES static int point_rows(p2__qr *q, const p2__dlt *d, size_t lo, size_t hi)
{
    const p2__sim2 ts = d->ts, td = d->td;
    const double *w = d->sel.w;
    int r = 0;
    if (!w && !d->sel.idx && hi - lo == P2_QR_BLOCK) {
        /* a full block of consecutive points without weights: one column
         * at a time, so that the loops are uniform and vectorise */
        const double *a = d->src + 2 * lo, *b = d->dst + 2 * lo;
        double u[P2_QR_BLOCK], v[P2_QR_BLOCK];
        for (int i = 0; i < P2_QR_BLOCK; i++) {
            q->blk[0][i] = ts.s * (a[2 * i] - ts.cx);
            q->blk[1][i] = ts.s * (a[2 * i + 1] - ts.cy);
            q->blk[2][i] = 1.0;
            u[i] = -td.s * (b[2 * i] - td.cx);
            v[i] = -td.s * (b[2 * i + 1] - td.cy);
        }
        for (int i = 0; i < P2_QR_BLOCK; i++) {
            q->blk[3][i] = u[i] * q->blk[0][i];
            q->blk[4][i] = u[i] * q->blk[1][i];
            q->blk[5][i] = u[i];
            q->blk[6][i] = v[i] * q->blk[0][i];
            q->blk[7][i] = v[i] * q->blk[1][i];
            q->blk[8][i] = v[i];
        }
        r = P2_QR_BLOCK;
    } else if (w && !d->sel.idx && hi - lo == P2_QR_BLOCK && weighted_block(q, d, lo)) {
        r = P2_QR_BLOCK;
    } else {
        for (size_t k = lo; k < hi; k++) {
            size_t i = p2__sel_at(&d->sel, k);
            double sw = p2__sel_sqrtw(&d->sel, i);
            if (sw == 0.0)
                continue;
            double x = ts.s * (d->src[2 * i] - ts.cx), y = ts.s * (d->src[2 * i + 1] - ts.cy);
            double u = td.s * (d->dst[2 * i] - td.cx), v = td.s * (d->dst[2 * i + 1] - td.cy);
            double px = sw * x, py = sw * y;
            q->blk[0][r] = px;
            q->blk[1][r] = py;
            q->blk[2][r] = sw;
            q->blk[3][r] = -u * px;
            q->blk[4][r] = -u * py;
            q->blk[5][r] = -u * sw;
            q->blk[6][r] = -v * px;
            q->blk[7][r] = -v * py;
            q->blk[8][r] = -v * sw;
            r++;
        }
    }
    q->rows = r;
    p2__qr_flush(q);
    return P2_OK;
}

/*
 * B's streaming QR gives R = [R11 R12 R13; 0 R22 R23; 0 0 R33], and since
 * P, -XP, -YP are Q [R11; 0; 0], Q [R12; R22; 0], Q [R13; R23; R33],
 *     A^T A = M^T M,   M = [R11 0 R12; 0 0 R22; 0 R11 R13; 0 0 R23; 0 0 R33]
 * (15 x 9): the singular values and vectors of A are those of M, and of
 * M's 9 x 9 R, a smaller SVD.  M's rows [R11 0 R12] and [0 R11 R13] are
 * already triangular in columns 0-5, where the other rows vanish, so
 *     R_M = [R11 0 R12; 0 R11 R13; 0 0 R'],   R' the R of [R22; R23; R33]
 * (9 x 3): one small QR.  Time O(n), memory O(1), and no normal equations.
 */
static void point_reduce(p2__qr *q)
{
    double r[9][9];
    memcpy(r, q->r, sizeof r);
    p2__qr_init(q, 3);
    for (int i = 0; i < 3; i++) {
        p2__qr_add(q, &r[3 + i][3]); /* R22 */
        p2__qr_add(q, &r[3 + i][6]); /* R23 */
        p2__qr_add(q, &r[6 + i][6]); /* R33 */
    }
    p2__qr_flush(q);
    double rp[3][3];
    for (int i = 0; i < 3; i++)
        memcpy(rp[i], q->r[i], sizeof rp[i]);
    p2__qr_init(q, 9);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            q->r[i][j] = r[i][j];             /* R11 */
            q->r[i][6 + j] = r[i][3 + j];     /* R12 */
            q->r[3 + i][3 + j] = r[i][j];     /* R11 */
            q->r[3 + i][6 + j] = r[i][6 + j]; /* R13 */
            q->r[6 + i][6 + j] = rp[i][j];    /* R' */
        }
}

const p2__dlt_model p2__dlt_points = {2, 0, 9, NULL, point_rows, point_reduce};

P2_API int p2_homography_dlt(p2_mat3 *h, p2_dlt_info *info, size_t n,
                             const double *src, const double *dst, const double *w, double tol)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE(n >= 4);
    P2_REQUIRE(!info || info->size >= P2_DLT_INFO_V1_SIZE);
    P2_REQUIRE_TOL(tol);
    p2__dlt d = p2__dlt_all(n, src, dst, w);
    double sv[9], v[9];
    p2_mat3 r;
    int rc = p2__dlt_solve(v, sv, &d, &p2__dlt_points, info ? 0.0 : tol);
    /* oriented by the finish, then the natural form's scale (orient.h) */
    if (rc == P2_OK && (rc = p2__dlt_finish(&r, info, sv, v, 9, tol, &d)) == P2_OK &&
        (rc = p2__natural_scale(&r, n, src, tol)) == P2_OK)
        *h = r;
    return rc;
}
