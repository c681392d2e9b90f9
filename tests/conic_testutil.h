/* conic_testutil.h — constructions shared by the conic suites. */
#ifndef P2_CONIC_TESTUTIL_H
#define P2_CONIC_TESTUTIL_H

#include <string.h>

#include "testutil.h"

static inline p2_mat3 tc_scale(const p2_mat3 *a, double k)
{
    p2_mat3 b = *a;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            b.m[i][j] *= k;
    return b;
}

static inline p2_mat3 tc_add(const p2_mat3 *a, const p2_mat3 *b, double k)
{
    p2_mat3 c = *a;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c.m[i][j] += k * b->m[i][j];
    return c;
}

/* x^T C x / (|C|_F |x|^2): the relative residual of a point on a conic */
static inline double tc_residual(const p2_mat3 *c, const p2_vec3 *x)
{
    double s = 0, nx = 0;
    for (int i = 0; i < 3; i++) {
        nx += x->v[i] * x->v[i];
        for (int j = 0; j < 3; j++)
            s += x->v[i] * c->m[i][j] * x->v[j];
    }
    return fabs(s) / (t_norm_mat3(c) * nx);
}

/* a random ellipse: centre in [-2, 2]^2, semi-axes in [0.5, 2], any angle */
static inline p2_mat3 tc_ellipse(t_rng *r, double params[5])
{
    double p[5] = {t_uniform(r, -2, 2), t_uniform(r, -2, 2), t_uniform(r, 0.5, 2),
                   t_uniform(r, 0.5, 2), t_uniform(r, -1.5, 1.5)};
    p2_mat3 c;
    CU_ASSERT_FATAL(p2_conic_from_axes(&c, P2_CONIC_ELLIPSE, p) == P2_OK);
    if (params)
        memcpy(params, p, sizeof p);
    return c;
}

/* the point at parameter t of the ellipse or hyperbola of params */
static inline p2_vec3 tc_on_axes(const double p[5], double t, int hyperbola)
{
    double u = hyperbola ? p[2] * cosh(t) : p[2] * cos(t);
    double v = hyperbola ? p[3] * sinh(t) : p[3] * sin(t);
    double cs = cos(p[4]), sn = sin(p[4]);
    p2_vec3 x = {{p[0] + cs * u - sn * v, p[1] + sn * u + cs * v, 1.0}};
    return x;
}

/* a random symmetric matrix well away from singular: |eigenvalues| in
 * [0.5, 1.5] with mixed signs (a real conic) */
static inline p2_mat3 tc_real_conic(t_rng *r)
{
    p2_mat3 q = t_homography(r), c;
    double d[3] = {t_uniform(r, 0.5, 1.5), t_uniform(r, 0.5, 1.5), -t_uniform(r, 0.5, 1.5)};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s = 0;
            for (int k = 0; k < 3; k++)
                s += q.m[k][i] * d[k] * q.m[k][j];
            c.m[i][j] = s;
        }
    return c;
}

static inline double tc_dot(const p2_vec3 *a, const p2_vec3 *b)
{
    return a->v[0] * b->v[0] + a->v[1] * b->v[1] + a->v[2] * b->v[2];
}

static inline double tc_norm(const p2_vec3 *a) { return sqrt(tc_dot(a, a)); }

/* random similarities (the frame-invariance tests) */
/* x = s R(th) u + t */
typedef struct {
    double s, th, t[2];
    double rho; /* |t| / (s * size): the translation in sizes of the conic */
} sim;

static inline sim random_sim(t_rng *r, double max_log_rho)
{
    sim g;
    g.s = pow(10.0, t_uniform(r, -100, 100));
    g.th = t_uniform(r, -3.14159265358979323846, 3.14159265358979323846);
    g.rho = pow(10.0, t_uniform(r, 0, max_log_rho));
    double a = t_uniform(r, -3.14159265358979323846, 3.14159265358979323846);
    g.t[0] = g.s * g.rho * cos(a);
    g.t[1] = g.s * g.rho * sin(a);
    return g;
}

static inline void sim_point(double out[2], const sim *g, const double u[2])
{
    double c = cos(g->th), s = sin(g->th);
    out[0] = g->s * (c * u[0] - s * u[1]) + g->t[0];
    out[1] = g->s * (s * u[0] + c * u[1]) + g->t[1];
}

/* ellipse or hyperbola parameters moved by g */
static inline void sim_params(double out[5], const sim *g, const double p[5])
{
    sim_point(out, g, p);
    out[2] = g->s * p[2];
    out[3] = g->s * p[3];
    out[4] = remainder(p[4] + g->th, 3.14159265358979323846);
}

/* the line through u with direction angle phi, moved by g: (n, -n.x) */
static inline p2_vec3 sim_line(const sim *g, const double u[2], double phi)
{
    double x[2];
    sim_point(x, g, u);
    double a = phi + g->th, n[2] = {-sin(a), cos(a)};
    p2_vec3 l = {{n[0], n[1], -(n[0] * x[0] + n[1] * x[1])}};
    return l;
}

#endif
