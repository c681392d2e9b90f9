/*
 * rectify.c — the rectifications of the plane after HZ example
 * 2.12: from the four imaged corners of a rectangle, from the imaged
 * line at infinity (affine), and from the imaged dual conic of the
 * circular points (metric).
 *
 * Each H is oriented (orient.h): the picture it rectifies, named by its
 * corners or by a point inside it, lands in front (w > 0), so p2_warp
 * draws it and nothing behind the camera.
 */
#include <string.h>

#include "internal.h"
#include "conic_internal.h"
#include "orient.h"
#include "warp_internal.h" /* P2_WARP_MAX_SIDE */

static double dist2(const double *a, const double *b)
{
    return hypot(a[0] - b[0], a[1] - b[1]);
}

/* the mean of two opposite sides, rounded, at least 1; 0 when it is
 * above the largest side p2_warp takes (2^30), an error, not a clamp that
 * would change the picture's aspect */
static size_t mean_side(double s1, double s2)
{
    double m = floor(0.5 * (s1 + s2) + 0.5);
    return m < 1.0 ? 1 : m > (double)P2_WARP_MAX_SIDE ? 0 : (size_t)m;
}

/*
 * corners x1..x4 (top-left, top-right, bottom-right, bottom-left) go to the
 * corners of the W x H output picture, the outer edges of its corner
 * pixels: (-1/2, -1/2), (W - 1/2, -1/2), (W - 1/2, H - 1/2), (-1/2, H - 1/2).
 * W = 0 (H = 0) takes the mean length of the top and bottom (left and
 * right) sides.
 */
P2_API int p2_rectify_corners(p2_mat3 *h, size_t size[2], const double corners[8],
                              size_t width, size_t height, double tol)
{
    P2_REQUIRE(h && size && corners);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(corners, 8);
    P2_REQUIRE(width <= P2_WARP_MAX_SIDE && height <= P2_WARP_MAX_SIDE);
    const double *c = corners;
    size_t w = width ? width : mean_side(dist2(c, c + 2), dist2(c + 6, c + 4));
    size_t hh = height ? height : mean_side(dist2(c, c + 6), dist2(c + 2, c + 4));
    if (w == 0 || hh == 0)
        return P2_ERANGE;
    const double W = (double)w - 0.5, H = (double)hh - 0.5;
    const double rect[8] = {-0.5, -0.5, W, -0.5, W, H, -0.5, H};
    p2_mat3 r;
    int rc = p2_homography_4pt(&r, corners, rect, tol);
    if (rc != P2_OK)
        return rc;
    /* the quadrilateral lies in front only if all four corners do: a
     * self-crossing or non-convex order puts some of them behind */
    if (p2__orient(&r, 4, corners) != 4)
        return P2_EDEGENERATE;
    if ((rc = p2__natural_scale(&r, 4, corners, tol)) != P2_OK)
        return rc;
    *h = r;
    size[0] = w;
    size[1] = hh;
    return P2_OK;
}

/* l . (x, y, 1) vanishes to the tolerance, relative to its terms:
 * |l1 x + l2 y + l3| <= tol (|l1 x| + |l2 y| + |l3|), a test that scaling
 * the image plane (l -> (l1/s, l2/s, l3), x -> s x) leaves alone */
static int on_line(const double l[3], const double x[2], double tol)
{
    double a = l[0] * x[0], b = l[1] * x[1];
    return !(fabs(a + b + l[2]) > tol * (fabs(a) + fabs(b) + fabs(l[2])));
}

/*
 * H = T(x0) [I 0; l'^T] T(-x0) (2.19 about the point x0 = inside): in
 * coordinates centred on x0 the vanishing line is l' = (l1, l2, l . x0) and,
 * divided by l . x0, has l'3 = 1; the map x -> x / (l' . x) sends it to
 * (0, 0, 1), fixes x0, and is never singular (det = 1).  x0 lands at w = 1
 * > 0: the side of l that holds x0 is the one in front.
 */
P2_API int p2_rectify_affine(p2_mat3 *h, const p2_vec3 *l, const double inside[2], double tol)
{
    P2_REQUIRE(h && l && inside);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(l->v, 3);
    P2_REQUIRE_FINITE(inside, 2);
    double u[3];
    if (p2__unit3(u, l->v) == 0.0)
        return P2_EDEGENERATE; /* (0, 0, 0) is no line */
    const double x0[3] = {inside[0], inside[1], 1.0};
    if (on_line(u, inside, tol))
        return P2_EIDEAL; /* the point goes to infinity */
    double d = p2__dot3(u, x0);
    double a = u[0] / d, b = u[1] / d;
    /* T(x0) [1 0 0; 0 1 0; a b 1] T(-x0), multiplied out */
    double k = 1.0 - a * x0[0] - b * x0[1];
    p2_mat3 r = {{{1.0 + x0[0] * a, x0[0] * b, x0[0] * k - x0[0]},
                  {x0[1] * a, 1.0 + x0[1] * b, x0[1] * k - x0[1]},
                  {a, b, k}}};
    if (!p2__all_finite(&r.m[0][0], 9))
        return P2_EIDEAL;
    int rc = p2__natural_scale(&r, 1, inside, tol); /* inside at w = 1: the natural form */
    if (rc == P2_OK)
        *h = r;
    return rc;
}

/*
 * C*' = V diag(l1, l2, l3) V^T, l1 >= l2 > 0, |l3| <= tol l1 (the sign of
 * C*' chosen with trace > 0): C*' = K diag(1, 1, 0) K^T for
 * K = V diag(sqrt l1, sqrt l2, 1), and H = K^-1 = diag(1/sqrt l1,
 * 1/sqrt l2, 1) V^T sends C*' to diag(1, 1, 0) = C*inf: the circular points
 * go home, angles and length ratios are those of the world plane.  H is
 * then composed with similarities that keep C*inf: diag(1, 1, -1) for
 * w(inside) > 0, and diag(-1, 1, 1) for det H > 0 (no mirror image).
 */
P2_API int p2_rectify_metric(p2_mat3 *h, const p2_mat3 *dual, const double inside[2], double tol)
{
    P2_REQUIRE(h && dual && inside);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(dual->m, 9);
    P2_REQUIRE_FINITE(inside, 2);
    double q[3][3], w[3], v[3][3];
    if (!p2__conic_unit(q, dual))
        return P2_EDEGENERATE;
    if (q[0][0] + q[1][1] + q[2][2] < 0.0)
        p2__negate(&q[0][0], 9);
    p2__sym3_eigen(w, v, q);
    /* the eigenvalues by decreasing magnitude: two positive ones, then one
     * that vanishes to the tolerance */
    if (!(w[1] > tol * w[0] && w[0] > 0.0 && fabs(w[2]) <= tol * w[0]))
        return P2_EDEGENERATE;
    p2_mat3 r;
    for (int k = 0; k < 3; k++) {
        double s = k < 2 ? 1.0 / sqrt(w[k]) : 1.0;
        for (int j = 0; j < 3; j++)
            r.m[k][j] = s * v[j][k];
    }
    const double x0[3] = {inside[0], inside[1], 1.0};
    if (on_line(r.m[2], inside, tol))
        return P2_EIDEAL; /* inside lies on the vanishing line */
    if (p2__dot3(r.m[2], x0) < 0.0)
        p2__negate(r.m[2], 3);
    if (p2__det3(&r) < 0.0)
        p2__negate(r.m[0], 3);
    int rc = p2__natural_scale(&r, 1, inside, tol); /* inside in front: the natural form */
    if (rc == P2_OK)
        *h = r;
    return rc;
}
