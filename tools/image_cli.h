/* image_cli.h — what p2geom rectify, warp and demo --image share: their
 * option values and the warp of one file into another. */
#ifndef P2_IMAGE_CLI_H
#define P2_IMAGE_CLI_H

#include <stddef.h>

#include "cli_args.h"
#include "p2geom.h"

/* exactly n finite numbers separated by commas or white space
 * ("x,y,x,y", "x y x y", "x,y x,y"); 0 on success */
int parse_list(double *out, size_t n, const char *s);

/* "WxH" with 1 <= W, H <= 2^30; 0 on success */
int parse_size(size_t size[2], const char *s);

/* --interp's choices (NULL-ended) and the enum p2_interp of each */
enum { IMAGE_CLI_NEAREST, IMAGE_CLI_BILINEAR, IMAGE_CLI_BICUBIC };
extern const char *const image_cli_interp_names[];
extern const int image_cli_interp[];

/* --border's choices, the words of p2_warp_options.border and of the
 * Python binding's warp(border=...), and the enum p2_border of each */
extern const char *const image_cli_border_names[];
extern const int image_cli_border[];

/*
 * The options that warp and rectify share, declared once: in a
 * subcommand's table, IMAGE_CLI_OPTIONS(&io) gives --border, --fill,
 * --max-pixels and --quality; image_cli_check(&io, cmd) then parses their
 * values (CLI_CONTINUE, or CLI_USAGE after a message naming the option).
 */
struct image_cli_options {
    int border; /* an index into image_cli_border_names */
    const char *fill_arg, *max_pixels_arg, *quality_arg;
    /* set by image_cli_check */
    double fill[4];
    size_t n_fill; /* 0: no --fill (0 in every channel) */
    size_t max_pixels;
    int quality;
};

#define IMAGE_CLI_OPTIONS(io)                                                                   \
    CLI_CHOICE("--border", &(io)->border, image_cli_border_names,                               \
               "what OUT shows where its preimage is outside IN (default constant)"),               \
    CLI_STRING("--fill", &(io)->fill_arg, "V[,V...]",                                           \
               "the constant border: one value, or one per channel of IN (default 0)"),        \
    CLI_STRING("--max-pixels", &(io)->max_pixels_arg, "N",                                      \
               "the largest picture read or written (default 268435456 = 2^28)"),             \
    CLI_STRING("--quality", &(io)->quality_arg, "Q",                                            \
               "the quality of a JPEG OUT, 1 to 100 (default 92)")

/* A zeroed struct image_cli_options: the defaults. */
#define IMAGE_CLI_DEFAULTS {0, NULL, NULL, NULL, {0, 0, 0, 0}, 0, 0, 0}

int image_cli_check(struct image_cli_options *io, const char *cmd);

/* 0 when a WxH output is within the pixel limit, else CLI_USAGE after a
 * message that names what (e.g. "--size 100000x100000") and the limit. */
int image_cli_check_size(const char *cmd, const char *what, const size_t size[2],
                         size_t max_pixels);

/* Read in, warp it under h (source -> destination) into a picture of its
 * type and of the given size (0 x 0: in's, written back), write out, with
 * the border, fill, pixel limit and quality of io (NULL: the defaults).  A
 * CLI_* status; messages name cmd. */
int warp_file_io(const char *cmd, const char *in, const char *out, const p2_mat3 *h,
                 size_t size[2], int interp, const struct image_cli_options *io);

/* The same with the defaults. */
int warp_file(const char *cmd, const char *in, const char *out, const p2_mat3 *h,
              size_t size[2], int interp);

/* "OUT: WxH", or with json one object with the output, its size and h
 * (when not NULL) */
void image_cli_report(const char *out, const size_t size[2], const p2_mat3 *h, int json);

/* Warp src into a new picture dst of the given size under the border and
 * fill of io (NULL: constant, 0): a CLI_* status. */
int warp_image_io(p2_image *dst, const char *cmd, const p2_image *src, const p2_mat3 *h,
                  const size_t size[2], int interp, const struct image_cli_options *io);

/* The same with the defaults. */
int warp_image(p2_image *dst, const char *cmd, const p2_image *src, const p2_mat3 *h,
               const size_t size[2], int interp);

/* p2geom demo --image DIR (demo_image.c): a CLI_* status */
int demo_image(const char *dir);

/* Write im as DIR/NAME.png (DIR/NAME.ppm without libpng) and say so on
 * stdout: a CLI_* status (the demos' pictures, demo_image.c). */
int demo_write_named(const char *dir, const char *name, const p2_image *im);

/* Draw the segment s = (x1, y1, x2, y2) into the u8 RGB picture im in the
 * colour rgb: one dot per pixel step along its longer axis, two pixels
 * thick, clipped to the picture. */
void image_draw_segment(p2_image *im, const double *s, const unsigned char rgb[3]);

/* its pictures of the automatic rectification of the facade (demo_auto.c) */
int demo_auto(const char *dir, const p2_image *facade);

#endif
