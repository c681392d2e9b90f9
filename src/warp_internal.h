/*
 * warp_internal.h — the two stages of p2_warp (warp.c), shared with its
 * samplers (warp_sample.c).  Private: nothing here is part of the ABI.
 *
 * A destination row is done a chunk of P2_WARP_CHUNK pixels at a time:
 *   1. warp_coords.c: the preimages (u, v) = (X / W, Y / W),
 *      (X, Y, W) = H^-1 (x, y, 1), evaluated incrementally along the row
 *      and in vector lanes, split into the integer tap ix = floor(u) and
 *      its fraction fx = u - ix (and the same for v); a pixel whose
 *      preimage has W <= 0 (behind the camera) gets ix = P2_WARP_BEHIND;
 *   2. warp_sample.c: one sampler per (sample type, channels,
 *      interpolation) reads the taps and writes the pixels of the chunk.
 */
#ifndef P2_WARP_INTERNAL_H
#define P2_WARP_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "p2geom.h"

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

/* The sampler for a sample type, channel count (1..4) and interpolation
 * (P2_INTERP_NEAREST, _BILINEAR or _BICUBIC), and the job it will do; the
 * vector one where the CPU has it unless simd is 0 (the portable one). */
p2__warp_sampler p2__warp_sampler_for(int type, int channels, int interp,
                                      const p2__warp_job *job, int simd);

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
void p2__warp_coords(p2__warp_taps *t, const double g[9], double x0, double y,
                     int32_t sw, int32_t sh, int interp, int border, int simd, int n);

/* p2_warp with the vector paths allowed (simd 1, what p2_warp does) or
 * not (simd 0): the two must give the same pixels (tests/test_warp_simd.c). */
int p2__warp_run(const p2_image *dst, const p2_image *src, const p2_mat3 *h,
                 const p2_warp_options *opt, int simd);

#endif /* P2_WARP_INTERNAL_H */
