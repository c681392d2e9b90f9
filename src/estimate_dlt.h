/*
 * estimate_dlt.h — the ONE driver of the normalised DLTs (estimate_dlt.c),
 * layer 5.  Private.  Every linear estimator is five steps:
 *
 *   1. check      the arrays finite, the weights finite and >= 0;
 *   2. condition  each side, a p2__sim2 (condition.h);
 *   3. emit       the rows, in conditioned coordinates and times sqrt(w),
 *                 into a streaming QR (qr.h): memory O(1) in n;
 *   4. solve      the unit v minimising |A v|, the smallest singular vector
 *                 through the SVD door (svd.h), with the singular values;
 *                 or the model's own solve of R (the affine least squares);
 *   5. finish     the model's tests, the conditioning undone
 *                 (p2__dlt_finish for the homographies of P^2).
 *
 * A model (p2__dlt_model) says what differs: layout, conditioning, rows.
 * p2__dlt_run does steps 1-3, p2__dlt_solve 1-4.  Subsets run without a
 * copy through d.sel (condition.h): idx for a sample or the inliers, or
 * weights of 0 and 1 for a mask.  So a robust model table needs per model
 * the sample size and minimal solver (p2__homography_4pt_oriented, or p2__dlt_solve
 * on a sel of the sample), the residual (residual.h) and the refit:
 * p2__dlt_solve on the inliers' sel (d.checked = 1), then the finish.
 */
#ifndef P2_ESTIMATE_DLT_H
#define P2_ESTIMATE_DLT_H

#include <stddef.h>

#include "internal.h"
#include "condition.h"
#include "qr.h"

/*
 * The data of one run: correspondences of two kinds, n of the first (src,
 * dst, dim doubles each) and n2 of the second (src2, dst2, dim2 each: the
 * lines of the mixed DLT); index i < n is of the first kind, n + j the
 * second's j.  sel selects among the n + n2 (weights indexed by i).  ts,
 * td are written by step 2.
 */
typedef struct p2__dlt {
    const double *src, *dst, *src2, *dst2;
    size_t n, n2;
    p2__sel sel;
    int checked;     /* 1: skip step 1, the arrays are known good */
    p2__sim2 ts, td; /* the conditioning of src and dst */
} p2__dlt;

/* all n correspondences of one kind, weights w (NULL: all 1) */
static inline p2__dlt p2__dlt_all(size_t n, const double *src, const double *dst,
                                  const double *w)
{
    p2__dlt d = {src, dst, NULL, NULL, n, 0, {n, NULL, w, 0}, 0, {0, 0, 1}, {0, 0, 1}};
    return d;
}

/*
 * A row function: append to q the rows of positions [lo, hi) (at most
 * P2_QR_BLOCK), conditioned by d->ts, d->td, times sqrt(w), weight 0 left
 * out; by p2__qr_add, or (q->rows being 0) by filling q->blk, setting
 * q->rows and calling p2__qr_flush.  P2_OK, or a code that ends the run.
 */
typedef int p2__dlt_rows(p2__qr *q, const p2__dlt *d, size_t lo, size_t hi);

typedef struct p2__dlt_model {
    int dim, dim2; /* doubles per item of each kind (dim2 0: one kind) */
    int cols;      /* columns of the rows, <= P2_QR_MAXCOL */
    /* step 2 for one side (0: src, 1: dst); NULL: p2__sim2_select on src/dst */
    int (*condition)(p2__sim2 *t, const p2__dlt *d, int side);
    p2__dlt_rows *rows;
    /* NULL, or the R of the rows made the R of the system whose smallest
     * singular vector is the solution (the point DLT's 15 x 9 system) */
    void (*reduce)(p2__qr *q);
} p2__dlt_model;

/* steps 1-3: q->r is then the R of the model's system, q->n columns */
int p2__dlt_run(p2__qr *q, p2__dlt *d, const p2__dlt_model *m);

/*
 * steps 1-4: the unit v and the singular values sv (decreasing), q->n each.
 * tol 0: sv exact (to LAPACK's rounding), for an info struct.  tol > 0: the
 * caller reads sv only through the pencil test sv[n-2] > tol sv[0], and sv
 * may be the bounds of p2__svd_smallest_tri, which pass it exactly when the
 * values would (the SVD is then skipped when the vector certifies).
 */
int p2__dlt_solve(double *v, double *sv, p2__dlt *d, const p2__dlt_model *m, double tol);

extern const p2__dlt_model p2__dlt_points; /* H from (x, y) -> (x', y'); any sel */
extern const p2__dlt_model p2__dlt_mixed;  /* H from points and lines (a, b, c)  */

/* The exact 4-point solve (estimate_4pt.c), oriented but at the solve's own
 * scale: p2_homography_4pt before its natural form, the minimal solver of
 * the robust homography, whose samples' scale nothing reads.  h may alias
 * src; the checks of p2_homography_4pt but for the pointers. */
int p2__homography_4pt_oriented(p2_mat3 *h, const double src[8], const double dst[8],
                                double tol);

/*
 * Step 5 of the homographies of P^2: sv the 9 singular values of the
 * conditioned system, v the vector of the smallest.  P2_EDEGENERATE for a
 * pencil of solutions (sv[unknowns - 2] <= tol sv[0]) or a singular
 * conditioned H (p2__det_ratio <= tol); else h = Td^-1 Hc Ts normalised
 * (p2__denormalize), with the sign under which most of the run's
 * correspondences are in front (orient.h: the images of the points at
 * w > 0, the lines mapped to positive multiples of theirs), and info
 * filled.  d is the run's (its conditioning d->ts, d->td and its data).
 */
int p2__dlt_finish(p2_mat3 *h, p2_dlt_info *info, const double *sv, const double *v,
                   int unknowns, double tol, const p2__dlt *d);

/* info's singular values, and its rank: how many exceed tol sv[0] */
void p2__dlt_info_fill(p2_dlt_info *info, const double *sv, int unknowns, double tol);

/* The info struct of version 1.0 ends with its member rank. */
#define P2_DLT_INFO_V1_SIZE (offsetof(p2_dlt_info, rank) + sizeof(int))

#endif /* P2_ESTIMATE_DLT_H */
