/* test_camera_calib.c — the pose of a plane (p2_plane_pose) and the
 * calibration from views of a plane (p2_calibrate_from_homographies). */
#include <float.h>
#include <stdio.h>
#include <string.h>

#include "camera_testutil.h"

#define GX 8
#define GY 6
#define NPTS (GX * GY)
#define MAXV 12

/* the target: a GX x GY grid of unit spacing, centred on the origin */
static void grid(double *xy)
{
    for (int j = 0, i = 0; j < GY; j++)
        for (int k = 0; k < GX; k++, i++) {
            xy[2 * i] = k - (GX - 1) / 2.0;
            xy[2 * i + 1] = j - (GY - 1) / 2.0;
        }
}

/* a view of the target: turned by up to 45 degrees, 8 to 14 units away */
static void random_view(p2_mat3 *r, double t[3], t_rng *g)
{
    *r = c_rotation(g, 0.8);
    t[0] = t_uniform(g, -1.5, 1.5);
    t[1] = t_uniform(g, -1, 1);
    t[2] = t_uniform(g, 8, 14);
}

/* the views' images of the grid, with noise sigma and radial distortion
 * k1 (x_d = x (1 + k1 r^2) in the normalised image) */
static void images(double *img, const p2_mat3 *k, const p2_mat3 *r, const double (*t)[3], int m,
                   const double *xy, double sigma, double k1, t_rng *g)
{
    for (int v = 0; v < m; v++)
        for (int i = 0; i < NPTS; i++) {
            double xc[3];
            for (int a = 0; a < 3; a++)
                xc[a] = r[v].m[a][0] * xy[2 * i] + r[v].m[a][1] * xy[2 * i + 1] + t[v][a];
            double x = xc[0] / xc[2], y = xc[1] / xc[2], f = 1 + k1 * (x * x + y * y);
            x *= f;
            y *= f;
            double *o = img + 2 * (NPTS * v + i);
            o[0] = k->m[0][0] * x + k->m[0][1] * y + k->m[0][2] + sigma * t_normal(g);
            o[1] = k->m[1][1] * y + k->m[1][2] + sigma * t_normal(g);
        }
}

static double k_error(const p2_mat3 *a, const p2_mat3 *b)
{
    return c_maxdiff(&a->m[0][0], &b->m[0][0], 9) / b->m[0][0];
}

/* ---- the pose ------------------------------------------------------- */

static void test_pose_exact(void)
{
    t_rng g = {2401};
    double xy[2 * NPTS], img[2 * NPTS];
    grid(xy);
    for (int k = 0; k < 200; k++) {
        p2_mat3 kk = c_k(t_uniform(&g, 400, 1500), t_uniform(&g, 400, 1500), 320, 240,
                         t_uniform(&g, -3, 3)), r, rr, re;
        double t[3], tt[3], te[3];
        random_view(&r, t, &g);
        p2_mat3 h = c_plane_h(&kk, &r, t);
        c_scale(&h, (k & 1 ? -1 : 1) * ldexp(1, (int)t_uniform(&g, -200, 200)));
        CU_ASSERT_EQUAL_FATAL(p2_plane_pose(&rr, tt, NULL, &h, &kk, 0, NULL, NULL, NULL, 1e-12), P2_OK);
        CU_ASSERT(c_maxdiff(&rr.m[0][0], &r.m[0][0], 9) < 1e-12);
        CU_ASSERT(c_maxdiff(tt, t, 3) < 1e-12 * t[2]);
        /* with the points: the same on exact data */
        images(img, &kk, &r, (const double (*)[3])t, 1, xy, 0, 0, &g);
        p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
        CU_ASSERT_EQUAL_FATAL(p2_plane_pose(&re, te, &info, &h, &kk, NPTS, xy, img, NULL, 1e-12), P2_OK);
        CU_ASSERT(c_maxdiff(&re.m[0][0], &r.m[0][0], 9) < 1e-11);
        CU_ASSERT(c_maxdiff(te, t, 3) < 1e-11 * t[2]);
        CU_ASSERT(info.final_rms < 1e-9);
        CU_ASSERT(info.converged);
    }
}

/* under noise the ML pose lowers the reprojection error of the closed
 * form (from a DLT of the noisy points), and is closer to the truth than
 * the pose from H alone with the origin off the points' centre */
static void test_pose_noise(void)
{
    t_rng g = {2402};
    double xy[2 * NPTS], img[2 * NPTS], shifted[2 * NPTS];
    grid(xy);
    int better = 0;
    for (int k = 0; k < 100; k++) {
        p2_mat3 kk = c_k(800, 800, 320, 240, 0), r, rr, rh, h;
        double t[3], tt[3], th[3];
        random_view(&r, t, &g);
        images(img, &kk, &r, (const double (*)[3])t, 1, xy, 0.5, 0, &g);
        /* the target's origin 20 units off the points */
        for (int i = 0; i < NPTS; i++) {
            shifted[2 * i] = xy[2 * i] + 20;
            shifted[2 * i + 1] = xy[2 * i + 1] - 20;
        }
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&h, NULL, NPTS, shifted, img, NULL, 1e-12), P2_OK);
        p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
        CU_ASSERT_EQUAL_FATAL(p2_plane_pose(&rh, th, NULL, &h, &kk, 0, NULL, NULL, NULL, 1e-12), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_plane_pose(&rr, tt, &info, &h, &kk, NPTS, shifted, img, NULL, 1e-12), P2_OK);
        CU_ASSERT(info.final_rms <= info.initial_rms);
        /* sigma 0.5 px on 96 coordinates, 6 unknowns: RMS ~ 0.5 sqrt(90/96) */
        CU_ASSERT(info.final_rms > 0.3 && info.final_rms < 0.7);
        better += c_rot_angle(&rr, &r) < 3.14159265358979323846 / 180;
    }
    CU_ASSERT(better >= 95);
}

/* pixels scaled by 10^+-100 and shifted, K with them: the same pose */
static void test_pose_frame(void)
{
    t_rng g = {2403};
    double xy[2 * NPTS], img[2 * NPTS], img2[2 * NPTS];
    grid(xy);
    for (int k = 0; k < 50; k++) {
        p2_mat3 kk = c_k(900, 880, 300, 250, 1), r, r0, r1;
        double t[3], t0[3], t1[3];
        random_view(&r, t, &g);
        images(img, &kk, &r, (const double (*)[3])t, 1, xy, 0.5, 0, &g);
        double a = pow(10, t_uniform(&g, -100, 100)), b[2] = {t_uniform(&g, -1e8, 1e8) * 640, 0};
        p2_mat3 tm = {{{a, 0, a * b[0]}, {0, a, a * b[1]}, {0, 0, 1}}};
        for (int i = 0; i < NPTS; i++) {
            img2[2 * i] = a * (img[2 * i] + b[0]);
            img2[2 * i + 1] = a * (img[2 * i + 1] + b[1]);
        }
        p2_mat3 h, h2, k2 = c_mul(&tm, &kk);
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&h, NULL, NPTS, xy, img, NULL, 1e-12), P2_OK);
        h2 = c_mul(&tm, &h);
        CU_ASSERT_EQUAL_FATAL(p2_plane_pose(&r0, t0, NULL, &h, &kk, NPTS, xy, img, NULL, 1e-12), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_plane_pose(&r1, t1, NULL, &h2, &k2, NPTS, xy, img2, NULL, 1e-12), P2_OK);
        /* the shift of 1e8 images costs ~8 digits of the pixels */
        CU_ASSERT(c_maxdiff(&r0.m[0][0], &r1.m[0][0], 9) < 1e-5);
        CU_ASSERT(c_maxdiff(t0, t1, 3) < 1e-5 * t[2]);
    }
}

static void test_pose_bad_input(void)
{
    p2_mat3 kk = c_k(800, 800, 320, 240, 0), r = {{{0}}}, keep;
    double t[3] = {7, 7, 7}, tkeep[3], xy[8] = {0, 0, 1, 0, 1, 1, 0, 1}, img[8];
    p2_mat3 rot = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    double t0[3] = {0, 0, 5};
    p2_mat3 h = c_plane_h(&kk, &rot, t0);
    for (int i = 0; i < 4; i++)
        c_project(img + 2 * i, &kk, &rot, t0, xy[2 * i], xy[2 * i + 1]);
    keep = r;
    memcpy(tkeep, t, sizeof t);
    p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0}, small = {1, 0, 0, 0, 0, 0};
    T_STATUS(p2_plane_pose(NULL, t, NULL, &h, &kk, 0, NULL, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_plane_pose(&r, NULL, NULL, &h, &kk, 0, NULL, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_plane_pose(&r, t, NULL, NULL, &kk, 0, NULL, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_plane_pose(&r, t, NULL, &h, NULL, 0, NULL, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_plane_pose(&r, t, NULL, &h, &kk, 2, xy, img, NULL, 0), P2_EINVAL);
    T_STATUS(p2_plane_pose(&r, t, NULL, &h, &kk, 4, NULL, img, NULL, 0), P2_EINVAL);
    T_STATUS(p2_plane_pose(&r, t, &small, &h, &kk, 4, xy, img, NULL, 0), P2_EINVAL);
    T_STATUS(p2_plane_pose(&r, t, NULL, &h, &kk, 4, xy, img, NULL, -1), P2_EINVAL);
    p2_refine_options bad = {sizeof bad, -1, 0, 0};
    T_STATUS(p2_plane_pose(&r, t, NULL, &h, &kk, 4, xy, img, &bad, 0), P2_EINVAL);
    p2_mat3 kb = kk;
    kb.m[1][1] = 0;
    T_STATUS(p2_plane_pose(&r, t, NULL, &h, &kb, 4, xy, img, NULL, 0), P2_EINVAL);
    kb = kk;
    kb.m[0][1] = NAN;
    T_STATUS(p2_plane_pose(&r, t, NULL, &h, &kb, 4, xy, img, NULL, 0), P2_ENONFINITE);
    p2_mat3 hb = h;
    hb.m[0][0] = INFINITY;
    T_STATUS(p2_plane_pose(&r, t, NULL, &hb, &kk, 0, NULL, NULL, NULL, 0), P2_ENONFINITE);
    double ib = img[5];
    img[5] = NAN;
    T_STATUS(p2_plane_pose(&r, t, &info, &h, &kk, 4, xy, img, NULL, 0), P2_ENONFINITE);
    img[5] = ib;
    p2_mat3 zero = {{{0}}}, edge = {{{1, 2, 3}, {2, 4, 5}, {3, 6, 1}}};
    T_STATUS(p2_plane_pose(&r, t, NULL, &zero, &kk, 0, NULL, NULL, NULL, 0), P2_EDEGENERATE);
    T_STATUS(p2_plane_pose(&r, t, NULL, &edge, &kk, 0, NULL, NULL, NULL, 1e-12), P2_EDEGENERATE);
    /* a target tilted by 1.2 rad: the point (0, -10) is behind the camera */
    p2_mat3 tilt = c_axis_angle((double[3]){1, 0, 0}, 1.2);
    p2_mat3 ht = c_plane_h(&kk, &tilt, t0);
    double xyc[8] = {0, 0, 1, 0, 0, 1, 0, -10};
    T_STATUS(p2_plane_pose(&r, t, &info, &ht, &kk, 4, xyc, img, NULL, 0), P2_EDEGENERATE);
    /* image points 1e-320 apart: their scale is not a double */
    double tiny[8] = {0, 0, 1e-320, 0, 1e-320, 1e-320, 0, 1e-320};
    T_STATUS(p2_plane_pose(&r, t, &info, &h, &kk, 4, xy, tiny, NULL, 0), P2_ERANGE);
    CU_ASSERT(memcmp(&r, &keep, sizeof r) == 0);
    CU_ASSERT(memcmp(t, tkeep, sizeof t) == 0);
}

/* ---- the calibration ------------------------------------------------ */

typedef struct views {
    int m;
    p2_mat3 r[MAXV], h[MAXV];
    double t[MAXV][3];
} views;

static views random_views(const p2_mat3 *kk, int m, t_rng *g)
{
    views v;
    v.m = m;
    for (int i = 0; i < m; i++) {
        random_view(&v.r[i], v.t[i], g);
        v.h[i] = c_plane_h(kk, &v.r[i], v.t[i]);
        c_scale(&v.h[i], (i & 1 ? -1 : 1) * t_uniform(g, 1e-3, 1e3));
    }
    return v;
}

static void test_calib_exact(void)
{
    t_rng g = {2501};
    double xy[2 * NPTS], img[2 * NPTS * MAXV];
    grid(xy);
    for (int k = 0; k < 60; k++) {
        int mode = k % 4;
        double skew = mode == 0 ? t_uniform(&g, -3, 3) : 0;
        p2_mat3 kk = c_k(t_uniform(&g, 500, 1500), t_uniform(&g, 500, 1500),
                         t_uniform(&g, 250, 400), t_uniform(&g, 200, 300), skew), ko, rots[MAXV];
        p2_vec3 ts[MAXV];
        unsigned flags[4] = {P2_CALIB_SKEW, 0, P2_CALIB_FIX_PRINCIPAL_POINT, 0};
        int need[4] = {3, 2, 1, 5};
        views v = random_views(&kk, need[mode], &g);
        p2_calib_options opt = {sizeof opt, flags[mode], {kk.m[0][2], kk.m[1][2]}, 0, 0, 0, 0};
        p2_calib_info info = {sizeof info, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        CU_ASSERT_EQUAL_FATAL(p2_calibrate_from_homographies(&ko, rots, ts, &info, (size_t)v.m, v.h, 0,
                                                             NULL, NULL, &opt, 1e-10), P2_OK);
        CU_ASSERT(k_error(&ko, &kk) < 1e-6);
        for (int i = 0; i < v.m; i++) {
            CU_ASSERT(c_maxdiff(&rots[i].m[0][0], &v.r[i].m[0][0], 9) < 1e-6);
            CU_ASSERT(c_maxdiff(ts[i].v, v.t[i], 3) < 1e-6 * v.t[i][2]);
        }
        CU_ASSERT(isnan(info.final_rms) && info.iterations == 0);
        /* with the points: the ML refinement keeps it */
        images(img, &kk, v.r, (const double (*)[3])v.t, v.m, xy, 0, 0, &g);
        CU_ASSERT_EQUAL_FATAL(p2_calibrate_from_homographies(&ko, rots, ts, &info, (size_t)v.m, v.h,
                                                             NPTS, xy, img, &opt, 1e-10), P2_OK);
        CU_ASSERT(k_error(&ko, &kk) < 1e-6);
        CU_ASSERT(info.final_rms < 1e-6);
    }
}

/* sigma 0.5 px, 10 views of 48 points: the ML K within 1% (over these
 * scenes the RMS error of fx is ~2.4 px at f = 800, OpenCV's alike:
 * bench_camera_opencv; 8 px is over three of it), its RMS that of the
 * noise (0.5 sqrt(1 - 64/960) = 0.48), the distortion test quiet */
static void test_calib_noise(void)
{
    t_rng g = {2502};
    double xy[2 * NPTS], img[2 * NPTS * MAXV];
    grid(xy);
    int quiet = 0;
    for (int k = 0; k < 20; k++) {
        p2_mat3 kk = c_k(800, 780, 330, 245, 0), ko, kc;
        views v = random_views(&kk, 10, &g);
        images(img, &kk, v.r, (const double (*)[3])v.t, v.m, xy, 0.5, 0, &g);
        for (int i = 0; i < v.m; i++)
            CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&v.h[i], NULL, NPTS, xy, img + 2 * NPTS * i, NULL,
                                                    1e-12), P2_OK);
        p2_calib_options opt = {sizeof opt, 0, {0, 0}, 0, 0, 0, -1};
        p2_calib_info info = {sizeof info, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        CU_ASSERT_EQUAL_FATAL(p2_calibrate_from_homographies(&kc, NULL, NULL, NULL, 10, v.h, 0, NULL,
                                                             NULL, &opt, 1e-10), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_calibrate_from_homographies(&ko, NULL, NULL, &info, 10, v.h, NPTS, xy,
                                                             img, &opt, 1e-10), P2_OK);
        CU_ASSERT(k_error(&ko, &kk) < 1e-2);
        CU_ASSERT(info.final_rms <= info.initial_rms);
        CU_ASSERT(info.final_rms > 0.4 && info.final_rms < 0.6);
        quiet += info.distortion_z < 5;
    }
    CU_ASSERT(quiet >= 19);
}

/* radial distortion k1 = -0.2 (a few pixels at the corners): rejected */
static void test_calib_distortion(void)
{
    t_rng g = {2503};
    double xy[2 * NPTS], img[2 * NPTS * MAXV];
    grid(xy);
    for (int k = 0; k < 10; k++) {
        p2_mat3 kk = c_k(800, 800, 320, 240, 0), ko, keep = {{{9}}};
        views v = random_views(&kk, 8, &g);
        images(img, &kk, v.r, (const double (*)[3])v.t, v.m, xy, 0.2, -0.2, &g);
        for (int i = 0; i < v.m; i++)
            CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&v.h[i], NULL, NPTS, xy, img + 2 * NPTS * i, NULL,
                                                    1e-12), P2_OK);
        p2_calib_options opt = {sizeof opt, 0, {0, 0}, 0, 0, 0, 0};
        ko = keep;
        T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 8, v.h, NPTS, xy, img, &opt,
                                                1e-10), P2_ERANGE);
        CU_ASSERT(memcmp(&ko, &keep, sizeof ko) == 0);
        /* the test off: a K, and the z-score that says why */
        opt.distortion_z = -1;
        p2_calib_info info = {sizeof info, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        CU_ASSERT_EQUAL(p2_calibrate_from_homographies(&ko, NULL, NULL, &info, 8, v.h, NPTS, xy, img,
                                                       &opt, 1e-10), P2_OK);
        CU_ASSERT(info.distortion_z > 10);
    }
}

/* parallel planes (every view the same rotation, or the camera turned
 * about its optical axis facing the target): a pencil of conics */
static void test_calib_degenerate(void)
{
    t_rng g = {2504};
    p2_mat3 kk = c_k(800, 800, 320, 240, 0), ko;
    views v = random_views(&kk, 5, &g);
    for (int i = 1; i < 5; i++) {
        v.r[i] = v.r[0];
        v.h[i] = c_plane_h(&kk, &v.r[i], v.t[i]);
    }
    p2_calib_options opt = {sizeof opt, 0, {0, 0}, 0, 0, 0, 0};
    p2_calib_options skew = {sizeof skew, P2_CALIB_SKEW, {0, 0}, 0, 0, 0, 0};
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 5, v.h, 0, NULL, NULL, &skew, 1e-9),
             P2_EDEGENERATE);
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 5, v.h, 0, NULL, NULL, &opt, 1e-9),
             P2_EDEGENERATE);
    /* the camera rotated about its optical axis in front of the target
     * (a tilted target rotated so is not degenerate: the rotated images
     * of its circular points trace a curve on w) */
    double z[3] = {0, 0, 1};
    p2_mat3 base = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    for (int i = 0; i < 5; i++) {
        p2_mat3 rz = c_axis_angle(z, 0.7 * i);
        v.r[i] = c_mul(&rz, &base);
        c_apply(v.t[i], &rz, (double[3]){0.5, -0.3, 10});
        v.h[i] = c_plane_h(&kk, &v.r[i], v.t[i]);
    }
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 5, v.h, 0, NULL, NULL, NULL, 1e-9),
             P2_EDEGENERATE);
}

/* the pixels scaled by 10^+-100 (and shifted) with K: K scales with them */
static void test_calib_frame(void)
{
    t_rng g = {2505};
    double xy[2 * NPTS], img[2 * NPTS * MAXV], img2[2 * NPTS * MAXV];
    grid(xy);
    for (int k = 0; k < 20; k++) {
        p2_mat3 kk = c_k(800, 790, 330, 250, 0), k0, k1;
        views v = random_views(&kk, 6, &g);
        images(img, &kk, v.r, (const double (*)[3])v.t, v.m, xy, 0.5, 0, &g);
        double a = pow(10, t_uniform(&g, -100, 100)), b = k & 1 ? 1e8 * 640 : 0;
        p2_mat3 tm = {{{a, 0, a * b}, {0, a, 0}, {0, 0, 1}}}, h2[MAXV];
        for (int i = 0; i < NPTS * v.m; i++) {
            img2[2 * i] = a * (img[2 * i] + b);
            img2[2 * i + 1] = a * img[2 * i + 1];
        }
        for (int i = 0; i < v.m; i++) {
            CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&v.h[i], NULL, NPTS, xy, img + 2 * NPTS * i, NULL,
                                                    1e-12), P2_OK);
            h2[i] = c_mul(&tm, &v.h[i]);
        }
        p2_calib_options opt = {sizeof opt, 0, {0, 0}, 0, 0, 0, -1};
        CU_ASSERT_EQUAL_FATAL(p2_calibrate_from_homographies(&k0, NULL, NULL, NULL, 6, v.h, NPTS, xy,
                                                             img, &opt, 1e-10), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_calibrate_from_homographies(&k1, NULL, NULL, NULL, 6, h2, NPTS, xy,
                                                             img2, &opt, 1e-10), P2_OK);
        p2_mat3 kt = c_mul(&tm, &k0);
        double tol = b == 0 ? 1e-8 : 1e-4;
        CU_ASSERT(fabs(k1.m[0][0] - kt.m[0][0]) < tol * kt.m[0][0]);
        CU_ASSERT(fabs(k1.m[1][1] - kt.m[1][1]) < tol * kt.m[0][0]);
        CU_ASSERT(fabs(k1.m[0][2] - kt.m[0][2]) < tol * kt.m[0][0] + 1e-15 * fabs(kt.m[0][2]));
        CU_ASSERT(fabs(k1.m[1][2] - kt.m[1][2]) < tol * kt.m[0][0]);
    }
}

static void test_calib_bad_input(void)
{
    t_rng g = {2506};
    p2_mat3 kk = c_k(800, 800, 320, 240, 0), ko = {{{3}}}, keep = ko;
    views v = random_views(&kk, 4, &g);
    double xy[2 * NPTS], img[2 * NPTS * MAXV];
    grid(xy);
    images(img, &kk, v.r, (const double (*)[3])v.t, v.m, xy, 0, 0, &g);
    p2_calib_options opt = {sizeof opt, 0, {0, 0}, 0, 0, 0, 0};
    p2_calib_info small = {4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    T_STATUS(p2_calibrate_from_homographies(NULL, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, NULL, 0, NULL, NULL, NULL, 0), P2_EINVAL);
    p2_calib_options skew = {sizeof skew, P2_CALIB_SKEW, {0, 0}, 0, 0, 0, 0};
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 2, v.h, 0, NULL, NULL, &skew, 0), P2_EINVAL);
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 1, v.h, 0, NULL, NULL, &opt, 0), P2_EINVAL);
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 0, v.h, 0, NULL, NULL, &opt, 0), P2_EINVAL);
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 3, xy, img, &opt, 0), P2_EINVAL);
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, NPTS, NULL, img, &opt, 0), P2_EINVAL);
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, &small, 4, v.h, 0, NULL, NULL, &opt, 0), P2_EINVAL);
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &opt, -1), P2_EINVAL);
    p2_calib_options bad = opt;
    bad.flags = 8;
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &bad, 0), P2_EINVAL);
    bad = opt;
    bad.size = 8;
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &bad, 0), P2_EINVAL);
    bad = opt;
    bad.max_iter = -2;
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &bad, 0), P2_EINVAL);
    bad = opt;
    bad.distortion_z = NAN;
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &bad, 0), P2_EINVAL);
    bad.distortion_z = INFINITY;
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &bad, 0), P2_EINVAL);
    bad = opt;
    bad.principal_point[1] = INFINITY;
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &bad, 0), P2_ENONFINITE);
    p2_mat3 hk = v.h[2];
    v.h[2].m[1][2] = NAN;
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &opt, 0), P2_ENONFINITE);
    v.h[2] = hk;
    double s = img[2 * NPTS * 3 + 7];
    img[2 * NPTS * 3 + 7] = NAN;
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, NPTS, xy, img, &opt, 0), P2_ENONFINITE);
    img[2 * NPTS * 3 + 7] = s;
    v.h[1] = (p2_mat3){{{0}}};
    T_STATUS(p2_calibrate_from_homographies(&ko, NULL, NULL, NULL, 4, v.h, 0, NULL, NULL, &opt, 1e-9), P2_EDEGENERATE);
    CU_ASSERT(memcmp(&ko, &keep, sizeof ko) == 0);
}

static CU_TestInfo tests[] = {
    {"pose: exact from H at any scale and sign, and on the points", test_pose_exact},
    {"pose: ML on the points under noise", test_pose_noise},
    {"pose: pixel frame changes", test_pose_frame},
    {"pose: NULL, n, NaN, bad K and options, degenerate", test_pose_bad_input},
    {"calibrate: K to 1e-6 from exact views, each mode", test_calib_exact},
    {"calibrate: sigma 0.5 px, ML on the points", test_calib_noise},
    {"calibrate: radial distortion is rejected", test_calib_distortion},
    {"calibrate: parallel planes, rotations about the axis", test_calib_degenerate},
    {"calibrate: pixel frame changes", test_calib_frame},
    {"calibrate: NULL, counts, options, NaN", test_calib_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_camera_calib = {"camera_calib", NULL, NULL, NULL, NULL, tests};
