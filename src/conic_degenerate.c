/*
 * conic_degenerate.c — degenerate conics: the line pair l m^T + m l^T
 * (example 2.8), the rank, splitting a rank-2 or rank-1 conic into its lines,
 * and the vertex (null vector) of a line pair.
 *
 * The rank tolerance.  With lambda_1..3 the eigenvalues of the symmetric
 * part of C, |lambda_1| >= |lambda_2| >= |lambda_3|, an eigenvalue counts
 * as zero when
 *     |lambda_i| <= tol |C|_F      (|C|_F^2 = sum lambda_i^2),
 * i.e. on the unit representative C^, |lambda_i(C^)| <= tol.  It does not
 * depend on the scale of C nor on its sign.  By Weyl's inequality a
 * perturbation E of relative size rho = |E|_F / |C|_F moves every
 * eigenvalue by at most rho |C|_F, so a conic of rank r perturbed by
 * rho <= tol / (1 + tol) is still of rank r, and an eigenvalue with
 * |lambda_i| > (tol (1 + rho) + rho) |C|_F stays non-zero.
 */
#include <string.h>

#include "conic_internal.h"

/* C = l m^T + m l^T (example 2.8), from the unit vectors of l and m. */
P2_API int p2_conic_from_lines(p2_mat3 *c, const p2_vec3 *l, const p2_vec3 *m)
{
    P2_REQUIRE(c && l && m);
    P2_REQUIRE_FINITE(l->v, 3);
    P2_REQUIRE_FINITE(m->v, 3);
    double u[3], v[3];
    if (p2__unit3(u, l->v) == 0.0 || p2__unit3(v, m->v) == 0.0)
        return P2_EDEGENERATE;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c->m[i][j] = u[i] * v[j] + v[i] * u[j];
    return P2_OK;
}

/* the eigen-decomposition of C^ and its rank to tol */
static int decompose(double w[3], double v[3][3], const p2_mat3 *c, double tol)
{
    double q[3][3];
    if (!p2__conic_unit(q, c))
        return -1;
    p2__sym3_eigen(w, v, q);
    int rank = 0;
    for (int i = 0; i < 3; i++)
        rank += fabs(w[i]) > tol;
    return rank;
}

P2_API int p2_conic_rank(int *rank, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(rank && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    double w[3], v[3][3];
    int r = decompose(w, v, c, tol);
    if (r < 0)
        return P2_EDEGENERATE;
    *rank = r;
    return P2_OK;
}

static void column(double out[3], double v[3][3], int k)
{
    for (int i = 0; i < 3; i++)
        out[i] = v[i][k];
}

/*
 * C^ = w1 u1 u1^T + w2 u2 u2^T (+ w3 u3 u3^T, |w3| <= tol, dropped).
 *   w1 w2 < 0: with a = sqrt|w1| u1, b = sqrt|w2| u2,
 *       C^ = sign(w1) (a a^T - b b^T) = sign(w1)/2 (l m^T + m l^T),
 *       l = a + b, m = a - b: two real lines;
 *   w1 w2 > 0: C^ = sign(w1) (a a^T + b b^T), the complex lines a +- i b,
 *       returned as l = a / |a|, m = b / |a| (real and imaginary parts);
 *       their one real point is l x m, the vertex u3;
 *   rank 1: C^ = w1 u1 u1^T, the line u1 twice.
 */
P2_API int p2_conic_split(int *kind, p2_vec3 *l, p2_vec3 *m, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(kind && l && m && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    double w[3], v[3][3], u1[3], u2[3], a[3], b[3];
    int r = decompose(w, v, c, tol);
    if (r != 1 && r != 2)
        return P2_EDEGENERATE;
    column(u1, v, 0);
    column(u2, v, 1);
    if (r == 1) {
        *kind = P2_CONIC_PROJ_REPEATED_LINE;
        memcpy(l->v, u1, sizeof u1);
        memcpy(m->v, u1, sizeof u1);
        return P2_OK;
    }
    if (w[0] * w[1] < 0.0) {
        double sa = sqrt(fabs(w[0])), sb = sqrt(fabs(w[1]));
        for (int i = 0; i < 3; i++) {
            a[i] = sa * u1[i] + sb * u2[i];
            b[i] = sa * u1[i] - sb * u2[i];
        }
        *kind = P2_CONIC_PROJ_LINE_PAIR;
        p2__unit3(l->v, a);
        p2__unit3(m->v, b);
        return P2_OK;
    }
    double ratio = sqrt(w[1] / w[0]);
    *kind = P2_CONIC_PROJ_COMPLEX_PAIR;
    for (int i = 0; i < 3; i++) {
        l->v[i] = u1[i];
        m->v[i] = ratio * u2[i];
    }
    return P2_OK;
}

/* The null vector of a rank-2 conic: the meet of its two lines, real or
 * complex (example 2.8: l x m for C = l m^T + m l^T). */
P2_API int p2_conic_vertex(p2_vec3 *x, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(x && c);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    double w[3], v[3][3], u3[3];
    if (decompose(w, v, c, tol) != 2)
        return P2_EDEGENERATE;
    column(u3, v, 2);
    p2__point_out(x, u3);
    return P2_OK;
}
