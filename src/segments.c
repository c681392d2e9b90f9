/*
 * segments.c — p2_line_segments: the line segments of a grey image by the
 * LSD method (Grompone von Gioi, Jakubowicz, Morel, Randall, "LSD: a Line
 * Segment Detector", Image Processing On Line 2 (2012) 35–55), written
 * from the paper:
 *
 *   1. the image, read as grey levels of 0..255, is resampled by the scale
 *      s (0.8) after a Gaussian of standard deviation 0.6 / s (LSD §2.1);
 *   2. the gradient by the 2 x 2 differences, the level-line field, and
 *      the points whose |g| is below q / sin(tau) left out (LSD §2.2, §2.3);
 *   3. the points in decreasing |g|, by 1024 bins (pseudo-ordering, LSD §2.3),
 *      each unused one the seed of a region (segments_region.c);
 *   4. a region's rectangle kept when its NFA is at most 10^-log_eps
 *      (segments_nfa.c), its points then used.
 *
 * Pixel (x, y) of the image is centred on the point (x, y) (p2_image);
 * the resampled image's pixel i is centred on (i + 1/2) / s - 1/2, and
 * the gradient grid point (x, y) on the resampled image's (x + 1/2,
 * y + 1/2).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "segments.h"

/* the loops over a row written to be vectorised (the resampling's
 * vertical pass, the field): GCC's -O2 cost model vectorises only loops
 * of known trip count, these are vectorised whatever their length */
#if defined(__GNUC__) && !defined(__clang__)
#  define ROW_LOOP __attribute__((optimize("vect-cost-model=dynamic")))
#else
#  define ROW_LOOP
#endif

#define DEFAULT_SCALE 0.8
#define SIGMA_SCALE 0.6
/* the Gaussian is cut where it is below 10^-3 of its peak */
#define GAUSS_PREC 3.0
/* the largest side, in pixels, and grid points per image (uint32 indices) */
#define MAX_SIDE ((size_t)1 << 24)
#define MAX_POINTS ((size_t)UINT32_MAX)
/* the smallest scale: a Gaussian of 154 pixels, 1144 taps */
#define MIN_SCALE (1.0 / 256.0)
/* the largest grey level of an f32 sample (times 255): 2^48, so that the
 * gradient's square stays far inside a float */
#define MAX_GREY 0x1p48f

/* ---- the options and the workspace --------------------------------- */

typedef struct plan {
    size_t w, h;          /* the image */
    size_t sw, sh;        /* the resampled image */
    double s, sigma, log_eps;
    int taps;             /* per output sample of the resampling, 0 at s = 1 */
    size_t max_seg;       /* room for segments: every region has >= 2 points */
    /* offsets of the workspace's arrays, in bytes */
    size_t o_seg, o_wx, o_wy, o_ix, o_iy, o_row, o_tmp, o_img, o_norm, o_dir, o_order,
        o_rx, o_ry, o_used, need;
} plan;

static size_t up(size_t *at, size_t bytes, size_t *ok)
{
    size_t here = (*at + 31) & ~(size_t)31;
    if (bytes > SIZE_MAX - here - 32)
        *ok = 0;
    *at = here + bytes;
    return here;
}

static int plan_of(plan *pl, size_t width, size_t height, const p2_segments_options *opt)
{
    pl->s = DEFAULT_SCALE;
    pl->log_eps = 0.0;
    if (opt) {
        P2_REQUIRE(opt->size >= sizeof(p2_segments_options));
        P2_REQUIRE(opt->scale == 0.0 || (opt->scale >= MIN_SCALE && opt->scale <= 1.0));
        P2_REQUIRE(isfinite(opt->log_eps));
        if (opt->scale > 0.0)
            pl->s = opt->scale;
        pl->log_eps = opt->log_eps;
    }
    P2_REQUIRE(width >= 1 && height >= 1 && width <= MAX_SIDE && height <= MAX_SIDE);
    pl->w = width, pl->h = height;
    if (pl->s == 1.0) {
        pl->sw = width, pl->sh = height, pl->taps = 0, pl->sigma = 0.0;
    } else {
        pl->sw = (size_t)fmax(ceil((double)width * pl->s - 1e-9), 1.0);
        pl->sh = (size_t)fmax(ceil((double)height * pl->s - 1e-9), 1.0);
        pl->sigma = SIGMA_SCALE / pl->s;
        int half = (int)ceil(pl->sigma * sqrt(2.0 * GAUSS_PREC * log(10.0)));
        pl->taps = 2 * half + 2;
    }
    P2_REQUIRE(pl->sw <= MAX_POINTS / pl->sh);
    size_t np = pl->sw * pl->sh, t = (size_t)pl->taps, at = 0, ok = np <= SIZE_MAX / 64;
    pl->max_seg = np / 2;
    pl->o_seg = up(&at, pl->max_seg * 6 * sizeof(double), &ok);
    pl->o_wx = up(&at, pl->sw * t * sizeof(float), &ok);
    pl->o_wy = up(&at, pl->sh * t * sizeof(float), &ok);
    pl->o_ix = up(&at, pl->sw * t * sizeof(uint32_t), &ok);
    pl->o_iy = up(&at, pl->sh * t * sizeof(uint32_t), &ok);
    pl->o_row = up(&at, width * sizeof(float), &ok);
    /* the arrays of one step share the room of the dead ones of another:
     * the horizontal pass (tmp, read only to make img) in that of norm
     * and dir (made from img), the order (made from norm) in img's */
    size_t tmp = t ? pl->sw * height * sizeof(float) : 0, field = 3 * np * sizeof(float);
    if (t && tmp / sizeof(float) / height != pl->sw)
        ok = 0;
    pl->o_img = up(&at, np * sizeof(float), &ok);
    pl->o_order = pl->o_img;
    pl->o_norm = up(&at, tmp > field ? tmp : field, &ok);
    pl->o_dir = pl->o_norm + np * sizeof(float);
    pl->o_tmp = pl->o_norm;
    pl->o_rx = up(&at, np * sizeof(int32_t), &ok);
    pl->o_ry = up(&at, np * sizeof(int32_t), &ok);
    pl->o_used = up(&at, np + pl->sw + 1, &ok);   /* a row and a point before */
    pl->need = at + 32;   /* the base realigned to 32 bytes */
    return ok ? P2_OK : P2_EINVAL;
}

P2_API int p2_line_segments_work_size(size_t *bytes, size_t width, size_t height,
                                      const p2_segments_options *opt)
{
    P2_REQUIRE(bytes);
    plan pl;
    int rc = plan_of(&pl, width, height, opt);
    if (rc != P2_OK)
        return rc;
    *bytes = pl.need;
    return P2_OK;
}

/* ---- reading the image ---------------------------------------------- */

static size_t sample_bytes(int type)
{
    return type == P2_SAMPLE_U16 ? 2 : type == P2_SAMPLE_F32 ? 4 : 1;
}

/* a valid one-channel descriptor: data, a known type, a stride of at
 * least a row and a whole number of samples, aligned data */
static int image_ok(const p2_image *im)
{
    if (!im->data || im->type < P2_SAMPLE_U8 || im->type > P2_SAMPLE_F32 || im->channels != 1)
        return 0;
    size_t s = sample_bytes(im->type);
    if (im->width == 0 || im->height == 0 || im->width > MAX_SIDE || im->height > MAX_SIDE)
        return 0;
    return im->stride >= im->width * s && im->stride % s == 0 && (uintptr_t)im->data % s == 0;
}

/* row y as grey levels of 0..255: u8 as is, u16 divided by 257 (exact
 * for u8 * 257), f32 by 255 (f32 grey is 0..1); 0 when a float sample is
 * NaN, infinite or beyond MAX_GREY / 255 */
static int read_row(float *out, const p2_image *im, size_t y)
{
    const char *row = (const char *)im->data + y * im->stride;
    size_t w = im->width;
    if (im->type == P2_SAMPLE_U8) {
        const unsigned char *p = (const unsigned char *)row;
        for (size_t x = 0; x < w; x++)
            out[x] = (float)p[x];
    } else if (im->type == P2_SAMPLE_U16) {
        const unsigned short *p = (const unsigned short *)(const void *)row;
        for (size_t x = 0; x < w; x++)
            out[x] = (float)p[x] / 257.0f;
    } else {
        const float *p = (const float *)(const void *)row;
        int bad = 0;
        for (size_t x = 0; x < w; x++) {
            out[x] = p[x] * 255.0f;
            bad |= !(fabsf(out[x]) <= MAX_GREY);   /* NaN too */
        }
        if (bad)
            return 0;
    }
    return 1;
}

/* ---- Gaussian resampling (LSD §2.1) --------------------------------- */

/* the taps of output sample i of n, scale s: the source samples j near
 * c = (i + 1/2) / s - 1/2, weights exp(-(j - c)^2 / (2 sigma^2)) summing
 * to 1, indices reflected at the ends (j -> -1 - j, j -> 2 m - 1 - j);
 * stored by output sample (tap k of sample i at i t + k), or by_tap (at
 * k n + i) */
static void kernel(float *wt, uint32_t *ix, size_t n, size_t m, const plan *pl, int by_tap)
{
    int t = pl->taps, half = t / 2 - 1;
    for (size_t i = 0; i < n; i++) {
        double c = ((double)i + 0.5) / pl->s - 0.5, sum = 0.0, a = 0.5 / (pl->sigma * pl->sigma);
        long j0 = (long)floor(c) - half;
        for (int k = 0; k < t; k++) {
            double d = (double)(j0 + k) - c;
            sum += exp(-a * d * d);
        }
        for (int k = 0; k < t; k++) {
            long j = j0 + k;
            double d = (double)j - c;
            while (j < 0 || j >= (long)m)   /* reflections: an image of a few pixels */
                j = j < 0 ? -1 - j : 2 * (long)m - 1 - j;
            size_t at = by_tap ? (size_t)k * n + i : i * (size_t)t + (size_t)k;
            wt[at] = (float)(exp(-a * d * d) / sum);
            ix[at] = (uint32_t)j;
        }
    }
}

/* one row of the horizontal pass: out[x] = sum_k w_k(x) row[j_k(x)], the
 * taps by_tap so that each step over x is a gather (the terms of every
 * out[x] still added in the order of k) */
P2_CLONES ROW_LOOP static void horizontal(float *restrict out, const float *restrict row,
                                          const float *restrict w, const uint32_t *restrict j,
                                          size_t t, size_t sw)
{
    for (size_t x = 0; x < sw; x++)
        out[x] = w[x] * row[j[x]];
    for (size_t k = 1; k < t; k++) {
        const float *restrict wk = w + k * sw;
        const uint32_t *restrict jk = j + k * sw;
        for (size_t x = 0; x < sw; x++)
            out[x] += wk[x] * row[jk[x]];
    }
}

/* one output row of the vertical pass: out = sum_k w[k] tmp row j[k],
 * the terms added in the order of k (every clone gives the same bits) */
P2_CLONES ROW_LOOP static void vertical(float *restrict out, const float *restrict tmp, const float *w,
                               const uint32_t *j, size_t t, size_t sw)
{
    const float *r0 = tmp + (size_t)j[0] * sw;
    for (size_t x = 0; x < sw; x++)
        out[x] = w[0] * r0[x];
    for (size_t k = 1; k < t; k++) {
        const float *restrict rk = tmp + (size_t)j[k] * sw;
        const float wk = w[k];
        for (size_t x = 0; x < sw; x++)
            out[x] += wk * rk[x];
    }
}

/* the image into img (sw x sh grey levels); 0 on a non-finite sample */
static int resample(const plan *pl, const p2_image *im, char *base)
{
    float *img = (float *)(void *)(base + pl->o_img);
    float *row = (float *)(void *)(base + pl->o_row);
    if (pl->taps == 0) {
        for (size_t y = 0; y < pl->h; y++)
            if (!read_row(img + y * pl->w, im, y))
                return 0;
        return 1;
    }
    const size_t t = (size_t)pl->taps, sw = pl->sw;
    float *wx = (float *)(void *)(base + pl->o_wx), *wy = (float *)(void *)(base + pl->o_wy);
    uint32_t *ix = (uint32_t *)(void *)(base + pl->o_ix), *iy = (uint32_t *)(void *)(base + pl->o_iy);
    float *tmp = (float *)(void *)(base + pl->o_tmp);
    kernel(wx, ix, sw, pl->w, pl, 1);
    kernel(wy, iy, pl->sh, pl->h, pl, 0);
    for (size_t y = 0; y < pl->h; y++) {
        if (!read_row(row, im, y))
            return 0;
        horizontal(tmp + y * sw, row, wx, ix, t, sw);
    }
    for (size_t y = 0; y < pl->sh; y++)
        vertical(img + y * sw, tmp, wy + y * t, iy + y * t, t, sw);
    return 1;
}

/* ---- the level-line field (LSD §2.2) -------------------------------- */

/* n points of one row of the field from the image rows r0 and r1 (the
 * formulas below), written to be vectorised: no branch */
P2_CLONES ROW_LOOP static void field_row(float *restrict nr, float *restrict dr, unsigned char *restrict ur,
                                const float *restrict r0, const float *restrict r1, size_t n,
                                float rho)
{
    for (size_t x = 0; x < n; x++) {
        float p = r1[x + 1] - r0[x], q = r0[x + 1] - r1[x];
        float gx = 0.5f * (p + q), gy = 0.5f * (p - q);
        float g = sqrtf(gx * gx + gy * gy);
        int ok = g > rho;
        float d = ok ? g : 1.0f;
        nr[x] = g;
        dr[2 * x] = ok ? -gy / d : 0.0f;
        dr[2 * x + 1] = ok ? gx / d : 0.0f;
        ur[x] = (unsigned char)!ok;
    }
}

/* at grid point (x, y), from the pixels a = (x, y), b = (x + 1, y),
 * c = (x, y + 1), d = (x + 1, y + 1):
 *   gx = (b + d - a - c) / 2,  gy = (c + d - a - b) / 2,
 * the level-line vector (-gy, gx) / |g|; a point of |g| <= rho, and the
 * last row and column, undefined (used, zero vector); the largest |g| */
static float field(const plan *pl, char *base)
{
    const size_t w = pl->sw, h = pl->sh;
    const float *img = (const float *)(const void *)(base + pl->o_img);
    float *norm = (float *)(void *)(base + pl->o_norm), *dir = (float *)(void *)(base + pl->o_dir);
    unsigned char *used = (unsigned char *)base + pl->o_used + w + 1;
    memset(used - w - 1, 1, w + 1);
    const float rho = (float)(P2_SEG_Q / sin(P2_SEG_TAU));
    float gmax = 0.0f;
    for (size_t y = 0; y < h; y++) {
        float *nr = norm + y * w, *dr = dir + 2 * y * w;
        unsigned char *ur = used + y * w;
        if (y + 1 == h) {
            memset(nr, 0, w * sizeof *nr);
            memset(dr, 0, 2 * w * sizeof *dr);
            memset(ur, 1, w);
            break;
        }
        const float *r0 = img + y * w, *r1 = r0 + w;
        field_row(nr, dr, ur, r0, r1, w - 1, rho);
        for (size_t x = 0; x + 1 < w; x++)
            gmax = ur[x] == 0 && nr[x] > gmax ? nr[x] : gmax;
        nr[w - 1] = 0.0f, dr[2 * w - 2] = dr[2 * w - 1] = 0.0f, ur[w - 1] = 1;
    }
    return gmax;
}

/* the defined points in decreasing |g| by P2_SEG_BINS bins of
 * [0, gmax] (a counting sort, stable: row order within a bin) */
static size_t order(const plan *pl, char *base, float gmax)
{
    const size_t np = pl->sw * pl->sh;
    const float *norm = (const float *)(const void *)(base + pl->o_norm);
    const unsigned char *used = (const unsigned char *)base + pl->o_used + pl->sw + 1;
    uint32_t *ord = (uint32_t *)(void *)(base + pl->o_order);
    size_t count[P2_SEG_BINS + 1] = {0};
    const float k = gmax > 0.0f ? (float)P2_SEG_BINS / gmax : 0.0f;
    for (size_t i = 0; i < np; i++) {
        if (used[i])
            continue;
        int b = (int)(norm[i] * k);
        b = b >= P2_SEG_BINS ? P2_SEG_BINS - 1 : b;
        count[P2_SEG_BINS - 1 - b]++;
    }
    size_t total = 0;
    for (int b = 0; b < P2_SEG_BINS; b++) {
        size_t c = count[b];
        count[b] = total;
        total += c;
    }
    for (size_t i = 0; i < np; i++) {
        if (used[i])
            continue;
        int b = (int)(norm[i] * k);
        b = b >= P2_SEG_BINS ? P2_SEG_BINS - 1 : b;
        ord[count[P2_SEG_BINS - 1 - b]++] = (uint32_t)i;
    }
    return total;
}

/* ---- the detector ---------------------------------------------------- */

/* grid point (x, y) back in the image: (x + 1/2 + 1/2) / s - 1/2 */
static double to_image(double v, double s)
{
    return (v + 1.0) / s - 0.5;
}

static size_t detect(const plan *pl, char *base)
{
    p2__field f;
    f.w = pl->sw, f.h = pl->sh;
    f.dir = (const float *)(const void *)(base + pl->o_dir);
    f.norm = (const float *)(const void *)(base + pl->o_norm);
    f.used = (unsigned char *)base + pl->o_used + pl->sw + 1;
    f.rx = (int32_t *)(void *)(base + pl->o_rx);
    f.ry = (int32_t *)(void *)(base + pl->o_ry);
    f.log_nt = 2.5 * (log10((double)f.w) + log10((double)f.h)) + log10(11.0);
    /* a region of fewer points cannot be meaningful at p = 1/8 */
    double ms = -f.log_nt / log10(P2_SEG_TAU / P2_PI);
    size_t min_size = ms > 2.0 ? (size_t)ms : 2;
    double *seg = (double *)(void *)(base + pl->o_seg);
    const uint32_t *ord = (const uint32_t *)(const void *)(base + pl->o_order);
    float gmax = field(pl, base);
    size_t n = order(pl, base, gmax), found = 0;
    for (size_t i = 0; i < n; i++) {
        uint32_t q = ord[i];
        if (f.used[q])
            continue;
        p2__rect r;
        double score;
        int32_t x = (int32_t)(q % f.w), y = (int32_t)(q / f.w);
        if (!p2__seg_detect(&f, x, y, min_size, pl->log_eps, &r, &score))
            continue;
        double *o = seg + 6 * found++;
        o[0] = to_image(r.x1, pl->s), o[1] = to_image(r.y1, pl->s);
        o[2] = to_image(r.x2, pl->s), o[3] = to_image(r.y2, pl->s);
        o[4] = r.width / pl->s, o[5] = score;
    }
    return found;
}

P2_API int p2_line_segments(double *segments, size_t *count, size_t capacity,
                            const p2_image *image, const p2_segments_options *opt,
                            void *work, size_t work_size)
{
    P2_REQUIRE(count && image && (segments || capacity == 0));
    P2_REQUIRE(image_ok(image));
    plan pl;
    int rc = plan_of(&pl, image->width, image->height, opt);
    if (rc != P2_OK)
        return rc;
    P2_REQUIRE(!work || work_size >= pl.need);
    void *buf = work ? work : malloc(pl.need);
    if (!buf)
        return P2_ENOMEM;
    char *base = (char *)(((uintptr_t)buf + 31) & ~(uintptr_t)31);
    size_t n = 0;
    if (!resample(&pl, image, base)) {
        rc = P2_ENONFINITE;
    } else {
        n = detect(&pl, base);
        if (n > capacity) {
            rc = P2_ERANGE;
        } else if (n > 0) {
            memcpy(segments, base + pl.o_seg, n * 6 * sizeof(double));
        }
    }
    if (!work)
        free(buf);
    if (rc == P2_OK || rc == P2_ERANGE)
        *count = n;
    return rc;
}
