/*
 * camera_pose.c — the pose of a plane from its homography (HZ §8.8.1:
 * H ~ K [r1 r2 t]), and its maximum-likelihood refinement on the points:
 * the reprojection error over the pose, through the one LM iteration
 * (lm.h).  With it, the pieces every camera_*.c shares: K's check and
 * inverse, the rotation update, the normal equations of one view.
 */
#include <string.h>

#include "internal.h"
#include "camera.h"
#include "svd.h"

int p2__k_check(p2_mat3 *kn, const p2_mat3 *k)
{
    P2_REQUIRE_FINITE(&k->m[0][0], 9);
    const double w = k->m[2][2];
    P2_REQUIRE(k->m[1][0] == 0.0 && k->m[2][0] == 0.0 && k->m[2][1] == 0.0 && w != 0.0);
    p2_mat3 out;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            out.m[i][j] = k->m[i][j] / w;
    out.m[2][2] = 1.0;
    P2_REQUIRE(out.m[0][0] > 0.0 && out.m[1][1] > 0.0);
    P2_REQUIRE(p2__all_finite(&out.m[0][0], 9));
    *kn = out;
    return P2_OK;
}

void p2__k_inverse(p2_mat3 *ki, const p2_mat3 *kn)
{
    const double fx = kn->m[0][0], s = kn->m[0][1], cx = kn->m[0][2];
    const double fy = kn->m[1][1], cy = kn->m[1][2];
    /* [fx s cx; 0 fy cy; 0 0 1]^-1, row by row from the bottom */
    const double a = 1.0 / fx, b = 1.0 / fy;
    p2_mat3 out = {{{a, -s * a * b, (s * cy * b - cx) * a}, {0.0, b, -cy * b}, {0.0, 0.0, 1.0}}};
    *ki = out;
}

void p2__mul33(p2_mat3 *out, const p2_mat3 *a, const p2_mat3 *b)
{
    p2__mul3(&out->m[0][0], &a->m[0][0], &b->m[0][0]);
}

void p2__rotate_left(p2_mat3 *r, const double w[3])
{
    double th2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2], th = sqrt(th2);
    /* sin(th)/th and (1 - cos(th))/th^2, their series below 1e-4 */
    double a = th < 1e-4 ? 1.0 - th2 / 6.0 : sin(th) / th;
    double b = th < 1e-4 ? 0.5 - th2 / 24.0 : (1.0 - cos(th)) / th2;
    p2_mat3 wx = {{{0.0, -w[2], w[1]}, {w[2], 0.0, -w[0]}, {-w[1], w[0], 0.0}}}, wx2, e, out;
    p2__mul33(&wx2, &wx, &wx);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            e.m[i][j] = (i == j) + a * wx.m[i][j] + b * wx2.m[i][j];
    p2__mul33(&out, &e, r);
    *r = out;
}

int p2__pose_from_m(p2_mat3 *r, double t[3], const p2_mat3 *m, size_t n, const double *plane_xy,
                    double tol)
{
    p2_mat3 mn;
    if (p2__rescale(&mn, m) == 0.0)
        return P2_EDEGENERATE;
    double a[6], s[2], vt[4];
    for (int i = 0; i < 3; i++) {
        a[2 * i] = mn.m[i][0];
        a[2 * i + 1] = mn.m[i][1];
    }
    int rc = p2__svd(s, vt, 3, 2, a);
    if (rc != P2_OK)
        return rc;
    if (!(s[1] > tol * s[0]) || !(s[1] > 0.0))
        return P2_EDEGENERATE; /* the plane seen edge on */
    /* U V^T = A V S^-1 V^T: the polar factor of the 3 x 2 A */
    double q[6];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 2; j++) {
            double acc = 0.0;
            for (int k = 0; k < 2; k++) {
                double u = (a[2 * i] * vt[2 * k] + a[2 * i + 1] * vt[2 * k + 1]) / s[k];
                acc += u * vt[2 * k + j];
            }
            q[2 * i + j] = acc;
        }
    /* (s1 + s2) / (s1^2 + s2^2) without squaring s1 (which may underflow) */
    double ratio = s[1] / s[0], lambda = (1.0 + ratio) / (1.0 + ratio * ratio) / s[0];
    double c1[3] = {q[0], q[2], q[4]}, c2[3] = {q[1], q[3], q[5]}, c3[3];
    double tt[3] = {lambda * mn.m[0][2], lambda * mn.m[1][2], lambda * mn.m[2][2]};
    /* the sign: the points (or the plane's origin) in front */
    long front = 0;
    for (size_t i = 0; i < n; i++) {
        double z = c1[2] * plane_xy[2 * i] + c2[2] * plane_xy[2 * i + 1] + tt[2];
        front += (z > 0.0) - (z < 0.0);
    }
    if (front < 0 || (n == 0 && tt[2] < 0.0)) {
        p2__negate(c1, 3);
        p2__negate(c2, 3);
        p2__negate(tt, 3);
    }
    if (!p2__all_finite(tt, 3))
        return P2_ERANGE; /* a translation beyond the range of a double */
    p2__cross3(c3, c1, c2);
    for (int i = 0; i < 3; i++) {
        r->m[i][0] = c1[i];
        r->m[i][1] = c2[i];
        r->m[i][2] = c3[i];
        t[i] = tt[i];
    }
    return P2_OK;
}

int p2__view_sums_at(p2__view_sums *s, const p2_mat3 *k, const p2_mat3 *r, const double t[3],
                     size_t n, const double *plane_xy, const double *image_xy,
                     const p2__sim2 *tc, const int *kidx, int nk)
{
    const double fx = k->m[0][0], sk = k->m[0][1], cx = k->m[0][2];
    const double fy = k->m[1][1], cy = k->m[1][2];
    memset(s, 0, sizeof *s);
    for (size_t i = 0; i < n; i++) {
        const double X = plane_xy[2 * i], Y = plane_xy[2 * i + 1];
        double p[3], xc[3];
        for (int j = 0; j < 3; j++) {
            p[j] = r->m[j][0] * X + r->m[j][1] * Y;
            xc[j] = p[j] + t[j];
        }
        if (!(xc[2] > 0.0))
            return 0;
        const double ic = 1.0 / xc[2], x = xc[0] * ic, y = xc[1] * ic, r2 = x * x + y * y;
        const double e[2] = {fx * x + sk * y + cx - tc->s * (image_xy[2 * i] - tc->cx),
                             fy * y + cy - tc->s * (image_xy[2 * i + 1] - tc->cy)};
        /* d(u, v)/d Xc, then the pose's columns: dXc/dw = -[p]x, dXc/dt = I */
        const double g[2][3] = {{fx * ic, sk * ic, -(fx * x + sk * y) * ic},
                                {0.0, fy * ic, -fy * y * ic}};
        /* d(u, v) / d(fx, fy, cx, cy, s, k1) */
        const double dk[2][P2__K_ALL] = {{x, 0.0, 1.0, 0.0, y, r2 * (fx * x + sk * y)},
                                         {0.0, y, 0.0, 1.0, 0.0, r2 * fy * y}};
        s->cost += e[0] * e[0] + e[1] * e[1];
        for (int c = 0; c < 2; c++) {
            double jp[6], jk[P2__K_ALL];
            p2__cross3(jp, p, g[c]);
            memcpy(jp + 3, g[c], sizeof g[c]);
            for (int a = 0; a < 6; a++) {
                s->gp[a] += jp[a] * e[c];
                for (int b = a; b < 6; b++)
                    s->vv[6 * a + b] += jp[a] * jp[b];
            }
            for (int a = 0; a < nk; a++) {
                jk[a] = dk[c][kidx[a]];
                s->gk[a] += jk[a] * e[c];
                for (int b = 0; b < 6; b++)
                    s->wk[6 * a + b] += jk[a] * jp[b];
                for (int b = a; b < nk; b++)
                    s->uu[nk * a + b] += jk[a] * dk[c][kidx[b]];
            }
        }
    }
    p2__mirror_upper(s->vv, 6);
    if (nk > 0)
        p2__mirror_upper(s->uu, nk);
    return isfinite(s->cost);
}

#define DEFAULT_MAX_ITER 100
#define DEFAULT_FTOL 1e-10
#define DEFAULT_XTOL 1e-12

int p2__refine_control(p2__lm_control *c, const p2_refine_options *opt)
{
    p2__lm_control out = {DEFAULT_MAX_ITER, DEFAULT_FTOL, DEFAULT_XTOL, 1e-3, 1e-9};
    if (opt) {
        P2_REQUIRE(opt->size >= sizeof(p2_refine_options) && opt->max_iter >= 0);
        P2_REQUIRE_TOL(opt->ftol);
        P2_REQUIRE_TOL(opt->xtol);
        if (opt->max_iter > 0)
            out.max_iter = opt->max_iter;
        if (opt->ftol > 0)
            out.ftol = opt->ftol;
        if (opt->xtol > 0)
            out.xtol = opt->xtol;
    }
    *c = out;
    return P2_OK;
}

/* ---- the pose's refinement, a model of lm.h -------------------------- */

struct pose_lm {
    const p2_mat3 *k; /* conditioned */
    const p2__sim2 *tc;
    size_t n;
    const double *plane_xy, *image_xy;
    p2_mat3 r[2];
    double t[2][3];
    p2__view_sums sums[2];
    int cur; /* [cur] the current point, [!cur] the trial */
};

static int pose_system(void *ctx, double lambda, double *a, double *g, double *au, double *rhs)
{
    const struct pose_lm *s = ctx;
    (void)lambda, (void)au, (void)rhs;
    memcpy(a, s->sums[s->cur].vv, sizeof s->sums[0].vv);
    memcpy(g, s->sums[s->cur].gp, sizeof s->sums[0].gp);
    return 0;
}

static void pose_lift(void *ctx, p2__lm_step *st, const double *d, double lambda)
{
    struct pose_lm *s = ctx;
    const int c = s->cur;
    (void)lambda;
    s->r[!c] = s->r[c];
    p2__rotate_left(&s->r[!c], d);
    for (int i = 0; i < 3; i++)
        s->t[!c][i] = s->t[c][i] + d[3 + i];
    /* a rotation's scale is 1, the translation's its length */
    st->size2 = 1.0 + p2__dot3(s->t[c], s->t[c]);
}

static int pose_trial(void *ctx, double *cost)
{
    struct pose_lm *s = ctx;
    const int t = !s->cur;
    if (!p2__view_sums_at(&s->sums[t], s->k, &s->r[t], s->t[t], s->n, s->plane_xy, s->image_xy,
                          s->tc, NULL, 0))
        return 0;
    *cost = s->sums[t].cost;
    return 1;
}

static void pose_accept(void *ctx)
{
    struct pose_lm *s = ctx;
    s->cur = !s->cur;
}

/* the RMS in pixels of a conditioned cost over n points */
static double rms_px(double cost, size_t n, const p2__sim2 *tc)
{
    return sqrt(cost / (double)(2 * n)) / tc->s;
}

P2_API int p2_plane_pose(p2_mat3 *r, double t[3], p2_refine_info *info, const p2_mat3 *h,
                         const p2_mat3 *k, size_t n, const double *src, const double *dst,
                         const p2_refine_options *opt, double tol)
{
    const double *plane_xy = src, *image_xy = dst; /* the plane's points, their images */
    P2_REQUIRE(r && t && h && k);
    P2_REQUIRE(n == 0 || (n >= 3 && plane_xy && image_xy));
    P2_REQUIRE(!info || info->size >= sizeof(p2_refine_info));
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(&h->m[0][0], 9);
    P2_REQUIRE_FINITE(plane_xy, 2 * n);
    P2_REQUIRE_FINITE(image_xy, 2 * n);
    p2__lm_control ctl;
    p2_mat3 kn, ki, m, hn;
    int rc = p2__k_check(&kn, k);
    if (rc == P2_OK)
        rc = p2__refine_control(&ctl, opt);
    if (rc != P2_OK)
        return rc;
    if (p2__rescale(&hn, h) == 0.0)
        return P2_EDEGENERATE;
    p2__k_inverse(&ki, &kn);
    p2__mul33(&m, &ki, &hn);
    p2_mat3 r0;
    double t0[3];
    if ((rc = p2__pose_from_m(&r0, t0, &m, n, plane_xy, tol)) != P2_OK)
        return rc;
    p2_refine_info out = {sizeof out, 0, P2_STOP_NONE, 1, NAN, NAN};
    if (n > 0) {
        /* the image conditioned, K with it: the cost is then of O(1) at
         * every scale of the pixels */
        p2__sim2 tc;
        p2_mat3 tm, kc;
        if ((rc = p2__sim2_points(&tc, n, image_xy, NULL)) != P2_OK)
            return rc;
        p2__sim2_matrix(&tm, &tc);
        p2__mul33(&kc, &tm, &kn);
        struct pose_lm s;
        memset(&s, 0, sizeof s);
        s.k = &kc;
        s.tc = &tc;
        s.n = n;
        s.plane_xy = plane_xy;
        s.image_xy = image_xy;
        s.r[0] = r0;
        memcpy(s.t[0], t0, sizeof t0);
        if (!p2__view_sums_at(&s.sums[0], &kc, &r0, t0, n, plane_xy, image_xy, &tc, NULL, 0))
            return P2_EDEGENERATE; /* a point behind the camera under H's pose */
        const p2__lm_model model = {6, pose_system, pose_lift, pose_trial, pose_accept, &s};
        struct p2__lm_result res;
        p2__lm_run(&res, &model, &ctl, s.sums[0].cost);
        r0 = s.r[s.cur];
        memcpy(t0, s.t[s.cur], sizeof t0);
        out.iterations = res.iterations;
        out.stop = res.stop;
        out.converged = res.stop != P2_STOP_MAXITER;
        out.initial_rms = rms_px(res.cost0, n, &tc);
        out.final_rms = rms_px(res.cost, n, &tc);
    }
    *r = r0;
    memcpy(t, t0, sizeof t0);
    if (info) {
        size_t size = info->size;
        *info = out;
        info->size = size;
    }
    return P2_OK;
}
