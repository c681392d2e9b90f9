/*
 * robust.h — the robust estimators' private pieces: the model table, the
 * in-call random generator, the sampler and the scorer.  One driver
 * (robust.c) runs every model; a model is its sample size, its minimal
 * solver and its refit, and all of them share the residual, the transfer
 * error d(x', H x) in the second image.  Private: not part of the ABI.
 */
#ifndef P2_ROBUST_H
#define P2_ROBUST_H

#include <stddef.h>
#include <stdint.h>

#include "p2geom.h"

/* ---- the model table ---------------------------------------------- */

typedef struct p2__robust_model {
    int m;  /* the minimal sample size */
    /* the model through the m matches (2m doubles each side, conditioned
     * coordinates): 0, or for a degenerate sample the rule that refused it
     * (an enum p2_robust_failure; named 0: some nonzero rule, without the
     * tests that name the image, for the search, which names them only
     * when every sample was refused) */
    int (*minimal)(p2_mat3 *h, const double *src, const double *dst, int named);
    /* the least-squares model of n weighted matches (the DLT or the fit) */
    int (*refit)(p2_mat3 *h, size_t n, const double *src, const double *dst, const double *w);
    int refines;   /* 1 when the P2_COST_* refinement applies (homographies) */
    int projective; /* 1 when the transfer error divides by w (the IRLS reweights by 1/w^2) */
    /* 1 when the inliers on one line and one point off it do not determine
     * the model (homographies, affinities; see p2__on_one_line) */
    int line_rule;
    /* 1 when the model fixes lengths (a rigid motion): the two frames then
     * share one scale, so that the motion stays rigid in them */
    int rigid;
} p2__robust_model;

extern const p2__robust_model p2__robust_homography;
extern const p2__robust_model p2__robust_affine;
extern const p2__robust_model p2__robust_similarity;
extern const p2__robust_model p2__robust_euclidean;

/* ---- the generator: xoshiro256**, seeded by splitmix64 -------------- */

typedef struct { uint64_t s[4]; } p2__rng;

void p2__rng_seed(p2__rng *r, uint64_t seed);
/* uniform in [0, k), k >= 1, without modulo bias */
size_t p2__rng_below(p2__rng *r, size_t k);

/*
 * 1 when, of 64 lines drawn at random through two of the k points xy, one
 * has fewer than `few` of them off it, "off" meaning farther than tol
 * times the points' RMS distance from their centroid: a result whose
 * inliers are all but a few on one line is not determined by them.
 */
int p2__on_one_line(p2__rng *r, size_t k, const double *xy, double tol, size_t few);

/* ---- the sampler: uniform, or PROSAC over matches sorted by quality -- */

/* draws below k (robust_sample.c): k and 2^64 mod k */
typedef struct { uint64_t k, floor; } p2__below;

typedef struct {
    p2__rng rng;
    size_t n;            /* matches */
    int m;               /* sample size */
    const size_t *order; /* NULL (uniform), or the matches by decreasing quality */
    /* PROSAC's growth: the pool is order[0 .. pool), T_n and T'_n of
     * Chum and Matas (2005) for the current pool size */
    size_t pool;
    double t_n, t_prime;
    p2__below all, older; /* below n; below pool - 1 (PROSAC, k 0: not yet) */
} p2__sampler;

void p2__sampler_init(p2__sampler *s, uint64_t seed, size_t n, int m, const size_t *order,
                      int max_iter);
/* the t-th sample (t = 1, 2, ...): m distinct indices into the matches */
void p2__sampler_draw(p2__sampler *s, size_t *idx, int t);

/* ---- the scorer ---------------------------------------------------- */

typedef struct {
    int scoring;   /* enum p2_score */
    double t2;     /* threshold^2, conditioned units */
    double a;      /* MAGSAC: sqrt(2) sigma_max */
    double rho_t;  /* MAGSAC: rho(t), the cost of an outlier before scaling */
    /* p2__score goes on past its bound while at most keep_out outliers are
     * seen, so that a model with more inliers than the best (and at most
     * keep_out outliers) is counted in full (0 after p2__scorer_init) */
    size_t keep_out;
} p2__scorer;

void p2__scorer_init(p2__scorer *sc, int scoring, double threshold);

/*
 * Wald's sequential probability ratio test of a hypothesis (Matas and
 * Chum 2008): with e the inlier ratio of a good model (the best so far) and
 * d that of a bad one, each inlier multiplies the likelihood ratio
 * lambda = P(data | bad) / P(data | good) by d / e and each outlier by
 * (1 - d) / (1 - e); the model is rejected once lambda > A, A the optimum
 * of the test's cost.  A good model is then lost with probability <= 1/A.
 */
typedef struct {
    int on;                   /* 0 until a good model gives e > d */
    double delta, eps;
    double step_in, step_out; /* log(d / e), log((1 - d) / (1 - e)) */
    double log_a;
    double tested, found;     /* points and inliers seen in rejected models */
    int rejected;
} p2__sprt;

void p2__sprt_init(p2__sprt *t);
/* e: the inlier ratio of a new best model */
void p2__sprt_good(p2__sprt *t, double eps);
/* a model rejected after `tested` points with `found` inliers among them */
void p2__sprt_reject(p2__sprt *t, size_t tested, size_t found);
/* 1 - 1/A: the share of good models the test keeps */
double p2__sprt_keep(const p2__sprt *t);

/*
 * The score of H over the n matches (an outlier counts 1), and its inlier
 * count in *count; scoring stops early, returning a value > bound, once
 * the partial sum exceeds bound, or INFINITY when the test t (NULL: none)
 * rejects H.  The matches are visited from `start` on, cyclically.  H must
 * be oriented: an inlier has w = (H x)_3 > 0.
 */
double p2__score(size_t *count, const p2__scorer *sc, const p2_mat3 *h, size_t n,
                 const double *src, const double *dst, double bound, p2__sprt *t,
                 size_t start);

/* mask[i] = 1 for the inliers of H, 0 for the others; returns their count */
size_t p2__mark(unsigned char *mask, const p2__scorer *sc, const p2_mat3 *h, size_t n,
                const double *src, const double *dst);

/* The inliers of mask copied to cs, cd (2k doubles each) with their
 * weights in cw (1, or MAGSAC's sigma-marginalised weight when weighted);
 * returns k. */
size_t p2__gather(double *cs, double *cd, double *cw, const unsigned char *mask,
                  const p2__scorer *sc, const p2_mat3 *h, size_t n, const double *src,
                  const double *dst, int weighted);

/* p2__gather of the inliers numbered j k / keep (j < keep) of the k in
 * mask, evenly spaced in input order, when k > keep; returns their count */
size_t p2__gather_thin(double *cs, double *cd, double *cw, const unsigned char *mask,
                       size_t k, size_t keep, const p2__scorer *sc, const p2_mat3 *h,
                       size_t n, const double *src, const double *dst, int weighted);

/* the median of r^2 = d(x', H x)^2 over all n matches (INFINITY for a
 * match mapped behind the camera); tmp holds n doubles */
double p2__median_r2(double *tmp, const p2_mat3 *h, size_t n, const double *src,
                     const double *dst);

/* r^2 of each match (INFINITY behind the camera) in r2 */
void p2__residuals2(double *r2, const p2_mat3 *h, size_t n, const double *src,
                    const double *dst);

/* sigma of the inliers' noise: their median d(x', H x) / sqrt(2 ln 2);
 * tmp holds n doubles */
double p2__inlier_sigma(double *tmp, const p2__scorer *sc, const p2_mat3 *h,
                        const unsigned char *mask, size_t n, const double *src,
                        const double *dst);

/* the RMS transfer error d(x', H x) of the matches of mask (inliers) */
double p2__inlier_rms(const p2__scorer *sc, const p2_mat3 *h, const unsigned char *mask,
                      size_t n, const double *src, const double *dst);

#endif
