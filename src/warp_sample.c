/*
 * warp_sample.c — stage 2 of p2_warp: the samplers, one per (sample type,
 * channel count, interpolation), all instances of the inlined template of
 * warp_pixel.h, and the border path they share; a level's own
 * (warp_avx2.c) where the dispatch has them.
 */
#include "warp_pixel.h"

/* The source index of tap x on a side of n pixels under the border, or
 * -1 where the tap reads fill (constant).  OpenCV's borderInterpolate
 * rules: replicate aaa|abc|ccc, reflect cba|abc|cba, reflect101
 * cb|abc|ba, wrap bc|abc|ab; the transparent border's taps replicate. */
static int32_t border_index(int32_t x, int32_t n, int border)
{
    if (x >= 0 && x < n)
        return x;
    if (border == P2_BORDER_CONSTANT)
        return -1;
    if (border != P2_BORDER_REFLECT && border != P2_BORDER_REFLECT101 && border != P2_BORDER_WRAP)
        return x < 0 ? 0 : n - 1;
    /* x in one period: p = n (wrap), 2 n (reflect), 2 n - 2 (reflect101) */
    const int64_t p = border == P2_BORDER_WRAP ? n : border == P2_BORDER_REFLECT ? 2 * (int64_t)n
                    : n > 1 ? 2 * (int64_t)n - 2 : 1;
    int64_t m = x;
    if (m < 0 || m >= p) /* beyond the first period: whole periods off */
        m = m < 0 && m >= -p ? m + p : ((m % p) + p) % p;
    if (m < n)
        return (int32_t)m;
    /* the mirrored half: reflect p - 1 - m, reflect101 p - m */
    return (int32_t)(border == P2_BORDER_REFLECT ? p - 1 - m : p - m);
}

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
    double v[4][4][4];
    for (int b = 0; b < K; b++) {
        int32_t y = border_index(y0 + b, sh, j->border);
        for (int a = 0; a < K; a++) {
            int32_t x = border_index(x0 + a, sw, j->border);
            const unsigned char *p = x >= 0 && y >= 0
                ? j->src + (size_t)y * j->src_stride + (size_t)x * px : NULL;
            for (int c = 0; c < C; c++)
                v[b][a][c] = p ? load(p, type, c) : j->fill[c];
        }
    }
    float wx[4] = {0, 0, 0, 0}, wy[4] = {0, 0, 0, 0};
    if (K == 4)
        weights_of(wx, wy, t, i);
    for (int c = 0; c < C; c++)
        store(o, type, c, combine(v, K, c, fx, fy, wx, wy, type == P2_SAMPLE_F64));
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
INTERPS(f64, P2_SAMPLE_F64)
INTERPS(s16, P2_SAMPLE_S16)

#define ROW(tn, in) {s_##tn##_1_##in, s_##tn##_2_##in, s_##tn##_3_##in, s_##tn##_4_##in}
#define TYPE(tn) {ROW(tn, nearest), ROW(tn, bilinear), ROW(tn, bicubic)}

p2__warp_sampler p2__warp_sampler_for(int type, int channels, int interp,
                                      const p2__warp_job *job, const p2__warp_kernels *k)
{
    /* the level's samplers, when their 32-bit offsets reach every tap */
    if (k->sampler && job->src_stride * (size_t)job->sh < ((size_t)1 << 31) - 16) {
        p2__warp_sampler v = k->sampler(type, channels, interp);
        if (v)
            return v;
    }
    static const p2__warp_sampler table[5][3][4] = {TYPE(u8), TYPE(u16), TYPE(f32),
                                                     TYPE(f64), TYPE(s16)};
    return table[type - P2_SAMPLE_U8][interp - P2_INTERP_NEAREST][channels - 1];
}
