/*
 * estimate_dlt.h — the ONE driver of the normalised direct linear
 * transformations (estimate_dlt.c), layer 5.  Private: nothing here is part
 * of the ABI.
 *
 * Every linear estimator of the library is the same five steps:
 *
 *   1. check     the arrays finite, the weights finite and >= 0;
 *   2. condition both sides, a p2__sim2 each (condition.h);
 *   3. emit      the rows of the correspondences, in conditioned
 *                coordinates and weighted by sqrt(w), into a streaming QR
 *                (qr.h): memory O(1) whatever their number;
 *   4. solve     the unit vector v minimising |A v| (the smallest singular
 *                vector, through the SVD door of svd.h), with the singular
 *                values; or, for a model that is a least-squares solve
 *                rather than a null vector (the affinity), the model's own
 *                solve of the R of step 3;
 *   5. finish    the model's: rank and degeneracy tests, the conditioning
 *                undone (p2__dlt_finish for the homographies of P^2).
 *
 * A model says what differs: the layout of a correspondence, its
 * conditioning, its rows.  p2__dlt_run does steps 1-3 (and the model's
 * reduce), p2__dlt_solve steps 1-4; the public estimators are a model, a
 * row function and their finish.
 *
 * Subsets without copies (for robust estimation: a refit on the inliers,
 * a solve on a sample): the correspondences are a p2__sel over the arrays
 * (condition.h), positions k standing for indices idx[k] and a weight
 * array that may be a 0/1 mask.  A table of robust models uses, per model:
 * the sample size and minimal solver (p2_homography_4pt, or
 * p2__dlt_solve over a sel of the sample), the residual (residual.h), and
 * the refit: p2__dlt_solve over the sel of the inliers, then the finish.
 */
#ifndef P2_ESTIMATE_DLT_H
#define P2_ESTIMATE_DLT_H

#include <stddef.h>

#include "internal.h"
#include "condition.h"
#include "qr.h"

/*
 * The data of one run.  The correspondences are of two kinds, the first
 * n (src[dim k ..], dst[dim k ..]) and the second n2 (src2, dst2, of dim2
 * doubles each); an index i < n is of the first kind, n <= i < n + n2 of
 * the second (i - n in src2, dst2).  sel selects among the n + n2; its
 * weights, if any, are indexed by i.  ts and td are written by step 2.
 */
typedef struct p2__dlt {
    const double *src, *dst;   /* first kind: points (or P^1 points)     */
    const double *src2, *dst2; /* second kind: lines of the mixed DLT    */
    size_t n, n2;
    p2__sel sel;               /* which, and with which weights           */
    int checked;               /* 1: skip step 1 (the arrays are known good) */
    p2__sim2 ts, td;           /* the conditioning of each side (step 2) */
} p2__dlt;

/* The data of all n correspondences of one kind, weights w (NULL: all 1) */
static inline p2__dlt p2__dlt_all(size_t n, const double *src, const double *dst,
                                  const double *w)
{
    p2__dlt d = {src, dst, NULL, NULL, n, 0, {n, NULL, w, 0}, 0, {0, 0, 1}, {0, 0, 1}};
    return d;
}

/*
 * A row function: append to q the rows of the selected positions
 * [lo, hi) (hi - lo <= P2_QR_BLOCK), in the conditioned coordinates of
 * d->ts, d->td, each correspondence's rows times the square root of its
 * weight, those of weight 0 left out.  It appends with p2__qr_add, or,
 * when q holds no buffered row, may fill q->blk directly (at most
 * P2_QR_BLOCK rows) and set q->rows.  It returns P2_OK or a code that
 * stops the run (P2_EDEGENERATE: a correspondence that gives no rows).
 */
typedef int p2__dlt_rows(p2__qr *q, const p2__dlt *d, size_t lo, size_t hi);

typedef struct p2__dlt_model {
    int dim, dim2;   /* doubles per element of each kind (dim2 0: one kind) */
    int cols;        /* columns of the rows, <= P2_QR_MAXCOL */
    int unknowns;    /* entries of the solution v (= cols unless reduced) */
    /* step 2, one side (0: src, 1: dst); NULL: p2__sim2_select on the
     * points of the first kind */
    int (*condition)(p2__sim2 *t, const p2__dlt *d, int side);
    p2__dlt_rows *rows;
    /* NULL, or: replace q->r (the R of the rows) by the R of the system
     * whose smallest singular vector is the solution (the point DLT's
     * 15 x 9 system of its 9-column rows, estimate_dlt.c) */
    void (*reduce)(p2__qr *q);
} p2__dlt_model;

/* Steps 1-3: q->r is then the R of the model's system (q->n columns). */
int p2__dlt_run(p2__qr *q, p2__dlt *d, const p2__dlt_model *m);

/* Steps 1-4: the unit smallest singular vector v (m->unknowns values) and
 * the singular values sv in decreasing order. */
int p2__dlt_solve(double *v, double *sv, p2__dlt *d, const p2__dlt_model *m);

/* The models of estimate_dlt.c and estimate_lines.c */
extern const p2__dlt_model p2__dlt_points;  /* H from (x, y) -> (x', y')        */
extern const p2__dlt_model p2__dlt_mixed;   /* H from points and lines (a, b, c) */

/*
 * Step 5 of the homographies of P^2: sv the 9 singular values of the
 * conditioned system, v the vector of the smallest.  P2_EDEGENERATE for a
 * pencil of solutions (sv[unknowns - 2] <= tol sv[0]) or a singular
 * conditioned H (p2__det_ratio <= tol); else h = Td^-1 Hc Ts normalised
 * (p2__denormalize), and info filled.
 */
int p2__dlt_finish(p2_mat3 *h, p2_dlt_info *info, const double *sv, const double *v,
                   int unknowns, double tol, const p2__sim2 *ts, const p2__sim2 *td);

/* The number of singular values above tol sv[0], and info's fields */
void p2__dlt_info_fill(p2_dlt_info *info, const double *sv, int unknowns, double tol);

/* The info struct of version 1.0 ends with its member rank. */
#define P2_DLT_INFO_V1_SIZE (offsetof(p2_dlt_info, rank) + sizeof(int))

#endif /* P2_ESTIMATE_DLT_H */
