/*
 * vanishing.c — the maximum-likelihood vanishing point of n >= 2 segments
 * (HZ §8.6.1, "Vanishing points": the point minimising the endpoints'
 * distances to the lines through it), finite or ideal, with its
 * covariance (HZ §5.2, the inverse of J^T J at the minimum, J the residuals'
 * Jacobian), and the residual every vanishing-point search shares
 * (vanishing.h).
 *
 * The fit works in the conditioned frame of the endpoints (condition.h),
 * where v is a unit 3-vector moved on its tangent plane by the library's
 * Levenberg-Marquardt (lm.h); the start is the algebraic solution, the
 * smallest eigenvector of sum w_i g_i g_i^T (g_i = x1 x x2: the lines
 * nearest a common point, HZ (8.17)'s least squares).
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "condition.h"
#include "conic_internal.h" /* p2__sym3_eigen */
#include "lm.h"
#include "vanishing.h"

void p2__seg_make(p2__seg *s, const double x1[2], const double x2[2])
{
    s->x1[0] = x1[0], s->x1[1] = x1[1];
    s->x2[0] = x2[0], s->x2[1] = x2[1];
    /* g = (x1, 1) x (x2, 1) */
    s->g[0] = x1[1] - x2[1];
    s->g[1] = x2[0] - x1[0];
    s->g[2] = x1[0] * x2[1] - x1[1] * x2[0];
    s->sx = x1[0] + x2[0];
    s->sy = x1[1] + x2[1];
    s->ss = x1[0] * x1[0] + x1[1] * x1[1] + x2[0] * x2[0] + x2[1] * x2[1];
}

int p2__segs_condition(p2__seg *s, p2__sim2 *t, size_t n, const double *segments)
{
    /* x1 y1 x2 y2: the 2n endpoints as an (2n, 2) point array */
    int rc = p2__sim2_points(t, 2 * n, segments, NULL);
    if (rc != P2_OK)
        return rc;
    for (size_t i = 0; i < n; i++) {
        const double *e = segments + 4 * i;
        const double a[2] = {t->s * (e[0] - t->cx), t->s * (e[1] - t->cy)};
        const double b[2] = {t->s * (e[2] - t->cx), t->s * (e[3] - t->cy)};
        p2__seg_make(s + i, a, b);
    }
    return P2_OK;
}

/*
 * r = a sqrt(2 / den), den = q + R, R = sqrt(q^2 - 4 a^2 v3^2) (vanishing.h);
 * dr = sqrt(2 / den) g - r / (2 den) (dq + dR), dq = 2 Q v,
 * dR = (q dq - 4 a v3^2 g - 4 a^2 v3 e3) / R.  R = 0 (v sees the segment
 * under a right angle from the apex of the isosceles triangle on it, where
 * the two eigenvalues meet) has no derivative; R is kept above a rounding
 * floor there.
 */
double p2__seg_residual(const p2__seg *s, const double v[3], double grad[3])
{
    const double a = p2__dot3(s->g, v);
    const double qv[3] = {2.0 * v[0] - s->sx * v[2], 2.0 * v[1] - s->sy * v[2],
                          -s->sx * v[0] - s->sy * v[1] + s->ss * v[2]};
    const double q = p2__dot3(qv, v);
    const double disc = q * q - 4.0 * a * a * v[2] * v[2];
    double R = disc > 0.0 ? sqrt(disc) : 0.0;
    double den = q + R;
    if (!(den > 0.0)) {
        /* v equal to both endpoints: only a zero-length segment at v */
        if (grad)
            grad[0] = grad[1] = grad[2] = 0.0;
        return 0.0;
    }
    const double k = sqrt(2.0 / den), r = a * k;
    if (grad) {
        const double floor_r = fmax(R, 1e-8 * q);
        double dq[3], dden[3];
        for (int j = 0; j < 3; j++)
            dq[j] = 2.0 * qv[j];
        for (int j = 0; j < 3; j++)
            dden[j] = dq[j] + (q * dq[j] - 4.0 * a * v[2] * v[2] * s->g[j]
                               - (j == 2 ? 4.0 * a * a * v[2] : 0.0)) / floor_r;
        for (int j = 0; j < 3; j++)
            grad[j] = k * s->g[j] - r / (2.0 * den) * dden[j];
    }
    return r;
}

int p2__seg_contains(const p2__seg *s, const double v[3])
{
    /* (v3 x1 - v12) . (v3 x2 - v12) < 0: v projects between the endpoints,
     * and lies on the line within its length */
    const double a[2] = {v[2] * s->x1[0] - v[0], v[2] * s->x1[1] - v[1]};
    const double b[2] = {v[2] * s->x2[0] - v[0], v[2] * s->x2[1] - v[1]};
    if (!(a[0] * b[0] + a[1] * b[1] < 0.0))
        return 0;
    /* distance to the line under a tenth of the length: v on the segment */
    const double len = hypot(s->g[0], s->g[1]);
    return fabs(p2__dot3(s->g, v)) < 0.1 * len * len * fabs(v[2]);
}

void p2__vp_to_frame(double out[3], const double v[3], const p2__sim2 *t)
{
    /* T v = (s (v1 - cx v3), s (v2 - cy v3), v3) */
    const double y[3] = {t->s * (v[0] - t->cx * v[2]), t->s * (v[1] - t->cy * v[2]), v[2]};
    if (!p2__normalize_n(out, y, 3))
        out[0] = out[1] = out[2] = 0.0;
}

void p2__vp_from_frame(double out[3], const double v[3], const p2__sim2 *t)
{
    /* T^-1 v = (v1 / s + cx v3, v2 / s + cy v3, v3), scaled by s */
    const double y[3] = {v[0] + t->s * t->cx * v[2], v[1] + t->s * t->cy * v[2], t->s * v[2]};
    if (!p2__normalize_n(out, y, 3))
        out[0] = out[1] = out[2] = 0.0;
}

/* ---- the fit -------------------------------------------------------- */

void p2__tangent_basis(double b[2][3], const double v[3])
{
    int j = fabs(v[0]) <= fabs(v[1]) && fabs(v[0]) <= fabs(v[2]) ? 0
            : fabs(v[1]) <= fabs(v[2]) ? 1 : 2;
    double e[3] = {0.0, 0.0, 0.0};
    e[j] = 1.0;
    p2__cross3(b[0], e, v);
    p2__unit3(b[0], b[0]);
    p2__cross3(b[1], v, b[0]);
}

struct fit {
    const p2__seg *s;
    const double *w;   /* NULL, or the weights normalised to mean 1 */
    size_t n;
    double v0[3], b[2][3];
};

static int fit_eval(double *cost, double *jtj, double *jtr, const double *p, void *ctx)
{
    const struct fit *f = ctx;
    double v[3];
    for (int j = 0; j < 3; j++)
        v[j] = f->v0[j] + p[0] * f->b[0][j] + p[1] * f->b[1][j];
    p2__lsq_clear(cost, jtj, jtr, 2);
    for (size_t i = 0; i < f->n; i++) {
        double gr[3];
        double sw = f->w ? sqrt(f->w[i]) : 1.0;
        if (sw == 0.0)
            continue;
        double r = sw * p2__seg_residual(f->s + i, v, gr);
        const double J[2] = {sw * p2__dot3(gr, f->b[0]), sw * p2__dot3(gr, f->b[1])};
        p2__lsq_add(cost, jtj, jtr, J, r, 2);
    }
    return !isfinite(*cost);
}

/* the algebraic start: the smallest eigenvector of sum w_i g_i g_i^T */
static void fit_start(double v[3], const p2__seg *s, const double *w, size_t n)
{
    double m[3][3] = {{0}}, ev[3], vec[3][3];
    for (size_t i = 0; i < n; i++) {
        double wi = w ? w[i] : 1.0;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                m[a][b] += wi * s[i].g[a] * s[i].g[b];
    }
    p2__sym3_eigen(ev, vec, m);
    for (int j = 0; j < 3; j++)
        v[j] = vec[j][2];
    p2__unit3(v, v);
}

#define FIT_ROUNDS 6
#define FIT_ITER 50

P2_API int p2_vanishing_point_fit(p2_vec3 *vp, p2_mat3 *cov, double *rms, size_t n,
                                  const double *segments, const double *w, double tol)
{
    P2_REQUIRE(vp && segments && n >= 2);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE(n <= SIZE_MAX / (sizeof(p2__seg) + sizeof(double)));
    /* memory first: a count that cannot be allocated is P2_ENOMEM
     * whatever the arrays hold */
    p2__seg *s = malloc(n * (sizeof *s + (w ? sizeof(double) : 0)));
    if (!s)
        return P2_ENOMEM;
    int rc = P2_ENONFINITE;
    if (!p2__finite_array(segments, 4 * n))
        goto out;
    rc = p2__check_weights(n, w);
    if (rc != P2_OK)
        goto out;
    double *wn = w ? (double *)(void *)(s + n) : NULL;
    p2__sim2 t;
    rc = p2__segs_condition(s, &t, n, segments);
    if (rc != P2_OK)
        goto out;
    /* the weights, relative: w 2^-e, then divided by their mean */
    size_t used = n;
    if (w) {
        int e = p2__weights_exponent(n, w);
        double sum = 0.0;
        used = 0;
        for (size_t i = 0; i < n; i++) {
            wn[i] = p2__ldexp(w[i], -e);
            sum += wn[i];
            used += wn[i] > 0.0;
        }
        for (size_t i = 0; i < n && sum > 0.0; i++)
            wn[i] *= (double)n / sum;
    }
    rc = P2_EDEGENERATE;
    if (used < 2)
        goto out;
    /* a segment of (relative) zero length has no line */
    for (size_t i = 0; i < n; i++)
        if ((!wn || wn[i] > 0.0) && !(hypot(s[i].g[0], s[i].g[1]) > tol))
            goto out;
    struct fit f = {s, wn, n, {0}, {{0}}};
    fit_start(f.v0, s, wn, n);
    double cost = 0.0;
    for (int round = 0; round < FIT_ROUNDS; round++) {
        p2__tangent_basis(f.b, f.v0);
        double p[2] = {0.0, 0.0};
        const p2__lsq lsq = {2, fit_eval, &f};
        p2__lsq_lm(p, &cost, &lsq, FIT_ITER, 1e-15, 1e-15);
        double v[3];
        for (int j = 0; j < 3; j++)
            v[j] = f.v0[j] + p[0] * f.b[0][j] + p[1] * f.b[1][j];
        p2__unit3(f.v0, v);
        /* the tangent plane is a good chart near its point only */
        if (p[0] * p[0] + p[1] * p[1] < 1e-4)
            break;
    }
    /* J^T J at the minimum, in the final chart */
    p2__tangent_basis(f.b, f.v0);
    double jtj[4], jtr[2], p0[2] = {0.0, 0.0};
    if (fit_eval(&cost, jtj, jtr, p0, &f))
        goto out;
    /* its eigenvalues: the smaller one zero to tol means the segments
     * leave v free along a line (all of them on one line) */
    double tr = jtj[0] + jtj[3], det = jtj[0] * jtj[3] - jtj[1] * jtj[2];
    double disc = sqrt(fmax(0.25 * tr * tr - det, 0.0));
    double lmax = 0.5 * tr + disc, lmin = det / lmax;
    if (!(lmax > 0.0) || !(lmin > tol * tol * lmax) || !(lmin > P2_ROUND_SUM * lmax))
        goto out;
    double out_v[3];
    p2__vp_from_frame(out_v, f.v0, &t);
    if (p2__is_zero(out_v, 3) || !p2__all_finite(out_v, 3))
        goto out;
    p2_mat3 c;
    if (cov) {
        /* cov(v^) = s^2 B (J^T J)^-1 B^T in the conditioned frame (unit
         * noise in the data is s there), carried by G = dv / dv^ =
         * (I - v v^T) T^-1 / |T^-1 v^| to the data's unit v */
        const double inv[4] = {jtj[3] / det, -jtj[1] / det, -jtj[2] / det, jtj[0] / det};
        double cc[3][3];
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                double sum = 0.0;
                for (int k = 0; k < 2; k++)
                    for (int l = 0; l < 2; l++)
                        sum += f.b[k][a] * inv[2 * k + l] * f.b[l][b];
                cc[a][b] = sum;
            }
        /* T^-1 = Ts^-1 / s, Ts^-1 = [1 0 s cx; 0 1 s cy; 0 0 s], whose
         * image of the unit v^ has norm m: u = Ts^-1 v^ / m, and
         * G = s (I - u u^T) Ts^-1 / m takes the factor s^2 of the noise
         * in with it */
        const double ti[3][3] = {{1.0, 0.0, t.s * t.cx}, {0.0, 1.0, t.s * t.cy}, {0.0, 0.0, t.s}};
        double y[3];
        for (int a = 0; a < 3; a++)
            y[a] = p2__dot3(ti[a], f.v0);
        double m = p2__norm3(y), g[3][3];
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                double sum = 0.0;
                for (int k = 0; k < 3; k++)
                    sum += ((a == k) - out_v[a] * out_v[k]) * ti[k][b];
                g[a][b] = t.s * (sum / m);
            }
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                double sum = 0.0;
                for (int k = 0; k < 3; k++)
                    for (int l = 0; l < 3; l++)
                        sum += g[a][k] * cc[k][l] * g[b][l];
                c.m[a][b] = sum;
            }
        if (!p2__all_finite(&c.m[0][0], 9)) {
            rc = P2_ERANGE;
            goto out;
        }
    }
    /* the endpoints' RMS distance in the data: sum c_i / (2 n), c_i in
     * conditioned units s^2 times the data's */
    double r = sqrt(cost / (2.0 * (double)n)) / t.s;
    if (rms && !isfinite(r)) {
        rc = P2_ERANGE;
        goto out;
    }
    if (p2__dot3(out_v, out_v) == 0.0)
        goto out;
    memcpy(vp->v, out_v, sizeof out_v);
    if (cov)
        *cov = c;
    if (rms)
        *rms = r;
    rc = P2_OK;
out:
    free(s);
    return rc;
}
