/* test_segments.c — p2_line_segments(3): segments on the true edges of
 * drawn pictures, few or none in noise, every sample type and stride, and
 * every wrong input's code. */
#include <float.h>
#include <string.h>

#include "warp_testutil.h"

/* ---- pictures drawn by the test ------------------------------------- */

/* a convex polygon's coverage of pixel (x, y) (which covers
 * [x - 1/2, x + 1/2) x [y - 1/2, y + 1/2)), by 8 x 8 samples */
static double coverage(const double *poly, int k, double x, double y)
{
    int in = 0;
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            double px = x - 0.5 + (i + 0.5) / 8.0, py = y - 0.5 + (j + 0.5) / 8.0;
            int inside = 1;
            for (int e = 0; e < k && inside; e++) {
                const double *a = poly + 2 * e, *b = poly + 2 * ((e + 1) % k);
                inside = (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]) >= 0;
            }
            in += inside;
        }
    return in / 64.0;
}

/* grey bg + (fg - bg) coverage of the polygon, + Gaussian noise sigma */
static void draw(double *g, size_t w, size_t h, const double *poly, int k, double bg, double fg)
{
    double xmin = poly[0], xmax = poly[0], ymin = poly[1], ymax = poly[1];
    for (int e = 1; e < k; e++) {
        xmin = fmin(xmin, poly[2 * e]), xmax = fmax(xmax, poly[2 * e]);
        ymin = fmin(ymin, poly[2 * e + 1]), ymax = fmax(ymax, poly[2 * e + 1]);
    }
    for (size_t y = 0; y < h; y++)
        for (size_t x = 0; x < w; x++) {
            if (x + 1 < xmin || x > xmax + 1 || y + 1 < ymin || y > ymax + 1)
                continue;
            double c = coverage(poly, k, (double)x, (double)y);
            if (c > 0)
                g[y * w + x] = g[y * w + x] * (1 - c) + fg * c;
        }
    (void)bg;
}

static void fill(double *g, size_t n, double v)
{
    for (size_t i = 0; i < n; i++)
        g[i] = v;
}

static void add_noise(double *g, size_t n, double sigma, t_rng *r)
{
    for (size_t i = 0; i < n; i++)
        g[i] += sigma * t_normal(r);
}

/* the grey levels, rounded to 0..255, into an image of the type (u8 as
 * they are, u16 x 257, f32 / 255) */
static p2_image to_image(const double *g, size_t w, size_t h, int type, size_t pad)
{
    p2_image im = t_image(w, h, 1, type, pad);
    for (size_t y = 0; y < h; y++)
        for (size_t x = 0; x < w; x++) {
            double v = floor(fmin(fmax(g[y * w + x], 0.0), 255.0) + 0.5);
            t_set(&im, x, y, 0, type == P2_SAMPLE_U8 ? v : type == P2_SAMPLE_U16 ? v * 257.0 : v / 255.0);
        }
    return im;
}

static size_t detect(double **seg, const p2_image *im, const p2_segments_options *opt)
{
    size_t n = 0;
    int rc = p2_line_segments(NULL, &n, 0, im, opt, NULL, 0);
    CU_ASSERT(rc == P2_OK || rc == P2_ERANGE);
    *seg = malloc((n ? n : 1) * 6 * sizeof **seg);
    size_t m = 0;
    T_STATUS(p2_line_segments(*seg, &m, n, im, opt, NULL, 0), P2_OK);
    CU_ASSERT_EQUAL(m, n);
    return m;
}

/* distance of point p to the line through a and b */
static double dist_line(const double *p, const double *a, const double *b)
{
    double dx = b[0] - a[0], dy = b[1] - a[1];
    return fabs(dx * (p[1] - a[1]) - dy * (p[0] - a[0])) / hypot(dx, dy);
}

/* every segment lies within tol of an edge of the polygon (both ends,
 * and between the edge's ends, to tol); the edges' lengths covered by
 * segments lying on them are returned in covered[e] */
static int on_edges(const double *seg, size_t n, const double *poly, int k, double tol, double *covered)
{
    int ok = 1;
    for (int e = 0; e < k; e++)
        covered[e] = 0;
    for (size_t i = 0; i < n; i++) {
        const double *s = seg + 6 * i;
        int found = 0;
        for (int e = 0; e < k && !found; e++) {
            const double *a = poly + 2 * e, *b = poly + 2 * ((e + 1) % k);
            if (dist_line(s, a, b) <= tol && dist_line(s + 2, a, b) <= tol) {
                double len = hypot(b[0] - a[0], b[1] - a[1]);
                double ux = (b[0] - a[0]) / len, uy = (b[1] - a[1]) / len;
                double t1 = (s[0] - a[0]) * ux + (s[1] - a[1]) * uy;
                double t2 = (s[2] - a[0]) * ux + (s[3] - a[1]) * uy;
                if (fmin(t1, t2) >= -tol && fmax(t1, t2) <= len + tol) {
                    found = 1;
                    covered[e] += fabs(t2 - t1);
                }
            }
        }
        ok &= found;
    }
    return ok;
}

/* ---- tests ----------------------------------------------------------- */

static void test_rectangle(void)
{
    t_rng r = {22};
    const size_t w = 160, h = 120;
    double *g = malloc(w * h * sizeof *g);
    for (int trial = 0; trial < 10; trial++) {
        /* a quadrilateral near a rectangle, turned by a random angle */
        double cx = t_uniform(&r, 70, 90), cy = t_uniform(&r, 55, 65), a = t_uniform(&r, 0, T_PI);
        double hw = t_uniform(&r, 30, 50), hh = t_uniform(&r, 20, 35);
        double poly[8];
        const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
        for (int c = 0; c < 4; c++) {
            double u = sx[c] * hw, v = sy[c] * hh;
            poly[2 * c] = cx + cos(a) * u - sin(a) * v;
            poly[2 * c + 1] = cy + sin(a) * u + cos(a) * v;
        }
        fill(g, w * h, 60);
        draw(g, w, h, poly, 4, 60, 190);
        add_noise(g, w * h, 3.0, &r);
        p2_image im = to_image(g, w, h, P2_SAMPLE_U8, 0);
        double *seg;
        size_t n = detect(&seg, &im, NULL);
        double covered[4];
        CU_ASSERT(n >= 4);
        CU_ASSERT(on_edges(seg, n, poly, 4, 1.0, covered));
        for (int e = 0; e < 4; e++) {
            double len = hypot(poly[2 * ((e + 1) % 4)] - poly[2 * e],
                               poly[2 * ((e + 1) % 4) + 1] - poly[2 * e + 1]);
            CU_ASSERT(covered[e] >= 0.8 * len);
        }
        for (size_t i = 0; i < n; i++)
            CU_ASSERT(seg[6 * i + 4] >= 1.0 && seg[6 * i + 5] > 0.0);
        free(seg);
        free(im.data);
    }
    free(g);
}

/* the photograph of a checkerboard of n x n squares of side q texture
 * pixels under the map h (texture -> image): 4 x 4 samples per pixel
 * mapped back by g = h^-1; squares 40 and 215 on a ground of 128 */
static void draw_board(double *img, size_t w, size_t h, const p2_mat3 *g, int n, double q)
{
    for (size_t y = 0; y < h; y++)
        for (size_t x = 0; x < w; x++) {
            double sum = 0;
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) {
                    double px = x - 0.5 + (i + 0.5) / 4, py = y - 0.5 + (j + 0.5) / 4;
                    double u = g->m[0][0] * px + g->m[0][1] * py + g->m[0][2];
                    double v = g->m[1][0] * px + g->m[1][1] * py + g->m[1][2];
                    double t = g->m[2][0] * px + g->m[2][1] * py + g->m[2][2];
                    u = u / t + 0.5, v = v / t + 0.5;   /* texture pixel edges at integers */
                    if (u < 0 || v < 0 || u >= n * q || v >= n * q)
                        sum += 128;
                    else
                        sum += ((int)floor(u / q) + (int)floor(v / q)) % 2 ? 215 : 40;
                }
            img[y * w + x] = sum / 16;
        }
}

/* the largest distance of the ends of segment s to the image of a grid
 * line u = k q - 1/2 or v = k q - 1/2 (k = 0..n) under h, for the line
 * where it is smallest; its index in *which (k for u, n + 1 + k for v);
 * g = h^-1 */
static double grid_distance(const double *s, const p2_mat3 *g, int n, double q, int *which)
{
    double best = INFINITY;
    for (int k = 0; k < 2 * (n + 1); k++) {
        /* the texture line a u + b v + c = 0, mapped by h: l' = g^T l */
        double l[3] = {k <= n ? 1 : 0, k <= n ? 0 : 1, -((k <= n ? k : k - n - 1) * q - 0.5)};
        double m[3];
        for (int i = 0; i < 3; i++)
            m[i] = g->m[0][i] * l[0] + g->m[1][i] * l[1] + g->m[2][i] * l[2];
        double r = hypot(m[0], m[1]);
        double d = fmax(fabs(m[0] * s[0] + m[1] * s[1] + m[2]), fabs(m[0] * s[2] + m[1] * s[3] + m[2])) / r;
        if (d < best)
            best = d, *which = k;
    }
    return best;
}

static void test_checkerboard(void)
{
    t_rng r = {1212};
    const size_t w = 320, h = 240;
    const int n = 6;
    const double q = 24;
    double *img = malloc(w * h * sizeof *img);
    size_t total = 0, off = 0;
    for (int trial = 0; trial < 6; trial++) {
        /* the board's corners to a random convex quadrilateral in the view */
        double src[8] = {-0.5, -0.5, n * q - 0.5, -0.5, n * q - 0.5, n * q - 0.5, -0.5, n * q - 0.5};
        double dst[8] = {t_uniform(&r, 30, 90), t_uniform(&r, 20, 60), t_uniform(&r, 230, 290),
                         t_uniform(&r, 20, 60), t_uniform(&r, 230, 290), t_uniform(&r, 170, 220),
                         t_uniform(&r, 30, 90), t_uniform(&r, 170, 220)};
        p2_mat3 hm, g;
        T_STATUS(p2_homography_4pt(&hm, src, dst, 0), P2_OK);
        T_STATUS(p2_mat3_inverse(&g, &hm, 0), P2_OK);
        draw_board(img, w, h, &g, n, q);
        add_noise(img, w * h, 3.0, &r);
        for (int scale = 0; scale < 2; scale++) {
            p2_segments_options o = {sizeof o, scale ? 1.0 : 0.0, 0.0};
            p2_image im = to_image(img, w, h, P2_SAMPLE_U8, 0);
            double *seg;
            size_t m = detect(&seg, &im, &o);
            /* the grid lines: 2 (n + 1) of them; at least one segment each */
            int seen[2 * 7] = {0};
            for (size_t i = 0; i < m; i++) {
                int k = 0;
                total++;
                if (grid_distance(seg + 6 * i, &g, n, q, &k) > 1.0)
                    off++;
                else
                    seen[k] = 1;
            }
            for (int k = 0; k < 2 * (n + 1); k++)
                CU_ASSERT(seen[k]);
            free(seg);
            free(im.data);
        }
    }
    /* every segment within a pixel of a grid line */
    CU_ASSERT(total > 100);
    CU_ASSERT_EQUAL(off, 0);
    free(img);
}

/* sub-pixel: the rectangle of an anti-aliased box (coverage, rounded to
 * u8, no noise) of random position and angle, at scales 1 and 0.8: the
 * midpoint of every segment within 0.05 pixel of its edge's line (the
 * rounding to grey levels moves an edge by 1/2 / 150 of a pixel; the
 * rest is the 8 x 8 sampling of the coverage, 1/16 of a pixel at worst
 * on one pixel, averaged along the edge) */
static void test_subpixel(void)
{
    t_rng r = {4242};
    const size_t w = 160, h = 120;
    double *g = malloc(w * h * sizeof *g);
    double worst = 0;
    size_t count = 0;
    for (int trial = 0; trial < 8; trial++) {
        double cx = t_uniform(&r, 75, 85), cy = t_uniform(&r, 55, 65), a = t_uniform(&r, 0, T_PI);
        double poly[8];
        const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
        for (int c = 0; c < 4; c++) {
            double u = sx[c] * 45, v = sy[c] * 30;
            poly[2 * c] = cx + cos(a) * u - sin(a) * v;
            poly[2 * c + 1] = cy + sin(a) * u + cos(a) * v;
        }
        fill(g, w * h, 50);
        draw(g, w, h, poly, 4, 50, 200);
        p2_image im = to_image(g, w, h, P2_SAMPLE_U8, 0);
        for (int k = 0; k < 2; k++) {
            p2_segments_options o = {sizeof o, k ? 0.8 : 1.0, 0.0};
            double *seg;
            size_t n = detect(&seg, &im, &o);
            for (size_t i = 0; i < n; i++) {
                const double *s = seg + 6 * i;
                if (hypot(s[2] - s[0], s[3] - s[1]) < 20)
                    continue;   /* the corners' short pieces */
                double m[2] = {0.5 * (s[0] + s[2]), 0.5 * (s[1] + s[3])}, best = INFINITY;
                for (int e = 0; e < 4; e++)
                    best = fmin(best, dist_line(m, poly + 2 * e, poly + 2 * ((e + 1) % 4)));
                worst = fmax(worst, best);
                count++;
            }
            free(seg);
        }
        free(im.data);
    }
    CU_ASSERT(count >= 8 * 2 * 4);
    CU_ASSERT(worst <= 0.05);
    free(g);
}

/* u8, u16 (x 257) and f32 (/ 255) of one picture, rows apart by a pad:
 * the same segments (u16 bit for bit, f32 to its rounding) */
static void test_types_strides(void)
{
    t_rng r = {99};
    const size_t w = 97, h = 71;
    double g[97 * 71];
    fill(g, w * h, 70);
    const double poly[8] = {15.3, 12.2, 80.1, 18.7, 74.6, 60.4, 20.8, 55.9};
    draw(g, w, h, poly, 4, 70, 180);
    add_noise(g, w * h, 2.0, &r);
    p2_image ref = to_image(g, w, h, P2_SAMPLE_U8, 0);
    double *s0;
    size_t n0 = detect(&s0, &ref, NULL);
    CU_ASSERT(n0 >= 4);
    const int types[3] = {P2_SAMPLE_U8, P2_SAMPLE_U16, P2_SAMPLE_F32};
    for (int t = 0; t < 3; t++)
        for (size_t pad = 0; pad < 9; pad += t == 0 ? 1 : t_sample_bytes(types[t])) {
            p2_image im = to_image(g, w, h, types[t], pad);
            double *s;
            size_t n = detect(&s, &im, NULL);
            CU_ASSERT_EQUAL(n, n0);
            if (n == n0 && types[t] != P2_SAMPLE_F32)
                CU_ASSERT(memcmp(s, s0, 6 * n * sizeof *s) == 0);
            for (size_t i = 0; n == n0 && i < 6 * n; i++)
                CU_ASSERT(fabs(s[i] - s0[i]) <= 1e-3 * fmax(1.0, fabs(s0[i])));
            free(s);
            free(im.data);
        }
    free(s0);
    free(ref.data);
}

/* pictures of 1 x 1 to 8 x 8 pixels, each size at scales 1 and 0.8: no
 * crash, and a segment only with two points and an NFA at most 1 */
static void test_tiny(void)
{
    t_rng r = {5};
    for (size_t h = 1; h <= 8; h++)
        for (size_t w = 1; w <= 8; w++)
            for (int k = 0; k < 2; k++) {
                double g[64];
                for (size_t i = 0; i < w * h; i++)
                    g[i] = t_uniform(&r, 0, 255);
                p2_image im = to_image(g, w, h, P2_SAMPLE_U8, 0);
                p2_segments_options o = {sizeof o, k ? 1.0 : 0.8, 0.0};
                double *s;
                size_t n = detect(&s, &im, &o);
                for (size_t i = 0; i < n; i++)
                    CU_ASSERT(s[6 * i + 5] > 0.0);
                free(s);
                free(im.data);
            }
}

/* a change of frame: the picture moved by whole steps of the detection
 * grid inside a picture of the same size (at scale 1 by (35, 25), at
 * 0.8 by (40, 30), 32 and 24 grid points): the same segments, moved, of
 * the same NFA (the number of tests is the picture's) */
static void test_translation(void)
{
    t_rng r = {31};
    const size_t W = 200, H = 150;
    double *a = malloc(W * H * sizeof *a), *b = malloc(W * H * sizeof *b);
    fill(a, W * H, 50);
    const double poly[8] = {20.3, 15.2, 95.1, 22.7, 88.6, 70.4, 25.8, 66.9};
    draw(a, W, H, poly, 4, 50, 200);
    for (size_t y = 5; y < 90; y++)
        for (size_t x = 5; x < 120; x++)
            a[y * W + x] += 2.0 * t_normal(&r);
    for (int k = 0; k < 2; k++) {
        size_t dx = k ? 40 : 35, dy = k ? 30 : 25;
        fill(b, W * H, 50);
        for (size_t y = 0; y < 100; y++)
            for (size_t x = 0; x < 130; x++)
                b[(y + dy) * W + x + dx] = a[y * W + x];
        p2_image ia = to_image(a, W, H, P2_SAMPLE_U8, 0), ib = to_image(b, W, H, P2_SAMPLE_U8, 0);
        p2_segments_options o = {sizeof o, k ? 0.8 : 1.0, 0.0};
        double *sa, *sb;
        size_t na = detect(&sa, &ia, &o), nb = detect(&sb, &ib, &o);
        CU_ASSERT(na >= 4);
        CU_ASSERT_EQUAL(na, nb);
        for (size_t i = 0; na == nb && i < na; i++) {
            const double *p = sa + 6 * i, *q = sb + 6 * i;
            CU_ASSERT(fabs(q[0] - dx - p[0]) < 1e-9 && fabs(q[1] - dy - p[1]) < 1e-9);
            CU_ASSERT(fabs(q[2] - dx - p[2]) < 1e-9 && fabs(q[3] - dy - p[3]) < 1e-9);
            CU_ASSERT(fabs(q[4] - p[4]) < 1e-9 && fabs(p[5] - q[5]) < 1e-9 * p[5]);
        }
        free(sa);
        free(sb);
        free(ia.data);
        free(ib.data);
    }
    free(a);
    free(b);
}

static void test_noise(void)
{
    t_rng r = {7};
    const size_t w = 200, h = 200;
    double *g = malloc(w * h * sizeof *g);
    size_t total = 0;
    for (int trial = 0; trial < 10; trial++) {
        fill(g, w * h, 128);
        add_noise(g, w * h, 40.0, &r);
        p2_image im = to_image(g, w, h, P2_SAMPLE_U8, 0);
        double *seg;
        total += detect(&seg, &im, NULL);
        free(seg);
        free(im.data);
    }
    /* eps = 1 false detection expected per image, at most */
    CU_ASSERT(total <= 10);
    free(g);
}

static void test_bad(void)
{
    p2_image im = t_image(16, 16, 1, P2_SAMPLE_U8, 0);
    double seg[6 * 4], copy[6 * 4];
    memset(seg, 0x5a, sizeof seg);
    memcpy(copy, seg, sizeof seg);
    size_t n = 77, bytes = 0;
    T_STATUS(p2_line_segments(seg, NULL, 4, &im, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_line_segments(seg, &n, 4, NULL, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_line_segments(NULL, &n, 4, &im, NULL, NULL, 0), P2_EINVAL);
    T_STATUS(p2_line_segments_work_size(NULL, 16, 16, NULL), P2_EINVAL);
    T_STATUS(p2_line_segments_work_size(&bytes, 0, 16, NULL), P2_EINVAL);
    p2_image bad = im;
    bad.channels = 3;
    T_STATUS(p2_line_segments(seg, &n, 4, &bad, NULL, NULL, 0), P2_EINVAL);
    bad = im, bad.data = NULL;
    T_STATUS(p2_line_segments(seg, &n, 4, &bad, NULL, NULL, 0), P2_EINVAL);
    bad = im, bad.type = 9;
    T_STATUS(p2_line_segments(seg, &n, 4, &bad, NULL, NULL, 0), P2_EINVAL);
    bad = im, bad.stride = 15;
    T_STATUS(p2_line_segments(seg, &n, 4, &bad, NULL, NULL, 0), P2_EINVAL);
    bad = im, bad.width = 0;
    T_STATUS(p2_line_segments(seg, &n, 4, &bad, NULL, NULL, 0), P2_EINVAL);
    p2_segments_options o = {sizeof o, 0.0, 0.0};
    o.scale = 1.5;
    T_STATUS(p2_line_segments(seg, &n, 4, &im, &o, NULL, 0), P2_EINVAL);
    T_STATUS(p2_line_segments_work_size(&bytes, 16, 16, &o), P2_EINVAL);
    o.scale = NAN;
    T_STATUS(p2_line_segments(seg, &n, 4, &im, &o, NULL, 0), P2_EINVAL);
    o.scale = 1.0 / 512;
    T_STATUS(p2_line_segments(seg, &n, 4, &im, &o, NULL, 0), P2_EINVAL);
    T_STATUS(p2_line_segments_work_size(&bytes, 16, 16, &o), P2_EINVAL);
    o.scale = -0.5;
    T_STATUS(p2_line_segments(seg, &n, 4, &im, &o, NULL, 0), P2_EINVAL);
    o.scale = 0, o.log_eps = INFINITY;
    T_STATUS(p2_line_segments(seg, &n, 4, &im, &o, NULL, 0), P2_EINVAL);
    o.log_eps = 0, o.size = 8;
    T_STATUS(p2_line_segments(seg, &n, 4, &im, &o, NULL, 0), P2_EINVAL);
    char small[64];
    T_STATUS(p2_line_segments(seg, &n, 4, &im, NULL, small, sizeof small), P2_EINVAL);
    p2_image f = t_image(16, 16, 1, P2_SAMPLE_F32, 0);
    t_set(&f, 3, 4, 0, NAN);
    T_STATUS(p2_line_segments(seg, &n, 4, &f, NULL, NULL, 0), P2_ENONFINITE);
    t_set(&f, 3, 4, 0, INFINITY);
    T_STATUS(p2_line_segments(seg, &n, 4, &f, NULL, NULL, 0), P2_ENONFINITE);
    t_set(&f, 3, 4, 0, FLT_MAX);
    T_STATUS(p2_line_segments(seg, &n, 4, &f, NULL, NULL, 0), P2_ENONFINITE);
    t_set(&f, 3, 4, 0, -0x1p41);   /* 255 times it beyond 2^48 */
    T_STATUS(p2_line_segments(seg, &n, 4, &f, NULL, NULL, 0), P2_ENONFINITE);
    /* huge but allowed: 2^40 next to 0, the gradient finite */
    t_set(&f, 3, 4, 0, 0x1p40);
    size_t m = 5;
    T_STATUS(p2_line_segments(seg, &m, 4, &f, NULL, NULL, 0), P2_OK);
    CU_ASSERT(m <= 4);
    memcpy(seg, copy, sizeof seg);
    CU_ASSERT_EQUAL(n, 77);
    /* a side of 2^24 + 1 */
    bad = im, bad.width = ((size_t)1 << 24) + 1, bad.stride = bad.width;
    T_STATUS(p2_line_segments(seg, &n, 4, &bad, NULL, NULL, 0), P2_EINVAL);
    /* 2^32 points or more, at scale 1 */
    o.size = sizeof o, o.scale = 1.0;
    T_STATUS(p2_line_segments_work_size(&bytes, (size_t)1 << 16, (size_t)1 << 16, &o), P2_EINVAL);
    /* a workspace beyond any allocation: 60000^2 points, never read */
    bad = im, bad.width = bad.height = 60000, bad.stride = 60000;
    T_STATUS(p2_line_segments(seg, &n, 4, &bad, &o, NULL, 0), P2_ENOMEM);
    CU_ASSERT_EQUAL(n, 77);
    CU_ASSERT(memcmp(seg, copy, sizeof seg) == 0);
    free(f.data);
    free(im.data);
}

static void test_capacity(void)
{
    const size_t w = 80, h = 60;
    double g[80 * 60];
    fill(g, w * h, 40);
    const double poly[8] = {20.3, 15.2, 60.1, 15.7, 59.6, 45.4, 20.8, 44.9};
    draw(g, w, h, poly, 4, 40, 200);
    p2_image im = to_image(g, w, h, P2_SAMPLE_U8, 0);
    size_t n = 0;
    T_STATUS(p2_line_segments(NULL, &n, 0, &im, NULL, NULL, 0), P2_ERANGE);
    CU_ASSERT(n >= 4);
    double *seg = malloc(6 * n * sizeof *seg), *seg2 = malloc(6 * n * sizeof *seg);
    memset(seg, 0x5a, 6 * n * sizeof *seg);
    memcpy(seg2, seg, 6 * n * sizeof *seg);
    size_t m = 0;
    T_STATUS(p2_line_segments(seg, &m, n - 1, &im, NULL, NULL, 0), P2_ERANGE);
    CU_ASSERT_EQUAL(m, n);
    CU_ASSERT(memcmp(seg, seg2, 6 * n * sizeof *seg) == 0);
    size_t bytes;
    T_STATUS(p2_line_segments_work_size(&bytes, w, h, NULL), P2_OK);
    void *work = malloc(bytes);
    T_STATUS(p2_line_segments(seg, &m, n, &im, NULL, work, bytes), P2_OK);
    T_STATUS(p2_line_segments(seg2, &m, n, &im, NULL, NULL, 0), P2_OK);
    CU_ASSERT(memcmp(seg, seg2, 6 * n * sizeof *seg) == 0);
    free(work);
    free(seg);
    free(seg2);
    free(im.data);
}

static CU_TestInfo tests[] = {
    {"rectangles: every segment within a pixel of an edge, edges covered", test_rectangle},
    {"a checkerboard under a homography: every segment within a pixel of a grid line",
     test_checkerboard},
    {"sub-pixel: the edges of an anti-aliased box within 0.05 pixel at scales 1 and 0.8",
     test_subpixel},
    {"u8, u16, f32, every stride: the same segments", test_types_strides},
    {"pictures of 1 x 1 to 8 x 8", test_tiny},
    {"frame: moved by whole grid steps, the same segments moved", test_translation},
    {"noise: at most eps = 1 false detection per image", test_noise},
    {"capacity: P2_ERANGE with the count, the array untouched; workspace", test_capacity},
    {"bad input", test_bad},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_segments = {"segments", NULL, NULL, NULL, NULL, tests};
