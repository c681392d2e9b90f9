/*
 * conic_fit.c — conics through points: the conic through five points and
 * the dual conic tangent to five lines (the null vector of the 5 x 6 system
 * HZ (2.3)), the algebraic least-squares fit through n >= 5 points, and the
 * ellipse-specific direct fit through n >= 6 points.
 *
 * Points are conditioned first (Hartley): translated to their centroid and
 * scaled to a mean distance sqrt(2) from it, x~ = T x; the conic C~ found
 * for the conditioned points is returned as C = T^T C~ T, normalised to
 * unit Frobenius norm with its largest entry positive (p2_mat3_normalize).
 * All the algebra is fixed-size (at most 6 x 6), without allocation: the
 * fits accumulate the 6 x 6 scatter matrix in one pass over the points.
 */
#include <float.h>
#include <string.h>

#include "conic_internal.h"
#include "condition.h"

/* the row of HZ (2.3) for a homogeneous point: (x^2, xy, y^2, xw, yw, w^2) */
static void design_row(double row[6], const double u[3])
{
    row[0] = u[0] * u[0];
    row[1] = u[0] * u[1];
    row[2] = u[1] * u[1];
    row[3] = u[0] * u[2];
    row[4] = u[1] * u[2];
    row[5] = u[2] * u[2];
}

static double dot6(const double a[6], const double b[6])
{
    double s = 0.0;
    for (int i = 0; i < 6; i++)
        s += a[i] * b[i];
    return s;
}

/*
 * The unit null vector of the 5 x 6 matrix of the rows, by Gram-Schmidt
 * with row pivoting and re-orthogonalisation (a pivoted QR of the
 * transpose).  The rank is < 5 when a pivot, the norm of the largest row
 * left once the previous ones are projected out, is <= tol times the first
 * one: then 0 is returned.
 */
static int null_vector5(double out[6], double rows[5][6], double tol)
{
    double q[5][6], first = 0.0;
    int used[5] = {0, 0, 0, 0, 0};
    for (int k = 0; k < 5; k++) {
        int best = -1;
        double bn = -1.0;
        for (int j = 0; j < 5; j++)
            if (!used[j]) {
                double nj = p2__norm(rows[j], 6);
                if (nj > bn) {
                    bn = nj;
                    best = j;
                }
            }
        if (k == 0)
            first = bn;
        if (!(bn > tol * first) || bn == 0.0)
            return 0;
        used[best] = 1;
        for (int i = 0; i < 6; i++)
            q[k][i] = rows[best][i] / bn;
        for (int j = 0; j < 5; j++)
            if (!used[j])
                for (int pass = 0; pass < 2; pass++) {
                    double d = dot6(q[k], rows[j]);
                    for (int i = 0; i < 6; i++)
                        rows[j][i] -= d * q[k][i];
                }
    }
    /* the complement of the row space: the coordinate axis farthest from it,
     * projected twice */
    int axis = 0;
    double least = HUGE_VAL;
    for (int i = 0; i < 6; i++) {
        double s = 0.0;
        for (int k = 0; k < 5; k++)
            s += q[k][i] * q[k][i];
        if (s < least) {
            least = s;
            axis = i;
        }
    }
    double v[6] = {0, 0, 0, 0, 0, 0};
    v[axis] = 1.0;
    for (int pass = 0; pass < 2; pass++)
        for (int k = 0; k < 5; k++) {
            double d = dot6(q[k], v);
            for (int i = 0; i < 6; i++)
                v[i] -= d * q[k][i];
        }
    double nv = p2__norm(v, 6);
    for (int i = 0; i < 6; i++)
        out[i] = v[i] / nv;
    return 1;
}

/*
 * C = T^T C~ T, T = [s 0 -s cx; 0 s -s cy; 0 0 1], normalised.  The
 * quadratic part of C is s^2 times that of C~ and its constant term of the
 * order of 1 + s^2 |c|^2: for points spread much beyond 1e150 or below
 * 1e-150 (s^2 outside 2^+-1000), or centred so far that s^2 |c|^2
 * overflows, the coefficients of the conic span more than a double can
 * hold, and a unit-norm C would lose its quadratic part or overflow.  The
 * fit is then not representable: P2_EDEGENERATE (the ENONFINITE of an
 * overflowing normalisation would blame the input).
 */
static int uncondition(p2_mat3 *c, const double k[6], const p2__sim2 *tc)
{
    if (!(tc->s >= 0x1p-500 && tc->s <= 0x1p500))
        return P2_EDEGENERATE;
    p2_mat3 ct, t, r;
    if (p2_conic_from_coeffs(&ct, k) != P2_OK) /* HZ (2.2) */
        return P2_EDEGENERATE;
    p2__sim2_matrix(&t, tc);
    p2__congruence3(&r.m[0][0], &t.m[0][0], &ct.m[0][0]);
    p2__symmetrize(&r.m[0][0], 3);
    if (!p2__all_finite(&r.m[0][0], 9))
        return P2_EDEGENERATE;
    return p2_mat3_normalize(c, &r);
}

static int five(p2_mat3 *out, const p2_vec3 x[5], double tol, int conditioned)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(x, 15);
    double u[5][3], rows[5][6], k[6];
    for (int i = 0; i < 5; i++)
        if (p2__unit3(u[i], x[i].v) == 0.0)
            return P2_EDEGENERATE;
    /* Hartley's conditioning of the finite points (|w| > sqrt(eps) max(|x|,
     * |y|) of the unit vectors); ideal points stay ideal under the affine
     * T.  T = I for lines, and when there is no conditioning (no finite
     * point, or all of them one) */
    p2__sim2 tc = {0.0, 0.0, 1.0};
    if (conditioned && p2__sim2_homogeneous(&tc, 5, &u[0][0], sqrt(DBL_EPSILON)) != P2_OK)
        tc.cx = tc.cy = 0.0, tc.s = 1.0;
    const double s = tc.s, cx = tc.cx, cy = tc.cy;
    for (int i = 0; i < 5; i++) {
        double t[3] = {s * (u[i][0] - cx * u[i][2]), s * (u[i][1] - cy * u[i][2]), u[i][2]};
        p2__unit3(t, t);
        design_row(rows[i], t);
    }
    if (!null_vector5(k, rows, tol))
        return P2_EDEGENERATE;
    return uncondition(out, k, &tc);
}

/* The conic through five points: c = (a..f) with rows HZ (2.3) c = 0. */
P2_API int p2_conic_through_points(p2_mat3 *c, const p2_vec3 x[5], double tol)
{
    P2_REQUIRE(c && x);
    return five(c, x, tol, 1);
}

/* The dual conic tangent to five lines: the same system with lines,
 * l^T C* l = 0 HZ (2.4); lines are only scaled to unit norm. */
P2_API int p2_dual_conic_through_lines(p2_mat3 *dual, const p2_vec3 l[5], double tol)
{
    P2_REQUIRE(dual && l);
    return five(dual, l, tol, 0);
}

/* S = sum d d^T over the conditioned design rows d (O(n), no allocation) */
static void scatter(double S[6][6], size_t n, const double *xy, const p2__sim2 *t)
{
    const double s = t->s, cx = t->cx, cy = t->cy;
    memset(S, 0, 36 * sizeof(double));
    for (size_t i = 0; i < n; i++) {
        double u[3] = {s * (xy[2 * i] - cx), s * (xy[2 * i + 1] - cy), 1.0}, d[6];
        design_row(d, u);
        for (int a = 0; a < 6; a++)
            for (int b = a; b < 6; b++)
                S[a][b] += d[a] * d[b];
    }
    p2__mirror_upper(&S[0][0], 6);
}

/* min |D c|^2 over |c| = 1: the eigenvector of the smallest eigenvalue of
 * S = D^T D.  Not unique (P2_EDEGENERATE) when the second smallest
 * eigenvalue is <= tol times the largest. */
P2_API int p2_conic_fit(p2_mat3 *c, size_t n, const double *xy, double tol)
{
    P2_REQUIRE(c && xy);
    P2_REQUIRE(n >= 5);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(xy, 2 * n);
    double S[6][6], w[6], v[36], k[6];
    p2__sim2 t;
    int rc = p2__sim2_points(&t, n, xy, NULL); /* P2_EDEGENERATE, or P2_ERANGE */
    if (rc != P2_OK)
        return rc;
    scatter(S, n, xy, &t);
    p2__jacobi(6, &S[0][0], w, v);
    if (!(w[4] > tol * w[0]))
        return P2_EDEGENERATE;
    for (int i = 0; i < 6; i++)
        k[i] = v[i * 6 + 5];
    return uncondition(c, k, &t);
}

/* 3 x 3 inverse of a symmetric positive definite matrix by its eigen-
 * decomposition; 0 when its smallest eigenvalue is <= tol times the largest */
static int spd_inverse(double inv[3][3], double a[3][3], double tol)
{
    double w[3], v[3][3];
    p2__sym3_eigen(w, v, a);
    if (!(w[2] > tol * w[0]) || !(w[0] > 0))
        return 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            inv[i][j] = v[i][0] * v[j][0] / w[0] + v[i][1] * v[j][1] / w[1]
                      + v[i][2] * v[j][2] / w[2];
    return 1;
}

/*
 * The direct ellipse fit: min c^T S c subject to 4ac - b^2 = 1.  With the
 * quadratic part c1 = (a, b, c) and the linear part c2 = (d, e, f),
 * S = [S1 S2; S2^T S3], the optimal c2 = T c1, T = -S3^-1 S2^T, and
 *     R c1 = lambda F c1,   R = S1 + S2 T,   F = [0 0 2; 0 -1 0; 2 0 0],
 * c1^T F c1 = 4ac - b^2.  R = V D V^T is symmetric positive semi-definite;
 * with c1 = V D^-1/2 y this is K y = (1/lambda) y for the symmetric
 * K = D^-1/2 V^T F V D^-1/2, which has exactly one positive eigenvalue
 * (Sylvester: F has one), and its eigenvector gives the ellipse
 * (c1^T F c1 = y^T K y > 0).  D is clamped at eps max(D) so that exact data
 * (R singular) is the limit of the general case.
 */
static int direct_fit(double k[6], const p2__sim2 *t, size_t n, const double *xy, double tol)
{
    double S[6][6];
    scatter(S, n, xy, t);
    double S1[3][3], S2[3][3], S3[3][3], S3i[3][3], S2t[3][3], T[3][3], R[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            S1[i][j] = S[i][j];
            S2[i][j] = S[i][j + 3];
            S3[i][j] = S[i + 3][j + 3];
        }
    if (!spd_inverse(S3i, S3, tol)) /* collinear points */
        return P2_EDEGENERATE;
    p2__transpose3(&S2t[0][0], &S2[0][0]);
    p2__mul3(&T[0][0], &S3i[0][0], &S2t[0][0]);
    p2__negate(&T[0][0], 9);
    p2__mul3(&R[0][0], &S2[0][0], &T[0][0]);
    for (int i = 0; i < 9; i++)
        (&R[0][0])[i] += (&S1[0][0])[i];
    p2__symmetrize(&R[0][0], 3); /* symmetric up to rounding */
    double d[3], V[3][3];
    p2__sym3_eigen(d, V, R);
    double dmax = fmax(fabs(d[0]), DBL_MIN), isq[3];
    for (int i = 0; i < 3; i++)
        isq[i] = 1.0 / sqrt(fmax(d[i], DBL_EPSILON * dmax));
    static const double F[3][3] = {{0, 0, 2}, {0, -1, 0}, {2, 0, 0}};
    double K[3][3], kw[3], kv[3][3];
    p2__congruence3(&K[0][0], &V[0][0], &F[0][0]);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            K[i][j] = isq[i] * K[i][j] * isq[j];
    p2__sym3_eigen(kw, kv, K);
    int pos = -1;
    for (int i = 0; i < 3; i++)
        if (kw[i] > 0 && (pos < 0 || kw[i] > kw[pos]))
            pos = i;
    if (pos < 0)
        return P2_EDEGENERATE;
    for (int i = 0; i < 3; i++) {
        double acc = 0.0;
        for (int j = 0; j < 3; j++)
            acc += V[i][j] * isq[j] * kv[j][pos];
        k[i] = acc;
    }
    for (int i = 0; i < 3; i++)
        k[3 + i] = T[i][0] * k[0] + T[i][1] * k[1] + T[i][2] * k[2];
    if (!p2__all_finite(k, 6))
        return P2_EDEGENERATE;
    return P2_OK;
}

/* Five points: the conic through them in the conditioned frame, kept when
 * it is an ellipse (or circle) to tol there. */
static int five_ellipse(double k[6], const p2__sim2 *t, const double *xy, double tol)
{
    p2_vec3 x[5];
    for (int i = 0; i < 5; i++) {
        x[i].v[0] = t->s * (xy[2 * i] - t->cx);
        x[i].v[1] = t->s * (xy[2 * i + 1] - t->cy);
        x[i].v[2] = 1.0;
    }
    p2_mat3 c;
    int rc = p2_conic_through_points(&c, x, tol), proj, aff;
    if (rc == P2_OK)
        rc = p2_conic_classify(&proj, &aff, &c, tol);
    if (rc != P2_OK)
        return rc;
    if (aff != P2_CONIC_ELLIPSE && aff != P2_CONIC_CIRCLE)
        return P2_EDEGENERATE;
    return p2_conic_to_coeffs(k, &c);
}

int p2__ellipse_conditioned(double k[6], p2__sim2 *t, size_t n, const double *xy, double tol)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(xy, 2 * n);
    int rc = p2__sim2_points(t, n, xy, NULL); /* P2_EDEGENERATE, or P2_ERANGE */
    if (rc != P2_OK)
        return rc;
    return n == 5 ? five_ellipse(k, t, xy, tol) : direct_fit(k, t, n, xy, tol);
}

/* n = 5: the conic through the points when it is an ellipse; n >= 6: the
 * direct fit above. */
P2_API int p2_conic_fit_ellipse(p2_mat3 *c, size_t n, const double *xy, double tol)
{
    P2_REQUIRE(c && xy);
    P2_REQUIRE(n >= 5);
    double k[6];
    p2__sim2 t;
    int rc = p2__ellipse_conditioned(k, &t, n, xy, tol);
    if (rc != P2_OK)
        return rc;
    return uncondition(c, k, &t);
}
