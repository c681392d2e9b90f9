/* test_warp.c — p2_warp: exactness, accuracy, orientation, borders, rows,
 * and every bad input of its page. */
#include <float.h>
#include <stdint.h>
#include <string.h>

#include "warp_testutil.h"

#define NTYPES 5
static const int types[NTYPES] = {P2_SAMPLE_U8, P2_SAMPLE_U16, P2_SAMPLE_F32, P2_SAMPLE_F64,
                                  P2_SAMPLE_S16};
#define NBORDERS 6
static const int borders[NBORDERS] = {P2_BORDER_CONSTANT, P2_BORDER_REPLICATE,
                                      P2_BORDER_TRANSPARENT, P2_BORDER_REFLECT,
                                      P2_BORDER_REFLECT101, P2_BORDER_WRAP};
static const int interps[3] = {P2_INTERP_NEAREST, P2_INTERP_BILINEAR, P2_INTERP_BICUBIC};

static p2_warp_options t_opts(int interp, int border, double fill)
{
    p2_warp_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    o.interpolation = interp;
    o.border = border;
    for (int c = 0; c < 4; c++)
        o.fill[c] = fill;
    return o;
}

static int same_pixels(const p2_image *a, const p2_image *b)
{
    size_t row = a->width * (size_t)a->channels * t_sample_bytes(a->type);
    for (size_t y = 0; y < a->height; y++)
        if (memcmp((const char *)a->data + y * a->stride,
                   (const char *)b->data + y * b->stride, row) != 0)
            return 0;
    return 1;
}

/* the identity (and 2^-40 I, and the identity given as the inverse) copies
 * the source bit for bit, for every type, channel count, interpolation and
 * border, with padded rows */
static void test_identity_exact(void)
{
    t_rng r = {10};
    const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const p2_mat3 small = {{{0x1p-40, 0, 0}, {0, 0x1p-40, 0}, {0, 0, 0x1p-40}}};
    for (int ti = 0; ti < NTYPES; ti++)
        for (int c = 1; c <= 4; c++) {
            size_t s = t_sample_bytes(types[ti]);
            p2_image src = t_image(37, 23, c, types[ti], 3 * s);
            p2_image dst = t_image(37, 23, c, types[ti], 5 * s);
            t_fill_smooth(&src, &r);
            for (int ii = 0; ii < 3; ii++)
                for (int b = 0; b < NBORDERS; b++)
                    for (int k = 0; k < 3; k++) {
                        p2_warp_options o = t_opts(interps[ii], borders[b], 3.0);
                        if (k == 2)
                            o.flags = P2_WARP_INVERSE;
                        memset(dst.data, 0, dst.height * dst.stride);
                        CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, k == 1 ? &small : &eye, &o), P2_OK);
                        CU_ASSERT(same_pixels(&dst, &src));
                    }
            free(src.data);
            free(dst.data);
        }
}

/* pictures of 1 to 24 pixels wide, rows without padding (so that a read
 * past a row's end is past the buffer): the identity copies, a
 * perspective H stays within the reference */
static void test_tiny_pictures(void)
{
    t_rng r = {13};
    const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const p2_mat3 h = {{{1.1, 0.05, -0.3}, {-0.02, 0.95, 0.2}, {0.01, 0.02, 1}}};
    for (size_t w = 1; w <= 24; w++)
        for (size_t hh = 1; hh <= 9; hh += 4)
            for (int ti = 0; ti < NTYPES; ti++)
                for (int c = 1; c <= 4; c++) {
                    p2_image src = t_image(w, hh, c, types[ti], 0);
                    p2_image dst = t_image(w, hh, c, types[ti], 0);
                    t_fill_smooth(&src, &r);
                    for (int ii = 0; ii < 3; ii++) {
                        p2_warp_options o = t_opts(interps[ii], P2_BORDER_CONSTANT, 0);
                        CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &eye, &o), P2_OK);
                        CU_ASSERT(same_pixels(&dst, &src));
                        o.border = P2_BORDER_REPLICATE;
                        CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &h, &o), P2_OK);
                    }
                    free(src.data);
                    free(dst.data);
                }
}

/* dst(x, y) = src(x - 5, y + 3): exact inside, the fill outside */
static void test_translation_exact(void)
{
    t_rng r = {11};
    const p2_mat3 h = {{{1, 0, 5}, {0, 1, -3}, {0, 0, 1}}};
    for (int ti = 0; ti < NTYPES; ti++)
        for (int c = 1; c <= 4; c += 2) {
            p2_image src = t_image(41, 29, c, types[ti], 0);
            p2_image dst = t_image(45, 27, c, types[ti], 0);
            t_fill_smooth(&src, &r);
            for (int ii = 0; ii < 3; ii++) {
                p2_warp_options o = t_opts(interps[ii], P2_BORDER_CONSTANT, 7.0);
                CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &h, &o), P2_OK);
                int bad = 0;
                for (size_t y = 0; y < dst.height; y++)
                    for (size_t x = 0; x < dst.width; x++)
                        for (int k = 0; k < c; k++) {
                            long sx = (long)x - 5, sy = (long)y + 3;
                            int in = sx >= 0 && sx < 41 && sy >= 0 && sy < 29;
                            double want = in ? t_get(&src, (size_t)sx, (size_t)sy, k) : 7.0;
                            bad += t_get(&dst, x, y, k) != want;
                        }
                CU_ASSERT_EQUAL(bad, 0);
            }
            free(src.data);
            free(dst.data);
        }
}

/* a perspective H that keeps a 200 x 150 picture in a 230 x 180 one */
static const p2_mat3 h_persp = {{{0.92, 0.11, 12.0}, {-0.06, 1.05, 6.0}, {2e-4, 4e-4, 1.0}}};

/* the largest |out - reference| over the pixels whose taps are all inside
 * (2 pixels from the edge), and whether any was checked */
static double max_error(const p2_image *dst, const p2_image *src, const p2_mat3 *h,
                        int interp, int relative)
{
    p2_mat3 g;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&g, h, 1e-13), P2_OK);
    double worst = 0;
    size_t count = 0;
    for (size_t y = 0; y < dst->height; y++)
        for (size_t x = 0; x < dst->width; x++) {
            double u, v;
            if (!(t_preimage(&u, &v, &g, (double)x, (double)y) > 0))
                continue;
            if (!(u >= 2 && v >= 2 && u <= (double)src->width - 3 && v <= (double)src->height - 3))
                continue;
            /* a nearest tap at a tie is either neighbour */
            if (interp == P2_INTERP_NEAREST
                && (fabs(u - floor(u) - 0.5) < 1e-6 || fabs(v - floor(v) - 0.5) < 1e-6))
                continue;
            count++;
            for (int c = 0; c < src->channels; c++) {
                double ref = t_interp(src, u, v, c, interp);
                double e = fabs(t_get(dst, x, y, c) - ref);
                if (relative)
                    e /= fabs(ref) > 1e-3 ? fabs(ref) : 1e-3;
                worst = e > worst ? e : worst;
            }
        }
    CU_ASSERT(count > dst->width * dst->height / 2);
    return worst;
}

/* the expected sample of destination pixel (x, y) under the translation
 * by (tx, ty), for a border; sentinel where a transparent border leaves it */
static double shifted(const p2_image *src, long x, long y, long tx, long ty, int c, int border,
                      double fill, double sentinel)
{
    long sx = x - tx, sy = y - ty, w = (long)src->width, h = (long)src->height;
    int in = sx >= 0 && sx < w && sy >= 0 && sy < h;
    if (in)
        return t_get(src, (size_t)sx, (size_t)sy, c);
    if (border == P2_BORDER_CONSTANT)
        return fill;
    if (border == P2_BORDER_TRANSPARENT)
        return sentinel;
    return t_get(src, (size_t)t_border_index(sx, w, border), (size_t)t_border_index(sy, h, border), c);
}

/* integer translations of 19, 23, 27 px and others, either way: every
 * type, interpolation and border copies bit for bit (the transparent
 * border keeps the first source column), given as H or as its inverse */
static void test_translation_shifts(void)
{
    t_rng r = {19};
    const long shifts[][2] = {{19, 0}, {23, 3}, {27, -2}, {-19, 1}, {-23, 0}, {31, 17}, {-27, -5}};
    int bad = 0;
    for (int ti = 0; ti < NTYPES; ti++)
        for (int c = 1; c <= 3; c += 2) {
            p2_image src = t_image(61, 23, c, types[ti], 0);
            p2_image dst = t_image(70, 26, c, types[ti], 0);
            t_fill_smooth(&src, &r);
            const double fill = 7.0, sentinel = 3.0;
            for (size_t si = 0; si < sizeof shifts / sizeof shifts[0]; si++)
                for (int ii = 0; ii < 3; ii++)
                    for (int b = 0; b < NBORDERS; b++)
                        for (int inv = 0; inv < 2; inv++) {
                            const long tx = shifts[si][0], ty = shifts[si][1];
                            const p2_mat3 h = {{{1, 0, (double)(inv ? -tx : tx)},
                                                {0, 1, (double)(inv ? -ty : ty)}, {0, 0, 1}}};
                            p2_warp_options o = t_opts(interps[ii], borders[b], fill);
                            o.flags = inv ? P2_WARP_INVERSE : 0;
                            for (size_t y = 0; y < dst.height; y++)
                                for (size_t x = 0; x < dst.width; x++)
                                    for (int k = 0; k < c; k++)
                                        t_set(&dst, x, y, k, sentinel);
                            CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &h, &o), P2_OK);
                            for (size_t y = 0; y < dst.height; y++)
                                for (size_t x = 0; x < dst.width; x++)
                                    for (int k = 0; k < c; k++)
                                        bad += t_get(&dst, x, y, k)
                                               != shifted(&src, (long)x, (long)y, tx, ty, k,
                                                          borders[b], fill, sentinel);
                        }
            free(src.data);
            free(dst.data);
        }
    CU_ASSERT_EQUAL(bad, 0);
}

/* a pure translation is never singular, however long: 5e4 and 1e8 px
 * (and their inverses) warp, exactly, the periodic borders reading the
 * source that many pixels away */
static void test_long_translation(void)
{
    t_rng r = {50};
    const long shifts[][2] = {{50000, 0}, {-50000, 3}, {100000000, -7}, {7, 50000}};
    p2_image src = t_image(37, 19, 2, P2_SAMPLE_U8, 0);
    p2_image dst = t_image(41, 23, 2, P2_SAMPLE_U8, 0);
    t_fill_smooth(&src, &r);
    int bad = 0;
    for (size_t si = 0; si < sizeof shifts / sizeof shifts[0]; si++)
        for (int ii = 0; ii < 3; ii++)
            for (int b = 0; b < NBORDERS; b++)
                for (int inv = 0; inv < 2; inv++) {
                    const long tx = shifts[si][0], ty = shifts[si][1];
                    const p2_mat3 h = {{{1, 0, (double)(inv ? -tx : tx)},
                                        {0, 1, (double)(inv ? -ty : ty)}, {0, 0, 1}}};
                    p2_warp_options o = t_opts(interps[ii], borders[b], 9.0);
                    o.flags = inv ? P2_WARP_INVERSE : 0;
                    memset(dst.data, 3, dst.height * dst.stride);
                    CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &h, &o), P2_OK);
                    for (size_t y = 0; y < dst.height; y++)
                        for (size_t x = 0; x < dst.width; x++)
                            for (int k = 0; k < 2; k++)
                                bad += t_get(&dst, x, y, k)
                                       != shifted(&src, (long)x, (long)y, tx, ty, k, borders[b],
                                                  9.0, 3.0);
                }
    CU_ASSERT_EQUAL(bad, 0);
    free(src.data);
    free(dst.data);
}

/* replicate, reflect, reflect101 and wrap under a perspective H that
 * reads near the source and one that reads several periods away, against
 * the double reference through the border's index (every pixel in front) */
static void test_border_reference(void)
{
    const p2_mat3 far = {{{0.23, 0.01, 3}, {0.02, 0.26, -2}, {1e-4, 2e-4, 1}}};
    const p2_mat3 *maps[2] = {&h_persp, &far};
    const int tps[3] = {P2_SAMPLE_U8, P2_SAMPLE_F32, P2_SAMPLE_S16};
    for (int ti = 0; ti < 3; ti++)
        for (int c = 1; c <= 3; c += 2) {
            p2_image src = t_image(200, 150, c, tps[ti], 0);
            p2_image dst = t_image(230, 180, c, tps[ti], 0);
            t_fill_smooth(&src, NULL);
            for (int m = 0; m < 2; m++)
                for (int ii = 0; ii < 3; ii++)
                    for (int b = 0; b < NBORDERS; b++) {
                        const int border = borders[b];
                        if (border == P2_BORDER_CONSTANT || border == P2_BORDER_TRANSPARENT)
                            continue;
                        p2_warp_options o = t_opts(interps[ii], border, 0);
                        CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, maps[m], &o), P2_OK);
                        p2_mat3 g;
                        CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&g, maps[m], 1e-13), P2_OK);
                        double worst = 0;
                        for (size_t y = 0; y < dst.height; y++)
                            for (size_t x = 0; x < dst.width; x++) {
                                double u, v;
                                CU_ASSERT_FATAL(t_preimage(&u, &v, &g, (double)x, (double)y) > 0);
                                if (interps[ii] == P2_INTERP_NEAREST
                                    && (fabs(u - floor(u) - 0.5) < 1e-6 || fabs(v - floor(v) - 0.5) < 1e-6))
                                    continue;
                                for (int k = 0; k < c; k++) {
                                    /* integers saturate (bicubic overshoots at a seam) */
                                    double ref = t_interp_border(&src, u, v, k, interps[ii], border);
                                    if (tps[ti] != P2_SAMPLE_F32)
                                        ref = fmin(fmax(ref, t_low(tps[ti])), t_low(tps[ti]) + t_top(tps[ti]));
                                    double e = fabs(t_get(&dst, x, y, k) - ref);
                                    worst = e > worst ? e : worst;
                                }
                            }
                        double bound = interps[ii] == P2_INTERP_NEAREST ? 0
                                     : tps[ti] == P2_SAMPLE_F32 ? 1e-5 : 1.0;
                        if (!(worst <= bound))
                            fprintf(stderr, "border %d interp %d type %d map %d: %g\n", border,
                                    interps[ii], tps[ti], m, worst);
                        CU_ASSERT(worst <= bound);
                    }
            free(src.data);
            free(dst.data);
        }
}

/* u8 within 1 level of the double reference, f32 within 1e-5 relative */
static void test_accuracy(void)
{
    for (int ti = 0; ti < NTYPES; ti++)
        for (int c = 1; c <= 3; c += 2)
            for (int ii = 0; ii < 3; ii++) {
                p2_image src = t_image(200, 150, c, types[ti], 0);
                p2_image dst = t_image(230, 180, c, types[ti], 0);
                t_fill_smooth(&src, NULL);
                p2_warp_options o = t_opts(interps[ii], P2_BORDER_CONSTANT, 0);
                CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &h_persp, &o), P2_OK);
                const int fl = types[ti] == P2_SAMPLE_F32 || types[ti] == P2_SAMPLE_F64;
                double e = max_error(&dst, &src, &h_persp, interps[ii], fl);
                /* integers: rounding to the nearest level is 1/2 of it;
                 * f64: single-precision fractions and weights, taps summed
                 * in doubles */
                double bound = types[ti] == P2_SAMPLE_F32 ? 1e-5 : types[ti] == P2_SAMPLE_F64 ? 2e-6 : 1.0;
                CU_ASSERT(e <= (interps[ii] == P2_INTERP_NEAREST ? 0.0 : bound));
                free(src.data);
                free(dst.data);
            }
}

/* bicubic there and back: PSNR >= 40 dB on the pixels that stay inside */
static void test_psnr_round_trip(void)
{
    p2_image src = t_image(200, 150, 1, P2_SAMPLE_U8, 0);
    p2_image mid = t_image(230, 180, 1, P2_SAMPLE_U8, 0);
    p2_image back = t_image(200, 150, 1, P2_SAMPLE_U8, 0);
    t_fill_smooth(&src, NULL);
    p2_warp_options o = t_opts(P2_INTERP_BICUBIC, P2_BORDER_CONSTANT, 0);
    CU_ASSERT_EQUAL_FATAL(p2_warp(&mid, &src, &h_persp, &o), P2_OK);
    o.flags = P2_WARP_INVERSE; /* back: dst -> src is H itself */
    CU_ASSERT_EQUAL_FATAL(p2_warp(&back, &mid, &h_persp, &o), P2_OK);
    double se = 0;
    size_t n = 0;
    for (size_t y = 4; y + 4 < 150; y++)
        for (size_t x = 4; x + 4 < 200; x++) {
            double u, v;
            t_preimage(&u, &v, &h_persp, (double)x, (double)y);
            if (!(u >= 3 && v >= 3 && u <= 230 - 4 && v <= 180 - 4))
                continue;
            double d = t_get(&back, x, y, 0) - t_get(&src, x, y, 0);
            se += d * d;
            n++;
        }
    CU_ASSERT(n > 150 * 200 / 2);
    double psnr = 10 * log10(255.0 * 255.0 / (se / (double)n));
    CU_ASSERT(psnr >= 40.0);
    free(src.data);
    free(mid.data);
    free(back.data);
}

/*
 * The horizon: G = H^-1 with W = 1 - y/50 puts the rows y > 50 behind the
 * camera, where the unoriented preimage (u, v) = (X/W, Y/W) falls inside
 * the source (OpenCV shows it there, mirrored); and -T for a translation T
 * puts the whole picture behind.  Every such pixel is a border pixel: the
 * fill, or left untouched by the transparent border.
 */
static void test_horizon(void)
{
    const p2_mat3 g = {{{-1, 0, 50}, {0, -1, 0}, {0, -0.02, 1}}};
    const p2_mat3 minus_t = {{{-1, 0, -5}, {0, -1, -3}, {0, 0, -1}}};
    p2_image src = t_image(120, 120, 1, P2_SAMPLE_U8, 0);
    p2_image dst = t_image(200, 110, 1, P2_SAMPLE_U8, 0);
    t_fill_smooth(&src, NULL);
    for (size_t x = 0; x < 120; x++) /* no sample of the source is 77 */
        for (size_t y = 0; y < 120; y++)
            if (t_get(&src, x, y, 0) == 77)
                t_set(&src, x, y, 0, 78);
    int mirrored = 0;
    for (size_t y = 0; y < 110; y++)
        for (size_t x = 0; x < 200; x++) {
            double u, v;
            double w = t_preimage(&u, &v, &g, (double)x, (double)y);
            mirrored += w < 0 && u >= 0 && v >= 0 && u <= 119 && v <= 119;
        }
    CU_ASSERT(mirrored > 1000);
    for (int ii = 0; ii < 3; ii++)
        for (int k = 0; k < 2; k++) {
            /* the pixels behind: all of them for -T */
            p2_warp_options o = t_opts(interps[ii], P2_BORDER_REPLICATE, 77);
            o.flags = k == 0 ? P2_WARP_INVERSE : 0;
            const p2_mat3 *h = k == 0 ? &g : &minus_t;
            CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, h, &o), P2_OK);
            int other = 0, behind = 0;
            for (size_t y = 0; y < 110; y++)
                for (size_t x = 0; x < 200; x++) {
                    double u, v;
                    if (k == 0 && t_preimage(&u, &v, &g, (double)x, (double)y) > 0)
                        continue;
                    behind++;
                    other += t_get(&dst, x, y, 0) != 77;
                }
            CU_ASSERT(behind >= (k == 0 ? 1000 : 200 * 110));
            CU_ASSERT_EQUAL(other, 0);
            /* transparent: nothing written there */
            memset(dst.data, 5, dst.height * dst.stride);
            o.border = P2_BORDER_TRANSPARENT;
            CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, h, &o), P2_OK);
            for (size_t y = 0; y < 110; y++)
                for (size_t x = 0; x < 200; x++) {
                    double u, v;
                    if (k == 0 && t_preimage(&u, &v, &g, (double)x, (double)y) > 0)
                        continue;
                    other += t_get(&dst, x, y, 0) != 5;
                }
            CU_ASSERT_EQUAL(other, 0);
        }
    free(src.data);
    free(dst.data);
}

/* kH for k = 2^+-300 gives the same bits; a general k > 0 the same
 * picture to a level */
static void test_scale_of_h(void)
{
    p2_image src = t_image(200, 150, 3, P2_SAMPLE_U8, 0);
    p2_image a = t_image(230, 180, 3, P2_SAMPLE_U8, 0), b = a;
    b.data = calloc(b.height, b.stride);
    t_fill_smooth(&src, NULL);
    p2_warp_options o = t_opts(P2_INTERP_BICUBIC, P2_BORDER_CONSTANT, 0);
    CU_ASSERT_EQUAL_FATAL(p2_warp(&a, &src, &h_persp, &o), P2_OK);
    const double ks[4] = {0x1p300, 0x1p-300, 3.7e100, 1.3e-100};
    for (int i = 0; i < 4; i++) {
        p2_mat3 kh;
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                kh.m[r][c] = ks[i] * h_persp.m[r][c];
        CU_ASSERT_EQUAL_FATAL(p2_warp(&b, &src, &kh, &o), P2_OK);
        if (i < 2) {
            CU_ASSERT(same_pixels(&a, &b));
        } else {
            int worst = 0;
            for (size_t k = 0; k < b.height * b.stride; k++) {
                int d = abs((int)((unsigned char *)a.data)[k] - (int)((unsigned char *)b.data)[k]);
                worst = d > worst ? d : worst;
            }
            CU_ASSERT(worst <= 1);
        }
    }
    free(src.data);
    free(a.data);
    free(b.data);
}

/* rows split in two give the whole picture; an empty range writes nothing */
static void test_row_range(void)
{
    p2_image src = t_image(200, 150, 1, P2_SAMPLE_F32, 0);
    p2_image a = t_image(230, 180, 1, P2_SAMPLE_F32, 0), b = a;
    b.data = calloc(b.height, b.stride);
    t_fill_smooth(&src, NULL);
    p2_warp_options o = t_opts(P2_INTERP_BILINEAR, P2_BORDER_CONSTANT, 0.25);
    CU_ASSERT_EQUAL_FATAL(p2_warp(&a, &src, &h_persp, &o), P2_OK);
    o.row_begin = 0;
    o.row_end = 77;
    CU_ASSERT_EQUAL_FATAL(p2_warp(&b, &src, &h_persp, &o), P2_OK);
    CU_ASSERT(!same_pixels(&a, &b));
    o.row_begin = 77;
    o.row_end = 180;
    CU_ASSERT_EQUAL_FATAL(p2_warp(&b, &src, &h_persp, &o), P2_OK);
    CU_ASSERT(same_pixels(&a, &b));
    memset(b.data, 0, b.height * b.stride);
    o.row_begin = o.row_end = 100;
    CU_ASSERT_EQUAL_FATAL(p2_warp(&b, &src, &h_persp, &o), P2_OK);
    for (size_t k = 0; k < b.height * b.stride; k++)
        CU_ASSERT_FATAL(((unsigned char *)b.data)[k] == 0);
    free(src.data);
    free(a.data);
    free(b.data);
}

/* dst(x) = src(x + 10): replicate repeats the last column, transparent
 * leaves what is beyond it, constant blends the fill in the last taps */
static void test_borders(void)
{
    t_rng r = {12};
    const p2_mat3 h = {{{1, 0, -10}, {0, 1, 0}, {0, 0, 1}}};
    p2_image src = t_image(40, 20, 2, P2_SAMPLE_U16, 0);
    p2_image dst = t_image(40, 20, 2, P2_SAMPLE_U16, 0);
    t_fill_smooth(&src, &r);
    for (int ii = 0; ii < 3; ii++) {
        p2_warp_options o = t_opts(interps[ii], P2_BORDER_REPLICATE, 0);
        CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &h, &o), P2_OK);
        int bad = 0;
        for (size_t y = 0; y < 20; y++)
            for (size_t x = 0; x < 40; x++)
                for (int c = 0; c < 2; c++)
                    bad += t_get(&dst, x, y, c) != t_get(&src, x + 10 < 40 ? x + 10 : 39, y, c);
        CU_ASSERT_EQUAL(bad, 0);
        memset(dst.data, 0xff, dst.height * dst.stride);
        o.border = P2_BORDER_TRANSPARENT;
        CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &h, &o), P2_OK);
        for (size_t y = 0; y < 20; y++)
            for (size_t x = 0; x < 40; x++)
                for (int c = 0; c < 2; c++)
                    bad += t_get(&dst, x, y, c) != (x + 10 < 40 ? t_get(&src, x + 10, y, c) : 65535);
        CU_ASSERT_EQUAL(bad, 0);
    }
    /* constant, bilinear, half a pixel beyond the last centre: the mean of
     * the last column and the fill */
    const p2_mat3 half = {{{1, 0, -0.5}, {0, 1, 0}, {0, 0, 1}}};
    p2_warp_options o = t_opts(P2_INTERP_BILINEAR, P2_BORDER_CONSTANT, 1000);
    CU_ASSERT_EQUAL_FATAL(p2_warp(&dst, &src, &half, &o), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(t_get(&dst, 39, 5, 1), floor(0.5 * (t_get(&src, 39, 5, 1) + 1000) + 0.5), 0.0);
    free(src.data);
    free(dst.data);
}

#define DST_BYTES (9 * 7)

/* every bad input of p2_warp(3) with its code; dst untouched */
static void test_bad_input(void)
{
    unsigned char sbuf[10 * 8], dbuf[DST_BYTES], copy[DST_BYTES];
    memset(sbuf, 1, sizeof sbuf);
    memset(dbuf, 9, sizeof dbuf);
    memcpy(copy, dbuf, sizeof dbuf);
    const p2_image src0 = {10, 8, 10, 1, P2_SAMPLE_U8, sbuf};
    const p2_image dst0 = {9, 7, 9, 1, P2_SAMPLE_U8, dbuf};
    const p2_mat3 h = {{{1, 0.1, 2}, {0, 1, 1}, {0.001, 0, 1}}};
    const p2_mat3 sing = {{{1, 2, 3}, {2, 4, 6}, {0, 0, 1}}};
    p2_warp_options o = t_opts(0, 0, 0);
    p2_image s = src0, d = dst0;

    T_STATUS(p2_warp(NULL, &s, &h, &o), P2_EINVAL);
    T_STATUS(p2_warp(&d, NULL, &h, &o), P2_EINVAL);
    T_STATUS(p2_warp(&d, &s, NULL, &o), P2_EINVAL);
    /* sizes */
    d.width = 0;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    d = dst0;
    s.height = 0;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s = src0;
    s.width = SIZE_MAX / 2; /* width x channels x size beyond SIZE_MAX */
    s.channels = 4;
    s.type = P2_SAMPLE_F32;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s = src0;
    s.width = ((size_t)1 << 30) + 1; /* beyond the largest side */
    s.stride = SIZE_MAX / 4;
    s.height = 1;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s = src0;
    s.stride = 9; /* shorter than a row */
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s = src0;
    s.height = SIZE_MAX / 8; /* (height - 1) stride beyond SIZE_MAX */
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s = src0;
    s.data = NULL;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s = src0;
    s.type = 0;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s.type = 6;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s = src0;
    s.channels = 0;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s.channels = 5;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s = src0;
    s.type = P2_SAMPLE_U16; /* a stride or data not a whole number of samples */
    s.width = 4;
    s.stride = 9;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s.stride = 10;
    s.data = sbuf + 1 - (uintptr_t)sbuf % 2; /* an odd address */
    s.height = 7;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    s.data = sbuf + ((uintptr_t)sbuf % 2);
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL); /* type differs from dst's */
    s = src0;
    s.channels = 2;
    s.width = 5;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL); /* channels differ */
    /* overlapping buffers */
    s = src0;
    s.data = dbuf + 20;
    s.height = 4;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    T_STATUS(p2_warp(&d, &d, &h, &o), P2_EINVAL);
    s = src0;
    /* options */
    o.size = sizeof o - 1;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o = t_opts(4, 0, 0);
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o = t_opts(-1, 0, 0);
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o = t_opts(0, 6, 0);
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o = t_opts(0, -1, 0);
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o = t_opts(0, 0, 0);
    o.flags = 2;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o.flags = 0;
    o.tol = -1e-9;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o.tol = NAN;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o.tol = 0;
    o.row_begin = 5;
    o.row_end = 4;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o.row_begin = 0;
    o.row_end = 8;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_EINVAL);
    o.row_end = 0;
    o.fill[2] = NAN;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_ENONFINITE);
    o.fill[2] = INFINITY;
    T_STATUS(p2_warp(&d, &s, &h, &o), P2_ENONFINITE);
    o.fill[2] = 0;
    /* a fill beyond the range of f32 (u8 saturates it, as its pixels) */
    {
        float fs[8 * 10] = {0}, fd[7 * 9];
        memset(fd, 0, sizeof fd);
        const p2_image sf = {10, 8, 40, 1, P2_SAMPLE_F32, fs}, df = {9, 7, 36, 1, P2_SAMPLE_F32, fd};
        o.fill[0] = 1e39;
        T_STATUS(p2_warp(&df, &sf, &h, &o), P2_ERANGE);
        o.fill[0] = -1e39;
        T_STATUS(p2_warp(&df, &sf, &h, &o), P2_ERANGE);
        for (int k = 0; k < 7 * 9; k++)
            CU_ASSERT_FATAL(fd[k] == 0.0f);
        o.fill[0] = FLT_MAX;
        T_STATUS(p2_warp(&df, &sf, &h, &o), P2_OK);
        o.fill[0] = 1e300; /* u8 */
        T_STATUS(p2_warp(&d, &s, &h, &o), P2_OK);
        memcpy(dbuf, copy, sizeof dbuf);
        o.fill[0] = 0;
    }
    /* H */
    for (int k = 0; k < 9; k++) {
        p2_mat3 bad = h;
        (&bad.m[0][0])[k] = k % 2 ? INFINITY : NAN;
        T_STATUS(p2_warp(&d, &s, &bad, &o), P2_ENONFINITE);
    }
    T_STATUS(p2_warp(&d, &s, &sing, &o), P2_EDEGENERATE);
    const p2_mat3 zero = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    T_STATUS(p2_warp(&d, &s, &zero, &o), P2_EDEGENERATE);
    o.flags = P2_WARP_INVERSE;
    T_STATUS(p2_warp(&d, &s, &sing, &o), P2_EDEGENERATE);
    T_STATUS(p2_warp(&d, &s, &zero, &o), P2_EDEGENERATE);
    CU_ASSERT(memcmp(dbuf, copy, sizeof dbuf) == 0);
    /* and the good call does write; NULL options are the defaults */
    T_STATUS(p2_warp(&d, &s, &h, NULL), P2_OK);
    CU_ASSERT(memcmp(dbuf, copy, sizeof dbuf) != 0);
}

/* the box of a translation; the vanishing line across the picture; -H */
static void test_bounds(void)
{
    const p2_mat3 t = {{{2, 0, 5}, {0, 2, -3}, {0, 0, 1}}};
    double box[4] = {9, 9, 9, 9}, copy[4];
    CU_ASSERT_EQUAL_FATAL(p2_warp_bounds(box, &t, 10, 20), P2_OK);
    const double want[4] = {4, -4, 24, 36};
    for (int i = 0; i < 4; i++)
        CU_ASSERT_DOUBLE_EQUAL(box[i], want[i], 1e-13 * 36);
    /* any positive multiple, at any scale */
    p2_mat3 k = t;
    for (int i = 0; i < 9; i++)
        (&k.m[0][0])[i] *= 1e-300;
    double b2[4];
    CU_ASSERT_EQUAL_FATAL(p2_warp_bounds(b2, &k, 10, 20), P2_OK);
    for (int i = 0; i < 4; i++)
        CU_ASSERT_DOUBLE_EQUAL(b2[i], box[i], 1e-13 * 36);
    memcpy(copy, box, sizeof box);
    /* w = 1 - x/5 vanishes inside a 10-wide picture */
    const p2_mat3 cross = {{{1, 0, 0}, {0, 1, 0}, {-0.2, 0, 1}}};
    T_STATUS(p2_warp_bounds(box, &cross, 10, 20), P2_EIDEAL);
    for (int i = 0; i < 9; i++)
        (&k.m[0][0])[i] = -(&t.m[0][0])[i];
    T_STATUS(p2_warp_bounds(box, &k, 10, 20), P2_EIDEAL);
    const p2_mat3 zero = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    T_STATUS(p2_warp_bounds(box, &zero, 10, 20), P2_EIDEAL);
    /* so near the vanishing line that the box overflows */
    const p2_mat3 near = {{{1e300, 0, 0}, {0, 1, 0}, {0, 0, 1e-300}}};
    T_STATUS(p2_warp_bounds(box, &near, 10, 20), P2_EIDEAL);
    T_STATUS(p2_warp_bounds(NULL, &t, 10, 20), P2_EINVAL);
    T_STATUS(p2_warp_bounds(box, NULL, 10, 20), P2_EINVAL);
    T_STATUS(p2_warp_bounds(box, &t, 0, 20), P2_EINVAL);
    T_STATUS(p2_warp_bounds(box, &t, 10, -1), P2_EINVAL);
    T_STATUS(p2_warp_bounds(box, &t, NAN, 20), P2_ENONFINITE);
    T_STATUS(p2_warp_bounds(box, &t, 10, INFINITY), P2_ENONFINITE);
    k = t;
    k.m[1][1] = NAN;
    T_STATUS(p2_warp_bounds(box, &k, 10, 20), P2_ENONFINITE);
    CU_ASSERT(memcmp(box, copy, sizeof box) == 0);
}

/* the fitted H puts the picture in the output, touching two of its sides */
static void test_fit(void)
{
    p2_mat3 f, copy;
    double box[4];
    CU_ASSERT_EQUAL_FATAL(p2_warp_fit(&f, &h_persp, 200, 150, 640, 480), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_warp_bounds(box, &f, 200, 150), P2_OK);
    CU_ASSERT(box[0] >= -0.5 - 1e-9 && box[1] >= -0.5 - 1e-9);
    CU_ASSERT(box[2] <= 639.5 + 1e-9 && box[3] <= 479.5 + 1e-9);
    CU_ASSERT(fabs(box[0] + 0.5) < 1e-9 || fabs(box[1] + 0.5) < 1e-9);
    CU_ASSERT(fabs(box[0] + box[2] - 639) < 1e-9 && fabs(box[1] + box[3] - 479) < 1e-9);
    CU_ASSERT(f.m[2][0] * 100 + f.m[2][1] * 75 + f.m[2][2] > 0);
    copy = f;
    const p2_mat3 flat = {{{1, 0, 0}, {0, 0, 0}, {0, 0, 1}}};
    T_STATUS(p2_warp_fit(&f, &flat, 200, 150, 640, 480), P2_EDEGENERATE);
    const p2_mat3 cross = {{{1, 0, 0}, {0, 1, 0}, {-0.02, 0, 1}}};
    T_STATUS(p2_warp_fit(&f, &cross, 200, 150, 640, 480), P2_EIDEAL);
    T_STATUS(p2_warp_fit(NULL, &h_persp, 200, 150, 640, 480), P2_EINVAL);
    T_STATUS(p2_warp_fit(&f, NULL, 200, 150, 640, 480), P2_EINVAL);
    T_STATUS(p2_warp_fit(&f, &h_persp, 200, 150, 0, 480), P2_EINVAL);
    T_STATUS(p2_warp_fit(&f, &h_persp, 200, 150, 640, NAN), P2_ENONFINITE);
    p2_mat3 bad = h_persp;
    bad.m[0][2] = INFINITY;
    T_STATUS(p2_warp_fit(&f, &bad, 200, 150, 640, 480), P2_ENONFINITE);
    T_UNTOUCHED(&f, &copy);
}

static CU_TestInfo tests[] = {
    {"identity is bit-exact for every type and channel count", test_identity_exact},
    {"an integer translation is exact", test_translation_exact},
    {"translations by 19, 23, 27 px are exact under every border", test_translation_shifts},
    {"a translation of 5e4 or 1e8 px is not singular", test_long_translation},
    {"replicate, reflect, reflect101, wrap against the reference", test_border_reference},
    {"pictures of 1 to 24 pixels wide", test_tiny_pictures},
    {"a perspective H against a double reference", test_accuracy},
    {"bicubic there and back: PSNR >= 40 dB", test_psnr_round_trip},
    {"the horizon and -H give border pixels only", test_horizon},
    {"kH gives the picture of H", test_scale_of_h},
    {"row ranges compose", test_row_range},
    {"replicate, transparent and constant borders", test_borders},
    {"every bad input and its code", test_bad_input},
    {"p2_warp_bounds: boxes, the vanishing line, -H", test_bounds},
    {"p2_warp_fit: the picture in the output size", test_fit},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_warp = {"warp", NULL, NULL, NULL, NULL, tests};
