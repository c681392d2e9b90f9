/*
 * test_range.c — the whole range of doubles (p2geom(3), Range): each break
 * found by the hardening review is a named test here.  Every result outside
 * the range of a double is P2_ERANGE with the outputs untouched; every
 * result inside it is returned, exactly where the page says so.
 */
#include <float.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"

/* a few roundings of the quantity compared: a dot product of 3 terms */
#define RANGE_ULPS (4.0 * DBL_EPSILON)

static int close_rel(double got, double want)
{
    return fabs(got - want) <= RANGE_ULPS * fabs(want);
}

/* 1. the exact 4-point answer for data scaled by 1e-300: one scale for all
 *    of H flushed its entries 3e-300 and the products with x = 1e-300 */
static void test_range_1_map_keeps_tiny_entries(void)
{
    p2_mat3 h = {{{1.1, 0.2, 3e-300}, {-0.1, 0.9, -2e-300}, {1e298, 2e298, 1}}};
    p2_vec3 x = {{1e-300, 0, 1}}, y;
    T_STATUS(p2_map_point(&y, &h, &x, 0.0), P2_OK);
    /* H x as written: every term is a normal number, so this is exact to
     * the rounding of the sum */
    double u = 1.1 * 1e-300 + 3e-300, v = -0.1 * 1e-300 - 2e-300, w = 1e298 * 1e-300 + 1;
    CU_ASSERT(close_rel(y.v[0], u));
    CU_ASSERT(close_rel(y.v[1], v));
    CU_ASSERT(close_rel(y.v[2], w));
    double xy[2] = {1e-300, 0}, out[2];
    size_t n_ideal = 1;
    T_STATUS(p2_map_points(out, &n_ideal, NULL, &h, 1, xy, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 0);
    CU_ASSERT(close_rel(out[0], u / w)); /* 4.06e-300 */
    CU_ASSERT(close_rel(out[1], v / w)); /* -2.08e-300 */

    /* lines and conics: H = diag(2^-1000, 1, 2^1000) spans 2^2000, and the
     * exact images are representable */
    p2_mat3 d = {{{0x1p-1000, 0, 0}, {0, 1, 0}, {0, 0, 0x1p1000}}};
    p2_vec3 l = {{1, 1, 1}}, lp;
    T_STATUS(p2_map_line(&lp, &d, &l, 0.0), P2_OK); /* H^-T l */
    CU_ASSERT_EQUAL(lp.v[0], 0x1p1000);
    CU_ASSERT_EQUAL(lp.v[1], 1.0);
    CU_ASSERT_EQUAL(lp.v[2], 0x1p-1000);
    /* the conic x^2 + y^2 = 1 under the first H, against H^-T C H^-1 in
     * long double (its range holds every product), up to scale */
    p2_mat3 c = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, cp;
    T_STATUS(p2_map_conic(&cp, &h, &c, 0.0), P2_OK);
#if LDBL_MAX_EXP > 4 * DBL_MAX_EXP
    long double a[3][3], r[3][3], rmax = 0, got = 0;
    for (int i = 0; i < 3; i++) /* adj H, which is H^-1 up to scale */
        for (int j = 0; j < 3; j++) {
            int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            a[j][i] = (long double)h.m[i1][j1] * h.m[i2][j2] - (long double)h.m[i1][j2] * h.m[i2][j1];
        }
    for (int i = 0; i < 3; i++) /* r = adj(H)^T C adj(H), C diagonal */
        for (int j = 0; j < 3; j++) {
            r[i][j] = 0;
            for (int k = 0; k < 3; k++)
                r[i][j] += a[k][i] * c.m[k][k] * a[k][j];
            if (fabsl(r[i][j]) > fabsl(rmax)) {
                rmax = r[i][j];
                got = cp.m[i][j];
            }
        }
    /* the two, each divided by its largest entry, agree entry by entry
     * (relative to the entry, for those of at least 1e-250 of the largest) */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            long double want = r[i][j] / rmax;
            if (fabsl(want) > 1e-250L)
                CU_ASSERT(fabsl(cp.m[i][j] / got - want) <= 1e-13L * fabsl(want));
        }
#endif
}

/* 2. residuals: a finite distance of 3.39e273 was +inf (its square
 *    overflowed), and Sampson took an underflow or an overflow for an
 *    ideal point */
static void test_range_2_residuals_finite_distances(void)
{
    p2_mat3 h = {{{-1.13e274, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    double src[8] = {0.3, 0, 0.3, 1, 0.3, -1, 0.3, 2}, dst[8] = {0, 0, 0, 1, 0, -1, 0, 2};
    double rms, per[4];
    T_STATUS(p2_residuals(&rms, per, &h, 4, src, dst, NULL, P2_METRIC_TRANSFER), P2_OK);
    /* the image of (0.3, y) is (-3.39e273, y): every distance is 0.3 |h11| */
    for (int i = 0; i < 4; i++)
        CU_ASSERT(close_rel(per[i], 0.3 * 1.13e274));
    CU_ASSERT(close_rel(rms, 0.3 * 1.13e274));
    /* Sampson on the same H: finite, not "ideal" (its J J^T underflowed) */
    T_STATUS(p2_residuals(&rms, per, &h, 4, src, dst, NULL, P2_METRIC_SAMPSON), P2_OK);
    CU_ASSERT(isfinite(rms) && rms > 0.0);

    /* points of magnitude 1e154 with finite images: J J^T overflowed */
    p2_mat3 g = {{{2, 0, 0}, {0, 2, 0}, {1, 0, 1}}};
    double s2[8] = {1e154, 0, 1e154, 1e153, 2e154, -1e153, 3e154, 5e152};
    double d2[8];
    for (int i = 0; i < 4; i++) { /* the image, moved by 1e-3 */
        double x = s2[2 * i], y = s2[2 * i + 1];
        d2[2 * i] = 2 * x / (x + 1) + 1e-3;
        d2[2 * i + 1] = 2 * y / (x + 1);
    }
    T_STATUS(p2_residuals(&rms, per, &g, 4, s2, d2, NULL, P2_METRIC_SAMPSON), P2_OK);
    CU_ASSERT(isfinite(rms));
    T_STATUS(p2_residuals(&rms, per, &g, 4, s2, d2, NULL, P2_METRIC_TRANSFER), P2_OK);
    CU_ASSERT(isfinite(rms));

    /* a distance beyond DBL_MAX is out of range, per_point untouched */
    double far_src[2] = {1e308, 0}, far_dst[2] = {-1e308, 0}, r1;
    p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    memset(per, T_CANARY, sizeof per);
    T_STATUS(p2_residuals(&r1, per, &eye, 1, far_src, far_dst, NULL, P2_METRIC_TRANSFER),
             P2_ERANGE);
    CU_ASSERT(t_untouched(per, sizeof per));
}

/* the answers of every weighted fit with weights wk and with w */
static void check_weights_relative(int n, const double *src, const double *dst, const double *x1,
                                   const double *y1, const double *w, const double *wk)
{
    const double tol = 1e-12;
    p2_mat3 a, b;
    p2_mat2 a1, b1;
    int eq = 0;
    T_STATUS(p2_homography_dlt(&a, NULL, n, src, dst, w, 1e-12), P2_OK);
    T_STATUS(p2_homography_dlt(&b, NULL, n, src, dst, wk, 1e-12), P2_OK);
    T_STATUS(p2_mat3_proportional(&eq, &a, &b, tol), P2_OK);
    CU_ASSERT(eq);
    T_STATUS(p2_affine_fit(&a, n, src, dst, w, 1e-12), P2_OK);
    T_STATUS(p2_affine_fit(&b, n, src, dst, wk, 1e-12), P2_OK);
    T_STATUS(p2_mat3_proportional(&eq, &a, &b, tol), P2_OK);
    CU_ASSERT(eq);
    T_STATUS(p2_similarity_fit(&a, n, src, dst, w, P2_ORIENTATION_UNDEFINED, 1e-12), P2_OK);
    T_STATUS(p2_similarity_fit(&b, n, src, dst, wk, P2_ORIENTATION_UNDEFINED, 1e-12), P2_OK);
    T_STATUS(p2_mat3_proportional(&eq, &a, &b, tol), P2_OK);
    CU_ASSERT(eq);
    T_STATUS(p2_euclidean_fit(&a, n, src, dst, w, P2_ORIENTATION_UNDEFINED, 1e-12), P2_OK);
    T_STATUS(p2_euclidean_fit(&b, n, src, dst, wk, P2_ORIENTATION_UNDEFINED, 1e-12), P2_OK);
    T_STATUS(p2_mat3_proportional(&eq, &a, &b, tol), P2_OK);
    CU_ASSERT(eq);
    T_STATUS(p2_normalize_points(&a, n, src, w), P2_OK);
    T_STATUS(p2_normalize_points(&b, n, src, wk), P2_OK);
    T_STATUS(p2_mat3_proportional(&eq, &a, &b, tol), P2_OK);
    CU_ASSERT(eq);
    T_STATUS(p2_p1_homography_dlt(&a1, NULL, n, x1, y1, w, 1e-12), P2_OK);
    T_STATUS(p2_p1_homography_dlt(&b1, NULL, n, x1, y1, wk, 1e-12), P2_OK);
    double d2 = 0, n2 = 0;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            d2 += (a1.m[i][j] - b1.m[i][j]) * (a1.m[i][j] - b1.m[i][j]);
            n2 += a1.m[i][j] * a1.m[i][j];
        }
    CU_ASSERT(sqrt(d2) <= tol * sqrt(n2));
}

/* 3. weights are relative: k w gives the answer of w for every k > 0 a
 *    double holds (1e-310 and 4.9e-324 gave P2_ENONFINITE, P2_EDEGENERATE;
 *    1e200 to 1e308 overflowed to P2_EDEGENERATE) */
static void test_range_3_weights_relative(void)
{
    t_rng rng = {3};
    p2_mat3 h = t_homography(&rng);
    enum { N = 12 };
    double src[2 * N], dst[2 * N], w[N], kw[N], x1[N], y1[N];
    for (int i = 0; i < N; i++) {
        src[2 * i] = t_uniform(&rng, -1, 1);
        src[2 * i + 1] = t_uniform(&rng, -1, 1);
        w[i] = t_uniform(&rng, 0.5, 2.0);
        x1[i] = t_uniform(&rng, -1, 1);
        y1[i] = (2 * x1[i] + 1) / (0.3 * x1[i] + 2) + 1e-4 * t_normal(&rng);
    }
    size_t n_ideal;
    T_STATUS(p2_map_points(dst, &n_ideal, NULL, &h, N, src, 1e-12), P2_OK);
    for (int i = 0; i < 2 * N; i++)
        dst[i] += 1e-4 * t_normal(&rng); /* noise: the weights matter */
    /* k w against w (k w rounds like w: 1e-12), and equal weights c
     * against none (c = 4.9e-324 is the smallest double) */
    const double ks[] = {1e-300, 1e-200, 1e200, 1e300, 1e308 / 2.0};
    const double cs[] = {4.9e-324, 1e-310, 1e200, 1e308};
    for (int pass = 0; pass < 2; pass++) {
        const double *base = pass == 0 ? w : NULL;
        size_t m = pass == 0 ? sizeof ks / sizeof ks[0] : sizeof cs / sizeof cs[0];
        for (size_t j = 0; j < m; j++) {
            for (int i = 0; i < N; i++)
                kw[i] = pass == 0 ? w[i] * ks[j] : cs[j];
            check_weights_relative(N, src, dst, x1, y1, base, kw);
        }
    }
}

/* 4. conditioning near 1e307 or subnormal: "degenerate" was wrong.  Near
 *    DBL_MAX the centroid is summed on scaled coordinates; a subnormal
 *    spread, whose scale sqrt(2)/spread exceeds DBL_MAX, is P2_ERANGE */
static void test_range_4_conditioning_range(void)
{
    enum { N = 8 };
    const double base[2 * N] = {0, 0, 1, 0, 1, 1, 0, 1.2, 0.5, 0.4, 0.3, 0.9, 0.7, 0.1, 0.2, 0.6};
    p2_mat3 h = {{{1.1, 0.2, 0.3}, {-0.1, 0.9, 0.2}, {0.1, 0.2, 1}}};
    double img[2 * N], src[2 * N], dst[2 * N], x1[N], y1[N], circle[2 * N];
    size_t n_ideal;
    T_STATUS(p2_map_points(img, &n_ideal, NULL, &h, N, base, 1e-12), P2_OK);
    const double scales[2] = {1e307, 1e-310};
    for (int k = 0; k < 2; k++) {
        double c = scales[k];
        for (int i = 0; i < 2 * N; i++) {
            src[i] = base[i] * c;
            dst[i] = img[i] * c;
        }
        for (int i = 0; i < N; i++) {
            x1[i] = (i + 1) * c;
            y1[i] = (2.0 * (i + 1) + 1) / ((i + 1) + 3.0) * c;
            circle[2 * i] = cos(0.7 * i) * c;
            circle[2 * i + 1] = sin(0.7 * i) * c;
        }
        p2_mat3 out;
        p2_mat2 out1;
        if (k == 0) {
            T_STATUS(p2_normalize_points(&out, N, src, NULL), P2_OK);
            /* the conditioning works at 1e307; H's vanishing line, of order
             * 1e-307 beside its translation of 1, cannot be held at unit
             * norm (p2_homography_dlt(3), Range): P2_ERANGE, and an affine
             * H, which has none, is held */
            T_STATUS(p2_homography_dlt(&out, NULL, N, src, dst, NULL, 1e-12), P2_ERANGE);
            double adst[2 * N];
            for (int i = 0; i < N; i++) {
                adst[2 * i] = (1.1 * base[2 * i] + 0.2 * base[2 * i + 1] + 0.3) * c;
                adst[2 * i + 1] = (-0.1 * base[2 * i] + 0.9 * base[2 * i + 1] + 0.2) * c;
            }
            T_STATUS(p2_homography_dlt(&out, NULL, N, src, adst, NULL, 1e-12), P2_OK);
            T_STATUS(p2_affine_fit(&out, N, src, dst, NULL, 1e-12), P2_OK);
            T_STATUS(p2_similarity_fit(&out, N, src, dst, NULL, P2_ORIENTATION_UNDEFINED, 1e-12),
                     P2_OK);
            T_STATUS(p2_euclidean_fit(&out, N, src, dst, NULL, P2_ORIENTATION_UNDEFINED, 1e-12),
                     P2_OK);
            T_STATUS(p2_p1_homography_dlt(&out1, NULL, N, x1, y1, NULL, 1e-12), P2_OK);
        } else {
            T_STATUS(p2_normalize_points(&out, N, src, NULL), P2_ERANGE);
            T_STATUS(p2_homography_dlt(&out, NULL, N, src, dst, NULL, 1e-12), P2_ERANGE);
            T_STATUS(p2_affine_fit(&out, N, src, dst, NULL, 1e-12), P2_ERANGE);
            T_STATUS(p2_similarity_fit(&out, N, src, dst, NULL, P2_ORIENTATION_UNDEFINED, 1e-12),
                     P2_ERANGE);
            T_STATUS(p2_euclidean_fit(&out, N, src, dst, NULL, P2_ORIENTATION_UNDEFINED, 1e-12),
                     P2_ERANGE);
            T_STATUS(p2_p1_homography_dlt(&out1, NULL, N, x1, y1, NULL, 1e-12), P2_ERANGE);
            /* the conic fits' conditioning and the refinement's frames: the
             * same rule (a conic near 1e307 is not representable at all:
             * p2_conic_fit(3)) */
            T_STATUS(p2_conic_fit(&out, N, circle, 1e-9), P2_ERANGE);
            T_STATUS(p2_conic_fit_ellipse(&out, N, circle, 1e-9), P2_ERANGE);
            p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
            T_STATUS(p2_homography_refine(&out, NULL, NULL, &eye, N, src, dst, P2_COST_TRANSFER,
                                          NULL, NULL, 0), P2_ERANGE);
            T_STATUS(p2_homography_estimate(&out, NULL, NULL, N, src, dst, P2_COST_NONE, NULL,
                                            1e-12, NULL, 0), P2_ERANGE);
        }
    }
}

/* 5. PAS with tol = 0 and a subnormal entry: v = A^-T w = -1e310 was -inf */
static void test_range_5_decompose_pas_subnormal(void)
{
    p2_mat3 h = {{{1, 0, 0}, {0, 1e-310, 0}, {0, -1, 1}}};
    p2_decomposition d;
    memset(&d, T_CANARY, sizeof d);
    d.size = sizeof d;
    T_STATUS(p2_decompose_pas(&d, &h, 0.0), P2_ERANGE);
    CU_ASSERT(t_untouched((char *)&d + sizeof d.size, sizeof d - sizeof d.size));
    T_STATUS(p2_decompose_sap(&d, &h, 0.0), P2_OK);
    CU_ASSERT(isfinite(d.v[0]) && isfinite(d.v[1]) && isfinite(d.scale));
}

/* 6. the h33 = 1 view: a/h33 = 1e310 was Inf with P2_OK */
static void test_range_6_normalize_h33_overflow(void)
{
    p2_mat3 a = {{{1e300, 0, 0}, {0, 1, 0}, {0, 0, 1e-10}}}, out;
    memset(&out, T_CANARY, sizeof out);
    T_STATUS(p2_mat3_normalize_h33(&out, &a, 0.0), P2_ERANGE);
    CU_ASSERT(t_untouched(&out, sizeof out));
}

/* 8. the IEEE overflows: one policy, P2_ERANGE, and a result whose terms
 *    overflow but which a double holds is returned */
static void test_range_8_products(void)
{
    p2_mat3 big = {{{1e200, 0, 0}, {0, 1e200, 0}, {0, 0, 1e200}}}, out;
    p2_vec3 xv = {{1e200, 0, 0}}, yv;
    double det;
    memset(&out, T_CANARY, sizeof out);
    T_STATUS(p2_mat3_mul(&out, &big, &big), P2_ERANGE);
    T_STATUS(p2_mat3_adjugate(&out, &big), P2_ERANGE);
    CU_ASSERT(t_untouched(&out, sizeof out));
    memset(&det, T_CANARY, sizeof det);
    T_STATUS(p2_mat3_det(&det, &big), P2_ERANGE);
    CU_ASSERT(t_untouched(&det, sizeof det));
    memset(&yv, T_CANARY, sizeof yv);
    T_STATUS(p2_mat3_mul_vec(&yv, &big, &xv), P2_ERANGE);
    CU_ASSERT(t_untouched(&yv, sizeof yv));

    /* 4e308 - 3.5e308 = 5e307: the terms overflow, the sum does not */
    p2_mat3 a = {{{1e308, 1e308, 0}, {0, 1, 0}, {0, 0, 1}}};
    p2_mat3 b = {{{4, 0, 0}, {-3.5, 1, 0}, {0, 0, 1}}};
    T_STATUS(p2_mat3_mul(&out, &a, &b), P2_OK);
    CU_ASSERT(close_rel(out.m[0][0], 0.5e308));
    p2_vec3 x2 = {{4, -3.5, 0}};
    T_STATUS(p2_mat3_mul_vec(&yv, &a, &x2), P2_OK);
    CU_ASSERT(close_rel(yv.v[0], 0.5e308));
    /* det diag(1e200, 1e200, 1e-300) = 1e100, adj entry 1e400 */
    p2_mat3 m = {{{1e200, 0, 0}, {0, 1e200, 0}, {0, 0, 1e-300}}};
    T_STATUS(p2_mat3_det(&det, &m), P2_OK);
    CU_ASSERT(close_rel(det, 1e100));
}

static void test_range_8_conics_and_ratios(void)
{
    p2_mat3 c = {{{1e200, 0, 0}, {0, 1e200, 0}, {0, 0, 1e200}}};
    p2_vec3 x = {{1e100, 0, 0}};
    double value, coef[6];
    memset(&value, T_CANARY, sizeof value);
    T_STATUS(p2_conic_eval(&value, &c, &x), P2_ERANGE);
    CU_ASSERT(t_untouched(&value, sizeof value));
    /* x^T C x = 4e308 - 3.61e308: terms overflow, the value does not */
    p2_mat3 q = {{{1e308, 0, 0}, {0, -1e308, 0}, {0, 0, 0}}};
    p2_vec3 x2 = {{2, 1.9, 0}};
    T_STATUS(p2_conic_eval(&value, &q, &x2), P2_OK);
    CU_ASSERT(fabs(value - 0.39e308) <= 1e-14 * 0.39e308);
    p2_mat3 sym = {{{1, 1e308, 0}, {1e308, 1, 0}, {0, 0, 1}}};
    memset(coef, T_CANARY, sizeof coef);
    T_STATUS(p2_conic_to_coeffs(coef, &sym), P2_ERANGE);
    CU_ASSERT(t_untouched(coef, sizeof coef));

    /* two triangles of size 1e200: areas of 1e400, a ratio of 1/2 */
    p2_vec3 t[6] = {{{0, 0, 1}}, {{1e200, 0, 1}}, {{0, 1e200, 1}},
                    {{0, 0, 1}}, {{2e200, 0, 1}}, {{0, 1e200, 1}}};
    double ratio;
    T_STATUS(p2_area_ratio(&ratio, t, 0.0), P2_OK); /* tol 0: no point is ideal */
    CU_ASSERT(close_rel(ratio, 0.5));
    /* lengths of 2e308 (the difference of +-1e308) against 1e308 */
    p2_vec3 p[4] = {{{-1e308, 0, 1}}, {{1e308, 0, 1}}, {{0, 0, 1}}, {{1e308, 0, 1}}};
    T_STATUS(p2_length_ratio(&ratio, p, 0.0), P2_OK);
    CU_ASSERT(close_rel(ratio, 2.0));
}

static void test_range_8_batches(void)
{
    p2_mat3 big = {{{1e200, 0, 0}, {0, 1e200, 0}, {0, 0, 1e200}}};
    double xyw[6] = {1e200, 0, 1, 1, 2, 3}, out[6];
    memset(out, T_CANARY, sizeof out);
    T_STATUS(p2_map_points_h(out, &big, 2, xyw), P2_ERANGE);
    CU_ASSERT(t_untouched(out, sizeof out));
    /* in place, the input is left as it was */
    double copy[6];
    memcpy(copy, xyw, sizeof copy);
    T_STATUS(p2_map_points_h(xyw, &big, 2, xyw), P2_ERANGE);
    CU_ASSERT(memcmp(copy, xyw, sizeof copy) == 0);
    /* large but representable images pass */
    double ok[3] = {1e100, -1e100, 1};
    T_STATUS(p2_map_points_h(out, &big, 1, ok), P2_OK);
    CU_ASSERT_EQUAL(out[0], 1e200 * 1e100);

    p2_mat2 h1 = {{{1e200, 0}, {0, 1}}};
    double x1[4] = {1, 1, 1e200, 1}, y1[4];
    memset(y1, T_CANARY, sizeof y1);
    T_STATUS(p2_p1_map(y1, &h1, 2, x1), P2_ERANGE);
    CU_ASSERT(t_untouched(y1, sizeof y1));
}

/* the range policy in a function added beside this work: a distance to an
 * ellipse beyond DBL_MAX */
static void test_range_ellipse_distances(void)
{
    const double params[5] = {0, 0, 2, 1, 0};
    double xy[4] = {1e308, -1e308, 1.7e308, 1e308}, d[2], foot[4];
    memset(d, T_CANARY, sizeof d);
    T_STATUS(p2_ellipse_distances(d, foot, 2, xy, params), P2_ERANGE);
    CU_ASSERT(t_untouched(d, sizeof d));
}

/* 9. an empty batch with NULL arrays, as the page allows: no arithmetic on
 *    NULL (UBSan's "zero offset applied to null pointer" in the kernels) */
static void test_range_9_empty_batch_null(void)
{
    p2_mat3 h = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    size_t n_ideal = 7;
    T_STATUS(p2_map_points(NULL, &n_ideal, NULL, &h, 0, NULL, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 0);
    T_STATUS(p2_map_points_h(NULL, &h, 0, NULL), P2_OK);
}

static CU_TestInfo tests[] = {
    {"1: map point/points/line/conic keep tiny entries", test_range_1_map_keeps_tiny_entries},
    {"2: residuals are finite distances, overflow is not ideal",
     test_range_2_residuals_finite_distances},
    {"3: weights are relative from 4.9e-324 to 1e308", test_range_3_weights_relative},
    {"4: conditioning near DBL_MAX works, a subnormal spread is P2_ERANGE",
     test_range_4_conditioning_range},
    {"5: PAS with tol 0 and a subnormal: P2_ERANGE, not -inf", test_range_5_decompose_pas_subnormal},
    {"6: normalize_h33 a/h33 beyond DBL_MAX: P2_ERANGE", test_range_6_normalize_h33_overflow},
    {"8: products: P2_ERANGE, or the scaled result", test_range_8_products},
    {"8: conic values, coefficients, ratios", test_range_8_conics_and_ratios},
    {"8: batches: P2_ERANGE before anything is written", test_range_8_batches},
    {"9: empty batches with NULL arrays", test_range_9_empty_batch_null},
    {"ellipse distances beyond DBL_MAX: P2_ERANGE", test_range_ellipse_distances},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_range = {"range", NULL, NULL, NULL, NULL, tests};
