/*
 * warp_internal.h — the two stages of p2_warp (warp.c), shared with its
 * samplers (warp_sample.c).  Private: nothing here is part of the ABI.
 *
 * A destination row is done a chunk of P2_WARP_CHUNK pixels at a time:
 *   1. warp_coords.c (and warp_avx2.c): the preimages (u, v) = (X / W, Y / W),
 *      (X, Y, W) = H^-1 (x, y, 1), evaluated incrementally along the row
 *      and in vector lanes, split into the integer tap ix = floor(u) and
 *      its fraction fx = u - ix (and the same for v); a pixel whose
 *      preimage has W <= 0 (behind the camera) gets ix = P2_WARP_BEHIND;
 *   2. warp_sample.c (and warp_avx2.c): one sampler per (sample type, channels,
 *      interpolation) reads the taps and writes the pixels of the chunk.
 */
#ifndef P2_WARP_INTERNAL_H
#define P2_WARP_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "internal.h"

#define P2_WARP_CHUNK 256
#define P2_WARP_BAND 16
/* the largest width or height p2_warp accepts: the taps are int32 with
 * room to spare on either side */
#define P2_WARP_MAX_SIDE ((size_t)1 << 30)
#define P2_WARP_BEHIND (-0x40000000) /* far below every clamped tap */

typedef struct p2__warp_taps {
    int32_t ix[P2_WARP_CHUNK];
    int32_t iy[P2_WARP_CHUNK];
    float fx[P2_WARP_CHUNK];
    float fy[P2_WARP_CHUNK];
    float wx[4][P2_WARP_CHUNK]; /* bicubic only: the weights of the taps */
    float wy[4][P2_WARP_CHUNK]; /* ix - 1 .. ix + 2 and iy - 1 .. iy + 2 */
    /* the vector coordinates' table of k g11, k g21, k g31 (k = 0 .. the
     * chunk), for the g whose (g11, g21, g31) kg_of holds: filled when a
     * chunk comes with another g (memset the struct to 0 to start) */
    double kg[3][P2_WARP_CHUNK];
    double kg_of[3];
} p2__warp_taps;

/* What every sampler needs besides the taps of its chunk. */
typedef struct p2__warp_job {
    const unsigned char *src;
    size_t src_stride;
    int32_t sw, sh;           /* source width and height */
    int border;               /* an enum p2_border */
    double fill[4];           /* the constant border, per channel */
} p2__warp_job;

/* Write the n <= P2_WARP_CHUNK pixels out[0..n) of a destination row. */
typedef void (*p2__warp_sampler)(void *out, const p2__warp_job *job,
                                 const p2__warp_taps *t, int n);

/* The cubic convolution weights (a = -0.75, OpenCV's) of the taps -1, 0,
 * 1, 2 at offset t, for the first count (a multiple of 8) pixels of a
 * chunk: w0 + w1 + w2 + w3 = 1, and at t = 0 exactly (0, 1, 0, 0).  The
 * lane rule of p2__warp_kernels.weights: each level compiles this loop with
 * its own instructions (eight pixels a step, so that it vectorises; no
 * contraction into fused multiply-adds, so every level has the same bits). */
P2_INLINE void p2__cubic_weights(float (*restrict w)[P2_WARP_CHUNK], const float *restrict f,
                                 int count)
{
    const float a = -0.75f;
    for (int i8 = 0; i8 < count; i8 += 8) {
        for (int i = i8; i < i8 + 8; i++) {
            float t = f[i], s = t + 1.0f, r = 1.0f - t;
            float w0 = ((a * s - 5.0f * a) * s + 8.0f * a) * s - 4.0f * a;
            float w1 = ((a + 2.0f) * t - (a + 3.0f)) * t * t + 1.0f;
            float w2 = ((a + 2.0f) * r - (a + 3.0f)) * r * r + 1.0f;
            w[0][i] = w0;
            w[1][i] = w1;
            w[2][i] = w2;
            w[3][i] = 1.0f - w0 - w1 - w2;
        }
    }
}

/*
 * The kernels of a level of the dispatch (cpu.h):
 *   sampler: the level's sampler for a sample type, channel count and
 *     interpolation, or NULL where it has none (the portable one then);
 *   coords: the taps of pixels 0 .. count - 1 of a chunk whose first
 *     pixel's preimage is (X0, Y0, W0), clamped to [-reach, sw + reach] x
 *     [-reach, sh + reach]; far_out: the border leaves or fills a pixel
 *     with no tap inside, which may then be marked behind.
 * The base level's are the portable loops; warp_avx2.c's do their
 * operations in lanes, with the same bits (tests/test_warp_simd.c).
 */
typedef struct p2__warp_kernels {
    p2__warp_sampler (*sampler)(int type, int channels, int interp);
    void (*coords)(p2__warp_taps *t, const double g[9], double X0, double Y0, double W0,
                   int32_t sw, int32_t sh, double reach, int round, int far_out, int count);
    void (*weights)(float (*w)[P2_WARP_CHUNK], const float *f, int count); /* p2__cubic_weights */
} p2__warp_kernels;

extern const p2__warp_kernels p2__warp_kernels_avx2; /* warp_avx2.c */

/* the base level's coordinates and weights (warp_coords.c) */
void p2__warp_weights_portable(float (*w)[P2_WARP_CHUNK], const float *f, int count);
void p2__warp_coords_portable(p2__warp_taps *t, const double g[9], double X0, double Y0,
                              double W0, int32_t sw, int32_t sh, double reach, int round,
                              int far_out, int count);

/* The kernels of level l when it is usable (built, on this processor, not
 * taken away by P2GEOM_DISABLE), else NULL: for the tests (warp.c). */
const p2__warp_kernels *p2__warp_kernels_at(int level);

/* The sampler for a sample type, channel count (1..4) and interpolation
 * (P2_INTERP_NEAREST, _BILINEAR or _BICUBIC), and the job it will do: the
 * level's (k) where it has one and its 32-bit offsets reach every tap,
 * else the portable one. */
p2__warp_sampler p2__warp_sampler_for(int type, int channels, int interp,
                                      const p2__warp_job *job, const p2__warp_kernels *k);

/*
 * The taps of the n <= P2_WARP_CHUNK pixels x0, x0 + 1, ... of row y (and of
 * those after them up to a multiple of 8, within the chunk), under the
 * rescaled inverse g (row-major 3x3, dst -> src).  For nearest
 * interpolation ix = floor(u + 1/2) and fx = 0; for bicubic the weights
 * of the taps too.
 * sw, sh: the source size, which bounds the clamped taps.  border (an enum
 * p2_border): the vector path may mark behind (ix = P2_WARP_BEHIND) a
 * pixel that has no tap in the source where the border does not replicate
 * (a constant border fills it, a transparent one leaves it, as either does
 * a pixel behind); the samplers' pixels are the same.
 */
void p2__warp_coords(p2__warp_taps *t, const p2__warp_kernels *k, const double g[9], double x0,
                     double y, int32_t sw, int32_t sh, int interp, int border, int n);

/* p2_warp with the kernels of one level (p2_warp: the best usable one):
 * every level must give the same pixels (tests/test_warp_simd.c). */
int p2__warp_run(const p2_image *dst, const p2_image *src, const p2_mat3 *h,
                 const p2_warp_options *opt, const p2__warp_kernels *k);

#endif /* P2_WARP_INTERNAL_H */
