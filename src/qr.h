/*
 * qr.h — the streaming QR factorisation (qr.c) that keeps the
 * least-squares estimators O(1) in memory; layer 2.  Private: nothing here
 * is part of the ABI.
 */
#ifndef P2_QR_H
#define P2_QR_H

#include "compiler.h"

/*
 * Streaming Householder QR of a tall matrix given row by row: after any
 * number of rows, r is the n x n upper-triangular R of A = QR, so that
 * A^T A = R^T R and the singular values of A are those of R.  Rows are
 * buffered in a block and folded into R a block at a time; the memory is
 * fixed, whatever the number of rows.
 */
#define P2_QR_MAXCOL 9
#define P2_QR_BLOCK 64

typedef struct p2__qr {
    double blk[P2_QR_MAXCOL][P2_QR_BLOCK] P2_ALIGNED32; /* buffered rows, by column */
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

#endif /* P2_QR_H */
