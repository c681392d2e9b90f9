/*
 * warp_sample.c — stage 2 of p2_warp: the samplers, one per (sample type,
 * channel count, interpolation), all instances of one inlined template.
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
#include <string.h>

#include "compiler.h"
#include "warp_internal.h"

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

/* sum_i wx_i (sum_j wy_j p_ji): the column sums first, four lanes */
P2_INLINE float cubic_combine(float p[4][4], const float wx[4], const float wy[4])
{
    float col[4];
    for (int i = 0; i < 4; i++)
        col[i] = wy[0] * p[0][i] + wy[1] * p[1][i] + wy[2] * p[2][i] + wy[3] * p[3][i];
    return wx[0] * col[0] + wx[1] * col[1] + wx[2] * col[2] + wx[3] * col[3];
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

/* A border pixel, (ix, iy) its first tap.  Taps outside the source read
 * fill (constant) or the nearest edge pixel (replicate, transparent); a
 * transparent pixel is written only if its preimage lies in the source:
 * the nearest pixel inside (nearest), or the point in the hull
 * [0, w-1] x [0, h-1] of the pixel centres (the others). */
/* the weights of pixel i of a chunk */
P2_INLINE void weights_of(float wx[4], float wy[4], const p2__warp_taps *t, int i)
{
    for (int k = 0; k < 4; k++) {
        wx[k] = t->wx[k][i];
        wy[k] = t->wy[k][i];
    }
}

P2_COLD static void border_pixel(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t,
                              int i, int type, int C, int interp)
{
    const int32_t ix = t->ix[i], iy = t->iy[i];
    const float fx = t->fx[i], fy = t->fy[i];
    const int K = taps_of(interp), lo = K == 4 ? 1 : 0;
    const int32_t sw = j->sw, sh = j->sh;
    if (ix == P2_WARP_BEHIND) {
        if (j->border != P2_BORDER_TRANSPARENT)
            for (int c = 0; c < C; c++)
                store(o, type, c, j->fill[c]);
        return;
    }
    if (j->border == P2_BORDER_TRANSPARENT) {
        int in = K == 1 ? (ix >= 0 && ix < sw && iy >= 0 && iy < sh)
                        : (ix >= 0 && iy >= 0 && (ix < sw - 1 || (ix == sw - 1 && fx == 0.0f))
                           && (iy < sh - 1 || (iy == sh - 1 && fy == 0.0f)));
        if (!in)
            return;
    }
    int32_t x0 = ix - lo, y0 = iy - lo;
    if (j->border == P2_BORDER_CONSTANT
        && (x0 >= sw || y0 >= sh || x0 + K <= 0 || y0 + K <= 0)) {
        for (int c = 0; c < C; c++)
            store(o, type, c, j->fill[c]);
        return;
    }
    const size_t px = (size_t)C * sample_size(type);
    float v[4][4][4];
    for (int b = 0; b < K; b++) {
        int32_t y = y0 + b;
        int yin = y >= 0 && y < sh;
        if (!yin && j->border != P2_BORDER_CONSTANT)
            y = y < 0 ? 0 : sh - 1;
        for (int a = 0; a < K; a++) {
            int32_t x = x0 + a;
            int xin = x >= 0 && x < sw;
            if (!xin && j->border != P2_BORDER_CONSTANT)
                x = x < 0 ? 0 : sw - 1;
            if ((xin && yin) || j->border != P2_BORDER_CONSTANT) {
                const unsigned char *p = j->src + (size_t)y * j->src_stride + (size_t)x * px;
                for (int c = 0; c < C; c++)
                    v[b][a][c] = load(p, type, c);
            } else {
                for (int c = 0; c < C; c++)
                    v[b][a][c] = j->fill[c];
            }
        }
    }
    float wx[4] = {0, 0, 0, 0}, wy[4] = {0, 0, 0, 0};
    if (K == 4)
        weights_of(wx, wy, t, i);
    for (int c = 0; c < C; c++)
        store(o, type, c, combine(v, K, c, fx, fy, wx, wy));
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

/* bicubic, p the first tap of the first of 4 rows */
P2_INLINE void bicubic_pixel(unsigned char *o, const unsigned char *p, size_t stride,
                                    const p2__warp_taps *t, int i, int type, int C)
{
    float wx[4], wy[4];
    weights_of(wx, wy, t, i);
    const unsigned char *r0 = p, *r1 = p + stride, *r2 = r1 + stride, *r3 = r2 + stride;
    for (int c = 0; c < C; c++) {
        /* cubic_combine, unrolled: the column sums, then across */
        float col[4];
        col[0] = wy[0] * load(r0, type, c) + wy[1] * load(r1, type, c)
               + wy[2] * load(r2, type, c) + wy[3] * load(r3, type, c);
        col[1] = wy[0] * load(r0, type, C + c) + wy[1] * load(r1, type, C + c)
               + wy[2] * load(r2, type, C + c) + wy[3] * load(r3, type, C + c);
        col[2] = wy[0] * load(r0, type, 2 * C + c) + wy[1] * load(r1, type, 2 * C + c)
               + wy[2] * load(r2, type, 2 * C + c) + wy[3] * load(r3, type, 2 * C + c);
        col[3] = wy[0] * load(r0, type, 3 * C + c) + wy[1] * load(r1, type, 3 * C + c)
               + wy[2] * load(r2, type, 3 * C + c) + wy[3] * load(r3, type, 3 * C + c);
        store(o, type, c, wx[0] * col[0] + wx[1] * col[1] + wx[2] * col[2] + wx[3] * col[3]);
    }
}

P2_INLINE void run(void *out, const p2__warp_job *j, const p2__warp_taps *t, int n,
                          int type, int C, int interp)
{
    const int K = taps_of(interp), lo = K == 4 ? 1 : 0;
    const size_t px = (size_t)C * sample_size(type), stride = j->src_stride;
    /* interior: 0 <= ix - lo <= w - K (as unsigned, one compare) */
    const uint32_t xspan = j->sw >= K ? (uint32_t)(j->sw - K) : 0;
    const uint32_t yspan = j->sh >= K ? (uint32_t)(j->sh - K) : 0;
    const int fits = j->sw >= K && j->sh >= K;
    /* the constant border's pixel, for the pixels with no tap inside */
    unsigned char fill[16];
    for (int c = 0; c < C; c++)
        store(fill, type, c, j->fill[c]);
    const int constant = j->border == P2_BORDER_CONSTANT;
    unsigned char *o = out;
    for (int i = 0; i < n; i++, o += px) {
        int32_t x0 = t->ix[i] - lo, y0 = t->iy[i] - lo;
        if (!(fits && (uint32_t)x0 <= xspan && (uint32_t)y0 <= yspan)) {
            /* outside (or behind, x0 far below 0): no tap inside */
            if (constant && (x0 >= j->sw || y0 >= j->sh || x0 + K <= 0 || y0 + K <= 0))
                memcpy(o, fill, px);
            else
                border_pixel(o, j, t, i, type, C, interp);
            continue;
        }
        const unsigned char *p = j->src + (size_t)y0 * stride + (size_t)x0 * px;
        if (K == 1) /* a copy: bit for bit, whatever the bits */
            memcpy(o, p, px);
        else if (K == 2)
            bilinear_pixel(o, p, p + stride, t->fx[i], t->fy[i], type, C);
        else
            bicubic_pixel(o, p, stride, t, i, type, C);
    }
}

#define SAMPLER(tn, type, C, in, interp)                                            \
    static void s_##tn##_##C##_##in(void *out, const p2__warp_job *j,               \
                                    const p2__warp_taps *t, int n)                  \
    {                                                                               \
        run(out, j, t, n, type, C, interp);                                         \
    }
#define CHANNELS(tn, type, in, interp) \
    SAMPLER(tn, type, 1, in, interp) SAMPLER(tn, type, 2, in, interp) \
    SAMPLER(tn, type, 3, in, interp) SAMPLER(tn, type, 4, in, interp)
#define INTERPS(tn, type) \
    CHANNELS(tn, type, nearest, P2_INTERP_NEAREST) \
    CHANNELS(tn, type, bilinear, P2_INTERP_BILINEAR) \
    CHANNELS(tn, type, bicubic, P2_INTERP_BICUBIC)

INTERPS(u8, P2_SAMPLE_U8)
INTERPS(u16, P2_SAMPLE_U16)
INTERPS(f32, P2_SAMPLE_F32)

#define ROW(tn, in) {s_##tn##_1_##in, s_##tn##_2_##in, s_##tn##_3_##in, s_##tn##_4_##in}
#define TYPE(tn) {ROW(tn, nearest), ROW(tn, bilinear), ROW(tn, bicubic)}

p2__warp_sampler p2__warp_sampler_for(int type, int channels, int interp)
{
    static const p2__warp_sampler table[3][3][4] = {TYPE(u8), TYPE(u16), TYPE(f32)};
    return table[type - P2_SAMPLE_U8][interp - P2_INTERP_NEAREST][channels - 1];
}
