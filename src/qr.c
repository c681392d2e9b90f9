/*
 * qr.c — streaming Householder QR.
 *
 * The rows seen so far are represented by the n x n upper-triangular R;
 * a block of new rows B is folded in by the QR factorisation of the stack
 * [R; B], column by column.  Column j of the stack is non-zero only in R's
 * row j and in B, so each reflector touches R's row j and the block only.
 * The singular values of the stack's R are those of all the rows: QR is
 * orthogonal and, unlike the normal equations A^T A, does not square the
 * condition number.
 *
 * The block holds up to P2_QR_BLOCK rows, stored by column; a partial block
 * is completed with zero rows (which change nothing) to the next multiple
 * of 16 only, so that the inner loops run over contiguous, aligned
 * stretches of whole unrolled steps and a few rows (the small DLTs of local
 * optimisation) cost a few rows.  They are written with the compilers'
 * portable vector extension (compiler.h: 4 doubles, lowered to whatever
 * the target has), and compiled for AVX2 too where P2_CLONES says so.
 */
#include <string.h>

#include "internal.h"
#include "qr.h"

void p2__qr_init(p2__qr *q, int n)
{
    q->n = n;
    q->rows = 0;
    memset(q->r, 0, sizeof q->r);
}

/* v^T v; v = (v0 at R's row j, cj in the block); H = I - scale v v^T */
typedef struct { double v0, scale; } reflector;

/* the block completed with zero rows to a multiple of 16 (<= P2_QR_BLOCK)
 * rows; their number */
static int pad(p2__qr *q)
{
    const int nr = (q->rows + 15) / 16 * 16;
    for (int k = 0; k < q->n; k++)
        for (int i = q->rows; i < nr; i++)
            q->blk[k][i] = 0.0;
    return nr;
}

/* The Householder reflector that zeroes the block's column j into R[j][j]. */
static int make_reflector(reflector *h, double *rjj, double sigma)
{
    if (sigma == 0.0)
        return 0;
    double x0 = *rjj;
    double norm = sqrt(x0 * x0 + sigma);
    double alpha = x0 > 0.0 ? -norm : norm;
    h->v0 = x0 - alpha;
    h->scale = 2.0 / (h->v0 * h->v0 + sigma);
    *rjj = alpha;
    return 1;
}

typedef p2_v4d_blk v4;

/* sum a[i] b[i] over nb vectors (a multiple of 4), in four independent
 * vector partial sums */
static inline double v4_dot(const v4 *a, const v4 *b, int nb)
{
    v4 s0 = a[0] * b[0], s1 = a[1] * b[1], s2 = a[2] * b[2], s3 = a[3] * b[3];
    for (int i = 4; i < nb; i += 4) {
        s0 += a[i] * b[i];
        s1 += a[i + 1] * b[i + 1];
        s2 += a[i + 2] * b[i + 2];
        s3 += a[i + 3] * b[i + 3];
    }
    v4 s = (s0 + s1) + (s2 + s3);
    return (s[0] + s[2]) + (s[1] + s[3]);
}

/*
 * b -= f a over a block, returning c . b of the updated b: the update of
 * column k by reflector j and the product column j+1 needs of it at step
 * j+1, in one pass (c is column j+1, already updated).
 */
static inline double v4_axpy_dot(v4 *b, double f, const v4 *a, const v4 *c, int nb)
{
    v4 s0 = {0, 0, 0, 0}, s1 = s0, s2 = s0, s3 = s0;
    for (int i = 0; i < nb; i += 4) {
        b[i] -= f * a[i];
        b[i + 1] -= f * a[i + 1];
        b[i + 2] -= f * a[i + 2];
        b[i + 3] -= f * a[i + 3];
        s0 += c[i] * b[i];
        s1 += c[i + 1] * b[i + 1];
        s2 += c[i + 2] * b[i + 2];
        s3 += c[i + 3] * b[i + 3];
    }
    v4 s = (s0 + s1) + (s2 + s3);
    return (s[0] + s[2]) + (s[1] + s[3]);
}

/* the fold of nb vectors of rows (inlined twice: a full block's nb is a
 * constant, and its loops unroll) */
P2_INLINE void fold(p2__qr *q, const int nb)
{
    const int n = q->n;
    /* d[k] = c_j . c_k for the current j and k >= j */
    double d[P2_QR_MAXCOL];
    for (int k = 0; k < n; k++)
        d[k] = v4_dot((const v4 *)q->blk[0], (const v4 *)q->blk[k], nb);
    for (int j = 0; j < n; j++) {
        const v4 *cj = (const v4 *)q->blk[j];
        reflector h;
        if (!make_reflector(&h, &q->r[j][j], d[j])) {
            /* column j of the block is zero: nothing to fold */
            if (j + 1 < n)
                for (int k = j + 1; k < n; k++)
                    d[k] = v4_dot((const v4 *)q->blk[j + 1], (const v4 *)q->blk[k], nb);
            continue;
        }
        double f[P2_QR_MAXCOL];
        for (int k = j + 1; k < n; k++) {
            f[k] = (h.v0 * q->r[j][k] + d[k]) * h.scale;
            q->r[j][k] -= f[k] * h.v0;
        }
        if (j + 1 == n)
            break;
        /* column j+1 first, then each later column with its product with
         * the updated column j+1: the next step's d, without another pass */
        v4 *c1 = (v4 *)q->blk[j + 1];
        d[j + 1] = v4_axpy_dot(c1, f[j + 1], cj, c1, nb);
        for (int k = j + 2; k < n; k++)
            d[k] = v4_axpy_dot((v4 *)q->blk[k], f[k], cj, c1, nb);
    }
}

P2_CLONES void p2__qr_flush(p2__qr *q)
{
    if (q->rows == 0)
        return;
    if (q->rows == P2_QR_BLOCK)
        fold(q, P2_QR_BLOCK / 4);
    else
        fold(q, pad(q) / 4);
    q->rows = 0;
}
