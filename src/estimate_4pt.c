/*
 * estimate_4pt.c — the exact homography of four point correspondences,
 * by projective bases: the minimal solver of the point DLT.
 */
#include <string.h>

#include "internal.h"
#include "estimate_dlt.h"
#include "orient.h"

/*
 * The canonical frame e1, e2, e3, (1, 1, 1) is mapped to four points
 * q0..q3 (homogeneous, last coordinate 1) by F = X diag(l), X = [q0 q1 q2]
 * and l = adj(X) q3 (Cramer's rule): l_k and det X are the doubled areas
 * of the four triangles of the quadruple.  Then F^-1 ~ diag(l1 l2, l0 l2,
 * l0 l1) adj(X), without a division, and H = B A^-1 for the frames A of the
 * source and B of the destination.
 *
 * The points are first translated so that q0 is the origin: X's columns
 * are then (0, 0, 1), (x1, y1, 1), (x2, y2, 1), adj(X) has the rows
 * (y1 - y2, x2 - x1, det X), (y2, -x2, 0), (-y1, x1, 0), and the areas are
 * differences of like magnitudes at any distance from the origin.
 */
typedef struct {
    double x1, y1, x2, y2;  /* q1, q2 relative to q0 */
    double l[3];            /* l = adj(X) q3 */
    double det;             /* det X */
} quad;

/* The quadruple p (8 doubles) relative to p0 scaled by k; its four areas */
P2_INLINE void quad_frame(quad *f, const double *p, double k)
{
    double x1 = k * (p[2] - p[0]), y1 = k * (p[3] - p[1]);
    double x2 = k * (p[4] - p[0]), y2 = k * (p[5] - p[1]);
    double x3 = k * (p[6] - p[0]), y3 = k * (p[7] - p[1]);
    f->x1 = x1, f->y1 = y1, f->x2 = x2, f->y2 = y2;
    f->det = x1 * y2 - y1 * x2;
    f->l[0] = (x1 - x3) * (y2 - y3) - (y1 - y3) * (x2 - x3);
    f->l[1] = x3 * y2 - y3 * x2;
    f->l[2] = x1 * y3 - y1 * x3;
}

/*
 * General position: no three of the four points collinear, that is none of
 * the four areas vanishes.  Each is compared with their sum: a ratio of
 * areas, invariant under every affinity (so under scale and translation);
 * tol = 0 refuses exact zeros only, and NaN fails every comparison.
 */
P2_INLINE int quad_general(const quad *f, double tol)
{
    double a = fabs(f->det), b = fabs(f->l[0]), c = fabs(f->l[1]), d = fabs(f->l[2]);
    double t = tol * ((a + b) + (c + d));
    return a > t && b > t && c > t && d > t;
}

/*
 * H = B A^-1 in the translated frames, then undone: Td^-1 Hc Ts with Ts
 * the translation by -p0 and Td^-1 the one by +p0'.  k and kd scale the
 * translated coordinates (1, or powers of 2 when the products would leave
 * the range of double).
 */
P2_INLINE void quad_solve(p2_mat3 *h, const quad *a, const quad *b, const double *src,
                          const double *dst, double ks, double kd)
{
    /* straight-line code on named scalars, so that everything stays in
     * registers (an array indexed in a loop went through the stack) */
    double x1 = a->x1, y1 = a->y1, x2 = a->x2, y2 = a->y2;
    double u1 = b->x1, v1 = b->y1, u2 = b->x2, v2 = b->y2;
    /* rows of diag(mu) diag(nu) adj(X), mu the destination's l, nu = (l1 l2, l0 l2, l0 l1) */
    double k0 = b->l[0] * (a->l[1] * a->l[2]);
    double k1 = b->l[1] * (a->l[0] * a->l[2]);
    double k2 = b->l[2] * (a->l[0] * a->l[1]);
    double r00 = k0 * (y1 - y2), r01 = k0 * (x2 - x1), r02 = k0 * a->det;
    double r10 = k1 * y2, r11 = -k1 * x2;   /* r12 = 0 */
    double r20 = -k2 * y1, r21 = k2 * x1;   /* r22 = 0 */
    /* Hc = Y (those rows), Y = [(0,0,1) (u1,v1,1) (u2,v2,1)] */
    double c00 = u1 * r10 + u2 * r20, c01 = u1 * r11 + u2 * r21;
    double c10 = v1 * r10 + v2 * r20, c11 = v1 * r11 + v2 * r21;
    double c20 = r00 + r10 + r20, c21 = r01 + r11 + r21;
    /* Ts ~ [1 0 -p0x; 0 1 -p0y; 0 0 1/ks], kd Td^-1 = [1 0 kd p0x'; 0 1 kd p0y'; 0 0 kd] */
    double px = src[0], py = src[1];
    double c02 = 0.0 - (px * c00 + py * c01);
    double c12 = 0.0 - (px * c10 + py * c11);
    double c22 = r02 / ks - (px * c20 + py * c21);
    double qx = kd * dst[0], qy = kd * dst[1];
    h->m[0][0] = c00 + qx * c20, h->m[0][1] = c01 + qx * c21, h->m[0][2] = c02 + qx * c22;
    h->m[1][0] = c10 + qy * c20, h->m[1][1] = c11 + qy * c21, h->m[1][2] = c12 + qy * c22;
    h->m[2][0] = kd * c20, h->m[2][1] = kd * c21, h->m[2][2] = kd * c22;
}

/* 1 / the largest |p_i - p_0| along one axis (0: x, 1: y), as a power of 2 */
static double quad_scale(const double *p, int axis)
{
    double m = 0.0;
    for (int i = 2 + axis; i < 8; i += 2) {
        double d = fabs(p[i] - p[axis]);
        m = d > m ? d : m;
    }
    int e;
    frexp(m, &e);
    return ldexp(1.0, -e);
}

/* the slow path is out of line, and out of the way of the fast one (P2_COLD) */
/*
 * The slow path: each quadruple translated to q0 and scaled along x and y
 * separately by powers of 2 (exact), so that it spans about [-1, 1] on
 * both axes whatever its size and its shape (a rectangle 1e-200 thin
 * included), solved there, and undone:  H = Sd^-1 Hc Ss, with
 * Ss = [kx 0 -kx p0x; 0 ky -ky p0y; 0 0 1] and Sd likewise.  The test of
 * general position is a ratio of areas, invariant under these affinities.
 * An H whose entries leave the range of double is P2_EDEGENERATE.
 */
P2_COLD static int quad_rescaled(p2_mat3 *h, const double *src, const double *dst, double tol)
{
    if (!p2__all_finite(src, 8) || !p2__all_finite(dst, 8))
        return P2_ENONFINITE;
    const double *pts[2] = {src, dst};
    double k[2][2], q[2][8];
    for (int side = 0; side < 2; side++) {
        const double *p = pts[side];
        k[side][0] = quad_scale(p, 0);
        k[side][1] = quad_scale(p, 1);
        for (int i = 0; i < 8; i++)
            q[side][i] = k[side][i % 2] * (p[i] - p[i % 2]);
    }
    quad a, b;
    quad_frame(&a, q[0], 1.0);
    quad_frame(&b, q[1], 1.0);
    if (!quad_general(&a, tol) || !quad_general(&b, tol))
        return P2_EDEGENERATE;
    p2_mat3 hc;
    quad_solve(&hc, &a, &b, q[0], q[1], 1.0, 1.0);
    const double ks[2] = {k[0][0], k[0][1]}, kd[2] = {k[1][0], k[1][1]};
    /* Hc Ss: column j < 2 scaled by ks[j]; column 2 = Hc (-ks p0, 1) */
    p2_mat3 r;
    for (int i = 0; i < 3; i++) {
        r.m[i][0] = hc.m[i][0] * ks[0];
        r.m[i][1] = hc.m[i][1] * ks[1];
        r.m[i][2] = hc.m[i][2] - r.m[i][0] * src[0] - r.m[i][1] * src[1];
    }
    /* Sd^-1 (Hc Ss): row i < 2 = row i / kd[i] + p0'_i row 2 */
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 3; j++)
            r.m[i][j] = r.m[i][j] / kd[i] + dst[i] * r.m[2][j];
    if (!(p2__max_abs9(&r) > 0.0))
        return P2_EDEGENERATE;
    return p2__put_finite(&h->m[0][0], &r.m[0][0], 9, P2_EDEGENERATE); /* after every read */
}


/*
 * The fast path: the solve without rescaling, when the data are in a range
 * where that is as accurate as the rescaled path.  Per quadruple, with
 * S = |c_0| + ... + |c_7| its 8 coordinates and a the area sum of
 * quad_general, it is taken when
 *
 *     S <= 2^66   and   every |area| > tol a + 2^-64
 *
 * (the areas are the doubled ones, det X and l, as everywhere here),
 *
 * the second being the general-position test with a floor added (it
 * implies that test, so a failure of the fast test only sends the decision
 * to the slow path, which makes it again exactly).  Why these bounds:
 *
 *  - Overflow.  Every |c| <= B = 2^67 (S itself may have rounded up to
 *    2^66), the translated coordinates are <= D = 2B, the areas <= 8 D^2,
 *    the k of quad_solve <= 32 D^6, its rows r <= 64 D^7, Hc <= 128 D^8
 *    and the entries of H <= 160 D^9 < 2^621: nothing can overflow.
 *  - Underflow.  A result that underflows is off by less than 2^-1074.
 *    Carried to H through the later factors (two areas, a coordinate of
 *    each side and the two translations) that is at most 2^10 D^8 2^-1074
 *    per operation, below 2^-500 for all of them together.  The rounding
 *    error bound of H is already at least eps |k0 det| >= eps (2^-64)^4 =
 *    2^-309 (h22 sums r02 = k0 det, a product of four areas each above
 *    2^-64): the underflows add less than 2^-190 of it.
 *
 * So on the fast path the result is that of the rescaled path up to a
 * power of 2 and rounding, without the check of the result that it would
 * otherwise need.  NaN or infinity anywhere in a quadruple poisons at
 * least one of its areas (every area involves q0 and two of the others),
 * a NaN area fails every comparison and an infinite coordinate fails the
 * bound on S: so the finite check, which must decide the code of a
 * failure, is needed only on the slow path.  The codes are those of
 * checking first.
 */
#define P2_4PT_SUM_MAX 0x1p66
#define P2_4PT_AREA_MIN 0x1p-64

/*
 * The fast test with the two quadruples side by side in the two lanes of
 * a vector of doubles (the compilers' portable vector extension; SSE2 on
 * x86-64, NEON on arm64): the operations of quad_frame, and the bounds
 * above, done for the source and the destination at once.
 */
typedef p2_v2d v2;
typedef p2_v2l v2l;

P2_INLINE v2 v2_abs(v2 x)
{
    const v2l mask = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
    return (v2)((v2l)x & mask);
}

P2_INLINE int quad_pair(quad *a, quad *b, const double *src, const double *dst, double tol)
{
    v2 p0x = {src[0], dst[0]}, p0y = {src[1], dst[1]};
    v2 c1x = {src[2], dst[2]}, c1y = {src[3], dst[3]};
    v2 c2x = {src[4], dst[4]}, c2y = {src[5], dst[5]};
    v2 c3x = {src[6], dst[6]}, c3y = {src[7], dst[7]};
    v2 sum = ((v2_abs(p0x) + v2_abs(p0y)) + (v2_abs(c1x) + v2_abs(c1y)))
           + ((v2_abs(c2x) + v2_abs(c2y)) + (v2_abs(c3x) + v2_abs(c3y)));
    v2 x1 = c1x - p0x, y1 = c1y - p0y;
    v2 x2 = c2x - p0x, y2 = c2y - p0y;
    v2 x3 = c3x - p0x, y3 = c3y - p0y;
    v2 det = x1 * y2 - y1 * x2;
    v2 l0 = (x1 - x3) * (y2 - y3) - (y1 - y3) * (x2 - x3);
    v2 l1 = x3 * y2 - y3 * x2;
    v2 l2 = x1 * y3 - y1 * x3;
    v2 ad = v2_abs(det), a0 = v2_abs(l0), a1 = v2_abs(l1), a2 = v2_abs(l2);
    v2 lim = tol * ((ad + a0) + (a1 + a2)) + P2_4PT_AREA_MIN;
    v2l ok = (ad > lim) & (a0 > lim) & (a1 > lim) & (a2 > lim) & (sum <= P2_4PT_SUM_MAX);
    a->x1 = x1[0], a->y1 = y1[0], a->x2 = x2[0], a->y2 = y2[0];
    b->x1 = x1[1], b->y1 = y1[1], b->x2 = x2[1], b->y2 = y2[1];
    a->det = det[0], a->l[0] = l0[0], a->l[1] = l1[0], a->l[2] = l2[0];
    b->det = det[1], b->l[0] = l0[1], b->l[1] = l1[1], b->l[2] = l2[1];
    return (ok[0] & ok[1]) != 0;
}

/*
 * GCC's superword vectoriser pairs the scalars of the solve into vectors
 * at the cost of more shuffles than it saves (and of spills): off for the
 * one function (P2_NO_SLP), which is 1.1 ns (7 %) faster for it.  And the
 * whole function is compiled three times on x86-64 Linux with GCC
 * (P2_CLONES_V4): for x86-64-v4 (the AVX-512 encodings: 32 vector
 * registers, no spill; 15.2 ns instead of 16.6 in bench_estimate_opencv),
 * x86-64-v3 and the baseline, with the same bits.
 */

/* the rescaled slow path, then the sign rule on the points as they were
 * (h may alias src) */
P2_COLD static int quad_retry(p2_mat3 *h, const double *src, const double *dst, double tol)
{
    double x[8];
    memcpy(x, src, sizeof x);
    int rc = quad_rescaled(h, src, dst, tol);
    if (rc == P2_OK)
        (void)p2__orient(h, 4, x);
    return rc;
}

/* the oriented solve, inline in its two entry points */
P2_INLINE int quad_oriented(p2_mat3 *h, const double *src, const double *dst, double tol)
{
    /* P2_REQUIRE_TOL in two comparisons: NaN fails both */
    P2_REQUIRE(tol >= 0.0 && tol <= DBL_MAX);
    quad a, b;
    if (!P2_LIKELY(quad_pair(&a, &b, src, dst, tol)))
        return quad_retry(h, src, dst, tol);
    /* nothing can fail from here.  The solve in registers, the sign rule
     * (orient.h) on its entries and the source points, read before h is
     * written (h may alias them), then h */
    p2_mat3 r;
    quad_solve(&r, &a, &b, src, dst, 1.0, 1.0);
    p2__orient_put4(h, &r, src);
    return P2_OK;
}

P2_NO_SLP P2_CLONES_V4 int p2__homography_4pt_oriented(p2_mat3 *h, const double src[8],
                                                        const double dst[8], double tol)
{
    return quad_oriented(h, src, dst, tol);
}

/* the oriented solve, then the natural form's scale (orient.h) for the
 * four points, h written last (it may alias src) */
P2_NO_SLP P2_CLONES_V4 P2_API int p2_homography_4pt(p2_mat3 *h, const double src[8],
                                                    const double dst[8], double tol)
{
    P2_REQUIRE(h && src && dst);
    p2_mat3 o;
    int rc = quad_oriented(&o, src, dst, tol);
    if (P2_LIKELY(rc == P2_OK) && P2_LIKELY((rc = p2__natural_scale_fast(&o, 4, src, tol)) == P2_OK))
        *h = o;
    return rc;
}
