/*
 * warp_pixel.h — the per-pixel template of p2_warp's samplers (warp_sample.c,
 * the scalar instances; warp_sample_avx2.c, the vector ones, whose lanes
 * outside the interior come back here).  Private.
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
    return type == P2_SAMPLE_U8 ? 1 : type == P2_SAMPLE_U16 ? 2 : 4;
}

P2_INLINE float load(const unsigned char *p, int type, int k)
{
    if (type == P2_SAMPLE_U8)
        return (float)p[k];
    if (type == P2_SAMPLE_U16) {
        uint16_t s;
        memcpy(&s, p + 2 * k, 2);
        return (float)s;
    }
    float f;
    memcpy(&f, p + 4 * k, 4);
    return f;
}

P2_INLINE void store(unsigned char *p, int type, int k, float v)
{
    if (type == P2_SAMPLE_F32) {
        memcpy(p + 4 * k, &v, 4);
        return;
    }
    float top = type == P2_SAMPLE_U8 ? 255.0f : 65535.0f;
    v = v > 0.0f ? v : 0.0f; /* NaN too */
    v = v < top ? v : top;
    unsigned r = (unsigned)(v + 0.5f);
    if (type == P2_SAMPLE_U8) {
        p[k] = (unsigned char)r;
    } else {
        uint16_t s = (uint16_t)r;
        memcpy(p + 2 * k, &s, 2);
    }
}

/* sum_j wy_j (sum_i wx_i p_ji): the row sums first (the separable order:
 * across each tap row, then down), each sum left to right */
P2_INLINE float cubic_row(const float p[4], const float wx[4])
{
    return ((wx[0] * p[0] + wx[1] * p[1]) + wx[2] * p[2]) + wx[3] * p[3];
}

P2_INLINE float cubic_combine(float p[4][4], const float wx[4], const float wy[4])
{
    float v = wy[0] * cubic_row(p[0], wx);
    v = v + wy[1] * cubic_row(p[1], wx);
    v = v + wy[2] * cubic_row(p[2], wx);
    return v + wy[3] * cubic_row(p[3], wx);
}

/* The value of channel c from the K x K taps v[j][i][c]. */
P2_INLINE float combine(float v[4][4][4], int K, int c, float fx, float fy,
                               const float wx[4], const float wy[4])
{
    if (K == 1)
        return v[0][0][c];
    if (K == 2) {
        float t = v[0][0][c] + (v[0][1][c] - v[0][0][c]) * fx;
        float b = v[1][0][c] + (v[1][1][c] - v[1][0][c]) * fx;
        return t + (b - t) * fy;
    }
    float tap[4][4];
    for (int b = 0; b < 4; b++)
        for (int a = 0; a < 4; a++)
            tap[b][a] = v[b][a][c];
    return cubic_combine(tap, wx, wy);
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
                                     const unsigned char *q, float fx, float fy,
                                     int type, int C)
{
    for (int c = 0; c < C; c++) {
        float a = load(p, type, c), b = load(p, type, C + c);
        float d = load(q, type, c), e = load(q, type, C + c);
        float t = a + (b - a) * fx, u = d + (e - d) * fx;
        store(o, type, c, t + (u - t) * fy);
    }
}

/* bicubic, p the first tap of the first of 4 rows: cubic_combine on the
 * taps as they are read */
P2_INLINE void bicubic_pixel(unsigned char *o, const unsigned char *p, size_t stride,
                             const p2__warp_taps *t, int i, int type, int C)
{
    float wx[4], wy[4];
    weights_of(wx, wy, t, i);
    for (int c = 0; c < C; c++) {
        float tap[4][4];
        for (int r = 0; r < 4; r++)
            for (int a = 0; a < 4; a++)
                tap[r][a] = load(p + (size_t)r * stride, type, a * C + c);
        store(o, type, c, cubic_combine(tap, wx, wy));
    }
}

/* What every pixel of a sampler's chunk shares. */
typedef struct frame {
    uint32_t xspan, yspan;   /* interior: 0 <= ix - lo <= xspan, same for y */
    int fits;                /* the source has room for K x K taps at all */
    int constant;            /* the border is P2_BORDER_CONSTANT */
    unsigned char fill[16];  /* its pixel, in the sample type */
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



/* The vector sampler (warp_sample_avx2.c) for a sample type, channel count
 * and interpolation, or NULL where there is none or the CPU lacks AVX2. */
p2__warp_sampler p2__warp_sampler_avx2(int type, int channels, int interp);

#endif /* P2_WARP_PIXEL_H */
