/*
 * svd.c — the one door to LAPACKE: the SVD of small matrices, and the
 * null-space helpers the estimators build on.
 *
 * LAPACKE's row-major entry points transpose into memory they allocate;
 * this door instead copies the row-major input into a column-major array
 * of its own (the copy that protects the input anyway) and calls the
 * column-major dgesvd_work with a static workspace, so that nothing is
 * allocated.
 */
#include <string.h>

#include <lapacke.h>

#include "internal.h"
#include "svd.h"

/*
 * dgesvd needs lwork >= max(3 min(m,n) + max(m,n), 5 min(m,n)); a block
 * size's worth more lets it use its blocked code.  For m, n <= 16 this
 * bound is generous.
 */
#define SVD_LWORK (5 * P2_SVD_MAX + 64 * P2_SVD_MAX)

int p2__svd(double *s, double *vt, int m, int n, const double *a)
{
    P2_REQUIRE(s && a);
    P2_REQUIRE(m >= 1 && n >= 1 && m <= P2_SVD_MAX && n <= P2_SVD_MAX);
    P2_REQUIRE_FINITE(a, (size_t)m * (size_t)n);
    double acm[P2_SVD_MAX * P2_SVD_MAX];
    double vcm[P2_SVD_MAX * P2_SVD_MAX];
    double work[SVD_LWORK];
    double sv[P2_SVD_MAX];
    for (int i = 0; i < m; i++)
        for (int j = 0; j < n; j++)
            acm[i + j * m] = a[i * n + j];
    lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', vt ? 'A' : 'N',
                                          m, n, acm, m, sv, NULL, 1,
                                          vcm, n, work, SVD_LWORK);
    if (info < 0)
        return P2_EINVAL;
    if (info > 0)
        return P2_ENOCONV;
    int k = m < n ? m : n;
    memcpy(s, sv, (size_t)k * sizeof *s);
    if (vt)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                vt[i * n + j] = vcm[i + j * n];
    return P2_OK;
}

int p2__svd_null(double *basis, double *s, int k, int m, int n, const double *a)
{
    P2_REQUIRE(basis && k >= 1 && k <= n);
    double sv[P2_SVD_MAX];
    double vt[P2_SVD_MAX * P2_SVD_MAX];
    int rc = p2__svd(sv, vt, m, n, a);
    if (rc != P2_OK)
        return rc;
    memcpy(basis, vt + (size_t)(n - k) * (size_t)n, (size_t)k * (size_t)n * sizeof *basis);
    if (s) {
        int r = m < n ? m : n;
        for (int i = 0; i < n; i++)
            s[i] = i < r ? sv[i] : 0.0;
    }
    return P2_OK;
}

int p2__svd_smallest(double *v, double *s, int m, int n, const double *a)
{
    return p2__svd_null(v, s, 1, m, n, a);
}

/*
 * The smallest right singular vector of an n x n upper-triangular r by
 * inverse iteration, v <- R^-1 R^-T v (two triangular solves, no normal
 * matrix formed: each solve is backward stable in R, so the vector is that
 * of a matrix within rounding of R, as from the SVD).  The iteration
 * contracts the error by (s_n / s_(n-1))^2 a step; when that is slower
 * than 1/4, or the iteration does not settle in 40 steps, the full SVD
 * gives the vector instead.  The singular values always come from LAPACK.
 */
int p2__svd_smallest_tri(double *v, double *s, int n, const double *r)
{
    P2_REQUIRE(v && s && r && n >= 2 && n <= P2_SVD_MAX);
    int rc = p2__svd(s, NULL, n, n, r);
    if (rc != P2_OK)
        return rc;
    double rate = s[n - 2] > 0.0 ? s[n - 1] / s[n - 2] : 1.0;
    if (!(rate * rate < 0.25))
        return p2__svd_smallest(v, s, n, n, r);
    /* R scaled to unit largest entry; vanishing pivots lifted to rounding */
    double big = 0.0;
    for (int i = 0; i < n * n; i++)
        big = fabs(r[i]) > big ? fabs(r[i]) : big;
    double a[P2_SVD_MAX * P2_SVD_MAX];
    for (int i = 0; i < n * n; i++)
        a[i] = r[i] / big;
    const double tiny = (double)n * 2.220446049250313e-16;
    for (int i = 0; i < n; i++)
        if (fabs(a[i * n + i]) < tiny)
            a[i * n + i] = a[i * n + i] < 0.0 ? -tiny : tiny;
    double x[P2_SVD_MAX], y[P2_SVD_MAX];
    for (int i = 0; i < n; i++)
        x[i] = 1.0 / sqrt((double)n);
    for (int it = 0; it < 40; it++) {
        for (int i = 0; i < n; i++) {            /* R^T y = x */
            double acc = x[i];
            for (int k = 0; k < i; k++)
                acc -= a[k * n + i] * y[k];
            y[i] = acc / a[i * n + i];
        }
        for (int i = n - 1; i >= 0; i--) {       /* R z = y, z into y */
            double acc = y[i];
            for (int k = i + 1; k < n; k++)
                acc -= a[i * n + k] * y[k];
            y[i] = acc / a[i * n + i];
        }
        double norm = p2__norm(y, (size_t)n), change = 0.0, dot = 0.0;
        if (!(norm > 0.0) || !isfinite(norm))
            break;
        for (int i = 0; i < n; i++)
            dot += y[i] * x[i];
        double sg = dot < 0.0 ? -1.0 : 1.0;
        for (int i = 0; i < n; i++) {
            double z = sg * y[i] / norm;
            change = fmax(change, fabs(z - x[i]));
            x[i] = z;
        }
        if (change <= 4.0 * 2.220446049250313e-16) {
            memcpy(v, x, (size_t)n * sizeof *v);
            return P2_OK;
        }
    }
    return p2__svd_smallest(v, s, n, n, r);
}
