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
