/* image_io.h — picture files for the image subcommands: PNG through libpng
 * (when the tool is built with it), binary PGM/PPM (P5, P6) with no
 * library.  The library itself knows no file format. */
#ifndef P2_IMAGE_IO_H
#define P2_IMAGE_IO_H

#include "p2geom.h"

/* Read path into *im (u8, or u16 for 16-bit files; 1..4 channels; data
 * malloc'd, free it).  0 on success; otherwise a message naming the file
 * goes to stderr and CLI_USAGE (unreadable or unsupported file) or
 * CLI_FAIL (out of memory) is returned. */
int image_read(p2_image *im, const char *path);

/* Write a u8 or u16 image to path: PNG when the name ends in .png, PGM/PPM
 * for .pgm/.ppm/.pnm (1 or 3 channels).  Same returns as image_read. */
int image_write(const char *path, const p2_image *im);

/* A zeroed w x h image (data NULL when it cannot be allocated). */
p2_image image_alloc(size_t w, size_t h, int channels, int type);

#endif
