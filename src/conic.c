/*
 * conic.c — conics and dual conics: representation, evaluation, tangents,
 * polarity and duality (HZ §2.2.3).
 *
 * A conic is the symmetric p2_mat3 C of x^T C x = 0 HZ (2.2); only the
 * symmetric part of an input matrix matters.  Every scale-invariant test
 * works on the unit representative C^ = sym(C) / |sym(C)|_F and on unit
 * homogeneous vectors, so C and kC (k != 0, negative too), x and kx give
 * the same answer.  Homogeneous outputs are unit vectors.
 */
#include <string.h>

#include "conic_frame.h"

/* C of ax^2 + bxy + cy^2 + dx + ey + f = 0 HZ (2.1):
 *     [ a   b/2 d/2 ]
 *     [ b/2 c   e/2 ]
 *     [ d/2 e/2 f   ]                                         HZ (2.2) */
P2_API int p2_conic_from_coeffs(p2_mat3 *c, const double coef[6])
{
    P2_REQUIRE(c && coef);
    P2_REQUIRE_FINITE(coef, 6);
    const double a = coef[0], b = coef[1], cc = coef[2], d = coef[3], e = coef[4], f = coef[5];
    p2_mat3 m = {{{a, 0.5 * b, 0.5 * d}, {0.5 * b, cc, 0.5 * e}, {0.5 * d, 0.5 * e, f}}};
    *c = m;
    return P2_OK;
}

/* The coefficients a..f of HZ (2.1) from any C: b = c12 + c21, and so on, so
 * that the symmetric part is what is read. */
P2_API int p2_conic_to_coeffs(double coef[6], const p2_mat3 *c)
{
    P2_REQUIRE(coef && c);
    P2_REQUIRE_FINITE(c->m, 9);
    const double (*m)[3] = c->m;
    double k[6] = {m[0][0], m[0][1] + m[1][0], m[1][1], m[0][2] + m[2][0], m[1][2] + m[2][1],
                   m[2][2]};
    return p2__put_finite(coef, k, 6, P2_ERANGE); /* b = c12 + c21 beyond DBL_MAX */
}

/* (A + A^T) / 2, halved before the sum so that it cannot overflow. */
P2_API int p2_conic_symmetrize(p2_mat3 *out, const p2_mat3 *a)
{
    P2_REQUIRE(out && a);
    P2_REQUIRE_FINITE(a->m, 9);
    p2_mat3 s;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            s.m[i][j] = 0.5 * a->m[i][j] + 0.5 * a->m[j][i];
    *out = s;
    return P2_OK;
}

/* x^T C x HZ (2.2), as given: not normalised. */
P2_API int p2_conic_eval(double *value, const p2_mat3 *c, const p2_vec3 *x)
{
    P2_REQUIRE(value && c && x);
    P2_REQUIRE_FINITE(c->m, 9);
    P2_REQUIRE_FINITE(x->v, 3);
    double s = 0.0;
    for (int i = 0; i < 3; i++)
        s += x->v[i] * p2__dot3(c->m[i], x->v);
    if (!isfinite(s)) { /* x^T C x = 2^(ec + 2 ex) xs^T Cs xs */
        int ec = p2__exponent(&c->m[0][0], 9), ex = p2__exponent(x->v, 3);
        double cs[9], xs[3];
        p2__scale_down(cs, &c->m[0][0], 9, ec);
        p2__scale_down(xs, x->v, 3, ex);
        s = 0.0;
        for (int i = 0; i < 3; i++)
            s += xs[i] * p2__dot3(cs + 3 * i, xs);
        s = p2__ldexp(s, ec + 2 * ex);
        if (!isfinite(s))
            return P2_ERANGE;
    }
    *value = s;
    return P2_OK;
}

/*
 * Below, the conic in its own frame (p2__conic_sim_of) and the point or
 * line there: every tol is relative to the unit conic of that frame and the
 * unit vector of the point or line in it, so that C, x and H^T C H, H^-1 x
 * (H a similarity) give one answer.
 */

/* x on C: |u^T C_f u| <= tol in the frame, |u| = |C_f|_F = 1. */
P2_API int p2_conic_contains(int *on, const p2_mat3 *c, const p2_vec3 *x, double tol)
{
    P2_REQUIRE(on && c && x);
    p2__conic_sim s;
    double u[3];
    int rc = p2__conic_sim_of(&s, NULL, u, c, x->v, 0, tol);
    if (rc != P2_OK)
        return rc;
    *on = fabs(p2__form(s.q, u, u)) <= tol;
    return P2_OK;
}

/* l = C x, the polar line of x, in the frame: l_f = C_f u, |l_f| <= tol: x
 * is a singular point (the vertex of a degenerate conic) and has no
 * polar; l = G^-T l_f.  tangent: x must be on C to tol (in the frame). */
static int polar(p2_vec3 *l, const p2_mat3 *c, const p2_vec3 *x, double tol, int tangent)
{
    p2__conic_sim s;
    double u[3], y[3];
    int rc = p2__conic_sim_of(&s, NULL, u, c, x->v, 0, tol);
    if (rc != P2_OK)
        return rc;
    if (tangent && !(fabs(p2__form(s.q, u, u)) <= tol))
        return P2_EDEGENERATE;
    for (int i = 0; i < 3; i++)
        y[i] = p2__dot3(s.q[i], u);
    if (!(p2__norm3(y) > tol))
        return P2_EDEGENERATE;
    p2__sim_line_out(l->v, &s, y);
    return P2_OK;
}

P2_API int p2_conic_polar(p2_vec3 *l, const p2_mat3 *c, const p2_vec3 *x, double tol)
{
    P2_REQUIRE(l && c && x);
    return polar(l, c, x, tol, 0);
}

/* The tangent l = C x at a point x of C (HZ result 2.7): the polar of x,
 * refused (P2_EDEGENERATE) when x is not on C to tol (in the frame). */
P2_API int p2_conic_tangent(p2_vec3 *l, const p2_mat3 *c, const p2_vec3 *x, double tol)
{
    P2_REQUIRE(l && c && x);
    return polar(l, c, x, tol, 1);
}

/* The pole x = C^-1 l of a line: u = adj(C_f) l_f in the frame (C_f^-1 l_f
 * up to the factor det C_f), x = G u; C must be non-degenerate to tol
 * (rank 3, as p2_conic_rank says). */
P2_API int p2_conic_pole(p2_vec3 *x, const p2_mat3 *c, const p2_vec3 *l, double tol)
{
    P2_REQUIRE(x && c && l);
    p2__conic_sim s;
    double lf[3], adj[3][3], y[3], out[3];
    int rank, rc = p2__conic_sim_of(&s, &rank, lf, c, l->v, 1, tol);
    if (rc != P2_OK)
        return rc;
    if (rank != 3)
        return P2_EDEGENERATE;
    p2__adj3(&adj[0][0], &s.q[0][0]);
    for (int i = 0; i < 3; i++)
        y[i] = p2__dot3(adj[i], lf);
    if (p2__maxabs(y, 3) == 0.0) /* cannot happen for a regular C_f */
        return P2_EDEGENERATE;
    p2__sim_point_out(out, &s, y);
    memcpy(x->v, out, sizeof out);
    return P2_OK;
}

/* C* = adj(C) (the dual conic, C^-1 up to scale when C is regular, defined
 * for a degenerate C too); computed as adj(C^), a positive multiple of
 * adj(C), so that it cannot overflow.  For a degenerate C, (C*)* != C. */
P2_API int p2_conic_dual(p2_mat3 *dual, const p2_mat3 *c)
{
    P2_REQUIRE(dual && c);
    P2_REQUIRE_FINITE(c->m, 9);
    double q[3][3];
    if (!p2__conic_unit(q, c))
        return P2_EDEGENERATE;
    p2__adj3(&q[0][0], &q[0][0]);
    memcpy(dual->m, q, sizeof q);
    return P2_OK;
}

/* The degenerate dual conic C* = x y^T + y x^T of the lines through x or
 * y (the unit vectors of x and y are used); y = x gives 2 x x^T. */
P2_API int p2_dual_conic_from_points(p2_mat3 *dual, const p2_vec3 *x, const p2_vec3 *y)
{
    P2_REQUIRE(dual && x && y);
    return p2__conic_pair(dual, x->v, y->v);
}

/* C*_inf = I J^T + J I^T = diag(1, 1, 0), I, J = (1, +-i, 0) up to 1/2. */
P2_API int p2_dual_conic_circular_points(p2_mat3 *dual)
{
    P2_REQUIRE(dual);
    static const p2_mat3 c = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}};
    *dual = c;
    return P2_OK;
}
