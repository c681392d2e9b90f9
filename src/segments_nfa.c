/*
 * segments_nfa.c — the number of false alarms of a rectangle (LSD §2.7):
 * under the a-contrario model every point's level-line
 * angle is uniform and independent, so a point is aligned with the
 * rectangle to within prec with probability p = prec / pi, and k aligned
 * points among n are at least as unlikely as the binomial tail
 *
 *     B(n, k, p) = sum_{j >= k} C(n, j) p^j (1 - p)^(n - j).
 *
 * With N_T = 11 (w h)^(5/2) tests (rectangles of the w x h grid, 11
 * precisions), NFA = N_T B(n, k, p), and a rectangle with NFA <= eps is
 * a detection, eps expected in noise.
 */
#include "internal.h"
#include "segments.h"

#define LN10 2.30258509299404568402

/* log10 of the binomial tail B(n, k, p), 0 < p < 1, k <= n: the first
 * term by the log-gamma function, the others by the ratio of two
 * consecutive terms, (n - j) / (j + 1) p / (1 - p), summed until the
 * ratio is below 1 and the geometric bound of the rest below 1e-12 of
 * the sum */
static double log10_tail(size_t n, size_t k, double p)
{
    if (k == 0)
        return 0.0;
    double dn = (double)n, dk = (double)k;
    double first = (lgamma(dn + 1.0) - lgamma(dk + 1.0) - lgamma(dn - dk + 1.0)) / LN10
                   + dk * log10(p) + (dn - dk) * log10(1.0 - p);
    double q = p / (1.0 - p), term = 1.0, sum = 1.0;
    for (size_t j = k; j < n; j++) {
        double ratio = (double)(n - j) / (double)(j + 1) * q;
        term *= ratio;
        sum += term;
        if (ratio < 1.0 && term * ratio / (1.0 - ratio) < 1e-12 * sum)
            break;
    }
    double t = first + log10(sum);
    return t > 0.0 ? 0.0 : t;
}

double p2__seg_nfa(size_t n, size_t k, double p, double log_nt)
{
    if (n == 0)
        return -log_nt;
    return -(log_nt + log10_tail(n, k, p));
}

/*
 * The grid points inside the rectangle, column by column: the corners are
 * the ends of the centre line moved by +-width / 2 along the normal, and a
 * column x meets the convex quadrilateral in [lo, hi], the extremes of
 * the edges' heights there.  Points outside the grid are not counted.
 * The ends of a region's rectangle pass through its extreme points, so a
 * point on the boundary is in (to EDGE_SLACK, far above the rounding of
 * coordinates below 2^24): where rounding puts it must not matter.
 */
#define EDGE_SLACK 1e-7
double p2__seg_rect_nfa(const p2__field *f, const p2__rect *r)
{
    double nx = -r->dy * 0.5 * r->width, ny = r->dx * 0.5 * r->width;
    double c[4][2] = {{r->x1 - nx, r->y1 - ny}, {r->x2 - nx, r->y2 - ny},
                      {r->x2 + nx, r->y2 + ny}, {r->x1 + nx, r->y1 + ny}};
    double xmin = c[0][0], xmax = c[0][0];
    for (int i = 1; i < 4; i++) {
        xmin = p2__seg_min(xmin, c[i][0]);
        xmax = p2__seg_max(xmax, c[i][0]);
    }
    const double ux = r->dx, uy = r->dy, cp = cos(r->prec);
    long x0 = (long)ceil(xmin - EDGE_SLACK), x1 = (long)floor(xmax + EDGE_SLACK);
    if (x0 < 0)
        x0 = 0;
    if (x1 > (long)f->w - 1)
        x1 = (long)f->w - 1;
    size_t n = 0, k = 0;
    for (long x = x0; x <= x1; x++) {
        double lo = INFINITY, hi = -INFINITY, dxx = (double)x;
        for (int i = 0; i < 4; i++) {
            const double *a = c[i], *b = c[(i + 1) & 3];
            double amin = p2__seg_min(a[0], b[0]), amax = p2__seg_max(a[0], b[0]);
            if (dxx < amin - EDGE_SLACK || dxx > amax + EDGE_SLACK)
                continue;
            if (amax - amin <= EDGE_SLACK) {
                lo = p2__seg_min(lo, p2__seg_min(a[1], b[1]));
                hi = p2__seg_max(hi, p2__seg_max(a[1], b[1]));
            } else {
                double t = p2__seg_min(p2__seg_max((dxx - a[0]) / (b[0] - a[0]), 0.0), 1.0);
                double y = a[1] + t * (b[1] - a[1]);
                lo = p2__seg_min(lo, y);
                hi = p2__seg_max(hi, y);
            }
        }
        if (!(lo <= hi))
            continue;
        long y0 = (long)ceil(lo - EDGE_SLACK), y1 = (long)floor(hi + EDGE_SLACK);
        if (y0 < 0)
            y0 = 0;
        if (y1 > (long)f->h - 1)
            y1 = (long)f->h - 1;
        for (long y = y0; y <= y1; y++) {
            size_t i = (size_t)y * f->w + (size_t)x;
            const float *d = f->dir + 2 * i;
            n++;
            /* an undefined point has the zero vector: never aligned */
            k += (double)d[0] * ux + (double)d[1] * uy >= cp && (d[0] != 0.0f || d[1] != 0.0f);
        }
    }
    return p2__seg_nfa(n, k, r->p, f->log_nt);
}
