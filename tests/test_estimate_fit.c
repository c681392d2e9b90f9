/* test_estimate_fit.c — homographies from lines and from points and lines,
 * the affine, similarity and Euclidean fits, and the 1D homography. */
#include <float.h>
#include <string.h>

#include "testutil.h"

/* see test_estimate.c: exact data, condition numbers below ~1e3 */
#define TOL_EXACT 1e-9
#define TOL_RANK 1e-10

static const size_t sizes[] = {4, 8, 64, 1024};

static void t_points(t_rng *r, size_t n, double *xy, double lo, double hi)
{
    for (size_t i = 0; i < 2 * n; i++)
        xy[i] = t_uniform(r, lo, hi);
}

static void t_map(const p2_mat3 *h, size_t n, const double *src, double *dst)
{
    for (size_t i = 0; i < n; i++) {
        double x = src[2 * i], y = src[2 * i + 1];
        double z = h->m[2][0] * x + h->m[2][1] * y + h->m[2][2];
        dst[2 * i] = (h->m[0][0] * x + h->m[0][1] * y + h->m[0][2]) / z;
        dst[2 * i + 1] = (h->m[1][0] * x + h->m[1][1] * y + h->m[1][2]) / z;
    }
}

/* n random lines through pairs of points of [-1, 1]^2, and l' = H^-T l HZ (2.6) */
static void t_lines(t_rng *r, const p2_mat3 *h, size_t n, double *src, double *dst)
{
    p2_mat3 inv, invt;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&inv, h, 1e-12), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_mat3_transpose(&invt, &inv), P2_OK);
    for (size_t i = 0; i < n; i++) {
        double p[3] = {t_uniform(r, -1, 1), t_uniform(r, -1, 1), 1};
        double q[3] = {t_uniform(r, -1, 1), t_uniform(r, -1, 1), 1};
        p2_vec3 l = {{p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2],
                      p[0] * q[1] - p[1] * q[0]}}, m;
        CU_ASSERT_EQUAL(p2_mat3_mul_vec(&m, &invt, &l), P2_OK);
        memcpy(src + 3 * i, l.v, sizeof l.v);
        memcpy(dst + 3 * i, m.v, sizeof m.v);
    }
}

/* ---- lines and mixed ------------------------------------------------ */

static void test_lines_exact(void)
{
    t_rng r = {201};
    static double src[3 * 1024], dst[3 * 1024];
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++)
        for (int trial = 0; trial < 30; trial++) {
            size_t n = sizes[k];
            p2_mat3 h = t_homography(&r), e, inv;
            t_lines(&r, &h, n, src, dst);
            p2_dlt_info info = {sizeof info, 0, 0, 0, 0};
            CU_ASSERT_EQUAL_FATAL(p2_homography_lines(&e, &info, n, src, dst, TOL_RANK), P2_OK);
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
            CU_ASSERT_EQUAL(info.rank, 8);
            CU_ASSERT_EQUAL_FATAL(p2_homography_lines(&inv, NULL, n, dst, src, TOL_RANK), P2_OK);
            p2_mat3 hinv = t_inverse(&h);
            CU_ASSERT(T_PROJ_DIST_MAT3(&inv, &hinv) < TOL_EXACT);
        }
    /* the line at infinity is a line like any other: an affinity keeps it */
    p2_mat3 a = {{{2, 1, 3}, {-1, 1, 0.5}, {0, 0, 1}}}, e;
    double s[12], d[12];
    t_lines(&r, &a, 3, s, d);
    s[9] = 0, s[10] = 0, s[11] = 1;
    d[9] = 0, d[10] = 0, d[11] = 5;
    CU_ASSERT_EQUAL(p2_homography_lines(&e, NULL, 4, s, d, TOL_RANK), P2_OK);
    CU_ASSERT(T_PROJ_DIST_MAT3(&e, &a) < TOL_EXACT);
}

/* A line is homogeneous: each line given as k l, any k != 0 from 1e-200 to
 * 1e200 and of either sign, is the same line and gives the same H, up to
 * the sign the orientation of the lines chooses.  The
 * powers of two change nothing but exponents, so that answer is the same
 * bit for bit; the others to rounding (TOL_EXACT, as for the exact data). */
static void test_lines_homogeneous_scale(void)
{
    t_rng r = {206};
    const double ks[] = {0x1p-600, 0x1p600, -0x1p-600, 1e-200, 1e200, -1e200, -3.0};
    double src[3 * 8], dst[3 * 8], ss[3 * 8], ds[3 * 8];
    for (int trial = 0; trial < 20; trial++) {
        p2_mat3 h = t_homography(&r), e0, e;
        t_lines(&r, &h, 8, src, dst);
        CU_ASSERT_EQUAL_FATAL(p2_homography_lines(&e0, NULL, 8, src, dst, TOL_RANK), P2_OK);
        for (size_t k = 0; k < sizeof ks / sizeof ks[0]; k++) {
            /* every other line scaled, in each image a different set */
            for (int i = 0; i < 3 * 8; i++) {
                ss[i] = src[i] * ((i / 3) % 2 ? ks[k] : 1.0);
                ds[i] = dst[i] * ((i / 3) % 2 ? 1.0 : ks[k]);
            }
            CU_ASSERT_EQUAL_FATAL(p2_homography_lines(&e, NULL, 8, ss, ds, TOL_RANK), P2_OK);
            /* the lines are oriented (p2_homography_dlt(3)): negated
             * all together, they may give -H */
            p2_mat3 m0;
            for (int i = 0; i < 9; i++)
                (&m0.m[0][0])[i] = ks[k] < 0 ? -(&e0.m[0][0])[i] : (&e0.m[0][0])[i];
            if (k < 3)
                CU_ASSERT(memcmp(&e, &e0, sizeof e) == 0 || memcmp(&e, &m0, sizeof e) == 0);
            CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
        }
    }
}

static void test_mixed_exact(void)
{
    t_rng r = {202};
    double sp[2 * 8], dp[2 * 8], sl[3 * 8], dl[3 * 8];
    for (int trial = 0; trial < 200; trial++) {
        size_t np = (size_t)trial % 5, nl = 4 - np + (size_t)(trial / 5) % 3;
        p2_mat3 h = t_homography(&r), e;
        t_points(&r, np, sp, -1, 1);
        t_map(&h, np, sp, dp);
        t_lines(&r, &h, nl, sl, dl);
        if (np == 2 && nl == 2) {
            /* two points and two lines never determine H: the line through
             * the points and the point common to the lines are a point and
             * a line correspondence that follow from the others, so eight
             * equations have rank 7 */
            T_STATUS(p2_homography_mixed(&e, NULL, np, sp, dp, nl, sl, dl, TOL_RANK), P2_EDEGENERATE);
            continue;
        }
        CU_ASSERT_EQUAL_FATAL(p2_homography_mixed(&e, NULL, np, sp, dp, nl, sl, dl, TOL_RANK), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
        /* scaled by 1e8: points k x, lines (a, b, k c); truth S H S^-1 */
        const double k = 1e8;
        double sps[16], dps[16], sls[24], dls[24];
        for (size_t i = 0; i < 2 * np; i++) {
            sps[i] = k * sp[i];
            dps[i] = k * dp[i];
        }
        for (size_t i = 0; i < 3 * nl; i++) {
            sls[i] = sl[i] * (i % 3 == 2 ? k : 1.0);
            dls[i] = dl[i] * (i % 3 == 2 ? k : 1.0);
        }
        CU_ASSERT_EQUAL_FATAL(p2_homography_mixed(&e, NULL, np, sps, dps, nl, sls, dls, TOL_RANK), P2_OK);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                e.m[i][j] *= (i < 2 ? 1.0 / k : 1.0) * (j < 2 ? k : 1.0);
        CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < TOL_EXACT);
    }
}

static void test_lines_degenerate(void)
{
    t_rng r = {203};
    double src[3 * 6], dst[3 * 6], sp[8], dp[8];
    p2_mat3 h = t_homography(&r), e, keep;
    /* zeroed first: T_UNTOUCHED compares the padding bytes too */
    p2_dlt_info info, ikeep;
    memset(&info, 0, sizeof info);
    info.size = sizeof info;
    info.sigma_min = info.sigma_next = info.sigma_max = 1;
    info.rank = 1;
    memcpy(&ikeep, &info, sizeof info);
    memset(&e, 0x55, sizeof e);
    keep = e;
    /* all lines through one point (the dual of collinear points) */
    t_lines(&r, &h, 6, src, dst);
    p2_mat3 invt;
    CU_ASSERT_EQUAL(p2_mat3_transpose(&invt, &h), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&invt, &invt, 1e-12), P2_OK);
    for (int i = 0; i < 6; i++) {
        double ang = t_uniform(&r, 0, 3.14159);
        p2_vec3 l = {{cos(ang), sin(ang), -(cos(ang) * 0.3 + sin(ang) * 0.2)}}, m;
        CU_ASSERT_EQUAL(p2_mat3_mul_vec(&m, &invt, &l), P2_OK);
        memcpy(src + 3 * i, l.v, sizeof l.v);
        memcpy(dst + 3 * i, m.v, sizeof m.v);
    }
    T_STATUS(p2_homography_lines(&e, &info, 6, src, dst, TOL_RANK), P2_EDEGENERATE);
    /* a zero vector is not a line */
    t_lines(&r, &h, 6, src, dst);
    src[3] = src[4] = src[5] = 0.0;
    T_STATUS(p2_homography_lines(&e, &info, 6, src, dst, TOL_RANK), P2_EDEGENERATE);
    /* one point and three copies of one line */
    t_points(&r, 1, sp, -1, 1);
    t_map(&h, 1, sp, dp);
    t_lines(&r, &h, 1, src, dst);
    for (int i = 1; i < 3; i++) {
        memcpy(src + 3 * i, src, 3 * sizeof *src);
        memcpy(dst + 3 * i, dst, 3 * sizeof *dst);
    }
    T_STATUS(p2_homography_mixed(&e, &info, 1, sp, dp, 3, src, dst, TOL_RANK), P2_EDEGENERATE);
    T_UNTOUCHED(&e, &keep);
    T_UNTOUCHED(&info, &ikeep);
}

static void test_lines_bad_input(void)
{
    t_rng r = {204};
    double src[12], dst[12], sp[8] = {0, 0, 1, 0, 0, 1, 1, 1};
    p2_mat3 h = t_homography(&r), e, keep;
    t_lines(&r, &h, 4, src, dst);
    memset(&e, 0x66, sizeof e);
    keep = e;
    p2_dlt_info small = {4, 0, 0, 0, 0};
    T_STATUS(p2_homography_lines(NULL, NULL, 4, src, dst, 0), P2_EINVAL);
    T_STATUS(p2_homography_lines(&e, NULL, 4, NULL, dst, 0), P2_EINVAL);
    T_STATUS(p2_homography_lines(&e, NULL, 4, src, NULL, 0), P2_EINVAL);
    T_STATUS(p2_homography_lines(&e, NULL, 3, src, dst, 0), P2_EINVAL);
    T_STATUS(p2_homography_lines(&e, NULL, 4, src, dst, -1), P2_EINVAL);
    T_STATUS(p2_homography_lines(&e, &small, 4, src, dst, 0), P2_EINVAL);
    T_STATUS(p2_homography_mixed(&e, NULL, 2, sp, sp, 1, src, dst, 0), P2_EINVAL);
    T_STATUS(p2_homography_mixed(&e, NULL, 2, NULL, sp, 2, src, dst, 0), P2_EINVAL);
    T_STATUS(p2_homography_mixed(&e, NULL, 2, sp, sp, 2, src, NULL, 0), P2_EINVAL);
    T_STATUS(p2_homography_mixed(&e, NULL, 0, NULL, NULL, 0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_homography_mixed(NULL, NULL, 4, sp, sp, 0, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_homography_mixed(&e, NULL, 4, sp, sp, 0, NULL, NULL, NAN), P2_EINVAL);
    src[7] = NAN;
    T_STATUS(p2_homography_lines(&e, NULL, 4, src, dst, 0), P2_ENONFINITE);
    T_STATUS(p2_homography_lines(&e, NULL, 4, dst, src, 0), P2_ENONFINITE);
    T_STATUS(p2_homography_mixed(&e, NULL, 2, sp, sp, 3, src, dst, 0), P2_ENONFINITE);
    double spn[8];
    memcpy(spn, sp, sizeof sp);
    spn[3] = INFINITY;
    T_STATUS(p2_homography_mixed(&e, NULL, 4, spn, sp, 0, NULL, NULL, 0), P2_ENONFINITE);
    T_STATUS(p2_homography_mixed(&e, NULL, 4, sp, spn, 0, NULL, NULL, 0), P2_ENONFINITE);
    T_UNTOUCHED(&e, &keep);
}

/* ---- affine, similarity, Euclidean ---------------------------------- */

static p2_mat3 t_affine(t_rng *r)
{
    p2_mat3 a = {{{0}}};
    do {
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 3; j++)
                a.m[i][j] = (i == j ? 1.0 : 0.0) + 0.5 * t_uniform(r, -1, 1);
        a.m[2][2] = 1.0;
    } while (fabs(a.m[0][0] * a.m[1][1] - a.m[0][1] * a.m[1][0]) < 0.2);
    return a;
}

static p2_mat3 t_similarity(t_rng *r, double scale, int reflect)
{
    double th = t_uniform(r, -3.14159, 3.14159), c = scale * cos(th), s = scale * sin(th);
    double e = reflect ? -1.0 : 1.0;
    /* HZ (2.8) with the reflection diag(-1, 1, 1) of HZ §2.4.1 composed first */
    p2_mat3 h = {{{e * c, -s, t_uniform(r, -2, 2)}, {e * s, c, t_uniform(r, -2, 2)}, {0, 0, 1}}};
    return h;
}

static void test_affine_exact(void)
{
    t_rng r = {205};
    static double src[2 * 1024], dst[2 * 1024];
    const size_t ns[] = {3, 8, 64, 1024};
    for (size_t k = 0; k < 4; k++)
        for (int trial = 0; trial < 30; trial++) {
            size_t n = ns[k];
            p2_mat3 a = t_affine(&r), e, inv;
            t_points(&r, n, src, -1, 1);
            t_map(&a, n, src, dst);
            CU_ASSERT_EQUAL_FATAL(p2_affine_fit(&e, n, src, dst, NULL, TOL_RANK), P2_OK);
            CU_ASSERT(t_rel_diff_mat3(&e, &a) < TOL_EXACT);
            CU_ASSERT_EQUAL(e.m[2][0], 0.0);
            CU_ASSERT_EQUAL(e.m[2][1], 0.0);
            CU_ASSERT_EQUAL(e.m[2][2], 1.0);
            CU_ASSERT_EQUAL_FATAL(p2_affine_fit(&inv, n, dst, src, NULL, TOL_RANK), P2_OK);
            p2_mat3 ainv = t_inverse(&a);
            CU_ASSERT(T_PROJ_DIST_MAT3(&inv, &ainv) < TOL_EXACT);
            /* scaled by 1e-6: the same A, t scaled */
            for (size_t i = 0; i < 2 * n; i++) {
                src[i] *= 1e-6;
                dst[i] *= 1e-6;
            }
            CU_ASSERT_EQUAL_FATAL(p2_affine_fit(&e, n, src, dst, NULL, TOL_RANK), P2_OK);
            e.m[0][2] *= 1e6;
            e.m[1][2] *= 1e6;
            CU_ASSERT(t_rel_diff_mat3(&e, &a) < TOL_EXACT);
        }
}

/* least squares: perturbing the fit's parameters never lowers the cost */
static double t_cost(const p2_mat3 *h, size_t n, const double *src, const double *dst)
{
    double c = 0;
    for (size_t i = 0; i < n; i++) {
        const double *x = src + 2 * i;
        double u = h->m[0][0] * x[0] + h->m[0][1] * x[1] + h->m[0][2] - dst[2 * i];
        double v = h->m[1][0] * x[0] + h->m[1][1] * x[1] + h->m[1][2] - dst[2 * i + 1];
        c += u * u + v * v;
    }
    return c;
}

/* Units are arbitrary: points at scale k, from 1e-300 to 1e300, give the
 * conjugate S A S^-1 (S = diag(k, k, 1)) of the estimate at unit scale.
 * Beyond about 1e154 or below 1e-154 the squares of the conditioning's
 * distances overflow or underflow: the conditioning must not take that
 * for coincident points.  The truth is affine, so that S A S^-1 = [A, k t;
 * 0 1] is representable at every k (a projective one would need h31 / k
 * next to k t).  The DLT, which does not know that, estimates it too; for
 * k < 1 its h31 and h32 carry the rounding of the conditioned solution
 * times 1/k, which is below rounding on the data (h31 x ~ eps h33) but
 * not in the entries, so there only its status is checked (P2_ERANGE
 * where they push k t below the subnormals at unit norm). */
static void test_extreme_scales(void)
{
    t_rng r = {207};
    enum { N = 12 };
    const double ks[] = {1e-300, 1e-250, 1e-200, 1e200, 1e250, 1e300};
    double src[2 * N], dst[2 * N], ss[2 * N], ds[2 * N];
    for (int trial = 0; trial < 10; trial++) {
        p2_mat3 a = t_affine(&r), e;
        for (size_t k = 0; k < sizeof ks / sizeof ks[0]; k++) {
            const double s = ks[k];
            for (int which = 0; which < 2; which++) {
                t_points(&r, N, src, -1, 1);
                t_map(&a, N, src, dst);
                for (int i = 0; i < 2 * N; i++) {
                    ss[i] = s * src[i];
                    ds[i] = s * dst[i];
                }
                int rc = which ? p2_homography_dlt(&e, NULL, N, ss, ds, NULL, TOL_RANK)
                               : p2_affine_fit(&e, N, ss, ds, NULL, TOL_RANK);
                /* for k < 1 the DLT's h31, h32 (rounding times 1/k) can
                 * outweigh k t so far that t falls below the subnormals at
                 * unit norm: then H cannot be held, P2_ERANGE (Range) */
                if (which && s < 1) {
                    CU_ASSERT(rc == P2_OK || rc == P2_ERANGE);
                    continue;
                }
                CU_ASSERT_EQUAL_FATAL(rc, P2_OK);
                /* S^-1 E S, brought back to unit scale (|E|_F = 1 puts A
                 * near 1/k: its squares would underflow in the distance) */
                for (int i = 0; i < 2; i++) {
                    e.m[i][2] /= s;
                    e.m[2][i] *= s;
                }
                CU_ASSERT_EQUAL_FATAL(p2_mat3_normalize(&e, &e), P2_OK);
                CU_ASSERT(T_PROJ_DIST_MAT3(&e, &a) < TOL_EXACT);
            }
            p2_mat3 t;
            CU_ASSERT_EQUAL(p2_normalize_points(&t, N, ss, NULL), P2_OK);
            double w[N];
            for (int i = 0; i < N; i++)
                w[i] = 1.0 + i;
            CU_ASSERT_EQUAL(p2_normalize_points(&t, N, ss, w), P2_OK);
            CU_ASSERT_EQUAL(p2_similarity_fit(&e, N, ss, ss, NULL, P2_ORIENTATION_UNDEFINED,
                                              TOL_RANK), P2_OK);
        }
    }
}

static void test_affine_least_squares(void)
{
    t_rng r = {206};
    double src[2 * 40], dst[2 * 40];
    for (int trial = 0; trial < 50; trial++) {
        p2_mat3 a = t_affine(&r), e;
        t_points(&r, 40, src, -1, 1);
        t_map(&a, 40, src, dst);
        for (int i = 0; i < 80; i++)
            dst[i] += 0.01 * t_normal(&r);
        CU_ASSERT_EQUAL_FATAL(p2_affine_fit(&e, 40, src, dst, NULL, TOL_RANK), P2_OK);
        double c0 = t_cost(&e, 40, src, dst);
        for (int k = 0; k < 6; k++) {
            p2_mat3 p = e;
            p.m[k / 3][k % 3] += 1e-4;
            CU_ASSERT(t_cost(&p, 40, src, dst) > c0);
            p.m[k / 3][k % 3] -= 2e-4;
            CU_ASSERT(t_cost(&p, 40, src, dst) > c0);
        }
    }
}

static void test_affine_degenerate(void)
{
    double col[8] = {0, 0, 1, 1, 2, 2, 3, 3}, sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    double same[8] = {1, 1, 1, 1, 1, 1, 1, 1}, w[4] = {1, 1, 1, 1};
    p2_mat3 e, keep;
    memset(&e, 0x77, sizeof e);
    keep = e;
    T_STATUS(p2_affine_fit(&e, 4, col, sq, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_affine_fit(&e, 4, sq, col, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_affine_fit(&e, 4, same, sq, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_affine_fit(&e, 4, sq, same, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_affine_fit(NULL, 4, sq, sq, NULL, 0), P2_EINVAL);
    T_STATUS(p2_affine_fit(&e, 4, NULL, sq, NULL, 0), P2_EINVAL);
    T_STATUS(p2_affine_fit(&e, 4, sq, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_affine_fit(&e, 2, sq, sq, NULL, 0), P2_EINVAL);
    T_STATUS(p2_affine_fit(&e, 4, sq, sq, NULL, -1), P2_EINVAL);
    w[0] = -1;
    T_STATUS(p2_affine_fit(&e, 4, sq, sq, w, 0), P2_EINVAL);
    w[0] = NAN;
    T_STATUS(p2_affine_fit(&e, 4, sq, sq, w, 0), P2_ENONFINITE);
    sq[3] = NAN;
    T_STATUS(p2_affine_fit(&e, 4, sq, col, NULL, 0), P2_ENONFINITE);
    T_STATUS(p2_affine_fit(&e, 4, col, sq, NULL, 0), P2_ENONFINITE);
    T_UNTOUCHED(&e, &keep);
}

static void test_similarity_exact(void)
{
    t_rng r = {207};
    static double src[2 * 1024], dst[2 * 1024];
    const size_t ns[] = {2, 8, 64, 1024};
    for (size_t k = 0; k < 4; k++)
        for (int trial = 0; trial < 40; trial++) {
            size_t n = ns[k];
            int reflect = trial % 2;
            p2_mat3 h = t_similarity(&r, t_uniform(&r, 0.1, 10), reflect), e, inv;
            t_points(&r, n, src, -1, 1);
            t_map(&h, n, src, dst);
            int orient = reflect ? P2_ORIENTATION_REVERSING : P2_ORIENTATION_PRESERVING;
            CU_ASSERT_EQUAL_FATAL(p2_similarity_fit(&e, n, src, dst, NULL, orient, TOL_RANK), P2_OK);
            CU_ASSERT(t_rel_diff_mat3(&e, &h) < TOL_EXACT);
            CU_ASSERT_EQUAL(e.m[2][2], 1.0);
            CU_ASSERT_EQUAL_FATAL(p2_similarity_fit(&inv, n, dst, src, NULL, orient, TOL_RANK), P2_OK);
            p2_mat3 hinv = t_inverse(&h);
            CU_ASSERT(t_rel_diff_mat3(&inv, &hinv) < TOL_EXACT);
            if (n > 2) {
                /* the best orientation is the true one (two points fit both) */
                CU_ASSERT_EQUAL_FATAL(p2_similarity_fit(&e, n, src, dst, NULL, P2_ORIENTATION_UNDEFINED, TOL_RANK), P2_OK);
                CU_ASSERT(t_rel_diff_mat3(&e, &h) < TOL_EXACT);
                /* the other orientation is a different, worse fit */
                CU_ASSERT_EQUAL_FATAL(p2_similarity_fit(&e, n, src, dst, NULL, -orient, TOL_RANK), P2_OK);
                double det = e.m[0][0] * e.m[1][1] - e.m[0][1] * e.m[1][0];
                CU_ASSERT(reflect ? det > 0 : det < 0);
                CU_ASSERT(t_cost(&e, n, src, dst) > 1e-6);
            }
        }
}

/* a similarity and an isometry minimise the cost over their parameters */
static void test_similarity_euclidean_least_squares(void)
{
    t_rng r = {208};
    double src[2 * 30], dst[2 * 30];
    for (int trial = 0; trial < 50; trial++) {
        p2_mat3 h = t_similarity(&r, trial % 2 ? 1.0 : 2.5, 0), e;
        t_points(&r, 30, src, -1, 1);
        t_map(&h, 30, src, dst);
        for (int i = 0; i < 60; i++)
            dst[i] += 0.02 * t_normal(&r);
        for (int euclid = 0; euclid < 2; euclid++) {
            int rc = euclid ? p2_euclidean_fit(&e, 30, src, dst, NULL, P2_ORIENTATION_PRESERVING, TOL_RANK)
                            : p2_similarity_fit(&e, 30, src, dst, NULL, P2_ORIENTATION_PRESERVING, TOL_RANK);
            CU_ASSERT_EQUAL_FATAL(rc, P2_OK);
            double sc = hypot(e.m[0][0], e.m[1][0]), th = atan2(e.m[1][0], e.m[0][0]);
            /* a proper rotation times a scale; scale exactly 1 for an isometry */
            CU_ASSERT_DOUBLE_EQUAL(e.m[1][1], e.m[0][0], 1e-15 * sc);
            CU_ASSERT_DOUBLE_EQUAL(e.m[0][1], -e.m[1][0], 1e-15 * sc);
            if (euclid)
                CU_ASSERT_DOUBLE_EQUAL(sc, 1.0, 4 * DBL_EPSILON);
            double c0 = t_cost(&e, 30, src, dst);
            for (int k = 0; k < 8; k++) {
                double d = (k % 2 ? 1e-4 : -1e-4);
                double s2 = sc + (k / 2 == 0 && !euclid ? d : 0), th2 = th + (k / 2 == 1 ? d : 0);
                p2_mat3 p = {{{s2 * cos(th2), -s2 * sin(th2), e.m[0][2] + (k / 2 == 2 ? d : 0)},
                              {s2 * sin(th2), s2 * cos(th2), e.m[1][2] + (k / 2 == 3 ? d : 0)},
                              {0, 0, 1}}};
                if (k / 2 == 0 && euclid)
                    continue;
                CU_ASSERT(t_cost(&p, 30, src, dst) > c0);
            }
        }
    }
}

static void test_euclidean_exact(void)
{
    t_rng r = {209};
    static double src[2 * 1024], dst[2 * 1024];
    const size_t ns[] = {2, 8, 64, 1024};
    for (size_t k = 0; k < 4; k++)
        for (int trial = 0; trial < 40; trial++) {
            size_t n = ns[k];
            int reflect = trial % 2;
            p2_mat3 h = t_similarity(&r, 1.0, reflect), e, inv;
            t_points(&r, n, src, -1, 1);
            t_map(&h, n, src, dst);
            int orient = reflect ? P2_ORIENTATION_REVERSING : P2_ORIENTATION_PRESERVING;
            CU_ASSERT_EQUAL_FATAL(p2_euclidean_fit(&e, n, src, dst, NULL, orient, TOL_RANK), P2_OK);
            CU_ASSERT(t_rel_diff_mat3(&e, &h) < TOL_EXACT);
            CU_ASSERT_EQUAL_FATAL(p2_euclidean_fit(&inv, n, dst, src, NULL, orient, TOL_RANK), P2_OK);
            p2_mat3 hinv = t_inverse(&h);
            CU_ASSERT(t_rel_diff_mat3(&inv, &hinv) < TOL_EXACT);
            if (n > 2) {
                CU_ASSERT_EQUAL_FATAL(p2_euclidean_fit(&e, n, src, dst, NULL, P2_ORIENTATION_UNDEFINED, TOL_RANK), P2_OK);
                CU_ASSERT(t_rel_diff_mat3(&e, &h) < TOL_EXACT);
            }
            /* scaled by 1e8 (a similarity conjugate: t scales, R does not) */
            for (size_t i = 0; i < 2 * n; i++) {
                src[i] *= 1e8;
                dst[i] *= 1e8;
            }
            CU_ASSERT_EQUAL_FATAL(p2_euclidean_fit(&e, n, src, dst, NULL, orient, TOL_RANK), P2_OK);
            e.m[0][2] *= 1e-8;
            e.m[1][2] *= 1e-8;
            CU_ASSERT(t_rel_diff_mat3(&e, &h) < TOL_EXACT);
        }
}

static void test_similarity_euclidean_bad(void)
{
    double a[4] = {0, 0, 1, 0}, b[4] = {2, 2, 2, 3}, same[4] = {1, 1, 1, 1}, w[2] = {1, 1};
    /* four points of a square onto four uncorrelated with them */
    double sq[8] = {1, 0, 0, 1, -1, 0, 0, -1}, un[8] = {1, 0, -1, 0, 1, 0, -1, 0};
    p2_mat3 e, keep;
    memset(&e, 0x78, sizeof e);
    keep = e;
    for (int euclid = 0; euclid < 2; euclid++) {
        int (*fit)(p2_mat3 *, size_t, const double *, const double *, const double *, int, double)
            = euclid ? p2_euclidean_fit : p2_similarity_fit;
        T_STATUS(fit(&e, 2, same, b, NULL, P2_ORIENTATION_PRESERVING, TOL_RANK), P2_EDEGENERATE);
        T_STATUS(fit(&e, 2, a, same, NULL, P2_ORIENTATION_PRESERVING, TOL_RANK), P2_EDEGENERATE);
        T_STATUS(fit(&e, 4, sq, un, NULL, P2_ORIENTATION_UNDEFINED, TOL_RANK), P2_EDEGENERATE);
        T_STATUS(fit(NULL, 2, a, b, NULL, 0, 0), P2_EINVAL);
        T_STATUS(fit(&e, 2, NULL, b, NULL, 0, 0), P2_EINVAL);
        T_STATUS(fit(&e, 2, a, NULL, NULL, 0, 0), P2_EINVAL);
        T_STATUS(fit(&e, 1, a, b, NULL, 0, 0), P2_EINVAL);
        T_STATUS(fit(&e, 2, a, b, NULL, 3, 0), P2_EINVAL);
        T_STATUS(fit(&e, 2, a, b, NULL, 2, 0), P2_EINVAL);
        T_STATUS(fit(&e, 2, a, b, NULL, 0, -1), P2_EINVAL);
        w[1] = -1;
        T_STATUS(fit(&e, 2, a, b, w, 0, 0), P2_EINVAL);
        w[1] = INFINITY;
        T_STATUS(fit(&e, 2, a, b, w, 0, 0), P2_ENONFINITE);
        w[1] = 1;
        double c[4] = {0, NAN, 1, 0};
        T_STATUS(fit(&e, 2, c, b, NULL, 0, 0), P2_ENONFINITE);
        T_STATUS(fit(&e, 2, a, c, NULL, 0, 0), P2_ENONFINITE);
    }
    T_UNTOUCHED(&e, &keep);
    /* two points: rotation and reflection fit equally; BEST takes the rotation */
    CU_ASSERT_EQUAL(p2_similarity_fit(&e, 2, a, b, NULL, P2_ORIENTATION_UNDEFINED, TOL_RANK), P2_OK);
    CU_ASSERT(e.m[0][0] * e.m[1][1] - e.m[0][1] * e.m[1][0] > 0);
    /* (0,0)->(2,2), (1,0)->(2,3): rotation by 90 degrees, unit scale */
    p2_mat3 want = {{{0, -1, 2}, {1, 0, 2}, {0, 0, 1}}};
    CU_ASSERT(t_rel_diff_mat3(&e, &want) < 1e-15);
    CU_ASSERT_EQUAL(p2_euclidean_fit(&e, 2, a, b, NULL, P2_ORIENTATION_PRESERVING, TOL_RANK), P2_OK);
    CU_ASSERT(t_rel_diff_mat3(&e, &want) < 1e-15);
}

/* ---- the projective line ------------------------------------------- */

static void t_map1(const p2_mat2 *h, size_t n, const double *x, double *y)
{
    for (size_t i = 0; i < n; i++)
        y[i] = (h->m[0][0] * x[i] + h->m[0][1]) / (h->m[1][0] * x[i] + h->m[1][1]);
}

static double t_dist2(const p2_mat2 *a, const p2_mat2 *b)
{
    return t_proj_dist(&a->m[0][0], &b->m[0][0], 4);
}

static void test_p1_exact(void)
{
    t_rng r = {210};
    static double src[1024], dst[1024], s2[1024], d2[1024];
    const size_t ns[] = {3, 8, 64, 1024};
    for (size_t k = 0; k < 4; k++)
        for (int trial = 0; trial < 50; trial++) {
            size_t n = ns[k];
            p2_mat2 h = {{{1 + 0.3 * t_uniform(&r, -1, 1), 0.3 * t_uniform(&r, -1, 1)},
                          {0.3 * t_uniform(&r, -1, 1), 1 + 0.3 * t_uniform(&r, -1, 1)}}}, e, inv;
            for (size_t i = 0; i < n; i++)
                src[i] = t_uniform(&r, -1, 1);
            t_map1(&h, n, src, dst);
            p2_dlt_info info = {sizeof info, 0, 0, 0, 0};
            CU_ASSERT_EQUAL_FATAL(p2_p1_homography_dlt(&e, &info, n, src, dst, NULL, TOL_RANK), P2_OK);
            CU_ASSERT(t_dist2(&e, &h) < TOL_EXACT);
            CU_ASSERT_EQUAL(info.rank, 3);
            CU_ASSERT(info.sigma_min <= 1e-12 * info.sigma_max);
            CU_ASSERT_EQUAL_FATAL(p2_p1_homography_dlt(&inv, NULL, n, dst, src, NULL, TOL_RANK), P2_OK);
            /* H^-1 ~ adj H = [d -b; -c a] */
            p2_mat2 adj = {{{h.m[1][1], -h.m[0][1]}, {-h.m[1][0], h.m[0][0]}}};
            CU_ASSERT(t_dist2(&inv, &adj) < TOL_EXACT);
            /* scaled by 1e8 and 1e-6: S H S^-1 with S = diag(k, 1) */
            const double ks[2] = {1e8, 1e-6};
            for (int q = 0; q < 2; q++) {
                for (size_t i = 0; i < n; i++) {
                    s2[i] = ks[q] * src[i];
                    d2[i] = ks[q] * dst[i];
                }
                CU_ASSERT_EQUAL_FATAL(p2_p1_homography_dlt(&e, NULL, n, s2, d2, NULL, TOL_RANK), P2_OK);
                e.m[0][1] /= ks[q];
                e.m[1][0] *= ks[q];
                CU_ASSERT(t_dist2(&e, &h) < TOL_EXACT);
            }
        }
    /* x' = 1/x: H = [0 1; 1 0], h22 = 0 */
    double x[3] = {1, 2, 4}, y[3] = {1, 0.5, 0.25};
    p2_mat2 e, flip = {{{0, 1}, {1, 0}}};
    CU_ASSERT_EQUAL(p2_p1_homography_dlt(&e, NULL, 3, x, y, NULL, TOL_RANK), P2_OK);
    CU_ASSERT(t_dist2(&e, &flip) < 1e-14); /* a few ulps */
}

static void test_p1_bad(void)
{
    double x[4] = {0, 1, 0, 1}, y[4] = {2, 3, 2, 3}, z[4] = {5, 5, 5, 5}, w[4] = {1, 1, 1, 1};
    double good[3] = {0, 1, 2};
    p2_mat2 e, keep;
    /* zeroed first: T_UNTOUCHED compares the padding bytes too */
    p2_dlt_info info, ikeep;
    memset(&info, 0, sizeof info);
    info.size = sizeof info;
    info.sigma_min = info.sigma_next = info.sigma_max = 3;
    info.rank = 3;
    memcpy(&ikeep, &info, sizeof info);
    memset(&e, 0x79, sizeof e);
    keep = e;
    /* two distinct points plus a copy: a pencil of solutions */
    T_STATUS(p2_p1_homography_dlt(&e, &info, 4, x, y, NULL, TOL_RANK), P2_EDEGENERATE);
    /* all coincide on either side */
    T_STATUS(p2_p1_homography_dlt(&e, &info, 4, z, y, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_p1_homography_dlt(&e, &info, 4, y, z, NULL, TOL_RANK), P2_EDEGENERATE);
    /* three distinct points onto two: only a singular map fits */
    double two[3] = {7, 7, 8};
    T_STATUS(p2_p1_homography_dlt(&e, &info, 3, good, two, NULL, TOL_RANK), P2_EDEGENERATE);
    T_STATUS(p2_p1_homography_dlt(NULL, NULL, 3, good, good, NULL, 0), P2_EINVAL);
    T_STATUS(p2_p1_homography_dlt(&e, NULL, 3, NULL, good, NULL, 0), P2_EINVAL);
    T_STATUS(p2_p1_homography_dlt(&e, NULL, 3, good, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_p1_homography_dlt(&e, NULL, 2, good, good, NULL, 0), P2_EINVAL);
    T_STATUS(p2_p1_homography_dlt(&e, NULL, 3, good, good, NULL, -2), P2_EINVAL);
    p2_dlt_info small = {1, 0, 0, 0, 0};
    T_STATUS(p2_p1_homography_dlt(&e, &small, 3, good, good, NULL, 0), P2_EINVAL);
    w[2] = -1;
    T_STATUS(p2_p1_homography_dlt(&e, NULL, 3, good, good, w, 0), P2_EINVAL);
    w[2] = NAN;
    T_STATUS(p2_p1_homography_dlt(&e, NULL, 3, good, good, w, 0), P2_ENONFINITE);
    double bad[3] = {0, INFINITY, 2};
    T_STATUS(p2_p1_homography_dlt(&e, NULL, 3, bad, good, NULL, 0), P2_ENONFINITE);
    T_STATUS(p2_p1_homography_dlt(&e, NULL, 3, good, bad, NULL, 0), P2_ENONFINITE);
    T_UNTOUCHED(&e, &keep);
    T_UNTOUCHED(&info, &ikeep);
}

static CU_TestInfo tests[] = {
    {"lines: exact for n = 4, 8, 64, 1024; swap = inverse", test_lines_exact},
    {"points and lines: exact, and at scale 1e8", test_mixed_exact},
    {"lines: k l is the same line, k from 1e-200 to 1e200", test_lines_homogeneous_scale},
    {"lines: concurrent, zero, repeated", test_lines_degenerate},
    {"lines and mixed: bad input", test_lines_bad_input},
    {"affine: exact for n = 3..1024, swap, scale 1e-6", test_affine_exact},
    {"affine: least squares", test_affine_least_squares},
    {"DLT, affine, conditioning: points at 1e-300 to 1e300", test_extreme_scales},
    {"affine: collinear, coincident, bad input", test_affine_degenerate},
    {"similarity: exact, orientations, swap", test_similarity_exact},
    {"similarity and isometry: least squares", test_similarity_euclidean_least_squares},
    {"Euclidean: exact, orientations, swap, scale 1e8", test_euclidean_exact},
    {"similarity and Euclidean: degenerate and bad input", test_similarity_euclidean_bad},
    {"P^1: exact for n = 3..1024, swap, scales", test_p1_exact},
    {"P^1: degenerate and bad input", test_p1_bad},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_estimate_fit = {"estimate_fit", NULL, NULL, NULL, NULL, tests};
