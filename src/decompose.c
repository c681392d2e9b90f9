/*
 * decompose.c — the affine decomposition A = R(theta) R(-phi) D R(phi)
 * HZ (2.12) through a closed-form 2x2 SVD, and the decompositions of a
 * projectivity H = H_S H_A H_P HZ (2.16) and H = H_P H_A H_S HZ (2.17).
 */
#include <string.h>

#include "hierarchy_internal.h"

/* ---- 2.12 ------------------------------------------------------------ */

/* r = R(x) */
static p2_mat2 rot2(double x)
{
    double c = cos(x), s = sin(x);
    p2_mat2 r = {{{c, -s}, {s, c}}};
    return r;
}

static p2_mat2 mul2(p2_mat2 a, p2_mat2 b)
{
    p2_mat2 c;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            c.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j];
    return c;
}

/* A = R(theta) R(-phi) diag(lambda1, lambda2) R(phi) HZ (2.12) */
P2_API int p2_affine_compose(p2_mat3 *h, const p2_affine_parts *p)
{
    P2_REQUIRE(h && p);
    P2_REQUIRE(p->size >= sizeof(p2_affine_parts));
    if (!isfinite(p->theta) || !isfinite(p->phi) || !isfinite(p->lambda1)
        || !isfinite(p->lambda2))
        return P2_ENONFINITE;
    P2_REQUIRE_FINITE(p->t, 2);
    if (p->lambda1 == 0.0 || p->lambda2 == 0.0)
        return P2_EDEGENERATE;
    p2_mat2 d = {{{p->lambda1, 0}, {0, p->lambda2}}};
    p2_mat2 a = mul2(rot2(p->theta), mul2(rot2(-p->phi), mul2(d, rot2(p->phi))));
    p2_mat3 out = {{{a.m[0][0], a.m[0][1], p->t[0]}, {a.m[1][0], a.m[1][1], p->t[1]}, {0, 0, 1}}};
    *h = out;
    return P2_OK;
}

/*
 * The closed-form SVD.  With A = P + Q, P = rho_p R(alpha) conformal and
 * Q = rho_q [cos b, sin b; sin b, -cos b] anticonformal,
 *     A = R(alpha) (rho_p I + R(-alpha) Q),
 * and the bracket is symmetric, with eigenvalues rho_p +- rho_q along the
 * directions (beta - alpha)/2 and that + pi/2.  So theta = alpha,
 * -phi = (beta - alpha)/2, lambda1 = rho_p + rho_q >= |lambda2| =
 * |rho_p - rho_q|, and the sign of lambda2 is the sign of det A.
 * When rho_q = 0 (a similarity, D = lambda I) phi is free: phi = 0; when
 * rho_p = 0 theta is free: theta = 0.
 */
P2_API int p2_affine_decompose(p2_affine_parts *parts, const p2_mat3 *h, double tol)
{
    P2_REQUIRE(parts && h);
    P2_REQUIRE(parts->size >= sizeof(p2_affine_parts));
    p2_mat2 a;
    double t[2];
    int rc = p2__affine_view(&a, t, h, tol, P2_CLASS_AFFINE);
    if (rc != P2_OK)
        return rc;
    p2__conformal c = p2__split2(a.m[0][0], a.m[0][1], a.m[1][0], a.m[1][1]);
    double theta = c.rho_p > 0.0 ? p2__wrap_pi(c.alpha) : 0.0; /* atan2 may give -pi */
    double phi = 0.0;
    if (c.rho_q > 0.0) {
        phi = remainder(0.5 * (theta - c.beta), P2_PI); /* [-pi/2, pi/2] */
        if (phi < 0.0)
            phi += P2_PI;
        if (phi >= P2_PI)
            phi = 0.0;
    }
    /* lambda1 = rho_p + rho_q, the larger singular value, may exceed DBL_MAX */
    double lambda1 = c.rho_p + c.rho_q;
    if (!isfinite(lambda1))
        return P2_ERANGE;
    parts->theta = theta;
    parts->phi = phi;
    parts->lambda1 = lambda1;
    parts->lambda2 = c.rho_p - c.rho_q;
    parts->t[0] = t[0];
    parts->t[1] = t[1];
    return P2_OK;
}

/* ---- 2.16 and 2.17 --------------------------------------------------- */

/* every number of a decomposition is finite */
static int decomposition_finite(const p2_decomposition *d)
{
    const p2_mat3 *m[3] = {&d->hs, &d->ha, &d->hp};
    for (int i = 0; i < 3; i++)
        if (!p2__all_finite(&m[i]->m[0][0], 9))
            return 0;
    double rest[10] = {d->scale, d->s, d->theta, d->t[0], d->t[1], d->k.m[0][0], d->k.m[0][1],
                       d->k.m[1][1], d->v[0], d->v[1]};
    return p2__all_finite(rest, 10) && isfinite(d->v33);
}

/* d from its scale, theta, eps, U = s K / mx, t, v, v33 (every member but
 * size); P2_ERANGE, d untouched, when a number is not finite */
static int fill(p2_decomposition *out, double scale, double theta, int eps, const p2_mat2 *um,
                double mx, const double t[2], const double v[2], double v33)
{
    p2_decomposition dd = *out, *d = &dd;
    const double (*u)[2] = um->m;
    double s = sqrt(u[0][0]) * sqrt(u[1][1]); /* det K = 1 */
    d->scale = scale;
    d->s = s * mx;
    d->theta = p2__wrap_pi(theta);
    d->eps = eps;
    d->t[0] = t[0];
    d->t[1] = t[1];
    d->k.m[0][0] = u[0][0] / s;
    d->k.m[0][1] = u[0][1] / s;
    d->k.m[1][0] = 0.0;
    d->k.m[1][1] = u[1][1] / s;
    d->v[0] = v[0];
    d->v[1] = v[1];
    d->v33 = v33;
    p2__similarity(&d->hs, d->s, d->theta, t, eps);
    p2_mat3 ha = {{{d->k.m[0][0], d->k.m[0][1], 0}, {0, d->k.m[1][1], 0}, {0, 0, 1}}};
    p2_mat3 hp = {{{1, 0, 0}, {0, 1, 0}, {v[0], v[1], v33}}};
    d->ha = ha;
    d->hp = hp;
    if (!decomposition_finite(d))
        return P2_ERANGE;
    *out = dd;
    return P2_OK;
}

/*
 * H = H_S H_A H_P HZ (2.16): the product's last row is (v^T, v33), so H_P
 * takes H's own last row and the equality is exact, whatever the scale of
 * H; t = (h13, h23) / v33, and s R K = A - t v^T = M.  M = R U by a QR
 * factorisation with u11 > 0 and R = R(theta) diag(eps, 1), eps = sign det M
 * (= sign det H / v33), which makes u22 > 0; then s = sqrt(det U), K = U/s.
 */
P2_API int p2_decompose_sap(p2_decomposition *d, const p2_mat3 *h, double tol)
{
    P2_REQUIRE(d && h);
    P2_REQUIRE(d->size >= sizeof(p2_decomposition));
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    p2_mat3 b;
    if (!p2__rescale(&b, h) || p2__singular3(&b, tol))
        return P2_EDEGENERATE;
    double n = p2__frob3(&b);
    if (!(fabs(b.m[2][2]) > tol * n) || b.m[2][2] == 0.0)
        return P2_EDEGENERATE; /* 2.16 needs v != 0 */
    /* on the rescaled b = H / mx: t and K do not depend on the scale,
     * s(H) = mx s(b), and v, v33 are H's own */
    double mx = p2__max_abs9(h);
    double t[2] = {b.m[0][2] / b.m[2][2], b.m[1][2] / b.m[2][2]};
    double m[2][2];
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            m[i][j] = b.m[i][j] - t[i] * b.m[2][j];
    double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    int eps = det < 0.0 ? -1 : 1;
    double u11 = hypot(m[0][0], m[1][0]);
    if (det == 0.0 || u11 == 0.0)
        return P2_EDEGENERATE;
    /* first column of R: eps (cos theta, sin theta) = m1 / u11 */
    double theta = atan2(eps * m[1][0], eps * m[0][0]);
    double c = cos(theta), s = sin(theta);
    double r1[2] = {eps * c, eps * s}, r2[2] = {-s, c};
    p2_mat2 u = {{{u11, r1[0] * m[0][1] + r1[1] * m[1][1]},
                  {0.0, r2[0] * m[0][1] + r2[1] * m[1][1]}}};
    if (!(u.m[1][1] > 0.0))
        return P2_EDEGENERATE;
    double v[2] = {h->m[2][0], h->m[2][1]};
    /* P2_ERANGE: t = (h13, h23) / v33 or s beyond DBL_MAX, v33 tiny beside
     * H, with tol below it */
    return fill(d, 1.0, theta, eps, &u, mx, t, v, h->m[2][2]);
}

/*
 * H = lambda H_P H_A H_S HZ (2.17), H_P = [I 0; v^T 1]:
 *   lambda s K R = A,  lambda K t = (h13, h23),  v^T A = (h31, h32),
 *   lambda = h33 - v^T (h13, h23) = det H / det A (Schur complement).
 * A / lambda = U R is an RQ factorisation with R = R(theta) diag(eps, 1),
 * u22 = |second row| > 0, eps = sign det A so that u11 > 0.  It needs
 * det A != 0: 2 |det A| <= tol |H|_F^2 gives P2_EDEGENERATE.
 */
P2_API int p2_decompose_pas(p2_decomposition *d, const p2_mat3 *h, double tol)
{
    P2_REQUIRE(d && h);
    P2_REQUIRE(d->size >= sizeof(p2_decomposition));
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    p2_mat3 b;
    if (!p2__rescale(&b, h) || p2__singular3(&b, tol))
        return P2_EDEGENERATE;
    double n = p2__frob3(&b);
    double det_b = b.m[0][0] * b.m[1][1] - b.m[0][1] * b.m[1][0];
    if (!(2.0 * fabs(det_b) > tol * n * n) || det_b == 0.0)
        return P2_EDEGENERATE;
    /* on the rescaled b, then back: lambda(H) = lambda(b) * max|h| */
    double lambda_b = p2__det3(&b) / det_b;
    double scale = lambda_b * p2__max_abs9(h);
    /* v^T A = w: v = A^-T w by Cramer, on b (v does not depend on the
     * scale), with A and w scaled by 2^-ea, ea the exponent of A's largest
     * entry: v is unchanged, and det A keeps its bits when A is tiny */
    int ea = p2__exponent(&b.m[0][0], 2);
    ea = ea > p2__exponent(&b.m[1][0], 2) ? ea : p2__exponent(&b.m[1][0], 2);
    double a[2][2], w[2];
    p2__scale_down(a[0], b.m[0], 2, ea);
    p2__scale_down(a[1], b.m[1], 2, ea);
    p2__scale_down(w, b.m[2], 2, ea);
    double det_a = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    double v[2] = {(w[0] * a[1][1] - w[1] * a[1][0]) / det_a,
                   (w[1] * a[0][0] - w[0] * a[0][1]) / det_a};
    double nm[2][2] = {{b.m[0][0] / lambda_b, b.m[0][1] / lambda_b},
                       {b.m[1][0] / lambda_b, b.m[1][1] / lambda_b}};
    int eps = det_b < 0.0 ? -1 : 1;
    double u22 = hypot(nm[1][0], nm[1][1]);
    /* second row of R: (eps sin theta, cos theta) = n2 / u22 */
    double theta = atan2(eps * nm[1][0], nm[1][1]);
    double c = cos(theta), s = sin(theta);
    double q1[2] = {eps * c, -s}, q2[2] = {eps * s, c};
    p2_mat2 u = {{{nm[0][0] * q1[0] + nm[0][1] * q1[1], nm[0][0] * q2[0] + nm[0][1] * q2[1]},
                  {0.0, u22}}};
    if (!(u.m[0][0] > 0.0) || !(u22 > 0.0))
        return P2_EDEGENERATE;
    /* t = K^-1 (h13, h23) / lambda, with K = U / s: t = s U^-1 (b13, b23) / lambda_b */
    double sk = sqrt(u.m[0][0]) * sqrt(u22);
    double y1 = b.m[1][2] / lambda_b / u22;
    double y0 = (b.m[0][2] / lambda_b - u.m[0][1] * y1) / u.m[0][0];
    double t[2] = {sk * y0, sk * y1};
    /* P2_ERANGE: v = A^-T w or the scale beyond DBL_MAX, A nearly singular,
     * with tol below the rounding of its determinant */
    return fill(d, scale, theta, eps, &u, 1.0, t, v, 1.0);
}
