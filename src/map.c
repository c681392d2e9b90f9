/*
 * map.c — applying a homography H to a point, a line, a conic and a dual
 * conic (HZ (2.5), (2.6), results 2.13 and 2.14).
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

static int is_symmetric(const p2_mat3 *a)
{
    return E(a, 0, 1) == E(a, 1, 0) && E(a, 0, 2) == E(a, 2, 0) && E(a, 1, 2) == E(a, 2, 1);
}

/*
 * With H = D^-1 hs (hs = D H, rows scaled by 2^-e_i), adj(H) = det(D^-1)
 * adj(hs) D, so that H^-1 = adj(hs) D / det(hs): the adjugate of hs, and
 * det hs = dm 2^de with dm in [0.5, 1).  Singular, as in p2_mat3_inverse,
 * when 3^(3/2) |det H| / |H|_F^3 <= tol (on 2^-eh H, one scale for all).
 * After the argument checks of tol, H and the n doubles (3 or 9) of the
 * argument a that is mapped; P2_EDEGENERATE for a zero a too, else *ea is
 * the exponent of a (p2__exponent).
 */
P2_INLINE int scaled_adjugate(p2_mat3 *adj, int e[3], double *dm, int *de, int *ea,
                              const p2_mat3 *h, const double *a, size_t n, double tol)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(a, n);
    /* all finite: the largest |entry| of a matrix is the largest of its
     * rows', which are independent of one another */
    double r[3] = {p2__maxabs(h->m[0], 3), p2__maxabs(h->m[1], 3), p2__maxabs(h->m[2], 3)};
    double bh = p2__max(p2__max(r[0], r[1]), r[2]), ba = p2__maxabs(a, 3);
    if (n == 9)
        ba = p2__max(p2__max(ba, p2__maxabs(a + 3, 3)), p2__maxabs(a + 6, 3));
    if (bh == 0.0)
        return P2_EDEGENERATE;
    p2_mat3 hw, hs;
    p2__scale_down(&hw.m[0][0], &h->m[0][0], 9, p2__exponent_of(bh));
    double detw = p2__det3(&hw), norm = p2__norm_scaled(&hw.m[0][0], 9);
    if (tol > 0.0 && !(fabs(detw) > tol * (norm * norm * norm / (3.0 * sqrt(3.0)))))
        return P2_EDEGENERATE;
    for (int i = 0; i < 3; i++) { /* p2__scale_rows3 */
        e[i] = p2__exponent_of(r[i]);
        p2__scale_down(hs.m[i], h->m[i], 3, e[i]);
    }
    double det = p2__det3(&hs);
    if (det == 0.0)
        return P2_EDEGENERATE;
    if (ba == 0.0)
        return P2_EDEGENERATE;
    *ea = p2__exponent_of(ba);
    *dm = p2__frexp(det, de);
    /* the rows of hs have entries below 1: no cofactor reaches 2, so this
     * is p2_mat3_adjugate(adj, &hs) without its checks */
    p2__adj3(&adj->m[0][0], &hs.m[0][0]);
    return P2_OK;
}

/* x' = H x HZ (2.5), row by row: x'_i = 2^(e_i + ex) (2^-e_i h_i) . (2^-ex x) */
P2_API int p2_map_point(p2_vec3 *out, const p2_mat3 *h, const p2_vec3 *x, double tol)
{
    P2_REQUIRE(out && h && x);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(x->v, 3);
    if (p2__is_zero(&h->m[0][0], 9) || p2__is_zero(x->v, 3))
        return P2_EDEGENERATE;
    /* entries of H and x within 2^+-250: no term of Hx or of the norms
     * overflows or underflows to matter, and the power-of-two scalings
     * below are exact, so the plain product gives the same result */
    double bh = p2__maxabs(&h->m[0][0], 9), bx = p2__maxabs(x->v, 3);
    if (bh >= 0x1p-250 && bh <= 0x1p250 && bx >= 0x1p-250 && bx <= 0x1p250) {
        double y[3] = {p2__dot3(h->m[0], x->v), p2__dot3(h->m[1], x->v), p2__dot3(h->m[2], x->v)};
        double bound = tol * p2__norm_scaled(&h->m[0][0], 9) * p2__norm_scaled(x->v, 3);
        if (!(p2__norm_scaled(y, 3) > bound))
            return P2_EDEGENERATE;
        memcpy(out->v, y, sizeof y);
        return P2_OK;
    }
    int e[3], k[3], eh = p2__exponent(&h->m[0][0], 9), ex = p2__exponent(x->v, 3);
    p2_mat3 hs;
    double xs[3], y[3], z[3];
    p2__scale_rows3(&hs, e, h);
    p2__scale_down(xs, x->v, 3, ex);
    for (int i = 0; i < 3; i++) {
        y[i] = p2__dot3(hs.m[i], xs);
        k[i] = e[i] + ex;
    }
    /* Hx = 0: x is the null vector of a singular H, to the tolerance,
     * |Hx| <= tol |H|_F |x|, both sides at the scale 2^top of Hx */
    int top = p2__scale_up_each(z, y, k, 3);
    if (top == INT_MIN)
        return P2_EDEGENERATE;
    for (int i = 0; i < 3; i++)
        z[i] = p2__ldexp(y[i], k[i] - top);
    p2_mat3 hw;
    p2__scale_down(&hw.m[0][0], &h->m[0][0], 9, eh);
    double bound = tol * p2__norm_scaled(&hw.m[0][0], 9) * p2__norm_scaled(xs, 3);
    if (!(p2__norm_scaled(z, 3) > p2__ldexp(bound, eh + ex - top)))
        return P2_EDEGENERATE;
    (void)p2__scale_up_each(out->v, y, k, 3);
    return P2_OK;
}

/* l' = H^-T l HZ (2.6), as adj(H)^T l / det H */
P2_API int p2_map_line(p2_vec3 *out, const p2_mat3 *h, const p2_vec3 *l, double tol)
{
    P2_REQUIRE(out && h && l);
    p2_mat3 adj;
    int e[3], de, el, k[3];
    double dm;
    int rc = scaled_adjugate(&adj, e, &dm, &de, &el, h, l->v, 3, tol);
    if (rc != P2_OK)
        return rc;
    double ls[3], y[3];
    p2__scale_down(ls, l->v, 3, el);
    /* H^-T l = D adj(hs)^T l / det hs: entry i at 2^(el - e_i - de) */
    for (int i = 0; i < 3; i++) {
        y[i] = (E(&adj, 0, i) * ls[0] + E(&adj, 1, i) * ls[1] + E(&adj, 2, i) * ls[2]) / dm;
        k[i] = el - e[i] - de;
    }
    (void)p2__scale_up_each(out->v, y, k, 3);
    return P2_OK;
}

/* C' = H^-T C H^-1 (HZ result 2.13), as adj(H)^T C adj(H) / det(H)^2 */
P2_API int p2_map_conic(p2_mat3 *out, const p2_mat3 *h, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(out && h && c);
    p2_mat3 adj, cs, r;
    int e[3], de, ec, k[9];
    double dm;
    int rc = scaled_adjugate(&adj, e, &dm, &de, &ec, h, &c->m[0][0], 9, tol);
    if (rc != P2_OK)
        return rc;
    p2__scale_down(&cs.m[0][0], &c->m[0][0], 9, ec);
    p2__congruence3(&r.m[0][0], &adj.m[0][0], &cs.m[0][0]);
    /* C' = D adj(hs)^T C adj(hs) D / det(hs)^2: entry ij at
     * 2^(ec - 2 de - e_i - e_j) */
    for (int q = 0; q < 9; q++) {
        r.m[q / 3][q % 3] = r.m[q / 3][q % 3] / dm / dm;
        k[q] = ec - 2 * de - e[q / 3] - e[q % 3];
    }
    if (is_symmetric(c))
        p2__symmetrize(&r.m[0][0], 3);
    (void)p2__scale_up_each(&out->m[0][0], &r.m[0][0], k, 9);
    return P2_OK;
}

/* C*' = H C* H^T (HZ result 2.14); no inverse, so a singular H is accepted */
P2_API int p2_map_dual_conic(p2_mat3 *out, const p2_mat3 *h, const p2_mat3 *cs)
{
    P2_REQUIRE(out && h && cs);
    P2_REQUIRE_FINITE(h->m, 9);
    P2_REQUIRE_FINITE(cs->m, 9);
    if (p2__is_zero(&h->m[0][0], 9) || p2__is_zero(&cs->m[0][0], 9))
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
