/*
 * robust_models.c — the table of models the robust driver runs: for each,
 * the minimal sample size, the minimal solver with its degeneracy tests,
 * and the refit over weighted inliers, which is the library's own
 * estimator for that model (the DLT, the affine or similarity fit).  The
 * points are in the conditioned frames of robust.c, where the tolerances
 * below are ratios of like quantities.
 */
#include <math.h>

#include "internal.h"
#include "estimate_dlt.h"
#include "orient.h"
#include "robust.h"

/*
 * A minimal sample with three points collinear in either image: the
 * 4-point solve refuses a quadruple one of whose four triangles has less
 * than TOL_COLLINEAR of their total (doubled) area, a ratio invariant
 * under every affinity.
 */
#define TOL_COLLINEAR 1e-7
/* the rank and conditioning tolerance of the refits */
#define TOL_FIT 1e-10
/* a conditioned H whose determinant ratio 3^(3/2) |det H| / |H|_F^3 is below
 * this is all but singular: it folds the plane onto a line */
#define TOL_DET_RATIO 1e-8

/*
 * Which image of a refused sample of k points (3 or 4) is the degenerate
 * one: the first whose smallest triangle has less than TOL_COLLINEAR of
 * the largest's doubled area (the 4-point solve's own rule, invariant
 * under every affinity of that image); for k = 2 the one whose two points
 * are closer, relative to the sample's spread in the other.
 */
static double area2(const double *a, const double *b, const double *c)
{
    return fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

static int flat(const double *xy, int k)
{
    double lo = INFINITY, hi = 0.0;
    for (int i = 0; i < k; i++)
        for (int j = i + 1; j < k; j++)
            for (int l = j + 1; l < k; l++) {
                double t = area2(xy + 2 * i, xy + 2 * j, xy + 2 * l);
                lo = t < lo ? t : lo;
                hi = t > hi ? t : hi;
            }
    return !(lo > TOL_COLLINEAR * hi);
}

static int which_image(const double *src, const double *dst, int k)
{
    if (k == 2) {
        double ds = hypot(src[2] - src[0], src[3] - src[1]);
        double dd = hypot(dst[2] - dst[0], dst[3] - dst[1]);
        return ds <= dd ? P2_ROBUST_FAIL_COLLINEAR_SRC : P2_ROBUST_FAIL_COLLINEAR_DST;
    }
    return flat(src, k) || !flat(dst, k) ? P2_ROBUST_FAIL_COLLINEAR_SRC
                                          : P2_ROBUST_FAIL_COLLINEAR_DST;
}

/*
 * The orientation test of OpenCV's isGoodSample: the four triangles of the
 * sample keep or all reverse their orientation.  As H x_i = w_i x'_i gives
 * det H det[x_i x_j x_k] = w_i w_j w_k det[x'_i x'_j x'_k], that is the four
 * w_i of one sign, i.e. no point of the sample mapped behind the camera.
 * H is returned with that sign positive.
 */
static int homography_minimal(p2_mat3 *h, const double *src, const double *dst, int named)
{
    p2_mat3 g;
    int why = 0;
    if (p2__homography_4pt_oriented(&g, src, dst, TOL_COLLINEAR) != P2_OK)
        why = P2_ROBUST_FAIL_SINGULAR;
    else if (p2__orient(&g, 4, src) != 4)
        why = P2_ROBUST_FAIL_FOLDED;
    else if (!(p2__det_ratio(&g) > TOL_DET_RATIO))
        why = P2_ROBUST_FAIL_SINGULAR;
    if (!why) {
        *h = g;
        return 0;
    }
    if (!named)
        return why;
    /* refused: a collinear image names the rule (a model through three
     * collinear images is singular or folds, whichever test sees it) */
    return flat(src, 4) ? P2_ROBUST_FAIL_COLLINEAR_SRC
           : flat(dst, 4) ? P2_ROBUST_FAIL_COLLINEAR_DST : why;
}

/* the library's one DLT driver, on arrays the driver need not check again
 * (finite, conditioned, the weights W(r) in (0, 1]) */
static int homography_refit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                            const double *w)
{
    p2__dlt d = p2__dlt_all(n, src, dst, w);
    d.checked = 1;
    double v[9], sv[9];
    int rc = p2__dlt_solve(v, sv, &d, &p2__dlt_points, TOL_FIT);
    if (rc != P2_OK)
        return rc;
    return p2__dlt_finish(h, NULL, sv, v, 9, TOL_FIT, &d);
}

/* three points collinear in the source (R11 singular) or the destination
 * (A singular) are refused by the fit's own tolerance */
static int affine_minimal(p2_mat3 *h, const double *src, const double *dst, int named)
{
    if (p2_affine_fit(h, 3, src, dst, NULL, TOL_COLLINEAR) != P2_OK)
        return named ? which_image(src, dst, 3) : P2_ROBUST_FAIL_COLLINEAR_SRC;
    return 0;
}

static int affine_refit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                        const double *w)
{
    return p2_affine_fit(h, n, src, dst, w, TOL_FIT);
}

/* two coincident points in either image are refused by the fit */
static int similarity_minimal(p2_mat3 *h, const double *src, const double *dst, int named)
{
    if (p2_similarity_fit(h, 2, src, dst, NULL, P2_ORIENTATION_PRESERVING, TOL_COLLINEAR) !=
        P2_OK)
        return named ? which_image(src, dst, 2) : P2_ROBUST_FAIL_COLLINEAR_SRC;
    return 0;
}

static int similarity_refit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                            const double *w)
{
    return p2_similarity_fit(h, n, src, dst, w, P2_ORIENTATION_PRESERVING, TOL_FIT);
}

/* the rigid motion of two matches: the least-squares one (their distances
 * need not agree), refused for two coincident points */
static int euclidean_minimal(p2_mat3 *h, const double *src, const double *dst, int named)
{
    if (p2_euclidean_fit(h, 2, src, dst, NULL, P2_ORIENTATION_PRESERVING, TOL_COLLINEAR) !=
        P2_OK)
        return named ? which_image(src, dst, 2) : P2_ROBUST_FAIL_COLLINEAR_SRC;
    return 0;
}

static int euclidean_refit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                           const double *w)
{
    return p2_euclidean_fit(h, n, src, dst, w, P2_ORIENTATION_PRESERVING, TOL_FIT);
}

/*
 * Support off a line.  The matches on one line fix 5 of a homography's 8
 * parameters (the image line, 2, and the projectivity along it, 3) and 4
 * of an affinity's 6 (the line and the affinity along it), and a sample
 * with three points on the line, or for an affinity two, is supported by
 * every match on that line, whatever its one point off it.  So a result
 * needs two inliers off any one line: with two off and two on, no three
 * collinear, four points determine a homography (and three an affinity),
 * by data, not by the sample alone.  "On" means within tol times the
 * inliers' RMS radius about their centroid: a share of their own extent,
 * invariant under a change of frame, whatever the threshold.  A similarity
 * or a rigid motion is determined by two points of a line.
 */
#define LINE_DRAWS 64

int p2__on_one_line(p2__rng *r, size_t k, const double *xy, double tol, size_t few)
{
    if (k < 2)
        return 1;
    double cx = 0.0, cy = 0.0, r2 = 0.0;
    for (size_t q = 0; q < k; q++)
        cx += xy[2 * q], cy += xy[2 * q + 1];
    cx /= (double)k, cy /= (double)k;
    for (size_t q = 0; q < k; q++) {
        double dx = xy[2 * q] - cx, dy = xy[2 * q + 1] - cy;
        r2 += dx * dx + dy * dy;
    }
    double band = tol * sqrt(r2 / (double)k);
    for (int t = 0; t < LINE_DRAWS; t++) {
        size_t i = p2__rng_below(r, k), j = p2__rng_below(r, k);
        const double *a = xy + 2 * i, *b = xy + 2 * j;
        /* l = a x b in the plane (a, 1), (b, 1); distance |l . (x, 1)| / |(l0, l1)| */
        double l0 = a[1] - b[1], l1 = b[0] - a[0], l2 = a[0] * b[1] - a[1] * b[0];
        double len = sqrt(l0 * l0 + l1 * l1);
        if (!(len > 0.0))
            continue;
        /* counted until `few` are off: then this line is no witness */
        size_t off = 0;
        for (size_t q = 0; q < k && off < few; q++)
            off += !(fabs(l0 * xy[2 * q] + l1 * xy[2 * q + 1] + l2) < band * len);
        if (off < few)
            return 1;
    }
    return 0;
}

const p2__robust_model p2__robust_homography = {4, homography_minimal, homography_refit, 1, 1, 1, 0};
const p2__robust_model p2__robust_affine = {3, affine_minimal, affine_refit, 0, 0, 1, 0};
const p2__robust_model p2__robust_similarity = {2, similarity_minimal, similarity_refit, 0, 0, 0, 0};
const p2__robust_model p2__robust_euclidean = {2, euclidean_minimal, euclidean_refit, 0, 0, 0, 1};
