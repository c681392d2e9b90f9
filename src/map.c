/*
 * map.c — applying a homography H to a point, a line, a conic and a dual
 * conic (2.5, 2.6, results 2.13 and 2.14).
 *
 * H, and every input, is first scaled by a power of two (exact), so that
 * nothing overflows or underflows whatever the scale of H; the results are
 * scaled back, and so are the exact products of the mathematics whenever
 * those are representable (a positive power-of-two multiple of them
 * otherwise).  The inverse maps use the adjugate: H^-1 = adj(H) / det(H),
 * with the scale-invariant singularity test of p2_mat3_inverse.
 */
#include <string.h>

#include "internal.h"

#define E(a, i, j) ((a)->m[i][j])

static int mat_is_zero(const p2_mat3 *a)
{
    return p2__maxabs(&a->m[0][0], 9) == 0.0;
}

static int vec_is_zero(const p2_vec3 *x)
{
    return p2__maxabs(x->v, 3) == 0.0;
}

static int is_symmetric(const p2_mat3 *a)
{
    return E(a, 0, 1) == E(a, 1, 0) && E(a, 0, 2) == E(a, 2, 0) && E(a, 1, 2) == E(a, 2, 1);
}

/*
 * hs = 2^-eh H, its adjugate, and det hs = dm 2^de with dm in [0.5, 1).
 * Singular, as in p2_mat3_inverse, when 3^(3/2) |det hs| / |hs|_F^3 <= tol.
 */
static int scaled_adjugate(p2_mat3 *adj, int *eh, double *dm, int *de,
                           const p2_mat3 *h, double tol)
{
    if (mat_is_zero(h))
        return P2_EDEGENERATE;
    p2_mat3 hs;
    *eh = p2__exponent(&h->m[0][0], 9);
    p2__scale_down(&hs.m[0][0], &h->m[0][0], 9, *eh);
    double det;
    int rc = p2_mat3_det(&det, &hs);
    if (rc != P2_OK)
        return rc;
    double norm = p2__norm_scaled(&hs.m[0][0], 9);
    if (!(fabs(det) > tol * (norm * norm * norm / (3.0 * sqrt(3.0)))) || det == 0.0)
        return P2_EDEGENERATE;
    *dm = frexp(det, de);
    return p2_mat3_adjugate(adj, &hs);
}

/* x' = H x (2.5) */
P2_API int p2_map_point(p2_vec3 *out, const p2_mat3 *h, const p2_vec3 *x, double tol)
{
    P2_REQUIRE(out && h && x);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(x->v, 3);
    if (mat_is_zero(h) || vec_is_zero(x))
        return P2_EDEGENERATE;
    int eh = p2__exponent(&h->m[0][0], 9), ex = p2__exponent(x->v, 3);
    p2_mat3 hs;
    double xs[3], y[3];
    p2__scale_down(&hs.m[0][0], &h->m[0][0], 9, eh);
    p2__scale_down(xs, x->v, 3, ex);
    for (int i = 0; i < 3; i++)
        y[i] = p2__dot3(hs.m[i], xs);
    /* Hx = 0: x is the null vector of a singular H, to the tolerance */
    double ny = p2__norm_scaled(y, 3);
    if (!(ny > tol * p2__norm_scaled(&hs.m[0][0], 9) * p2__norm_scaled(xs, 3)) || ny == 0.0)
        return P2_EDEGENERATE;
    p2__scale_up(out->v, y, 3, eh + ex);
    return P2_OK;
}

/* l' = H^-T l (2.6), as adj(H)^T l / det H */
P2_API int p2_map_line(p2_vec3 *out, const p2_mat3 *h, const p2_vec3 *l, double tol)
{
    P2_REQUIRE(out && h && l);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(l->v, 3);
    p2_mat3 adj;
    int eh, de;
    double dm;
    int rc = scaled_adjugate(&adj, &eh, &dm, &de, h, tol);
    if (rc != P2_OK)
        return rc;
    if (vec_is_zero(l))
        return P2_EDEGENERATE;
    int el = p2__exponent(l->v, 3);
    double ls[3], y[3];
    p2__scale_down(ls, l->v, 3, el);
    for (int i = 0; i < 3; i++)
        y[i] = (E(&adj, 0, i) * ls[0] + E(&adj, 1, i) * ls[1] + E(&adj, 2, i) * ls[2]) / dm;
    /* H^-T l = hs^-T ls 2^(el - eh), hs^-T = adj(hs)^T / (dm 2^de) */
    p2__scale_up(out->v, y, 3, el - eh - de);
    return P2_OK;
}

/* C' = H^-T C H^-1 (result 2.13), as adj(H)^T C adj(H) / det(H)^2 */
P2_API int p2_map_conic(p2_mat3 *out, const p2_mat3 *h, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(out && h && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(c->m, 9);
    p2_mat3 adj, adjt, cs, r;
    int eh, de;
    double dm;
    int rc = scaled_adjugate(&adj, &eh, &dm, &de, h, tol);
    if (rc != P2_OK)
        return rc;
    if (mat_is_zero(c))
        return P2_EDEGENERATE;
    int ec = p2__exponent(&c->m[0][0], 9);
    p2__scale_down(&cs.m[0][0], &c->m[0][0], 9, ec);
    p2__transpose3(&adjt.m[0][0], &adj.m[0][0]);
    p2__mul3(&r.m[0][0], &adjt.m[0][0], &cs.m[0][0]);
    p2__mul3(&r.m[0][0], &r.m[0][0], &adj.m[0][0]);
    for (int k = 0; k < 9; k++)
        r.m[k / 3][k % 3] = r.m[k / 3][k % 3] / dm / dm;
    if (is_symmetric(c))
        p2__symmetrize(&r.m[0][0], 3);
    p2__scale_up(&out->m[0][0], &r.m[0][0], 9, ec - 2 * eh - 2 * de);
    return P2_OK;
}

/* C*' = H C* H^T (result 2.14); no inverse, so a singular H is accepted */
P2_API int p2_map_dual_conic(p2_mat3 *out, const p2_mat3 *h, const p2_mat3 *cs)
{
    P2_REQUIRE(out && h && cs);
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(cs->m, 9);
    if (mat_is_zero(h) || mat_is_zero(cs))
        return P2_EDEGENERATE;
    int eh = p2__exponent(&h->m[0][0], 9), ec = p2__exponent(&cs->m[0][0], 9);
    p2_mat3 hs, hst, css, r;
    p2__scale_down(&hs.m[0][0], &h->m[0][0], 9, eh);
    p2__scale_down(&css.m[0][0], &cs->m[0][0], 9, ec);
    p2__transpose3(&hst.m[0][0], &hs.m[0][0]);
    p2__mul3(&r.m[0][0], &hs.m[0][0], &css.m[0][0]);
    p2__mul3(&r.m[0][0], &r.m[0][0], &hst.m[0][0]);
    if (is_symmetric(cs))
        p2__symmetrize(&r.m[0][0], 3);
    p2__scale_up(&out->m[0][0], &r.m[0][0], 9, 2 * eh + ec);
    return P2_OK;
}
