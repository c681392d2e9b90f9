/* image_jpeg.c — JPEG through libjpeg (Debian's libjpeg62-turbo).
 *
 * libjpeg's API rather than TurboJPEG's: it reads the header before any
 * pixel buffer exists (the limits are checked first), decodes from the
 * open file one scanline at a time (no copy of the file in memory), keeps
 * the APP1 marker that holds the EXIF orientation, and reports every
 * corrupt-data warning, which is an error here.
 *
 * Errors leave libjpeg by longjmp.  As in image_png.c, what a decode or
 * encode owns lives in a job struct of the caller, never in a local of the
 * function that calls setjmp. */
#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jpeglib.h>
#include <jerror.h>

#include "cli.h"
#include "image_formats.h"
#include "image_io.h"

struct jpeg_job {
    union {
        struct jpeg_decompress_struct d;
        struct jpeg_compress_struct c;
    } u;
    struct jpeg_error_mgr jerr;
    jmp_buf jmp;
    const struct image_source *src;
    p2_image im;  /* the decoded picture, owned until handed over */
    p2_image out; /* the picture turned upright (EXIF), owned too */
    int status;   /* set before a refusal that is not a libjpeg error */
    int err;      /* the errno of a failed write */
    char msg[JMSG_LENGTH_MAX];
};

static void on_error(j_common_ptr cinfo)
{
    struct jpeg_job *j = cinfo->client_data;
    if (!j->err)
        j->err = errno;
    (*cinfo->err->format_message)(cinfo, j->msg);
    longjmp(j->jmp, 1);
}

/* A warning that data is missing or corrupt ends the decode: a truncated
 * or damaged file is an error, not a picture padded with grey.  Other
 * warnings and the trace messages are not shown. */
static void on_message(j_common_ptr cinfo, int level)
{
    if (level >= 0)
        return;
    switch (cinfo->err->msg_code) {
    case JWRN_JPEG_EOF:
    case JWRN_HIT_MARKER:
    case JWRN_MUST_RESYNC:
    case JWRN_HUFF_BAD_CODE:
    case JWRN_ARITH_BAD_CODE:
    case JWRN_BOGUS_PROGRESSION:
    case JWRN_EXTRANEOUS_DATA:
        on_error(cinfo);
        break;
    default:
        break;
    }
}

/* ---- EXIF orientation ---------------------------------------------- */

static unsigned get16(const unsigned char *p, int be) { return be ? p[0] << 8 | p[1] : p[1] << 8 | p[0]; }

static unsigned long get32(const unsigned char *p, int be)
{
    return be ? (unsigned long)p[0] << 24 | (unsigned long)p[1] << 16 | p[2] << 8 | p[3]
              : (unsigned long)p[3] << 24 | (unsigned long)p[2] << 16 | p[1] << 8 | p[0];
}

/* The Orientation tag (0x0112) of IFD0 of an APP1 "Exif" marker: 1..8, or
 * 1 when there is none or it cannot be read. */
static int exif_orientation(const struct jpeg_decompress_struct *d)
{
    for (jpeg_saved_marker_ptr m = d->marker_list; m; m = m->next) {
        const unsigned char *p = m->data;
        size_t n = m->data_length;
        if (m->marker != JPEG_APP0 + 1 || n < 14 || memcmp(p, "Exif\0\0", 6) != 0)
            continue;
        const unsigned char *t = p + 6; /* the TIFF header */
        n -= 6;
        int be = t[0] == 'M' && t[1] == 'M';
        if (!(be || (t[0] == 'I' && t[1] == 'I')) || get16(t + 2, be) != 42)
            continue;
        unsigned long ifd = get32(t + 4, be);
        if (ifd > n - 2)
            continue;
        unsigned count = get16(t + ifd, be);
        for (unsigned k = 0; k < count && ifd + 2 + 12 * (unsigned long)(k + 1) <= n; k++) {
            const unsigned char *e = t + ifd + 2 + 12 * k;
            if (get16(e, be) == 0x0112 && get16(e + 2, be) == 3) {
                unsigned v = get16(e + 8, be);
                return v >= 1 && v <= 8 ? (int)v : 1;
            }
        }
    }
    return 1;
}

/*
 * The displayed picture of a stored w x h one under EXIF orientation o:
 * its pixel (x, y) is the stored pixel (sx, sy).  1 upright, 2 mirrored
 * left-right, 3 turned 180 degrees, 4 mirrored top-bottom, 5 transposed,
 * 6 turned 90 degrees clockwise to display, 7 transversed, 8 turned 90
 * degrees counter-clockwise to display.
 */
static int upright(p2_image *out, const p2_image *in, int o)
{
    size_t w = in->width, h = in->height, c = (size_t)in->channels;
    int swap = o >= 5;
    *out = image_alloc(swap ? h : w, swap ? w : h, in->channels, in->type);
    if (!out->data)
        return -1;
    const unsigned char *s = in->data;
    unsigned char *d = out->data;
    for (size_t y = 0; y < out->height; y++)
        for (size_t x = 0; x < out->width; x++) {
            size_t sx = x, sy = y;
            switch (o) {
            case 2: sx = w - 1 - x; break;
            case 3: sx = w - 1 - x; sy = h - 1 - y; break;
            case 4: sy = h - 1 - y; break;
            case 5: sx = y; sy = x; break;
            case 6: sx = y; sy = h - 1 - x; break;
            case 7: sx = w - 1 - y; sy = h - 1 - x; break;
            case 8: sx = w - 1 - y; sy = x; break;
            default: break;
            }
            memcpy(d + y * out->stride + x * c, s + sy * in->stride + sx * c, c);
        }
    return 0;
}

/* ---- reading ------------------------------------------------------- */

/*
 * A Huffman-coded JPEG spends at least one bit on the DC coefficient of
 * every 8 x 8 block of every component, sequential or progressive (the DC
 * scans come first and cover every block): the blocks the header declares
 * need that many bits of the file.  An arithmetic-coded one can spend
 * less, and has only the pixel limit.
 */
static double dc_bits(const struct jpeg_decompress_struct *d)
{
    double blocks = 0;
    for (int i = 0; i < d->num_components; i++)
        blocks += (double)d->comp_info[i].width_in_blocks * d->comp_info[i].height_in_blocks;
    return blocks;
}

static int decode(struct jpeg_job *j)
{
    struct jpeg_decompress_struct *d = &j->u.d;
    if (setjmp(j->jmp))
        return -1;
    jpeg_create_decompress(d);
    jpeg_stdio_src(d, j->src->f);
    jpeg_save_markers(d, JPEG_APP0 + 1, 0xffff);
    (void)jpeg_read_header(d, TRUE);
    if ((j->status = image_check_pixels(j->src, d->image_width, d->image_height)) != 0)
        return -1;
    if (!d->arith_code
        && (j->status = image_check_bytes(j->src, d->image_width, d->image_height, dc_bits(d),
                                          8.0, "JPEG")) != 0)
        return -1;
    if (d->jpeg_color_space == JCS_CMYK || d->jpeg_color_space == JCS_YCCK) {
        j->status = image_error(j->src->path, "a CMYK JPEG is not read; convert it to RGB");
        return -1;
    }
    d->out_color_space = d->jpeg_color_space == JCS_GRAYSCALE ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_start_decompress(d);
    j->im = image_alloc(d->output_width, d->output_height, d->output_components, P2_SAMPLE_U8);
    if (!j->im.data) {
        fprintf(stderr, "p2geom: %s: out of memory\n", j->src->path);
        j->status = CLI_FAIL;
        return -1;
    }
    while (d->output_scanline < d->output_height) {
        JSAMPROW row = (JSAMPROW)j->im.data + d->output_scanline * j->im.stride;
        (void)jpeg_read_scanlines(d, &row, 1);
    }
    int o = exif_orientation(d);
    (void)jpeg_finish_decompress(d);
    if (o != 1 && upright(&j->out, &j->im, o) != 0) {
        fprintf(stderr, "p2geom: %s: out of memory\n", j->src->path);
        j->status = CLI_FAIL;
        return -1;
    }
    return 0;
}

int image_jpeg_read(p2_image *im, const struct image_source *src)
{
    struct jpeg_job j;
    memset(&j, 0, sizeof j);
    j.src = src;
    j.u.d.err = jpeg_std_error(&j.jerr);
    j.jerr.error_exit = on_error;
    j.jerr.emit_message = on_message;
    j.u.d.client_data = &j;
    int rc = 0;
    if (decode(&j) != 0)
        rc = j.status ? j.status
                      : image_error(src->path, "not a readable JPEG file (%s)", j.msg);
    jpeg_destroy_decompress(&j.u.d);
    if (rc != 0) {
        free(j.im.data);
        free(j.out.data);
        return rc;
    }
    if (j.out.data) {
        free(j.im.data);
        j.im = j.out;
    }
    *im = j.im;
    return 0;
}

/* ---- writing ------------------------------------------------------- */

/* Baseline, 4:2:0 chroma (libjpeg's default), Huffman tables optimised:
 * the same pixels and quality give the same file. */
static int encode(struct jpeg_job *j, FILE *f, int quality)
{
    struct jpeg_compress_struct *c = &j->u.c;
    if (setjmp(j->jmp))
        return -1;
    jpeg_create_compress(c);
    jpeg_stdio_dest(c, f);
    c->image_width = (JDIMENSION)j->im.width;
    c->image_height = (JDIMENSION)j->im.height;
    c->input_components = j->im.channels;
    c->in_color_space = j->im.channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_set_defaults(c);
    jpeg_set_quality(c, quality, TRUE);
    c->optimize_coding = TRUE;
    jpeg_start_compress(c, TRUE);
    while (c->next_scanline < c->image_height) {
        JSAMPROW row = (JSAMPROW)j->im.data + c->next_scanline * j->im.stride;
        (void)jpeg_write_scanlines(c, &row, 1);
    }
    jpeg_finish_compress(c);
    return 0;
}

int image_jpeg_write(FILE *f, const p2_image *im, int quality, int *err, char why[200])
{
    struct jpeg_job j;
    memset(&j, 0, sizeof j);
    j.im = *im; /* borrowed, not freed here */
    j.u.c.err = jpeg_std_error(&j.jerr);
    j.jerr.error_exit = on_error;
    j.jerr.emit_message = on_message;
    j.u.c.client_data = &j;
    errno = 0;
    int rc = encode(&j, f, quality);
    jpeg_destroy_compress(&j.u.c);
    *err = rc ? j.err : 0;
    snprintf(why, 200, "%s", rc ? j.msg : "");
    return rc;
}
