/* image_io.h — picture files for the image subcommands: PNG through libpng
 * and JPEG through libjpeg (libjpeg-turbo), each when the tool is built
 * with it, binary PGM/PPM (P5, P6) with no library.  The library itself
 * knows no file format.
 *
 * The readers distrust their input: a declared size is checked against a
 * pixel limit and against what the file can hold before anything is
 * allocated; a corrupt or truncated file is an error, never a partial
 * picture.  The writer is atomic: a temporary file next to the output,
 * renamed over it once complete; on failure nothing is left behind. */
#ifndef P2_IMAGE_IO_H
#define P2_IMAGE_IO_H

#include "p2geom.h"

/* The default largest picture read or made, in pixels (16384 x 16384):
 * --max-pixels raises or lowers it (p2geom(1)). */
#define IMAGE_MAX_PIXELS ((size_t)1 << 28)

/* The default JPEG quality of the writer (1..100). */
#define IMAGE_JPEG_QUALITY 92

/* Read path into *im (u8, or u16 for 16-bit PNG and PGM/PPM files; 1..4
 * channels; data malloc'd, free it), refusing a picture of more than
 * max_pixels pixels.  A JPEG is turned as its EXIF orientation says: *im
 * is the picture as it is displayed.  0 on success; otherwise a message
 * naming the file goes to stderr and CLI_USAGE (unreadable, corrupt,
 * truncated, too large or unsupported file) or CLI_FAIL (out of memory)
 * is returned. */
int image_read_max(p2_image *im, const char *path, size_t max_pixels);

/* The same within IMAGE_MAX_PIXELS. */
int image_read(p2_image *im, const char *path);

/* Write a u8 or u16 image to path: PNG when the name ends in .png, JPEG
 * for .jpg/.jpeg (8-bit, 1 or 3 channels, at quality 1..100; 0 is
 * IMAGE_JPEG_QUALITY), PGM/PPM for .pgm/.ppm/.pnm (1 or 3 channels).  An
 * existing regular file is replaced atomically; a path that names a device
 * or a pipe is written in place.  0, CLI_USAGE (a name or picture that
 * cannot be written) or CLI_FAIL (the write failed: no file is left). */
int image_write_q(const char *path, const p2_image *im, int quality);

/* The same at IMAGE_JPEG_QUALITY. */
int image_write(const char *path, const p2_image *im);

/* 0 when path's name is one image_write writes (checked before any work),
 * else CLI_USAGE after the message. */
int image_write_name_ok(const char *path);

/* 0 when a w x h picture (w, h >= 1) has at most max_pixels pixels. */
int image_size_ok(size_t w, size_t h, size_t max_pixels);

/* A zeroed w x h image (data NULL when it cannot be allocated). */
p2_image image_alloc(size_t w, size_t h, int channels, int type);

#endif
