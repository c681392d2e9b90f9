/*
 * rectify_camera.c — the camera of square pixels with its principal point
 * at the photo's centre: its focal length from two vanishing points of
 * orthogonal directions, the rotation that makes it face a plane, and the
 * true aspect ratio of a photographed rectangle from its four corners
 * (Z. Zhang and L.-W. He, "Whiteboard scanning and image enhancement",
 * Digital Signal Processing 17, 2007; HZ example 8.27 and §8.8).
 */
#include <string.h>

#include "internal.h"
#include "orient.h"
#include "vanishing.h"
#include "warp_internal.h" /* P2_WARP_MAX_SIDE */

double p2__focal_from_vps(const double v1[3], const double v2[3], const double p[2], double d,
                          double tol)
{
    /* centred on p, in units of d: a = ((v12 - p v3) / d, v3) */
    const double a[3] = {(v1[0] - p[0] * v1[2]) / d, (v1[1] - p[1] * v1[2]) / d, v1[2]};
    const double b[3] = {(v2[0] - p[0] * v2[2]) / d, (v2[1] - p[1] * v2[2]) / d, v2[2]};
    if (!(fabs(a[2]) > tol * hypot(a[0], a[1])) || !(fabs(b[2]) > tol * hypot(b[0], b[1])))
        return 0.0; /* a vanishing point at infinity: f is free */
    double f2 = -(a[0] * b[0] + a[1] * b[1]) / (a[2] * b[2]);
    if (!(f2 > 0.0) || !isfinite(f2))
        return 0.0;
    return d * sqrt(f2);
}

int p2__camera_rectify(p2_mat3 *h, const double l[3], double f, const double p[2],
                       const double inside[2])
{
    /* the line centred on p, its normal n = K0^T l_c, K0 = diag(f, f, 1) */
    const double n[3] = {f * l[0], f * l[1], l[2] + l[0] * p[0] + l[1] * p[1]};
    double r3[3];
    if (p2__unit3(r3, n) == 0.0)
        return P2_EDEGENERATE;
    const double x0[3] = {(inside[0] - p[0]) / f, (inside[1] - p[1]) / f, 1.0};
    double w = p2__dot3(r3, x0);
    if (!(fabs(w) > P2_ROUND_SUM * p2__norm3(x0)))
        return P2_EIDEAL;
    if (w < 0.0)
        p2__negate(r3, 3);
    /* r1 the image's x axis made orthogonal to n (its y axis when n is
     * along x), r2 = r3 x r1: a rotation */
    double r1[3] = {1.0, 0.0, 0.0}, r2[3];
    if (fabs(r3[0]) > 0.9)
        r1[0] = 0.0, r1[1] = 1.0;
    double k = p2__dot3(r1, r3);
    for (int j = 0; j < 3; j++)
        r1[j] -= k * r3[j];
    p2__unit3(r1, r1);
    p2__cross3(r2, r3, r1);
    /* M = K0 R K0^-1 */
    const p2_mat3 m = {{{r1[0], r1[1], f * r1[2]},
                        {r2[0], r2[1], f * r2[2]},
                        {r3[0] / f, r3[1] / f, r3[2]}}};
    /* H = T(p) M T(-p) */
    const p2_mat3 tp = {{{1, 0, p[0]}, {0, 1, p[1]}, {0, 0, 1}}};
    const p2_mat3 tm = {{{1, 0, -p[0]}, {0, 1, -p[1]}, {0, 0, 1}}};
    p2_mat3 a, r;
    p2__mul3(&a.m[0][0], &tp.m[0][0], &m.m[0][0]);
    p2__mul3(&r.m[0][0], &a.m[0][0], &tm.m[0][0]);
    return p2__put_finite(&h->m[0][0], &r.m[0][0], 9, P2_ERANGE);
}

/* ---- four corners and the photo's size ----------------------------- */

/* the focal length is believed within [F_MIN, F_MAX] times the photo's
 * larger side: outside, the corners do not fit the camera */
#define F_MIN 0.1
#define F_MAX 20.0

static double side(const double *a, const double *b)
{
    return hypot(a[0] - b[0], a[1] - b[1]);
}

static size_t clamp_side(double s)
{
    double m = floor(s + 0.5);
    return m < 1.0 ? 1 : m > (double)P2_WARP_MAX_SIDE ? P2_WARP_MAX_SIDE : (size_t)m;
}

/*
 * The vanishing points of the top and bottom sides, and of the left and
 * right ones; if the camera sees them as orthogonal with a focal length
 * in range, the corners rectified by that camera (p2__camera_rectify) give
 * the rectangle's aspect ratio, its mean width over its mean height;
 * otherwise the ratio of the mean side lengths in the photo.
 */
P2_API int p2_rectify_corners_camera(p2_mat3 *h, size_t size[2], int *aspect, double *focal,
                                     const double corners[8], size_t width, size_t height,
                                     const size_t image_size[2], double tol)
{
    P2_REQUIRE(h && size && aspect && focal && corners && image_size);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(corners, 8);
    P2_REQUIRE(width <= P2_WARP_MAX_SIDE && height <= P2_WARP_MAX_SIDE);
    P2_REQUIRE(image_size[0] >= 1 && image_size[1] >= 1);
    P2_REQUIRE(image_size[0] <= P2_WARP_MAX_SIDE && image_size[1] <= P2_WARP_MAX_SIDE);
    const double *c = corners;
    const double iw = (double)image_size[0], ih = (double)image_size[1];
    /* pixel (x, y) is centred at (x, y): the photo spans [-1/2, w - 1/2] */
    const double p[2] = {0.5 * (iw - 1.0), 0.5 * (ih - 1.0)};
    const double d = iw > ih ? iw : ih;
    /* the corners centred and scaled, for the joins and meets */
    double x[4][3];
    for (int k = 0; k < 4; k++) {
        x[k][0] = (c[2 * k] - p[0]) / d;
        x[k][1] = (c[2 * k + 1] - p[1]) / d;
        x[k][2] = 1.0;
    }
    double top[3], bottom[3], left[3], right[3], v1[3], v2[3], l[3];
    p2__cross3(top, x[0], x[1]);
    p2__cross3(bottom, x[3], x[2]);
    p2__cross3(left, x[0], x[3]);
    p2__cross3(right, x[1], x[2]);
    p2__cross3(v1, top, bottom);
    p2__cross3(v2, left, right);
    const double o[2] = {0.0, 0.0};
    double f = p2__focal_from_vps(v1, v2, o, 1.0, fmax(tol, P2_ROUND_SUM));
    double mw = 0.5 * (side(c, c + 2) + side(c + 6, c + 4));
    double mh = 0.5 * (side(c, c + 6) + side(c + 2, c + 4));
    double rho = mh > 0.0 ? mw / mh : 0.0;
    int how = P2_ASPECT_MEAN;
    if (f >= F_MIN && f <= F_MAX) {
        p2__cross3(l, v1, v2);
        double in[2] = {0.0, 0.0};
        for (int k = 0; k < 4; k++)
            in[0] += 0.25 * x[k][0], in[1] += 0.25 * x[k][1];
        p2_mat3 m;
        if (p2__camera_rectify(&m, l, f, o, in) == P2_OK) {
            double q[4][2];
            int front = 1;
            for (int k = 0; k < 4; k++) {
                double y[3];
                for (int j = 0; j < 3; j++)
                    y[j] = p2__dot3(m.m[j], x[k]);
                front &= y[2] > 0.0;
                q[k][0] = y[0] / y[2];
                q[k][1] = y[1] / y[2];
            }
            double qw = 0.5 * (side(q[0], q[1]) + side(q[3], q[2]));
            double qh = 0.5 * (side(q[0], q[3]) + side(q[1], q[2]));
            if (front && qw > 0.0 && qh > 0.0 && isfinite(qw / qh)) {
                rho = qw / qh;
                how = P2_ASPECT_CAMERA;
            }
        }
    }
    if (how != P2_ASPECT_CAMERA)
        f = 0.0;
    size_t w = width, hh = height;
    if (w && hh)
        how = P2_ASPECT_GIVEN;
    else if (!(rho > 0.0) || !isfinite(rho))
        return P2_EDEGENERATE; /* two corners coincide */
    else if (w)
        hh = clamp_side((double)w / rho);
    else if (hh)
        w = clamp_side((double)hh * rho);
    else {
        /* the area of the mean sides kept, split by the aspect ratio */
        double area = mw * mh;
        w = clamp_side(sqrt(area * rho));
        hh = clamp_side(sqrt(area / rho));
    }
    size_t sz[2];
    p2_mat3 r;
    int rc = p2_rectify_corners(&r, sz, corners, w, hh, tol);
    if (rc != P2_OK)
        return rc;
    *h = r;
    size[0] = sz[0];
    size[1] = sz[1];
    *aspect = how;
    *focal = f * d;
    return P2_OK;
}
