/* test_camera.c — the motions of a plane homography (p2_homography_motion)
 * and their selection by the points' depths (p2_homography_motion_select). */
#include <float.h>
#include <stdio.h>
#include <string.h>

#include "camera_testutil.h"

#define N_SCENES 300

typedef struct scene {
    p2_mat3 k, k2, r, h;
    double t[3], n[3]; /* t over d */
} scene;

/* a random scene: the plane in front of the first camera (n3 >= 0.4),
 * |t/d| in [0.1, 0.6], the second camera turned by up to 30 degrees */
static scene random_scene(t_rng *g)
{
    scene s;
    s.k = c_k(t_uniform(g, 500, 1200), t_uniform(g, 500, 1200), t_uniform(g, 250, 400),
              t_uniform(g, 200, 300), t_uniform(g, -2, 2));
    s.k2 = c_k(t_uniform(g, 500, 1200), t_uniform(g, 500, 1200), t_uniform(g, 250, 400),
               t_uniform(g, 200, 300), 0);
    s.r = c_rotation(g, 0.5);
    do {
        s.n[0] = t_uniform(g, -1, 1);
        s.n[1] = t_uniform(g, -1, 1);
        s.n[2] = t_uniform(g, 0.3, 1);
        c_unit(s.n);
    } while (s.n[2] < 0.4);
    double len = t_uniform(g, 0.1, 0.6);
    for (int i = 0; i < 3; i++)
        s.t[i] = t_normal(g);
    c_unit(s.t);
    for (int i = 0; i < 3; i++)
        s.t[i] *= len;
    s.h = c_motion_h(&s.k, &s.k2, &s.r, s.t, s.n);
    return s;
}

/* the solution nearest the truth: max of the R, t, n errors */
static double best_error(const p2_motion *m, int count, const p2_mat3 *r, const double t[3],
                         const double n[3], int *which)
{
    double best = INFINITY;
    for (int i = 0; i < count; i++) {
        double e = fmax(c_maxdiff(&m[i].r.m[0][0], &r->m[0][0], 9),
                        fmax(c_maxdiff(m[i].t, t, 3), c_maxdiff(m[i].n, n, 3)));
        if (e < best) {
            best = e;
            if (which)
                *which = i;
        }
    }
    return best;
}

static int is_rotation(const p2_mat3 *r, double tol)
{
    p2_mat3 rt;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            rt.m[i][j] = r->m[j][i];
    p2_mat3 p = c_mul(&rt, r), id = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    double det = 0;
    CU_ASSERT_EQUAL(p2_mat3_det(&det, r), P2_OK);
    return c_maxdiff(&p.m[0][0], &id.m[0][0], 9) < tol && fabs(det - 1) < tol;
}

/* The truth among 4 solutions to 1e-9, for H at any scale and sign: the
 * gaps s1 - 1, 1 - s3 are >= ~0.05 here, so the normal's error is a few
 * hundred ulps at most */
static void test_motion_random(void)
{
    t_rng g = {2301};
    for (int k = 0; k < N_SCENES; k++) {
        scene s = random_scene(&g);
        double f = ldexp(t_uniform(&g, 0.5, 1), (int)t_uniform(&g, -300, 300));
        if (k & 1)
            f = -f;
        p2_mat3 h = s.h;
        c_scale(&h, f);
        p2_motion m[4];
        int count = 0;
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &h, &s.k, &s.k2, 1e-9), P2_OK);
        CU_ASSERT_EQUAL(count, 4);
        CU_ASSERT(best_error(m, count, &s.r, s.t, s.n, NULL) < 1e-9);
        for (int i = 0; i < count; i++) {
            CU_ASSERT(is_rotation(&m[i].r, 1e-12));
            CU_ASSERT_DOUBLE_EQUAL(sqrt(m[i].n[0] * m[i].n[0] + m[i].n[1] * m[i].n[1] + m[i].n[2] * m[i].n[2]), 1.0, 1e-14);
            /* each reproduces H: E = R + t n^T */
            p2_mat3 back = c_motion_h(&s.k, &s.k2, &m[i].r, m[i].t, m[i].n);
            CU_ASSERT(T_PROJ_DIST_MAT3(&back, &s.h) < 1e-11);
        }
        /* the pairs (R, t, n), (R, -t, -n), the first with n3 > 0 */
        CU_ASSERT(m[0].n[2] >= 0 && m[2].n[2] >= 0);
        CU_ASSERT(c_maxdiff(&m[0].r.m[0][0], &m[1].r.m[0][0], 9) == 0);
    }
}

/* K2 = NULL is K for both */
static void test_motion_default_k2(void)
{
    t_rng g = {2302};
    scene s = random_scene(&g);
    s.h = c_motion_h(&s.k, &s.k, &s.r, s.t, s.n);
    p2_motion a[4], b[4];
    int na, nb;
    CU_ASSERT_EQUAL_FATAL(p2_homography_motion(a, &na, &s.h, &s.k, NULL, 0), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_homography_motion(b, &nb, &s.h, &s.k, &s.k, 0), P2_OK);
    CU_ASSERT_EQUAL(na, nb);
    CU_ASSERT(memcmp(a, b, (size_t)na * sizeof a[0]) == 0);
    CU_ASSERT(best_error(a, na, &s.r, s.t, s.n, NULL) < 1e-9);
}

/* the special cases: 1 solution for t = 0, 2 for t along the normal */
static void test_motion_special(void)
{
    t_rng g = {2303};
    for (int k = 0; k < 100; k++) {
        scene s = random_scene(&g);
        double zero[3] = {0, 0, 0};
        p2_mat3 h = c_motion_h(&s.k, &s.k2, &s.r, zero, s.n);
        c_scale(&h, k & 1 ? -3.5 : 1e-7);
        p2_motion m[4];
        int count = 0;
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &h, &s.k, &s.k2, 1e-9), P2_OK);
        CU_ASSERT_EQUAL(count, 1);
        CU_ASSERT(c_maxdiff(&m[0].r.m[0][0], &s.r.m[0][0], 9) < 1e-12);
        CU_ASSERT(c_maxdiff(m[0].t, zero, 3) == 0 && c_maxdiff(m[0].n, zero, 3) == 0);
        /* the slots after the solutions are zero */
        p2_motion z4[3];
        memset(z4, 0, sizeof z4);
        CU_ASSERT(memcmp(m + 1, z4, sizeof z4) == 0);
        /* t = a R n: R^T t parallel to n (forward or backward along it) */
        double a = (k & 2 ? 1 : -1) * t_uniform(&g, 0.1, 0.5), rn[3], t[3];
        c_apply(rn, &s.r, s.n);
        for (int i = 0; i < 3; i++)
            t[i] = a * rn[i];
        h = c_motion_h(&s.k, &s.k2, &s.r, t, s.n);
        c_scale(&h, k & 1 ? 1e5 : -1);
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &h, &s.k, &s.k2, 1e-9), P2_OK);
        CU_ASSERT_EQUAL(count, 2);
        CU_ASSERT(best_error(m, count, &s.r, t, s.n, NULL) < 1e-9);
        /* tol = 0: exact equality only, 4 solutions that all reproduce H */
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &h, &s.k, &s.k2, 0), P2_OK);
        CU_ASSERT(count == 2 || count == 4);
        CU_ASSERT(best_error(m, count, &s.r, t, s.n, NULL) < 1e-6);
    }
}

/* near the special case, tol = 0: t = a R n + e u with u perpendicular to
 * R n and e = 1e-6, 4 solutions in close pairs (the gap is of order e^2),
 * the truth among them to the conditioning of the plane's directions,
 * ~eps / e: at most 9e-9 seen, 1e-7 asserted */
static void test_motion_near_special(void)
{
    t_rng g = {2309};
    for (int k = 0; k < 100; k++) {
        scene s = random_scene(&g);
        double rn[3], u[3], t[3], a = (k & 1 ? 1 : -1) * t_uniform(&g, 0.1, 0.5);
        c_apply(rn, &s.r, s.n);
        double z[3] = {0, 0, 1};
        u[0] = rn[1] * z[2] - rn[2] * z[1];
        u[1] = rn[2] * z[0] - rn[0] * z[2];
        u[2] = rn[0] * z[1] - rn[1] * z[0];
        c_unit(u);
        for (int i = 0; i < 3; i++)
            t[i] = a * rn[i] + 1e-6 * u[i];
        p2_mat3 h = c_motion_h(&s.k, &s.k2, &s.r, t, s.n);
        p2_motion m[4];
        int count = 0;
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &h, &s.k, &s.k2, 0), P2_OK);
        CU_ASSERT_EQUAL(count, 4);
        CU_ASSERT(best_error(m, count, &s.r, t, s.n, NULL) < 1e-7);
        for (int i = 0; i < count; i++) {
            p2_mat3 back = c_motion_h(&s.k, &s.k2, &m[i].r, m[i].t, m[i].n);
            CU_ASSERT(T_PROJ_DIST_MAT3(&back, &h) < 1e-11);
        }
    }
}

/* tiny parallax: |t/d| = 1e-6; the rotation stays accurate */
static void test_motion_tiny_parallax(void)
{
    t_rng g = {2304};
    for (int k = 0; k < 100; k++) {
        scene s = random_scene(&g);
        for (int i = 0; i < 3; i++)
            s.t[i] *= 1e-6;
        s.h = c_motion_h(&s.k, &s.k2, &s.r, s.t, s.n);
        p2_motion m[4];
        int count = 0, w = 0;
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &s.h, &s.k, &s.k2, 0), P2_OK);
        CU_ASSERT_EQUAL(count, 4);
        CU_ASSERT(best_error(m, count, &s.r, s.t, s.n, &w) < 1e-6);
        CU_ASSERT(c_maxdiff(&m[w].r.m[0][0], &s.r.m[0][0], 9) < 1e-12);
        CU_ASSERT(c_maxdiff(m[w].t, s.t, 3) < 1e-12);
    }
}

/* OpenCV's own case (modules/calib3d/test/test_homography_decomp.cpp): its
 * H and K, and the expected R, t, n it lists to 15 digits.  OpenCV
 * asserts 1e-3 in the max norm; the listed values are its own output, so
 * they hold to the accuracy of H's 16 printed digits. */
static void test_motion_opencv(void)
{
    const p2_mat3 k = {{{640, 0, 320}, {0, 640, 240}, {0, 0, 1}}};
    const p2_mat3 h = {{{2.649157564634028, 4.583875997496426, 70.694447785121326},
                        {-1.072756858861583, 3.533262150437228, 1513.656999614321649},
                        {0.001303887589576, 0.003042206876298, 1.000000000000000}}};
    const p2_mat3 r = {{{0.43307983549125, 0.545749113549648, -0.717356090899523},
                        {-0.85630229674426, 0.497582023798831, -0.138414255706431},
                        {0.281404038139784, 0.67421809131173, 0.682818960388909}}};
    const double t[3] = {1.826751712278038, 1.264718492450820, 0.195080809998819};
    const double n[3] = {0.244875830334816, 0.480857890778889, 0.841909446789566};
    p2_motion m[4];
    int count = 0;
    CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &h, &k, NULL, 1e-9), P2_OK);
    CU_ASSERT_EQUAL(count, 4);
    CU_ASSERT(best_error(m, count, &r, t, n, NULL) < 1e-3);
    CU_ASSERT(best_error(m, count, &r, t, n, NULL) < 1e-9);
}

/* points of the plane seen by both cameras: pixels of the first view
 * inside 640 x 480, back-projected on the plane, kept when in front of
 * both; then optionally noise of sigma pixels */
static size_t scene_points(double *src, double *dst, size_t want, const scene *s, t_rng *g,
                           double sigma)
{
    p2_mat3 ki = c_kinv(&s->k);
    size_t n = 0;
    for (int tries = 0; n < want && tries < 100000; tries++) {
        double x[3] = {t_uniform(g, 0, 640), t_uniform(g, 0, 480), 1}, m1[3], x1[3], x2[3], y[3];
        c_apply(m1, &ki, x);
        double dn = s->n[0] * m1[0] + s->n[1] * m1[1] + s->n[2] * m1[2];
        if (!(dn > 0))
            continue;
        for (int i = 0; i < 3; i++)
            x1[i] = m1[i] / dn; /* d = 1 */
        c_apply(x2, &s->r, x1);
        for (int i = 0; i < 3; i++)
            x2[i] += s->t[i];
        if (!(x2[2] > 0.05))
            continue;
        c_apply(y, &s->k2, x2);
        src[2 * n] = x[0] + sigma * t_normal(g);
        src[2 * n + 1] = x[1] + sigma * t_normal(g);
        dst[2 * n] = y[0] / y[2] + sigma * t_normal(g);
        dst[2 * n + 1] = y[1] / y[2] + sigma * t_normal(g);
        n++;
    }
    return n;
}

/* the selection keeps the true motion, and only solutions with every
 * point in front */
static void test_select_keeps_truth(void)
{
    t_rng g = {2305};
    int unique = 0;
    for (int k = 0; k < N_SCENES; k++) {
        scene s = random_scene(&g);
        double src[80], dst[80];
        size_t n = scene_points(src, dst, 40, &s, &g, 0);
        CU_ASSERT_FATAL(n == 40);
        p2_motion m[4], kept[4];
        int count, nk = -1;
        size_t behind[8];
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &s.h, &s.k, &s.k2, 1e-9), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion_select(kept, &nk, behind, m, count, &s.k, &s.k2,
                                                          n, src, dst), P2_OK);
        CU_ASSERT(nk >= 1 && nk <= 2);
        CU_ASSERT(best_error(kept, nk, &s.r, s.t, s.n, NULL) < 1e-9);
        int zero = 0;
        for (int i = 0; i < count; i++)
            zero += behind[2 * i] == 0 && behind[2 * i + 1] == 0;
        CU_ASSERT_EQUAL(zero, nk);
        /* the twin (R, -t, -n) of the truth has every point behind camera 1 */
        int w = 0;
        best_error(m, count, &s.r, s.t, s.n, &w);
        CU_ASSERT_EQUAL(behind[2 * (w ^ 1)], n);
        unique += nk == 1;
    }
    /* the two-fold ambiguity of a plane (both n3 > 0 solutions with every
     * point in front) is physical: the rule resolves it on some scenes */
    CU_ASSERT(unique > 0);
}

/* under sigma = 0.5 px, H by the DLT on 60 matches: a selected R (one of
 * at most two: the plane's two-fold ambiguity) within 1 degree on >= 95%
 * of the scenes */
static void test_select_noise(void)
{
    t_rng g = {2306};
    int good = 0, total = 0;
    for (int k = 0; k < N_SCENES; k++) {
        scene s = random_scene(&g);
        double src[120], dst[120];
        size_t n = scene_points(src, dst, 60, &s, &g, 0.5);
        p2_mat3 h;
        p2_motion m[4], kept[4];
        int count, nk = 0;
        if (p2_homography_dlt(&h, NULL, n, src, dst, NULL, 1e-12) != P2_OK)
            continue;
        total++;
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &h, &s.k, &s.k2, 1e-9), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion_select(kept, &nk, NULL, m, count, &s.k, &s.k2, n,
                                                          src, dst), P2_OK);
        int w = 0;
        best_error(kept, nk, &s.r, s.t, s.n, &w);
        good += nk >= 1 && c_rot_angle(&kept[w].r, &s.r) < 3.14159265358979323846 / 180;
    }
    CU_ASSERT(total == N_SCENES);
    CU_ASSERT(good >= 0.95 * total);
}

/* a change of pixel frame, x -> a x + b with K -> T K, K2 -> T K2 and
 * H -> T H T^-1: the same motions (10^+-100 scales, 10^8 shifts) */
static void test_motion_frame(void)
/* (10^8 image sizes is the pose's and the calibration's frame test) */
{
    t_rng g = {2307};
    for (int k = 0; k < 100; k++) {
        scene s = random_scene(&g);
        double a = pow(10, t_uniform(&g, -100, 100)), bx = t_uniform(&g, -1e3, 1e3) * 640,
               by = t_uniform(&g, -1e3, 1e3) * 480;
        if (k % 3 == 0)
            bx = by = 0;
        p2_mat3 t = {{{a, 0, a * bx}, {0, a, a * by}, {0, 0, 1}}};
        p2_mat3 ti = {{{1 / a, 0, -bx}, {0, 1 / a, -by}, {0, 0, 1}}};
        p2_mat3 kk = c_mul(&t, &s.k), kk2 = c_mul(&t, &s.k2), th = c_mul(&t, &s.h);
        p2_mat3 hh = c_mul(&th, &ti);
        p2_motion m0[4], m1[4];
        int n0, n1;
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m0, &n0, &s.h, &s.k, &s.k2, 1e-9), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m1, &n1, &hh, &kk, &kk2, 1e-9), P2_OK);
        CU_ASSERT_EQUAL_FATAL(n0, n1);
        /* a shift b costs T H T^-1 ~ (b / f)^2 eps of its entries: 1e3
         * images, ~1e-10; beyond, the shifted H itself no longer holds the
         * motion */
        double tol = bx == 0 ? 1e-12 : 1e-7;
        /* the same set (the pairs' order follows the SVD's signs) */
        for (int i = 0; i < n0; i++) {
            double e = best_error(m1, n1, &m0[i].r, m0[i].t, m0[i].n, NULL);
            CU_ASSERT(e < tol);
        }
    }
}

static void test_motion_bad_input(void)
{
    const p2_mat3 k = {{{640, 0, 320}, {0, 640, 240}, {0, 0, 1}}};
    p2_mat3 h = {{{1, 0.1, 3}, {0, 1.1, 2}, {1e-4, 0, 1}}};
    p2_motion m[4], keep[4];
    int count = 7;
    memset(m, 0xA5, sizeof m);
    memcpy(keep, m, sizeof m);
    T_STATUS(p2_homography_motion(NULL, &count, &h, &k, NULL, 0), P2_EINVAL);
    T_STATUS(p2_homography_motion(m, NULL, &h, &k, NULL, 0), P2_EINVAL);
    T_STATUS(p2_homography_motion(m, &count, NULL, &k, NULL, 0), P2_EINVAL);
    T_STATUS(p2_homography_motion(m, &count, &h, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_homography_motion(m, &count, &h, &k, NULL, -1), P2_EINVAL);
    T_STATUS(p2_homography_motion(m, &count, &h, &k, NULL, NAN), P2_EINVAL);
    p2_mat3 bad = k;
    bad.m[1][0] = 1;
    T_STATUS(p2_homography_motion(m, &count, &h, &bad, NULL, 0), P2_EINVAL);
    bad = k;
    bad.m[0][0] = -640;
    T_STATUS(p2_homography_motion(m, &count, &h, &k, &bad, 0), P2_EINVAL);
    bad = k;
    bad.m[2][2] = 0;
    T_STATUS(p2_homography_motion(m, &count, &h, &bad, NULL, 0), P2_EINVAL);
    bad = k;
    bad.m[0][2] = INFINITY;
    T_STATUS(p2_homography_motion(m, &count, &h, &bad, NULL, 0), P2_ENONFINITE);
    T_STATUS(p2_homography_motion(m, &count, &h, &k, &bad, 0), P2_ENONFINITE);
    p2_mat3 hn = h;
    hn.m[2][1] = NAN;
    T_STATUS(p2_homography_motion(m, &count, &hn, &k, NULL, 0), P2_ENONFINITE);
    p2_mat3 zero = {{{0}}}, sing = {{{1, 2, 3}, {2, 4, 6}, {0, 1, 1}}};
    T_STATUS(p2_homography_motion(m, &count, &zero, &k, NULL, 0), P2_EDEGENERATE);
    T_STATUS(p2_homography_motion(m, &count, &sing, &k, NULL, 0), P2_EDEGENERATE);
    CU_ASSERT(memcmp(m, keep, sizeof m) == 0);
    CU_ASSERT_EQUAL(count, 7);
    /* a K at another scale (k33 = 2) is the same camera */
    p2_mat3 k2x = k;
    c_scale(&k2x, 2);
    p2_motion a[4], b[4];
    int na, nb;
    CU_ASSERT_EQUAL_FATAL(p2_homography_motion(a, &na, &h, &k, NULL, 0), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_homography_motion(b, &nb, &h, &k2x, NULL, 0), P2_OK);
    CU_ASSERT(na == nb && c_maxdiff(&a[0].r.m[0][0], &b[0].r.m[0][0], 9) < 1e-14);
}

static void test_select_bad_input(void)
{
    t_rng g = {2308};
    scene s = random_scene(&g);
    double src[20], dst[20];
    size_t n = scene_points(src, dst, 10, &s, &g, 0);
    p2_motion m[4], kept[4], keep[4];
    int count, nk = 9;
    size_t behind[8], bkeep[8];
    CU_ASSERT_EQUAL_FATAL(p2_homography_motion(m, &count, &s.h, &s.k, &s.k2, 1e-9), P2_OK);
    memset(kept, 0x5A, sizeof kept);
    memcpy(keep, kept, sizeof kept);
    memset(behind, 0x5A, sizeof behind);
    memcpy(bkeep, behind, sizeof behind);
    T_STATUS(p2_homography_motion_select(NULL, &nk, behind, m, count, &s.k, &s.k2, n, src, dst), P2_EINVAL);
    T_STATUS(p2_homography_motion_select(kept, NULL, behind, m, count, &s.k, &s.k2, n, src, dst), P2_EINVAL);
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, NULL, count, &s.k, &s.k2, n, src, dst), P2_EINVAL);
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, count, NULL, &s.k2, n, src, dst), P2_EINVAL);
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, count, &s.k, &s.k2, n, NULL, dst), P2_EINVAL);
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, count, &s.k, &s.k2, n, src, NULL), P2_EINVAL);
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, 0, &s.k, &s.k2, n, src, dst), P2_EINVAL);
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, 5, &s.k, &s.k2, n, src, dst), P2_EINVAL);
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, count, &s.k, &s.k2, 0, src, dst), P2_EINVAL);
    p2_mat3 bad = s.k;
    bad.m[2][0] = 1e-3;
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, count, &bad, &s.k2, n, src, dst), P2_EINVAL);
    double sn = src[3];
    src[3] = NAN;
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, count, &s.k, &s.k2, n, src, dst), P2_ENONFINITE);
    src[3] = sn;
    p2_motion mb[4];
    memcpy(mb, m, sizeof m);
    mb[1].n[0] = INFINITY;
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, mb, count, &s.k, &s.k2, n, src, dst), P2_ENONFINITE);
    /* a slot after count is read too */
    memcpy(mb, m, sizeof m);
    mb[3].r.m[1][1] = NAN;
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, mb, 1, &s.k, &s.k2, n, src, dst), P2_ENONFINITE);
    bad = s.k2;
    bad.m[1][1] = NAN;
    T_STATUS(p2_homography_motion_select(kept, &nk, behind, m, count, &s.k, &bad, n, src, dst), P2_ENONFINITE);
    CU_ASSERT(memcmp(kept, keep, sizeof kept) == 0);
    CU_ASSERT(memcmp(behind, bkeep, sizeof behind) == 0);
    CU_ASSERT_EQUAL(nk, 9);
    /* the truth's twin (R, -t, -n) alone: none in front, and behind says
     * every point is behind the first camera */
    int w = 0;
    best_error(m, count, &s.r, s.t, s.n, &w);
    p2_motion twin[4];
    memset(twin, 0, sizeof twin);
    twin[0] = m[w ^ 1];
    CU_ASSERT_EQUAL(p2_homography_motion_select(kept, &nk, behind, twin, 1, &s.k, &s.k2, n, src, dst), P2_OK);
    CU_ASSERT_EQUAL(nk, 0);
    CU_ASSERT_EQUAL(behind[0], n);
}

static CU_TestInfo tests[] = {
    {"motion: the truth among 4 to 1e-9, H at any scale and sign", test_motion_random},
    {"motion: K2 = NULL", test_motion_default_k2},
    {"motion: 1 solution for t = 0, 2 for t along n", test_motion_special},
    {"motion: near translation along n", test_motion_near_special},
    {"motion: tiny parallax", test_motion_tiny_parallax},
    {"motion: OpenCV's test_homography_decomp case", test_motion_opencv},
    {"motion: pixel frame changes (10^+-100, 10^8 shifts)", test_motion_frame},
    {"select: keeps the truth, behind counts", test_select_keeps_truth},
    {"select: sigma 0.5 px, R within 1 degree on 95%", test_select_noise},
    {"motion: NULL, NaN, bad K, degenerate H", test_motion_bad_input},
    {"select: NULL, counts, NaN, none in front", test_select_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_camera = {"camera", NULL, NULL, NULL, NULL, tests};
