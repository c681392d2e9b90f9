/*
 * vanishing.h — segments in a conditioned frame and their maximum-
 * likelihood distance to a vanishing point (vanishing.c), shared by the
 * vanishing-point fit, the robust search and the automatic rectification.
 * Private: not part of the ABI.
 *
 * A segment x1 x2 is consistent with a vanishing point v when a line
 * through v passes near both endpoints.  With endpoint noise of one
 * standard deviation per coordinate, the likelihood of v is that of the
 * best such line: the squared distance of segment i to v is
 *     c_i(v) = min over lines l through v of d(x1, l)^2 + d(x2, l)^2,
 * the smaller eigenvalue of the scatter of x1 - v, x2 - v about v.  In
 * homogeneous coordinates, with a = g . v (g = x1 x x2 the segment's line,
 * a / v3 the cross product (x1 - v) x (x2 - v)) and
 * q = |v3 x1 - v12|^2 + |v3 x2 - v12|^2 = v^T Q v,
 *     c_i(v) = 2 a^2 / (q + sqrt(q^2 - 4 a^2 v3^2)),
 * homogeneous of degree 0 in v and smooth through v3 = 0, where it is
 * ((x1 - x2) x d)^2 / (2 |d|^2): the line through the midpoint in the
 * direction d.  The signed residual is r_i = a sqrt(2 / (q + sqrt(...))).
 */
#ifndef P2_VANISHING_H
#define P2_VANISHING_H

#include <stddef.h>

#include "condition.h"

typedef struct p2__seg {
    double g[3];        /* the line x1 x x2 (|g12| the length) */
    double sx, sy, ss;  /* x1 + x2 and |x1|^2 + |x2|^2: Q = [2 I, -s; -s^T, ss] */
    double x1[2], x2[2];
} p2__seg;

/*
 * The n segments (4 doubles each, finite) in the frame of t, the
 * similarity of their 2n endpoints; P2_EDEGENERATE when the endpoints
 * do not span a frame (all equal).
 */
int p2__segs_condition(p2__seg *s, p2__sim2 *t, size_t n, const double *segments);

/* the segment of endpoints x1, x2 (conditioned) */
void p2__seg_make(p2__seg *s, const double x1[2], const double x2[2]);

/* the signed residual r_i of v (conditioned frame); *grad (may be NULL)
 * its gradient dr / dv */
double p2__seg_residual(const p2__seg *s, const double v[3], double grad[3]);

/* 1 when the finite v lies on the segment between its endpoints, where no
 * vanishing point of its line can be (the line would reach infinity) */
int p2__seg_contains(const p2__seg *s, const double v[3]);

/* an orthonormal basis b[0], b[1] of the plane orthogonal to the unit v:
 * for a point, the pencil of lines through it */
void p2__tangent_basis(double b[2][3], const double v[3]);

/* v in the frame of t: T v (conditioned), and back: T^-1 v; unit norm */
void p2__vp_to_frame(double out[3], const double v[3], const p2__sim2 *t);
void p2__vp_from_frame(double out[3], const double v[3], const p2__sim2 *t);

/* ---- the camera (rectify_camera.c): square pixels, principal point p - */

/*
 * The focal length f of a camera of principal point p in which the
 * vanishing points v1, v2 are of orthogonal directions: v1^T w v2 = 0 for
 * the image of the absolute conic w = K^-T K^-1 (HZ (8.14), example 8.27),
 * K = [f 0 px; 0 f py; 0 0 1], which is
 *     f^2 = -(v1_12 - p v1_3) . (v2_12 - p v2_3) / (v1_3 v2_3).
 * 0 when a vanishing point is ideal in the frame of scale d (|v3| d <=
 * tol |v12 - p v3|) or f^2 <= 0: no such camera; else f.
 */
double p2__focal_from_vps(const double v1[3], const double v2[3], const double p[2], double d,
                          double tol);

/*
 * H = K R K^-1, R the rotation whose third row is the plane's normal
 * n = K^T l / |K^T l| (HZ (8.16)): the camera turned to face the plane of
 * vanishing line l, which H sends to (0, 0, 1), the plane's image a
 * similarity of the plane (HZ §8.8, the plane's metric from l and w).  The
 * sign of n puts the point inside in front (w > 0).  P2_EIDEAL when inside
 * lies on the line.
 */
int p2__camera_rectify(p2_mat3 *h, const double l[3], double f, const double p[2],
                       const double inside[2]);

#endif
