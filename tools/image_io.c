/* image_io.c — PNG (libpng) and binary PGM/PPM files for the image
 * subcommands. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "image_io.h"

#ifdef P2_HAVE_PNG
#  include <png.h>
#endif

static size_t sample_bytes(int type) { return type == P2_SAMPLE_U16 ? 2 : 1; }

p2_image image_alloc(size_t w, size_t h, int channels, int type)
{
    p2_image im = {w, h, w * (size_t)channels * sample_bytes(type), channels, type, NULL};
    if (w && h && w <= ((size_t)1 << 30) && h <= ((size_t)1 << 30))
        im.data = calloc(h, im.stride);
    return im;
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    if (n < m)
        return 0;
    for (size_t i = 0; i < m; i++) {
        char c = s[n - m + i];
        if ((c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c) != tail[i])
            return 0;
    }
    return 1;
}

static int io_error(const char *path, const char *why)
{
    fprintf(stderr, "p2geom: %s: %s\n", path, why);
    return CLI_USAGE;
}

/* ---- PGM / PPM ----------------------------------------------------- */

/* the next header number, skipping white space and # comments */
static int pnm_number(FILE *f, unsigned long *v)
{
    int c;
    for (;;) {
        c = fgetc(f);
        if (c == '#')
            while (c != '\n' && c != EOF)
                c = fgetc(f);
        else if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
            break;
    }
    if (c < '0' || c > '9')
        return -1;
    *v = 0;
    while (c >= '0' && c <= '9') {
        if (*v > 100000000ul)
            return -1;
        *v = *v * 10 + (unsigned long)(c - '0');
        c = fgetc(f);
    }
    return 0; /* c, one white space, ends the number */
}

static int pnm_read(p2_image *im, FILE *f, const char *path)
{
    char magic[2];
    unsigned long w, h, maxval;
    if (fread(magic, 1, 2, f) != 2 || magic[0] != 'P' || (magic[1] != '5' && magic[1] != '6'))
        return io_error(path, "not a binary PGM or PPM file (P5, P6)");
    if (pnm_number(f, &w) || pnm_number(f, &h) || pnm_number(f, &maxval)
        || w == 0 || h == 0 || maxval == 0 || maxval > 65535)
        return io_error(path, "bad PGM/PPM header");
    int c = magic[1] == '5' ? 1 : 3, type = maxval > 255 ? P2_SAMPLE_U16 : P2_SAMPLE_U8;
    p2_image r = image_alloc(w, h, c, type);
    if (!r.data)
        return fprintf(stderr, "p2geom: %s: out of memory\n", path), CLI_FAIL;
    size_t n = r.stride * r.height;
    if (fread(r.data, 1, n, f) != n) {
        free(r.data);
        return io_error(path, "truncated PGM/PPM data");
    }
    if (type == P2_SAMPLE_U16) /* big-endian in the file */
        for (size_t i = 0; i < n; i += 2) {
            unsigned char *p = (unsigned char *)r.data + i;
            uint16_t v = (uint16_t)(p[0] << 8 | p[1]);
            memcpy(p, &v, 2);
        }
    *im = r;
    return 0;
}

static int pnm_write(FILE *f, const p2_image *im)
{
    unsigned maxval = im->type == P2_SAMPLE_U16 ? 65535 : 255;
    fprintf(f, "P%c\n%zu %zu\n%u\n", im->channels == 1 ? '5' : '6', im->width, im->height, maxval);
    size_t row = im->width * (size_t)im->channels * sample_bytes(im->type);
    unsigned char *buf = malloc(row);
    if (!buf)
        return CLI_FAIL;
    for (size_t y = 0; y < im->height; y++) {
        const unsigned char *p = (const unsigned char *)im->data + y * im->stride;
        if (im->type == P2_SAMPLE_U16)
            for (size_t i = 0; i < row; i += 2) {
                uint16_t v;
                memcpy(&v, p + i, 2);
                buf[i] = (unsigned char)(v >> 8);
                buf[i + 1] = (unsigned char)(v & 0xff);
            }
        else
            memcpy(buf, p, row);
        if (fwrite(buf, 1, row, f) != row) {
            free(buf);
            return CLI_FAIL;
        }
    }
    free(buf);
    return 0;
}

/* ---- PNG ----------------------------------------------------------- */

#ifdef P2_HAVE_PNG
static int png_read_file(p2_image *im, FILE *f, const char *path)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        return fprintf(stderr, "p2geom: %s: out of memory\n", path), CLI_FAIL;
    }
    p2_image r = {0, 0, 0, 0, 0, NULL};
    png_bytep *rows = NULL;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        free(r.data);
        free(rows);
        return io_error(path, "not a readable PNG file");
    }
    png_init_io(png, f);
    png_read_info(png, info);
    int ct = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
    if (ct == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (ct == PNG_COLOR_TYPE_GRAY && depth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(png);
    if (depth == 16)
        png_set_swap(png); /* host order on little-endian machines */
    png_read_update_info(png, info);
    int c = png_get_channels(png, info);
    r = image_alloc(png_get_image_width(png, info), png_get_image_height(png, info), c,
                    png_get_bit_depth(png, info) == 16 ? P2_SAMPLE_U16 : P2_SAMPLE_U8);
    rows = malloc(r.height * sizeof *rows);
    if (!r.data || !rows)
        png_error(png, "out of memory");
    for (size_t y = 0; y < r.height; y++)
        rows[y] = (png_bytep)r.data + y * r.stride;
    png_read_image(png, rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    free(rows);
    *im = r;
    return 0;
}

/* Unfiltered rows, a fixed compression level: the same pixels give the
 * same file, and a file is simple to decode (tests/check_docs_images.py). */
static int png_write_file(FILE *f, const p2_image *im)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return CLI_FAIL;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return CLI_FAIL;
    }
    static const int types[5] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                 PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)im->width, (png_uint_32)im->height,
                 im->type == P2_SAMPLE_U16 ? 16 : 8, types[im->channels], PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(png, 0, PNG_FILTER_NONE);
    png_set_compression_level(png, 6);
    png_write_info(png, info);
    if (im->type == P2_SAMPLE_U16)
        png_set_swap(png);
    for (size_t y = 0; y < im->height; y++)
        png_write_row(png, (png_const_bytep)im->data + y * im->stride);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}
#endif

/* ---- by name --------------------------------------------------------- */

static int is_png(const char *path) { return ends_with(path, ".png"); }

int image_read(p2_image *im, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return io_error(path, "cannot open");
    unsigned char sig[8] = {0};
    size_t got = fread(sig, 1, 8, f);
    rewind(f);
    int rc;
    if (got == 8 && memcmp(sig, "\x89PNG\r\n\x1a\n", 8) == 0) {
#ifdef P2_HAVE_PNG
        rc = png_read_file(im, f, path);
#else
        rc = io_error(path, "PNG support was not built in (libpng); use PGM/PPM");
#endif
    } else {
        rc = pnm_read(im, f, path);
    }
    fclose(f);
    return rc;
}

int image_write(const char *path, const p2_image *im)
{
    if (im->type == P2_SAMPLE_F32)
        return io_error(path, "only 8- and 16-bit pictures are written");
    int png = is_png(path);
    if (!png && !(ends_with(path, ".pgm") || ends_with(path, ".ppm") || ends_with(path, ".pnm")))
        return io_error(path, "the name must end in .png, .pgm, .ppm or .pnm");
    if (!png && im->channels != 1 && im->channels != 3)
        return io_error(path, "PGM/PPM holds 1 or 3 channels; use PNG");
#ifndef P2_HAVE_PNG
    if (png)
        return io_error(path, "PNG support was not built in (libpng); use PGM/PPM");
#endif
    FILE *f = fopen(path, "wb");
    if (!f)
        return io_error(path, "cannot create");
    int rc = 0;
#ifdef P2_HAVE_PNG
    if (png)
        rc = png_write_file(f, im);
    else
#endif
        rc = pnm_write(f, im);
    if (fclose(f) != 0 || rc != 0) {
        fprintf(stderr, "p2geom: %s: write failed\n", path);
        return CLI_FAIL;
    }
    return 0;
}
