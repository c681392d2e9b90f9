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

/* the --interp choices, NULL-ended, and the enum p2_interp of choice i */
extern const char *const image_interp_names[];
int image_interp(int i);

/* Read in, warp it under h (source -> destination) into a w x h picture of
 * its type, write out.  A CLI_* status; messages name cmd. */
int warp_file(const char *cmd, const char *in, const char *out, const p2_mat3 *h,
              const size_t size[2], int interp);

/* Warp src into a new picture dst of the given size: a CLI_* status. */
int warp_image(p2_image *dst, const char *cmd, const p2_image *src, const p2_mat3 *h,
               const size_t size[2], int interp);

/* p2geom demo --image DIR (demo_image.c): a CLI_* status */
int demo_image(const char *dir);

#endif
