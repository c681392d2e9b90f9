/*
 * segments_region.c — from a seed point to a validated rectangle (LSD
 * §2.4–2.9): the line-support region grown over the
 * level-line field, the rectangle that approximates it, the refinement
 * of a region too sparse for its rectangle, and the improvement of the
 * rectangle's NFA by finer precisions and thinner widths.
 */
#include "internal.h"
#include "segments.h"

/* ---- region growing (LSD §2.4) -------------------------------------- */

typedef struct region {
    size_t n;             /* points */
    double sx, sy;        /* the sum of their level-line vectors */
    double ux, uy;        /* its direction: the region's angle */
} region;

/* the 8-connected region of points aligned with the region's angle to
 * within prec, grown from (x, y); the angle is updated as points join.
 * A region's points are defined, so never in the last row or column,
 * which are used, as is the row before the first (p2__field.used): the
 * neighbours by their offsets in the grid need no bounds (a step left of
 * column 0 lands on the last column of the row above, used). */
static void grow(const p2__field *f, region *g, int32_t x, int32_t y, double prec)
{
    const float cp = (float)cos(prec);
    const ptrdiff_t w = (ptrdiff_t)f->w;
    const ptrdiff_t off[8] = {-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1};
    static const int8_t ox[8] = {-1, 0, 1, -1, 1, -1, 0, 1}, oy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
    unsigned char *used = f->used;
    const float *dir = f->dir;
    size_t s = (size_t)y * f->w + (size_t)x;
    f->rx[0] = x, f->ry[0] = y;
    used[s] = 1;
    size_t n = 1;
    double sx = dir[2 * s], sy = dir[2 * s + 1];
    double r = p2__seg_len(sx, sy);
    g->ux = sx / r, g->uy = sy / r;
    float ux = (float)g->ux, uy = (float)g->uy;
    for (size_t i = 0; i < n; i++) {
        int32_t px = f->rx[i], py = f->ry[i];
        ptrdiff_t p = (ptrdiff_t)py * w + px;
        for (int k = 0; k < 8; k++) {
            ptrdiff_t q = p + off[k];
            if (used[q])
                continue;
            const float *d = dir + 2 * q;
            if (d[0] * ux + d[1] * uy < cp)
                continue;
            used[q] = 1;
            f->rx[n] = px + ox[k], f->ry[n] = py + oy[k];
            n++;
            sx += d[0], sy += d[1];
            r = p2__seg_len(sx, sy);
            if (r > 0.0) {
                g->ux = sx / r, g->uy = sy / r;
                ux = (float)g->ux, uy = (float)g->uy;
            }
        }
    }
    g->n = n, g->sx = sx, g->sy = sy;
}

static void release(const p2__field *f, size_t from, size_t to)
{
    for (size_t i = from; i < to; i++)
        f->used[(size_t)f->ry[i] * f->w + (size_t)f->rx[i]] = 0;
}

/* ---- the rectangle of a region (LSD §2.5) --------------------------- */

/* the centre of mass of the points weighted by |g|, the direction of the
 * largest eigenvector of their weighted second moment (oriented as the
 * region's angle), and the extent of the points along and across it */
static void rect_of(const p2__field *f, const region *g, p2__rect *r)
{
    double sw = 0.0, cx = 0.0, cy = 0.0;
    for (size_t i = 0; i < g->n; i++) {
        double wt = f->norm[(size_t)f->ry[i] * f->w + (size_t)f->rx[i]];
        sw += wt, cx += wt * f->rx[i], cy += wt * f->ry[i];
    }
    cx /= sw, cy /= sw;
    double mxx = 0.0, myy = 0.0, mxy = 0.0;
    for (size_t i = 0; i < g->n; i++) {
        double wt = f->norm[(size_t)f->ry[i] * f->w + (size_t)f->rx[i]];
        double ex = f->rx[i] - cx, ey = f->ry[i] - cy;
        mxx += wt * ex * ex, myy += wt * ey * ey, mxy += wt * ex * ey;
    }
    double theta = 0.5 * atan2(2.0 * mxy, mxx - myy);
    double dx = cos(theta), dy = sin(theta);
    if (dx * g->ux + dy * g->uy < 0.0)
        dx = -dx, dy = -dy;
    double lmin = 0.0, lmax = 0.0, wmin = 0.0, wmax = 0.0;
    for (size_t i = 0; i < g->n; i++) {
        double ex = f->rx[i] - cx, ey = f->ry[i] - cy;
        double l = ex * dx + ey * dy, t = -ex * dy + ey * dx;
        lmin = p2__seg_min(lmin, l), lmax = p2__seg_max(lmax, l);
        wmin = p2__seg_min(wmin, t), wmax = p2__seg_max(wmax, t);
    }
    r->x1 = cx + lmin * dx, r->y1 = cy + lmin * dy;
    r->x2 = cx + lmax * dx, r->y2 = cy + lmax * dy;
    r->width = p2__seg_max(wmax - wmin, 1.0);
    r->cx = cx, r->cy = cy, r->dx = dx, r->dy = dy;
    r->prec = P2_SEG_TAU, r->p = P2_SEG_TAU / P2_PI;
}

static double density(const region *g, const p2__rect *r)
{
    double len = p2__seg_len(r->x2 - r->x1, r->y2 - r->y1);
    return (double)g->n / (p2__seg_max(len, 1.0) * r->width);
}

/* ---- refinement (LSD §2.6) ------------------------------------------ */

/* shrink the region to the points within a radius of the seed, by 3/4
 * at a time, until the rectangle's density is reached; 0 when fewer than
 * two points remain */
static int shrink(const p2__field *f, region *g, p2__rect *r)
{
    int32_t sx = f->rx[0], sy = f->ry[0];
    double rad = p2__seg_max(p2__seg_len(r->x1 - sx, r->y1 - sy), p2__seg_len(r->x2 - sx, r->y2 - sy));
    while (density(g, r) < P2_SEG_DENSITY) {
        rad *= 0.75;
        size_t keep = 0;
        g->sx = g->sy = 0.0;
        for (size_t i = 0; i < g->n; i++) {
            int32_t x = f->rx[i], y = f->ry[i];
            size_t q = (size_t)y * f->w + (size_t)x;
            if (p2__seg_len(x - sx, y - sy) <= rad) {
                f->rx[keep] = x, f->ry[keep] = y;
                g->sx += f->dir[2 * q], g->sy += f->dir[2 * q + 1];
                keep++;
            } else {
                f->used[q] = 0;
            }
        }
        g->n = keep;
        if (keep < 2)
            return 0;
        double m = p2__seg_len(g->sx, g->sy);
        if (m > 0.0)
            g->ux = g->sx / m, g->uy = g->sy / m;
        rect_of(f, g, r);
    }
    return 1;
}

/* a region too sparse for its rectangle (density < D) is grown again
 * with the tolerance twice the spread of the angles near its seed, then
 * shrunk about the seed if still too sparse */
static int refine(const p2__field *f, region *g, p2__rect *r)
{
    if (density(g, r) >= P2_SEG_DENSITY)
        return 1;
    int32_t sx = f->rx[0], sy = f->ry[0];
    size_t s = (size_t)sy * f->w + (size_t)sx;
    double ax = f->dir[2 * s], ay = f->dir[2 * s + 1];
    double sum = 0.0, sum2 = 0.0;
    size_t m = 0;
    for (size_t i = 0; i < g->n; i++) {
        int32_t x = f->rx[i], y = f->ry[i];
        if (p2__seg_len(x - sx, y - sy) < r->width) {
            size_t q = (size_t)y * f->w + (size_t)x;
            double bx = f->dir[2 * q], by = f->dir[2 * q + 1];
            double a = atan2(ax * by - ay * bx, ax * bx + ay * by);
            sum += a, sum2 += a * a;
            m++;
        }
    }
    double mean = sum / (double)m;
    double tau = 2.0 * sqrt(p2__seg_max(sum2 / (double)m - mean * mean, 0.0));
    release(f, 0, g->n);
    grow(f, g, sx, sy, tau);
    if (g->n < 2)
        return 0;
    rect_of(f, g, r);
    return density(g, r) >= P2_SEG_DENSITY || shrink(f, g, r);
}

/* ---- rectangle improvement (LSD §2.9) ------------------------------- */

static void keep_if_better(p2__rect *best, double *score, const p2__field *f, const p2__rect *t)
{
    double s = p2__seg_rect_nfa(f, t);
    if (s > *score)
        *best = *t, *score = s;
}

/* finer precisions, a thinner rectangle, one side then the other moved
 * in, finer precisions again; each step kept when it lowers the NFA */
static double improve(const p2__field *f, p2__rect *r, double log_eps)
{
    const double delta = 0.5;
    double score = p2__seg_rect_nfa(f, r);
    if (score > log_eps)
        return score;
    p2__rect t = *r;
    for (int i = 0; i < 5; i++) {
        t.p *= 0.5, t.prec = t.p * P2_PI;
        keep_if_better(r, &score, f, &t);
    }
    if (score > log_eps)
        return score;
    t = *r;
    for (int i = 0; i < 5 && t.width - delta >= 0.5; i++) {
        t.width -= delta;
        keep_if_better(r, &score, f, &t);
    }
    if (score > log_eps)
        return score;
    for (int side = -1; side <= 1; side += 2) {
        t = *r;
        for (int i = 0; i < 5 && t.width - delta >= 0.5; i++) {
            double mx = -t.dy * side * 0.5 * delta, my = t.dx * side * 0.5 * delta;
            t.x1 += mx, t.y1 += my, t.x2 += mx, t.y2 += my;
            t.width -= delta;
            keep_if_better(r, &score, f, &t);
        }
        if (score > log_eps)
            return score;
    }
    t = *r;
    for (int i = 0; i < 5; i++) {
        t.p *= 0.5, t.prec = t.p * P2_PI;
        keep_if_better(r, &score, f, &t);
    }
    return score;
}

/* ---- one seed -------------------------------------------------------- */

int p2__seg_detect(const p2__field *f, int32_t x, int32_t y, size_t min_size,
                   double log_eps, p2__rect *rect, double *score)
{
    region g;
    grow(f, &g, x, y, P2_SEG_TAU);
    if (g.n < min_size || g.n < 2)
        return 0;
    rect_of(f, &g, rect);
    if (!refine(f, &g, rect))
        return 0;
    *score = improve(f, rect, log_eps);
    return *score > log_eps;
}
