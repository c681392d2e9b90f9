/* image_cli.h — what p2geom rectify, warp and demo --image share: their
 * option values and the warp of one file into another. */
#ifndef P2_IMAGE_CLI_H
#define P2_IMAGE_CLI_H

#include <stddef.h>

#include "p2geom.h"

/* exactly n finite numbers separated by commas; 0 on success */
int parse_list(double *out, size_t n, const char *s);

/* "WxH" with 1 <= W, H <= 2^30; 0 on success */
int parse_size(size_t size[2], const char *s);

/* --interp's choices (NULL-ended) and the enum p2_interp of each */
enum { IMAGE_CLI_NEAREST, IMAGE_CLI_BILINEAR, IMAGE_CLI_BICUBIC };
extern const char *const image_cli_interp_names[];
extern const int image_cli_interp[];

/* Read in, warp it under h (source -> destination) into a picture of its
 * type and of the given size (0 x 0: in's, written back), write out.  A
 * CLI_* status; messages name cmd. */
int warp_file(const char *cmd, const char *in, const char *out, const p2_mat3 *h,
              size_t size[2], int interp);

/* "OUT: WxH", or with json one object with the output, its size and h
 * (when not NULL) */
void image_cli_report(const char *out, const size_t size[2], const p2_mat3 *h, int json);

/* Warp src into a new picture dst of the given size: a CLI_* status. */
int warp_image(p2_image *dst, const char *cmd, const p2_image *src, const p2_mat3 *h,
               const size_t size[2], int interp);

/* p2geom demo --image DIR (demo_image.c): a CLI_* status */
int demo_image(const char *dir);

/* its pictures of the automatic rectification of the facade (demo_auto.c) */
int demo_auto(const char *dir, const p2_image *facade);

#endif
