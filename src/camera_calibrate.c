/*
 * camera_calibrate.c — K from m views of a plane (HZ §8.8.1; Zhang 2000).
 *
 * Each plane-to-image homography H = K [r1 r2 t] gives two linear
 * constraints on the image of the absolute conic w = K^-T K^-1, as r1, r2
 * are orthonormal:  h1^T w h2 = 0  and  h1^T w h1 - h2^T w h2 = 0  (HZ
 * §8.8.1), linear in w's entries (w11, w12, w22, w13, w23, w33); zero
 * skew, the default, drops w12, a known principal point (moved to the
 * origin) w13 and w23.  The 2m rows go through the DLT driver
 * (estimate_dlt.h) in a conditioned image frame; K is then w's inverse
 * Cholesky factor, the poses those of camera_pose.c.  Given the points,
 * K and the poses are refined together on the reprojection error (the ML
 * estimate without distortion, HZ §7.2 with Zhang's parametrisation) by
 * the one LM iteration, the poses eliminated view by view (a Schur
 * complement), and the residuals are tested for an uncorrected radial
 * distortion.
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "camera.h"
#include "estimate_dlt.h"
#include "dense.h"
#include "svd.h"

#define DEFAULT_DISTORTION_Z 10.0

/* the run: the DLT's data first, so that a row function reaches the rest */
struct calib_dlt {
    p2__dlt d;
    p2__sim2 t;      /* the image conditioning */
    int use[6];      /* w's entries in the system */
    int cols;
};

static int calib_condition(p2__sim2 *t, const p2__dlt *d, int side)
{
    const struct calib_dlt *c = (const struct calib_dlt *)d;
    p2__sim2 id = {0.0, 0.0, 1.0};
    *t = side ? id : c->t;
    return P2_OK;
}

/* T H with its first two columns scaled to unit Frobenius norm (every view
 * weighs alike, at any scale of H) */
static int conditioned_h(double hc[3][3], const double *h, const p2__sim2 *t)
{
    double a[9];
    for (int j = 0; j < 3; j++) {
        a[j] = t->s * (h[j] - t->cx * h[6 + j]);
        a[3 + j] = t->s * (h[3 + j] - t->cy * h[6 + j]);
        a[6 + j] = h[6 + j];
    }
    double c12[6] = {a[0], a[3], a[6], a[1], a[4], a[7]};
    double big = p2__maxabs(a, 9);
    if (!(big > 0.0) || !isfinite(big))
        return 0;
    for (int i = 0; i < 9; i++)
        a[i] /= big;
    double nrm = p2__norm(c12, 6) / big;
    if (!(nrm > 0.0))
        return 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            hc[i][j] = a[3 * i + j] / (j < 2 ? nrm : 1.0);
    return 1;
}

/* Zhang's v_ij: h_i^T w h_j = v_ij . (w11, w12, w22, w13, w23, w33) */
static void vij(double v[6], double hc[3][3], int i, int j)
{
    const double a1 = hc[0][i], a2 = hc[1][i], a3 = hc[2][i];
    const double b1 = hc[0][j], b2 = hc[1][j], b3 = hc[2][j];
    v[0] = a1 * b1;
    v[1] = a1 * b2 + a2 * b1;
    v[2] = a2 * b2;
    v[3] = a1 * b3 + a3 * b1;
    v[4] = a2 * b3 + a3 * b2;
    v[5] = a3 * b3;
}

static int calib_rows(p2__qr *q, const p2__dlt *d, size_t lo, size_t hi)
{
    const struct calib_dlt *c = (const struct calib_dlt *)d;
    for (size_t k = lo; k < hi; k++) {
        size_t i = p2__sel_at(&d->sel, k);
        double hc[3][3], v12[6], v11[6], v22[6], row[2][6];
        if (!conditioned_h(hc, d->src + 9 * i, &d->ts))
            return P2_EDEGENERATE;
        vij(v12, hc, 0, 1);
        vij(v11, hc, 0, 0);
        vij(v22, hc, 1, 1);
        for (int a = 0, p = 0; a < 6; a++)
            if (c->use[a]) {
                row[0][p] = v12[a];
                row[1][p] = v11[a] - v22[a];
                p++;
            }
        p2__qr_add(q, row[0]);
        p2__qr_add(q, row[1]);
    }
    return P2_OK;
}

/* K (conditioned) from w = K^-T K^-1 up to a factor (Zhang 2000, App. B) */
static int k_from_w(p2_mat3 *k, const double w[6])
{
    double s = w[0] < 0.0 ? -1.0 : 1.0;
    double b11 = s * w[0], b12 = s * w[1], b22 = s * w[2], b13 = s * w[3], b23 = s * w[4],
           b33 = s * w[5];
    double den = b11 * b22 - b12 * b12;
    if (!(b11 > 0.0) || !(den > 0.0))
        return P2_EDEGENERATE; /* w not positive definite */
    double v0 = (b12 * b13 - b11 * b23) / den;
    double lambda = b33 - (b13 * b13 + v0 * (b12 * b13 - b11 * b23)) / b11;
    if (!(lambda > 0.0))
        return P2_EDEGENERATE;
    double alpha = sqrt(lambda / b11), beta = sqrt(lambda * b11 / den);
    double gamma = -b12 * alpha * alpha * beta / lambda;
    double u0 = gamma * v0 / beta - b13 * alpha * alpha / lambda;
    p2_mat3 out = {{{alpha, gamma, u0}, {0.0, beta, v0}, {0.0, 0.0, 1.0}}};
    if (!p2__all_finite(&out.m[0][0], 9))
        return P2_EDEGENERATE;
    *k = out;
    return P2_OK;
}

/* ---- the refinement: K and the m poses, the poses eliminated -------- */

struct calib_lm {
    size_t m, n;
    const double *plane_xy, *image_xy;
    const p2__sim2 *tc;
    const int *kidx;
    int nk, bad;
    p2_mat3 k[2], *r[2];
    double *t[2];
    p2__view_sums *sums[2];
    double *vd, *dv, *y; /* per view: the damped V (36), its D (6), Vd^-1 [W^T gp] (6 (nk+1)) */
    int cur;
};

static double *k_param(p2_mat3 *k, int p)
{
    switch (p) {
    case P2__K_FX: return &k->m[0][0];
    case P2__K_FY: return &k->m[1][1];
    case P2__K_CX: return &k->m[0][2];
    case P2__K_CY: return &k->m[1][2];
    default: return &k->m[0][1];
    }
}

/* the totals of the views' sums: cost, U, gk */
static double totals(double *uu, double *gk, const p2__view_sums *s, size_t m, int nk)
{
    double cost = 0.0;
    memset(uu, 0, sizeof(double) * (size_t)(nk * nk));
    memset(gk, 0, sizeof(double) * (size_t)nk);
    for (size_t j = 0; j < m; j++) {
        cost += s[j].cost;
        for (int a = 0; a < nk * nk; a++)
            uu[a] += s[j].uu[a];
        for (int a = 0; a < nk; a++)
            gk[a] += s[j].gk[a];
    }
    return cost;
}

/* Vd^-1 [W^T | gp] of view j into y (nk + 1 columns of 6) at damping lambda */
static int eliminate(double *y, double *vd, double *dv, const p2__view_sums *s, int nk,
                     double lambda)
{
    memcpy(vd, s->vv, sizeof s->vv);
    double big = p2__max_diag(vd, 6);
    for (int i = 0; i < 6; i++) {
        dv[i] = fmax(vd[7 * i], 1e-9 * big);
        vd[7 * i] += lambda * dv[i];
    }
    for (int a = 0; a < nk; a++)
        if (!p2__spd_solve(y + 6 * a, vd, s->wk + 6 * a, 6))
            return 0;
    return p2__spd_solve(y + 6 * nk, vd, s->gp, 6);
}

/* the reduced system S = U - sum W Vd^-1 W^T, rhs = -gk + sum W Vd^-1 gp */
static int calib_system(void *ctx, double lambda, double *a, double *g, double *au, double *rhs)
{
    struct calib_lm *c = ctx;
    const int nk = c->nk, w = 6 * (nk + 1);
    const p2__view_sums *s = c->sums[c->cur];
    totals(au, g, s, c->m, nk);
    memcpy(a, au, sizeof(double) * (size_t)(nk * nk));
    for (int i = 0; i < nk; i++)
        rhs[i] = -g[i];
    c->bad = 0;
    for (size_t j = 0; j < c->m; j++) {
        double *y = c->y + w * j;
        if (!eliminate(y, c->vd + 36 * j, c->dv + 6 * j, &s[j], nk, lambda)) {
            c->bad = 1;
            continue;
        }
        for (int p = 0; p < nk; p++) {
            const double *wp = s[j].wk + 6 * p;
            for (int q = 0; q < nk; q++)
                a[nk * p + q] -= p2__dot3(wp, y + 6 * q) + p2__dot3(wp + 3, y + 6 * q + 3);
            rhs[p] += p2__dot3(wp, y + 6 * nk) + p2__dot3(wp + 3, y + 6 * nk + 3);
        }
    }
    p2__symmetrize(a, nk);
    return 1;
}

/* the trial: K + dK, and each pose's step dp = -Vd^-1 (gp + W^T dK) */
static void calib_lift(void *ctx, p2__lm_step *st, const double *d, double lambda)
{
    struct calib_lm *c = ctx;
    const int nk = c->nk, w = 6 * (nk + 1), cur = c->cur;
    (void)lambda;
    c->k[!cur] = c->k[cur];
    st->size2 = 0.0;
    for (int a = 0; a < nk; a++) {
        double *p = k_param(&c->k[!cur], c->kidx[a]);
        st->size2 += *p * *p;
        *p += d[a];
    }
    for (size_t j = 0; j < c->m; j++) {
        const double *y = c->y + w * j, *dv = c->dv + 6 * j, *gp = c->sums[cur][j].gp;
        double dp[6];
        for (int i = 0; i < 6; i++) {
            dp[i] = -y[6 * nk + i];
            for (int a = 0; a < nk; a++)
                dp[i] -= y[6 * a + i] * d[a];
            st->step2 += dp[i] * dp[i];
            st->wstep2 += dv[i] * dp[i] * dp[i];
            st->dot_g += dp[i] * gp[i];
        }
        c->r[!cur][j] = c->r[cur][j];
        p2__rotate_left(&c->r[!cur][j], dp);
        for (int i = 0; i < 3; i++)
            c->t[!cur][3 * j + i] = c->t[cur][3 * j + i] + dp[3 + i];
        st->size2 += 1.0 + p2__dot3(c->t[cur] + 3 * j, c->t[cur] + 3 * j);
    }
}

static int sums_at(struct calib_lm *c, int b, double *cost)
{
    double acc = 0.0;
    for (size_t j = 0; j < c->m; j++) {
        if (!p2__view_sums_at(&c->sums[b][j], &c->k[b], &c->r[b][j], c->t[b] + 3 * j, c->n,
                              c->plane_xy, c->image_xy + 2 * c->n * j, c->tc, c->kidx, c->nk))
            return 0;
        acc += c->sums[b][j].cost;
    }
    *cost = acc;
    return isfinite(acc);
}

static int calib_trial(void *ctx, double *cost)
{
    struct calib_lm *c = ctx;
    return !c->bad && sums_at(c, !c->cur, cost);
}

static void calib_accept(void *ctx)
{
    struct calib_lm *c = ctx;
    c->cur = !c->cur;
}

/*
 * The radial term's z-score at the minimum: the decrease of the cost that
 * one Gauss-Newton step in (K, k1, the poses) predicts, g^T S^-1 g with
 * S, g the system reduced to the intrinsics (k1 among them), in units of
 * the noise variance the residuals estimate, cost / (2 m n - unknowns).
 * Without distortion it is the root of a chi-square of one degree of
 * freedom: of order 1.
 */
static double distortion_z(struct calib_lm *c, double cost)
{
    int kidx[6], nk = c->nk + 1;
    memcpy(kidx, c->kidx, sizeof(int) * (size_t)c->nk);
    kidx[c->nk] = P2__K_K1;
    double dof = (double)(2 * c->m * c->n) - (double)c->nk - 6.0 * (double)c->m;
    if (!(dof > 0.0) || cost == 0.0)
        return 0.0;
    double s[36], g[6], x[6], y[42], vd[36], dv[6];
    memset(s, 0, sizeof s);
    memset(g, 0, sizeof g);
    for (size_t j = 0; j < c->m; j++) {
        p2__view_sums v;
        if (!p2__view_sums_at(&v, &c->k[c->cur], &c->r[c->cur][j], c->t[c->cur] + 3 * j, c->n,
                              c->plane_xy, c->image_xy + 2 * c->n * j, c->tc, kidx, nk) ||
            !eliminate(y, vd, dv, &v, nk, 0.0))
            return NAN;
        for (int p = 0; p < nk; p++) {
            const double *wp = v.wk + 6 * p;
            g[p] += v.gk[p] - p2__dot3(wp, y + 6 * nk) - p2__dot3(wp + 3, y + 6 * nk + 3);
            for (int q = 0; q < nk; q++)
                s[nk * p + q] += v.uu[nk * p + q] - p2__dot3(wp, y + 6 * q) -
                                 p2__dot3(wp + 3, y + 6 * q + 3);
        }
    }
    p2__symmetrize(s, nk);
    if (!p2__spd_solve(x, s, g, nk))
        return NAN;
    double drop = 0.0;
    for (int p = 0; p < nk; p++)
        drop += g[p] * x[p];
    return sqrt(fmax(drop, 0.0) / (cost / dof));
}

/* ---- the entry point ------------------------------------------------ */

#define CALIB_FLAGS (P2_CALIB_SKEW | P2_CALIB_FIX_PRINCIPAL_POINT)

struct calib_args {
    unsigned flags;
    double pp[2], z;
    p2__lm_control ctl;
};

static int calib_args_of(struct calib_args *a, const p2_calib_options *opt)
{
    a->flags = 0;
    a->pp[0] = a->pp[1] = 0.0;
    a->z = DEFAULT_DISTORTION_Z;
    p2_refine_options ro = {sizeof ro, 0, 0.0, 0.0};
    if (opt) {
        P2_REQUIRE(opt->size >= sizeof(p2_calib_options));
        P2_REQUIRE((opt->flags & ~(unsigned)CALIB_FLAGS) == 0);
        P2_REQUIRE_FINITE(opt->principal_point, 2);
        P2_REQUIRE(isfinite(opt->distortion_z));
        a->flags = opt->flags;
        memcpy(a->pp, opt->principal_point, sizeof a->pp);
        if (opt->distortion_z != 0.0)
            a->z = opt->distortion_z;
        ro.max_iter = opt->max_iter;
        ro.ftol = opt->ftol;
        ro.xtol = opt->xtol;
    }
    return p2__refine_control(&a->ctl, &ro);
}

/* the conditioning of the image: the points, or else the images of the
 * plane's unit square (ideal ones left out); its centre at a known
 * principal point */
static int image_frame(p2__sim2 *t, size_t m, const p2_mat3 *hs, size_t n,
                       const double *image_xy, const struct calib_args *a)
{
    int rc;
    if (n > 0)
        rc = p2__sim2_points(t, m * n, image_xy, NULL);
    else {
        double *x = malloc(sizeof(double) * 12 * m);
        if (!x)
            return P2_ENOMEM;
        for (size_t j = 0; j < m; j++) {
            const double *h = &hs[j].m[0][0];
            double big = p2__max_abs9(&hs[j]);
            for (int c = 0; c < 4; c++)
                for (int i = 0; i < 3; i++)
                    x[12 * j + 3 * c + i] =
                        (h[3 * i + 2] + (c & 1 ? h[3 * i] : 0.0) + (c & 2 ? h[3 * i + 1] : 0.0)) /
                        (big > 0.0 ? big : 1.0);
        }
        rc = p2__sim2_homogeneous(t, 4 * m, x, P2_TOL_DEFAULT);
        free(x);
    }
    if (rc == P2_OK && (a->flags & P2_CALIB_FIX_PRINCIPAL_POINT)) {
        t->cx = a->pp[0];
        t->cy = a->pp[1];
    }
    return rc;
}

P2_API int p2_calibrate_from_homographies(p2_mat3 *kmat, p2_mat3 *rotations,
                                          p2_vec3 *translations, p2_calib_info *info, size_t k,
                                          const p2_mat3 *hs, size_t n, const double *plane,
                                          const double *image, const p2_calib_options *opt,
                                          double tol)
{
    /* k views of n plane points, seen at image (view j's at image + 2 n j) */
    const size_t m = k;
    const double *plane_xy = plane, *image_xy = image;
    P2_REQUIRE(kmat && hs);
    P2_REQUIRE(n == 0 || (n >= 4 && plane_xy && image_xy));
    P2_REQUIRE(!info || info->size >= sizeof(p2_calib_info));
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE(m >= 1 && m <= ((size_t)-1) / (64 * sizeof(double) * (n > 0 ? n : 1)));
    struct calib_args a;
    int rc = calib_args_of(&a, opt);
    if (rc != P2_OK)
        return rc;
    /* the unknowns of w and the intrinsics refined */
    struct calib_dlt c;
    int use[6] = {1, (a.flags & P2_CALIB_SKEW) != 0, 1, !(a.flags & P2_CALIB_FIX_PRINCIPAL_POINT),
                  !(a.flags & P2_CALIB_FIX_PRINCIPAL_POINT), 1};
    memcpy(c.use, use, sizeof use);
    c.cols = use[0] + use[1] + use[2] + use[3] + use[4] + use[5];
    /* 2 rows a view, cols - 1 degrees of freedom */
    P2_REQUIRE(2 * m >= (size_t)(c.cols - 1));
    P2_REQUIRE_FINITE(&hs[0].m[0][0], 9 * m);
    P2_REQUIRE_FINITE(plane_xy, 2 * n);
    P2_REQUIRE_FINITE(image_xy, 2 * n * m);
    if ((rc = image_frame(&c.t, m, hs, n, image_xy, &a)) != P2_OK)
        return rc;
    c.d = p2__dlt_all(m, &hs[0].m[0][0], &hs[0].m[0][0], NULL);
    c.d.checked = 1;
    const p2__dlt_model model = {9, 0, c.cols, calib_condition, calib_rows, NULL};
    double v[6], sv[6];
    if ((rc = p2__dlt_solve(v, sv, &c.d, &model, 0.0)) != P2_OK)
        return rc;
    /* a pencil of conics: the views do not constrain w enough (parallel
     * planes, rotations about the optical axis, too few views) */
    if (!(sv[0] > 0.0) || !(sv[c.cols - 2] > tol * sv[0]))
        return P2_EDEGENERATE;
    double w[6];
    for (int i = 0, p = 0; i < 6; i++)
        w[i] = use[i] ? v[p++] : 0.0;
    p2_mat3 kc;
    if ((rc = k_from_w(&kc, w)) != P2_OK)
        return rc;
    /* the poses, then the refinement (conditioned frame: K^-1 H = Kc^-1 T H) */
    size_t bytes = m * (2 * sizeof(p2_mat3) + 6 * sizeof(double) + 2 * sizeof(p2__view_sums) +
                        (36 + 6 + 42) * sizeof(double));
    char *buf = malloc(bytes);
    if (!buf)
        return P2_ENOMEM;
    struct calib_lm s;
    memset(&s, 0, sizeof s);
    s.r[0] = (p2_mat3 *)buf;
    s.r[1] = s.r[0] + m;
    s.sums[0] = (p2__view_sums *)(s.r[1] + m);
    s.sums[1] = s.sums[0] + m;
    s.t[0] = (double *)(s.sums[1] + m);
    s.t[1] = s.t[0] + 3 * m;
    s.vd = s.t[1] + 3 * m;
    s.dv = s.vd + 36 * m;
    s.y = s.dv + 6 * m;
    p2_mat3 kci, tm, mj, hc;
    p2__k_inverse(&kci, &kc);
    p2__sim2_matrix(&tm, &c.t);
    for (size_t j = 0; j < m && rc == P2_OK; j++) {
        p2__rescale(&hc, &hs[j]);
        p2__mul33(&mj, &tm, &hc);
        p2__mul33(&mj, &kci, &mj);
        rc = p2__pose_from_m(&s.r[0][j], s.t[0] + 3 * j, &mj, n, plane_xy, tol);
    }
    p2_calib_info out = {sizeof out, 0, 0.0, 0.0, 0.0, 0, P2_STOP_NONE, 1, NAN, NAN, NAN};
    {
        p2_dlt_info di = {sizeof di, 0, 0, 0, 0};
        p2__dlt_info_fill(&di, sv, c.cols, tol);
        out.rank = di.rank;
        out.sigma_min = di.sigma_min;
        out.sigma_next = di.sigma_next;
        out.sigma_max = di.sigma_max;
    }
    if (rc == P2_OK && n > 0) {
        int kidx[5], nk = 0;
        kidx[nk++] = P2__K_FX;
        kidx[nk++] = P2__K_FY;
        if (!(a.flags & P2_CALIB_FIX_PRINCIPAL_POINT)) {
            kidx[nk++] = P2__K_CX;
            kidx[nk++] = P2__K_CY;
        }
        if (a.flags & P2_CALIB_SKEW)
            kidx[nk++] = P2__K_S;
        s.m = m;
        s.n = n;
        s.plane_xy = plane_xy;
        s.image_xy = image_xy;
        s.tc = &c.t;
        s.kidx = kidx;
        s.nk = nk;
        s.k[0] = kc;
        double cost0;
        if (!sums_at(&s, 0, &cost0))
            rc = P2_EDEGENERATE; /* a point behind its camera at the start */
        else {
            const p2__lm_model lm = {nk, calib_system, calib_lift, calib_trial, calib_accept, &s};
            struct p2__lm_result res;
            p2__lm_run(&res, &lm, &a.ctl, cost0);
            kc = s.k[s.cur];
            out.iterations = res.iterations;
            out.stop = res.stop;
            out.converged = res.stop != P2_STOP_MAXITER;
            out.initial_rms = sqrt(res.cost0 / (double)(2 * m * n)) / c.t.s;
            out.final_rms = sqrt(res.cost / (double)(2 * m * n)) / c.t.s;
            out.distortion_z = distortion_z(&s, res.cost);
            /* residuals that a radial term would explain far beyond the
             * noise: the model without distortion does not hold */
            if (a.z > 0.0 && out.distortion_z > a.z) /* NaN: no test possible */
                rc = P2_ERANGE;
        }
    }
    /* K = T^-1 Kc, T^-1 = [1/s 0 cx; 0 1/s cy; 0 0 1] */
    p2_mat3 kout = {{{kc.m[0][0] / c.t.s, kc.m[0][1] / c.t.s, kc.m[0][2] / c.t.s + c.t.cx},
                     {0.0, kc.m[1][1] / c.t.s, kc.m[1][2] / c.t.s + c.t.cy},
                     {0.0, 0.0, 1.0}}};
    if (a.flags & P2_CALIB_FIX_PRINCIPAL_POINT) {
        kout.m[0][2] = a.pp[0];
        kout.m[1][2] = a.pp[1];
    }
    if (!(a.flags & P2_CALIB_SKEW))
        kout.m[0][1] = 0.0;
    if (rc == P2_OK && !(p2__all_finite(&kout.m[0][0], 9) && kout.m[0][0] > 0.0 &&
                         kout.m[1][1] > 0.0))
        rc = P2_ERANGE;
    if (rc == P2_OK) {
        *kmat = kout;
        if (rotations)
            memcpy(rotations, s.r[s.cur], m * sizeof(p2_mat3));
        if (translations)
            for (size_t j = 0; j < m; j++)
                memcpy(translations[j].v, s.t[s.cur] + 3 * j, sizeof translations[j].v);
        if (info) {
            size_t size = info->size;
            *info = out;
            info->size = size;
        }
    }
    free(buf);
    return rc;
}
