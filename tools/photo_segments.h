/* photo_segments.h — a picture's grey and its line segments for the
 * automatic rectification (p2geom rectify --auto, demo --image). */
#ifndef P2_PHOTO_SEGMENTS_H
#define P2_PHOTO_SEGMENTS_H

#include <stddef.h>

#include "p2geom.h"

/* The grey of the picture im as p2_line_segments reads it: a one-channel
 * picture as it is (*g = *im, 0); colour by the Rec. 601 luma weights
 * (alpha left out) as a new f32 picture of 0..1 (1: free g->data); -1 when
 * out of memory. */
int photo_grey(p2_image *g, const p2_image *im);

/* The segments of the picture im (colour read as grey by the Rec. 601
 * luma weights) as n malloc'd rows of x1, y1, x2, y2 in *seg (free it):
 * p2_line_segments with its defaults.  A CLI_* status; messages name cmd. */
int photo_segments(double **seg, size_t *n, const char *cmd, const p2_image *im);

#endif
