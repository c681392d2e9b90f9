/*
 * dense.h — the small dense solvers that need no LAPACK (private; layer 2,
 * linear algebra): Cholesky (cholesky.c) and cyclic Jacobi (jacobi.c), for
 * fixed sizes of at most 9 and 6, no allocation.
 */
#ifndef P2_DENSE_H
#define P2_DENSE_H

#include "internal.h"

/* Solve a x = b for a symmetric positive definite m x m a (m <= 9,
 * row-major) by Cholesky; 0 when a is not positive definite to rounding
 * (a pivot <= P2_ROUND_PIVOT times the largest diagonal entry). */
int p2__spd_solve(double *x, const double *a, const double *b, int m);

/*
 * Eigen-decomposition of a symmetric n x n matrix (n <= 6) by cyclic
 * Jacobi rotations: a (row-major, n*n) is destroyed, w receives the
 * eigenvalues sorted by decreasing magnitude, v (row-major, n*n) the unit
 * eigenvectors as columns: v[i*n + k] is component i of vector k.
 */
void p2__jacobi(int n, double *a, double *w, double *v);

/* The 3 x 3 case of p2__jacobi, a left intact. */
void p2__sym3_eigen(double w[3], double v[3][3], double a[3][3]);

#endif /* P2_DENSE_H */
