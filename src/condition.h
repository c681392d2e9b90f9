/*
 * condition.h — Hartley conditioning (normalize.c), layer 3: the ONE
 * similarity object of the library.  Private.
 *
 * p2__sim2 {cx, cy, s} is T: x -> s (x - c), T = [s 0 -s cx; 0 s -s cy;
 * 0 0 1], moving a point set's weighted centroid c to the origin and its
 * mean distance from it to sqrt(2) (1 on the line P^1, where cy = 0).
 * Every linear estimator, fit and refinement frame works in T x.
 *
 * The one degeneracy rule of every constructor (P2_EDEGENERATE, t then
 * untouched): no point of positive weight; all of them equal to the first
 * exactly; their mean distance d to the centroid zero to rounding of their
 * position, d <= P2_ROUND_SUM max(|cx|, |cy|); or s not finite.  Where the
 * squared distances overflow or underflow (spreads beyond about 1e154 or
 * below 1e-154) one slow path measures them in units of the largest offset.
 */
#ifndef P2_CONDITION_H
#define P2_CONDITION_H

#include <stddef.h>

#include "internal.h"

typedef struct p2__sim2 {
    double cx, cy; /* the centroid c */
    double s;      /* the scale: x^ = s (x - c) */
} p2__sim2;

/*
 * A selection over arrays of n items, nothing copied: m positions, position
 * k the index p2__sel_at(sel, k) = idx[k] (idx NULL: k, m = n), of weight
 * p2__sel_w(sel, i) = w[i] (w NULL: 1) indexed by the array index, so that
 * n weights of 0 and 1 are a mask.  Weight 0 leaves the item out.
 */
typedef struct p2__sel {
    size_t m;           /* positions */
    const size_t *idx;  /* NULL: all, in order */
    const double *w;    /* NULL: all 1; checked finite and >= 0 */
    int wexp;           /* the weights used are w[i] 2^-wexp (0: as given) */
} p2__sel;

static inline size_t p2__sel_at(const p2__sel *sel, size_t k)
{
    return sel->idx ? sel->idx[k] : k;
}

static inline double p2__sel_w(const p2__sel *sel, size_t i)
{
    return sel->w ? p2__ldexp(sel->w[i], -sel->wexp) : 1.0;
}

/* sqrt(w) of item i, the factor of its rows in a least-squares system (0:
 * the item is left out) */
static inline double p2__sel_sqrtw(const p2__sel *sel, size_t i)
{
    return sel->w ? sqrt(p2__sel_w(sel, i)) : 1.0;
}

/*
 * Weights are relative (k w gives the answer of w for every k > 0): they
 * are used as w 2^-e, e the exponent of the largest (exact), so that
 * neither 1e-310 nor 1e308 (nor their sums and square roots) leaves the
 * range of a double.  0 for NULL.
 */
static inline int p2__weights_exponent(size_t n, const double *w)
{
    return w ? p2__exponent(w, n) : 0;
}

/* P2_EINVAL if a weight is negative, P2_ENONFINITE if one is NaN or Inf
 * (w NULL: P2_OK). */
int p2__check_weights(size_t n, const double *w);

/* The constructors, P2_OK or P2_EDEGENERATE by the rule above.
 * n points (x, y interleaved), weights w (NULL: all 1): */
int p2__sim2_points(p2__sim2 *t, size_t n, const double *xy, const double *w);

/* the selected points xy[2 i], xy[2 i + 1] of a selection */
int p2__sim2_select(p2__sim2 *t, const p2__sel *sel, const double *xy);

/* n points of P^1 (one double each), weights w: cy = 0, and the mean
 * distance brought to 1 */
int p2__sim2_line(p2__sim2 *t, size_t n, const double *x, const double *w);

/* n homogeneous points (x, y, w): those not ideal at tol (p2__ideal_point)
 * as (x/w, y/w); ideal points stay ideal under the affine T */
int p2__sim2_homogeneous(p2__sim2 *t, size_t n, const double *x, double tol);

/* np points (x, y) and nl lines (a, b, c) together, a line standing for
 * its point nearest the origin (the line at infinity for none) */
int p2__sim2_points_lines(p2__sim2 *t, size_t np, const double *xy, size_t nl,
                          const double *l);

/* A line in the conditioned frame: out = T^-T l / |T^-T l| at any scale of
 * l; P2_EDEGENERATE for l = 0. */
int p2__sim2_apply_line(double out[3], const double *line, const p2__sim2 *t);

/* The inverse similarity, x -> x / s + c, as a p2__sim2: {-s cx, -s cy, 1/s}. */
static inline p2__sim2 p2__sim2_inverse(const p2__sim2 *t)
{
    p2__sim2 r = {-t->s * t->cx, -t->s * t->cy, 1.0 / t->s};
    return r;
}

/* The 3x3 matrix T */
static inline void p2__sim2_matrix(p2_mat3 *m, const p2__sim2 *t)
{
    p2_mat3 r = {{{t->s, 0.0, -t->s * t->cx}, {0.0, t->s, -t->s * t->cy}, {0.0, 0.0, 1.0}}};
    *m = r;
}

/*
 * out ~ Td^-1 hc Ts (9 doubles, up to a positive factor; out may be hc):
 * a map of the conditioned frames back in the data's (with the inverses,
 * the other way).  As h is homogeneous, Ts is used as Ts / s =
 * [1 0 -cx; 0 1 -cy; 0 0 1/s] and Td^-1 as ds Td^-1 = [1 0 ds dcx; ...].
 */
void p2__sim2_unmap(double *out, const double *hc, const p2__sim2 *ts,
                    const p2__sim2 *td);

/* h = Td^-1 hc Ts normalised to unit Frobenius norm with the sign rule of
 * p2_mat3_normalize; P2_ERANGE (h untouched) where that norm cannot hold
 * it: the entries it loses to underflow weigh more than sqrt(DBL_EPSILON)
 * of it in the conditioned frames (normalize.c) */
int p2__denormalize(p2_mat3 *h, const p2_mat3 *hc, const p2__sim2 *ts, const p2__sim2 *td);

#endif /* P2_CONDITION_H */
