/*
 * camera_motion.c — the motions (R, t/d, n) of two calibrated views of a
 * plane from their homography, H ~ K2 (R + t n^T / d) K^-1 (HZ (13.2) for the plane n^T X = d),
 * and the choice among them by the points' depths.
 *
 * The decomposition is the SVD-based one of Faugeras & Lustman (1988) in
 * the form of Ma, Soatto, Kosecka & Sastry (An Invitation to 3-D Vision,
 * 2004; MaSKS §5.3.3): E = K2^-1 H K = U S V^T scaled to s2 = 1, the
 * rotation mapping the two directions that E keeps at unit length, u1 = v2 and
 *     u = (sqrt(1 - s3^2) v1 +- sqrt(s1^2 - 1) v3) / sqrt(s1^2 - s3^2),
 * as E maps them (R u = E u for u on the plane's directions).  It is
 * chosen over the analytic formulas of Malis & Vargas (2007) because it
 * reads everything from one backward-stable SVD: the analytic formulas
 * take square roots of differences of the entries of E^T E, whose errors
 * are those of the squared matrix (and which split into cases where
 * those entries vanish), whereas the gaps s1 - 1, 1 - s3 here are
 * measured on E itself and the frames U1, W1 are orthonormal by
 * construction, so that near the special cases (pure rotation, t along
 * n, tiny parallax) the plane's directions stay well defined even when
 * n is not.
 */
#include <string.h>

#include "internal.h"
#include "camera.h"
#include "svd.h"

static void col(double out[3], const p2_mat3 *a, const double v[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a->m[i][0] * v[0] + a->m[i][1] * v[1] + a->m[i][2] * v[2];
}

/* R = W U^T for the orthonormal frames U = [a, b, a x b], W = [Ea, Eb, Ea x Eb] */
static void rotation_of(p2_mat3 *r, const p2_mat3 *e, const double a[3], const double b[3])
{
    double u[3][3], w[3][3];
    memcpy(u[0], a, sizeof u[0]);
    memcpy(u[1], b, sizeof u[1]);
    p2__cross3(u[2], a, b);
    col(w[0], e, a);
    col(w[1], e, b);
    p2__unit3(w[0], w[0]);
    p2__unit3(w[1], w[1]);
    p2__cross3(w[2], w[0], w[1]);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r->m[i][j] = w[0][i] * u[0][j] + w[1][i] * u[1][j] + w[2][i] * u[2][j];
}

/* the solution of the frame (v2, u), and its twin (R, -n, -t) */
static void solution_pair(p2_motion *out, const p2_mat3 *e, const double v2[3], const double u[3])
{
    p2_motion a;
    rotation_of(&a.r, e, v2, u);
    p2__cross3(a.n, v2, u);
    p2__unit3(a.n, a.n);
    /* t = (E - R) n */
    p2_mat3 d;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            d.m[i][j] = e->m[i][j] - a.r.m[i][j];
    col(a.t, &d, a.n);
    /* the plane in front of the first camera (n3 > 0) first */
    if (a.n[2] < 0.0) {
        p2__negate(a.n, 3);
        p2__negate(a.t, 3);
    }
    out[0] = out[1] = a;
    p2__negate(out[1].n, 3);
    p2__negate(out[1].t, 3);
}

P2_API int p2_homography_motion(p2_motion motions[4], int *count, const p2_mat3 *h,
                                const p2_mat3 *k, const p2_mat3 *k2, double tol)
{
    P2_REQUIRE(motions && count && h && k);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(&h->m[0][0], 9);
    P2_REQUIRE_FINITE(&k->m[0][0], 9);
    if (k2)
        P2_REQUIRE_FINITE(&k2->m[0][0], 9);
    p2_mat3 kn, k2n, k2i, hn, hk, e;
    int rc = p2__k_check(&kn, k);
    if (rc == P2_OK)
        rc = p2__k_check(&k2n, k2 ? k2 : k);
    if (rc != P2_OK)
        return rc;
    if (p2__rescale(&hn, h) == 0.0)
        return P2_EDEGENERATE;
    p2__k_inverse(&k2i, &k2n);
    p2__mul33(&hk, &hn, &kn);
    p2__mul33(&e, &k2i, &hk);
    if (p2__rescale(&e, &e) == 0.0)
        return P2_EDEGENERATE;
    double s[3], vt[9];
    if ((rc = p2__svd(s, vt, 3, 3, &e.m[0][0])) != P2_OK)
        return rc;
    /* a singular E: the plane passes through a camera's centre */
    if (!(s[2] > P2_ROUND_DET3 * s[0]))
        return P2_EDEGENERATE;
    /* E = R + t n^T up to a factor: s2 = 1, and the sign of det E, under
     * which both centres are on the side of the plane they see
     * (det(R + t n^T) = 1 + n^T R^T t = d2 / d > 0) */
    double f = (p2__det3(&e) > 0.0 ? 1.0 : -1.0) / s[1];
    for (int i = 0; i < 9; i++)
        (&e.m[0][0])[i] *= f;
    const double s1 = s[0] / s[1], s3 = s[2] / s[1];
    const double g1 = s1 - 1.0, g3 = 1.0 - s3; /* the gaps, >= 0 */
    const double *v1 = vt, *v2 = vt + 3, *v3 = vt + 6;
    p2_motion out[4];
    int m;
    if (g1 <= tol && g3 <= tol) {
        /* a pure rotation: E's polar factor U V^T = E V S^-1 V^T */
        p2_mat3 r;
        double ev[3][3];
        for (int c = 0; c < 3; c++) {
            col(ev[c], &e, vt + 3 * c);
            p2__unit3(ev[c], ev[c]);
        }
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                r.m[i][j] = ev[0][i] * vt[j] + ev[1][i] * vt[3 + j] + ev[2][i] * vt[6 + j];
        out[0].r = r;
        memset(out[0].t, 0, sizeof out[0].t);
        memset(out[0].n, 0, sizeof out[0].n);
        m = 1;
    } else {
        /* a = s1^2 - 1, b = 1 - s3^2, from the gaps (no cancellation);
         * a gap within tol is a translation along the normal: its two
         * frames coincide, and so do the solutions in pairs */
        double a = g1 <= tol ? 0.0 : g1 * (s1 + 1.0), b = g3 <= tol ? 0.0 : g3 * (1.0 + s3);
        double ra = sqrt(a / (a + b)), rb = sqrt(b / (a + b));
        double u1[3], u2[3];
        for (int i = 0; i < 3; i++) {
            u1[i] = rb * v1[i] + ra * v3[i];
            u2[i] = rb * v1[i] - ra * v3[i];
        }
        solution_pair(out, &e, v2, u1);
        m = 2;
        if (a > 0.0 && b > 0.0) {
            solution_pair(out + 2, &e, v2, u2);
            m = 4;
        }
    }
    /* all four slots written, zeros after the solutions: the array is
     * p2_homography_motion_select's input as it is */
    memset(out + m, 0, (size_t)(4 - m) * sizeof out[0]);
    memcpy(motions, out, sizeof out);
    *count = m;
    return P2_OK;
}

P2_API int p2_homography_motion_select(p2_motion kept[4], int *kept_count, size_t behind[8],
                                       const p2_motion motions[4], int count, const p2_mat3 *k,
                                       const p2_mat3 *k2, size_t n, const double *src,
                                       const double *dst)
{
    P2_REQUIRE(kept && kept_count && motions && k && src && dst);
    P2_REQUIRE(count >= 1 && count <= 4 && n >= 1);
    P2_REQUIRE_FINITE(&k->m[0][0], 9);
    if (k2)
        P2_REQUIRE_FINITE(&k2->m[0][0], 9);
    for (int i = 0; i < 4; i++) { /* all four slots are read */
        P2_REQUIRE_FINITE(&motions[i].r.m[0][0], 9);
        P2_REQUIRE_FINITE(motions[i].t, 3);
        P2_REQUIRE_FINITE(motions[i].n, 3);
    }
    P2_REQUIRE_FINITE(src, 2 * n);
    P2_REQUIRE_FINITE(dst, 2 * n);
    p2_mat3 kn, k2n, ki, k2i;
    int rc = p2__k_check(&kn, k);
    if (rc == P2_OK)
        rc = p2__k_check(&k2n, k2 ? k2 : k);
    if (rc != P2_OK)
        return rc;
    p2__k_inverse(&ki, &kn);
    p2__k_inverse(&k2i, &k2n);
    size_t bad[8] = {0};
    p2_motion out[4];
    int m = 0;
    for (int j = 0; j < count; j++) {
        const p2_motion *s = &motions[j];
        /* depth in the first camera: X1 = l1 m1 on n^T X1 = d > 0 gives
         * l1 = d / n^T m1; in the second, X2 = R X1 + t lies on
         * (R n)^T X2 = d (1 + n^T R^T t/d) = d2, so l2 = d2 / (R n)^T m2,
         * with d2 > 0 (the sign rule of p2_homography_motion).  A pure
         * rotation (t = 0) puts no point behind. */
        int rotation = p2__is_zero(s->t, 3);
        double rn[3], d2 = 1.0;
        col(rn, &s->r, s->n);
        d2 += p2__dot3(rn, s->t);
        for (size_t i = 0; i < n && !rotation; i++) {
            double x1[3] = {src[2 * i], src[2 * i + 1], 1.0}, x2[3] = {dst[2 * i], dst[2 * i + 1], 1.0};
            double m1[3], m2[3];
            col(m1, &ki, x1);
            col(m2, &k2i, x2);
            bad[2 * j] += !(p2__dot3(s->n, m1) > 0.0);
            bad[2 * j + 1] += !(d2 * p2__dot3(rn, m2) > 0.0);
        }
        if (bad[2 * j] == 0 && bad[2 * j + 1] == 0)
            out[m++] = *s;
    }
    /* all four slots written (zeros after the kept ones), so that kept may
     * be the motions themselves */
    memset(out + m, 0, (size_t)(4 - m) * sizeof out[0]);
    memcpy(kept, out, sizeof out);
    *kept_count = m;
    if (behind)
        memcpy(behind, bad, (size_t)(2 * count) * sizeof bad[0]);
    return P2_OK;
}
