/*
 * mat3.c — the algebra of 3x3 matrices: products, adjugate, inverse, scale.
 *
 * Range (p2geom(3)): each product is computed as written; only when that
 * overflows is it computed again on rows (and columns) scaled by powers of
 * two, exactly, and scaled back; a result that is still beyond DBL_MAX is
 * P2_ERANGE, never Inf.
 */
#include <float.h>
#include <string.h>

#include "internal.h"

#define M(a, i, j) ((a)->m[i][j])

P2_API int p2_mat3_identity(p2_mat3 *out)
{
    P2_REQUIRE(out);
    static const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    *out = eye;
    return P2_OK;
}

/* out = a b; out may alias a or b.
 * c_ij = 2^(e_i + f_j) sum_k (2^-e_i a_ik)(2^-f_j b_kj) when a b overflows. */
P2_API int p2_mat3_mul(p2_mat3 *out, const p2_mat3 *a, const p2_mat3 *b)
{
    P2_REQUIRE(out && a && b);
    p2_mat3 c;
    p2__mul3(&c.m[0][0], &a->m[0][0], &b->m[0][0]);
    /* a NaN or an infinity in a_ik (b_kj) makes every c_ij (c_ik) NaN or
     * infinite: a finite c has finite factors, which are checked only
     * when it is not */
    if (!p2__all_finite(&c.m[0][0], 9)) {
        P2_REQUIRE_FINITE(a->m, 9);
        P2_REQUIRE_FINITE(b->m, 9);
        p2_mat3 as, bt, bs;
        int e[3], f[3];
        p2__scale_rows3(&as, e, a);
        p2__transpose3(&bt.m[0][0], &b->m[0][0]);
        p2__scale_rows3(&bs, f, &bt); /* the columns of b */
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                M(&c, i, j) = p2__ldexp(p2__dot3(as.m[i], bs.m[j]), e[i] + f[j]);
        if (!p2__all_finite(&c.m[0][0], 9))
            return P2_ERANGE;
    }
    *out = c;
    return P2_OK;
}

P2_API int p2_mat3_transpose(p2_mat3 *out, const p2_mat3 *a)
{
    P2_REQUIRE(out && a);
    P2_REQUIRE_FINITE(a->m, 9);
    p2__transpose3(&out->m[0][0], &a->m[0][0]);
    return P2_OK;
}

/* det a = 2^(e0 + e1 + e2) det(rows scaled) when det a overflows */
P2_API int p2_mat3_det(double *det, const p2_mat3 *a)
{
    P2_REQUIRE(det && a);
    double d = p2__det3(a);
    /* every entry is a factor of a term of the expansion: a NaN or an
     * infinity among them makes d NaN or infinite, so a finite d has
     * finite entries */
    if (!isfinite(d)) {
        P2_REQUIRE_FINITE(a->m, 9);
        p2_mat3 s;
        int e[3];
        p2__scale_rows3(&s, e, a);
        d = p2__ldexp(p2__det3(&s), e[0] + e[1] + e[2]);
        if (!isfinite(d))
            return P2_ERANGE;
    }
    *det = d;
    return P2_OK;
}

/* the cofactors of rows i1, i2 carry 2^(e_i1 + e_i2) when adj a overflows */
P2_API int p2_mat3_adjugate(p2_mat3 *out, const p2_mat3 *a)
{
    P2_REQUIRE(out && a);
    p2_mat3 adj;
    p2__adj3(&adj.m[0][0], &a->m[0][0]);
    /* each entry is a factor of four cofactors: a finite adjugate has
     * finite entries (as in p2_mat3_mul) */
    if (!p2__all_finite(&adj.m[0][0], 9)) {
        P2_REQUIRE_FINITE(a->m, 9);
        p2_mat3 s;
        int e[3];
        p2__scale_rows3(&s, e, a);
        p2__adj3(&adj.m[0][0], &s.m[0][0]);
        for (int i = 0; i < 3; i++) /* column i of adj: the cofactors of row i */
            for (int j = 0; j < 3; j++)
                M(&adj, j, i) = p2__ldexp(M(&adj, j, i), e[(i + 1) % 3] + e[(i + 2) % 3]);
        if (!p2__all_finite(&adj.m[0][0], 9))
            return P2_ERANGE;
    }
    *out = adj;
    return P2_OK;
}

/*
 * a^-1 = adj(a) / det(a).  The singularity test is scale-invariant: by the
 * inequality of arithmetic and geometric means on the singular values,
 * |det a| = s1 s2 s3 <= (|a|_F^2 / 3)^(3/2), so
 *     r = 3^(3/2) |det a| / |a|_F^3
 * lies in [0, 1] for every a and every multiple of it, is 1 for a multiple
 * of a rotation, and behaves like 1/cond(a) as a nears a singular matrix.
 */
P2_API int p2_mat3_inverse(p2_mat3 *out, const p2_mat3 *a, double tol)
{
    P2_REQUIRE(out && a);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(a->m, 9);
    /* rescaled first, so that neither the determinant nor the norms
     * overflow or underflow */
    p2_mat3 b;
    double scale = p2__rescale(&b, a);
    if (scale == 0.0)
        return P2_EDEGENERATE;
    double det = p2__det3(&b);
    if (p2__singular3_det(&b, tol, det))
        return P2_EDEGENERATE;
    p2_mat3 adj;
    p2__adj3(&adj.m[0][0], &b.m[0][0]);
    /* a^-1 = (b scale)^-1 = adj(b) / (det(b) scale), by one reciprocal; for
     * a subnormal scale 1/scale overflows, and the inverse itself may
     * exceed the range of a double: that is an overflow, not a singular
     * matrix (a subnormal multiple of the identity is P2_ERANGE) */
    p2_mat3 inv;
    double k = 1.0 / (det * scale);
    int by_k = isfinite(k);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            M(&inv, i, j) = by_k ? M(&adj, i, j) * k : M(&adj, i, j) / det / scale;
    return p2__put_finite(&out->m[0][0], &inv.m[0][0], 9, P2_ERANGE);
}

/*
 * The canonical representative of a homogeneous matrix: unit Frobenius
 * norm, and the entry of largest magnitude (the first in row-major order on
 * ties) positive.  Never divides by h33.
 */
P2_API int p2_mat3_normalize(p2_mat3 *out, const p2_mat3 *a)
{
    P2_REQUIRE(out && a);
    P2_REQUIRE_FINITE(a->m, 9);
    p2_mat3 r;
    if (!p2__normalize_n(&r.m[0][0], &a->m[0][0], 9))
        return P2_EDEGENERATE;
    *out = r;
    return P2_OK;
}

/*
 * The h33 = 1 view of a homography.  It exists only when the origin does not
 * map to infinity: |h33| <= tol |a|_F gives P2_EIDEAL.
 */
P2_API int p2_mat3_normalize_h33(p2_mat3 *out, const p2_mat3 *a, double tol)
{
    P2_REQUIRE(out && a);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(a->m, 9);
    double norm = p2__norm(&a->m[0][0], 9);
    if (norm == 0.0)
        return P2_EDEGENERATE;
    double h33 = M(a, 2, 2);
    if (!(fabs(h33) > tol * norm) || h33 == 0.0)
        return P2_EIDEAL;
    p2_mat3 r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            M(&r, i, j) = M(a, i, j) / h33;
    M(&r, 2, 2) = 1.0;
    /* a/h33 beyond DBL_MAX: only for a tolerance below 1/DBL_MAX */
    return p2__put_finite(&out->m[0][0], &r.m[0][0], 9, P2_ERANGE);
}

/*
 * a ~ b: || a/|a| - s b/|b| ||_F <= tol with s = sign(<a, b>), the Frobenius
 * distance between the two points of the projective space of matrices.
 */
P2_API int p2_mat3_proportional(int *equal, const p2_mat3 *a, const p2_mat3 *b, double tol)
{
    P2_REQUIRE(equal && a && b);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(a->m, 9);
    P2_REQUIRE_FINITE(b->m, 9);
    double na = p2__norm(&a->m[0][0], 9), nb = p2__norm(&b->m[0][0], 9);
    if (na == 0.0 || nb == 0.0)
        return P2_EDEGENERATE;
    double dot = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            dot += (M(a, i, j) / na) * (M(b, i, j) / nb);
    double s = dot < 0.0 ? -1.0 : 1.0;
    double d[9];
    for (int k = 0; k < 9; k++)
        d[k] = a->m[k / 3][k % 3] / na - s * b->m[k / 3][k % 3] / nb;
    *equal = p2__norm(d, 9) <= tol;
    return P2_OK;
}

/* out = a x; out may alias x. */
P2_API int p2_mat3_mul_vec(p2_vec3 *out, const p2_mat3 *a, const p2_vec3 *x)
{
    P2_REQUIRE(out && a && x);
    double y[3];
    for (int i = 0; i < 3; i++)
        y[i] = p2__dot3(a->m[i], x->v);
    /* a finite y has finite factors (as in p2_mat3_mul) */
    if (!p2__all_finite(y, 3)) { /* y_i = 2^(e_i + ex) (2^-e_i a_i) . (2^-ex x) */
        P2_REQUIRE_FINITE(a->m, 9);
        P2_REQUIRE_FINITE(x->v, 3);
        p2_mat3 s;
        int e[3], ex = p2__exponent(x->v, 3);
        double xs[3];
        p2__scale_rows3(&s, e, a);
        p2__scale_down(xs, x->v, 3, ex);
        for (int i = 0; i < 3; i++)
            y[i] = p2__ldexp(p2__dot3(s.m[i], xs), e[i] + ex);
        if (!p2__all_finite(y, 3))
            return P2_ERANGE;
    }
    memcpy(out->v, y, sizeof y);
    return P2_OK;
}
