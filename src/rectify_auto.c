/*
 * rectify_auto.c — a photo of a plane to its frontal view from its line
 * segments, with no clicks (HZ §2.7): the plane's two dominant families of
 * parallel lines (p2_vanishing_points), the vanishing line through their
 * vanishing points (affine rectification, HZ §2.7.1), and the metric from
 * the camera (HZ §8.8): with square pixels and the principal point at the
 * centre, the two families assumed orthogonal on the plane give the focal
 * length (HZ example 8.27), and with it the rotation that turns the camera
 * to face the plane.  The assumption is checked: a focal length must exist
 * (f^2 > 0) and be in range, and a second pair of families on the same
 * vanishing line, when there is one, must be orthogonal in that view.
 * Otherwise that second pair gives the metric without the camera (two
 * orthogonal pairs, HZ §2.7.3), and without it the rectification is
 * affine only.
 *
 * The frontal view keeps the photo's orientation: the family nearer the
 * vertical in the photo is made vertical, the photo's down stays down and
 * its right stays right (no mirror), the plane's region (the endpoints of
 * the two families' segments) in front, and the output sized to that
 * region with about its pixel count in the photo.
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "orient.h"
#include "vanishing.h"
#include "warp_internal.h" /* P2_WARP_MAX_SIDE */

#define DEFAULT_THRESHOLD 1.5
#define DEFAULT_MAX_VPS 4
#define DEFAULT_MAX_SCALE 2.0
/* the focal length believed, in units of the photo's larger side */
#define F_MIN 0.1
#define F_MAX 20.0
/* a vanishing point ideal to this, relative to the photo's size: the
 * family is parallel in the photo */
#define TOL_IDEAL P2_TOL_CLASSIFY
/* the share of a family's endpoints allowed on the far side of the
 * vanishing line (segments of another plane, mislabelled) */
#define FAR_SHARE 0.02
/* region points nearer the vanishing line than this share of the median
 * depth ratio are left out of the output's box */
#define DEPTH_SHARE 0.125
/* a third family's vanishing point on the plane's vanishing line: their
 * unit vectors (photo centred, in units of its side) orthogonal to this */
#define TOL_ON_LINE 1e-2
/* a second pair orthogonal in the camera's view: |cos| of their angle
 * below this (half a degree) */
#define TOL_RIGHT 8.7e-3

#define OPTIONS_SIZE (offsetof(p2_rectify_auto_options, seed) + sizeof(unsigned long long))
#define INFO_SIZE (offsetof(p2_rectify_auto_info, families) + sizeof(int))

static void map_h(double y[3], const p2_mat3 *h, const double x[2])
{
    for (int j = 0; j < 3; j++)
        y[j] = h->m[j][0] * x[0] + h->m[j][1] * x[1] + h->m[j][2];
}

/* the 2 x 2 Jacobian of x -> H x at x (row-major) */
static void jacobian(double jac[4], const p2_mat3 *h, const double x[2])
{
    double y[3];
    map_h(y, h, x);
    for (int r = 0; r < 2; r++)
        for (int c = 0; c < 2; c++)
            jac[2 * r + c] = (h->m[r][c] * y[2] - y[r] * h->m[2][c]) / (y[2] * y[2]);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* the endpoints of families a and b: how many lie on the far side of the
 * line l (centred frame) and how many in all */
static void sides(size_t *far, size_t *all, const double l[3], size_t n, const double *seg,
                  const int *lab, int a, int b)
{
    size_t t = 0, pos = 0;
    for (size_t i = 0; i < n; i++) {
        if (lab[i] != a && lab[i] != b)
            continue;
        for (int e = 0; e < 2; e++) {
            double s = l[0] * seg[4 * i + 2 * e] + l[1] * seg[4 * i + 2 * e + 1] + l[2];
            pos += s > 0.0;
            t++;
        }
    }
    *far = pos < t - pos ? pos : t - pos;
    *all = t;
}

/* |cos| of the angle between the directions of the vanishing points a and
 * b after the rectification h (their images are ideal points) */
static double right_angle(const p2_mat3 *h, const double a[3], const double b[3])
{
    double x[3], y[3];
    for (int r = 0; r < 3; r++) {
        x[r] = p2__dot3(h->m[r], a);
        y[r] = p2__dot3(h->m[r], b);
    }
    double nx = hypot(x[0], x[1]), ny = hypot(y[0], y[1]);
    if (!(nx > 0.0 && ny > 0.0))
        return 1.0;
    return fabs(x[0] * y[0] + x[1] * y[1]) / (nx * ny);
}

/*
 * The metric from two orthogonal pairs (a, b) and (c, d) of families, no
 * camera (HZ §2.7.3, example 2.27 after the affine step): h the affine
 * rectification, the four directions there, S = K K^T of the remaining
 * affinity from the two pairs (p2_dual_conic_from_orthogonal_lines_affine),
 * and h replaced by p2_rectify_metric's H of C* = [S 0; 0 0] times h.  0
 * when the pairs give no positive-definite S.
 */
static int pairs_metric(p2_mat3 *h, const double a[3], const double b[3], const double c[3],
                        const double d[3], const double inside[2])
{
    const double *v[4] = {a, b, c, d};
    double lines[12];
    for (int k = 0; k < 4; k++) {
        double y[3];
        for (int r = 0; r < 3; r++)
            y[r] = p2__dot3(h->m[r], v[k]);
        /* the line through the origin in the direction (y1, y2) */
        lines[3 * k] = -y[1], lines[3 * k + 1] = y[0], lines[3 * k + 2] = 0.0;
    }
    p2_mat3 dual, m, r;
    if (p2_dual_conic_from_orthogonal_lines_affine(&dual, 2, lines, P2_TOL_CLASSIFY) != P2_OK)
        return 0;
    double x0[3];
    for (int j = 0; j < 3; j++)
        x0[j] = h->m[j][0] * inside[0] + h->m[j][1] * inside[1] + h->m[j][2];
    const double in2[2] = {x0[0] / x0[2], x0[1] / x0[2]};
    if (p2_rectify_metric(&m, &dual, in2, P2_TOL_CLASSIFY) != P2_OK)
        return 0;
    p2__mul3(&r.m[0][0], &m.m[0][0], &h->m[0][0]);
    *h = r;
    return 1;
}

P2_API int p2_rectify_auto(p2_mat3 *h, size_t size[2], p2_rectify_auto_info *info,
                           int *labels, size_t n,
                           const double *segments, const size_t image_size[2],
                           const p2_rectify_auto_options *opt)
{
    P2_REQUIRE(h && size && info && segments && image_size);
    P2_REQUIRE(info->size >= INFO_SIZE);
    P2_REQUIRE(image_size[0] >= 1 && image_size[1] >= 1);
    P2_REQUIRE(image_size[0] <= P2_WARP_MAX_SIDE && image_size[1] <= P2_WARP_MAX_SIDE);
    double threshold = DEFAULT_THRESHOLD, max_scale = DEFAULT_MAX_SCALE;
    int max_vps = DEFAULT_MAX_VPS, level = P2_RECTIFY_METRIC;
    uint64_t seed = 0;
    if (opt) {
        P2_REQUIRE(opt->size >= OPTIONS_SIZE);
        P2_REQUIRE(opt->threshold == 0.0 || (isfinite(opt->threshold) && opt->threshold > 0.0));
        P2_REQUIRE(opt->max_vps == 0 || (opt->max_vps >= 2 && opt->max_vps <= P2_VP_MAX));
        P2_REQUIRE(opt->level == 0 || opt->level == P2_RECTIFY_AFFINE
                   || opt->level == P2_RECTIFY_METRIC);
        P2_REQUIRE(opt->max_scale == 0.0 || (isfinite(opt->max_scale) && opt->max_scale > 0.0));
        if (opt->threshold > 0.0)
            threshold = opt->threshold;
        if (opt->max_vps)
            max_vps = opt->max_vps;
        if (opt->level)
            level = opt->level;
        if (opt->max_scale > 0.0)
            max_scale = opt->max_scale;
        seed = (uint64_t)opt->seed;
    }
    P2_REQUIRE(n <= SIZE_MAX / (4 * sizeof(double)));
    const double iw = (double)image_size[0], ih = (double)image_size[1];
    const double p[2] = {0.5 * (iw - 1.0), 0.5 * (ih - 1.0)};
    const double d = iw > ih ? iw : ih;
    /* the doubles first, the ints after them: each aligned */
    double *depth = malloc(n * (2 * sizeof(double) + sizeof(int)));
    if (!depth)
        return P2_ENOMEM;
    int *lab = (int *)(void *)(depth + 2 * n);
    int rc = P2_ENONFINITE;
    if (!p2__finite_array(segments, 4 * n))
        goto out;
    rc = P2_EDEGENERATE;
    if (n < 4)
        goto out; /* two families need two segments each */
    size_t k = 0;
    p2_vec3 vps[P2_VP_MAX];
    const p2_vp_options vo = {sizeof vo, 0, 0, 0.0, (unsigned long long)seed};
    rc = p2_vanishing_points(&k, vps, lab, n, segments, (size_t)max_vps, threshold, &vo);
    if (rc != P2_OK)
        goto out;
    rc = P2_EDEGENERATE;
    /* the pair of families of the plane: the best supported pair whose
     * vanishing line has the segments of both on one side */
    size_t support[P2_VP_MAX] = {0};
    for (size_t i = 0; i < n; i++)
        if (lab[i] >= 0)
            support[lab[i]]++;
    int fa = -1, fb = -1;
    size_t best = 0;
    double l[3] = {0.0, 0.0, 0.0}, vc[2][3], lcu[3] = {0.0, 0.0, 0.0};
    for (size_t a = 0; a < k; a++)
        for (size_t b = a + 1; b < k; b++) {
            if (support[a] + support[b] <= best)
                continue;
            /* the vanishing points centred on p, in units of d */
            double va[3], vb[3], lc[3];
            for (int j = 0; j < 2; j++) {
                va[j] = (vps[a].v[j] - p[j] * vps[a].v[2]) / d;
                vb[j] = (vps[b].v[j] - p[j] * vps[b].v[2]) / d;
            }
            va[2] = vps[a].v[2], vb[2] = vps[b].v[2];
            p2__unit3(va, va);
            p2__unit3(vb, vb);
            p2__cross3(lc, va, vb);
            if (!(p2__norm3(lc) > 1e-6))
                continue; /* one point */
            /* the line in the photo's pixels: l = T^T lc, T = [I -p; 0 d] / d */
            double lp[3] = {lc[0] / d, lc[1] / d, lc[2] - (lc[0] * p[0] + lc[1] * p[1]) / d};
            int ideal_a = !(fabs(va[2]) > TOL_IDEAL), ideal_b = !(fabs(vb[2]) > TOL_IDEAL);
            size_t far = 0, all = 0;
            if (!(ideal_a && ideal_b))
                sides(&far, &all, lp, n, segments, lab, (int)a, (int)b);
            if ((double)far > FAR_SHARE * (double)all)
                continue;
            fa = (int)a, fb = (int)b;
            best = support[a] + support[b];
            memcpy(l, lp, sizeof l);
            memcpy(vc[0], va, sizeof va);
            memcpy(vc[1], vb, sizeof vb);
            p2__unit3(lcu, lc);
        }
    if (fa < 0)
        goto out;
    /* a point of the region: the mean of the two families' midpoints */
    double inside[2] = {0.0, 0.0};
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (lab[i] == fa || lab[i] == fb) {
            inside[0] += 0.5 * (segments[4 * i] + segments[4 * i + 2]);
            inside[1] += 0.5 * (segments[4 * i + 1] + segments[4 * i + 3]);
            m++;
        }
    inside[0] /= (double)m, inside[1] /= (double)m;
    /* the rectification up to the final rotation and scale */
    p2_mat3 hr;
    int got = P2_RECTIFY_AFFINE, source = P2_SOURCE_NONE;
    double f = 0.0;
    int ideal0 = !(fabs(vc[0][2]) > TOL_IDEAL), ideal1 = !(fabs(vc[1][2]) > TOL_IDEAL);
    if (ideal0 && ideal1) {
        /* both families parallel in the photo: the plane faces the camera,
         * whose photo of it is a similarity */
        const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
        hr = eye;
        got = P2_RECTIFY_METRIC;
        source = P2_SOURCE_FRONTAL;
    } else {
        /* a second pair: the next two families whose vanishing points lie
         * on the plane's vanishing line */
        int fc = -1, fd = -1;
        for (size_t j = 0; j < k && fd < 0; j++) {
            if ((int)j == fa || (int)j == fb)
                continue;
            double vj[3] = {(vps[j].v[0] - p[0] * vps[j].v[2]) / d,
                            (vps[j].v[1] - p[1] * vps[j].v[2]) / d, vps[j].v[2]};
            p2__unit3(vj, vj);
            if (fabs(p2__dot3(lcu, vj)) <= TOL_ON_LINE)
                *(fc < 0 ? &fc : &fd) = (int)j;
        }
        const double o[2] = {0.0, 0.0};
        double fu = p2__focal_from_vps(vc[0], vc[1], o, 1.0, TOL_IDEAL);
        int camera_ok = level == P2_RECTIFY_METRIC && fu >= F_MIN && fu <= F_MAX
                        && p2__camera_rectify(&hr, l, fu * d, p, inside) == P2_OK;
        /* the camera checked by the second pair: orthogonal in its view */
        if (camera_ok && fd >= 0 && !(right_angle(&hr, vps[fc].v, vps[fd].v) <= TOL_RIGHT))
            camera_ok = 0;
        if (camera_ok) {
            f = fu * d;
            got = P2_RECTIFY_METRIC;
            source = P2_SOURCE_CAMERA;
        } else {
            const p2_vec3 lv = {{l[0], l[1], l[2]}};
            if (p2_rectify_affine(&hr, &lv, inside, P2_TOL_DEFAULT) != P2_OK)
                goto out;
            if (level == P2_RECTIFY_METRIC && fd >= 0
                && pairs_metric(&hr, vps[fa].v, vps[fb].v, vps[fc].v, vps[fd].v, inside)) {
                got = P2_RECTIFY_METRIC;
                source = P2_SOURCE_PAIRS;
            }
        }
    }
    rc = P2_EDEGENERATE;
    /* the families' directions after hr, and which is the vertical one:
     * the one whose direction from the region's centre is nearer the
     * photo's vertical */
    double dir[2][2], near_v[2];
    for (int j = 0; j < 2; j++) {
        const double *v = j == 0 ? vps[fa].v : vps[fb].v;
        double y[3];
        for (int r = 0; r < 3; r++)
            y[r] = p2__dot3(hr.m[r], v);
        double s = hypot(y[0], y[1]);
        if (!(s > 0.0))
            goto out;
        dir[j][0] = y[0] / s, dir[j][1] = y[1] / s;
        double dx = v[0] - inside[0] * v[2], dy = v[1] - inside[1] * v[2];
        near_v[j] = fabs(dx) / hypot(dx, dy);
    }
    int jv = near_v[1] < near_v[0] ? 1 : 0, jh = 1 - jv;
    double jac[4];
    jacobian(jac, &hr, inside);
    double uv[2] = {dir[jv][0], dir[jv][1]}, uh[2] = {dir[jh][0], dir[jh][1]};
    /* the photo's down (0, 1) and right (1, 0) through the Jacobian */
    if (uv[0] * jac[1] + uv[1] * jac[3] < 0.0)
        uv[0] = -uv[0], uv[1] = -uv[1];
    if (uh[0] * jac[0] + uh[1] * jac[2] < 0.0)
        uh[0] = -uh[0], uh[1] = -uh[1];
    double a[4];
    if (got == P2_RECTIFY_METRIC) {
        /* the rotation taking uv to (0, 1) */
        a[0] = uv[1], a[1] = -uv[0], a[2] = uv[0], a[3] = uv[1];
    } else {
        /* the affinity taking uh to (1, 0) and uv to (0, 1): [uh uv]^-1 */
        double det = uh[0] * uv[1] - uv[0] * uh[1];
        if (!(fabs(det) > 1e-6))
            goto out; /* the two families are one direction on the plane */
        a[0] = uv[1] / det, a[1] = -uv[0] / det, a[2] = -uh[1] / det, a[3] = uh[0] / det;
        double s = 1.0 / sqrt(fabs(a[0] * a[3] - a[1] * a[2]));
        for (int j = 0; j < 4; j++)
            a[j] *= s;
    }
    /* no mirror: A J keeps the photo's orientation */
    double aj = (a[0] * jac[0] + a[1] * jac[2]) * (a[2] * jac[1] + a[3] * jac[3])
                - (a[0] * jac[1] + a[1] * jac[3]) * (a[2] * jac[0] + a[3] * jac[2]);
    if (aj < 0.0)
        a[0] = -a[0], a[1] = -a[1];
    const p2_mat3 am = {{{a[0], a[1], 0}, {a[2], a[3], 0}, {0, 0, 1}}};
    p2_mat3 g;
    p2__mul3(&g.m[0][0], &am.m[0][0], &hr.m[0][0]);
    /* the region: the two families' endpoints in front and not too near
     * the vanishing line, their box in the frontal view */
    double w0;
    {
        double y[3];
        map_h(y, &g, inside);
        w0 = y[2];
        if (!(w0 > 0.0))
            goto out;
    }
    size_t np = 0;
    for (size_t i = 0; i < n; i++)
        if (lab[i] == fa || lab[i] == fb)
            for (int e = 0; e < 2; e++) {
                double y[3];
                map_h(y, &g, segments + 4 * i + 2 * e);
                depth[np++] = y[2] / w0;
            }
    qsort(depth, np, sizeof *depth, cmp_double);
    double wmin = DEPTH_SHARE * depth[np / 2];
    double box[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < n; i++)
        if (lab[i] == fa || lab[i] == fb)
            for (int e = 0; e < 2; e++) {
                double y[3];
                map_h(y, &g, segments + 4 * i + 2 * e);
                if (!(y[2] / w0 >= wmin))
                    continue;
                double u = y[0] / y[2], v = y[1] / y[2];
                box[0] = fmin(box[0], u), box[1] = fmin(box[1], v);
                box[2] = fmax(box[2], u), box[3] = fmax(box[3], v);
            }
    double bw = box[2] - box[0], bh = box[3] - box[1];
    if (!(bw > 0.0 && bh > 0.0) || !isfinite(bw * bh))
        goto out;
    /* the scale that gives the box the pixel count of its photo: its
     * corners back in the photo, by G^-1 ~ adj G, and their area */
    p2_mat3 gi;
    p2__adj3(&gi.m[0][0], &g.m[0][0]);
    const double bc[4][2] = {{box[0], box[1]}, {box[2], box[1]}, {box[2], box[3]}, {box[0], box[3]}};
    double q[4][2], area = 0.0;
    for (int c = 0; c < 4; c++) {
        double y[3];
        map_h(y, &gi, bc[c]);
        q[c][0] = y[0] / y[2], q[c][1] = y[1] / y[2];
    }
    for (int c = 0; c < 4; c++)
        area += q[c][0] * q[(c + 1) % 4][1] - q[(c + 1) % 4][0] * q[c][1];
    area = 0.5 * fabs(area);
    double s = sqrt(area / (bw * bh));
    double cap = max_scale * d / fmax(bw, bh);
    if (!(s <= cap))
        s = cap; /* also for an area that is not finite */
    if (!(s > 0.0) || !isfinite(s))
        goto out;
    double ow = floor(s * bw + 0.5), oh = floor(s * bh + 0.5);
    ow = ow < 1.0 ? 1.0 : ow > (double)P2_WARP_MAX_SIDE ? (double)P2_WARP_MAX_SIDE : ow;
    oh = oh < 1.0 ? 1.0 : oh > (double)P2_WARP_MAX_SIDE ? (double)P2_WARP_MAX_SIDE : oh;
    /* the box onto [-1/2, ow - 1/2] x [-1/2, oh - 1/2], one scale */
    const double sx = ow / bw, sy = oh / bh, sc = sqrt(sx * sy);
    const p2_mat3 sm = {{{sc, 0, -0.5 + 0.5 * (ow - sc * bw) - sc * box[0]},
                         {0, sc, -0.5 + 0.5 * (oh - sc * bh) - sc * box[1]},
                         {0, 0, 1}}};
    p2_mat3 r, out_h;
    p2__mul3(&r.m[0][0], &sm.m[0][0], &g.m[0][0]);
    if (p2__rescale(&out_h, &r) == 0.0 || !p2__all_finite(&out_h.m[0][0], 9))
        goto out;
    /* the natural form, seen by the output's corners back in the photo */
    if (p2__natural_scale(&out_h, 4, &q[0][0], P2_TOL_DEFAULT) != P2_OK)
        goto out;
    *h = out_h;
    size[0] = (size_t)ow;
    size[1] = (size_t)oh;
    info->level = got;
    info->source = source;
    int iv = jv == 0 ? fa : fb, ih2 = jv == 0 ? fb : fa;
    info->vp[0] = vps[iv];
    info->vp[1] = vps[ih2];
    info->support[0] = support[iv];
    info->support[1] = support[ih2];
    double hz[3];
    p2__cross3(hz, vps[iv].v, vps[ih2].v);
    if (!p2__normalize_n(info->horizon.v, hz, 3))
        info->horizon.v[0] = info->horizon.v[1] = 0.0, info->horizon.v[2] = 1.0;
    info->focal = f;
    info->families = (int)k;
    if (labels)
        for (size_t i = 0; i < n; i++)
            labels[i] = lab[i] == iv ? 0 : lab[i] == ih2 ? 1 : -1;
    rc = P2_OK;
out:
    free(depth);
    return rc;
}
