/*
 * warp_coords.c — stage 1 of p2_warp: the preimages of a chunk of a
 * destination row, in vector lanes.
 *
 * Along row y the preimage of pixel x0 + i is
 *     (X, Y, W) = G (x0 + i, y, 1) = (X0, Y0, W0) + i (g11, g21, g31),
 * an affine function of i: each coordinate is one multiply-add from the
 * row's start (the cost in lanes of the incremental three adds, without
 * their drift along a 1920-pixel row), then one reciprocal r = 1 / W and
 * (u, v) = (X r, Y r).  The loop runs over the first n pixels rounded up
 * to 8 (the caller uses the first n), with no epilogue.  This is the base
 * level's loop (p2__warp_kernels.coords); warp_avx2.c's, operation for
 * operation the same, takes the products k g from a table made once per
 * map (p2__warp_taps.kg).
 */
#include <math.h>
#include <string.h>

#include "compiler.h"
#include "warp_internal.h"

/* Clamped to [-4, side + 4] (the periodic borders: [-2^29, side + 2^29])
 * before the conversion to int: every tap of a
 * clamped point is still outside when the point was, and the conversion
 * cannot overflow.  A NaN (X = 0 at W = 0) fails both comparisons and
 * becomes lo; such a pixel is marked behind anyway. */
static inline double clamp(double u, double lo, double hi)
{
    u = u > lo ? u : lo;
    return u < hi ? u : hi;
}

void p2__warp_coords_portable(p2__warp_taps *t, const double g[9], double X0, double Y0,
                              double W0, int32_t sw, int32_t sh, double reach, int round,
                              int far_out, int count)
{
    (void)far_out;
    const double ulo = -reach, uhi = (double)sw + reach, vhi = (double)sh + reach;
    const double half = round ? 0.5 : 0.0;
    for (int i = 0; i < count; i++) {
        double k = (double)i;
        double X = X0 + k * g[0], Y = Y0 + k * g[3], W = W0 + k * g[6];
        double r = 1.0 / W;
        double u = clamp(X * r + half, ulo, uhi);
        double v = clamp(Y * r + half, ulo, vhi);
        double fu = floor(u), fv = floor(v);
        /* the orientation: only a preimage in front of the camera */
        t->ix[i] = W > 0.0 ? (int32_t)fu : P2_WARP_BEHIND;
        t->iy[i] = (int32_t)fv;
        t->fx[i] = round ? 0.0f : (float)(u - fu);
        t->fy[i] = round ? 0.0f : (float)(v - fv);
    }
}


/* the base level's cubic weights: the lane rule in a loop */
void p2__warp_weights_portable(float (*w)[P2_WARP_CHUNK], const float *f, int count)
{
    p2__cubic_weights(w, f, count);
}

void p2__warp_coords(p2__warp_taps *t, const p2__warp_kernels *k, const double g[9], double x0,
                     double y, int32_t sw, int32_t sh, int interp, int border, int n)
{
    const int round = interp == P2_INTERP_NEAREST;
    const int count = n < P2_WARP_CHUNK - 7 ? (n + 7) & ~7 : P2_WARP_CHUNK;
    const double X0 = g[0] * x0 + g[1] * y + g[2];
    const double Y0 = g[3] * x0 + g[4] * y + g[5];
    const double W0 = g[6] * x0 + g[7] * y + g[8];
    /* the periodic borders read taps at any distance: their clamp is far
     * (2^29, still above P2_WARP_BEHIND and clear of int32 overflow) */
    const int periodic = border == P2_BORDER_REFLECT || border == P2_BORDER_REFLECT101
                      || border == P2_BORDER_WRAP;
    k->coords(t, g, X0, Y0, W0, sw, sh, periodic ? 0x1p29 : 4.0, round,
              border == P2_BORDER_CONSTANT || border == P2_BORDER_TRANSPARENT, count);
    if (interp == P2_INTERP_BICUBIC) {
        k->weights(t->wx, t->fx, count);
        k->weights(t->wy, t->fy, count);
    }
}
