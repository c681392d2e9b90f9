/*
 * warp_bounds.c — where a warp puts an image: the bounding box of the image
 * of a width x height picture under H, and the H that fits it into a
 * chosen output size.
 *
 * The picture covers the rectangle R = [-1/2, width - 1/2] x
 * [-1/2, height - 1/2] (the footprints of its pixels, centred on integer
 * points).  The third coordinate w(x) = h3 . x of its image is affine in
 * x, so it is > 0 on all of R exactly when it is > 0 at the four corners;
 * then the image of R is the convex quadrilateral of the corner images
 * and its bounding box is theirs.  Otherwise R meets the vanishing line
 * h3 . x = 0 (or lies behind it), its image is unbounded, and the answer
 * is P2_EIDEAL.
 */
#include "internal.h"
#include "orient.h"

static int corner_box(double box[4], const p2_mat3 *h, double width, double height)
{
    p2_mat3 b;
    if (p2__rescale(&b, h) == 0.0)
        return P2_EIDEAL; /* w = 0 everywhere */
    const double xs[2] = {-0.5, width - 0.5}, ys[2] = {-0.5, height - 0.5};
    double lo[2] = {0, 0}, hi[2] = {0, 0};
    for (int k = 0; k < 4; k++) {
        const double p[3] = {xs[k & 1], ys[k >> 1], 1.0};
        double w = p2__dot3(b.m[2], p);
        if (!(w > 0.0))
            return P2_EIDEAL;
        for (int i = 0; i < 2; i++) {
            double q = p2__dot3(b.m[i], p) / w;
            if (!isfinite(q))
                return P2_EIDEAL; /* so near the vanishing line that it overflows */
            lo[i] = k == 0 || q < lo[i] ? q : lo[i];
            hi[i] = k == 0 || q > hi[i] ? q : hi[i];
        }
    }
    box[0] = lo[0];
    box[1] = lo[1];
    box[2] = hi[0];
    box[3] = hi[1];
    return P2_OK;
}

static int check_size(double width, double height)
{
    if (!isfinite(width) || !isfinite(height))
        return P2_ENONFINITE;
    return width > 0.0 && height > 0.0 ? P2_OK : P2_EINVAL;
}

/* box = (xmin, ymin, xmax, ymax) of H R */
P2_API int p2_warp_bounds(double box[4], const p2_mat3 *h, double width, double height)
{
    P2_REQUIRE(box && h);
    P2_REQUIRE_FINITE(h->m, 9);
    int rc = check_size(width, height);
    if (rc != P2_OK)
        return rc;
    double b[4];
    rc = corner_box(b, h, width, height);
    if (rc == P2_OK)
        for (int i = 0; i < 4; i++)
            box[i] = b[i];
    return rc;
}

/*
 * out = S H, S = [s 0 tx; 0 s ty; 0 0 1]: the largest s that fits the box
 * of H R into the output footprint [-1/2, ow - 1/2] x [-1/2, oh - 1/2],
 * and the translation that centres it there.  S has third row (0, 0, 1),
 * so S H keeps the orientation of H.
 */
P2_API int p2_warp_fit(p2_mat3 *out, const p2_mat3 *h, double width, double height,
                       double out_width, double out_height)
{
    P2_REQUIRE(out && h);
    P2_REQUIRE_FINITE(h->m, 9);
    int rc = check_size(width, height);
    if (rc == P2_OK)
        rc = check_size(out_width, out_height);
    if (rc != P2_OK)
        return rc;
    double box[4];
    rc = corner_box(box, h, width, height);
    if (rc != P2_OK)
        return rc;
    p2_mat3 b; /* H / its largest entry: the same oriented map */
    (void)p2__rescale(&b, h);
    double bw = box[2] - box[0], bh = box[3] - box[1];
    if (!(bw > 0.0 && bh > 0.0) || !isfinite(bw) || !isfinite(bh))
        return P2_EDEGENERATE; /* H squashes the picture onto a line or a point */
    double sx = out_width / bw, sy = out_height / bh;
    double s = sx < sy ? sx : sy;
    double tx = -0.5 + 0.5 * (out_width - s * bw) - s * box[0];
    double ty = -0.5 + 0.5 * (out_height - s * bh) - s * box[1];
    const p2_mat3 S = {{{s, 0, tx}, {0, s, ty}, {0, 0, 1}}};
    p2_mat3 r;
    rc = p2_mat3_mul(&r, &S, &b);
    if (rc != P2_OK)
        return rc;
    if (!p2__all_finite(&r.m[0][0], 9))
        return P2_EDEGENERATE;
    /* the natural form of the result (p2_homography_natural), R's corners
     * voting: all of them have w > 0, so only the scale changes */
    const double corners[8] = {-0.5, -0.5, width - 0.5, -0.5,
                               -0.5, height - 0.5, width - 0.5, height - 0.5};
    rc = p2__natural(&r, 4, corners, P2_TOL_DEFAULT);
    if (rc == P2_OK)
        *out = r;
    return rc;
}
