/*
 * estimate_internal.h — helpers shared by the estimators (normalize.c,
 * estimate*.c).  Private: nothing here is part of the ABI.
 */
#ifndef P2_ESTIMATE_INTERNAL_H
#define P2_ESTIMATE_INTERNAL_H

#include <stddef.h>

#include "p2geom.h"

/*
 * The hot loops over the points (conditioning, the DLT's rows, the
 * streaming QR) are compiled twice on x86-64 Linux with GCC, for the
 * baseline and for x86-64-v3 (AVX2, FMA), the right one chosen when the
 * library is loaded; elsewhere once, for the baseline.
 */
#if defined(__GNUC__) && defined(__x86_64__) && defined(__gnu_linux__) && !defined(__clang__)
#  define P2_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#  define P2_CLONES
#endif

/*
 * Hartley conditioning of n points (x, y interleaved) with optional weights
 * w (NULL: all 1; the caller has checked them finite and >= 0): the
 * weighted centroid (cx, cy) and the scale s that brings the weighted mean
 * distance to the centroid to sqrt(2), so that the conditioned point is
 * s (x - c).  P2_EDEGENERATE when the points with positive weight coincide
 * (exactly, or to rounding: spread <= 8 eps |c|).
 */
int p2__condition(double *cx, double *cy, double *s,
                  size_t n, const double *xy, const double *w);

/* The same for n scalars of P^1, the mean distance brought to 1. */
/* The same for the union of np points and the feet of nl lines (3 doubles
 * each; the point of each line nearest the origin stands for it). */
int p2__condition_mixed(double *cx, double *cy, double *s, size_t np, const double *xy,
                        size_t nl, const double *l);

/* l^ = T^-T l / |T^-T l| for T = [s 0 -s cx; 0 s -s cy; 0 0 1], at any
 * scale of l; P2_EDEGENERATE for l = 0. */
int p2__condition_line(double out[3], const double *line, double cx, double cy, double s);

int p2__condition1(double *c, double *s, size_t n, const double *x, const double *w);

/* 1 when the n doubles are all finite: P2_REQUIRE_FINITE for long arrays */
int p2__finite_array(const double *a, size_t n);
#define P2_REQUIRE_FINITE_ARRAY(p, n) \
    do { if (!p2__finite_array((p), (n))) return P2_ENONFINITE; } while (0)

/* P2_EINVAL if a weight is negative, P2_ENONFINITE if one is NaN or Inf. */
int p2__check_weights(size_t n, const double *w);

/*
 * h = Td^-1 hc Ts for the similarities Ts: x -> s (x - c) and Td: x' -> s' (x' - c'),
 * normalised to unit Frobenius norm with the sign rule of p2_mat3_normalize.
 */
int p2__denormalize(p2_mat3 *h, const p2_mat3 *hc,
                    double cx, double cy, double s,
                    double dcx, double dcy, double ds);

/* 3^(3/2) |det a| / |a|_F^3, in [0, 1]: 0 for a singular a (see p2_mat3_inverse). */
double p2__det_ratio(const p2_mat3 *a);

/*
 * The common end of the homography DLTs (estimate.c): sv the 9 singular
 * values of the conditioned system, v the vector of the smallest; checks
 * the rank and the conditioned H, denormalises, fills info.
 */
int p2__dlt_finish(p2_mat3 *h, p2_dlt_info *info, const double *sv, const double *v,
                   int unknowns, double tol,
                   double cx, double cy, double s, double dcx, double dcy, double ds);

/* The info struct of version 1.0 ends with its member rank. */
#define P2_DLT_INFO_V1_SIZE (offsetof(p2_dlt_info, rank) + sizeof(int))

#endif
