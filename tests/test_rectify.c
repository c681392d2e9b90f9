/* test_rectify.c — rectification from four corners, from the vanishing line
 * (affine), from the imaged dual conic of the circular points (metric), and
 * that conic from orthogonal line pairs. */
#include <float.h>
#include <string.h>

#include "warp_testutil.h"

/* the photograph of the world plane: a perspective H, w > 0 on the region
 * [-50, 250] x [-50, 150] used below */
static const p2_mat3 h_photo = {{{0.8, 0.25, 60.0}, {-0.1, 0.7, 40.0}, {1.2e-3, 2.0e-3, 1.0}}};

static void map_xy(double out[2], const p2_mat3 *h, double x, double y)
{
    double u = h->m[0][0] * x + h->m[0][1] * y + h->m[0][2];
    double v = h->m[1][0] * x + h->m[1][1] * y + h->m[1][2];
    double w = h->m[2][0] * x + h->m[2][1] * y + h->m[2][2];
    out[0] = u / w;
    out[1] = v / w;
}

static double w_of(const p2_mat3 *h, const double *xy)
{
    return h->m[2][0] * xy[0] + h->m[2][1] * xy[1] + h->m[2][2];
}

/* |cos| of the angle at b of the triangle a b c */
static double cos_at(const double *a, const double *b, const double *c)
{
    double ux = a[0] - b[0], uy = a[1] - b[1], vx = c[0] - b[0], vy = c[1] - b[1];
    return fabs(ux * vx + uy * vy) / (hypot(ux, uy) * hypot(vx, vy));
}

/* m = the map world -> rectified; the world grid of step 20 over
 * [0, 160] x [0, 100] comes out with right angles to tol, and (ratio != 0)
 * with |ab| / |ac| = ratio for the world ratio 160 / 100 */
static double grid_angle_error(const p2_mat3 *m)
{
    double worst = 0;
    for (double y = 0; y < 100; y += 20)
        for (double x = 0; x < 160; x += 20) {
            double a[2], b[2], c[2];
            map_xy(a, m, x + 20, y);
            map_xy(b, m, x, y);
            map_xy(c, m, x, y + 20);
            double e = cos_at(a, b, c);
            worst = e > worst ? e : worst;
        }
    return worst;
}

/* the corners of the world's 160 x 100 picture in the photograph */
static void photo_corners(double c[8], const p2_mat3 *h)
{
    const double world[8] = {-0.5, -0.5, 159.5, -0.5, 159.5, 99.5, -0.5, 99.5};
    for (int k = 0; k < 4; k++)
        map_xy(c + 2 * k, h, world[2 * k], world[2 * k + 1]);
}

static void test_corners(void)
{
    double c[8];
    photo_corners(c, &h_photo);
    p2_mat3 h, m;
    size_t size[2] = {0, 0};
    /* the size given: H undoes the photograph, H h_photo = I up to scale */
    CU_ASSERT_EQUAL_FATAL(p2_rectify_corners(&h, size, c, 160, 100, 1e-12), P2_OK);
    CU_ASSERT(size[0] == 160 && size[1] == 100);
    CU_ASSERT_EQUAL(p2_mat3_mul(&m, &h, &h_photo), P2_OK);
    CU_ASSERT(grid_angle_error(&m) < 1e-9);
    const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    CU_ASSERT(T_PROJ_DIST_MAT3(&m, &eye) < 1e-9);
    for (int k = 0; k < 4; k++)
        CU_ASSERT(w_of(&h, c + 2 * k) > 0);
    /* the size from the mean sides: an affine stretch of the world, right
     * angles still */
    CU_ASSERT_EQUAL_FATAL(p2_rectify_corners(&h, size, c, 0, 0, 1e-12), P2_OK);
    double top = hypot(c[2] - c[0], c[3] - c[1]), bottom = hypot(c[4] - c[6], c[5] - c[7]);
    CU_ASSERT_EQUAL(size[0], (size_t)floor(0.5 * (top + bottom) + 0.5));
    CU_ASSERT(size[1] >= 1);
    CU_ASSERT_EQUAL(p2_mat3_mul(&m, &h, &h_photo), P2_OK);
    CU_ASSERT(grid_angle_error(&m) < 1e-9);
    /* invariance: the photograph moved by a random similarity, scale
     * 10^+-100, translation 1e8 x its size */
    t_rng r = {20};
    for (int k = 0; k < 40; k++) {
        double s = pow(10.0, t_uniform(&r, -100, 100)), th = t_uniform(&r, -3, 3);
        double t[2] = {k % 2 ? 1e8 * 300 * s * t_uniform(&r, -1, 1) : 0, 0};
        p2_mat3 sim, hs, ms;
        CU_ASSERT_EQUAL_FATAL(p2_similarity_make(&sim, s, th, t, 1), P2_OK);
        double cs[8];
        for (int i = 0; i < 4; i++)
            map_xy(cs + 2 * i, &sim, c[2 * i], c[2 * i + 1]);
        CU_ASSERT_EQUAL_FATAL(p2_rectify_corners(&hs, size, cs, 160, 100, 1e-12), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&ms, &hs, &sim), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&ms, &ms, &h_photo), P2_OK);
        /* the translation costs its 8 digits */
        CU_ASSERT(grid_angle_error(&ms) < (k % 2 ? 1e-6 : 1e-9));
        for (int i = 0; i < 4; i++)
            CU_ASSERT(w_of(&hs, cs + 2 * i) > 0);
    }
}

/* the photograph of a pattern, rectified from its corners, is the pattern */
static void test_corners_image(void)
{
    p2_image world = t_image(160, 100, 1, P2_SAMPLE_F32, 0);
    p2_image photo = t_image(300, 260, 1, P2_SAMPLE_F32, 0);
    p2_image back = t_image(160, 100, 1, P2_SAMPLE_F32, 0);
    t_fill_smooth(&world, NULL);
    p2_warp_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    o.interpolation = P2_INTERP_BICUBIC;
    CU_ASSERT_EQUAL_FATAL(p2_warp(&photo, &world, &h_photo, &o), P2_OK);
    double c[8];
    photo_corners(c, &h_photo);
    p2_mat3 h;
    size_t size[2];
    CU_ASSERT_EQUAL_FATAL(p2_rectify_corners(&h, size, c, 160, 100, 1e-12), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_warp(&back, &photo, &h, &o), P2_OK);
    double se = 0;
    size_t n = 0;
    for (size_t y = 4; y < 96; y++)
        for (size_t x = 4; x < 156; x++) {
            double d = t_get(&back, x, y, 0) - t_get(&world, x, y, 0);
            se += d * d;
            n++;
        }
    CU_ASSERT(10 * log10(1.0 / (se / (double)n)) >= 40.0);
    free(world.data);
    free(photo.data);
    free(back.data);
}

static void test_corners_bad(void)
{
    double c[8];
    photo_corners(c, &h_photo);
    p2_mat3 h = {{{7, 7, 7}, {7, 7, 7}, {7, 7, 7}}}, copy = h;
    size_t size[2] = {3, 3};
    T_STATUS(p2_rectify_corners(NULL, size, c, 0, 0, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_corners(&h, NULL, c, 0, 0, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_corners(&h, size, NULL, 0, 0, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_corners(&h, size, c, 0, 0, -1), P2_EINVAL);
    T_STATUS(p2_rectify_corners(&h, size, c, 0, 0, NAN), P2_EINVAL);
    T_STATUS(p2_rectify_corners(&h, size, c, ((size_t)1 << 30) + 1, 0, 1e-12), P2_EINVAL);
    /* a mean side above 2^30 is an error (1.1 clamped it): the width, the
     * height, and a square of 2^30 + 1 either way; 2^30 itself is taken */
    const double wide[8] = {0, 0, 3e9, 0, 3e9, 100, 0, 100};
    const double tall[8] = {0, 0, 100, 0, 100, 3e9, 0, 3e9};
    const double s1 = 1073741825.0, s0 = 1073741824.0; /* 2^30 + 1, 2^30 */
    const double just[8] = {0, 0, s1, 0, s1, s1, 0, s1};
    const double fits[8] = {0, 0, s0, 0, s0, s0, 0, s0};
    T_STATUS(p2_rectify_corners(&h, size, wide, 0, 0, 1e-12), P2_ERANGE);
    T_STATUS(p2_rectify_corners(&h, size, tall, 0, 0, 1e-12), P2_ERANGE);
    T_STATUS(p2_rectify_corners(&h, size, just, 0, 0, 1e-12), P2_ERANGE);
    T_UNTOUCHED(&h, &copy);
    CU_ASSERT(size[0] == 3 && size[1] == 3);
    p2_mat3 hf;
    size_t sf[2];
    T_STATUS(p2_rectify_corners(&hf, sf, tall, 0, 7, 1e-12), P2_OK); /* height given */
    T_STATUS(p2_rectify_corners(&hf, sf, fits, 0, 0, 1e-12), P2_OK);
    CU_ASSERT(sf[0] == ((size_t)1 << 30) && sf[1] == ((size_t)1 << 30));
    double bad[8];
    memcpy(bad, c, sizeof bad);
    bad[5] = NAN;
    T_STATUS(p2_rectify_corners(&h, size, bad, 0, 0, 1e-12), P2_ENONFINITE);
    /* three corners on a line */
    memcpy(bad, c, sizeof bad);
    bad[4] = 2 * c[2] - c[0];
    bad[5] = 2 * c[3] - c[1];
    T_STATUS(p2_rectify_corners(&h, size, bad, 0, 0, 1e-12), P2_EDEGENERATE);
    /* a self-crossing order: two corners swapped */
    memcpy(bad, c, sizeof bad);
    bad[4] = c[6];
    bad[5] = c[7];
    bad[6] = c[4];
    bad[7] = c[5];
    T_STATUS(p2_rectify_corners(&h, size, bad, 160, 100, 1e-12), P2_EDEGENERATE);
    T_UNTOUCHED(&h, &copy);
    CU_ASSERT(size[0] == 3 && size[1] == 3);
}

/* the imaged pairs of parallel lines x = 0, x = 160 and y = 0, y = 100,
 * seen through the similarity sim = [s R t; 0 1] too: l' = sim^-T l =
 * (R l12 / s, l3 - (R l12) . t / s), in closed form (a scale 10^100 makes
 * sim ill-conditioned for an inverse) */
static void imaged_lines(p2_vec3 l[4], const p2_mat3 *h, const p2_mat3 *sim)
{
    const p2_vec3 world[4] = {{{1, 0, 0}}, {{1, 0, -160}}, {{0, 1, 0}}, {{0, 1, -100}}};
    double s = hypot(sim->m[0][0], sim->m[1][0]);
    for (int k = 0; k < 4; k++) {
        p2_vec3 m;
        CU_ASSERT_EQUAL_FATAL(p2_map_line(&m, h, &world[k], 1e-12), P2_OK);
        double a = (sim->m[0][0] * m.v[0] + sim->m[0][1] * m.v[1]) / (s * s);
        double b = (sim->m[1][0] * m.v[0] + sim->m[1][1] * m.v[1]) / (s * s);
        l[k].v[0] = a;
        l[k].v[1] = b;
        l[k].v[2] = m.v[2] - (a * sim->m[0][2] + b * sim->m[1][2]);
    }
}

/* |sin| of the angle between the directions of two lines */
static double sin_between(const p2_vec3 *a, const p2_vec3 *b)
{
    return fabs(a->v[0] * b->v[1] - a->v[1] * b->v[0])
         / (hypot(a->v[0], a->v[1]) * hypot(b->v[0], b->v[1]));
}

static void test_affine(void)
{
    t_rng r = {21};
    for (int k = 0; k < 40; k++) {
        /* the photograph seen through a random similarity, scale 10^+-100 */
        double s = pow(10.0, t_uniform(&r, -100, 100));
        double t[2] = {s * t_uniform(&r, -1e3, 1e3), s * t_uniform(&r, -1e3, 1e3)};
        p2_mat3 sim, hk;
        CU_ASSERT_EQUAL_FATAL(p2_similarity_make(&sim, s, t_uniform(&r, -3, 3), t, 1), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_mul(&hk, &sim, &h_photo), P2_OK);
        p2_vec3 l[4], v1, v2, vl, m[4];
        imaged_lines(l, &h_photo, &sim);
        CU_ASSERT_EQUAL_FATAL(p2_meet(&v1, &l[0], &l[1], 0), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_meet(&v2, &l[2], &l[3], 0), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_join(&vl, &v1, &v2, 0), P2_OK);
        if (k % 2) /* either sign of the line */
            for (int i = 0; i < 3; i++)
                vl.v[i] = -vl.v[i];
        double inside[2];
        map_xy(inside, &hk, 80, 50);
        p2_mat3 ha;
        CU_ASSERT_EQUAL_FATAL(p2_rectify_affine(&ha, &vl, inside, 1e-12), P2_OK);
        /* l'' ~ H^-T l = adj(H)^T l / det H (the adjugate: no singularity
         * test to trip over an H whose rows differ by 10^100) */
        p2_mat3 adj, adjt;
        CU_ASSERT_EQUAL(p2_mat3_adjugate(&adj, &ha), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_transpose(&adjt, &adj), P2_OK);
        for (int i = 0; i < 4; i++)
            CU_ASSERT_EQUAL_FATAL(p2_mat3_mul_vec(&m[i], &adjt, &l[i]), P2_OK);
        CU_ASSERT(sin_between(&m[0], &m[1]) < 1e-12);
        CU_ASSERT(sin_between(&m[2], &m[3]) < 1e-12);
        /* the inside point is fixed and in front */
        double x[2], ni = hypot(inside[0], inside[1]);
        map_xy(x, &ha, inside[0], inside[1]);
        CU_ASSERT(hypot(x[0] - inside[0], x[1] - inside[1]) <= 1e-12 * ni);
        CU_ASSERT(w_of(&ha, inside) > 0);
        CU_ASSERT_EQUAL(fabs(ha.m[2][2]), 1.0); /* natural: the inside point is no horizon */
    }
    /* the line at infinity itself: the identity */
    const p2_vec3 linf = {{0, 0, 3}};
    const double x0[2] = {5, 7};
    p2_mat3 ha;
    CU_ASSERT_EQUAL(p2_rectify_affine(&ha, &linf, x0, 1e-12), P2_OK);
    const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    CU_ASSERT(T_PROJ_DIST_MAT3(&ha, &eye) < 1e-15);
}

static void test_affine_bad(void)
{
    const p2_vec3 l = {{1e-3, 2e-3, -1}}, zero = {{0, 0, 0}};
    const double x0[2] = {5, 7}, on[2] = {1000, 0};
    p2_mat3 h = {{{7, 7, 7}, {7, 7, 7}, {7, 7, 7}}}, copy = h;
    T_STATUS(p2_rectify_affine(NULL, &l, x0, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_affine(&h, NULL, x0, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_affine(&h, &l, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_rectify_affine(&h, &l, x0, -1), P2_EINVAL);
    p2_vec3 bad = l;
    bad.v[1] = NAN;
    T_STATUS(p2_rectify_affine(&h, &bad, x0, 1e-12), P2_ENONFINITE);
    const double xn[2] = {INFINITY, 0};
    T_STATUS(p2_rectify_affine(&h, &l, xn, 1e-12), P2_ENONFINITE);
    T_STATUS(p2_rectify_affine(&h, &zero, x0, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_rectify_affine(&h, &l, on, 1e-12), P2_EIDEAL);
    T_UNTOUCHED(&h, &copy);
}

/* C*' = H C*inf H^T for the photograph */
static p2_mat3 imaged_dual(const p2_mat3 *h)
{
    p2_mat3 cinf, c;
    CU_ASSERT_EQUAL_FATAL(p2_dual_conic_circular_points(&cinf), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_map_dual_conic(&c, h, &cinf), P2_OK);
    return c;
}

/* m maps the world to a similar copy: right angles, the ratio 160 : 100 of
 * the sides, and no mirror */
static void check_similar(const p2_mat3 *m, double tol)
{
    double a[2], b[2], c[2];
    map_xy(a, m, 0, 0);
    map_xy(b, m, 160, 0);
    map_xy(c, m, 0, 100);
    CU_ASSERT(cos_at(b, a, c) < tol);
    double ratio = hypot(b[0] - a[0], b[1] - a[1]) / hypot(c[0] - a[0], c[1] - a[1]);
    CU_ASSERT(fabs(ratio - 1.6) < tol * 1.6);
    CU_ASSERT((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0);
    CU_ASSERT(grid_angle_error(m) < tol);
}

static void test_metric(void)
{
    t_rng r = {22};
    p2_mat3 c = imaged_dual(&h_photo);
    for (int k = 0; k < 40; k++) {
        /* C*' and every non-zero multiple of it, of either sign */
        double s = (k % 2 ? -1 : 1) * pow(10.0, t_uniform(&r, -100, 100));
        p2_mat3 ck, h, m;
        for (int i = 0; i < 9; i++)
            (&ck.m[0][0])[i] = s * (&c.m[0][0])[i];
        double inside[2];
        map_xy(inside, &h_photo, 80, 50);
        CU_ASSERT_EQUAL_FATAL(p2_rectify_metric(&h, &ck, inside, 1e-9), P2_OK);
        CU_ASSERT(w_of(&h, inside) > 0);
        CU_ASSERT_EQUAL(p2_mat3_mul(&m, &h, &h_photo), P2_OK);
        check_similar(&m, 1e-9);
    }
}

static void test_metric_bad(void)
{
    p2_mat3 c = imaged_dual(&h_photo), h = {{{7, 7, 7}, {7, 7, 7}, {7, 7, 7}}}, copy = h;
    const double x0[2] = {80, 50};
    T_STATUS(p2_rectify_metric(NULL, &c, x0, 1e-9), P2_EINVAL);
    T_STATUS(p2_rectify_metric(&h, NULL, x0, 1e-9), P2_EINVAL);
    T_STATUS(p2_rectify_metric(&h, &c, NULL, 1e-9), P2_EINVAL);
    T_STATUS(p2_rectify_metric(&h, &c, x0, -1), P2_EINVAL);
    p2_mat3 bad = c;
    bad.m[1][2] = NAN;
    T_STATUS(p2_rectify_metric(&h, &bad, x0, 1e-9), P2_ENONFINITE);
    const double xn[2] = {NAN, 0};
    T_STATUS(p2_rectify_metric(&h, &c, xn, 1e-9), P2_ENONFINITE);
    const p2_mat3 eye = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};       /* rank 3 */
    const p2_mat3 rank1 = {{{1, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    const p2_mat3 indef = {{{1, 0, 0}, {0, -1, 0}, {0, 0, 0}}};    /* a real line pair */
    const p2_mat3 zero = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    T_STATUS(p2_rectify_metric(&h, &eye, x0, 1e-9), P2_EDEGENERATE);
    T_STATUS(p2_rectify_metric(&h, &rank1, x0, 1e-9), P2_EDEGENERATE);
    T_STATUS(p2_rectify_metric(&h, &indef, x0, 1e-9), P2_EDEGENERATE);
    T_STATUS(p2_rectify_metric(&h, &zero, x0, 1e-9), P2_EDEGENERATE);
    /* a point on the vanishing line h3 . x = 0 of the photograph */
    p2_mat3 g = t_inverse(&h_photo);
    double on[2] = {0, -g.m[2][2] / g.m[2][1]};
    T_STATUS(p2_rectify_metric(&h, &c, on, 1e-9), P2_EIDEAL);
    T_UNTOUCHED(&h, &copy);
}

/* n pairs of world lines, orthogonal within each pair, through random
 * points with random directions, imaged by h; line k scaled by a random
 * factor of either sign */
static void orthogonal_pairs(double *lines, size_t n, const p2_mat3 *h, t_rng *r)
{
    for (size_t i = 0; i < n; i++) {
        double x = t_uniform(r, 0, 160), y = t_uniform(r, 0, 100), a = t_uniform(r, 0, 3.14);
        p2_vec3 l = {{cos(a), sin(a), -(cos(a) * x + sin(a) * y)}};
        p2_vec3 m = {{-sin(a), cos(a), -(-sin(a) * x + cos(a) * y)}};
        p2_vec3 li, mi;
        CU_ASSERT_EQUAL_FATAL(p2_map_line(&li, h, &l, 1e-12), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_map_line(&mi, h, &m, 1e-12), P2_OK);
        double k1 = t_uniform(r, -3, 3), k2 = t_uniform(r, -3, 3);
        for (int j = 0; j < 3; j++) {
            lines[6 * i + j] = k1 * li.v[j];
            lines[6 * i + 3 + j] = k2 * mi.v[j];
        }
    }
}

static void test_orthogonal_lines(void)
{
    t_rng r = {23};
    p2_mat3 c = imaged_dual(&h_photo);
    for (int k = 0; k < 20; k++) {
        size_t n = 5 + (size_t)k;
        double lines[6 * 25];
        orthogonal_pairs(lines, n, &h_photo, &r);
        p2_mat3 ce, h, m;
        CU_ASSERT_EQUAL_FATAL(p2_dual_conic_from_orthogonal_lines(&ce, n, lines, 1e-12), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&ce, &c) < 1e-9);
        CU_ASSERT(ce.m[0][0] + ce.m[1][1] + ce.m[2][2] > 0);
        double inside[2];
        map_xy(inside, &h_photo, 80, 50);
        CU_ASSERT_EQUAL_FATAL(p2_rectify_metric(&h, &ce, inside, 1e-9), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&m, &h, &h_photo), P2_OK);
        check_similar(&m, 1e-9);
    }
}

static void test_orthogonal_lines_bad(void)
{
    t_rng r = {24};
    double lines[6 * 6];
    orthogonal_pairs(lines, 6, &h_photo, &r);
    p2_mat3 c = {{{7, 7, 7}, {7, 7, 7}, {7, 7, 7}}}, copy = c;
    T_STATUS(p2_dual_conic_from_orthogonal_lines(NULL, 6, lines, 1e-12), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_orthogonal_lines(&c, 6, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_orthogonal_lines(&c, 4, lines, 1e-12), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_orthogonal_lines(&c, 6, lines, -1), P2_EINVAL);
    double bad[6 * 6];
    memcpy(bad, lines, sizeof bad);
    bad[31] = INFINITY;
    T_STATUS(p2_dual_conic_from_orthogonal_lines(&c, 6, bad, 1e-12), P2_ENONFINITE);
    /* one pair five times: the pairs do not determine C*' */
    for (int i = 0; i < 6; i++)
        memcpy(bad + 6 * i, lines, 6 * sizeof *lines);
    T_STATUS(p2_dual_conic_from_orthogonal_lines(&c, 6, bad, 1e-12), P2_EDEGENERATE);
    /* the line at infinity in a pair */
    memcpy(bad, lines, sizeof bad);
    bad[6] = bad[7] = 0;
    bad[8] = 1;
    T_STATUS(p2_dual_conic_from_orthogonal_lines(&c, 6, bad, 1e-12), P2_EIDEAL);
    T_UNTOUCHED(&c, &copy);
}

/* The stratified way: the photograph affinely rectified (p2_rectify_affine
 * from its vanishing line), then C*' from n >= 2 pairs of the affinely
 * rectified image, then metric: the world comes back similar to 1e-9; and
 * C*' moves with a similarity of the rectified image (scale 10^U(-100, 100),
 * translation up to 1e8 image sizes, any rotation, lines scaled by
 * 10^U(-100, 100) of either sign) as S C*' S^T. */
static void test_orthogonal_lines_affine(void)
{
    t_rng r = {25};
    const p2_vec3 linf = {{0, 0, 1}};
    p2_vec3 l;
    CU_ASSERT_EQUAL_FATAL(p2_map_line(&l, &h_photo, &linf, 1e-12), P2_OK);
    double inside[2], inside_a[2];
    map_xy(inside, &h_photo, 80, 50);
    p2_mat3 ha, a;
    CU_ASSERT_EQUAL_FATAL(p2_rectify_affine(&ha, &l, inside, 1e-12), P2_OK);
    CU_ASSERT_EQUAL_FATAL(p2_mat3_mul(&a, &ha, &h_photo), P2_OK);
    map_xy(inside_a, &a, 80, 50);
    p2_mat3 c = imaged_dual(&a);
    for (int k = 0; k < 40; k++) {
        size_t n = 2 + (size_t)(k % 5);
        double lines[6 * 6];
        orthogonal_pairs(lines, n, &a, &r);
        p2_mat3 ce, h, m;
        CU_ASSERT_EQUAL_FATAL(p2_dual_conic_from_orthogonal_lines_affine(&ce, n, lines, 1e-12), P2_OK);
        CU_ASSERT(T_PROJ_DIST_MAT3(&ce, &c) < 1e-9);
        CU_ASSERT(ce.m[2][0] == 0 && ce.m[2][1] == 0 && ce.m[2][2] == 0);
        CU_ASSERT(ce.m[0][0] + ce.m[1][1] > 0);
        CU_ASSERT(fabs(t_norm_mat3(&ce) - 1) < 1e-15);
        CU_ASSERT_EQUAL_FATAL(p2_rectify_metric(&h, &ce, inside_a, 1e-9), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul(&m, &h, &a), P2_OK);
        check_similar(&m, 1e-9);
        /* a similarity S = [sc R t; 0 1] of the rectified image: lines go
         * to S^-T l = (R d, sc l3 - t . R d) / sc, d = (l1, l2), and C*' to
         * S C*' S^T = [sc^2 R S2 R^T 0; 0 0] */
        double sc = pow(10.0, t_uniform(&r, -100, 100)), th = t_uniform(&r, -3.14, 3.14);
        double co = cos(th), si = sin(th);
        double tx = t_uniform(&r, -1e8, 1e8) * 640, ty = t_uniform(&r, -1e8, 1e8) * 480;
        double moved[6 * 6];
        for (size_t i = 0; i < 2 * n; i++) {
            const double *li = lines + 3 * i;
            double d0 = co * li[0] - si * li[1], d1 = si * li[0] + co * li[1];
            double w = (i % 2 ? -1 : 1) * pow(10.0, t_uniform(&r, -100, 100));
            moved[3 * i] = w * d0;
            moved[3 * i + 1] = w * d1;
            moved[3 * i + 2] = w * (sc * li[2] - (tx * d0 + ty * d1));
        }
        p2_mat3 cs, expect = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
        CU_ASSERT_EQUAL_FATAL(p2_dual_conic_from_orthogonal_lines_affine(&cs, n, moved, 1e-12), P2_OK);
        const double rot[2][2] = {{co, -si}, {si, co}};
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++)
                for (int p = 0; p < 2; p++)
                    for (int q = 0; q < 2; q++)
                        expect.m[i][j] += rot[i][p] * ce.m[p][q] * rot[j][q];
        CU_ASSERT(T_PROJ_DIST_MAT3(&cs, &expect) < 1e-9);
    }
}

static void test_orthogonal_lines_affine_bad(void)
{
    const double lines[12] = {1, 0, -3, 0, 1, 1, 1, 1, 2, 1, -1, -5};
    p2_mat3 c = {{{7, 7, 7}, {7, 7, 7}, {7, 7, 7}}}, copy = c;
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(NULL, 2, lines, 1e-12), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 2, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 1, lines, 1e-12), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 2, lines, -1), P2_EINVAL);
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 2, lines, NAN), P2_EINVAL);
    double bad[12];
    memcpy(bad, lines, sizeof bad);
    bad[10] = NAN;
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 2, bad, 1e-12), P2_ENONFINITE);
    /* the line at infinity (l3 alone) */
    memcpy(bad, lines, sizeof bad);
    bad[3] = bad[4] = 0;
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 2, bad, 1e-12), P2_EIDEAL);
    /* one pair twice, and the second pair of the first's directions */
    memcpy(bad, lines, sizeof bad);
    memcpy(bad + 6, lines, 6 * sizeof *lines);
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 2, bad, 1e-12), P2_EDEGENERATE);
    bad[8] = 40;
    bad[11] = -0.5;
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 2, bad, 1e-12), P2_EDEGENERATE);
    /* a line "orthogonal" to itself, twice: S = [0 s; s 0], indefinite */
    const double self[12] = {1, 0, 0, 1, 0, 5, 0, 1, 0, 0, 1, -2};
    T_STATUS(p2_dual_conic_from_orthogonal_lines_affine(&c, 2, self, 1e-12), P2_EDEGENERATE);
    T_UNTOUCHED(&c, &copy);
}

static CU_TestInfo tests[] = {
    {"four corners: right angles to 1e-9, invariance", test_corners},
    {"four corners: the photograph of a pattern rectified", test_corners_image},
    {"four corners: bad input", test_corners_bad},
    {"affine: imaged parallel lines parallel to 1e-12", test_affine},
    {"affine: bad input", test_affine_bad},
    {"metric: right angles and length ratios to 1e-9", test_metric},
    {"metric: bad input", test_metric_bad},
    {"C*' from orthogonal line pairs", test_orthogonal_lines},
    {"C*' from orthogonal line pairs: bad input", test_orthogonal_lines_bad},
    {"C*' from two orthogonal pairs after affine rectification: metric to 1e-9, invariance",
     test_orthogonal_lines_affine},
    {"C*' from two orthogonal pairs after affine rectification: bad input",
     test_orthogonal_lines_affine_bad},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_rectify = {"rectify", NULL, NULL, NULL, NULL, tests};
