/*
 * warp.c — p2_warp: resampling a source image into a destination image
 * under a homography (HZ example 2.12: the frontal view of a
 * plane from its photograph).
 *
 * Destination pixel x_d = (x, y, 1) takes the value of the source at its
 * preimage x_s = H^-1 x_d (OpenCV's pixel-centre convention: pixel (x, y)
 * is centred on the point (x, y)).  The map is oriented: H^-1 is the true
 * inverse (adj H / det H, not the adjugate alone), and x_d is covered only
 * when the third coordinate of H^-1 x_d is > 0; every other pixel is a
 * border pixel, never a copy of the part of the plane behind the camera.
 *
 * Validation, then the rows [row_begin, row_end), a chunk at a time:
 * warp_coords.c evaluates the preimages in vector lanes, a sampler of
 * warp_sample.c reads the taps.  Nothing is allocated.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "cpu.h"
#include "internal.h"
#include "warp_internal.h"

#define DEFAULT_TOL P2_TOL_SINGULAR

static size_t sample_bytes(int type)
{
    static const unsigned char bytes[6] = {0, 1, 2, 4, 8, 2};
    return bytes[type];
}

/* The bytes an image spans, (height - 1) stride + width channels size, or
 * 0 when the descriptor is invalid: NULL data, an unknown type, 1..4
 * channels, a zero or too large side, a size that overflows size_t, a
 * stride shorter than a row or not a whole number of samples, data not
 * aligned to its sample. */
static size_t image_span(const p2_image *im)
{
    if (!im->data || im->type < P2_SAMPLE_U8 || im->type > P2_SAMPLE_S16
        || im->channels < 1 || im->channels > 4)
        return 0;
    size_t s = sample_bytes(im->type), px = s * (size_t)im->channels;
    if (im->width == 0 || im->height == 0
        || im->width > P2_WARP_MAX_SIDE || im->height > P2_WARP_MAX_SIDE
        || im->width > SIZE_MAX / px)
        return 0;
    size_t row = im->width * px;
    if (im->stride < row || im->stride % s != 0 || (uintptr_t)im->data % s != 0)
        return 0;
    if (im->height - 1 > (SIZE_MAX - row) / im->stride)
        return 0;
    return (im->height - 1) * im->stride + row;
}

static int overlap(const void *a, size_t na, const void *b, size_t nb)
{
    uintptr_t pa = (uintptr_t)a, pb = (uintptr_t)b;
    return pa < pb + nb && pb < pa + na;
}

static int check_options(const p2_warp_options *o)
{
    if (o->size < sizeof(p2_warp_options))
        return P2_EINVAL;
    if (o->interpolation < P2_INTERP_DEFAULT || o->interpolation > P2_INTERP_BICUBIC
        || o->border < P2_BORDER_CONSTANT || o->border > P2_BORDER_WRAP
        || (o->flags & ~P2_WARP_INVERSE) != 0)
        return P2_EINVAL;
    P2_REQUIRE_TOL(o->tol);
    P2_REQUIRE_FINITE(o->fill, 4);
    return P2_OK;
}

/* m' = T(-q) m T(c), q = m c (made finite), T(p) the translation by p:
 * m read in frames centred on the centre c of its domain's picture and on
 * the image of c, where a translation of any length is the identity.  0
 * when m c is ideal, behind or beyond the range (m' not written). */
static int centred(p2_mat3 *out, double q[2], const p2_mat3 *m, const double c[2])
{
    const double x[3] = {c[0], c[1], 1.0};
    double w = p2__dot3(m->m[2], x);
    q[0] = p2__dot3(m->m[0], x) / w;
    q[1] = p2__dot3(m->m[1], x) / w;
    if (!(w > 0.0) || !isfinite(q[0]) || !isfinite(q[1]))
        return 0;
    const p2_mat3 tc = {{{1, 0, c[0]}, {0, 1, c[1]}, {0, 0, 1}}};
    const p2_mat3 tq = {{{1, 0, -q[0]}, {0, 1, -q[1]}, {0, 0, 1}}};
    p2_mat3 a;
    return p2_mat3_mul(&a, m, &tc) == P2_OK && p2_mat3_mul(out, &tq, &a) == P2_OK;
}

/*
 * g = the dst -> src map scaled by a power of two to entries in [-1, 1)
 * (the same oriented map, clear of overflow in X, Y, W, and exact: an
 * integer translation stays one, bit for bit).  The singularity test
 * (p2_mat3_inverse's, to tol) is made on the map centred (centred()), so
 * that it judges the map and not where it moves the picture: a pure
 * translation is never singular, however long.  cs, cd: the centres of
 * the source and destination pictures.
 */
static int inverse_map(double g[9], const p2_mat3 *h, int given_inverse, double tol,
                       const double cs[2], const double cd[2])
{
    p2_mat3 m, inv;
    double q[2];
    if (given_inverse) {
        inv = *h;
        if (!centred(&m, q, h, cd))
            m = *h;
        p2_mat3 b;
        if (p2__rescale(&b, &m) == 0.0 || p2__singular3(&b, tol))
            return P2_EDEGENERATE;
    } else if (centred(&m, q, h, cs)) {
        /* h^-1 = T(cs) m^-1 T(-q) */
        p2_mat3 mi, a;
        const p2_mat3 tc = {{{1, 0, cs[0]}, {0, 1, cs[1]}, {0, 0, 1}}};
        const p2_mat3 tq = {{{1, 0, -q[0]}, {0, 1, -q[1]}, {0, 0, 1}}};
        int rc = p2_mat3_inverse(&mi, &m, tol);
        if (rc != P2_OK)
            return rc;
        if (p2_mat3_mul(&a, &mi, &tq) != P2_OK || p2_mat3_mul(&inv, &tc, &a) != P2_OK)
            return P2_EDEGENERATE;
    } else {
        int rc = p2_mat3_inverse(&inv, h, tol);
        if (rc != P2_OK)
            return rc;
    }
    int e = p2__exponent(&inv.m[0][0], 9);
    if (p2__is_zero(&inv.m[0][0], 9))
        return P2_EDEGENERATE;
    p2__scale_down(g, &inv.m[0][0], 9, e);
    return P2_OK;
}

/* the kernels of the levels of the dispatch (cpu.h) */
static const p2__warp_kernels warp_base = {NULL, p2__warp_coords_portable,
                                           p2__warp_weights_portable};
static const p2__warp_kernels *const levels[P2_LEVELS] = {
    &warp_base, P2_AVX2(&p2__warp_kernels_avx2), NULL};

const p2__warp_kernels *p2__warp_kernels_at(int level)
{
    return P2_KERNELS_AT(levels, level);
}

int p2__warp_run(const p2_image *dst, const p2_image *src, const p2_mat3 *h,
                 const p2_warp_options *opt, const p2__warp_kernels *k)
{
    P2_REQUIRE(dst && src && h);
    p2_warp_options o = {sizeof o, 0, 0, 0, {0, 0, 0, 0}, 0, 0, 0};
    if (opt) {
        int rc = check_options(opt);
        if (rc != P2_OK)
            return rc;
        o = *opt;
    }
    size_t dspan = image_span(dst), sspan = image_span(src);
    if (dspan == 0 || sspan == 0 || dst->type != src->type || dst->channels != src->channels)
        return P2_EINVAL;
    size_t end = o.row_end ? o.row_end : dst->height;
    if (o.row_begin > end || end > dst->height)
        return P2_EINVAL;
    if (overlap(dst->data, dspan, src->data, sspan))
        return P2_EINVAL;
    P2_REQUIRE_FINITE(h->m, 9);
    /* a fill the sample type holds (integers saturate, as pixels do) */
    for (int c = 0; c < 4; c++)
        if (src->type == P2_SAMPLE_F32 && fabs(o.fill[c]) > FLT_MAX)
            return P2_ERANGE;
    double g[9];
    const double cs[2] = {0.5 * ((double)src->width - 1.0), 0.5 * ((double)src->height - 1.0)};
    const double cd[2] = {0.5 * ((double)dst->width - 1.0), 0.5 * ((double)dst->height - 1.0)};
    int rc = inverse_map(g, h, (o.flags & P2_WARP_INVERSE) != 0, o.tol ? o.tol : DEFAULT_TOL,
                         cs, cd);
    if (rc != P2_OK)
        return rc;

    int interp = o.interpolation ? o.interpolation : P2_INTERP_BILINEAR;
    p2__warp_job job;
    job.src = src->data;
    job.src_stride = src->stride;
    job.sw = (int32_t)src->width;
    job.sh = (int32_t)src->height;
    job.border = o.border;
    for (int c = 0; c < 4; c++)
        job.fill[c] = o.fill[c];
    p2__warp_sampler sample = p2__warp_sampler_for(src->type, src->channels, interp, &job, k);
    const size_t px = sample_bytes(dst->type) * (size_t)dst->channels;
    /* bands of P2_WARP_BAND rows, a chunk wide at a time: the taps of a
     * band's chunk lie in a small patch of the source, which stays in the
     * cache whatever the rotation of H */
    p2__warp_taps taps;
    for (int c = 0; c < 3; c++)
        taps.kg_of[c] = NAN; /* no table yet (warp_coords.c) */
    for (size_t y0 = o.row_begin; y0 < end; y0 += P2_WARP_BAND) {
        size_t y1 = end - y0 < P2_WARP_BAND ? end : y0 + P2_WARP_BAND;
        for (size_t x0 = 0; x0 < dst->width; x0 += P2_WARP_CHUNK) {
            size_t n = dst->width - x0 < P2_WARP_CHUNK ? dst->width - x0 : P2_WARP_CHUNK;
            for (size_t y = y0; y < y1; y++) {
                unsigned char *row = (unsigned char *)dst->data + y * dst->stride;
                p2__warp_coords(&taps, k, g, (double)x0, (double)y, job.sw, job.sh, interp,
                                job.border, (int)n);
                sample(row + x0 * px, &job, &taps, (int)n);
            }
        }
    }
    return P2_OK;
}

P2_API int p2_warp(const p2_image *dst, const p2_image *src, const p2_mat3 *h,
                   const p2_warp_options *opt)
{
    return p2__warp_run(dst, src, h, opt, P2_KERNELS(levels));
}
