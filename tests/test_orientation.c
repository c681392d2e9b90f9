/* test_orientation.c — every estimator returns H with the sign that puts
 * its inputs in front (w > 0 for the images of the points, positive
 * multiples for the lines), the majority when they disagree; and a warp
 * under such an H draws the picture. */
#include <string.h>

#include "testutil.h"

static double w_of(const p2_mat3 *h, const double *xy)
{
    return h->m[2][0] * xy[0] + h->m[2][1] * xy[1] + h->m[2][2];
}

/* n points in [0, 640] x [0, 480] and their images under h (all finite) */
static void pairs(t_rng *r, const p2_mat3 *h, size_t n, double *src, double *dst)
{
    for (size_t i = 0; i < n; i++) {
        double x = t_uniform(r, 0, 640), y = t_uniform(r, 0, 480);
        double w = w_of(h, (double[2]){x, y});
        src[2 * i] = x;
        src[2 * i + 1] = y;
        dst[2 * i] = (h->m[0][0] * x + h->m[0][1] * y + h->m[0][2]) / w;
        dst[2 * i + 1] = (h->m[1][0] * x + h->m[1][1] * y + h->m[1][2]) / w;
    }
}

static size_t in_front(const p2_mat3 *h, size_t n, const double *src)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        k += w_of(h, src + 2 * i) > 0;
    return k;
}

/* a perspective H with every point of [0, 640] x [0, 480] in front, times
 * sign */
static p2_mat3 view(t_rng *r, double sign)
{
    p2_mat3 h = {{{1 + 0.2 * t_uniform(r, -1, 1), 0.1 * t_uniform(r, -1, 1), 30},
                  {0.1 * t_uniform(r, -1, 1), 1 + 0.2 * t_uniform(r, -1, 1), -20},
                  {3e-4 * t_uniform(r, -1, 1), 3e-4 * t_uniform(r, -1, 1), 1}}};
    for (int i = 0; i < 9; i++)
        (&h.m[0][0])[i] *= sign;
    return h;
}

#define N 40

/* the true H given as +H or -H: every estimator answers with the sign that
 * puts all the points in front */
static void test_points_in_front(void)
{
    t_rng r = {301};
    for (int trial = 0; trial < 40; trial++) {
        p2_mat3 h = view(&r, trial % 2 ? -1.0 : 1.0), e;
        double src[2 * N], dst[2 * N];
        pairs(&r, &h, N, src, dst);
        CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&e, src, dst, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(in_front(&e, 4, src), 4);
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, NULL, N, src, dst, NULL, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(in_front(&e, N, src), N);
        CU_ASSERT_EQUAL_FATAL(p2_homography_mixed(&e, NULL, N, src, dst, 0, NULL, NULL, 1e-12),
                              P2_OK);
        CU_ASSERT_EQUAL(in_front(&e, N, src), N);
        /* the refinement from the wrong sign comes back with the right one */
        p2_mat3 minus = e;
        for (int i = 0; i < 9; i++)
            (&minus.m[0][0])[i] = -(&minus.m[0][0])[i];
        for (int cost = P2_COST_TRANSFER; cost <= P2_COST_GOLD; cost++) {
            double shat[2 * N];
            CU_ASSERT_EQUAL_FATAL(p2_homography_refine(&e, shat, NULL, &minus, N, src, dst, cost,
                                                       NULL, NULL, 0), P2_OK);
            CU_ASSERT_EQUAL(in_front(&e, N, src), N);
            CU_ASSERT_EQUAL_FATAL(p2_homography_estimate(&e, shat, NULL, N, src, dst, cost, NULL,
                                                         1e-12, NULL, 0), P2_OK);
            CU_ASSERT_EQUAL(in_front(&e, N, src), N);
        }
    }
}

/* the robust estimator, with a quarter of outliers: in front too */
static void test_robust_in_front(void)
{
    t_rng r = {305};
    for (int trial = 0; trial < 10; trial++) {
        p2_mat3 h = view(&r, trial % 2 ? -1.0 : 1.0), e;
        double src[2 * N], dst[2 * N];
        pairs(&r, &h, N, src, dst);
        for (size_t i = 0; i < N / 4; i++) {
            dst[2 * i] += t_uniform(&r, 50, 100);
            dst[2 * i + 1] -= t_uniform(&r, 50, 100);
        }
        CU_ASSERT_EQUAL_FATAL(p2_homography_robust(&e, NULL, NULL, N, src, dst, 2.0, NULL, NULL, 0),
                              P2_OK);
        CU_ASSERT_EQUAL(in_front(&e, N, src), N);
    }
}

/* points on both sides of the vanishing line: the sign of the majority */
static void test_points_majority(void)
{
    t_rng r = {302};
    /* w = 1 - x / 500: the points with x > 500 are behind */
    const p2_mat3 h = {{{1, 0, 0}, {0, 1, 0}, {-2e-3, 0, 1}}};
    for (int trial = 0; trial < 20; trial++) {
        double src[2 * N], dst[2 * N];
        for (size_t i = 0; i < N; i++) {
            /* 30 in front, 10 behind */
            src[2 * i] = i < 30 ? t_uniform(&r, 0, 450) : t_uniform(&r, 560, 900);
            src[2 * i + 1] = t_uniform(&r, 0, 480);
            double w = w_of(&h, src + 2 * i);
            dst[2 * i] = src[2 * i] / w;
            dst[2 * i + 1] = src[2 * i + 1] / w;
        }
        p2_mat3 e;
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, NULL, N, src, dst, NULL, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(in_front(&e, N, src), 30);
        /* weights: the points behind weigh more, but count the same */
        double w[N];
        for (size_t i = 0; i < N; i++)
            w[i] = i < 30 ? 0.1 : 10;
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, NULL, N, src, dst, w, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(in_front(&e, N, src), 30);
        /* the 4-point solve on 3 in front and 1 behind */
        double s4[8] = {src[0], src[1], src[2], src[3], src[4], src[5], src[60], src[61]};
        double d4[8] = {dst[0], dst[1], dst[2], dst[3], dst[4], dst[5], dst[60], dst[61]};
        CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&e, s4, d4, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(in_front(&e, 4, s4), 3);
    }
}

/* lines l' = k H^-T l with k > 0: H maps each l to a positive multiple of
 * its l', whatever the sign of the H they were made with */
static void test_lines_oriented(void)
{
    t_rng r = {303};
    for (int trial = 0; trial < 40; trial++) {
        p2_mat3 h = view(&r, trial % 2 ? -1.0 : 1.0), g = t_inverse(&h), e, ei;
        double src[3 * 8], dst[3 * 8];
        for (int i = 0; i < 8; i++) {
            double l[3] = {t_uniform(&r, -1, 1), t_uniform(&r, -1, 1), t_uniform(&r, -300, 300)};
            double k = t_uniform(&r, 0.5, 2);
            for (int j = 0; j < 3; j++) {
                src[3 * i + j] = l[j];
                /* H^-T l: column j of H^-1 dotted with l */
                dst[3 * i + j] = k * (g.m[0][j] * l[0] + g.m[1][j] * l[1] + g.m[2][j] * l[2]);
            }
        }
        CU_ASSERT_EQUAL_FATAL(p2_homography_lines(&e, NULL, 8, src, dst, 1e-12), P2_OK);
        ei = t_inverse(&e);
        int agree = 0;
        for (int i = 0; i < 8; i++) {
            double d = 0;
            for (int j = 0; j < 3; j++)
                d += (ei.m[0][j] * src[3 * i] + ei.m[1][j] * src[3 * i + 1]
                      + ei.m[2][j] * src[3 * i + 2]) * dst[3 * i + j];
            agree += d > 0;
        }
        CU_ASSERT_EQUAL(agree, 8);
        /* and then it is the H they were made with, sign included */
        CU_ASSERT(T_PROJ_DIST_MAT3(&e, &h) < 1e-9);
        double dot = 0;
        for (int i = 0; i < 9; i++)
            dot += (&e.m[0][0])[i] * (&h.m[0][0])[i];
        CU_ASSERT(dot > 0);
    }
}

/* the estimated H, given as the warp's H, draws the picture: the centre
 * pixel of the destination is the source's, not the border */
static void test_estimate_then_warp(void)
{
    t_rng r = {304};
    unsigned char sbuf[64 * 48], dbuf[64 * 48];
    for (size_t i = 0; i < sizeof sbuf; i++)
        sbuf[i] = (unsigned char)(100 + i % 7);
    for (int trial = 0; trial < 10; trial++) {
        p2_mat3 h = view(&r, trial % 2 ? -1.0 : 1.0), e;
        for (int i = 0; i < 2; i++) /* scaled to the 64 x 48 picture */
            for (int j = 0; j < 3; j++)
                h.m[i][j] *= 0.1;
        double src[2 * N], dst[2 * N];
        pairs(&r, &h, N, src, dst);
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, NULL, N, src, dst, NULL, 1e-12), P2_OK);
        /* a destination with the image of the source's centre at its centre */
        const p2_image si = {64, 48, 64, 1, P2_SAMPLE_U8, sbuf};
        const p2_image di = {64, 48, 64, 1, P2_SAMPLE_U8, dbuf};
        memset(dbuf, 0, sizeof dbuf);
        double c[2] = {32, 24}, u[2];
        double w = w_of(&e, c);
        u[0] = (e.m[0][0] * 32 + e.m[0][1] * 24 + e.m[0][2]) / w;
        u[1] = (e.m[1][0] * 32 + e.m[1][1] * 24 + e.m[1][2]) / w;
        p2_mat3 t = {{{1, 0, 32 - u[0]}, {0, 1, 24 - u[1]}, {0, 0, 1}}}, te;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_mul(&te, &t, &e), P2_OK);
        p2_warp_options o;
        memset(&o, 0, sizeof o);
        o.size = sizeof o;
        o.interpolation = P2_INTERP_NEAREST;
        CU_ASSERT_EQUAL_FATAL(p2_warp(&di, &si, &te, &o), P2_OK);
        CU_ASSERT(dbuf[24 * 64 + 32] >= 100);
    }
}

static CU_TestInfo tests[] = {
    {"4-point, DLT, mixed, refinement: the points in front", test_points_in_front},
    {"robust: the points in front", test_robust_in_front},
    {"points on both sides of the vanishing line: the majority", test_points_majority},
    {"lines: mapped to positive multiples, the H they came from", test_lines_oriented},
    {"an estimated H warps the picture into view", test_estimate_then_warp},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_orientation = {"orientation", NULL, NULL, NULL, NULL, tests};
