/* test_rectify_auto.c — the automatic rectification from segments of
 * synthetic photos (a facade, a brick wall, a checkerboard through a
 * pinhole camera, tilt 20 to 55 degrees, f 0.8 to 1.5 times the width),
 * the true aspect ratio from four corners and the photo's size, frames,
 * and every error code of both. */
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vanishing_testutil.h"

#define PI 3.141592653589793

enum { TEX_FACADE, TEX_BRICK, TEX_CHECKER, N_TEX };
static const double tex_w[N_TEX] = {600, 720, 480}, tex_h[N_TEX] = {800, 480, 480};

static size_t add(double *seg, size_t n, double x1, double y1, double x2, double y2)
{
    seg[4 * n] = x1, seg[4 * n + 1] = y1, seg[4 * n + 2] = x2, seg[4 * n + 3] = y2;
    return n + 1;
}

/* the texture's straight edges, in texture pixels */
static size_t texture_segments(double *seg, int kind)
{
    size_t n = 0;
    double tw = tex_w[kind], th = tex_h[kind];
    n = add(seg, n, 0, 0, tw, 0);
    n = add(seg, n, tw, 0, tw, th);
    n = add(seg, n, tw, th, 0, th);
    n = add(seg, n, 0, th, 0, 0);
    if (kind == TEX_FACADE) {
        /* six floors of four windows, a cornice under each floor */
        for (int f = 0; f < 6; f++) {
            double y0 = 40 + f * 125;
            n = add(seg, n, 10, y0 + 118, tw - 10, y0 + 118);
            for (int k = 0; k < 4; k++) {
                double x0 = 45 + k * 140;
                n = add(seg, n, x0, y0, x0 + 80, y0);
                n = add(seg, n, x0 + 80, y0, x0 + 80, y0 + 100);
                n = add(seg, n, x0 + 80, y0 + 100, x0, y0 + 100);
                n = add(seg, n, x0, y0 + 100, x0, y0);
            }
        }
    } else if (kind == TEX_BRICK) {
        /* rows 40 high, bricks 90 wide, every other row offset by 45 */
        for (int r = 1; r * 40 < th; r++)
            n = add(seg, n, 0, r * 40, tw, r * 40);
        for (int r = 0; r * 40 < th; r++)
            for (double x = (r % 2 ? 45 : 90); x < tw; x += 90)
                n = add(seg, n, x, r * 40 + 2, x, r * 40 + 38);
    } else {
        /* 8 x 8 squares of 60: each square's edges */
        for (int i = 0; i <= 8; i++)
            for (int j = 0; j < 8; j++) {
                if (i > 0 && i < 8) {
                    n = add(seg, n, j * 60 + 1, i * 60, j * 60 + 59, i * 60);
                    n = add(seg, n, i * 60, j * 60 + 1, i * 60, j * 60 + 59);
                }
            }
    }
    return n;
}

/* the photo's segments: the texture's through hp, endpoint noise sigma,
 * those inside the w x h photo, then `clutter` random short segments */
static size_t photo_segments(double *out, const double *tex, size_t nt, const p2_mat3 *hp,
                             double w, double h, double sigma, size_t clutter, t_rng *r)
{
    size_t n = 0;
    for (size_t i = 0; i < nt; i++) {
        double a[2], b[2];
        t_map(a, hp, tex[4 * i], tex[4 * i + 1]);
        t_map(b, hp, tex[4 * i + 2], tex[4 * i + 3]);
        if (!(a[0] > 0 && a[0] < w - 1 && a[1] > 0 && a[1] < h - 1 && b[0] > 0 && b[0] < w - 1
              && b[1] > 0 && b[1] < h - 1) || hypot(a[0] - b[0], a[1] - b[1]) < 8)
            continue;
        n = add(out, n, a[0] + sigma * t_normal(r), a[1] + sigma * t_normal(r),
                b[0] + sigma * t_normal(r), b[1] + sigma * t_normal(r));
    }
    for (size_t i = 0; i < clutter; i++) {
        const double m[2] = {t_uniform(r, 0, w), t_uniform(r, 0, h)};
        t_segment(out + 4 * n, m, t_uniform(r, 5, 20), NULL, 0, r);
        n++;
    }
    return n;
}

/* a random view: f in [0.8, 1.5] w, the tilt given, any azimuth, a roll
 * within 8 degrees */
static void random_view(p2_mat3 *hp, double tilt_deg, int kind, double w, double h, t_rng *r)
{
    double f = t_uniform(r, 0.8, 1.5) * w;
    double phi = t_uniform(r, -PI, PI), roll = t_uniform(r, -8, 8) * PI / 180;
    t_camera_view(hp, f, tilt_deg * PI / 180, phi, roll, w, h, tex_w[kind], tex_h[kind], 0.55);
}

/* an empty info and the default options, their size fields set */
static p2_rectify_auto_info auto_info(void)
{
    p2_rectify_auto_info i;
    memset(&i, 0, sizeof i);
    i.size = sizeof i;
    return i;
}

static p2_rectify_auto_options auto_options(void)
{
    p2_rectify_auto_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    return o;
}

/* whether hh, the frontal view of a photo hp of texture kind, is metric:
 * hh hp a similarity within 0.5 degree and 1 % in aspect, oriented (the
 * errors and the orientation in *angle, *aspect, *oriented) */
static int metric_view(double *angle, double *aspect, int *oriented, const p2_mat3 *hh,
                       const p2_mat3 *hp, int kind, const p2_rectify_auto_info *info)
{
    p2_mat3 m;
    CU_ASSERT_EQUAL(p2_mat3_mul(&m, hh, hp), P2_OK);
    *oriented = t_similarity_error(angle, aspect, &m, tex_w[kind], tex_h[kind]);
    return info->level == P2_RECTIFY_METRIC && *angle < 0.5 && *aspect < 0.01 && *oriented;
}

static void test_auto_views(void)
{
    t_rng r = {31};
    const double w = 1280, h = 960;
    const size_t img[2] = {1280, 960};
    static double tex[4 * 1200], seg[4 * 1300];
    const double tilts[4] = {20, 32, 44, 55};
    int verbose = getenv("T_VERBOSE") != NULL;
    for (int t = 0; t < 4; t++) {
        int good = 0, total = 0;
        for (int kind = 0; kind < N_TEX; kind++)
            for (int v = 0; v < 10; v++) {
                size_t nt = texture_segments(tex, kind);
                p2_mat3 hp;
                random_view(&hp, tilts[t], kind, w, h, &r);
                size_t n = photo_segments(seg, tex, nt, &hp, w, h, 0.3, 40, &r);
                p2_mat3 hh;
                size_t size[2];
                p2_rectify_auto_info info = auto_info();
                int rc = p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, NULL);
                total++;
                if (rc != P2_OK) {
                    if (verbose)
                        printf("tilt %g kind %d: rc %d\n", tilts[t], kind, rc);
                    continue;
                }
                CU_ASSERT(size[0] >= 1 && size[1] >= 1 && size[0] <= 2 * 1280 && size[1] <= 2 * 1280);
                /* the natural form (p2_homography_natural(3)): h33 = +-1, not
                 * entries of 1e16, and the photo's centre in front */
                CU_ASSERT(fabs(hh.m[2][2]) == 1.0);
                CU_ASSERT(hh.m[2][0] * 640 + hh.m[2][1] * 480 + hh.m[2][2] > 0);
                double angle, aspect;
                int oriented, ok = metric_view(&angle, &aspect, &oriented, &hh, &hp, kind, &info);
                good += ok;
                if (verbose && !ok)
                    printf("tilt %g kind %d: level %d angle %.3f aspect %.4f oriented %d f %.0f\n",
                           tilts[t], kind, info.level, angle, aspect, oriented, info.focal);
            }
        if (verbose)
            printf("tilt %g: %d of %d\n", tilts[t], good, total);
        CU_ASSERT(good * 10 >= total * 9);
    }
}

/* the output maps the region into the output, in front */
static void test_auto_region(void)
{
    t_rng r = {32};
    const size_t img[2] = {1280, 960};
    static double tex[4 * 1200], seg[4 * 1300];
    size_t nt = texture_segments(tex, TEX_FACADE);
    p2_mat3 hp;
    random_view(&hp, 35, TEX_FACADE, 1280, 960, &r);
    size_t n = photo_segments(seg, tex, nt, &hp, 1280, 960, 0.3, 0, &r);
    p2_mat3 hh;
    size_t size[2];
    p2_rectify_auto_info info = auto_info();
    CU_ASSERT_EQUAL_FATAL(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, NULL), P2_OK);
    CU_ASSERT(info.level == P2_RECTIFY_METRIC && info.source == P2_SOURCE_CAMERA);
    CU_ASSERT(info.focal > 0.7 * 1280 && info.focal < 1.6 * 1280);
    CU_ASSERT(info.support[0] >= 10 && info.support[1] >= 10 && info.families >= 2);
    size_t inside = 0;
    for (size_t i = 0; i < 2 * n; i++) {
        double x = seg[2 * i], y = seg[2 * i + 1];
        double q = hh.m[2][0] * x + hh.m[2][1] * y + hh.m[2][2];
        double o[2];
        t_map(o, &hh, x, y);
        inside += q > 0 && o[0] > -1 && o[0] < (double)size[0] && o[1] > -1 && o[1] < (double)size[1];
    }
    CU_ASSERT(inside == 2 * n);
    /* affine only, when asked: parallels and the right angle, no aspect */
    p2_rectify_auto_options opt = auto_options();
    opt.level = P2_RECTIFY_AFFINE;
    CU_ASSERT_EQUAL_FATAL(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, &opt), P2_OK);
    CU_ASSERT(info.level == P2_RECTIFY_AFFINE && info.source == P2_SOURCE_NONE && info.focal == 0);
    p2_mat3 m;
    CU_ASSERT_EQUAL(p2_mat3_mul(&m, &hh, &hp), P2_OK);
    double angle, aspect;
    CU_ASSERT(t_similarity_error(&angle, &aspect, &m, tex_w[0], tex_h[0]));
    CU_ASSERT(angle < 0.5);
}

/* frames: a similarity of the photo (the segments and the image centre)
 * gives the same frontal view up to a similarity */
static void test_auto_frames(void)
{
    t_rng r = {33};
    static double tex[4 * 1200], seg[4 * 1300], moved[4 * 1300];
    size_t nt = texture_segments(tex, TEX_BRICK);
    p2_mat3 hp;
    random_view(&hp, 40, TEX_BRICK, 1280, 960, &r);
    size_t n = photo_segments(seg, tex, nt, &hp, 1280, 960, 0.3, 20, &r);
    const size_t img[2] = {1280, 960};
    p2_mat3 h0;
    size_t s0[2];
    p2_rectify_auto_info i0 = auto_info();
    CU_ASSERT_EQUAL_FATAL(p2_rectify_auto(&h0, s0, &i0, NULL, n, seg, img, NULL), P2_OK);
    /* a scale of the whole photo: segments and size by 2, threshold by 2 */
    for (size_t i = 0; i < 4 * n; i++)
        moved[i] = 2 * seg[i] + 0.5; /* pixel centres: x -> 2 x + 1/2 */
    const size_t img2[2] = {2560, 1920};
    p2_rectify_auto_options opt = auto_options();
    opt.threshold = 3.0;
    p2_mat3 h1;
    size_t s1[2];
    p2_rectify_auto_info i1 = i0;
    CU_ASSERT_EQUAL_FATAL(p2_rectify_auto(&h1, s1, &i1, NULL, n, moved, img2, &opt), P2_OK);
    /* h1 S = k h0 up to the output's scale: compare texture -> output maps */
    const p2_mat3 sm = {{{2, 0, 0.5}, {0, 2, 0.5}, {0, 0, 1}}};
    p2_mat3 a, b, m0, m1;
    CU_ASSERT_EQUAL(p2_mat3_mul(&a, &sm, &hp), P2_OK);
    CU_ASSERT_EQUAL(p2_mat3_mul(&m1, &h1, &a), P2_OK);
    CU_ASSERT_EQUAL(p2_mat3_mul(&m0, &h0, &hp), P2_OK);
    (void)b;
    double e0, e1, a0, a1;
    CU_ASSERT(t_similarity_error(&e0, &a0, &m0, tex_w[1], tex_h[1]));
    CU_ASSERT(t_similarity_error(&e1, &a1, &m1, tex_w[1], tex_h[1]));
    CU_ASSERT(fabs(e0 - e1) < 0.05 && fabs(a0 - a1) < 1e-3);
    CU_ASSERT(i1.families == i0.families && i1.support[0] == i0.support[0]);
    CU_ASSERT(fabs(i1.focal / (2 * i0.focal) - 1) < 1e-3);
    /* output sizes scale with the photo */
    CU_ASSERT(fabs((double)s1[0] / (2.0 * (double)s0[0]) - 1) < 0.01);
}

/* a photo of the plane facing the camera: parallels stay parallel, the
 * photo is a similarity; a photo with one family: no rectification */
static void test_auto_frontal_and_none(void)
{
    t_rng r = {34};
    static double tex[4 * 1200], seg[4 * 1300];
    size_t nt = texture_segments(tex, TEX_CHECKER);
    const p2_mat3 hp = {{{1.1, 0, 300}, {0, 1.1, 200}, {0, 0, 1}}};
    size_t n = photo_segments(seg, tex, nt, &hp, 1280, 960, 0.0, 0, &r);
    const size_t img[2] = {1280, 960};
    p2_mat3 hh;
    size_t size[2];
    p2_rectify_auto_info info = auto_info();
    CU_ASSERT_EQUAL_FATAL(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, NULL), P2_OK);
    CU_ASSERT(info.level == P2_RECTIFY_METRIC && info.source == P2_SOURCE_FRONTAL);
    p2_mat3 m;
    CU_ASSERT_EQUAL(p2_mat3_mul(&m, &hh, &hp), P2_OK);
    double angle, aspect;
    CU_ASSERT(t_similarity_error(&angle, &aspect, &m, 480, 480));
    CU_ASSERT(angle < 1e-6 && aspect < 1e-9);
    /* one family only: parallel horizontal lines */
    size_t k = 0;
    for (int i = 0; i < 30; i++)
        k = add(seg, k, 100, 100 + 20 * i, 900, 100 + 20 * i + 3);
    p2_mat3 h0 = {{{7}}};
    p2_mat3 keep = h0;
    T_STATUS(p2_rectify_auto(&h0, size, &info, NULL, k, seg, img, NULL), P2_EDEGENERATE);
    T_UNTOUCHED(&h0, &keep);
}

static void test_auto_errors(void)
{
    t_rng r = {35};
    static double tex[4 * 1200], seg[4 * 1300];
    size_t nt = texture_segments(tex, TEX_FACADE);
    p2_mat3 hp;
    random_view(&hp, 30, TEX_FACADE, 640, 480, &r);
    size_t n = photo_segments(seg, tex, nt, &hp, 640, 480, 0.3, 0, &r);
    const size_t img[2] = {640, 480}, zero[2] = {0, 480}, big[2] = {640, (size_t)1 << 31};
    p2_mat3 hh;
    size_t size[2];
    p2_rectify_auto_info info = auto_info();
    p2_rectify_auto_options opt = auto_options();
    T_STATUS(p2_rectify_auto(NULL, size, &info, NULL, n, seg, img, NULL), P2_EINVAL);
    T_STATUS(p2_rectify_auto(&hh, NULL, &info, NULL, n, seg, img, NULL), P2_EINVAL);
    T_STATUS(p2_rectify_auto(&hh, size, NULL, NULL, n, seg, img, NULL), P2_EINVAL);
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, NULL, img, NULL), P2_EINVAL);
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, NULL, NULL), P2_EINVAL);
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, zero, NULL), P2_EINVAL);
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, big, NULL), P2_EINVAL);
    info.size = 8;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, NULL), P2_EINVAL);
    info.size = sizeof info;
    opt.size = 8;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, &opt), P2_EINVAL);
    opt.size = sizeof opt;
    opt.threshold = -1;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, &opt), P2_EINVAL);
    opt.threshold = 0, opt.max_vps = 1;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, &opt), P2_EINVAL);
    opt.max_vps = 9;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, &opt), P2_EINVAL);
    opt.max_vps = 0, opt.level = P2_RECTIFY_NONE - 1;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, &opt), P2_EINVAL);
    opt.level = 0, opt.max_scale = NAN;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, &opt), P2_EINVAL);
    opt.max_scale = 0;
    double keep = seg[13];
    seg[13] = NAN;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, NULL), P2_ENONFINITE);
    seg[13] = keep;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, 3, seg, img, NULL), P2_EDEGENERATE);
    double tiny[4 * 40];
    for (int i = 0; i < 160; i++)
        tiny[i] = 1e-200 * seg[i];
    opt.threshold = 1e200;
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, 40, tiny, img, &opt), P2_ERANGE);
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, (size_t)-1 / 64, seg, img, NULL), P2_ENOMEM);
}

/* ---- four corners and the photo's size ------------------------------- */

/* n views of rectangles of aspect 1 to 2 at each tilt, corners with noise
 * sigma: the share whose aspect ratio is within tol, P2_ASPECT_CAMERA */
static double corners_share(double sigma, double tol, t_rng *r)
{
    const double w = 1280, h = 960;
    const size_t img[2] = {1280, 960};
    int good = 0, total = 0;
    for (int t = 0; t < 4; t++)
        for (int v = 0; v < 25; v++) {
            const double tilts[4] = {20, 32, 44, 55};
            double tw = 400 * t_uniform(r, 1, 2), th = 400;
            p2_mat3 hp;
            double f = t_uniform(r, 0.8, 1.5) * w;
            t_camera_view(&hp, f, tilts[t] * PI / 180, t_uniform(r, -PI, PI),
                          t_uniform(r, -8, 8) * PI / 180, w, h, tw, th, 0.5);
            double c[8];
            t_map(c, &hp, 0, 0);
            t_map(c + 2, &hp, tw, 0);
            t_map(c + 4, &hp, tw, th);
            t_map(c + 6, &hp, 0, th);
            for (int k = 0; k < 8; k++)
                c[k] += sigma * t_normal(r);
            p2_mat3 hh;
            size_t size[2];
            int aspect = 0;
            double focal = -1;
            total++;
            /* the output's height fixed at 4000: the ratio to 1/4000 */
            if (p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, 0, 4000, img, 1e-12) != P2_OK)
                continue;
            double got = (double)size[0] / (double)size[1];
            int ok = aspect == P2_ASPECT_CAMERA && fabs(got / (tw / th) - 1) < tol;
            good += ok;
            if (!ok && getenv("T_VERBOSE"))
                printf("corners tilt %g sigma %g: aspect %d got %.4f want %.4f focal %.0f (%.0f)\n",
                       tilts[t], sigma, aspect, got, tw / th, focal, f);
        }
    return (double)good / total;
}

static void test_corners_camera(void)
{
    t_rng r = {41};
    const double w = 1280, h = 960;
    const size_t img[2] = {1280, 960};
    /* exact corners: every view to the rounding of the output's size */
    CU_ASSERT(corners_share(0.0, 1e-3, &r) == 1.0);
    /* corners clicked to 0.2 pixels: the focal length from two vanishing
     * points is sensitive (Zhang and He), most views within 1% */
    double share = corners_share(0.2, 0.01, &r);
    CU_ASSERT(share >= 0.8);
    if (getenv("T_VERBOSE"))
        printf("corners at 0.2 px: %.2f within 1%%\n", share);
    /* a square at 40 degrees: the mean sides get it wrong, the camera right */
    p2_mat3 hp;
    t_camera_view(&hp, 1000, 45 * PI / 180, 1.2, 0.0, w, h, 400, 400, 0.4);
    double c[8];
    t_map(c, &hp, 0, 0);
    t_map(c + 2, &hp, 400, 0);
    t_map(c + 4, &hp, 400, 400);
    t_map(c + 6, &hp, 0, 400);
    p2_mat3 hh, hm;
    size_t size[2], sm[2];
    int aspect;
    double focal;
    CU_ASSERT_EQUAL_FATAL(p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, 0, 0, img, 1e-12), P2_OK);
    CU_ASSERT(aspect == P2_ASPECT_CAMERA && fabs(focal - 1000) < 1e-6);
    CU_ASSERT(size[0] == size[1] || size[0] == size[1] + 1 || size[0] + 1 == size[1]);
    CU_ASSERT_EQUAL_FATAL(p2_rectify_corners(&hm, sm, c, 0, 0, 1e-12), P2_OK);
    CU_ASSERT(fabs((double)sm[0] / (double)sm[1] - 1) > 0.05);
    if (getenv("T_VERBOSE"))
        printf("square by the mean sides: %zu x %zu\n", sm[0], sm[1]);
    /* one size given: the other by the aspect ratio; both: as given */
    CU_ASSERT_EQUAL(p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, 300, 0, img, 1e-12), P2_OK);
    CU_ASSERT(size[0] == 300 && size[1] == 300 && aspect == P2_ASPECT_CAMERA);
    CU_ASSERT_EQUAL(p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, 0, 200, img, 1e-12), P2_OK);
    CU_ASSERT(size[0] == 200 && size[1] == 200);
    CU_ASSERT_EQUAL(p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, 300, 100, img, 1e-12), P2_OK);
    CU_ASSERT(size[0] == 300 && size[1] == 100 && aspect == P2_ASPECT_GIVEN && focal > 0);
    /* a pair of sides parallel in the photo: f is free, the mean sides */
    const double trap[8] = {100, 100, 500, 100, 450, 300, 150, 300};
    CU_ASSERT_EQUAL(p2_rectify_corners_camera(&hh, size, &aspect, &focal, trap, 0, 0, img, 1e-12), P2_OK);
    CU_ASSERT(aspect == P2_ASPECT_MEAN && focal == 0);
    CU_ASSERT_EQUAL(p2_rectify_corners(&hm, sm, trap, 0, 0, 1e-12), P2_OK);
    CU_ASSERT(fabs((double)size[0] * (double)size[1] - (double)sm[0] * (double)sm[1]) < 2.0 * (double)(sm[0] + sm[1]));
}

static void test_corners_camera_errors(void)
{
    const double c[8] = {100, 100, 500, 120, 480, 400, 90, 380};
    const size_t img[2] = {640, 480}, zero[2] = {640, 0};
    p2_mat3 hh = {{{5}}}, keep = hh;
    size_t size[2];
    int aspect;
    double focal;
    T_STATUS(p2_rectify_corners_camera(NULL, size, &aspect, &focal, c, 0, 0, img, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_corners_camera(&hh, size, NULL, &focal, c, 0, 0, img, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_corners_camera(&hh, size, &aspect, NULL, c, 0, 0, img, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, 0, 0, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, 0, 0, zero, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, 0, 0, img, -1), P2_EINVAL);
    T_STATUS(p2_rectify_corners_camera(&hh, size, &aspect, &focal, c, (size_t)1 << 31, 0, img, 1e-12), P2_EINVAL);
    double bad[8];
    memcpy(bad, c, sizeof bad);
    bad[3] = INFINITY;
    T_STATUS(p2_rectify_corners_camera(&hh, size, &aspect, &focal, bad, 0, 0, img, 1e-12), P2_ENONFINITE);
    /* a crossing order */
    const double cross[8] = {100, 100, 480, 400, 500, 120, 90, 380};
    T_STATUS(p2_rectify_corners_camera(&hh, size, &aspect, &focal, cross, 0, 0, img, 1e-12), P2_EDEGENERATE);
    const double same[8] = {100, 100, 100, 100, 100, 100, 100, 100};
    T_STATUS(p2_rectify_corners_camera(&hh, size, &aspect, &focal, same, 0, 0, img, 1e-12), P2_EDEGENERATE);
    T_UNTOUCHED(&hh, &keep);
}

/* ---- synthetic photos: the textures drawn through the camera -------- */

/* the texture's grey (0..1) at (x, y), 0.45 outside it */
static double texture_grey(int kind, double x, double y)
{
    double tw = tex_w[kind], th = tex_h[kind];
    if (!(x >= 0 && x < tw && y >= 0 && y < th))
        return 0.45;
    if (kind == TEX_FACADE) {
        for (int f = 0; f < 6; f++) {
            double y0 = 40 + f * 125;
            if (y >= y0 + 114 && y < y0 + 122)
                return 0.85; /* the cornice */
            for (int k = 0; k < 4; k++) {
                double x0 = 45 + k * 140;
                if (x >= x0 && x < x0 + 80 && y >= y0 && y < y0 + 100)
                    return 0.2; /* a window */
            }
        }
        return 0.6;
    }
    if (kind == TEX_BRICK) {
        double row = floor(y / 40), xo = fmod(row, 2) == 1 ? x + 45 : x;
        return fmod(y, 40) < 4 || fmod(xo, 90) < 4 ? 0.35 : 0.7;
    }
    return fmod(floor(x / 60) + floor(y / 60), 2) == 0 ? 0.15 : 0.85;
}

/* the w x h u8 photo of the texture under hp: 3 x 3 samples a pixel,
 * noise of 1% of the range */
static void render(unsigned char *img, int kind, const p2_mat3 *hp, size_t w, size_t h, t_rng *r)
{
    p2_mat3 hi = t_inverse(hp);
    for (size_t y = 0; y < h; y++)
        for (size_t x = 0; x < w; x++) {
            double acc = 0;
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) {
                    double u[2];
                    t_map(u, &hi, (double)x - 0.5 + (a + 0.5) / 3, (double)y - 0.5 + (b + 0.5) / 3);
                    acc += texture_grey(kind, u[0], u[1]);
                }
            double v = 255 * (acc / 9 + 0.01 * t_normal(r));
            img[y * w + x] = (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : lround(v));
        }
}

/* the whole pipeline on photos: p2_line_segments, p2_rectify_auto */
static void test_auto_photos(void)
{
    t_rng r = {36};
    enum { W = 640, H = 480 };
    static unsigned char img[W * H];
    static double seg[6 * 4000], seg4[4 * 4000];
    const size_t isz[2] = {W, H};
    const double tilts[4] = {20, 32, 44, 55};
    int verbose = getenv("T_VERBOSE") != NULL;
    for (int t = 0; t < 4; t++) {
        int good = 0, total = 0;
        for (int kind = 0; kind < N_TEX; kind++)
            for (int v = 0; v < 4; v++) {
                p2_mat3 hp;
                random_view(&hp, tilts[t], kind, W, H, &r);
                render(img, kind, &hp, W, H, &r);
                p2_image im = {W, H, W, 1, P2_SAMPLE_U8, img};
                size_t n = 0;
                total++;
                CU_ASSERT_EQUAL_FATAL(p2_line_segments(seg, &n, 4000, &im, NULL, NULL, 0), P2_OK);
                for (size_t i = 0; i < n; i++)
                    memcpy(seg4 + 4 * i, seg + 6 * i, 4 * sizeof(double));
                p2_mat3 hh;
                size_t size[2];
                p2_rectify_auto_info info = auto_info();
                if (p2_rectify_auto(&hh, size, &info, NULL, n, seg4, isz, NULL) != P2_OK)
                    continue;
                double angle, aspect;
                int oriented, ok = metric_view(&angle, &aspect, &oriented, &hh, &hp, kind, &info);
                good += ok;
                if (verbose && !ok)
                    printf("photo tilt %g kind %d: level %d angle %.3f aspect %.4f oriented %d\n",
                           tilts[t], kind, info.level, angle, aspect, oriented);
            }
        if (verbose)
            printf("photos at tilt %g: %d of %d\n", tilts[t], good, total);
        CU_ASSERT(good * 10 >= total * 9);
    }
}

/* pure noise: no segments, or a few that make no two families */
static void test_auto_noise(void)
{
    t_rng r = {37};
    enum { W = 320, H = 240 };
    static unsigned char img[W * H];
    static double seg[6 * 1000], seg4[4 * 1000];
    for (size_t i = 0; i < W * H; i++)
        img[i] = (unsigned char)(t_next(&r) & 255);
    p2_image im = {W, H, W, 1, P2_SAMPLE_U8, img};
    size_t n = 0;
    CU_ASSERT_EQUAL_FATAL(p2_line_segments(seg, &n, 1000, &im, NULL, NULL, 0), P2_OK);
    CU_ASSERT(n <= 3);
    for (size_t i = 0; i < n; i++)
        memcpy(seg4 + 4 * i, seg + 6 * i, 4 * sizeof(double));
    const size_t isz[2] = {W, H};
    p2_mat3 hh;
    size_t size[2];
    p2_rectify_auto_info info = auto_info();
    T_STATUS(p2_rectify_auto(&hh, size, &info, NULL, n, seg4, isz, NULL), P2_EDEGENERATE);
}

/* a tiled floor 600 x 600: tiles of 60, each edge a segment, and the
 * diagonals x - y = c, x + y = c every 120 in pieces of 80 */
static size_t floor_segments(double *seg)
{
    size_t n = add(seg, 0, 0, 0, 600, 0);
    n = add(seg, n, 600, 0, 600, 600);
    n = add(seg, n, 600, 600, 0, 600);
    n = add(seg, n, 0, 600, 0, 0);
    for (int i = 1; i < 10; i++)
        for (int j = 0; j < 10; j++) {
            n = add(seg, n, j * 60 + 3, i * 60, j * 60 + 57, i * 60);
            n = add(seg, n, i * 60, j * 60 + 3, i * 60, j * 60 + 57);
        }
    for (int c = -480; c <= 480; c += 120)
        for (double t = 10; t < 600; t += 100) {
            /* x - y = c and x + y = 600 + c, from x = t */
            double x0 = t, x1 = t + 56;
            if (x0 - c >= 0 && x1 - c <= 600 && x1 <= 600)
                n = add(seg, n, x0, x0 - c, x1, x1 - c);
            if (600 + c - x0 <= 600 && 600 + c - x1 >= 0 && x1 <= 600)
                n = add(seg, n, x0, 600 + c - x0, x1, 600 + c - x1);
        }
    return n;
}

/* two orthogonal pairs, no camera: a photo cropped off its centre (the
 * principal point 200, 120 pixels away from the photo's centre) makes the
 * focal length from the first pair wrong, the second pair says so, and
 * gives the metric itself; with the camera centred the camera passes */
static void test_auto_pairs(void)
{
    t_rng r = {38};
    static double tex[4 * 600], seg[4 * 700];
    size_t nt = floor_segments(tex);
    const size_t img[2] = {1280, 960};
    int good = 0, camera = 0;
    for (int v = 0; v < 10; v++) {
        for (int crop = 0; crop < 2; crop++) {
            p2_mat3 hp, hc;
            t_camera_view(&hp, t_uniform(&r, 0.8, 1.5) * 1280, 35 * PI / 180,
                          t_uniform(&r, -PI, PI), 0.0, 1280, 960, 600, 600, 0.5);
            const p2_mat3 sh = {{{1, 0, crop ? 200 : 0}, {0, 1, crop ? 120 : 0}, {0, 0, 1}}};
            CU_ASSERT_EQUAL(p2_mat3_mul(&hc, &sh, &hp), P2_OK);
            size_t n = photo_segments(seg, tex, nt, &hc, 1280, 960, 0.2, 0, &r);
            p2_mat3 hh, m;
            size_t size[2];
            p2_rectify_auto_info info = auto_info();
            p2_rectify_auto_options opt = auto_options();
            opt.max_vps = 6;
            if (p2_rectify_auto(&hh, size, &info, NULL, n, seg, img, &opt) != P2_OK)
                continue;
            CU_ASSERT_EQUAL(p2_mat3_mul(&m, &hh, &hc), P2_OK);
            double angle, aspect;
            int oriented = t_similarity_error(&angle, &aspect, &m, 600, 600);
            if (crop)
                good += info.level == P2_RECTIFY_METRIC && info.source == P2_SOURCE_PAIRS
                        && angle < 0.5 && aspect < 0.01 && oriented;
            else
                camera += info.source == P2_SOURCE_CAMERA && angle < 0.5 && aspect < 0.01;
            if (getenv("T_VERBOSE"))
                printf("pairs crop %d: level %d source %d angle %.3f aspect %.4f families %d\n",
                       crop, info.level, info.source, angle, aspect, info.families);
        }
    }
    CU_ASSERT(good >= 9);
    CU_ASSERT(camera >= 9);
}

static CU_TestInfo tests[] = {
    {"auto: two orthogonal pairs without the camera", test_auto_pairs},
    {"auto: rendered photos through the detector", test_auto_photos},
    {"auto: pure noise", test_auto_noise},
    {"auto: metric on >= 90% of views at every tilt", test_auto_views},
    {"auto: the region in front and in the output; affine", test_auto_region},
    {"auto: frames", test_auto_frames},
    {"auto: frontal photo; one family", test_auto_frontal_and_none},
    {"auto: errors", test_auto_errors},
    {"corners: the true aspect ratio", test_corners_camera},
    {"corners: errors", test_corners_camera_errors},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_rectify_auto = {"rectify_auto", NULL, NULL, NULL, NULL, tests};
