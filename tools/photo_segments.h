/* photo_segments.h — a picture's grey and its line segments for the
 * automatic rectification (p2geom rectify --auto, demo --image). */
#ifndef P2_PHOTO_SEGMENTS_H
#define P2_PHOTO_SEGMENTS_H

#include <stddef.h>

#include "p2geom.h"

/* The segments of the picture im (colour read as grey by the Rec. 601
 * luma weights) as n malloc'd rows of x1, y1, x2, y2 in *seg (free it):
 * p2_line_segments with its defaults.  A CLI_* status; messages name cmd. */
int photo_segments(double **seg, size_t *n, const char *cmd, const p2_image *im);

#endif
