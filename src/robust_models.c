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
 * The orientation test of OpenCV's isGoodSample: the four triangles of the
 * sample keep or all reverse their orientation.  As H x_i = w_i x'_i gives
 * det H det[x_i x_j x_k] = w_i w_j w_k det[x'_i x'_j x'_k], that is the four
 * w_i of one sign, i.e. no point of the sample mapped behind the camera.
 * H is returned with that sign positive.
 */
static int homography_minimal(p2_mat3 *h, const double *src, const double *dst)
{
    p2_mat3 g;
    int rc = p2_homography_4pt(&g, src, dst, TOL_COLLINEAR);
    if (rc != P2_OK)
        return rc;
    if (p2__orient(&g, 4, src) != 4 || !(p2__det_ratio(&g) > TOL_DET_RATIO))
        return P2_EDEGENERATE;
    *h = g;
    return P2_OK;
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
static int affine_minimal(p2_mat3 *h, const double *src, const double *dst)
{
    return p2_affine_fit(h, 3, src, dst, NULL, TOL_COLLINEAR);
}

static int affine_refit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                        const double *w)
{
    return p2_affine_fit(h, n, src, dst, w, TOL_FIT);
}

/* two coincident points in either image are refused by the fit */
static int similarity_minimal(p2_mat3 *h, const double *src, const double *dst)
{
    return p2_similarity_fit(h, 2, src, dst, NULL, P2_ORIENTATION_PRESERVING, TOL_COLLINEAR);
}

static int similarity_refit(p2_mat3 *h, size_t n, const double *src, const double *dst,
                            const double *w)
{
    return p2_similarity_fit(h, n, src, dst, w, P2_ORIENTATION_PRESERVING, TOL_FIT);
}

/*
 * Support off a line.  The matches on one line fix 5 of a homography's 8
 * parameters (the image line, 2, and the projectivity along it, 3) and 4
 * of an affinity's 6, so a few matches off that line always fit, by
 * chance, the parameters left: a result needs as many off it as a minimal
 * sample.  A similarity is determined by two points of a line.
 */
#define LINE_DRAWS 64

int p2__on_one_line(p2__rng *r, size_t k, const double *xy, double tol, size_t few)
{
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
            off += !(fabs(l0 * xy[2 * q] + l1 * xy[2 * q + 1] + l2) < tol * len);
        if (off < few)
            return 1;
    }
    return 0;
}

const p2__robust_model p2__robust_homography = {4, homography_minimal, homography_refit, 1, 4};
const p2__robust_model p2__robust_affine = {3, affine_minimal, affine_refit, 0, 3};
const p2__robust_model p2__robust_similarity = {2, similarity_minimal, similarity_refit, 0, 0};
