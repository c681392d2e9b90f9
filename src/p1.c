/*
 * p1.c — the projective geometry of the line P^1 (HZ §2.5): points are
 * homogeneous 2-vectors x = (x1, x2), x2 = 0 the ideal point, and a
 * projectivity is a non-singular 2x2 matrix, x' = H x.
 */
#include <float.h>
#include <string.h>

#include "hierarchy_internal.h"

/* Cross(x1, x2; x3, x4) = |x1 x2| |x3 x4| / (|x1 x3| |x2 x4|) (HZ §2.5) */
P2_API int p2_p1_cross_ratio(double *cr, const double x[8], double tol)
{
    P2_REQUIRE(cr && x);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(x, 8);
    double u[4][2];
    if (!p2__unit_rows(&u[0][0], x, 4, 2))
        return P2_EDEGENERATE;
    double d13 = p2__bracket2(u[0], u[2]), d24 = p2__bracket2(u[1], u[3]);
    /* |xi xj| of unit vectors is the sine of their angle: x1 = x3 or x2 = x4
     * makes the cross ratio infinite */
    if (!(fabs(d13) > tol) || !(fabs(d24) > tol))
        return P2_EDEGENERATE;
    /* cr = |x1 x2| |x3 x4| / (|x1 x3| |x2 x4|) */
    return p2__cross_quotient(cr, p2__bracket2(u[0], u[1]), p2__bracket2(u[2], u[3]), d13, d24);
}

static int singular2(const p2_mat2 *h, double tol)
{
    double mx = p2__maxabs(&h->m[0][0], 4), b[4];
    if (mx == 0.0)
        return 1;
    for (int k = 0; k < 4; k++)
        b[k] = h->m[k / 2][k % 2] / mx; /* no overflow in det */
    double n = p2__norm(b, 4);
    double det = b[0] * b[3] - b[1] * b[2];
    /* 2 |det| / |H|_F^2 = 2 s1 s2 / (s1^2 + s2^2) lies in [0, 1] */
    return n == 0.0 || det == 0.0 || !(2.0 * fabs(det / n) > tol * n);
}

/* y_k = H x_k for n points; y may be x.  A point that maps to (0, 0) is
 * impossible for a non-singular H; (0, 0) in x is not a point. */
P2_API int p2_p1_map(double *y, const p2_mat2 *h, size_t n, const double *x)
{
    P2_REQUIRE(y && h && x);
    P2_REQUIRE_FINITE(h->m, 4);
    P2_REQUIRE_FINITE(x, 2 * n);
    if (singular2(h, 0.0))
        return P2_EDEGENERATE;
    for (size_t k = 0; k < n; k++) {
        double a = x[2 * k], b = x[2 * k + 1];
        if (a == 0.0 && b == 0.0)
            return P2_EDEGENERATE;
        /* H x beyond DBL_MAX, found before y (which may be x) is written */
        if (!isfinite(h->m[0][0] * a + h->m[0][1] * b) || !isfinite(h->m[1][0] * a + h->m[1][1] * b))
            return P2_ERANGE;
    }
    for (size_t k = 0; k < n; k++) {
        double a = x[2 * k], b = x[2 * k + 1];
        y[2 * k] = h->m[0][0] * a + h->m[0][1] * b;
        y[2 * k + 1] = h->m[1][0] * a + h->m[1][1] * b;
    }
    return P2_OK;
}

/*
 * The projectivity with H x_i ~ y_i, i = 1, 2, 3.  B_x = [a x1, b x2] with
 * a x1 + b x2 = x3 maps (1,0), (0,1), (1,1) to the x_i; by Cramer,
 * (a, b) ~ (|x3 x2|, |x1 x3|).  Then H ~ B_y adj(B_x).
 */
static int basis(double m[2][2], const double *x, double tol)
{
    double u[3][2];
    if (!p2__unit_rows(&u[0][0], x, 3, 2))
        return 0;
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++) {
            double d = p2__bracket2(u[i], u[j]);
            if (!(fabs(d) > tol) || d == 0.0)
                return 0; /* two of the points coincide */
        }
    double a = p2__bracket2(u[2], u[1]), b = p2__bracket2(u[0], u[2]);
    m[0][0] = a * u[0][0];
    m[1][0] = a * u[0][1];
    m[0][1] = b * u[1][0];
    m[1][1] = b * u[1][1];
    return 1;
}

P2_API int p2_p1_from_3pt(p2_mat2 *h, const double x[6], const double y[6], double tol)
{
    P2_REQUIRE(h && x && y);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(x, 6);
    P2_REQUIRE_FINITE(y, 6);
    double bx[2][2], by[2][2];
    if (!basis(bx, x, tol) || !basis(by, y, tol))
        return P2_EDEGENERATE;
    double adj[2][2] = {{bx[1][1], -bx[0][1]}, {-bx[1][0], bx[0][0]}};
    double r[4];
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            r[2 * i + j] = by[i][0] * adj[0][j] + by[i][1] * adj[1][j];
    p2__normalize_n(r, r, 4);
    memcpy(h->m, r, sizeof r);
    return P2_OK;
}

/*
 * The fixed points of H are its eigenvectors.  With e = (h11 - h22) / 2,
 * the eigenvalues are (tr H)/2 +- sqrt(D)/2, D = (h11 - h22)^2 + 4 h12 h21;
 * D / |H|_F^2 > tol: two real points, |D| <= tol |H|_F^2: a double point,
 * else a complex conjugate pair.  An eigenvector of mu = (tr H)/2 + g is
 * (h12, g - e) or (g + e, h21), whichever has no cancellation.
 */
P2_API int p2_p1_fixed_points(int *kind, double f[4], const p2_mat2 *h, double tol)
{
    P2_REQUIRE(kind && f && h);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 4);
    if (singular2(h, tol))
        return P2_EDEGENERATE;
    double hm[4];
    memcpy(hm, h->m, sizeof hm);
    p2__normalize_n(hm, hm, 4); /* |H|_F = 1 from here on */
    double a = hm[0], b = hm[1], c = hm[2], d = hm[3];
    double e = 0.5 * (a - d);
    double disc = 4.0 * (e * e + b * c); /* D */
    double out[4];
    int k;
    if (hypot(e, hypot(b, c)) <= tol) {
        k = P2_P1_FIXED_ALL; /* H ~ I */
        out[0] = 1; out[1] = 0; out[2] = 0; out[3] = 1;
    } else if (disc > tol) {
        double g = 0.5 * sqrt(disc), tr2 = 0.5 * (a + d);
        double p[2], q[2]; /* eigenvectors of tr/2 + g and tr/2 - g */
        if (e >= 0.0) {
            p[0] = g + e; p[1] = c;
            q[0] = b;     q[1] = -(g + e);
        } else {
            p[0] = b;     p[1] = g - e;
            q[0] = e - g; q[1] = c;
        }
        p2__normalize_n(p, p, 2);
        p2__normalize_n(q, q, 2);
        /* the point of the eigenvalue of larger magnitude first: the same
         * order for H and kH, k < 0 included */
        int swap = fabs(tr2 - g) > fabs(tr2 + g)
                || (fabs(tr2 - g) == fabs(tr2 + g) && q[0] > p[0]);
        k = P2_P1_FIXED_REAL;
        if (swap) {
            out[0] = q[0]; out[1] = q[1]; out[2] = p[0]; out[3] = p[1];
        } else {
            out[0] = p[0]; out[1] = p[1]; out[2] = q[0]; out[3] = q[1];
        }
    } else if (disc >= -tol) {
        k = P2_P1_FIXED_DOUBLE;
        double p[2];
        if (hypot(b, e) >= hypot(e, c)) {
            p[0] = b; p[1] = -e;
        } else {
            p[0] = e; p[1] = c;
        }
        p2__normalize_n(p, p, 2);
        out[0] = out[2] = p[0];
        out[1] = out[3] = p[1];
    } else {
        /* (h12, -e + i g), g = sqrt(-D)/2; h12 != 0 since h12 h21 < -e^2 */
        k = P2_P1_FIXED_COMPLEX;
        double g = 0.5 * sqrt(-disc);
        double nn = hypot(b, hypot(e, g));
        double sg = b < 0.0 ? -1.0 : 1.0;
        out[0] = sg * b / nn;
        out[1] = -sg * e / nn;
        out[2] = 0.0;
        out[3] = sg * g / nn;
    }
    *kind = k;
    memcpy(f, out, sizeof out);
    return P2_OK;
}
