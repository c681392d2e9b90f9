/*
 * warp_sample.c — stage 2 of p2_warp: the samplers, one per (sample type,
 * channel count, interpolation), all instances of the inlined template of
 * warp_pixel.h, and the border path they share; the vector ones
 * (warp_sample_avx2.c) where the CPU has them.
 */
#include "warp_pixel.h"

P2_COLD void p2__warp_border_pixel(unsigned char *o, const p2__warp_job *j, const p2__warp_taps *t,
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

p2__warp_sampler p2__warp_sampler_for(int type, int channels, int interp,
                                      const p2__warp_job *job, int simd)
{
    /* the vector samplers, when their 32-bit offsets reach every tap */
    if (simd && job->src_stride * (size_t)job->sh < ((size_t)1 << 31) - 16) {
        p2__warp_sampler v = p2__warp_sampler_avx2(type, channels, interp);
        if (v)
            return v;
    }
    static const p2__warp_sampler table[3][3][4] = {TYPE(u8), TYPE(u16), TYPE(f32)};
    return table[type - P2_SAMPLE_U8][interp - P2_INTERP_NEAREST][channels - 1];
}
