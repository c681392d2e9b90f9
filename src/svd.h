/*
 * svd.h — the library's one door to LAPACK (svd.c), layer 2.  Private:
 * nothing here is part of the ABI.  The streaming QR beside it is qr.h,
 * included here for the callers that use both.
 */
#ifndef P2_SVD_H
#define P2_SVD_H

#include <stddef.h>

#include "qr.h"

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
 * the streaming QR gives it (svd_tri.c): the vector by inverse iteration
 * with triangular solves.  tol = 0: the n singular values from LAPACK, and
 * the vector from the full SVD when the smallest singular value is not well
 * separated.  tol > 0 (the caller wants only the pencil test
 * s[n-2] > tol s[0]): without the full SVD when the iteration's vector is
 * certified to be the exact smallest singular vector of a matrix within
 * 32 n eps |R|_F of r; s then holds bounds: s[n-1] the smallest singular
 * value to that backward error, s[n-2] <= sigma_(n-1), s[0..n-3] = |R|_F
 * >= sigma_1, and the test holds for the exact values too.  Otherwise as
 * for tol = 0.
 */
int p2__svd_smallest_tri(double *v, double *s, int n, const double *r, double tol);

/*
 * An orthonormal basis of the k-dimensional space spanned by the right
 * singular vectors of the k smallest singular values: k rows of n values
 * into basis (row-major k x n), the n singular values into s (may be NULL).
 */
int p2__svd_null(double *basis, double *s, int k, int m, int n, const double *a);

#endif /* P2_SVD_H */
