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

/* rho(r), clamped at 0: near r = 0 its three terms cancel to rounding,
 * which could leave a score of -1e-15 for a perfect fit; rho >= 0 */
static double magsac_rho(double r, double a)
{
    double z = r / a, c = erfc(z);
    double rho = 0.5 * r * r * c + 0.25 * a * a * erf(z) - 0.5 * INV_SQRT_PI * a * r * exp(-z * z);
    return rho > 0.0 ? rho : 0.0;
}

void p2__scorer_init(p2__scorer *sc, int scoring, double threshold)
{
    sc->scoring = scoring;
    sc->t2 = threshold * threshold;
    sc->a = 1.4142135623730951 * threshold / MAGSAC_QUANTILE;
    sc->rho_t = magsac_rho(threshold, sc->a);
    sc->keep_out = 0;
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

/* a block of matches between two checks of the bound and the test */
#define SCORE_BLOCK 32

struct tally {
    double cost;
    size_t in, seen;
    double log_lambda;
};

/* one match of block_linear: its cost added to *c, 1 returned for an inlier */
static inline size_t one_linear(double *c, const double *hm, double t2, double keep,
                                const double *s, const double *d)
{
    double q = ratio(hm, t2, s, d);
    int is_in = q < 1.0;
    *c += is_in ? keep * q : 1.0;
    return (size_t)is_in;
}

#if defined(__GNUC__) && !defined(P2_NO_VECTOR_EXT)
/*
 * Four matches at once in the compilers' portable vector extension (two
 * SSE2 registers, or one AVX2 register in the x86-64-v3 clone): the same
 * operations as ratio() lane by lane, the select done on masks.  Measured
 * against the scalar loop below compiled alone (the same clones): p2 MSAC
 * in bench_robust_opencv 20 5000 0.8 takes 2.2-2.8 ms with it and 12-20 ms
 * without, 1000 0.8 1.1-1.3 ms and 1.6-2.3 ms; the compiler does not
 * vectorise the scalar form, which stays for compilers without the
 * extension.
 */
typedef double v4 __attribute__((vector_size(32)));
typedef long long v4l __attribute__((vector_size(32)));

/* ratio() for the four matches s, d (8 doubles each): q and the inlier
 * masks (true lanes -1); through pointers, inlined into its callers */
static inline __attribute__((always_inline)) void
four_ratios(v4 *q, v4l *in, const double *hm, const v4 *t2, const double *s, const double *d)
{
    const v4 one = {1.0, 1.0, 1.0, 1.0}, zero = {0.0, 0.0, 0.0, 0.0};
    v4 x = {s[0], s[2], s[4], s[6]}, y = {s[1], s[3], s[5], s[7]};
    v4 u0 = {d[0], d[2], d[4], d[6]}, v0 = {d[1], d[3], d[5], d[7]};
    v4 u = hm[0] * x + hm[1] * y + hm[2];
    v4 v = hm[3] * x + hm[4] * y + hm[5];
    v4 w = hm[6] * x + hm[7] * y + hm[8];
    v4 du = u - u0 * w, dv = v - v0 * w;
    *q = (du * du + dv * dv) / (*t2 * w * w);
    *in = (*q < one) & (w > zero);
}
#endif

/*
 * The inlier count and the MSAC (keep = 1) or COUNT (keep = 0) cost of the
 * matches [lo, hi), in four lanes summed in a fixed order: the same bits
 * whether the lanes run as vectors or not, on every machine.
 */
P2_CLONES static double block_linear(size_t *count, const double *hm, double t2, double keep,
                                     size_t lo, size_t hi, const double *src, const double *dst)
{
    double c[4] = {0.0, 0.0, 0.0, 0.0};
    size_t k[4] = {0, 0, 0, 0}, i = lo;
#if defined(__GNUC__) && !defined(P2_NO_VECTOR_EXT)
    const v4 one = {1.0, 1.0, 1.0, 1.0}, zero = {0.0, 0.0, 0.0, 0.0};
    v4 cv = zero, t2v = {t2, t2, t2, t2}, kv = {keep, keep, keep, keep};
    v4l kl = {0, 0, 0, 0};
    for (; i + 4 <= hi; i += 4) {
        v4 q;
        v4l in;
        four_ratios(&q, &in, hm, &t2v, src + 2 * i, dst + 2 * i);
        /* cost += in ? keep q : 1, on the lanes' bits */
        cv += (v4)((in & (v4l)(kv * q)) | (~in & (v4l)one));
        kl -= in; /* a true lane is -1 */
    }
    for (int l = 0; l < 4; l++) {
        c[l] = cv[l];
        k[l] = (size_t)kl[l];
    }
#else
    for (; i + 4 <= hi; i += 4)
        for (int l = 0; l < 4; l++)
            k[l] += one_linear(&c[l], hm, t2, keep, src + 2 * (i + l), dst + 2 * (i + l));
#endif
    for (int l = 0; i < hi; i++, l++)
        k[l] += one_linear(&c[l], hm, t2, keep, src + 2 * i, dst + 2 * i);
    *count = (k[0] + k[1]) + (k[2] + k[3]);
    return (c[0] + c[1]) + (c[2] + c[3]);
}

/* the same for MAGSAC's cost, one match at a time (erfc and exp) */
static double block_magsac(size_t *count, const p2__scorer *sc, const double *hm, size_t lo,
                           size_t hi, const double *src, const double *dst)
{
    double cost = 0.0;
    size_t in = 0;
    for (size_t i = lo; i < hi; i++) {
        double q = ratio(hm, sc->t2, src + 2 * i, dst + 2 * i);
        int is_in = q < 1.0;
        in += (size_t)is_in;
        cost += is_in ? inlier_cost(sc, q) : 1.0;
    }
    *count = in;
    return cost;
}

/* matches [lo, hi); 0 when the bound or the test stopped the scoring */
static int score_range(struct tally *a, const p2__scorer *sc, const double *hm, size_t lo,
                       size_t hi, const double *src, const double *dst, double bound,
                       const p2__sprt *t)
{
    double keep = sc->scoring == P2_SCORE_MSAC ? 1.0 : 0.0;
    for (size_t base = lo; base < hi; base += SCORE_BLOCK) {
        size_t end = hi - base < SCORE_BLOCK ? hi : base + SCORE_BLOCK, in;
        double cost = sc->scoring == P2_SCORE_MAGSAC
                          ? block_magsac(&in, sc, hm, base, end, src, dst)
                          : block_linear(&in, hm, sc->t2, keep, base, end, src, dst);
        a->cost += cost;
        a->in += in;
        a->seen += end - base;
        if (a->cost > bound && a->seen - a->in > sc->keep_out)
            return 0;
        if (t && t->on) {
            a->log_lambda += (double)in * t->step_in + (double)(end - base - in) * t->step_out;
            if (a->log_lambda > t->log_a)
                return 0;
        }
    }
    return 1;
}

double p2__score(size_t *count, const p2__scorer *sc, const p2_mat3 *h, size_t n,
                 const double *src, const double *dst, double bound, p2__sprt *t,
                 size_t start)
{
    double hm[9];
    struct tally a = {0.0, 0, 0, 0.0};
    unit_copy(hm, h);
    int done = score_range(&a, sc, hm, start, n, src, dst, bound, t) &&
               score_range(&a, sc, hm, 0, start, src, dst, bound, t);
    *count = a.in;
    if (!done && t && t->on && a.log_lambda > t->log_a) {
        p2__sprt_reject(t, a.seen, a.in);
        return INFINITY;
    }
    return a.cost;
}

/* the inlier flags of matches [0, n): the decisions of block_linear */
P2_CLONES static size_t mark_range(unsigned char *mask, const double *hm, double t2, size_t n,
                                   const double *src, const double *dst)
{
    size_t in = 0, i = 0;
#if defined(__GNUC__) && !defined(P2_NO_VECTOR_EXT)
    v4 t2v = {t2, t2, t2, t2};
    for (; i + 4 <= n; i += 4) {
        v4 q;
        v4l is_in;
        four_ratios(&q, &is_in, hm, &t2v, src + 2 * i, dst + 2 * i);
        for (int l = 0; l < 4; l++) {
            mask[i + l] = (unsigned char)(is_in[l] != 0);
            in += is_in[l] != 0;
        }
    }
#endif
    for (; i < n; i++) {
        int is_in = ratio(hm, t2, src + 2 * i, dst + 2 * i) < 1.0;
        mask[i] = (unsigned char)is_in;
        in += (size_t)is_in;
    }
    return in;
}

size_t p2__mark(unsigned char *mask, const p2__scorer *sc, const p2_mat3 *h, size_t n,
                const double *src, const double *dst)
{
    double hm[9];
    unit_copy(hm, h);
    return mark_range(mask, hm, sc->t2, n, src, dst);
}

/* match i as item j of the gathered arrays, with its weight W(r) =
 * erfc(r / a) (1 unweighted) */
static void take(double *cs, double *cd, double *cw, size_t j, size_t i, const double hm[9],
                 const p2__scorer *sc, const double *src, const double *dst, int weighted)
{
    cs[2 * j] = src[2 * i];
    cs[2 * j + 1] = src[2 * i + 1];
    cd[2 * j] = dst[2 * i];
    cd[2 * j + 1] = dst[2 * i + 1];
    cw[j] = weighted ? erfc(sqrt(ratio(hm, sc->t2, src + 2 * i, dst + 2 * i) * sc->t2) / sc->a)
                     : 1.0;
}

size_t p2__gather(double *cs, double *cd, double *cw, const unsigned char *mask,
                  const p2__scorer *sc, const p2_mat3 *h, size_t n, const double *src,
                  const double *dst, int weighted)
{
    double hm[9];
    size_t k = 0;
    unit_copy(hm, h);
    for (size_t i = 0; i < n; i++)
        if (mask[i])
            take(cs, cd, cw, k++, i, hm, sc, src, dst, weighted);
    return k;
}

size_t p2__gather_thin(double *cs, double *cd, double *cw, const unsigned char *mask,
                       size_t k, size_t keep, const p2__scorer *sc, const p2_mat3 *h,
                       size_t n, const double *src, const double *dst, int weighted)
{
    if (k <= keep)
        return p2__gather(cs, cd, cw, mask, sc, h, n, src, dst, weighted);
    double hm[9];
    unit_copy(hm, h);
    /* the inliers numbered j k / keep, j = 0 .. keep - 1, in input order */
    size_t j = 0, seen = 0, next = 0;
    for (size_t i = 0; i < n && j < keep; i++) {
        if (!mask[i])
            continue;
        if (seen++ != next)
            continue;
        take(cs, cd, cw, j++, i, hm, sc, src, dst, weighted);
        next = j * k / keep;
    }
    return j;
}

/* the k-th smallest of a[0 .. n) (k < n), a reordered: Hoare's selection */
static double select_kth(double *a, size_t n, size_t k)
{
    size_t lo = 0, hi = n - 1;
    while (lo < hi) {
        double pivot = a[lo + (hi - lo) / 2];
        size_t i = lo, j = hi;
        while (i <= j) {
            while (a[i] < pivot)
                i++;
            while (a[j] > pivot)
                j--;
            if (i <= j) {
                double t = a[i];
                a[i] = a[j], a[j] = t;
                i++;
                if (j == 0)
                    break;
                j--;
            }
        }
        if (k <= j)
            hi = j;
        else if (k >= i)
            lo = i;
        else
            break;
    }
    return a[k];
}

/*
 * sigma of the inliers' noise from the median of their r = d(x', H x): for
 * a 2-D Gaussian r is Rayleigh, median sigma sqrt(2 ln 2).  tmp holds n
 * doubles.  (The cut at t lowers the median a little: sigma is then
 * underestimated, never over.)
 */
double p2__inlier_sigma(double *tmp, const p2__scorer *sc, const p2_mat3 *h,
                        const unsigned char *mask, size_t n, const double *src,
                        const double *dst)
{
    double hm[9];
    size_t k = 0;
    unit_copy(hm, h);
    for (size_t i = 0; i < n; i++)
        if (mask[i])
            tmp[k++] = ratio(hm, sc->t2, src + 2 * i, dst + 2 * i);
    if (k == 0)
        return 0.0;
    return sqrt(select_kth(tmp, k, k / 2) * sc->t2) / 1.1774100225154747;
}

/* r^2 = d(x', H x)^2 of one match, INFINITY behind the camera (w <= 0) */
static double residual2(const double *hm, const double *s, const double *d)
{
    double x = s[0], y = s[1];
    double u = hm[0] * x + hm[1] * y + hm[2];
    double v = hm[3] * x + hm[4] * y + hm[5];
    double w = hm[6] * x + hm[7] * y + hm[8];
    if (!(w > 0.0))
        return INFINITY;
    double du = u / w - d[0], dv = v / w - d[1];
    return du * du + dv * dv;
}

void p2__residuals2(double *r2, const p2_mat3 *h, size_t n, const double *src,
                    const double *dst)
{
    double hm[9];
    unit_copy(hm, h);
    for (size_t i = 0; i < n; i++)
        r2[i] = residual2(hm, src + 2 * i, dst + 2 * i);
}

double p2__median_r2(double *tmp, const p2_mat3 *h, size_t n, const double *src,
                     const double *dst)
{
    p2__residuals2(tmp, h, n, src, dst);
    return select_kth(tmp, n, n / 2);
}

/* sqrt(mean r^2) over the matches of mask, r = d(x', H x) (mask: inliers,
 * w > 0), from r itself: finite whatever the threshold */
double p2__inlier_rms(const p2__scorer *sc, const p2_mat3 *h, const unsigned char *mask,
                      size_t n, const double *src, const double *dst)
{
    double hm[9], sum = 0.0;
    size_t k = 0;
    (void)sc;
    unit_copy(hm, h);
    for (size_t i = 0; i < n; i++)
        if (mask[i]) {
            sum += residual2(hm, src + 2 * i, dst + 2 * i);
            k++;
        }
    return k ? sqrt(sum / (double)k) : 0.0;
}
