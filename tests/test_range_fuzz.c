/*
 * test_range_fuzz.c — the inputs the libFuzzer harness (tests/fuzz/) found:
 * finite inputs that gave P2_OK with a non-finite output, or a code the
 * page did not document.  Each is a named test asserting the exact code
 * (P2_ERANGE with the outputs untouched, p2geom(3) Range) or the value now
 * returned; the same inputs are seeds of the committed corpus.
 */
#include <float.h>
#include <string.h>

#include "testutil.h"

/* h33 = 8.1e-320 beside entries of 1: A / h33 = 1.2e319 exceeds DBL_MAX */
static void test_fuzz_affine_decompose_tiny_h33(void)
{
    p2_mat3 h = {{{1, 25.75, -1}, {1, -1, -1.0000000000058549}, {0, 0, 8.1456603029846318e-320}}};
    p2_affine_parts p;
    memset(&p, T_CANARY, sizeof p);
    p.size = sizeof p;
    T_STATUS(p2_affine_decompose(&p, &h, 0.0), P2_ERANGE);
    CU_ASSERT(t_untouched((char *)&p + sizeof p.size, sizeof p - sizeof p.size));
    /* the same H with h33 = 2^-1000: A / h33 = 2^1000 A is representable,
     * and lambda1 of 2^1000 A is 2^1000 that of A, exactly (tol = 0: h33
     * is tiny beside A, which any tol > 0 calls singular) */
    p2_affine_parts q, r;
    q.size = r.size = sizeof q;
    h.m[2][2] = 0x1p-1000;
    T_STATUS(p2_affine_decompose(&q, &h, 0.0), P2_OK);
    h.m[2][2] = 1.0;
    T_STATUS(p2_affine_decompose(&r, &h, 0.0), P2_OK);
    CU_ASSERT_EQUAL(q.lambda1, 0x1p1000 * r.lambda1);
    CU_ASSERT_EQUAL(q.lambda2, 0x1p1000 * r.lambda2);
    CU_ASSERT_EQUAL(q.theta, r.theta);
    CU_ASSERT_EQUAL(q.phi, r.phi);
}

/* a + d of A near DBL_MAX overflowed inside the conformal split: lambda1
 * of diag(1.5e308, 1.5e308) is 1.5e308 */
static void test_fuzz_affine_decompose_near_max(void)
{
    p2_mat3 h = {{{1.5e308, 0, 0}, {0, 1.5e308, 0}, {0, 0, 1}}};
    p2_affine_parts p;
    p.size = sizeof p;
    T_STATUS(p2_affine_decompose(&p, &h, 0.0), P2_OK);
    CU_ASSERT_EQUAL(p.lambda1, 1.5e308);
    CU_ASSERT_EQUAL(p.lambda2, 1.5e308);
    CU_ASSERT_EQUAL(p.theta, 0.0);
    /* the singular values beyond DBL_MAX: 1.5e308 + 1.5e308 */
    p2_mat3 g = {{{1.5e308, 1.5e308, 0}, {1.5e308, -1.5e308, 0}, {0, 0, 1}}};
    memset(&p, T_CANARY, sizeof p);
    p.size = sizeof p;
    T_STATUS(p2_affine_decompose(&p, &g, 0.0), P2_ERANGE);
    CU_ASSERT(t_untouched((char *)&p + sizeof p.size, sizeof p - sizeof p.size));
}

/* the parameters at h33 = 1 of an H with h33 subnormal, accepted by the
 * lenient tol = 0.5: t / h33 (or A / h33) beyond DBL_MAX */
static void test_fuzz_params_tiny_h33(void)
{
    p2_mat3 ha = {{{-5.7544101711828257e-248, 1, -1}, {1, 1, 1},
                   {-1, 5.7138691941540163e-320, 5.7138691941540163e-320}}};
    p2_mat2 a;
    double t[2];
    memset(&a, T_CANARY, sizeof a);
    memset(t, T_CANARY, sizeof t);
    T_STATUS(p2_affine_params(&a, t, &ha, 0.5), P2_ERANGE);
    CU_ASSERT(t_untouched(&a, sizeof a) && t_untouched(t, sizeof t));

    p2_mat3 hi = {{{-28.75, -5.6817549271743353e-322, -22.5}, {28.5, 0, -28.75},
                   {-5.6817549271743353e-322, -22.5, -5.6817549271743353e-322}}};
    double theta, s;
    int eps;
    memset(&theta, T_CANARY, sizeof theta);
    memset(&eps, T_CANARY, sizeof eps);
    T_STATUS(p2_isometry_params(&theta, t, &eps, &hi, 0.5), P2_ERANGE);
    CU_ASSERT(t_untouched(&theta, sizeof theta) && t_untouched(t, sizeof t));
    CU_ASSERT(t_untouched(&eps, sizeof eps));

    p2_mat3 hs = {{{10.5, 10.500000000075204, -15.25}, {-15.25, -15.25, -15.25},
                   {-15.249999999947121, -0.25, -3.0138004396316039e-322}}};
    memset(&s, T_CANARY, sizeof s);
    T_STATUS(p2_similarity_params(&s, &theta, t, &eps, &hs, 0.5), P2_ERANGE);
    CU_ASSERT(t_untouched(&s, sizeof s) && t_untouched(&theta, sizeof theta));
    CU_ASSERT(t_untouched(t, sizeof t) && t_untouched(&eps, sizeof eps));

    /* the same parameters where they are representable (h33 subnormal):
     * s = 2^550, t = 2^550 (1, 2) */
    p2_mat3 he = {{{0x1p-500, 0, 0x1p-500}, {0, 0x1p-500, 0x1p-499}, {0, 0, 0x1p-1050}}};
    T_STATUS(p2_similarity_params(&s, &theta, t, &eps, &he, 0.0), P2_OK);
    CU_ASSERT_EQUAL(s, 0x1p550);
    CU_ASSERT_EQUAL(t[0], 0x1p550);
    CU_ASSERT_EQUAL(t[1], 0x1p551);
    CU_ASSERT_EQUAL(theta, 0.0);
    CU_ASSERT_EQUAL(eps, 1);
}

/* SAP with tol = 0: t = (h13, h23) / v33 = 16.25 / 5.7e-321 */
static void test_fuzz_decompose_sap_tiny_v33(void)
{
    p2_mat3 h = {{{1, 1, 16.25}, {1, 31.25, 1.5871858872650045e-319},
                  {1.5871858872650045e-319, 1.5871858872650045e-319, 5.6768142707159228e-321}}};
    p2_decomposition d;
    memset(&d, T_CANARY, sizeof d);
    d.size = sizeof d;
    T_STATUS(p2_decompose_sap(&d, &h, 0.0), P2_ERANGE);
    CU_ASSERT(t_untouched((char *)&d + sizeof d.size, sizeof d - sizeof d.size));
}

/* x2 and x4 1.2e-319 apart: the cross ratio is about 3e315 */
static void test_fuzz_p1_cross_ratio(void)
{
    const double x[8] = {1.0000000000051728, 1.0000000000103455, 1, 1.2440572962282588e-319,
                         24.5, 0.0099996948242187505, 24.5, 0};
    double cr;
    memset(&cr, T_CANARY, sizeof cr);
    T_STATUS(p2_p1_cross_ratio(&cr, x, 0.0), P2_ERANGE);
    CU_ASSERT(t_untouched(&cr, sizeof cr));
    /* brackets of 1e-200 whose products (1e-400) underflow, while the
     * quotient (1 1) / (2 2) = 1/4 is an ordinary number: (1, k 1e-200),
     * k = 0..3, on P^1 and as the points (1, 0, k 1e-200) of the plane */
    const double y[8] = {1, 0, 1, 1e-200, 1, 2e-200, 1, 3e-200};
    T_STATUS(p2_p1_cross_ratio(&cr, y, 0.0), P2_OK);
    CU_ASSERT(fabs(cr - 0.25) <= 8 * DBL_EPSILON);
    p2_vec3 p[4] = {{{1, 0, 0}}, {{1, 0, 1e-200}}, {{1, 0, 2e-200}}, {{1, 0, 3e-200}}};
    T_STATUS(p2_cross_ratio(&cr, p, 0.0), P2_OK);
    CU_ASSERT(fabs(cr - 0.25) <= 8 * DBL_EPSILON);
    T_STATUS(p2_cross_ratio_lines(&cr, p, 0.0), P2_OK);
    CU_ASSERT(fabs(cr - 0.25) <= 8 * DBL_EPSILON);
    /* x1 and x3 1e-320 apart, the other brackets 1: about 1e320 */
    p2_vec3 f[4] = {{{1, 0, 0}}, {{0, 0, 1}}, {{1, 0, 1e-320}}, {{1, 0, 1}}};
    memset(&cr, T_CANARY, sizeof cr);
    T_STATUS(p2_cross_ratio(&cr, f, 0.0), P2_ERANGE);
    T_STATUS(p2_cross_ratio_lines(&cr, f, 0.0), P2_ERANGE);
    CU_ASSERT(t_untouched(&cr, sizeof cr));
}

/* the source spread 1e-132, the destination's 1e181: k = 1e313 */
static void test_fuzz_similarity_fit_scale(void)
{
    const double src[8] = {-1.210722503610171e-132, -1.210722503610171e-132,
                           2.3500952431972133e-173, 2.3500952431961446e-173,
                           2.3500952432061636e-173, 2.3500952432161827e-173,
                           2.3500952432262018e-173, 2.3500952432306102e-173};
    const double dst[8] = {1.9450854229129654e+181, 99.9969482421875, 99.9969482421875,
                           -4062.80517578125, 2.3500952431961446e-173, 0, 0, 18.25};
    p2_mat3 h;
    memset(&h, T_CANARY, sizeof h);
    T_STATUS(p2_similarity_fit(&h, 4, src, dst, NULL, P2_ORIENTATION_REVERSING, 0.0), P2_ERANGE);
    CU_ASSERT(t_untouched(&h, sizeof h));
}

/* the zero image of a singular H is ideal: NaN coordinates, as the page
 * says, counted and flagged */
static void test_fuzz_map_points_stack_zero_image(void)
{
    p2_mat3 h = {{{-9.9999999999999995e-07, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    double xy[2] = {0, 0}, out[2];
    unsigned char ideal = 0;
    size_t n_ideal = 0;
    T_STATUS(p2_map_points_stack(out, &n_ideal, &ideal, 1, &h, 1, xy, 0.001), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 1);
    CU_ASSERT_EQUAL(ideal, 1);
    CU_ASSERT(isnan(out[0]) && isnan(out[1]));
    /* k = 0 sets with n > 0 and NULL arrays: an empty batch (UBSan's zero
     * offset applied to a null pointer in the finiteness check) */
    n_ideal = 7;
    T_STATUS(p2_map_points_stack(NULL, &n_ideal, NULL, 0, NULL, 5, NULL, 0.001), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 0);
}

/* lines whose feet lie within subnormal distances: the conditioning's
 * P2_ERANGE, now on the page, and not P2_EDEGENERATE */
static void test_fuzz_homography_lines_subnormal_feet(void)
{
    double src[18] = {5.7138691941540163e-320, 4, 5.7138691941540163e-320,
                      5.4594253865457743e-320, 0, 0};
    double dst[18] = {0};
    p2_mat3 h;
    memset(&h, T_CANARY, sizeof h);
    T_STATUS(p2_homography_lines(&h, NULL, 6, src, dst, 1e-6), P2_ERANGE);
    CU_ASSERT(t_untouched(&h, sizeof h));
    double pxy[4] = {1.432790372939615e-322, 0, 0, 0}, qxy[4] = {0}, zl[12] = {0};
    T_STATUS(p2_homography_mixed(&h, NULL, 2, pxy, qxy, 4, zl, zl, 0.5), P2_ERANGE);
    CU_ASSERT(t_untouched(&h, sizeof h));
}

/* five orthogonal pairs x = a_i, y = b_i with feet 1e-310 apart */
static void test_fuzz_dual_conic_subnormal_feet(void)
{
    double lines[30];
    for (int i = 0; i < 5; i++) {
        double l[6] = {1, 0, -(i + 1) * 1e-310, 0, 1, -(2 * i + 1) * 1e-310};
        memcpy(lines + 6 * i, l, sizeof l);
    }
    p2_mat3 c;
    memset(&c, T_CANARY, sizeof c);
    T_STATUS(p2_dual_conic_from_orthogonal_lines(&c, 5, lines, 1e-9), P2_ERANGE);
    CU_ASSERT(t_untouched(&c, sizeof c));
}

/* a similarity of points 1e-310 apart: the conditioning's P2_ERANGE */
static void test_fuzz_similarity_robust_subnormal(void)
{
    enum { N = 6 };
    double src[2 * N], dst[2 * N];
    for (int i = 0; i < N; i++) {
        src[2 * i] = (i % 3) * 1e-310;
        src[2 * i + 1] = (i / 3 + i % 2) * 1e-310;
        dst[2 * i] = 2.0 * i;
        dst[2 * i + 1] = 1.0 + i * i;
    }
    p2_mat3 h;
    memset(&h, T_CANARY, sizeof h);
    T_STATUS(p2_similarity_robust(&h, NULL, NULL, N, src, dst, 1.0, NULL, NULL, 0), P2_ERANGE);
    T_STATUS(p2_affine_robust(&h, NULL, NULL, N, src, dst, 1.0, NULL, NULL, 0), P2_ERANGE);
    T_STATUS(p2_homography_robust(&h, NULL, NULL, N, src, dst, 1.0, NULL, NULL, 0), P2_ERANGE);
    CU_ASSERT(t_untouched(&h, sizeof h));
}

/* the work size reads the options the estimators read: a NaN quality is
 * refused there too */
static void test_fuzz_robust_work_size_nan_quality(void)
{
    double q[4] = {1, NAN, 2, 3};
    p2_robust_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    o.quality = q;
    size_t bytes = 12345;
    T_STATUS(p2_robust_work_size(&bytes, 4, &o), P2_ENONFINITE);
    q[1] = INFINITY;
    T_STATUS(p2_robust_work_size(&bytes, 4, &o), P2_ENONFINITE);
    CU_ASSERT_EQUAL(bytes, 12345);
    q[1] = 0.5;
    T_STATUS(p2_robust_work_size(&bytes, 4, &o), P2_OK);
}

/* the correspondences of the far-data tests: 8 points and their images
 * under FAR_H at unit scale, scaled by c below */
enum { N = 8 };
static const double BASE[2 * N] = {0, 0, 1, 0, 1, 1, 0, 1.2, 0.5, 0.4, 0.3, 0.9, 0.7, 0.1, 0.2, 0.6};
static const p2_mat3 FAR_H = {{{1.1, 0.2, 0.3}, {-0.1, 0.9, 0.2}, {0.1, 0.2, 1}}};

static void far_images(double img[2 * N])
{
    size_t n_ideal;
    T_STATUS(p2_map_points(img, &n_ideal, NULL, &FAR_H, N, BASE, 1e-12), P2_OK);
}

static void far_scaled(double src[2 * N], double dst[2 * N], const double img[2 * N], double c)
{
    for (int i = 0; i < 2 * N; i++) {
        src[i] = BASE[i] * c;
        dst[i] = img[i] * c;
    }
}

/* H = [A, c t; v / c, 1] of the far-data tests at scale c, representable
 * at every c (not at unit norm) */
static p2_mat3 far_h(double c)
{
    p2_mat3 h0 = FAR_H;
    for (int i = 0; i < 2; i++) {
        h0.m[i][2] *= c;
        h0.m[2][i] /= c;
    }
    return h0;
}

/* issue item 2: refinement and estimation at coordinates of 1e200 to
 * 1e307.  At unit norm H's vanishing line (of order 1/c^2) underflows: the
 * DLT, and so the estimate, is P2_ERANGE (it gave P2_OK with images 20% off,
 * then P2_EIDEAL with a cost).  A start given at unit norm has lost it, so
 * its conditioned form maps the points to no finite image although it maps
 * every one to a finite point: P2_ERANGE, as an overflow or underflow is
 * not an ideal point.  A start that does map a point to infinity is still
 * P2_EIDEAL. */
static void test_fuzz_refine_far_points(void)
{
    double img[2 * N], src[2 * N], dst[2 * N];
    far_images(img);
    const double scales[] = {1e200, 1e300, 1e307};
    for (int k = 0; k < 3; k++) {
        far_scaled(src, dst, img, scales[k]);
        p2_mat3 g = far_h(scales[k]), out;
        T_STATUS(p2_mat3_normalize(&g, &g), P2_OK);
        CU_ASSERT_EQUAL(g.m[2][0], 0.0); /* lost */
        memset(&out, T_CANARY, sizeof out);
        T_STATUS(p2_homography_dlt(&out, NULL, N, src, dst, NULL, 1e-12), P2_ERANGE);
        for (int cost = P2_COST_NONE; cost <= P2_COST_GOLD; cost++) {
            if (cost != P2_COST_NONE)
                T_STATUS(p2_homography_refine(&out, NULL, NULL, &g, N, src, dst, cost, NULL,
                                              NULL, 0), P2_ERANGE);
            T_STATUS(p2_homography_estimate(&out, NULL, NULL, N, src, dst, cost, NULL, 1e-12,
                                            NULL, 0), P2_ERANGE);
        }
        CU_ASSERT(t_untouched(&out, sizeof out));
    }
    /* an exact start at h33 = 1, [A, c t; v / c, 1], representable at every
     * c: the refined H is returned at unit norm only while that norm holds
     * it (c = 1e100, 1e150: the images to rounding); beyond, its vanishing
     * line (c > 1) or translation (c < 1) would round to zero, which gave
     * P2_OK with images 20% to 100% off, and is P2_ERANGE */
    const double cs[] = {1e100, 1e150, 1e160, 1e300, 1e-200, 1e-300};
    for (int k = 0; k < 6; k++) {
        double c = cs[k];
        p2_mat3 h0 = far_h(c), out;
        far_scaled(src, dst, img, c);
        for (int cost = P2_COST_TRANSFER; cost <= P2_COST_GOLD; cost++) {
            memset(&out, T_CANARY, sizeof out);
            int rc = p2_homography_refine(&out, NULL, NULL, &h0, N, src, dst, cost, NULL, NULL, 0);
            if (k < 2) {
                double rms;
                T_STATUS(rc, P2_OK);
                T_STATUS(p2_residuals(&rms, NULL, &out, N, src, dst, NULL, P2_METRIC_TRANSFER),
                         P2_OK);
                CU_ASSERT(rms <= 1e-14 * c);
            } else {
                T_STATUS(rc, P2_ERANGE);
                CU_ASSERT(t_untouched(&out, sizeof out));
            }
        }
    }
    /* at unit scale, a start whose vanishing line passes through (1, 0) */
    p2_mat3 v = {{{1, 0, 0}, {0, 1, 0}, {1, 0, -1}}}, out;
    T_STATUS(p2_homography_refine(&out, NULL, NULL, &v, N, BASE, img, P2_COST_TRANSFER, NULL,
                                  NULL, 0), P2_EIDEAL);
}

/* issue item 2: every metric finite far from the origin.  At c = 1e100
 * the symmetric error said P2_EDEGENERATE (H's determinant ratio measured
 * the units, ~1/c^2); at 1e200 to 1e307 its H^-1 = adj(H) underflowed to
 * an "ideal" back image and Sampson's e^2 overflowed to P2_ERANGE, where
 * the transfer error was finite. */
static void test_fuzz_residuals_far_points(void)
{
    double img[2 * N], src[2 * N], dst[2 * N];
    far_images(img);
    const double cs[] = {1e100, 1e-100, 1e200, 1e300, 1e307, 1e-300};
    const int metrics[3] = {P2_METRIC_TRANSFER, P2_METRIC_SYMMETRIC, P2_METRIC_SAMPSON};
    for (int k = 0; k < 6; k++) {
        double c = cs[k], r[3];
        far_scaled(src, dst, img, c);
        /* the H at unit norm, as a caller may hold it: beyond 1e+-150 its
         * smallest entries are lost, but it is a finite homography */
        p2_mat3 g = far_h(c);
        T_STATUS(p2_mat3_normalize(&g, &g), P2_OK);
        for (int m = 0; m < 3; m++) {
            T_STATUS(p2_residuals(&r[m], NULL, &g, N, src, dst, NULL, metrics[m]), P2_OK);
            CU_ASSERT(isfinite(r[m]));
        }
        /* at 1e+-100 H is held at unit norm: the images to rounding */
        if (k < 2)
            for (int m = 0; m < 3; m++)
                CU_ASSERT(r[m] <= 1e-12 * c);
        /* sqrt(d(x, H^-1 x')^2 + d(x', H x)^2) >= d(x', H x) */
        CU_ASSERT(r[1] >= r[0] * (1 - 4 * DBL_EPSILON));
    }
}

/* the fuzzer: a NaN src_hat passed with the algebraic metric was accepted
 * (it is read by the reprojection error only, but is an input given) */
static void test_fuzz_residuals_nan_src_hat(void)
{
    p2_mat3 h = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const double src[6] = {8, 8, 8, 8, 8, 8}, dst[6] = {1, 2, 0, 0, 0, 0};
    const double hat[6] = {NAN, NAN, NAN, NAN, 0, 0};
    double rms = 7.0;
    for (int m = P2_METRIC_ALGEBRAIC; m <= P2_METRIC_REPROJECTION; m++)
        T_STATUS(p2_residuals(&rms, NULL, &h, 3, src, dst, hat, m), P2_ENONFINITE);
    CU_ASSERT_EQUAL(rms, 7.0);
    T_STATUS(p2_residuals(&rms, NULL, &h, 3, src, dst, NULL, P2_METRIC_ALGEBRAIC), P2_OK);
}

/* the fuzzer: with P2_COST_NONE the DLT of three coincident images maps a
 * point to infinity; its RMS in info was +inf with P2_OK, and is NaN */
static void test_fuzz_estimate_none_ideal_rms(void)
{
    const double src[8] = {-16, -16, -28.25, -0.25, 0, 13.25, 12, 11};
    const double dst[8] = {12, 0, 0, 0, 0, 0, 0, 0};
    p2_mat3 h;
    p2_refine_info info;
    memset(&info, 0, sizeof info);
    info.size = sizeof info;
    int rc = p2_homography_estimate(&h, NULL, &info, 4, src, dst, P2_COST_NONE, NULL, 0.0, NULL, 0);
    T_STATUS(rc, P2_OK);
    if (rc == P2_OK) {
        double rms;
        CU_ASSERT_EQUAL(p2_residuals(&rms, NULL, &h, 4, src, dst, NULL, P2_METRIC_TRANSFER),
                        P2_EIDEAL);
        CU_ASSERT(isnan(info.initial_rms) && isnan(info.final_rms));
        for (int i = 0; i < 9; i++)
            CU_ASSERT(isfinite(h.m[i / 3][i % 3]));
    }
}

/* the fuzzer: src_hat given as src itself (allowed) changed the sign of
 * H, which was chosen after src_hat was written, from src */
static void test_fuzz_refine_src_hat_alias(void)
{
    const p2_mat3 h0 = {{{-7.5, -9.25, -9.2499999999805453},
                         {-9.2499999999610907, -9.249999999941636, -9.2499999999221814},
                         {-9.2499999999027267, -9.249999999883272, -9.2499999998638174}}};
    const double src[8] = {-9.2499999998443627, -9.2499999998443627, 1, -50588.9892578125,
                           -50588.9892578125, -50588.989257706104, -50588.989257599707,
                           -50588.989257493311};
    const double dst[8] = {-50588.989257136731, -50588.989257030335, -50588.989256923938,
                           -50588.989256817542, -50588.989256817542, -9.25, -9.2499999999805453,
                           -9.2499999999610907};
    p2_mat3 h1, h2;
    double hat[8], same[8];
    memcpy(same, src, sizeof same);
    int rc1 = p2_homography_refine(&h1, hat, NULL, &h0, 4, src, dst, P2_COST_SAMPSON, NULL,
                                   NULL, 0);
    int rc2 = p2_homography_refine(&h2, same, NULL, &h0, 4, same, dst, P2_COST_SAMPSON, NULL,
                                   NULL, 0);
    T_STATUS(rc1, P2_OK);
    T_STATUS(rc2, P2_OK);
    if (rc1 == P2_OK && rc2 == P2_OK) {
        CU_ASSERT(memcmp(&h1, &h2, sizeof h1) == 0);
        CU_ASSERT(memcmp(hat, same, sizeof hat) == 0);
    }
}

/* the fuzzer: with P2_COST_NONE a given opt with a NaN tolerance was
 * accepted (opt is not used there, but is checked as for the costs) */
static void test_fuzz_estimate_none_checks_opt(void)
{
    const double src[8] = {0, 0, 1, 0, 1, 1, 0, 1}, dst[8] = {0, 0, 2, 0, 2, 2, 0, 2};
    p2_refine_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    o.ftol = NAN;
    p2_mat3 h;
    memset(&h, T_CANARY, sizeof h);
    T_STATUS(p2_homography_estimate(&h, NULL, NULL, 4, src, dst, P2_COST_NONE, &o, 1e-9, NULL, 0),
             P2_EINVAL);
    CU_ASSERT(t_untouched(&h, sizeof h));
    o.ftol = 0.0;
    T_STATUS(p2_homography_estimate(&h, NULL, NULL, 4, src, dst, P2_COST_NONE, &o, 1e-9, NULL, 0),
             P2_OK);
    double same[8];
    memcpy(same, src, sizeof same); /* src_hat as src: a copy onto itself */
    T_STATUS(p2_homography_estimate(&h, same, NULL, 4, same, dst, P2_COST_NONE, NULL, 1e-9,
                                    NULL, 0), P2_OK);
    CU_ASSERT(memcmp(same, src, sizeof same) == 0);
}

static CU_TestInfo tests[] = {
    {"affine_decompose: A / h33 beyond DBL_MAX is P2_ERANGE",
     test_fuzz_affine_decompose_tiny_h33},
    {"affine_decompose: A near DBL_MAX is split without overflow",
     test_fuzz_affine_decompose_near_max},
    {"affine/isometry/similarity params: t / h33 beyond DBL_MAX is P2_ERANGE",
     test_fuzz_params_tiny_h33},
    {"decompose_sap: t / v33 beyond DBL_MAX is P2_ERANGE", test_fuzz_decompose_sap_tiny_v33},
    {"cross ratios: P2_ERANGE beyond DBL_MAX, no underflow of the brackets' products",
     test_fuzz_p1_cross_ratio},
    {"similarity_fit: k beyond DBL_MAX is P2_ERANGE", test_fuzz_similarity_fit_scale},
    {"map_points_stack: the zero image is ideal, set to NaN; k = 0 with NULL arrays",
     test_fuzz_map_points_stack_zero_image},
    {"homography_lines/mixed: subnormal feet are P2_ERANGE",
     test_fuzz_homography_lines_subnormal_feet},
    {"dual_conic_from_orthogonal_lines: subnormal feet are P2_ERANGE",
     test_fuzz_dual_conic_subnormal_feet},
    {"robust estimators: a subnormal spread is P2_ERANGE", test_fuzz_similarity_robust_subnormal},
    {"robust_work_size: a NaN or infinite quality is P2_ENONFINITE",
     test_fuzz_robust_work_size_nan_quality},
    {"2: refine/estimate far from the origin: P2_ERANGE, not P2_EIDEAL",
     test_fuzz_refine_far_points},
    {"2: residuals far from the origin: every metric finite", test_fuzz_residuals_far_points},
    {"residuals: a NaN src_hat is refused for every metric", test_fuzz_residuals_nan_src_hat},
    {"estimate, P2_COST_NONE: no finite RMS is NaN, never +inf",
     test_fuzz_estimate_none_ideal_rms},
    {"refine: src_hat as src gives the same H", test_fuzz_refine_src_hat_alias},
    {"estimate, P2_COST_NONE: a given opt is checked", test_fuzz_estimate_none_checks_opt},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_range_fuzz = {"range_fuzz", NULL, NULL, NULL, NULL, tests};
