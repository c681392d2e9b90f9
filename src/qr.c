/*
 * qr.c — streaming Householder QR.
 *
 * The rows seen so far are represented by the n x n upper-triangular R;
 * a block of new rows B is folded in by the QR factorisation of the stack
 * [R; B], column by column.  Column j of the stack is non-zero only in R's
 * row j and in B, so each reflector touches R's row j and the block only.
 * The singular values of the stack's R are those of all the rows: QR is
 * orthogonal, unlike the normal equations A^T A, it does not square the
 * condition number.
 */
#include <string.h>

#include "internal.h"
#include "svd.h"

void p2__qr_init(p2__qr *q, int n)
{
    memset(q, 0, sizeof *q);
    q->n = n;
}

void p2__qr_flush(p2__qr *q)
{
    const int n = q->n, b = q->rows;
    for (int j = 0; j < n; j++) {
        double *cj = q->blk[j];
        double sigma = 0.0;
        for (int i = 0; i < b; i++)
            sigma += cj[i] * cj[i];
        if (sigma == 0.0)
            continue;
        double x0 = q->r[j][j];
        double norm = sqrt(x0 * x0 + sigma);
        double alpha = x0 > 0.0 ? -norm : norm;
        /* reflector I - 2 v v^T / (v^T v), v = (x0 - alpha, cj) */
        double v0 = x0 - alpha;
        double scale = 2.0 / (v0 * v0 + sigma);
        q->r[j][j] = alpha;
        for (int k = j + 1; k < n; k++) {
            double *ck = q->blk[k];
            double d = v0 * q->r[j][k];
            for (int i = 0; i < b; i++)
                d += cj[i] * ck[i];
            double f = d * scale;
            q->r[j][k] -= f * v0;
            for (int i = 0; i < b; i++)
                ck[i] -= f * cj[i];
        }
    }
    q->rows = 0;
}
