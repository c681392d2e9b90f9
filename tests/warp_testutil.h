/* warp_testutil.h — images for the warp and rectification suites: owned
 * buffers, a smooth test pattern, and a double-precision reference of the
 * interpolations of p2_warp(3). */
#ifndef P2_WARP_TESTUTIL_H
#define P2_WARP_TESTUTIL_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

#define T_PI 3.14159265358979323846

static inline size_t t_sample_bytes(int type)
{
    switch (type) {
    case P2_SAMPLE_U8: return 1;
    case P2_SAMPLE_U16: case P2_SAMPLE_S16: return 2;
    case P2_SAMPLE_F32: return 4;
    default: return 8;
    }
}

/* the range of a type's samples: [t_low, t_low + t_top] (1 for the floats) */
static inline double t_top(int type)
{
    return type == P2_SAMPLE_U8 ? 255 : type == P2_SAMPLE_U16 || type == P2_SAMPLE_S16 ? 65535 : 1;
}

static inline double t_low(int type)
{
    return type == P2_SAMPLE_S16 ? -32768 : 0;
}

/* a zeroed image with pad extra bytes at the end of each row */
static inline p2_image t_image(size_t w, size_t h, int c, int type, size_t pad)
{
    p2_image im;
    im.width = w;
    im.height = h;
    im.channels = c;
    im.type = type;
    im.stride = w * (size_t)c * t_sample_bytes(type) + pad;
    im.data = calloc(h, im.stride);
    return im;
}

static inline double t_get(const p2_image *im, size_t x, size_t y, int c)
{
    const unsigned char *p = (const unsigned char *)im->data + y * im->stride
                           + (x * (size_t)im->channels + (size_t)c) * t_sample_bytes(im->type);
    if (im->type == P2_SAMPLE_U8)
        return *p;
    if (im->type == P2_SAMPLE_U16) {
        unsigned short s;
        memcpy(&s, p, 2);
        return s;
    }
    if (im->type == P2_SAMPLE_S16) {
        short s;
        memcpy(&s, p, 2);
        return s;
    }
    if (im->type == P2_SAMPLE_F64) {
        double d;
        memcpy(&d, p, 8);
        return d;
    }
    float f;
    memcpy(&f, p, 4);
    return f;
}

static inline void t_set(p2_image *im, size_t x, size_t y, int c, double v)
{
    unsigned char *p = (unsigned char *)im->data + y * im->stride
                     + (x * (size_t)im->channels + (size_t)c) * t_sample_bytes(im->type);
    if (im->type == P2_SAMPLE_U8) {
        *p = (unsigned char)lround(v);
    } else if (im->type == P2_SAMPLE_U16) {
        unsigned short s = (unsigned short)lround(v);
        memcpy(p, &s, 2);
    } else if (im->type == P2_SAMPLE_S16) {
        short s = (short)lround(v);
        memcpy(p, &s, 2);
    } else if (im->type == P2_SAMPLE_F64) {
        memcpy(p, &v, 8);
    } else {
        float f = (float)v;
        memcpy(p, &f, 4);
    }
}

/* a sum of low-frequency sinusoids in [0, 1], channel c shifted in phase */
static inline double t_smooth(double x, double y, int c)
{
    return 0.5 + 0.25 * sin(2 * T_PI * x / 37.0 + c) * cos(2 * T_PI * y / 53.0)
               + 0.2 * sin(2 * T_PI * (x + 0.7 * y) / 71.0 + 0.5 * c);
}

/* the pattern in sample units (t_low + [0, t_top]); noise > 0 adds
 * seeded values so that every sample differs (for the exactness tests) */
static inline void t_fill_smooth(p2_image *im, t_rng *noise)
{
    double top = t_top(im->type), low = t_low(im->type);
    for (size_t y = 0; y < im->height; y++)
        for (size_t x = 0; x < im->width; x++)
            for (int c = 0; c < im->channels; c++) {
                double v = t_smooth((double)x, (double)y, c);
                if (noise)
                    v = 0.8 * v + 0.2 * t_uniform(noise, 0, 1);
                t_set(im, x, y, c, low + v * top);
            }
}

/* the cubic convolution kernel of a = -0.75 at distance d */
static inline double t_cubic(double d)
{
    const double a = -0.75;
    d = fabs(d);
    if (d <= 1)
        return ((a + 2) * d - (a + 3)) * d * d + 1;
    if (d < 2)
        return ((a * d - 5 * a) * d + 8 * a) * d - 4 * a;
    return 0;
}

/* the source index of tap i on a side of n under a border that reads the
 * source everywhere (replicate, reflect, reflect101, wrap), unfolded a
 * period at a time as the borders' pictures in p2_warp(3) draw them */
static inline long t_border_index(long i, long n, int border)
{
    long period = border == P2_BORDER_WRAP ? n : border == P2_BORDER_REFLECT ? 2 * n
                : border == P2_BORDER_REFLECT101 && n > 1 ? 2 * n - 2 : 0;
    if (period > 0 && (i < -period || i >= 2 * period)) /* whole periods first */
        i = i % period + (i < 0 ? period : 0);
    while (i < 0 || i >= n) {
        if (border == P2_BORDER_WRAP)
            i = i < 0 ? i + n : i - n;
        else if (border == P2_BORDER_REFLECT)
            i = i < 0 ? -1 - i : 2 * n - 1 - i;
        else if (border == P2_BORDER_REFLECT101)
            i = n == 1 ? 0 : i < 0 ? -i : 2 * n - 2 - i;
        else
            i = i < 0 ? 0 : n - 1;
    }
    return i;
}

/* t_interp's taps read through a border (t_border_index) */
static inline double t_interp_border(const p2_image *im, double u, double v, int c, int interp,
                                     int border)
{
    long w = (long)im->width, h = (long)im->height;
    if (interp == P2_INTERP_NEAREST)
        return t_get(im, (size_t)t_border_index((long)floor(u + 0.5), w, border),
                     (size_t)t_border_index((long)floor(v + 0.5), h, border), c);
    double fu = floor(u), fv = floor(v), s = 0;
    int k = interp == P2_INTERP_BICUBIC ? 2 : 1;
    for (int j = 1 - k; j <= k; j++)
        for (int i = 1 - k; i <= k; i++) {
            double wx = k == 1 ? 1 - fabs(u - fu - i) : t_cubic(u - fu - i);
            double wy = k == 1 ? 1 - fabs(v - fv - j) : t_cubic(v - fv - j);
            s += wx * wy * t_get(im, (size_t)t_border_index((long)fu + i, w, border),
                                 (size_t)t_border_index((long)fv + j, h, border), c);
        }
    return s;
}

/* the interpolation of channel c at (u, v) in double precision, for a
 * point whose taps are all inside; interp an enum p2_interp */
static inline double t_interp(const p2_image *im, double u, double v, int c, int interp)
{
    /* taps inside: any border reads them as they are */
    return t_interp_border(im, u, v, c, interp, P2_BORDER_REPLICATE);
}

/* the preimage (u, v) of destination pixel (x, y) under g = H^-1, and its w */
static inline double t_preimage(double *u, double *v, const p2_mat3 *g, double x, double y)
{
    double X = g->m[0][0] * x + g->m[0][1] * y + g->m[0][2];
    double Y = g->m[1][0] * x + g->m[1][1] * y + g->m[1][2];
    double W = g->m[2][0] * x + g->m[2][1] * y + g->m[2][2];
    *u = X / W;
    *v = Y / W;
    return W;
}

#endif
