/* test_estimate.c — conditioning, the 4-point homography and the DLT. */
#include <float.h>
#include <string.h>

#include "testutil.h"

/*
 * Exact data: the conditioned system's condition number sigma_1 / sigma_8
 * is below 1e3 for the configurations drawn here, so the recovered H is
 * exact to about 1e3 eps ~ 2e-13; the bound required of every estimator
 * is 1e-9 (relative, as points of P^8), which leaves room for the
 * denormalisation at extreme scales without being loose enough to hide a
 * wrong equation (an error there is O(1)).
 */
#define TOL_EXACT 1e-9
#define TOL_RANK 1e-10 /* rank threshold passed to the estimators */

static const size_t sizes[] = {4, 8, 64, 1024};

/* x' = H x for n points; 0 if one maps to (or near) infinity */
static int t_map(const p2_mat3 *h, size_t n, const double *src, double *dst)
{
    for (size_t i = 0; i < n; i++) {
        double x = src[2 * i], y = src[2 * i + 1];
        double u = h->m[0][0] * x + h->m[0][1] * y + h->m[0][2];
        double v = h->m[1][0] * x + h->m[1][1] * y + h->m[1][2];
        double z = h->m[2][0] * x + h->m[2][1] * y + h->m[2][2];
        if (fabs(z) < 1e-3 * (fabs(u) + fabs(v) + fabs(z)))
            return 0;
        dst[2 * i] = u / z;
        dst[2 * i + 1] = v / z;
    }
    return 1;
}

static void t_points(t_rng *r, size_t n, double *xy, double lo, double hi)
{
    for (size_t i = 0; i < 2 * n; i++)
        xy[i] = t_uniform(r, lo, hi);
}

/* a random homography and n source points in [-1, 1]^2 whose images are finite */
static void t_problem(t_rng *r, p2_mat3 *h, size_t n, double *src, double *dst)
{
    do {
        *h = t_homography(r);
        t_points(r, n, src, -1, 1);
    } while (!t_map(h, n, src, dst));
}

static int t_finite_nonzero(const p2_mat3 *e)
{
    double s = 0;
    for (int k = 0; k < 9; k++) {
        if (!isfinite(e->m[k / 3][k % 3]))
            return 0;
        s += fabs(e->m[k / 3][k % 3]);
    }
    return s > 0;
}

/* ---- conditioning --------------------------------------------------- */

static void test_normalize_points(void)
{
    t_rng r = {101};
    const double scales[] = {1e-6, 1.0, 1e8};
    for (size_t k = 0; k < 3; k++)
        for (int trial = 0; trial < 50; trial++) {
            double xy[2 * 40], w[40];
            t_points(&r, 40, xy, -scales[k], scales[k]);
            for (int i = 0; i < 80; i++)
                xy[i] += 3.0 * scales[k];
            for (int i = 0; i < 40; i++)
                w[i] = t_uniform(&r, 0.5, 2.0);
            for (int weighted = 0; weighted < 2; weighted++) {
                const double *wp = weighted ? w : NULL;
                p2_mat3 t;
                CU_ASSERT_EQUAL_FATAL(p2_normalize_points(&t, 40, xy, wp), P2_OK);
                /* a similarity: t = [s 0 tx; 0 s ty; 0 0 1] */
                CU_ASSERT_EQUAL(t.m[0][0], t.m[1][1]);
                CU_ASSERT_EQUAL(t.m[0][1], 0.0);
                CU_ASSERT_EQUAL(t.m[2][2], 1.0);
                /* weighted centroid -> 0, weighted mean distance -> sqrt 2
                 * (to rounding of sums of 40 terms of magnitude ~4) */
                double sw = 0, mx = 0, my = 0, d = 0;
                for (int i = 0; i < 40; i++) {
                    double wi = wp ? wp[i] : 1.0;
                    double u = t.m[0][0] * xy[2 * i] + t.m[0][2];
                    double v = t.m[1][1] * xy[2 * i + 1] + t.m[1][2];
                    sw += wi;
                    mx += wi * u;
                    my += wi * v;
                    d += wi * sqrt(u * u + v * v);
                }
                CU_ASSERT(fabs(mx / sw) < 1e-12);
                CU_ASSERT(fabs(my / sw) < 1e-12);
                CU_ASSERT_DOUBLE_EQUAL(d / sw, sqrt(2.0), 1e-12);
            }
        }
}

static void test_normalize_points_bad(void)
{
    double xy[8] = {1, 2, 1, 2, 1, 2, 1, 2}, w[4] = {1, 1, 1, 1};
    p2_mat3 t, keep;
    memset(&t, 0x42, sizeof t);
    keep = t;
    /* all points coincide, at any scale */
    T_STATUS(p2_normalize_points(&t, 4, xy, NULL), P2_EDEGENERATE);
    double big[8] = {1e8, 1e8, 1e8, 1e8, 1e8, 1e8, 1e8, 1e8};
    T_STATUS(p2_normalize_points(&t, 4, big, NULL), P2_EDEGENERATE);
    /* spread below the rounding level of the position */
    double tight[4] = {1e8, 1e8, 1e8 + 1e-9, 1e8};
    T_STATUS(p2_normalize_points(&t, 2, tight, NULL), P2_EDEGENERATE);
    /* a tiny valid cloud is not degenerate */
    double tiny[4] = {1e-6, 2e-6, 3e-6, 1e-6};
    CU_ASSERT_EQUAL(p2_normalize_points(&t, 2, tiny, NULL), P2_OK);
    /* centroid (2e-6, 1.5e-6), both points at sqrt(1.25) 1e-6 from it */
    CU_ASSERT(fabs(t.m[0][0] / (sqrt(2.0) / (sqrt(1.25) * 1e-6)) - 1.0) < 1e-14);
    t = keep;
    /* only one point has positive weight, or none */
    double two[8] = {0, 0, 1, 0, 0, 1, 1, 1}, w1[4] = {0, 3, 0, 0}, w0[4] = {0};
    T_STATUS(p2_normalize_points(&t, 4, two, w1), P2_EDEGENERATE);
    T_STATUS(p2_normalize_points(&t, 4, two, w0), P2_EDEGENERATE);
    T_STATUS(p2_normalize_points(NULL, 4, two, NULL), P2_EINVAL);
    T_STATUS(p2_normalize_points(&t, 4, NULL, NULL), P2_EINVAL);
    T_STATUS(p2_normalize_points(&t, 0, two, NULL), P2_EINVAL);
    w[2] = -1.0;
    T_STATUS(p2_normalize_points(&t, 4, two, w), P2_EINVAL);
    w[2] = NAN;
    T_STATUS(p2_normalize_points(&t, 4, two, w), P2_ENONFINITE);
    two[5] = INFINITY;
    T_STATUS(p2_normalize_points(&t, 4, two, NULL), P2_ENONFINITE);
    T_UNTOUCHED(&t, &keep);
}

/* ---- the 4-point homography ---------------------------------------- */

static void test_4pt_exact(void)
{
    t_rng r = {102};
    for (int k = 0; k < 1000; k++) {
        p2_mat3 h, e, inv;
        double src[8], dst[8];
        t_problem(&r, &h, 4, src, dst);
        int rc = p2_homography_4pt(&e, src, dst, TOL_RANK);
        CU_ASSERT_EQUAL_FATAL(rc, P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
        /* a representative of finite, non-zero scale (not normalised) */
        CU_ASSERT(t_norm_mat3(&e) > 0 && t_norm_mat3(&e) < INFINITY);
        /* swapping src and dst gives the inverse */
        CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&inv, dst, src, TOL_RANK), P2_OK);
        p2_mat3 hinv = t_inverse(&h);
        CU_ASSERT(T_PROJ_DIST_MAT3(&inv, &hinv) < TOL_EXACT);
    }
}

/* far from unit scale the products of eight coordinates leave the range
 * of double: the rescaled path must take over, exactly */
static void test_4pt_extreme_scales(void)
{
    t_rng r = {111};
    const double ks[] = {1e-150, 1e-40, 1e40, 1e150};
    for (int trial = 0; trial < 100; trial++) {
        p2_mat3 h, e;
        double src[8], dst[8], ss[8], sd[8];
        t_problem(&r, &h, 4, src, dst);
        double k = ks[trial % 4];
        for (int i = 0; i < 8; i++) {
            ss[i] = k * src[i];
            sd[i] = k * dst[i];
        }
        CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&e, ss, sd, TOL_RANK), P2_OK);
        CU_ASSERT(t_finite_nonzero(&e));
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                e.m[i][j] *= (i < 2 ? 1.0 / k : 1.0) * (j < 2 ? k : 1.0);
        CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
    }
}

/*
 * e, estimated from src scaled by ks and dst by kd (powers of 2), back to
 * the frame of the unscaled data: diag(1/kd, 1/kd, 1) e diag(ks, ks, 1),
 * first brought to a largest entry in [1/2, 1) by a power of 2 so that
 * nothing overflows.  All exact.
 */
static void t_unscale(p2_mat3 *e, double ks, double kd)
{
    double m = 0;
    for (int k = 0; k < 9; k++)
        m = fmax(m, fabs(e->m[k / 3][k % 3]));
    int x;
    frexp(m, &x);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            e->m[i][j] = ldexp(e->m[i][j], -x) * (i < 2 ? 1.0 / kd : 1.0) * (j < 2 ? ks : 1.0);
}

static void t_scaled(double *out, const double *p, double k)
{
    for (int i = 0; i < 8; i++)
        out[i] = k * p[i];
}

/*
 * The solve without rescaling is taken when each quadruple's 8 coordinates
 * sum to at most 2^66 in magnitude and every triangle area is above
 * tol (sum of the areas) + 2^-64; otherwise the rescaled path.  Scaling
 * the data by powers of 2 across those edges, on either side, must give
 * the same H (up to the scaling, undone exactly) and the same codes.
 * The unit square has coordinate sum 4 and its four areas are 1: scaled by
 * 2^64 it sits exactly on the first edge (sum 2^66, fast path), by 2^65
 * beyond it (sum 2^67); scaled by 2^-31 its areas are 2^-62, above the
 * floor (fast path), by 2^-32 they are 2^-64, on the floor (refused by the
 * strict test: rescaled path).  The data are small integers and the
 * scalings exact, so every path computes H = [2 0 0; 0 2 0; 1 0 1] to
 * within rounding of a few operations: 1e-15.
 */
static void test_4pt_range_edges(void)
{
    const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    const double img[8] = {0, 0, 1, 0, 1, 1, 0, 2};
    const double col[8] = {0, 0, 1, 0, 2, 0, 0, 1};
    const p2_mat3 h = {{{2, 0, 0}, {0, 2, 0}, {1, 0, 1}}};
    const p2_mat3 hinv = t_inverse(&h);
    const double ks[] = {0x1p64, 0x1p65, 0x1p-31, 0x1p-32};
    const double tols[] = {0.0, TOL_RANK};
    for (size_t k = 0; k < sizeof ks / sizeof ks[0]; k++)
        for (size_t t = 0; t < 2; t++) {
            double s[8], bad[8];
            p2_mat3 e, keep;
            t_scaled(s, sq, ks[k]);
            /* the source side at the edge */
            CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&e, s, img, tols[t]), P2_OK);
            CU_ASSERT(t_finite_nonzero(&e));
            t_unscale(&e, ks[k], 1.0);
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < 1e-15);
            /* the destination side at the edge */
            CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&e, img, s, tols[t]), P2_OK);
            CU_ASSERT(t_finite_nonzero(&e));
            t_unscale(&e, 1.0, ks[k]);
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &hinv) < 1e-15);
            /* both sides at the edge */
            CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&e, s, s, tols[t]), P2_OK);
            t_unscale(&e, ks[k], ks[k]);
            const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &eye) < 1e-15);
            /* the codes: collinear, NaN and infinity at the same scales */
            memset(&e, 0x33, sizeof e);
            keep = e;
            t_scaled(bad, col, ks[k]);
            T_STATUS(p2_homography_4pt(&e, bad, s, tols[t]), P2_EDEGENERATE);
            T_STATUS(p2_homography_4pt(&e, s, bad, tols[t]), P2_EDEGENERATE);
            for (int i = 0; i < 8; i++) {
                memcpy(bad, s, sizeof bad);
                bad[i] = i % 2 ? NAN : INFINITY;
                T_STATUS(p2_homography_4pt(&e, bad, s, tols[t]), P2_ENONFINITE);
                T_STATUS(p2_homography_4pt(&e, s, bad, tols[t]), P2_ENONFINITE);
                /* a collinear quadruple with a NaN: the NaN decides */
                t_scaled(bad, col, ks[k]);
                bad[i] = NAN;
                T_STATUS(p2_homography_4pt(&e, bad, s, tols[t]), P2_ENONFINITE);
                T_STATUS(p2_homography_4pt(&e, s, bad, tols[t]), P2_ENONFINITE);
            }
            T_UNTOUCHED(&e, &keep);
        }
}

/*
 * Random problems (source in [-1, 1]^2) with each side scaled by its own
 * power of 2 from 2^-80 to 2^80: the sweep crosses both edges of the
 * unrescaled path on each side, and every combination must recover H.
 * The scalings are exact, so the bound is that of test_4pt_exact.
 */
static void test_4pt_scale_sweep(void)
{
    t_rng r = {112};
    for (int trial = 0; trial < 8; trial++) {
        p2_mat3 h, e;
        double src[8], dst[8], ss[8], sd[8];
        t_problem(&r, &h, 4, src, dst);
        for (int es = -80; es <= 80; es += 4)
            for (int ed = -80; ed <= 80; ed += 4) {
                double ks = ldexp(1.0, es + trial % 4), kd = ldexp(1.0, ed - trial % 4);
                t_scaled(ss, src, ks);
                t_scaled(sd, dst, kd);
                CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&e, ss, sd, TOL_RANK), P2_OK);
                CU_ASSERT(t_finite_nonzero(&e));
                t_unscale(&e, ks, kd);
                CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
            }
    }
}

/* HZ example 2.12's configuration: a unit square onto a quadrilateral */
static void test_4pt_vector(void)
{
    const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    const double same[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    p2_mat3 e, eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    CU_ASSERT_EQUAL(p2_homography_4pt(&e, sq, same, TOL_RANK), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &eye) < 1e-15);
    /* x' = 2x / (x + 1), y' = 2y / (x + 1): H = [2 0 0; 0 2 0; 1 0 1] */
    const double img[8] = {0, 0, 1, 0, 1, 1, 0, 2};
    p2_mat3 h = {{{2, 0, 0}, {0, 2, 0}, {1, 0, 1}}};
    CU_ASSERT_EQUAL(p2_homography_4pt(&e, sq, img, TOL_RANK), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < 1e-15);
}

/* a rectangle 1e-200 thin onto the unit square and back: the slow path
 * scales x and y separately, so the areas do not underflow to a zero H */
static void test_4pt_thin_rectangle(void)
{
    const double thin[8] = {0, 0, 1, 0, 1, 1e-200, 0, 1e-200};
    const double square[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    const double tols[2] = {0.0, 1e-10};
    for (int t = 0; t < 2; t++)
        for (int dir = 0; dir < 2; dir++) {
            const double *src = dir ? square : thin, *dst = dir ? thin : square;
            p2_mat3 h;
            CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&h, src, dst, tols[t]), P2_OK);
            for (int i = 0; i < 4; i++) {
                p2_vec3 x = {{src[2 * i], src[2 * i + 1], 1}}, y;
                CU_ASSERT_EQUAL_FATAL(p2_mat3_mul_vec(&y, &h, &x), P2_OK);
                CU_ASSERT(y.v[2] != 0.0);
                /* each coordinate to a few ulps of its own size */
                CU_ASSERT(fabs(y.v[0] / y.v[2] - dst[2 * i]) <= 1e-15 * fmax(1.0, fabs(dst[2 * i])));
                CU_ASSERT(fabs(y.v[1] / y.v[2] - dst[2 * i + 1]) <= 1e-14 * fabs(dst[2 * i + 1]) + 1e-300);
            }
        }
}

static void test_4pt_degenerate(void)
{
    const double good[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    /* three collinear: (0,0), (1,0), (2,0) */
    const double col[8] = {0, 0, 1, 0, 2, 0, 0, 1};
    const double coin[8] = {0, 0, 1, 0, 1, 0, 0, 1};
    const double near[8] = {0, 0, 1, 0, 2, 1e-9, 0, 1};
    p2_mat3 e, keep;
    memset(&e, 0x11, sizeof e);
    keep = e;
    T_STATUS(p2_homography_4pt(&e, col, good, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_homography_4pt(&e, good, col, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_homography_4pt(&e, coin, good, 0.0), P2_EDEGENERATE);
    T_STATUS(p2_homography_4pt(&e, good, coin, 0.0), P2_EDEGENERATE);
    /* nearly collinear: refused at tol 1e-8 (area ratio ~5e-10), not at 1e-11 */
    T_STATUS(p2_homography_4pt(&e, near, good, 1e-8), P2_EDEGENERATE);
    T_UNTOUCHED(&e, &keep);
    CU_ASSERT_EQUAL(p2_homography_4pt(&e, near, good, 1e-11), P2_OK);
    /* the test is a ratio of areas: scale and translation do not change it */
    double colbig[8];
    for (int i = 0; i < 8; i++)
        colbig[i] = 1e8 + 1e8 * col[i];
    T_STATUS(p2_homography_4pt(&e, colbig, good, TOL_RANK), P2_EDEGENERATE);
}

static void test_4pt_bad_input(void)
{
    double a[8] = {0, 0, 1, 0, 1, 1, 0, 1}, b[8] = {0, 0, 2, 0, 2, 2, 0, 2};
    p2_mat3 e, keep;
    memset(&e, 0x22, sizeof e);
    keep = e;
    T_STATUS(p2_homography_4pt(NULL, a, b, 0.0), P2_EINVAL);
    T_STATUS(p2_homography_4pt(&e, NULL, b, 0.0), P2_EINVAL);
    T_STATUS(p2_homography_4pt(&e, a, NULL, 0.0), P2_EINVAL);
    T_STATUS(p2_homography_4pt(&e, a, b, -1.0), P2_EINVAL);
    T_STATUS(p2_homography_4pt(&e, a, b, NAN), P2_EINVAL);
    for (int k = 0; k < 8; k++) {
        double c[8];
        memcpy(c, a, sizeof c);
        c[k] = k % 2 ? NAN : -INFINITY;
        T_STATUS(p2_homography_4pt(&e, c, b, 0.0), P2_ENONFINITE);
        T_STATUS(p2_homography_4pt(&e, b, c, 0.0), P2_ENONFINITE);
    }
    T_UNTOUCHED(&e, &keep);
}

/* ---- the DLT -------------------------------------------------------- */

static void test_dlt_exact(void)
{
    t_rng r = {103};
    static double src[2 * 1024], dst[2 * 1024];
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        size_t n = sizes[k];
        for (int trial = 0; trial < 50; trial++) {
            p2_mat3 h, e, inv;
            t_problem(&r, &h, n, src, dst);
            p2_dlt_info info = {sizeof info, -1, -1, -1, -1};
            CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, &info, n, src, dst, NULL, TOL_RANK), P2_OK);
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
            /* exact data: one vanishing singular value, rank 8 */
            CU_ASSERT(info.sigma_min <= 1e-12 * info.sigma_max);
            CU_ASSERT(info.sigma_next > 1e-4 * info.sigma_max);
            CU_ASSERT(info.sigma_next >= info.sigma_min);
            CU_ASSERT_EQUAL(info.rank, 8);
            CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&inv, NULL, n, dst, src, NULL, TOL_RANK), P2_OK);
            p2_mat3 hinv = t_inverse(&h);
            CU_ASSERT(T_PROJ_DIST_MAT3(&inv, &hinv) < TOL_EXACT);
            if (n == 4) {
                p2_mat3 f;
                CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&f, src, dst, TOL_RANK), P2_OK);
                CU_ASSERT(T_PROJ_DIST_MAT3(&e, &f) < TOL_EXACT);
            }
        }
    }
}

/* the source scaled by k: H_k = H diag(1/k, 1/k, 1); dst by k too: S H S^-1 */
static void test_dlt_scales(void)
{
    t_rng r = {104};
    const double ks[] = {1e-6, 1e8};
    static double src[2 * 200], dst[2 * 200], ss[2 * 200], sd[2 * 200];
    for (int kk = 0; kk < 2; kk++)
        for (int trial = 0; trial < 50; trial++) {
            double k = ks[kk];
            size_t n = trial % 2 ? 200 : 4;
            p2_mat3 h, e, f;
            t_problem(&r, &h, n, src, dst);
            for (size_t i = 0; i < 2 * n; i++) {
                ss[i] = k * src[i];
                sd[i] = k * dst[i];
            }
            CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, NULL, n, ss, sd, NULL, TOL_RANK), P2_OK);
            if (n == 4)
                CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&f, ss, sd, TOL_RANK), P2_OK);
            /* back to unit scale: S^-1 E S with S = diag(k, k, 1) */
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    double c = (i < 2 ? 1.0 / k : 1.0) * (j < 2 ? k : 1.0);
                    e.m[i][j] *= c;
                    f.m[i][j] *= c;
                }
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
            if (n == 4)
                CU_ASSERT(T_PROJ_DIST_MAT3(&f, &h) < TOL_EXACT);
        }
}

/* the largest coordinate error of x' = H x over n points, evaluated in double */
static double t_transfer(const p2_mat3 *e, size_t n, const double *src, const double *dst)
{
    double worst = 0;
    for (size_t i = 0; i < n; i++) {
        const double *x = src + 2 * i;
        double z = e->m[2][0] * x[0] + e->m[2][1] * x[1] + e->m[2][2];
        double u = (e->m[0][0] * x[0] + e->m[0][1] * x[1] + e->m[0][2]) / z;
        double v = (e->m[1][0] * x[0] + e->m[1][1] * x[1] + e->m[1][2]) / z;
        worst = fmax(worst, fmax(fabs(u - dst[2 * i]), fabs(v - dst[2 * i + 1])));
    }
    return worst;
}

/*
 * Far from the origin: a unit cloud around (1e6, -1e6).  The truth there,
 * T H T^-1, has entries from 1 to 1e12; merely rounding its entries to
 * double and applying it to points of magnitude 1e6 costs ~eps 1e12 / 1e6
 * ~ 1e-4 in the image, so neither an entry-wise comparison nor an absolute
 * bound measures the estimator.  The fair bound is the truth's own: the
 * estimate must transfer the points within a few times the error of the
 * exact H rounded to this frame (a 10x margin for the DLT's own rounding).
 */
static void test_dlt_offset(void)
{
    t_rng r = {105};
    double src[2 * 50], dst[2 * 50];
    const p2_mat3 t = {{{1, 0, 1e6}, {0, 1, -1e6}, {0, 0, 1}}};
    const p2_mat3 tinv = {{{1, 0, -1e6}, {0, 1, 1e6}, {0, 0, 1}}};
    for (int trial = 0; trial < 50; trial++) {
        p2_mat3 h, e, ht, th;
        t_problem(&r, &h, 50, src, dst);
        for (int i = 0; i < 50; i++) {
            src[2 * i] += 1e6;
            src[2 * i + 1] -= 1e6;
            dst[2 * i] += 1e6;
            dst[2 * i + 1] -= 1e6;
        }
        CU_ASSERT_EQUAL(p2_mat3_mul(&ht, &h, &tinv), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&th, &t, &ht), P2_OK);
        /* P2_OK only with the images right to 1e-6 of the spread (about
         * 1 here), else P2_ERANGE: H at unit norm cannot carry a strong
         * perspective 1e6 spreads away (p2_homography_dlt(3), Range) */
        int rc = p2_homography_dlt(&e, NULL, 50, src, dst, NULL, TOL_RANK);
        CU_ASSERT(rc == P2_OK || rc == P2_ERANGE);
        if (rc != P2_OK)
            continue;
        double floor = t_transfer(&th, 50, src, dst);
        CU_ASSERT(t_transfer(&e, 50, src, dst) <= 10 * floor + 1e-9);
        CU_ASSERT(t_transfer(&e, 50, src, dst) <= 1e-5);
    }
}

/* h33 = 0: the origin maps to infinity; H is still recovered exactly */
static void test_dlt_h33_zero(void)
{
    p2_mat3 h = {{{1, 0, 1}, {0, 1, 0}, {1, 1, 0}}}, e, f;
    t_rng r = {106};
    double src[2 * 64], dst[2 * 64];
    for (int i = 0; i < 64; i++) {
        src[2 * i] = t_uniform(&r, 0.5, 2);
        src[2 * i + 1] = t_uniform(&r, 0.5, 2);
    }
    CU_ASSERT_FATAL(t_map(&h, 64, src, dst));
    CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, NULL, 64, src, dst, NULL, TOL_RANK), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
    CU_ASSERT(fabs(e.m[2][2]) < TOL_EXACT);
    CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&f, src, dst, TOL_RANK), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&f, &h) < TOL_EXACT);
}

static void test_dlt_weights(void)
{
    t_rng r = {107};
    double src[2 * 30], dst[2 * 30], w[30];
    for (int trial = 0; trial < 50; trial++) {
        p2_mat3 h, e1, e2, e3, e4;
        t_problem(&r, &h, 30, src, dst);
        /* noise, so that the weights matter */
        for (int i = 0; i < 60; i++)
            dst[i] += 1e-3 * t_normal(&r);
        for (int i = 0; i < 30; i++)
            w[i] = 1.0;
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e1, NULL, 30, src, dst, NULL, TOL_RANK), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e2, NULL, 30, src, dst, w, TOL_RANK), P2_OK);
        /* unit weights are no weights */
        CU_ASSERT(T_PROJ_DIST_MAT3(&e1, &e2) < 1e-14);
        /* only the ratios of the weights matter */
        for (int i = 0; i < 30; i++)
            w[i] = t_uniform(&r, 0.1, 10);
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e3, NULL, 30, src, dst, w, TOL_RANK), P2_OK);
        for (int i = 0; i < 30; i++)
            w[i] *= 1e6;
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e4, NULL, 30, src, dst, w, TOL_RANK), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&e3, &e4) < 1e-12);
        /* a zero weight removes a point: a gross outlier does not matter */
        t_problem(&r, &h, 30, src, dst);
        dst[0] += 5.0;
        for (int i = 0; i < 30; i++)
            w[i] = i == 0 ? 0.0 : 1.0;
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e1, NULL, 30, src, dst, w, TOL_RANK), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&e1, &h) < TOL_EXACT);
    }
}

static void test_dlt_noise_rank(void)
{
    t_rng r = {108};
    double src[2 * 100], dst[2 * 100];
    p2_mat3 h, e;
    t_problem(&r, &h, 100, src, dst);
    for (int i = 0; i < 200; i++)
        dst[i] += 1e-3 * t_normal(&r);
    p2_dlt_info info = {sizeof info, 0, 0, 0, 0};
    CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, &info, 100, src, dst, NULL, TOL_RANK), P2_OK);
    /* noisy data: no exact solution, full rank 9; sigma_min of the order
     * of the noise in conditioned units times sqrt(n) */
    CU_ASSERT_EQUAL(info.rank, 9);
    CU_ASSERT(info.sigma_min > 1e-6 * info.sigma_max);
    CU_ASSERT(info.sigma_min < info.sigma_next);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < 1e-2);
}

static void test_dlt_degenerate(void)
{
    t_rng r = {109};
    double src[2 * 12], dst[2 * 12];
    p2_mat3 h, e, keep;
    /* compared bytewise below: the padding is zeroed too */
    p2_dlt_info info, ikeep;
    memset(&info, 0, sizeof info);
    info.size = sizeof info;
    info.sigma_min = info.sigma_next = info.sigma_max = 7;
    info.rank = 7;
    memcpy(&ikeep, &info, sizeof info);
    memset(&e, 0x33, sizeof e);
    keep = e;
    t_problem(&r, &h, 3, src, dst);
    /* three distinct points plus copies: rank 6 < 8 */
    for (int i = 3; i < 12; i++) {
        src[2 * i] = src[2 * (i % 3)];
        src[2 * i + 1] = src[2 * (i % 3) + 1];
        dst[2 * i] = dst[2 * (i % 3)];
        dst[2 * i + 1] = dst[2 * (i % 3) + 1];
    }
    T_STATUS(p2_homography_dlt(&e, &info, 12, src, dst, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_homography_dlt(&e, &info, 12, src, dst, NULL, 1e-14), P2_EDEGENERATE);
    /* all points on one line */
    for (int i = 0; i < 12; i++) {
        double t = t_uniform(&r, -1, 1);
        src[2 * i] = t;
        src[2 * i + 1] = 2 * t - 1;
    }
    CU_ASSERT_FATAL(t_map(&h, 12, src, dst));
    T_STATUS(p2_homography_dlt(&e, &info, 12, src, dst, NULL, TOL_RANK), P2_EDEGENERATE);
    /* four points, three collinear in the source only */
    const double col[8] = {0, 0, 1, 0, 2, 0, 0, 1}, sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    T_STATUS(p2_homography_dlt(&e, &info, 4, col, sq, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_homography_dlt(&e, &info, 4, sq, col, NULL, TOL_RANK), P2_EDEGENERATE);
    /* all coincide */
    const double same[8] = {3, 3, 3, 3, 3, 3, 3, 3};
    T_STATUS(p2_homography_dlt(&e, &info, 4, same, sq, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_homography_dlt(&e, &info, 4, sq, same, NULL, TOL_RANK), P2_EDEGENERATE);
    /* only three points with a positive weight */
    const double w3[4] = {1, 1, 1, 0};
    const double quad[8] = {0, 0, 1, 0, 1, 1, 0, 2};
    T_STATUS(p2_homography_dlt(&e, &info, 4, sq, quad, w3, TOL_RANK), P2_EDEGENERATE);
    T_UNTOUCHED(&e, &keep);
    T_UNTOUCHED(&info, &ikeep);
}

static void test_dlt_bad_input(void)
{
    double a[8] = {0, 0, 1, 0, 1, 1, 0, 1}, b[8] = {0, 0, 2, 0, 2, 2, 0, 3}, w[4] = {1, 1, 1, 1};
    double a_copy[8], b_copy[8], w_copy[4];
    memcpy(a_copy, a, sizeof a);
    memcpy(b_copy, b, sizeof b);
    memcpy(w_copy, w, sizeof w);
    p2_mat3 e, keep;
    /* compared bytewise below: the padding is zeroed too */
    p2_dlt_info info, ikeep;
    memset(&info, 0, sizeof info);
    info.size = sizeof info;
    info.sigma_min = info.sigma_next = info.sigma_max = 5;
    info.rank = 5;
    memcpy(&ikeep, &info, sizeof info);
    memset(&e, 0x44, sizeof e);
    keep = e;
    T_STATUS(p2_homography_dlt(NULL, NULL, 4, a, b, NULL, 0.0), P2_EINVAL);
    T_STATUS(p2_homography_dlt(&e, &info, 4, NULL, b, NULL, 0.0), P2_EINVAL);
    T_STATUS(p2_homography_dlt(&e, &info, 4, a, NULL, NULL, 0.0), P2_EINVAL);
    T_STATUS(p2_homography_dlt(&e, &info, 3, a, b, NULL, 0.0), P2_EINVAL);
    T_STATUS(p2_homography_dlt(&e, &info, 0, a, b, NULL, 0.0), P2_EINVAL);
    T_STATUS(p2_homography_dlt(&e, &info, 4, a, b, NULL, -1e-3), P2_EINVAL);
    T_STATUS(p2_homography_dlt(&e, &info, 4, a, b, NULL, INFINITY), P2_EINVAL);
    p2_dlt_info small = {sizeof(size_t), 0, 0, 0, 0};
    T_STATUS(p2_homography_dlt(&e, &small, 4, a, b, NULL, 0.0), P2_EINVAL);
    w[1] = -2.0;
    T_STATUS(p2_homography_dlt(&e, &info, 4, a, b, w, 0.0), P2_EINVAL);
    w[1] = NAN;
    T_STATUS(p2_homography_dlt(&e, &info, 4, a, b, w, 0.0), P2_ENONFINITE);
    w[1] = 1.0;
    for (int k = 0; k < 8; k++) {
        double c[8];
        memcpy(c, a, sizeof c);
        c[k] = k % 2 ? INFINITY : NAN;
        T_STATUS(p2_homography_dlt(&e, &info, 4, c, b, NULL, 0.0), P2_ENONFINITE);
        T_STATUS(p2_homography_dlt(&e, &info, 4, a, c, NULL, 0.0), P2_ENONFINITE);
    }
    T_UNTOUCHED(&e, &keep);
    T_UNTOUCHED(&info, &ikeep);
    /* the inputs are never modified */
    CU_ASSERT_EQUAL(p2_homography_dlt(&e, &info, 4, a, b, w, 0.0), P2_OK);
    CU_ASSERT(memcmp(a, a_copy, sizeof a) == 0);
    CU_ASSERT(memcmp(b, b_copy, sizeof b) == 0);
    CU_ASSERT(memcmp(w, w_copy, sizeof w) == 0);
    /* a larger struct from a later version is accepted */
    struct { p2_dlt_info v1; double more[4]; } big = {{sizeof big, 0, 0, 0, 0}, {0}};
    CU_ASSERT_EQUAL(p2_homography_dlt(&e, &big.v1, 4, a, b, NULL, TOL_RANK), P2_OK);
    CU_ASSERT_EQUAL(big.v1.rank, 8);
}

/* a large n streams through a fixed memory; the answer stays exact */
/* |A h| / |h| for the conditioned 2n x 9 system (HZ §2.3's rows) */
static double t_algebraic(const double h[9], size_t n, const double *src, const double *dst,
                          const p2_mat3 *ts, const p2_mat3 *td)
{
    double nh = 0, s = 0;
    for (int k = 0; k < 9; k++)
        nh += h[k] * h[k];
    for (size_t i = 0; i < n; i++) {
        double x = ts->m[0][0] * src[2 * i] + ts->m[0][2], y = ts->m[1][1] * src[2 * i + 1] + ts->m[1][2];
        double u = td->m[0][0] * dst[2 * i] + td->m[0][2], v = td->m[1][1] * dst[2 * i + 1] + td->m[1][2];
        double p[3] = {x, y, 1};
        double r1 = 0, r2 = 0;
        for (int j = 0; j < 3; j++) {
            r1 += h[j] * p[j] - u * h[6 + j] * p[j];
            r2 += h[3 + j] * p[j] - v * h[6 + j] * p[j];
        }
        s += r1 * r1 + r2 * r2;
    }
    return sqrt(s / nh);
}

/*
 * With noise the DLT is the minimiser of |A h| / |h| over the conditioned
 * system, and sigma_min is that minimum: checked directly at noise levels
 * where the smallest singular value is well separated (the vector then
 * comes from inverse iteration) and where it is not (from the full SVD).
 */
static void test_dlt_minimises(void)
{
    t_rng r = {112};
    const double sigmas[] = {1e-6, 1e-3, 0.3};
    double src[2 * 20], dst[2 * 20];
    for (int k = 0; k < 3; k++)
        for (int trial = 0; trial < 30; trial++) {
            p2_mat3 h, e, ts, td, tsi, m1, hc;
            t_problem(&r, &h, 20, src, dst);
            for (int i = 0; i < 40; i++)
                dst[i] += sigmas[k] * t_normal(&r);
            p2_dlt_info info = {sizeof info, 0, 0, 0, 0};
            CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, &info, 20, src, dst, NULL, TOL_RANK), P2_OK);
            CU_ASSERT_EQUAL_FATAL(p2_normalize_points(&ts, 20, src, NULL), P2_OK);
            CU_ASSERT_EQUAL_FATAL(p2_normalize_points(&td, 20, dst, NULL), P2_OK);
            CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&tsi, &ts, 1e-14), P2_OK);
            /* the estimate in conditioned coordinates: Td H Ts^-1 */
            CU_ASSERT_EQUAL(p2_mat3_mul(&m1, &e, &tsi), P2_OK);
            CU_ASSERT_EQUAL(p2_mat3_mul(&hc, &td, &m1), P2_OK);
            double hv[9];
            memcpy(hv, &hc, sizeof hv);
            double best = t_algebraic(hv, 20, src, dst, &ts, &td);
            /* sigma_min is the minimum, to rounding of the sigma_max scale */
            CU_ASSERT(fabs(best - info.sigma_min) <= 1e-12 * info.sigma_max);
            for (int q = 0; q < 18; q++) {
                double g[9];
                memcpy(g, hv, sizeof g);
                g[q / 2] += q % 2 ? 1e-4 : -1e-4;
                CU_ASSERT(t_algebraic(g, 20, src, dst, &ts, &td) >= best * (1 - 1e-12));
            }
        }
}

static void test_dlt_large(void)
{
    t_rng r = {110};
    size_t n = 100000;
    static double src[2 * 100000], dst[2 * 100000];
    p2_mat3 h, e;
    t_problem(&r, &h, n, src, dst);
    CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, NULL, n, src, dst, NULL, TOL_RANK), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
}

static CU_TestInfo tests[] = {
    {"4-point: a rectangle 1e-200 thin, both ways", test_4pt_thin_rectangle},
    {"Hartley conditioning, weighted, at scales 1e-6..1e8", test_normalize_points},
    {"conditioning: coincident points and bad input", test_normalize_points_bad},
    {"4-point: exact recovery, swap gives the inverse", test_4pt_exact},
    {"4-point: exact vectors", test_4pt_vector},
    {"4-point: coordinates at 1e-150 .. 1e150", test_4pt_extreme_scales},
    {"4-point: the edges of the unrescaled path, both sides", test_4pt_range_edges},
    {"4-point: each side scaled from 2^-80 to 2^80", test_4pt_scale_sweep},
    {"4-point: collinear and coincident points", test_4pt_degenerate},
    {"4-point: NULL, NaN, Inf, bad tolerance", test_4pt_bad_input},
    {"DLT: exact for n = 4, 8, 64, 1024; = 4-point; swap = inverse", test_dlt_exact},
    {"DLT and 4-point: coordinates scaled by 1e-6 and 1e8", test_dlt_scales},
    {"DLT: a unit cloud at 1e6 from the origin", test_dlt_offset},
    {"DLT and 4-point: h33 = 0", test_dlt_h33_zero},
    {"DLT: weights", test_dlt_weights},
    {"DLT: noisy data have full rank", test_dlt_noise_rank},
    {"DLT: rank deficiency and degenerate configurations", test_dlt_degenerate},
    {"DLT: bad input, untouched outputs and inputs", test_dlt_bad_input},
    {"DLT: minimises the algebraic error; sigma_min is its minimum", test_dlt_minimises},
    {"DLT: n = 1e5", test_dlt_large},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_estimate = {"estimate", NULL, NULL, NULL, NULL, tests};
