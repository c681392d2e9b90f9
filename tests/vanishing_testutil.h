/* vanishing_testutil.h — synthetic segments toward known vanishing points,
 * and the angle between two vanishing points, for the vanishing and
 * automatic-rectification suites. */
#ifndef P2_VANISHING_TESTUTIL_H
#define P2_VANISHING_TESTUTIL_H

#include <math.h>
#include <stddef.h>

#include "testutil.h"

static inline void t_unit(double out[3], const double v[3])
{
    double s = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int j = 0; j < 3; j++)
        out[j] = v[j] / s;
}

/* an orthonormal basis of the plane orthogonal to the unit u */
static inline void t_tangent(double b[2][3], const double u[3])
{
    double e[3] = {0, 0, 0};
    int j = fabs(u[0]) <= fabs(u[1]) && fabs(u[0]) <= fabs(u[2]) ? 0 : fabs(u[1]) <= fabs(u[2]) ? 1 : 2;
    e[j] = 1;
    double c[3] = {e[1] * u[2] - e[2] * u[1], e[2] * u[0] - e[0] * u[2], e[0] * u[1] - e[1] * u[0]};
    t_unit(b[0], c);
    b[1][0] = u[1] * b[0][2] - u[2] * b[0][1];
    b[1][1] = u[2] * b[0][0] - u[0] * b[0][2];
    b[1][2] = u[0] * b[0][1] - u[1] * b[0][0];
}

/* one segment: midpoint m, half length L, on the line through m and v
 * (a random direction when v is NULL), endpoint noise sigma */
static inline void t_segment(double *s, const double m[2], double L, const p2_vec3 *v,
                             double sigma, t_rng *r)
{
    double dx, dy;
    if (v) {
        dx = v->v[0] - m[0] * v->v[2], dy = v->v[1] - m[1] * v->v[2];
    } else {
        double a = t_uniform(r, 0, 3.141592653589793);
        dx = cos(a), dy = sin(a);
    }
    double k = L / hypot(dx, dy);
    s[0] = m[0] - k * dx + sigma * t_normal(r);
    s[1] = m[1] - k * dy + sigma * t_normal(r);
    s[2] = m[0] + k * dx + sigma * t_normal(r);
    s[3] = m[1] + k * dy + sigma * t_normal(r);
}

/* n segments toward v, midpoints in the middle 80% of a w x h photo,
 * half lengths 15 to 60 */
static inline void t_segments_to(double *seg, size_t n, const p2_vec3 *v, double w, double h,
                                 double sigma, t_rng *r)
{
    for (size_t i = 0; i < n; i++) {
        const double m[2] = {t_uniform(r, 0.1 * w, 0.9 * w), t_uniform(r, 0.1 * h, 0.9 * h)};
        t_segment(seg + 4 * i, m, t_uniform(r, 15, 60), v, sigma, r);
    }
}

/* per[c] segments toward vs[c] for each of k families, then `outliers`
 * segments of random directions (truth -1), shuffled; returns the count */
static inline size_t t_families(double *seg, int *truth, const p2_vec3 *vs, const size_t *per,
                                int k, size_t outliers, double w, double h, double sigma, t_rng *r)
{
    size_t n = 0;
    for (int c = 0; c < k; c++)
        for (size_t i = 0; i < per[c]; i++, n++) {
            t_segments_to(seg + 4 * n, 1, &vs[c], w, h, sigma, r);
            truth[n] = c;
        }
    for (size_t i = 0; i < outliers; i++, n++) {
        const double m[2] = {t_uniform(r, 0.1 * w, 0.9 * w), t_uniform(r, 0.1 * h, 0.9 * h)};
        t_segment(seg + 4 * n, m, t_uniform(r, 5, 25), NULL, sigma, r);
        truth[n] = -1;
    }
    for (size_t i = n - 1; i > 0; i--) {
        size_t j = (size_t)(t_next(r) % (i + 1));
        for (int e = 0; e < 4; e++) {
            double x = seg[4 * i + e];
            seg[4 * i + e] = seg[4 * j + e];
            seg[4 * j + e] = x;
        }
        int t = truth[i];
        truth[i] = truth[j];
        truth[j] = t;
    }
    return n;
}

/* the angle (radians) between the rays of two vanishing points of a w x h
 * photo for a camera of focal length w at its centre */
static inline double t_vp_angle(const p2_vec3 *a, const p2_vec3 *b, double w, double h)
{
    double x[3], y[3];
    const double *v[2] = {a->v, b->v};
    double *o[2] = {x, y};
    for (int k = 0; k < 2; k++) {
        double r[3] = {(v[k][0] - 0.5 * (w - 1) * v[k][2]) / w, (v[k][1] - 0.5 * (h - 1) * v[k][2]) / w,
                       v[k][2]};
        t_unit(o[k], r);
    }
    double c = fabs(x[0] * y[0] + x[1] * y[1] + x[2] * y[2]);
    return acos(c > 1 ? 1 : c);
}

/* ---- a pinhole camera looking at a frontal texture -------------------- */

/*
 * hp = K [e1 e2 c - xc e1 - yc e2]: the photo of a texture of tw x th
 * (pixel units on the plane, x right, y down) by a camera of focal length
 * f at the centre of a w x h photo, the plane's normal tilted by `tilt`
 * (radians) from the optical axis toward the azimuth phi, the texture
 * rolled by `roll` in its plane, its centre on the axis at a distance
 * that makes it about `fill` of the photo's width.
 */
static inline void t_camera_view(p2_mat3 *hp, double f, double tilt, double phi, double roll,
                                 double w, double h, double tw, double th, double fill)
{
    double m[3] = {sin(tilt) * cos(phi), sin(tilt) * sin(phi), cos(tilt)};
    double e1[3] = {1, 0, 0}, e2[3];
    double k = m[0];
    for (int j = 0; j < 3; j++)
        e1[j] -= k * m[j];
    t_unit(e1, e1);
    e2[0] = m[1] * e1[2] - m[2] * e1[1];
    e2[1] = m[2] * e1[0] - m[0] * e1[2];
    e2[2] = m[0] * e1[1] - m[1] * e1[0];
    double c = cos(roll), s = sin(roll), a[3], b[3];
    for (int j = 0; j < 3; j++) {
        a[j] = c * e1[j] + s * e2[j];
        b[j] = -s * e1[j] + c * e2[j];
    }
    double d = f * tw / (fill * w);
    double t[3];
    for (int j = 0; j < 3; j++)
        t[j] = (j == 2 ? d : 0.0) - 0.5 * tw * a[j] - 0.5 * th * b[j];
    const double px = 0.5 * (w - 1), py = 0.5 * (h - 1);
    const double kk[3][3] = {{f, 0, px}, {0, f, py}, {0, 0, 1}};
    const double *col[3] = {a, b, t};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            hp->m[i][j] = kk[i][0] * col[j][0] + kk[i][1] * col[j][1] + kk[i][2] * col[j][2];
}

static inline void t_map(double out[2], const p2_mat3 *hm, double x, double y)
{
    double u = hm->m[0][0] * x + hm->m[0][1] * y + hm->m[0][2];
    double v = hm->m[1][0] * x + hm->m[1][1] * y + hm->m[1][2];
    double q = hm->m[2][0] * x + hm->m[2][1] * y + hm->m[2][2];
    out[0] = u / q;
    out[1] = v / q;
}

/*
 * How far m (texture -> output) is from a similarity that keeps the
 * texture's orientation, on the texture's tw x th rectangle: *angle the
 * largest |90 - angle| (degrees) at its four corners, *aspect
 * |(mapped width / mapped height) / (tw / th) - 1| (mean opposite sides);
 * returns 1 when the texture's down maps to the output's down (within
 * 10 degrees) and no mirror, else 0.
 */
static inline int t_similarity_error(double *angle, double *aspect, const p2_mat3 *m, double tw,
                                     double th)
{
    double c[4][2];
    t_map(c[0], m, 0, 0);
    t_map(c[1], m, tw, 0);
    t_map(c[2], m, tw, th);
    t_map(c[3], m, 0, th);
    double worst = 0;
    for (int k = 0; k < 4; k++) {
        const double *p = c[(k + 3) % 4], *q = c[k], *r = c[(k + 1) % 4];
        double ux = p[0] - q[0], uy = p[1] - q[1], vx = r[0] - q[0], vy = r[1] - q[1];
        double a = acos((ux * vx + uy * vy) / (hypot(ux, uy) * hypot(vx, vy))) * 57.29577951308232;
        worst = fmax(worst, fabs(90 - a));
    }
    *angle = worst;
    double mw = 0.5 * (hypot(c[1][0] - c[0][0], c[1][1] - c[0][1]) + hypot(c[2][0] - c[3][0], c[2][1] - c[3][1]));
    double mh = 0.5 * (hypot(c[3][0] - c[0][0], c[3][1] - c[0][1]) + hypot(c[2][0] - c[1][0], c[2][1] - c[1][1]));
    *aspect = fabs((mw / mh) / (tw / th) - 1);
    /* down: from corner 0 to corner 3; right: from 0 to 1 */
    double dx = c[3][0] - c[0][0], dy = c[3][1] - c[0][1], rx = c[1][0] - c[0][0], ry = c[1][1] - c[0][1];
    int down = dy > 0 && fabs(dx) < 0.18 * dy;
    int nomirror = rx * dy - ry * dx > 0;
    return down && nomirror;
}

#endif
