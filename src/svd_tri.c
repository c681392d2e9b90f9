/*
 * svd_tri.c — the smallest singular pair of a square upper-triangular R,
 * as the streaming QR gives it (svd.h), layer 2.
 *
 * The vector comes from inverse iteration, v <- R^-1 R^-T v: two
 * triangular solves a step, each backward stable in R, no normal matrix
 * formed.  The singular values come from LAPACK (svd.c), unless the caller
 * only needs the pencil test sigma_(n-1) > tol sigma_1 (p2__dlt_finish
 * without an info struct): then the iteration's result is certified
 * without the full SVD, by a backward error and a gap.
 *
 * The certificate.  Let x (unit) be the iterate, y = R^-T x / |R^-T x|,
 * s = y^T R x, and the residuals
 *     r1 = R x - s y,   r2 = R^T y - s x.
 * Since r2^T x = y^T r1, the matrix
 *     E = -r1 x^T - y r2^T + (y^T r1) y x^T,   |E| <= 2 |r1| + |r2| = beta,
 * makes (x, y, s) an exact singular triple of R + E.  By Weyl
 * sigma_(n-1)(R + E) >= sigma_(n-1)(R) - beta, so when s + beta is below a
 * lower bound of sigma_(n-1)(R), s is the smallest singular value of R + E
 * and x its vector: x is the exact smallest singular vector of a matrix
 * within beta of R, beta <= 32 n eps |R|_F, which is the backward error
 * the SVD's own vector has.  Two lower bounds of sigma_(n-1), both from
 * computed triangular inverses X, T X = I - F with |F| <= g |T|_F |X|_F
 * (each column solve is backward stable; g about m eps for m x m):
 *   - cheap: sum_(i<n) sigma_i^-2 = |R^-1|_F^2 - sigma_n^-2, with
 *     |R^-1|_F <= |X|_F / (1 - |F|) and sigma_n <= s + beta; it cancels
 *     when sigma_n is near the rounding (exact data), and then
 *   - deflated: with P the Householder reflection taking e1 to x,
 *     RP = [R x, B], and B (n x n-1) interlaces, sigma_(n-1)(R) >=
 *     sigma_min(B) = sigma_min(T) >= (1 - |F|) / |X|_F for B's triangular
 *     factor T.
 * Rounding in these products is covered by explicit slacks of a few
 * n eps |R|_F.  Anything short of the certificate goes to LAPACK.
 */
#include <string.h>

#include "internal.h"
#include "svd.h"

#define EPS DBL_EPSILON

/* y = A^-T b, A upper triangular n x n row-major, inv its reciprocal
 * pivots (forward substitution) */
P2_INLINE void solve_upper_t(double *y, const double *a, const double *inv, const double *b, int n)
{
    for (int i = 0; i < n; i++) {
        double acc = b[i];
        for (int k = 0; k < i; k++)
            acc -= a[k * n + i] * y[k];
        y[i] = acc * inv[i];
    }
}

/* y = A^-1 y in place (back substitution) */
P2_INLINE void solve_upper(double *y, const double *a, const double *inv, int n)
{
    for (int i = n - 1; i >= 0; i--) {
        double acc = y[i];
        for (int k = i + 1; k < n; k++)
            acc -= a[i * n + k] * y[k];
        y[i] = acc * inv[i];
    }
}

/*
 * Inverse iteration from the uniform unit vector: 1 when it settles (no
 * entry moves by more than 4 eps) within 40 steps, x the unit iterate and
 * y = R^-T x_prev normalised, with the sign of R x.  The error contracts
 * by (s_n / s_(n-1))^2 a step.
 */
P2_INLINE int iterate(double *x, double *y, const double *a, const int n)
{
    double u[P2_SVD_MAX], z[P2_SVD_MAX], inv[P2_SVD_MAX];
    for (int i = 0; i < n; i++) {
        x[i] = 1.0 / sqrt((double)n);
        inv[i] = 1.0 / a[i * n + i];
    }
    for (int it = 0; it < 40; it++) {
        solve_upper_t(u, a, inv, x, n);            /* R^T u = x */
        memcpy(z, u, (size_t)n * sizeof *z);
        solve_upper(z, a, inv, n);                 /* R z = u   */
        /* an overflow (a pivot lifted to rounding) ends it, unsettled */
        double norm = p2__norm_scaled(z, (size_t)n), change = 0.0, dot = 0.0;
        if (!(norm > 0.0) || !isfinite(norm))
            return 0;
        for (int i = 0; i < n; i++)
            dot += z[i] * x[i];
        double f = (dot < 0.0 ? -1.0 : 1.0) / norm, sg = dot < 0.0 ? -1.0 : 1.0;
        for (int i = 0; i < n; i++) {
            double zi = f * z[i];
            change = fmax(change, fabs(zi - x[i]));
            x[i] = zi;
        }
        if (change <= 4.0 * EPS) {
            double nu = p2__norm_scaled(u, (size_t)n); /* R x = sg u / norm */
            if (!(nu > 0.0) || !isfinite(nu))
                return 0;
            for (int i = 0; i < n; i++)
                y[i] = sg * u[i] / nu;
            return 1;
        }
    }
    return 0;
}

/* with n a constant for the DLT's 9 unknowns, so that the solves unroll
 * (the same operations in the same order: the same bits) */
static int inverse_iteration(double *x, double *y, const double *a, int n)
{
    return n == 9 ? iterate(x, y, a, 9) : iterate(x, y, a, n);
}

/*
 * |X|_F for X the computed inverse of the m x m upper-triangular t (rows
 * of stride ld), column by column, and *phi >= |T X - I|: each column's
 * solve is backward stable, |dT| <= g |T| with g = (m + 1) eps / (1 -
 * (m + 1) eps) (the reciprocal pivots count once), so T X = I - F with
 * |F| <= g |T|_F |X|_F.  0 when the inverse overflows.
 */
static double tri_inverse_fro(double *phi, const double *t, int ld, int m)
{
    double xf2 = 0.0, tf2 = 0.0, col[P2_SVD_MAX], inv[P2_SVD_MAX];
    for (int j = 0; j < m; j++)
        inv[j] = 1.0 / t[j * ld + j];
    for (int j = 0; j < m; j++) {
        for (int i = 0; i <= j; i++)
            tf2 += t[i * ld + j] * t[i * ld + j];
        col[j] = inv[j];                           /* T col = e_j */
        for (int i = j - 1; i >= 0; i--) {
            double acc = 0.0;
            for (int k = i + 1; k <= j; k++)
                acc -= t[i * ld + k] * col[k];
            col[i] = acc * inv[i];
        }
        for (int i = 0; i <= j; i++)
            xf2 += col[i] * col[i];
    }
    /* the sums of squares carry a relative error below m^2 eps */
    double g = (m + 1) * EPS / (1.0 - (m + 1) * EPS), xf = sqrt(xf2 * (1.0 + m * m * EPS));
    *phi = g * sqrt(tf2 * (1.0 + m * m * EPS)) * xf;
    return isfinite(xf) && isfinite(*phi) ? xf : 0.0;
}

/*
 * sigma_(n-1)(R) >= 1 / sqrt(|R^-1|_F^2 - sigma_n^-2), the sum of the other
 * sigma_i^-2, with |R^-1|_F <= |X|_F / (1 - phi) (R^-1 = X (I - F)^-1) and
 * sigma_n <= s + beta (Weyl).  Cheap, but it cancels when sigma_n << the
 * rounding of |X|_F: then 0, and the deflated bound below decides.
 */
static double inverse_bound(const double *a, int n, double smax)
{
    double phi, xf = tri_inverse_fro(&phi, a, n, n);
    if (!(xf > 0.0) || !(phi < 0.5))
        return 0.0;
    double up = xf / (1.0 - phi), rest = up * up - 1.0 / (smax * smax);
    return rest > 0.0 ? (1.0 - 4.0 * EPS) / sqrt(rest) : 0.0;
}

/*
 * sigma_(n-1)(R) >= sigma_min(B) >= (1 - phi) / |X|_F, B = (R P)[:, 1:]
 * with P e1 = x / alpha (P = I - c h h^T, h = x - alpha e1), X the
 * computed inverse of B's triangular factor T; less a slack of 16 n^2 eps
 * |R|_F for the rounding in R P and its QR, both backward stable.
 */
static double deflated_bound(const double *a, const double *x, int n, double fro)
{
    double h[P2_SVD_MAX], rh[P2_SVD_MAX];
    memcpy(h, x, (size_t)n * sizeof *h);
    double nx = p2__norm_scaled(x, (size_t)n), alpha = x[0] < 0.0 ? nx : -nx;
    h[0] -= alpha;
    double nh = p2__norm_scaled(h, (size_t)n), c = 2.0 / (nh * nh);
    for (int i = 0; i < n; i++) {
        double acc = 0.0;
        for (int k = i; k < n; k++)
            acc += a[i * n + k] * h[k];
        rh[i] = c * acc;
    }
    p2__qr q;
    p2__qr_init(&q, n - 1);
    for (int i = 0; i < n; i++) {
        double row[P2_QR_MAXCOL];
        for (int j = 1; j < n; j++)
            row[j - 1] = a[i * n + j] - rh[i] * h[j];
        p2__qr_add(&q, row);
    }
    p2__qr_flush(&q);
    double phi, xf = tri_inverse_fro(&phi, &q.r[0][0], P2_QR_MAXCOL, n - 1);
    if (!(xf > 0.0) || !(phi < 0.5))
        return 0.0;
    return (1.0 - phi) / xf * (1.0 - 4.0 * EPS) - 16.0 * n * n * EPS * fro;
}

/*
 * The certificate of the header comment for the iterate (x, y) of a (R
 * scaled by big, n x n, upper triangular): 1 and s[n-1] = s (R + E's
 * smallest singular value), s[n-2] <= sigma_(n-1), s[0..n-3] = |R|_F >=
 * sigma_1, all times big; 0 when the certificate fails.
 */
static int certify(double *s, const double *x, const double *yin, const double *a, int n,
                   double big)
{
    double y[P2_SVD_MAX], rx[P2_SVD_MAX], r1[P2_SVD_MAX], r2[P2_SVD_MAX];
    double sig = 0.0;
    for (int i = 0; i < n; i++) {                  /* R x */
        double acc = 0.0;
        for (int k = i; k < n; k++)
            acc += a[i * n + k] * x[k];
        rx[i] = acc;
        sig += yin[i] * acc;
    }
    double sg = sig < 0.0 ? -1.0 : 1.0;
    sig = fabs(sig);
    for (int i = 0; i < n; i++) {
        y[i] = sg * yin[i];
        r1[i] = rx[i] - sig * y[i];
    }
    for (int j = 0; j < n; j++) {                  /* R^T y - s x */
        double acc = 0.0;
        for (int i = 0; i <= j; i++)
            acc += a[i * n + j] * y[i];
        r2[j] = acc - sig * x[j];
    }
    double fro = p2__norm_scaled(a, (size_t)(n * n));
    double slack = 4.0 * (n + 2) * EPS * fro;      /* the products, the unit norms */
    double beta = 2.0 * p2__norm_scaled(r1, (size_t)n) + p2__norm_scaled(r2, (size_t)n) + slack;
    if (!(beta <= 32.0 * n * EPS * fro))
        return 0;
    double lower = inverse_bound(a, n, sig + beta);
    if (!(sig + beta < lower))
        lower = deflated_bound(a, x, n, fro);
    if (!(sig + beta < lower))
        return 0;
    double out[P2_SVD_MAX];
    for (int i = 0; i < n - 2; i++)
        out[i] = fro * big;
    out[n - 2] = lower * big;
    out[n - 1] = sig * big;
    return p2__put_finite(s, out, (size_t)n, P2_ERANGE) == P2_OK;
}

int p2__svd_smallest_tri(double *v, double *s, int n, const double *r, double tol)
{
    P2_REQUIRE(v && s && r && n >= 2 && n <= P2_SVD_MAX);
    P2_REQUIRE_FINITE(r, (size_t)n * (size_t)n);
    /* R scaled by a power of two to a largest entry in [0.5, 1) (a, the
     * certificate's), and with vanishing pivots lifted to rounding (al,
     * the solves') */
    int e = p2__exponent(r, (size_t)n * (size_t)n);
    double big = p2__maxabs(r, (size_t)n * (size_t)n) > 0.0 ? ldexp(1.0, e) : 0.0;
    double a[P2_SVD_MAX * P2_SVD_MAX], al[P2_SVD_MAX * P2_SVD_MAX];
    double x[P2_SVD_MAX], y[P2_SVD_MAX];
    int settled = -1; /* -1: not run */
    if (big > 0.0) {
        for (int i = 0; i < n * n; i++)
            a[i] = al[i] = p2__ldexp(r[i], -e); /* exact, but for subnormals */
        const double tiny = (double)n * EPS;
        for (int i = 0; i < n; i++)
            if (fabs(al[i * n + i]) < tiny)
                al[i * n + i] = al[i * n + i] < 0.0 ? -tiny : tiny;
        if (tol > 0.0 && n - 1 <= P2_QR_MAXCOL) {
            double sb[P2_SVD_MAX];
            settled = inverse_iteration(x, y, al, n);
            if (settled && certify(sb, x, y, a, n, big) && sb[n - 2] > tol * sb[0]) {
                memcpy(s, sb, (size_t)n * sizeof *s);
                memcpy(v, x, (size_t)n * sizeof *v);
                return P2_OK;
            }
        }
    }
    /* the singular values from LAPACK; the iterate when the iteration
     * contracts by 1/4 a step or faster and settles, else the SVD's vector
     * (at once when the iteration ran and did not settle: whatever the
     * values, the vector is then the SVD's, with its own values) */
    if (settled == 0)
        return p2__svd_smallest(v, s, n, n, r);
    int rc = p2__svd(s, NULL, n, n, r);
    if (rc != P2_OK)
        return rc;
    double rate = s[n - 2] > 0.0 ? s[n - 1] / s[n - 2] : 1.0;
    if (!(rate * rate < 0.25) || !(big > 0.0))
        return p2__svd_smallest(v, s, n, n, r);
    if (settled < 0)
        settled = inverse_iteration(x, y, al, n);
    if (!settled)
        return p2__svd_smallest(v, s, n, n, r);
    memcpy(v, x, (size_t)n * sizeof *v);
    return P2_OK;
}
