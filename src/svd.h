/*
 * svd.h — the library's one door to LAPACK (svd.c) and the streaming QR
 * factorisation (qr.c) that keeps the least-squares estimators O(1) in
 * memory.  Private: nothing here is part of the ABI.
 */
#ifndef P2_SVD_H
#define P2_SVD_H

#include <stddef.h>

/* The largest m and n the SVD door accepts: its workspace is static. */
#define P2_SVD_MAX 16

/*
 * Singular value decomposition a = U diag(s) V^T of a row-major m x n
 * matrix, 1 <= m, n <= P2_SVD_MAX.  s receives min(m, n) values in
 * decreasing order; vt (may be NULL) receives the n x n row-major V^T, whose
 * row i is the right singular vector of s[i] (rows i >= m span the null
 * space when m < n).  a is copied, never modified.
 * P2_ENONFINITE before the call if a holds NaN or Inf; LAPACK's info < 0
 * gives P2_EINVAL, info > 0 P2_ENOCONV.
 */
int p2__svd(double *s, double *vt, int m, int n, const double *a);

/*
 * The unit right singular vector v (n values) of the smallest singular value
 * of a (for m < n, a vector of the null space), and the n singular values in
 * decreasing order into s (may be NULL), padded with zeros when m < n.
 */
int p2__svd_smallest(double *v, double *s, int m, int n, const double *a);

/*
 * p2__svd_smallest for a square upper-triangular r (n x n, row-major), as
 * the streaming QR gives it: the n singular values from LAPACK, the vector
 * by inverse iteration with triangular solves when the smallest singular
 * value is well separated, else from the full SVD.
 */
int p2__svd_smallest_tri(double *v, double *s, int n, const double *r);

/*
 * An orthonormal basis of the k-dimensional space spanned by the right
 * singular vectors of the k smallest singular values: k rows of n values
 * into basis (row-major k x n), the n singular values into s (may be NULL).
 */
int p2__svd_null(double *basis, double *s, int k, int m, int n, const double *a);

/*
 * Streaming Householder QR of a tall matrix given row by row: after any
 * number of rows, r is the n x n upper-triangular R of A = QR, so that
 * A^T A = R^T R and the singular values of A are those of R.  Rows are
 * buffered in a block and folded into R a block at a time; the memory is
 * fixed, whatever the number of rows.
 */
#define P2_QR_MAXCOL 9
#define P2_QR_BLOCK 64

#if defined(__GNUC__)
#  define P2_QR_ALIGNED __attribute__((aligned(32)))
#else
#  define P2_QR_ALIGNED
#endif

typedef struct p2__qr {
    double blk[P2_QR_MAXCOL][P2_QR_BLOCK] P2_QR_ALIGNED; /* buffered rows, by column */
    double r[P2_QR_MAXCOL][P2_QR_MAXCOL];     /* row-major R              */
    int n;                                    /* columns, <= P2_QR_MAXCOL */
    int rows;                                 /* rows buffered in blk     */
} p2__qr;

void p2__qr_init(p2__qr *q, int n);
void p2__qr_flush(p2__qr *q);

/* Append one row of q->n values. */
static inline void p2__qr_add(p2__qr *q, const double *row)
{
    for (int k = 0; k < q->n; k++)
        q->blk[k][q->rows] = row[k];
    if (++q->rows == P2_QR_BLOCK)
        p2__qr_flush(q);
}

#endif /* P2_SVD_H */
