/*
 * robust_score.c — the residual the robust models share and the scores
 * built on it.  For a match x <-> x' and an oriented H, with
 * (u, v, w) = H (x, y, 1),
 *     r^2 = (u/w - x')^2 + (v/w - y')^2,
 * the transfer error in the second image, computed as
 * d^2 = (u - x' w)^2 + (v - y' w)^2 = r^2 w^2 so that the inlier test
 *     w > 0  and  d^2 < t^2 w^2
 * divides nothing.  A point mapped behind the camera (w <= 0) is an outlier
 * whatever its distance.
 *
 * The scores, each with an outlier costing 1 (q = r^2 / t^2 for an inlier):
 *   COUNT   0                  (the outliers are counted)
 *   MSAC    q                  (Torr and Zisserman's truncated quadratic)
 *   MAGSAC  rho(r) / rho(t),   rho(r) = int_0^r s W(s) ds,
 * where W(r) = erfc(r / a), a = sqrt(2) sigma_max, is the likelihood of r
 * for a Rayleigh residual of scale sigma averaged over sigma uniform in
 * (0, sigma_max] (int_0^smax r/s^2 exp(-r^2/2s^2) ds = sqrt(pi/2) erfc(r/a)),
 * and sigma_max = t / 3.0349, t being the 99 % quantile of the residual for
 * sigma_max (sqrt(-2 ln 0.01) = 3.0349).  In closed form
 *     rho(r) = r^2/2 erfc(r/a) + a^2/4 erf(r/a) - a r / (2 sqrt(pi)) exp(-r^2/a^2),
 * and W is the weight of the iteratively reweighted refits (the loss whose
 * influence is r W(r)).
 */
#include <math.h>

#include "internal.h"
#include "robust.h"

#define MAGSAC_QUANTILE 3.0348542587702925 /* sqrt(-2 ln 0.01) */
#define INV_SQRT_PI 0.56418958354775628

static double magsac_rho(double r, double a)
{
    double z = r / a, c = erfc(z);
    return 0.5 * r * r * c + 0.25 * a * a * (1.0 - c) - 0.5 * INV_SQRT_PI * a * r * exp(-z * z);
}

void p2__scorer_init(p2__scorer *sc, int scoring, double threshold)
{
    sc->scoring = scoring;
    sc->t2 = threshold * threshold;
    sc->a = 1.4142135623730951 * threshold / MAGSAC_QUANTILE;
    sc->rho_t = magsac_rho(threshold, sc->a);
}

/* the cost of one inlier, q = r^2 / t^2 in [0, 1) */
static double inlier_cost(const p2__scorer *sc, double q)
{
    if (sc->scoring == P2_SCORE_MSAC)
        return q;
    if (sc->scoring == P2_SCORE_COUNT)
        return 0.0;
    return magsac_rho(sqrt(q * sc->t2), sc->a) / sc->rho_t;
}

/* q = r^2 / t^2 of match i, or 1 or more (or NaN) for an outlier */
static inline double ratio(const double *hm, double t2, const double *s, const double *d)
{
    double x = s[0], y = s[1];
    double u = hm[0] * x + hm[1] * y + hm[2];
    double v = hm[3] * x + hm[4] * y + hm[5];
    double w = hm[6] * x + hm[7] * y + hm[8];
    double du = u - d[0] * w, dv = v - d[1] * w;
    double q = (du * du + dv * dv) / (t2 * w * w);
    return w > 0.0 ? q : 1.0;
}

/* H scaled to its largest |entry| = 1: the products above stay in range */
static void unit_copy(double hm[9], const p2_mat3 *h)
{
    double k = 1.0 / p2__max_abs9(h);
    const double *p = &h->m[0][0];
    for (int i = 0; i < 9; i++)
        hm[i] = p[i] * k;
}

#define SCORE_BLOCK 64

double p2__score(size_t *count, const p2__scorer *sc, const p2_mat3 *h, size_t n,
                 const double *src, const double *dst, double bound)
{
    double hm[9], cost = 0.0;
    size_t in = 0;
    unit_copy(hm, h);
    for (size_t base = 0; base < n; base += SCORE_BLOCK) {
        size_t end = n - base < SCORE_BLOCK ? n : base + SCORE_BLOCK;
        if (sc->scoring == P2_SCORE_MAGSAC) {
            for (size_t i = base; i < end; i++) {
                double q = ratio(hm, sc->t2, src + 2 * i, dst + 2 * i);
                int is_in = q < 1.0;
                in += (size_t)is_in;
                cost += is_in ? inlier_cost(sc, q) : 1.0;
            }
        } else {
            /* branch-free, so that it vectorises: an inlier costs q (MSAC)
             * or 0 (COUNT), an outlier 1 */
            double keep = sc->scoring == P2_SCORE_MSAC ? 1.0 : 0.0;
            for (size_t i = base; i < end; i++) {
                double q = ratio(hm, sc->t2, src + 2 * i, dst + 2 * i);
                int is_in = q < 1.0;
                in += (size_t)is_in;
                cost += is_in ? keep * q : 1.0;
            }
        }
        if (cost > bound)
            break;
    }
    *count = in;
    return cost;
}

size_t p2__mark(unsigned char *mask, const p2__scorer *sc, const p2_mat3 *h, size_t n,
                const double *src, const double *dst)
{
    double hm[9];
    size_t in = 0;
    unit_copy(hm, h);
    for (size_t i = 0; i < n; i++) {
        int is_in = ratio(hm, sc->t2, src + 2 * i, dst + 2 * i) < 1.0;
        mask[i] = (unsigned char)is_in;
        in += (size_t)is_in;
    }
    return in;
}

size_t p2__gather(double *cs, double *cd, double *cw, const unsigned char *mask,
                  const p2__scorer *sc, const p2_mat3 *h, size_t n, const double *src,
                  const double *dst, int weighted)
{
    double hm[9];
    size_t k = 0;
    unit_copy(hm, h);
    for (size_t i = 0; i < n; i++) {
        if (!mask[i])
            continue;
        cs[2 * k] = src[2 * i];
        cs[2 * k + 1] = src[2 * i + 1];
        cd[2 * k] = dst[2 * i];
        cd[2 * k + 1] = dst[2 * i + 1];
        /* W(r) = erfc(r / a) */
        cw[k] = weighted ? erfc(sqrt(ratio(hm, sc->t2, src + 2 * i, dst + 2 * i) * sc->t2) / sc->a)
                         : 1.0;
        k++;
    }
    return k;
}

void p2__orient(p2_mat3 *h, size_t k, const double *src)
{
    size_t ahead = 0;
    for (size_t i = 0; i < k; i++) {
        const double *x = src + 2 * i;
        ahead += h->m[2][0] * x[0] + h->m[2][1] * x[1] + h->m[2][2] > 0.0;
    }
    if (2 * ahead < k)
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                h->m[i][j] = -h->m[i][j];
}
