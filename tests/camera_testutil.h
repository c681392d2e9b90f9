/* camera_testutil.h — seeded synthetic cameras and scenes of a plane. */
#ifndef P2_CAMERA_TESTUTIL_H
#define P2_CAMERA_TESTUTIL_H

#include <string.h>

#include "testutil.h"

static inline p2_mat3 c_mul(const p2_mat3 *a, const p2_mat3 *b)
{
    p2_mat3 c;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c.m[i][j] = a->m[i][0] * b->m[0][j] + a->m[i][1] * b->m[1][j] + a->m[i][2] * b->m[2][j];
    return c;
}

static inline void c_apply(double out[3], const p2_mat3 *a, const double x[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a->m[i][0] * x[0] + a->m[i][1] * x[1] + a->m[i][2] * x[2];
}

/* the rotation of angle th about the unit axis u (Rodrigues) */
static inline p2_mat3 c_axis_angle(const double u[3], double th)
{
    double c = cos(th), s = sin(th), v = 1 - c;
    p2_mat3 r = {{{c + u[0] * u[0] * v, u[0] * u[1] * v - u[2] * s, u[0] * u[2] * v + u[1] * s},
                  {u[1] * u[0] * v + u[2] * s, c + u[1] * u[1] * v, u[1] * u[2] * v - u[0] * s},
                  {u[2] * u[0] * v - u[1] * s, u[2] * u[1] * v + u[0] * s, c + u[2] * u[2] * v}}};
    return r;
}

static inline void c_unit(double u[3])
{
    double n = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (int i = 0; i < 3; i++)
        u[i] /= n;
}

/* a random rotation of angle in [0, max_angle] */
static inline p2_mat3 c_rotation(t_rng *r, double max_angle)
{
    double u[3] = {t_normal(r), t_normal(r), t_normal(r)};
    c_unit(u);
    return c_axis_angle(u, t_uniform(r, 0, max_angle));
}

static inline p2_mat3 c_k(double fx, double fy, double cx, double cy, double s)
{
    p2_mat3 k = {{{fx, s, cx}, {0, fy, cy}, {0, 0, 1}}};
    return k;
}

static inline p2_mat3 c_kinv(const p2_mat3 *k)
{
    return t_inverse(k);
}

/* H = K2 (R + t n^T) K^-1 */
static inline p2_mat3 c_motion_h(const p2_mat3 *k, const p2_mat3 *k2, const p2_mat3 *r,
                                 const double t[3], const double n[3])
{
    p2_mat3 e = *r, ki = c_kinv(k);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            e.m[i][j] += t[i] * n[j];
    p2_mat3 a = c_mul(&e, &ki);
    return c_mul(k2, &a);
}

/* H = K [r1 r2 t] */
static inline p2_mat3 c_plane_h(const p2_mat3 *k, const p2_mat3 *r, const double t[3])
{
    p2_mat3 a = {{{r->m[0][0], r->m[0][1], t[0]}, {r->m[1][0], r->m[1][1], t[1]},
                  {r->m[2][0], r->m[2][1], t[2]}}};
    return c_mul(k, &a);
}

/* the image of the plane point (X, Y) under K [R t] */
static inline void c_project(double out[2], const p2_mat3 *k, const p2_mat3 *r, const double t[3],
                             double X, double Y)
{
    double xc[3], x[3];
    for (int i = 0; i < 3; i++)
        xc[i] = r->m[i][0] * X + r->m[i][1] * Y + t[i];
    c_apply(x, k, xc);
    out[0] = x[0] / x[2];
    out[1] = x[1] / x[2];
}

static inline double c_maxdiff(const double *a, const double *b, int n)
{
    double d = 0;
    for (int i = 0; i < n; i++)
        d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

/* the angle between two rotations, radians */
static inline double c_rot_angle(const p2_mat3 *a, const p2_mat3 *b)
{
    double tr = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            tr += a->m[i][j] * b->m[i][j];
    double c = fmin(1.0, fmax(-1.0, (tr - 1) / 2));
    return acos(c);
}

static inline void c_scale(p2_mat3 *h, double f)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            h->m[i][j] *= f;
}

#endif
