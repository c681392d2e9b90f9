/*
 * warp_pixel.h — the per-pixel template of p2_warp's samplers (warp_sample.c,
 * the scalar instances; warp_avx2.c, the vector ones, whose lanes outside
 * the interior come back here): the lane rule the vector kernels cite and
 * the tests compare them with.  Private.
 *
 * A pixel whose taps all lie inside the source (the interior) is read
 * directly; any other pixel goes through the border path, which applies the
 * border rule tap by tap.  Both paths gather the taps into the same array
 * and combine them with the same arithmetic, so a pixel does not change
 * value when it crosses from one path to the other.
 *
 *   nearest:  p(ix, iy), ix = floor(u + 1/2)
 *   bilinear: t = p00 + (p10 - p00) fx, b = p01 + (p11 - p01) fx,
 *             value = t + (b - t) fy
 *   bicubic:  value = sum_j wy_j sum_i wx_i p(ix - 1 + i, iy - 1 + j), with
 *             the cubic convolution weights of a = -0.75 (OpenCV's)
 *
 * All of them are exact at fx = fy = 0: a weight of 1 and weights of 0
 * give back the tap, so the identity and integer translations copy the
 * source bit for bit.  Integer samples are rounded to nearest and
 * saturated.
 */
#ifndef P2_WARP_PIXEL_H
#define P2_WARP_PIXEL_H

#include <string.h>

#include "compiler.h"
#include "warp_internal.h"

/* A border pixel, (ix, iy) its first tap.  Taps outside the source read
 * fill (constant) or the nearest edge pixel (replicate, transparent); a
 * transparent pixel is written only if its preimage lies in the source:
 * the nearest pixel inside (nearest), or the point in the hull
 * [0, w-1] x [0, h-1] of the pixel centres (the others). */
P2_COLD void p2__warp_border_pixel(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t,
                                   int i, int type, int C, int interp);

P2_INLINE size_t sample_size(int type)
{
    static const unsigned char bytes[6] = {0, 1, 2, 4, 8, 2};
    return bytes[type];
}

/* Sample k of p, exact in a double (and, but for f64, in a float). */
P2_INLINE double load(const unsigned char *p, int type, int k)
{
    switch (type) {
    case P2_SAMPLE_U8:
        return (double)p[k];
    case P2_SAMPLE_U16: {
        uint16_t s;
        memcpy(&s, p + 2 * k, 2);
        return (double)s;
    }
    case P2_SAMPLE_S16: {
        int16_t s;
        memcpy(&s, p + 2 * k, 2);
        return (double)s;
    }
    case P2_SAMPLE_F32: {
        float f;
        memcpy(&f, p + 4 * k, 4);
        return (double)f;
    }
    default: {
        double d;
        memcpy(&d, p + 8 * k, 8);
        return d;
    }
    }
}

/* v into sample k of p: f64 as it is; the others through a float (which
 * holds v exactly when the arithmetic was in floats), integers rounded to
 * nearest (halves up) and saturated, NaN to the lowest value */
P2_INLINE void store(unsigned char *p, int type, int k, double v)
{
    if (type == P2_SAMPLE_F64) {
        memcpy(p + 8 * k, &v, 8);
        return;
    }
    float f = (float)v;
    if (type == P2_SAMPLE_F32) {
        memcpy(p + 4 * k, &f, 4);
        return;
    }
    if (type == P2_SAMPLE_S16) {
        f = f > -32768.0f ? f : -32768.0f; /* NaN too */
        f = f < 32767.0f ? f : 32767.0f;
        int16_t s = (int16_t)((int32_t)(f + 32768.5f) - 32768); /* the truncation of a positive */
        memcpy(p + 2 * k, &s, 2);
        return;
    }
    float top = type == P2_SAMPLE_U8 ? 255.0f : 65535.0f;
    f = f > 0.0f ? f : 0.0f; /* NaN too */
    f = f < top ? f : top;
    unsigned r = (unsigned)(f + 0.5f);
    if (type == P2_SAMPLE_U8) {
        p[k] = (unsigned char)r;
    } else {
        uint16_t s = (uint16_t)r;
        memcpy(p + 2 * k, &s, 2);
    }
}

/* The arithmetic, in doubles for f64 (wide) and in floats for the other
 * types (whose taps a float holds exactly), with single-precision
 * fractions and weights:
 *   bilinear: t = p00 + (p10 - p00) fx, b = p01 + (p11 - p01) fx,
 *             value = t + (b - t) fy;
 *   bicubic:  sum_j wy_j (sum_i wx_i p_ji), the row sums first (across each
 *             tap row, then down), each sum left to right. */
P2_INLINE double lerp2(double p00, double p10, double p01, double p11, float fx, float fy,
                       int wide)
{
    if (wide) {
        double t = p00 + (p10 - p00) * fx, b = p01 + (p11 - p01) * fx;
        return t + (b - t) * fy;
    }
    float a = (float)p00, c = (float)p10, d = (float)p01, e = (float)p11;
    float t = a + (c - a) * fx, b = d + (e - d) * fx;
    return t + (b - t) * fy;
}

P2_INLINE double cubic_combine(double p[4][4], const float wx[4], const float wy[4], int wide)
{
    if (wide) {
        double v = 0.0;
        for (int j = 0; j < 4; j++) {
            double h = ((wx[0] * p[j][0] + wx[1] * p[j][1]) + wx[2] * p[j][2]) + wx[3] * p[j][3];
            v = j == 0 ? wy[0] * h : v + wy[j] * h;
        }
        return v;
    }
    float v = 0.0f;
    for (int j = 0; j < 4; j++) {
        const float q[4] = {(float)p[j][0], (float)p[j][1], (float)p[j][2], (float)p[j][3]};
        float h = ((wx[0] * q[0] + wx[1] * q[1]) + wx[2] * q[2]) + wx[3] * q[3];
        v = j == 0 ? wy[0] * h : v + wy[j] * h;
    }
    return v;
}

/* The value of channel c from the K x K taps v[j][i][c]. */
P2_INLINE double combine(double v[4][4][4], int K, int c, float fx, float fy,
                         const float wx[4], const float wy[4], int wide)
{
    if (K == 1)
        return v[0][0][c];
    if (K == 2)
        return lerp2(v[0][0][c], v[0][1][c], v[1][0][c], v[1][1][c], fx, fy, wide);
    double tap[4][4];
    for (int b = 0; b < 4; b++)
        for (int a = 0; a < 4; a++)
            tap[b][a] = v[b][a][c];
    return cubic_combine(tap, wx, wy, wide);
}

P2_INLINE int taps_of(int interp)
{
    return interp == P2_INTERP_BICUBIC ? 4 : interp == P2_INTERP_BILINEAR ? 2 : 1;
}

/* the weights of pixel i of a chunk */
P2_INLINE void weights_of(float wx[4], float wy[4], const p2__warp_taps *t, int i)
{
    for (int k = 0; k < 4; k++) {
        wx[k] = t->wx[k][i];
        wy[k] = t->wy[k][i];
    }
}

/* bilinear, the taps p00 = p[c], p10 = p[C + c], p01 = q[c], p11 = q[C + c] */
P2_INLINE void bilinear_pixel(unsigned char *o, const unsigned char *p,
                              const unsigned char *q, float fx, float fy, int type, int C)
{
    for (int c = 0; c < C; c++)
        store(o, type, c, lerp2(load(p, type, c), load(p, type, C + c), load(q, type, c),
                                load(q, type, C + c), fx, fy, type == P2_SAMPLE_F64));
}

/* bicubic, p the first tap of the first of 4 rows: cubic_combine on the
 * taps as they are read */
P2_INLINE void bicubic_pixel(unsigned char *o, const unsigned char *p, size_t stride,
                             const p2__warp_taps *t, int i, int type, int C)
{
    float wx[4], wy[4];
    weights_of(wx, wy, t, i);
    for (int c = 0; c < C; c++) {
        double tap[4][4];
        for (int r = 0; r < 4; r++)
            for (int a = 0; a < 4; a++)
                tap[r][a] = load(p + (size_t)r * stride, type, a * C + c);
        store(o, type, c, cubic_combine(tap, wx, wy, type == P2_SAMPLE_F64));
    }
}

/* What every pixel of a sampler's chunk shares. */
typedef struct frame {
    uint32_t xspan, yspan;   /* interior: 0 <= ix - lo <= xspan, same for y */
    int fits;                /* the source has room for K x K taps at all */
    int constant;            /* the border is P2_BORDER_CONSTANT */
    unsigned char fill[32];  /* its pixel, in the sample type */
} frame;

P2_INLINE void frame_of(frame *f, const p2__warp_job *j, int type, int C, int K)
{
    f->xspan = j->sw >= K ? (uint32_t)(j->sw - K) : 0;
    f->yspan = j->sh >= K ? (uint32_t)(j->sh - K) : 0;
    f->fits = j->sw >= K && j->sh >= K;
    f->constant = j->border == P2_BORDER_CONSTANT;
    for (int c = 0; c < C; c++)
        store(f->fill, type, c, j->fill[c]);
}

/* pixel i of the chunk into o */
P2_INLINE void one(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t, int i,
                   const frame *f, int type, int C, int interp)
{
    const int K = taps_of(interp), lo = K == 4 ? 1 : 0;
    const size_t px = (size_t)C * sample_size(type), stride = j->src_stride;
    int32_t x0 = t->ix[i] - lo, y0 = t->iy[i] - lo;
    if (!(f->fits && (uint32_t)x0 <= f->xspan && (uint32_t)y0 <= f->yspan)) {
        /* outside (or behind, x0 far below 0): no tap inside */
        if (f->constant && (x0 >= j->sw || y0 >= j->sh || x0 + K <= 0 || y0 + K <= 0))
            memcpy(o, f->fill, px);
        else
            p2__warp_border_pixel(o, j, t, i, type, C, interp);
        return;
    }
    const unsigned char *p = j->src + (size_t)y0 * stride + (size_t)x0 * px;
    if (K == 1) /* a copy: bit for bit, whatever the bits */
        memcpy(o, p, px);
    else if (K == 2)
        bilinear_pixel(o, p, p + stride, t->fx[i], t->fy[i], type, C);
    else
        bicubic_pixel(o, p, stride, t, i, type, C);
}

P2_INLINE void run(void *out, const p2__warp_job *j, const p2__warp_taps *t, int n,
                   int type, int C, int interp)
{
    frame f;
    frame_of(&f, j, type, C, taps_of(interp));
    const size_t px = (size_t)C * sample_size(type);
    unsigned char *o = out;
    for (int i = 0; i < n; i++, o += px)
        one(o, j, t, i, &f, type, C, interp);
}


#endif /* P2_WARP_PIXEL_H */
