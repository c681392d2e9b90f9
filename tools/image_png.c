/* image_png.c — PNG through libpng.
 *
 * libpng reports an error by longjmp.  Every resource a decode or encode
 * owns lives in a job struct of the caller, not in a local of the function
 * that calls setjmp: after the jump the caller frees what the struct
 * holds, and no automatic variable changed since setjmp is read (C99
 * 7.13.2.1).  Warnings (a bad ancillary chunk, an unknown sRGB profile)
 * are not shown: they do not change the pixels. */
#include <errno.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <png.h>

#include "cli.h"
#include "image_formats.h"
#include "image_io.h"

struct png_job {
    png_structp png;
    png_infop info;
    FILE *f;
    const struct image_source *src;
    p2_image im;     /* the picture, owned until handed over */
    png_bytep *rows; /* row pointers into im.data */
    int status;      /* set before a refusal that is not a libpng error */
    int err;         /* the errno of a failed write */
    char msg[200];   /* libpng's message */
};

static void on_error(png_structp png, png_const_charp msg)
{
    struct png_job *j = png_get_error_ptr(png);
    snprintf(j->msg, sizeof j->msg, "%s", msg);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static int little_endian(void)
{
    const uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b == 1;
}

/* the reads go through here, so that a short file says so */
static void read_data(png_structp png, png_bytep data, size_t n)
{
    struct png_job *j = png_get_io_ptr(png);
    if (fread(data, 1, n, j->f) != n)
        png_error(png, feof(j->f) ? "truncated: the file ends early" : "read error");
}

/*
 * Deflate spends at least 2 bits on a match of at most 258 bytes, so the
 * zlib stream of n bytes of rows is at least n / 1032 bytes long: a
 * declared size whose rows cannot be in the file is refused before any
 * row is allocated.
 */
#define DEFLATE_MAX_RATIO 1032.0

/* the decode; 0, or -1 with j->msg or j->status set */
static int decode(struct png_job *j)
{
    if (setjmp(png_jmpbuf(j->png)))
        return -1;
    png_set_read_fn(j->png, j, read_data);
    /* the pixel limit is --max-pixels, not libpng's 10^6 a side */
    png_set_user_limits(j->png, 0x7fffffff, 0x7fffffff);
    png_read_info(j->png, j->info);
    png_uint_32 w = png_get_image_width(j->png, j->info), h = png_get_image_height(j->png, j->info);
    if ((j->status = image_check_pixels(j->src, w, h)) != 0)
        return -1;
    double rows = (double)h * (double)png_get_rowbytes(j->png, j->info);
    if ((j->status = image_check_bytes(j->src, w, h, rows, DEFLATE_MAX_RATIO, "PNG")) != 0)
        return -1;
    int ct = png_get_color_type(j->png, j->info), depth = png_get_bit_depth(j->png, j->info);
    if (ct == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(j->png);
    if (ct == PNG_COLOR_TYPE_GRAY && depth < 8)
        png_set_expand_gray_1_2_4_to_8(j->png);
    if (png_get_valid(j->png, j->info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(j->png);
    if (depth == 16 && little_endian())
        png_set_swap(j->png); /* PNG is big-endian; p2_image's u16 is the host's */
    /* an interlaced file is read whole: libpng combines its seven passes */
    (void)png_set_interlace_handling(j->png);
    png_read_update_info(j->png, j->info);
    j->im = image_alloc(w, h, png_get_channels(j->png, j->info),
                        png_get_bit_depth(j->png, j->info) == 16 ? P2_SAMPLE_U16 : P2_SAMPLE_U8);
    j->rows = malloc(h * sizeof *j->rows);
    if (!j->im.data || !j->rows) {
        fprintf(stderr, "p2geom: %s: out of memory\n", j->src->path);
        j->status = CLI_FAIL;
        return -1;
    }
    for (size_t y = 0; y < h; y++)
        j->rows[y] = (png_bytep)j->im.data + y * j->im.stride;
    png_read_image(j->png, j->rows);
    png_read_end(j->png, NULL);
    return 0;
}

int image_png_read(p2_image *im, const struct image_source *src)
{
    struct png_job j;
    memset(&j, 0, sizeof j);
    j.f = src->f;
    j.src = src;
    j.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &j, on_error, on_warning);
    j.info = j.png ? png_create_info_struct(j.png) : NULL;
    int rc = 0;
    if (!j.info) {
        fprintf(stderr, "p2geom: %s: out of memory\n", src->path);
        rc = CLI_FAIL;
    } else if (decode(&j) != 0) {
        rc = j.status ? j.status
                      : image_error(src->path, "not a readable PNG file (%s)",
                                    j.msg[0] ? j.msg : "corrupt");
    }
    png_destroy_read_struct(&j.png, &j.info, NULL);
    free(j.rows);
    if (rc != 0) {
        free(j.im.data);
        return rc;
    }
    *im = j.im;
    return 0;
}

/* the writes go through here, so that a failed one keeps its errno */
static void write_data(png_structp png, png_bytep data, size_t n)
{
    struct png_job *j = png_get_io_ptr(png);
    if (fwrite(data, 1, n, j->f) != n) {
        j->err = errno;
        png_error(png, "write error");
    }
}

static void flush_data(png_structp png)
{
    struct png_job *j = png_get_io_ptr(png);
    if (fflush(j->f) != 0) {
        j->err = errno;
        png_error(png, "write error");
    }
}

/* Unfiltered rows, a fixed compression level: the same pixels give the
 * same file, and a file is simple to decode (tests/check_docs_images.py). */
static int encode(struct png_job *j)
{
    if (setjmp(png_jmpbuf(j->png)))
        return -1;
    static const int types[5] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                 PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    const p2_image *im = &j->im;
    png_set_write_fn(j->png, j, write_data, flush_data);
    png_set_IHDR(j->png, j->info, (png_uint_32)im->width, (png_uint_32)im->height,
                 im->type == P2_SAMPLE_U16 ? 16 : 8, types[im->channels], PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(j->png, 0, PNG_FILTER_NONE);
    png_set_compression_level(j->png, 6);
    png_write_info(j->png, j->info);
    if (im->type == P2_SAMPLE_U16 && little_endian())
        png_set_swap(j->png);
    for (size_t y = 0; y < im->height; y++)
        png_write_row(j->png, (png_const_bytep)im->data + y * im->stride);
    png_write_end(j->png, NULL);
    return 0;
}

int image_png_write(FILE *f, const p2_image *im, int *err, char why[200])
{
    struct png_job j;
    memset(&j, 0, sizeof j);
    j.f = f;
    j.im = *im; /* borrowed, not freed here */
    j.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &j, on_error, on_warning);
    j.info = j.png ? png_create_info_struct(j.png) : NULL;
    int rc = j.info ? encode(&j) : (j.err = ENOMEM, -1);
    png_destroy_write_struct(&j.png, &j.info);
    *err = j.err;
    snprintf(why, 200, "%s", j.msg);
    return rc;
}
