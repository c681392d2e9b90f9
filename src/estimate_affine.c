/*
 * estimate_affine.c — the subgroups of the hierarchy (HZ §2.4) from
 * point correspondences, by least squares in conditioned coordinates:
 * affinities HZ (2.10) from n >= 3, similarities HZ (2.9) from n >= 2 (Umeyama's
 * method, with the orientation an explicit choice), isometries HZ (2.7) from
 * n >= 2.  Each returns H in its block form, last row (0, 0, 1).
 */
#include "internal.h"
#include "estimate_dlt.h"

/*
 * Affine: (u, v) = A (x, y) + t for the conditioned pairs, in the least
 * squares sense.  The streaming QR of the rows [x y 1 | u v] gives
 * R = [R11 R12; 0 R22], and the solution [A | t]^T = R11^-1 R12: the QR
 * solution, which unlike the normal equations does not square the
 * condition number.  A nearly singular R11 (the source points on a line)
 * or a nearly singular A (the destination points on a line) is degenerate.
 */
static int affine_rows(p2__qr *q, const p2__dlt *d, size_t lo, size_t hi)
{
    const p2__sim2 ts = d->ts, td = d->td;
    const double *src = d->src, *dst = d->dst;
    for (size_t k = lo; k < hi; k++) {
        size_t i = p2__sel_at(&d->sel, k);
        double sw = p2__sel_sqrtw(&d->sel, i);
        if (sw == 0.0)
            continue;
        double row[5] = {sw * ts.s * (src[2 * i] - ts.cx), sw * ts.s * (src[2 * i + 1] - ts.cy),
                         sw, sw * td.s * (dst[2 * i] - td.cx), sw * td.s * (dst[2 * i + 1] - td.cy)};
        p2__qr_add(q, row);
    }
    return P2_OK;
}

static const p2__dlt_model affine_model = {2, 0, 5, NULL, affine_rows, NULL};

P2_API int p2_affine_fit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                         const double *w, double tol)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE(n >= 3);
    P2_REQUIRE_TOL(tol);
    p2__dlt d = p2__dlt_all(n, src, dst, w);
    p2__qr q;
    int rc = p2__dlt_run(&q, &d, &affine_model);
    if (rc != P2_OK)
        return rc;
    double dmax = 0.0, dmin = INFINITY;
    for (int k = 0; k < 3; k++) {
        dmax = p2__max(dmax, fabs(q.r[k][k]));
        dmin = fmin(dmin, fabs(q.r[k][k]));
    }
    if (!(dmin > tol * dmax) || dmin == 0.0)
        return P2_EDEGENERATE;
    /* back substitution R11 X = R12, X = [a11 a21; a12 a22; t1 t2] */
    double x[3][2];
    for (int c = 0; c < 2; c++)
        for (int k = 2; k >= 0; k--) {
            double acc = q.r[k][3 + c];
            for (int j = k + 1; j < 3; j++)
                acc -= q.r[k][j] * x[j][c];
            x[k][c] = acc / q.r[k][k];
        }
    double a11 = x[0][0], a12 = x[1][0], a21 = x[0][1], a22 = x[1][1];
    double t1 = x[2][0], t2 = x[2][1];
    /* 2 |det A| / |A|_F^2 in [0, 1], the 2x2 analogue of p2__det_ratio */
    double fro2 = a11 * a11 + a12 * a12 + a21 * a21 + a22 * a22;
    double det = a11 * a22 - a12 * a21;
    if (!(2.0 * fabs(det) > tol * fro2) || det == 0.0)
        return P2_EDEGENERATE;
    /* x' = dc + (A s (x - c) + t) / ds */
    const p2__sim2 *ts = &d.ts, *td = &d.td;
    double k = ts->s / td->s;
    p2_mat3 r = {{{k * a11, k * a12, 0.0}, {k * a21, k * a22, 0.0}, {0.0, 0.0, 1.0}}};
    r.m[0][2] = td->cx + t1 / td->s - (r.m[0][0] * ts->cx + r.m[0][1] * ts->cy);
    r.m[1][2] = td->cy + t2 / td->s - (r.m[1][0] * ts->cx + r.m[1][1] * ts->cy);
    *h = r;
    return P2_OK;
}

/*
 * The rotation (or reflection) R and the ratio of the least-squares
 * problem  min sum w |y - c R x|^2  over centred, conditioned coordinates
 * (Umeyama): with S = sum w y x^T = [a b; c d], the best rotation by theta
 * maximises tr(R^T S) = (a + d) cos + (c - b) sin, value hypot(a + d, c - b);
 * the best reflection [cos sin; sin -cos] maximises
 * (a - d) cos + (b + c) sin, value hypot(a - d, b + c).  The 2x2 SVD of
 * Umeyama's method in closed form: the value is tr(D S) of his paper.
 */
typedef struct {
    p2__sim2 ts, td;                /* conditioning of both sides */
    double r[2][2];                 /* rotation or reflection */
    double value;                   /* tr(R^T S) / sum w */
    double varx;                    /* sum w |x|^2 / sum w (conditioned) */
} orthofit;

static int ortho_fit(orthofit *f, size_t n, const double *src, const double *dst,
                     const double *w, int orientation, double tol)
{
    if (orientation != P2_ORIENTATION_PRESERVING && orientation != P2_ORIENTATION_REVERSING
        && orientation != P2_ORIENTATION_UNDEFINED)
        return P2_EINVAL;
    int rc;
    if ((rc = p2__sim2_points(&f->ts, n, src, w)) != P2_OK)
        return rc;
    if ((rc = p2__sim2_points(&f->td, n, dst, w)) != P2_OK)
        return rc;
    const p2__sim2 ts = f->ts, td = f->td;
    double a = 0, b = 0, c = 0, d = 0, vx = 0, vy = 0, sw = 0;
    p2__sel sel = {n, NULL, w, p2__weights_exponent(n, w)};
    for (size_t i = 0; i < n; i++) {
        double wi = p2__sel_w(&sel, i);
        if (wi == 0.0)
            continue;
        double x = ts.s * (src[2 * i] - ts.cx), y = ts.s * (src[2 * i + 1] - ts.cy);
        double u = td.s * (dst[2 * i] - td.cx), v = td.s * (dst[2 * i + 1] - td.cy);
        a += wi * u * x;
        b += wi * u * y;
        c += wi * v * x;
        d += wi * v * y;
        vx += wi * (x * x + y * y);
        vy += wi * (u * u + v * v);
        sw += wi;
    }
    double rot = hypot(a + d, c - b), ref = hypot(a - d, b + c);
    int reflect = orientation == P2_ORIENTATION_REVERSING
               || (orientation == P2_ORIENTATION_UNDEFINED && ref > rot);
    double value = reflect ? ref : rot;
    /* the correlation tr(R^T S) / sqrt(vx vy) lies in [0, 1]: near 0, no
     * rotation is preferred over another */
    if (!(value > tol * sqrt(vx * vy)) || value == 0.0)
        return P2_EDEGENERATE;
    double co, si;
    if (reflect) {
        co = (a - d) / ref;
        si = (b + c) / ref;
        f->r[0][0] = co; f->r[0][1] = si;
        f->r[1][0] = si; f->r[1][1] = -co;
    } else {
        co = (a + d) / rot;
        si = (c - b) / rot;
        f->r[0][0] = co; f->r[0][1] = -si;
        f->r[1][0] = si; f->r[1][1] = co;
    }
    f->value = value / sw;
    f->varx = vx / sw;
    return P2_OK;
}

/* H = [k R  t; 0 0 1] with t = c' - k R c, so that the centroids match */
static void block_form(p2_mat3 *h, const orthofit *f, double k)
{
    p2_mat3 r = {{{k * f->r[0][0], k * f->r[0][1], 0.0},
                  {k * f->r[1][0], k * f->r[1][1], 0.0},
                  {0.0, 0.0, 1.0}}};
    r.m[0][2] = f->td.cx - (r.m[0][0] * f->ts.cx + r.m[0][1] * f->ts.cy);
    r.m[1][2] = f->td.cy - (r.m[1][0] * f->ts.cx + r.m[1][1] * f->ts.cy);
    *h = r;
}

/* the checks, the fit and the block form, with the scale k of the
 * similarity (similar) or 1 */
static int ortho_solve(p2_mat3 *h, size_t n, const double *src, const double *dst,
                       const double *w, int orientation, double tol, int similar)
{
    P2_REQUIRE(h && src && dst);
    P2_REQUIRE(n >= 2);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(src, 2 * n);
    P2_REQUIRE_FINITE(dst, 2 * n);
    int rc = p2__check_weights(n, w);
    orthofit f;
    if (rc != P2_OK || (rc = ortho_fit(&f, n, src, dst, w, orientation, tol)) != P2_OK)
        return rc;
    /* k = (value / varx) (s / s'), the conditioning ratio s / s' formed
     * first: it, k or t = c' - k R c exceeds DBL_MAX when the point sets'
     * spreads are more than DBL_MAX apart */
    p2_mat3 r;
    block_form(&r, &f, similar ? f.value / f.varx * (f.ts.s / f.td.s) : 1.0);
    return p2__put_finite(&h->m[0][0], &r.m[0][0], 9, P2_ERANGE);
}

/*
 * Similarity HZ (2.9): x' = k R x + t.  In conditioned coordinates the scale
 * is tr(R^T S) / sum w |x|^2 (Umeyama), and undoing the conditioning
 * multiplies it by s / s'.
 */
P2_API int p2_similarity_fit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                             const double *w, int orientation, double tol)
{
    return ortho_solve(h, n, src, dst, w, orientation, tol, 1);
}

/*
 * Isometry HZ (2.7): x' = R x + t, R a rotation (a Euclidean transformation)
 * or, by choice, a reflection.  The best R is the similarity's; with the
 * scale fixed to 1 the best t still matches the centroids.
 */
P2_API int p2_euclidean_fit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                            const double *w, int orientation, double tol)
{
    return ortho_solve(h, n, src, dst, w, orientation, tol, 0);
}
