/*
 * segments.h — the line segment detector's private interface: the
 * level-line field of the detector's image and the steps of the LSD
 * method of Grompone von Gioi, Jakubowicz, Morel and Randall ("LSD: a Line
 * Segment Detector", IPOL 2012), which the three files share:
 *
 *   segments.c         the public entry points: the checks, the workspace,
 *                      the Gaussian resampling, the gradient and the
 *                      pseudo-ordering of the pixels, the main loop;
 *   segments_region.c  region growing, the rectangle of a region, the
 *                      density refinement and the rectangle improvement;
 *   segments_nfa.c     the number of false alarms of a rectangle.
 *
 * Coordinates here are those of the gradient grid: grid point (x, y) is
 * the corner shared by pixels (x, y) .. (x + 1, y + 1) of the resampled
 * image, where the 2 x 2 gradient is taken.
 */
#ifndef P2_SEGMENTS_H
#define P2_SEGMENTS_H

#include <stdint.h>

/* the paper's constants (LSD §2): the angle tolerance tau = pi / 8, the
 * quantisation error q = 2 grey levels of the gradient, the density of a
 * rectangle's region D = 0.7, 1024 bins of the pseudo-ordering; the
 * number of precisions tried per rectangle, 11, is in the tests' count */
#define P2_SEG_TAU (P2_PI / 8.0)
#define P2_SEG_Q 2.0
#define P2_SEG_DENSITY 0.7
#define P2_SEG_BINS 1024

/* the level-line field: for each grid point the unit vector of the
 * level line, (-gy, gx) / |g| (pointing along the edge with the brighter
 * side on its left), and |g|; used[i] != 0 for a point already in a
 * region or whose gradient is below the threshold (or undefined), and
 * used[-w - 1 .. -1] are used too (a row before the first) */
typedef struct p2__field {
    size_t w, h;          /* grid points per row and rows */
    const float *dir;     /* 2 w h: (lx, ly) */
    const float *norm;    /* w h: |g| */
    unsigned char *used;
    int32_t *rx, *ry;     /* room for w h region points */
    double log_nt;        /* log10 of the number of tests, 11 (w h)^(5/2) */
} p2__field;

/* an oriented rectangle: the centre line (x1, y1) -> (x2, y2), of unit
 * direction (dx, dy), its width, and the angle tolerance prec (radians)
 * with the probability p = prec / pi of a point aligned by chance */
typedef struct p2__rect {
    double x1, y1, x2, y2, width;
    double cx, cy, dx, dy;
    double prec, p;
} p2__rect;

/* the small helpers of the detector's loops, inline: its numbers are
 * grid coordinates below 2^24 and sums of unit vectors, never NaN, so the
 * plain compare and the plain square root do (no fmin, fmax or hypot
 * calls in the loops) */
static inline double p2__seg_min(double a, double b) { return a < b ? a : b; }
static inline double p2__seg_max(double a, double b) { return a > b ? a : b; }
static inline double p2__seg_len(double x, double y) { return sqrt(x * x + y * y); }

/* -log10 NFA of n points of which k aligned, at probability p: the tail
 * of the binomial law times the number of tests */
double p2__seg_nfa(size_t n, size_t k, double p, double log_nt);

/* -log10 NFA of a rectangle over the field */
double p2__seg_rect_nfa(const p2__field *f, const p2__rect *r);

/* the segment grown from seed point (x, y): 1 and the rectangle and its
 * -log10 NFA when it is one (the region's points stay used), 0 when not */
int p2__seg_detect(const p2__field *f, int32_t x, int32_t y, size_t min_size,
                   double log_eps, p2__rect *rect, double *score);

#endif /* P2_SEGMENTS_H */
