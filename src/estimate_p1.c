/*
 * estimate_p1.c — the homography of the projective line P^1 (HZ §2.5)
 * from n >= 3 correspondences of finite points x -> x', by the normalised
 * DLT; exact for n = 3.
 */
#include "internal.h"
#include "estimate_dlt.h"

/*
 * x' = (h11 x + h12) / (h21 x + h22) gives, for the conditioned pair
 * (x, u), one row  [x  1  -u x  -u] h = 0  in h = (h11, h12, h21, h22).
 */
static int p1_rows(p2__qr *q, const p2__dlt *d, size_t lo, size_t hi)
{
    for (size_t k = lo; k < hi; k++) {
        size_t i = p2__sel_at(&d->sel, k);
        double sw = p2__sel_sqrtw(&d->sel, i);
        if (sw == 0.0)
            continue;
        double x = d->ts.s * (d->src[i] - d->ts.cx), u = d->td.s * (d->dst[i] - d->td.cx);
        double row[4] = {sw * x, sw, -sw * u * x, -sw * u};
        p2__qr_add(q, row);
    }
    return P2_OK;
}

/* each side conditioned on the line (the selection's weights; every index) */
static int p1_condition(p2__sim2 *t, const p2__dlt *d, int side)
{
    return p2__sim2_line(t, d->n, side ? d->dst : d->src, d->sel.w);
}

static const p2__dlt_model p1_model = {1, 0, 4, p1_condition, p1_rows, NULL};

P2_API int p2_p1_homography_dlt(p2_mat2 *h, p2_dlt_info *info, size_t n,
                                const double *src, const double *dst, const double *w,
                                double tol)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE(n >= 3);
    P2_REQUIRE(!info || info->size >= P2_DLT_INFO_V1_SIZE);
    P2_REQUIRE_TOL(tol);
    p2__dlt d = p2__dlt_all(n, src, dst, w);
    double sv[4], v[4];
    int rc = p2__dlt_solve(v, sv, &d, &p1_model, info ? 0.0 : tol);
    if (rc != P2_OK)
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
    double s = d.ts.s, c = d.ts.cx, ds = d.td.s, dc = d.td.cx;
    double a[2][2] = {{v[0], v[1] / s - c * v[0]}, {v[2], v[3] / s - c * v[2]}};
    double b[4] = {a[0][0] + ds * dc * a[1][0], a[0][1] + ds * dc * a[1][1],
                   ds * a[1][0], ds * a[1][1]};
    if (info)
        p2__dlt_info_fill(info, sv, 4, tol);
    /* unit Frobenius norm, the entry of largest magnitude positive */
    p2__normalize_n(&h->m[0][0], b, 4);
    return P2_OK;
}
