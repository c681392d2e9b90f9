/* image_formats.h — what the readers and writers of image_io.c,
 * image_png.c and image_jpeg.c share (internal to the tool). */
#ifndef P2_IMAGE_FORMATS_H
#define P2_IMAGE_FORMATS_H

#include <stdio.h>

#include "p2geom.h"

/* An open input file and what a reader must respect. */
struct image_source {
    FILE *f;
    const char *path;
    long long size;    /* the file's bytes; -1 when it is no regular file */
    size_t max_pixels; /* the largest picture accepted */
};

/* "p2geom: PATH: " and the formatted message on stderr; CLI_USAGE. */
int image_error(const char *path, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* 0 when a declared w x h picture is within src's pixel limit, else
 * CLI_USAGE after a message that names the limit and --max-pixels. */
int image_check_pixels(const struct image_source *src, size_t w, size_t h);

/* 0 when src can hold `need` bytes of samples, stored at most `ratio`
 * times smaller (1 for raw samples), else CLI_USAGE after a message; a
 * source of unknown size passes. */
int image_check_bytes(const struct image_source *src, size_t w, size_t h, double need,
                      double ratio, const char *what);

/* Each reader: 0, CLI_USAGE or CLI_FAIL, with the message given; *im set
 * on success only.  Each writer: 0, or -1 with *err an errno value (0 when
 * none is known) and why a short reason ("" when none). */
int image_pnm_read(p2_image *im, const struct image_source *src);
int image_pnm_write(FILE *f, const p2_image *im, int *err, char why[200]);
#ifdef P2_HAVE_PNG
int image_png_read(p2_image *im, const struct image_source *src);
int image_png_write(FILE *f, const p2_image *im, int *err, char why[200]);
#endif
#ifdef P2_HAVE_JPEG
int image_jpeg_read(p2_image *im, const struct image_source *src);
int image_jpeg_write(FILE *f, const p2_image *im, int quality, int *err, char why[200]);
#endif

#endif
