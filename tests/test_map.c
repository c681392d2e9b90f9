/* test_map.c — applying a homography to points, lines, conics, dual conics
 * and batches of points. */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

#define N_RANDOM 1000
#define TOL 1e-12

/* HZ example 2.15 */
static const p2_mat3 H215 = {{{1.707, 0.586, 1.0}, {2.707, 8.242, 2.0}, {1.0, 2.0, 1.0}}};
/* h33 = 0: (x, y, 1) -> (1, y, x), the vanishing line is x = 0 */
static const p2_mat3 HSWAP = {{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}}};

static double dot(const p2_vec3 *a, const p2_vec3 *b)
{
    return a->v[0] * b->v[0] + a->v[1] * b->v[1] + a->v[2] * b->v[2];
}

static double norm(const p2_vec3 *a)
{
    return sqrt(dot(a, a));
}

/* T_PROJ_DIST_VEC3 after scaling both by their largest entry, so that
 * vectors near the ends of the double range compare too */
static double proj_dist_any_scale(const p2_vec3 *a, const p2_vec3 *b)
{
    double ma = fmax(fabs(a->v[0]), fmax(fabs(a->v[1]), fabs(a->v[2])));
    double mb = fmax(fabs(b->v[0]), fmax(fabs(b->v[1]), fabs(b->v[2])));
    p2_vec3 as, bs;
    for (int i = 0; i < 3; i++) {
        as.v[i] = a->v[i] / ma;
        bs.v[i] = b->v[i] / mb;
    }
    return T_PROJ_DIST_VEC3(&as, &bs);
}

static p2_mat3 mat_scaled(const p2_mat3 *a, double k)
{
    p2_mat3 r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r.m[i][j] = k * a->m[i][j];
    return r;
}

/* x^T C x */
static double quad(const p2_mat3 *c, const p2_vec3 *x)
{
    double s = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            s += x->v[i] * c->m[i][j] * x->v[j];
    return s;
}

static p2_mat3 random_symmetric(t_rng *r)
{
    p2_mat3 c;
    for (int i = 0; i < 3; i++)
        for (int j = i; j < 3; j++)
            c.m[i][j] = c.m[j][i] = t_uniform(r, -1, 1);
    return c;
}

static void test_map_point(void)
{
    t_rng r = {201};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 h = t_homography(&r), hinv;
        p2_vec3 x = t_vec3(&r), y, back, want;
        CU_ASSERT_EQUAL_FATAL(p2_map_point(&y, &h, &x, TOL), P2_OK);
        /* x' = H x, bit for bit the plain product */
        CU_ASSERT_EQUAL(p2_mat3_mul_vec(&want, &h, &x), P2_OK);
        CU_ASSERT(memcmp(&y, &want, sizeof y) == 0);
        /* map then unmap: H^-1 H x = x up to scale; t_homography keeps
         * cond(H) small, so a few hundred ulps */
        CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&hinv, &h, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_map_point(&back, &hinv, &y, TOL), P2_OK);
        CU_ASSERT(T_PROJ_DIST_VEC3(&back, &x) < 1e-13);
        /* kH maps x to k Hx: exactly for a power of two, and without
         * overflow or underflow at the ends of the range */
        p2_mat3 hk = mat_scaled(&h, 0x1p-900);
        p2_vec3 yk;
        CU_ASSERT_EQUAL(p2_map_point(&yk, &hk, &x, TOL), P2_OK);
        for (int i = 0; i < 3; i++)
            CU_ASSERT_EQUAL(yk.v[i], y.v[i] * 0x1p-900);
        hk = mat_scaled(&h, -1e300);
        CU_ASSERT_EQUAL(p2_map_point(&yk, &hk, &x, TOL), P2_OK);
        CU_ASSERT(proj_dist_any_scale(&yk, &y) < 1e-15);
    }
    /* an affine H keeps ideal points ideal, exactly HZ (2.14) */
    p2_mat3 ha = {{{2, 1, 5}, {-1, 3, 7}, {0, 0, 4}}};
    p2_vec3 d = {{0.3, -0.7, 0}}, dd;
    CU_ASSERT_EQUAL(p2_map_point(&dd, &ha, &d, TOL), P2_OK);
    CU_ASSERT_EQUAL(dd.v[2], 0.0);
    /* a projective H maps an ideal point to a finite one HZ (2.15) */
    CU_ASSERT_EQUAL(p2_map_point(&dd, &H215, &d, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(dd.v[2], 0.3 - 1.4, 4 * DBL_EPSILON);
    /* h33 = 0 */
    p2_vec3 p = {{2, 3, 1}}, want = {{1, 3, 2}};
    CU_ASSERT_EQUAL(p2_map_point(&dd, &HSWAP, &p, TOL), P2_OK);
    CU_ASSERT(memcmp(&dd, &want, sizeof dd) == 0);
    /* a singular H maps its null vector to zero: no point */
    p2_mat3 s = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}};
    p2_vec3 null = {{-1, -1, 1}}, keep = dd, zero = {{0, 0, 0}};
    T_STATUS(p2_map_point(&dd, &s, &null, TOL), P2_EDEGENERATE);
    T_STATUS(p2_map_point(&dd, &H215, &zero, TOL), P2_EDEGENERATE);
    p2_mat3 hz = {{{0}}};
    T_STATUS(p2_map_point(&dd, &hz, &p, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&dd, &keep);
    /* ...but any other point has an image */
    CU_ASSERT_EQUAL(p2_map_point(&dd, &s, &p, TOL), P2_OK);
}

static void test_map_line(void)
{
    t_rng r = {202};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 h = t_homography(&r), hinv;
        p2_vec3 x = t_vec3(&r), y = t_vec3(&r), l, lm, xm, ym, want;
        if (T_PROJ_DIST_VEC3(&x, &y) < 0.1)
            continue;
        CU_ASSERT_EQUAL_FATAL(p2_join(&l, &x, &y, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_map_line(&lm, &h, &l, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_map_point(&xm, &h, &x, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_map_point(&ym, &h, &y, TOL), P2_OK);
        /* incidence is preserved: l'^T x' = l^T H^-1 H x = 0 HZ (2.6); the
         * bound is the one of test_incidence.c times cond(H) <= ~3 */
        int on = -1;
        CU_ASSERT_EQUAL(p2_incident(&on, &xm, &lm, 256 * DBL_EPSILON), P2_OK);
        CU_ASSERT_EQUAL(on, 1);
        CU_ASSERT_EQUAL(p2_incident(&on, &ym, &lm, 256 * DBL_EPSILON), P2_OK);
        CU_ASSERT_EQUAL(on, 1);
        /* and it is H^-T l itself, not only up to scale: l'.x' = l.x */
        CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&hinv, &h, TOL), P2_OK);
        p2_mat3 hit;
        CU_ASSERT_EQUAL(p2_mat3_transpose(&hit, &hinv), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_mul_vec(&want, &hit, &l), P2_OK);
        for (int i = 0; i < 3; i++)
            CU_ASSERT_DOUBLE_EQUAL(lm.v[i], want.v[i], 1e-14 * norm(&want));
        p2_vec3 z = t_vec3(&r), zm;
        CU_ASSERT_EQUAL_FATAL(p2_map_point(&zm, &h, &z, TOL), P2_OK);
        CU_ASSERT_DOUBLE_EQUAL(dot(&lm, &zm), dot(&l, &z), 1e-14 * norm(&l) * norm(&z) * 8);
        /* (kH)^-T l = H^-T l / k, exactly for a power of two */
        p2_mat3 hk = mat_scaled(&h, 0x1p+700);
        p2_vec3 lk;
        CU_ASSERT_EQUAL(p2_map_line(&lk, &hk, &l, TOL), P2_OK);
        for (int i = 0; i < 3; i++)
            CU_ASSERT_EQUAL(lk.v[i], lm.v[i] * 0x1p-700);
    }
    /* the line at infinity is fixed by an affinity */
    p2_mat3 ha = {{{2, 1, 5}, {-1, 3, 7}, {0, 0, 4}}};
    p2_vec3 linf = {{0, 0, 1}}, out;
    CU_ASSERT_EQUAL(p2_map_line(&out, &ha, &linf, TOL), P2_OK);
    CU_ASSERT_EQUAL(out.v[0], 0.0);
    CU_ASSERT_EQUAL(out.v[1], 0.0);
    CU_ASSERT(out.v[2] > 0);
    /* under a projective H it becomes H^-T l_inf; its preimage, the
     * vanishing line, is H^T l_inf = the third row of H */
    p2_vec3 h3 = {{HSWAP.m[2][0], HSWAP.m[2][1], HSWAP.m[2][2]}};
    CU_ASSERT_EQUAL(p2_map_line(&out, &HSWAP, &h3, TOL), P2_OK);
    CU_ASSERT_EQUAL(out.v[0], 0.0);
    CU_ASSERT_EQUAL(out.v[1], 0.0);
    /* singular and nearly singular H, whatever its scale */
    p2_mat3 s = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}}, hz = {{{0}}};
    p2_vec3 l = {{1, 2, 3}}, keep = out, zero = {{0, 0, 0}};
    T_STATUS(p2_map_line(&out, &s, &l, 0.0), P2_EDEGENERATE);
    T_STATUS(p2_map_line(&out, &hz, &l, 0.0), P2_EDEGENERATE);
    T_STATUS(p2_map_line(&out, &H215, &zero, TOL), P2_EDEGENERATE);
    for (int e = -200; e <= 200; e += 100) {
        double k = pow(10.0, e);
        p2_mat3 n = {{{k, 0, 0}, {0, k, 0}, {0, 0, k * 1e-9}}};
        T_STATUS(p2_map_line(&out, &n, &l, 1e-8), P2_EDEGENERATE);
        p2_vec3 ok;
        CU_ASSERT_EQUAL(p2_map_line(&ok, &n, &l, 1e-10), P2_OK);
        CU_ASSERT(isfinite(ok.v[0]) && isfinite(ok.v[2]));
    }
    T_UNTOUCHED(&out, &keep);
}

static void test_map_conics(void)
{
    t_rng r = {203};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat3 h = t_homography(&r), c = random_symmetric(&r), cm, cs, csm, adj_cm;
        CU_ASSERT_EQUAL_FATAL(p2_map_conic(&cm, &h, &c, TOL), P2_OK);
        /* x'^T C' x' = x^T H^T H^-T C H^-1 H x = x^T C x (HZ result 2.13) */
        p2_vec3 x = t_vec3(&r), xm;
        CU_ASSERT_EQUAL_FATAL(p2_map_point(&xm, &h, &x, TOL), P2_OK);
        CU_ASSERT_DOUBLE_EQUAL(quad(&cm, &xm), quad(&c, &x), 1e-13);
        /* symmetric in, symmetric out, exactly */
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                CU_ASSERT_EQUAL(cm.m[i][j], cm.m[j][i]);
        /* the dual conic C* = adj C maps to adj C' up to scale (HZ result 2.14) */
        CU_ASSERT_EQUAL(p2_mat3_adjugate(&cs, &c), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_map_dual_conic(&csm, &h, &cs), P2_OK);
        CU_ASSERT_EQUAL(p2_mat3_adjugate(&adj_cm, &cm), P2_OK);
        double det;
        CU_ASSERT_EQUAL(p2_mat3_det(&det, &c), P2_OK);
        if (fabs(det) > 1e-3) /* adj of a nearly degenerate C is ill-conditioned */
            CU_ASSERT(T_PROJ_DIST_MAT3(&csm, &adj_cm) < 1e-12);
        /* the dual conic map is H C* H^T exactly, for the tangent lines:
         * l'^T C*' l' = l^T C* l */
        p2_vec3 l = t_vec3(&r), lm;
        CU_ASSERT_EQUAL_FATAL(p2_map_line(&lm, &h, &l, TOL), P2_OK);
        CU_ASSERT_DOUBLE_EQUAL(quad(&csm, &lm), quad(&cs, &l), 1e-13);
        /* scale invariance: kH gives C'/k^2 and k^2 C*' */
        p2_mat3 hk = mat_scaled(&h, -0x1p-400), cmk, csmk;
        CU_ASSERT_EQUAL(p2_map_conic(&cmk, &hk, &c, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_map_dual_conic(&csmk, &hk, &cs), P2_OK);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                CU_ASSERT_EQUAL(cmk.m[i][j], cm.m[i][j] * 0x1p+800);
                CU_ASSERT_EQUAL(csmk.m[i][j], csm.m[i][j] * 0x1p-800);
            }
    }
    /* a degenerate conic of two lines (HZ example 2.8) maps to the two mapped
     * lines: C = l m^T + m l^T -> l' m'^T + m' l'^T */
    p2_vec3 l = {{1, 0, -1}}, m = {{0, 1, -2}}, lm, mm;
    p2_mat3 c, cm, want;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c.m[i][j] = l.v[i] * m.v[j] + m.v[i] * l.v[j];
    CU_ASSERT_EQUAL(p2_map_conic(&cm, &H215, &c, TOL), P2_OK);
    CU_ASSERT_EQUAL(p2_map_line(&lm, &H215, &l, TOL), P2_OK);
    CU_ASSERT_EQUAL(p2_map_line(&mm, &H215, &m, TOL), P2_OK);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            want.m[i][j] = lm.v[i] * mm.v[j] + mm.v[i] * lm.v[j];
    CU_ASSERT(T_PROJ_DIST_MAT3(&cm, &want) < 1e-13);
    /* errors */
    p2_mat3 s = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}}, zero = {{{0}}}, out, keep;
    memset(&out, 0x77, sizeof out);
    keep = out;
    T_STATUS(p2_map_conic(&out, &s, &c, 0.0), P2_EDEGENERATE);
    T_STATUS(p2_map_conic(&out, &zero, &c, 0.0), P2_EDEGENERATE);
    T_STATUS(p2_map_conic(&out, &H215, &zero, TOL), P2_EDEGENERATE);
    p2_mat3 near = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1e-9}}};
    T_STATUS(p2_map_conic(&out, &near, &c, 1e-8), P2_EDEGENERATE);
    T_STATUS(p2_map_dual_conic(&out, &zero, &c), P2_EDEGENERATE);
    T_STATUS(p2_map_dual_conic(&out, &H215, &zero), P2_EDEGENERATE);
    T_UNTOUCHED(&out, &keep);
    /* no inverse in the dual map: a singular H is fine */
    CU_ASSERT_EQUAL(p2_map_dual_conic(&out, &s, &c), P2_OK);
    /* aliasing */
    p2_mat3 ca = c;
    CU_ASSERT_EQUAL(p2_map_conic(&ca, &H215, &ca, TOL), P2_OK);
    CU_ASSERT(memcmp(&ca, &cm, sizeof ca) == 0);
}

/* the batch arithmetic, written out: u (1/w), v (1/w) */
static int ref_map(double out[2], const p2_mat3 *h, double x, double y, double tol)
{
    double u = h->m[0][0] * x + h->m[0][1] * y + h->m[0][2];
    double v = h->m[1][0] * x + h->m[1][1] * y + h->m[1][2];
    double w = h->m[2][0] * x + h->m[2][1] * y + h->m[2][2];
    double r = 1.0 / w;
    out[0] = u * r;
    out[1] = v * r;
    return !(fabs(w) > tol * fmax(fabs(u), fabs(v))) || !isfinite(out[0]) || !isfinite(out[1]);
}

static void test_map_points_batch(void)
{
    t_rng r = {204};
    /* n = 4k + 3 exercises the vector loop and its scalar tail */
    for (size_t n = 1; n <= 67; n += 11) {
        p2_mat3 h = t_homography(&r);
        double *xy = malloc(2 * n * sizeof(double)), *out = malloc(2 * n * sizeof(double));
        unsigned char *flags = malloc(n);
        CU_ASSERT_FATAL(xy && out && flags);
        for (size_t i = 0; i < 2 * n; i++)
            xy[i] = t_uniform(&r, -2, 2);
        size_t n_ideal = 99;
        CU_ASSERT_EQUAL_FATAL(p2_map_points(out, &n_ideal, flags, &h, n, xy, TOL), P2_OK);
        size_t count = 0;
        for (size_t i = 0; i < n; i++) {
            double want[2];
            int ideal = ref_map(want, &h, xy[2 * i], xy[2 * i + 1], TOL);
            count += (size_t)ideal;
            CU_ASSERT_EQUAL(flags[i], ideal);
            if (!ideal) { /* bit for bit, whichever loop ran */
                CU_ASSERT_EQUAL(out[2 * i], want[0]);
                CU_ASSERT_EQUAL(out[2 * i + 1], want[1]);
            }
            /* and the homogeneous map, normalised, to an ulp or two */
            p2_vec3 x = {{xy[2 * i], xy[2 * i + 1], 1}}, y, yn;
            CU_ASSERT_EQUAL(p2_map_point(&y, &h, &x, TOL), P2_OK);
            if (p2_point_normalize(&yn, &y, TOL) == P2_OK) {
                CU_ASSERT_DOUBLE_EQUAL(out[2 * i], yn.v[0], 4 * DBL_EPSILON * fabs(yn.v[0]));
                CU_ASSERT_DOUBLE_EQUAL(out[2 * i + 1], yn.v[1], 4 * DBL_EPSILON * fabs(yn.v[1]));
            }
        }
        CU_ASSERT_EQUAL(n_ideal, count);
        /* the same with out = xy and no flags */
        double *copy = malloc(2 * n * sizeof(double));
        CU_ASSERT_FATAL(copy != NULL);
        memcpy(copy, out, 2 * n * sizeof(double));
        CU_ASSERT_EQUAL(p2_map_points(xy, &n_ideal, NULL, &h, n, xy, TOL), P2_OK);
        CU_ASSERT_EQUAL(n_ideal, count);
        for (size_t i = 0; i < 2 * n; i++)
            CU_ASSERT(xy[i] == copy[i] || (isnan(xy[i]) && isnan(copy[i])));
        /* kH: the same quotients, bit for bit for a power of two k (the
         * library works on H scaled by a power of two anyway) */
        p2_mat3 hk = mat_scaled(&h, -0x1p-1000);
        double *outk = malloc(2 * n * sizeof(double));
        CU_ASSERT_FATAL(outk != NULL);
        size_t n_ideal_k = 0;
        CU_ASSERT_EQUAL(p2_map_points(outk, &n_ideal_k, NULL, &hk, n, xy, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_map_points(out, &n_ideal, NULL, &h, n, xy, TOL), P2_OK);
        CU_ASSERT_EQUAL(n_ideal_k, n_ideal);
        for (size_t i = 0; i < 2 * n; i++)
            CU_ASSERT(outk[i] == out[i] || (isnan(outk[i]) && isnan(out[i])));
        free(outk);
        free(copy);
        free(xy);
        free(out);
        free(flags);
    }
}

static void test_map_points_ideal(void)
{
    /* HSWAP sends (x, y) to (1/x, y/x): the points with x = 0 go to
     * infinity, exactly; h33 = 0 */
    const double xy[] = {2, 3, 0, 1, -4, 8, 0, -5, 1, 1, 0.5, 0};
    double out[12];
    unsigned char flags[6];
    size_t n_ideal = 0;
    CU_ASSERT_EQUAL(p2_map_points(out, &n_ideal, flags, &HSWAP, 6, xy, 0.0), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 2);
    const unsigned char want_flags[] = {0, 1, 0, 1, 0, 0};
    CU_ASSERT(memcmp(flags, want_flags, 6) == 0);
    CU_ASSERT_EQUAL(out[0], 0.5);
    CU_ASSERT_EQUAL(out[1], 1.5);
    CU_ASSERT(isnan(out[2]) && isnan(out[3]) && isnan(out[6]) && isnan(out[7]));
    CU_ASSERT_EQUAL(out[8], 1.0);
    CU_ASSERT_EQUAL(out[10], 2.0);
    CU_ASSERT_EQUAL(out[11], 0.0);
    /* the tolerance: |w'| <= tol max(|x'|, |y'|), with scaled H alike */
    const double near[] = {1e-9, 0, 1e-9, 1e-9};
    p2_mat3 hk = mat_scaled(&HSWAP, -1e200);
    CU_ASSERT_EQUAL(p2_map_points(out, &n_ideal, flags, &hk, 2, near, 1e-8), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 2);
    CU_ASSERT_EQUAL(p2_map_points(out, &n_ideal, flags, &hk, 2, near, 1e-10), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 0);
    CU_ASSERT_DOUBLE_EQUAL(out[0], 1e9, 1e9 * DBL_EPSILON);

    /* a projective H: the points of its vanishing line H^T l_inf (the
     * third row) map to infinity; on random data the rounding of w' is
     * ~eps relative, so tol = 1e-12 flags them all and no other point */
    t_rng r = {205};
    for (int k = 0; k < 100; k++) {
        p2_mat3 h = t_homography(&r);
        enum { N = 37 };
        double pts[2 * N], img[2 * N];
        unsigned char fl[N];
        for (int i = 0; i < N; i++) {
            double x = t_uniform(&r, -3, 3);
            pts[2 * i] = x;
            if (i % 3 == 0) /* on h31 x + h32 y + h33 = 0 */
                pts[2 * i + 1] = -(h.m[2][0] * x + h.m[2][2]) / h.m[2][1];
            else
                pts[2 * i + 1] = t_uniform(&r, -3, 3);
        }
        size_t ni = 0;
        CU_ASSERT_EQUAL_FATAL(p2_map_points(img, &ni, fl, &h, N, pts, TOL), P2_OK);
        size_t want = 0;
        for (int i = 0; i < N; i++) {
            double w = h.m[2][0] * pts[2 * i] + h.m[2][1] * pts[2 * i + 1] + h.m[2][2];
            int expect = i % 3 == 0 ? 1 : (fabs(w) < 1e-6 ? -1 : 0);
            if (expect >= 0)
                CU_ASSERT_EQUAL(fl[i], expect);
            want += fl[i];
            CU_ASSERT(fl[i] ? isnan(img[2 * i]) : isfinite(img[2 * i]));
        }
        CU_ASSERT_EQUAL(ni, want);
        /* and an affine H maps no finite point to infinity */
        p2_mat3 ha = h;
        ha.m[2][0] = ha.m[2][1] = 0.0;
        CU_ASSERT_EQUAL(p2_map_points(img, &ni, NULL, &ha, N, pts, TOL), P2_OK);
        CU_ASSERT_EQUAL(ni, 0);
    }
}

static void test_map_points_h(void)
{
    t_rng r = {206};
    enum { N = 29 };
    double p[3 * N], out[3 * N];
    p2_mat3 h = t_homography(&r);
    for (int i = 0; i < 3 * N; i++)
        p[i] = t_uniform(&r, -1, 1);
    p[3 * 5 + 2] = 0.0; /* an ideal point */
    CU_ASSERT_EQUAL(p2_map_points_h(out, &h, N, p), P2_OK);
    for (int i = 0; i < N; i++) {
        p2_vec3 x = {{p[3 * i], p[3 * i + 1], p[3 * i + 2]}}, y;
        CU_ASSERT_EQUAL(p2_mat3_mul_vec(&y, &h, &x), P2_OK);
        CU_ASSERT(memcmp(out + 3 * i, y.v, sizeof y.v) == 0);
    }
    /* an affine H keeps the ideal point ideal, exactly */
    p2_mat3 ha = h;
    ha.m[2][0] = ha.m[2][1] = 0.0;
    CU_ASSERT_EQUAL(p2_map_points_h(out, &ha, N, p), P2_OK);
    CU_ASSERT_EQUAL(out[3 * 5 + 2], 0.0);
    /* in place */
    double q[3 * N];
    memcpy(q, p, sizeof q);
    CU_ASSERT_EQUAL(p2_map_points_h(out, &h, N, p), P2_OK);
    CU_ASSERT_EQUAL(p2_map_points_h(q, &h, N, q), P2_OK);
    CU_ASSERT(memcmp(q, out, sizeof q) == 0);
    /* n = 0 is an empty batch */
    CU_ASSERT_EQUAL(p2_map_points_h(NULL, &h, 0, NULL), P2_OK);
}

static void test_batch_bad_input(void)
{
    enum { N = 9 };
    double xy[2 * N], xyw[3 * N], out[3 * N], keep[3 * N];
    unsigned char flags[N], fkeep[N];
    for (int i = 0; i < 3 * N; i++)
        xyw[i] = 1.0 + i;
    for (int i = 0; i < 2 * N; i++)
        xy[i] = 0.5 * i;
    memset(out, 0x42, sizeof out);
    memcpy(keep, out, sizeof out);
    memset(flags, 7, sizeof flags);
    memcpy(fkeep, flags, sizeof flags);
    size_t n_ideal = 42;
    const p2_mat3 *h = &H215;

    T_STATUS(p2_map_points(NULL, &n_ideal, flags, h, N, xy, TOL), P2_EINVAL);
    T_STATUS(p2_map_points(out, NULL, flags, h, N, xy, TOL), P2_EINVAL);
    T_STATUS(p2_map_points(out, &n_ideal, flags, NULL, N, xy, TOL), P2_EINVAL);
    T_STATUS(p2_map_points(out, &n_ideal, flags, h, N, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_map_points(out, &n_ideal, flags, h, SIZE_MAX / 8, xy, TOL), P2_EINVAL);
    T_STATUS(p2_map_points(out, &n_ideal, flags, h, N, xy, -1.0), P2_EINVAL);
    T_STATUS(p2_map_points(out, &n_ideal, flags, h, N, xy, NAN), P2_EINVAL);
    T_STATUS(p2_map_points(out, &n_ideal, flags, h, N, xy, INFINITY), P2_EINVAL);
    T_STATUS(p2_map_points_h(NULL, h, N, xyw), P2_EINVAL);
    T_STATUS(p2_map_points_h(out, NULL, N, xyw), P2_EINVAL);
    T_STATUS(p2_map_points_h(out, h, N, NULL), P2_EINVAL);
    T_STATUS(p2_map_points_h(out, h, SIZE_MAX / 8, xyw), P2_EINVAL);

    p2_mat3 hz = {{{0}}};
    T_STATUS(p2_map_points(out, &n_ideal, flags, &hz, N, xy, TOL), P2_EDEGENERATE);
    T_STATUS(p2_map_points_h(out, &hz, N, xyw), P2_EDEGENERATE);
    /* NaN is reported first, before a degenerate H */
    double nan_xy[2] = {NAN, 1}, nan_xyw[3] = {1, NAN, 1};
    T_STATUS(p2_map_points(out, &n_ideal, flags, &hz, 1, nan_xy, TOL), P2_ENONFINITE);
    T_STATUS(p2_map_points_h(out, &hz, 1, nan_xyw), P2_ENONFINITE);
    /* a bad coordinate deep inside a long array, where the vector loops
     * look for it */
    enum { LONG = 1000 };
    double *big = malloc(3 * LONG * sizeof(double)), *bout = malloc(3 * LONG * sizeof(double));
    CU_ASSERT_FATAL(big && bout);
    for (int i = 0; i < 3 * LONG; i++)
        big[i] = 1.0;
    for (int pos = 0; pos < 3 * LONG; pos += 97) {
        big[pos] = INFINITY;
        memset(bout, 0, 3 * LONG * sizeof(double));
        if (pos < 2 * LONG)
            T_STATUS(p2_map_points(bout, &n_ideal, NULL, h, LONG, big, TOL), P2_ENONFINITE);
        T_STATUS(p2_map_points_h(bout, h, LONG, big), P2_ENONFINITE);
        for (int i = 0; i < 3 * LONG; i++)
            if (bout[i] != 0.0) {
                CU_FAIL("output written on failure");
                break;
            }
        big[pos] = 1.0;
    }
    free(big);
    free(bout);

    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++) {
        for (int k = 0; k < 9; k++) {
            p2_mat3 hn = H215;
            hn.m[k / 3][k % 3] = bad[b];
            T_STATUS(p2_map_points(out, &n_ideal, flags, &hn, N, xy, TOL), P2_ENONFINITE);
            T_STATUS(p2_map_points_h(out, &hn, N, xyw), P2_ENONFINITE);
        }
        /* a bad coordinate anywhere, the last one included: nothing written,
         * even in place */
        for (int i = 0; i < 2 * N; i++) {
            double save = xy[i];
            xy[i] = bad[b];
            T_STATUS(p2_map_points(out, &n_ideal, flags, h, N, xy, TOL), P2_ENONFINITE);
            double inplace[2 * N];
            memcpy(inplace, xy, sizeof inplace);
            T_STATUS(p2_map_points(inplace, &n_ideal, NULL, h, N, inplace, TOL), P2_ENONFINITE);
            CU_ASSERT(memcmp(inplace, xy, sizeof inplace) == 0 || isnan(bad[b]));
            xy[i] = save;
        }
        for (int i = 0; i < 3 * N; i++) {
            double save = xyw[i];
            xyw[i] = bad[b];
            T_STATUS(p2_map_points_h(out, h, N, xyw), P2_ENONFINITE);
            xyw[i] = save;
        }
    }
    CU_ASSERT(memcmp(out, keep, sizeof out) == 0);
    CU_ASSERT(memcmp(flags, fkeep, sizeof flags) == 0);
    CU_ASSERT_EQUAL(n_ideal, 42);
    /* n = 0: an empty batch, NULL arrays allowed */
    CU_ASSERT_EQUAL(p2_map_points(NULL, &n_ideal, NULL, h, 0, NULL, TOL), P2_OK);
    CU_ASSERT_EQUAL(n_ideal, 0);
}

static void test_fixed_bad_input(void)
{
    p2_vec3 x = {{1, 2, 3}}, out = {{9, 9, 9}}, keep = out;
    p2_mat3 c = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, mo, mkeep;
    memset(&mo, 0x11, sizeof mo);
    mkeep = mo;
    const p2_mat3 *h = &H215;
    T_STATUS(p2_map_point(NULL, h, &x, TOL), P2_EINVAL);
    T_STATUS(p2_map_point(&out, NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_map_point(&out, h, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_map_line(NULL, h, &x, TOL), P2_EINVAL);
    T_STATUS(p2_map_line(&out, NULL, &x, TOL), P2_EINVAL);
    T_STATUS(p2_map_line(&out, h, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_map_conic(NULL, h, &c, TOL), P2_EINVAL);
    T_STATUS(p2_map_conic(&mo, NULL, &c, TOL), P2_EINVAL);
    T_STATUS(p2_map_conic(&mo, h, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_map_dual_conic(NULL, h, &c), P2_EINVAL);
    T_STATUS(p2_map_dual_conic(&mo, NULL, &c), P2_EINVAL);
    T_STATUS(p2_map_dual_conic(&mo, h, NULL), P2_EINVAL);
    const double bad_tol[] = {-1.0, NAN, INFINITY};
    for (int b = 0; b < 3; b++) {
        T_STATUS(p2_map_point(&out, h, &x, bad_tol[b]), P2_EINVAL);
        T_STATUS(p2_map_line(&out, h, &x, bad_tol[b]), P2_EINVAL);
        T_STATUS(p2_map_conic(&mo, h, &c, bad_tol[b]), P2_EINVAL);
    }
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int b = 0; b < 3; b++)
        for (int k = 0; k < 9; k++) {
            p2_mat3 hn = H215, cn = c;
            hn.m[k / 3][k % 3] = bad[b];
            cn.m[k / 3][k % 3] = bad[b];
            T_STATUS(p2_map_point(&out, &hn, &x, TOL), P2_ENONFINITE);
            T_STATUS(p2_map_line(&out, &hn, &x, TOL), P2_ENONFINITE);
            T_STATUS(p2_map_conic(&mo, &hn, &c, TOL), P2_ENONFINITE);
            T_STATUS(p2_map_conic(&mo, h, &cn, TOL), P2_ENONFINITE);
            T_STATUS(p2_map_dual_conic(&mo, &hn, &c), P2_ENONFINITE);
            T_STATUS(p2_map_dual_conic(&mo, h, &cn), P2_ENONFINITE);
            if (k < 3) {
                p2_vec3 xn = x;
                xn.v[k] = bad[b];
                T_STATUS(p2_map_point(&out, h, &xn, TOL), P2_ENONFINITE);
                T_STATUS(p2_map_line(&out, h, &xn, TOL), P2_ENONFINITE);
            }
        }
    T_UNTOUCHED(&out, &keep);
    T_UNTOUCHED(&mo, &mkeep);
}

/* p2_map_points_flagged: the images and flags of p2_map_points for the
 * finite points, bit for bit, whatever the level, in place too; a point
 * with a NaN or an infinity flagged 2 with a NaN image, the call P2_OK;
 * only H checked first (the exact codes, nothing written) */
static void test_map_points_flagged(void)
{
    t_rng r = {205};
    for (size_t n = 1; n <= 200; n += 13) {
        p2_mat3 h = t_homography(&r);
        double *xy = malloc(16 * n), *a = malloc(16 * n), *b = malloc(16 * n);
        unsigned char *fa = malloc(n), *fb = malloc(n);
        CU_ASSERT_FATAL(xy && a && b && fa && fb);
        for (size_t i = 0; i < 2 * n; i++)
            xy[i] = t_uniform(&r, -2, 2);
        for (size_t i = 0; i < n; i += 9) /* some on the vanishing line */
            xy[2 * i + 1] = -(h.m[2][0] * xy[2 * i] + h.m[2][2]) / h.m[2][1];
        size_t na = 0, nb = 0;
        CU_ASSERT_EQUAL_FATAL(p2_map_points(a, &na, fa, &h, n, xy, TOL), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_map_points_flagged(b, &nb, fb, &h, n, xy, TOL), P2_OK);
        CU_ASSERT_EQUAL(na, nb);
        CU_ASSERT(memcmp(fa, fb, n) == 0);
        CU_ASSERT(memcmp(a, b, 16 * n) == 0);
        /* now some points not finite */
        size_t bad = 0;
        for (size_t i = 2; i < n; i += 5, bad++)
            xy[2 * i + i % 2] = i % 3 == 0 ? NAN : i % 3 == 1 ? INFINITY : -INFINITY;
        if (bad)
            CU_ASSERT_EQUAL(p2_map_points(a, &na, fa, &h, n, xy, TOL), P2_ENONFINITE);
        size_t flagged = 0;
        CU_ASSERT_EQUAL_FATAL(p2_map_points_flagged(b, &nb, fb, &h, n, xy, TOL), P2_OK);
        for (size_t i = 0; i < n; i++) {
            int finite = isfinite(xy[2 * i]) && isfinite(xy[2 * i + 1]);
            double want[2];
            int ideal = finite ? ref_map(want, &h, xy[2 * i], xy[2 * i + 1], TOL) : 1;
            CU_ASSERT_EQUAL(fb[i], finite ? (ideal ? P2_POINT_IDEAL : P2_POINT_FINITE)
                                          : P2_POINT_NONFINITE);
            flagged += fb[i] != P2_POINT_FINITE;
            if (fb[i] != P2_POINT_FINITE) {
                CU_ASSERT(isnan(b[2 * i]) && isnan(b[2 * i + 1]));
            } else {
                CU_ASSERT(b[2 * i] == want[0] && b[2 * i + 1] == want[1]);
            }
        }
        CU_ASSERT_EQUAL(nb, flagged);
        CU_ASSERT(nb >= bad);
        /* in place, no flags: the same images */
        CU_ASSERT_EQUAL(p2_map_points_flagged(xy, &na, NULL, &h, n, xy, TOL), P2_OK);
        CU_ASSERT_EQUAL(na, nb);
        for (size_t i = 0; i < 2 * n; i++)
            CU_ASSERT(xy[i] == b[i] || (isnan(xy[i]) && isnan(b[i])));
        free(xy);
        free(a);
        free(b);
        free(fa);
        free(fb);
    }
    /* the codes, nothing written */
    double xy[4] = {1, 2, 3, 4}, out[4] = {7, 7, 7, 7};
    unsigned char f[2] = {9, 9};
    size_t c = 42;
    p2_mat3 hn = H215, z = {{{0}}};
    hn.m[1][2] = NAN;
    CU_ASSERT_EQUAL(p2_map_points_flagged(out, &c, f, NULL, 2, xy, TOL), P2_EINVAL);
    CU_ASSERT_EQUAL(p2_map_points_flagged(out, NULL, f, &H215, 2, xy, TOL), P2_EINVAL);
    CU_ASSERT_EQUAL(p2_map_points_flagged(NULL, &c, f, &H215, 2, xy, TOL), P2_EINVAL);
    CU_ASSERT_EQUAL(p2_map_points_flagged(out, &c, f, &H215, 2, NULL, TOL), P2_EINVAL);
    CU_ASSERT_EQUAL(p2_map_points_flagged(out, &c, f, &H215, SIZE_MAX / 8, xy, TOL), P2_EINVAL);
    CU_ASSERT_EQUAL(p2_map_points_flagged(out, &c, f, &H215, 2, xy, -1.0), P2_EINVAL);
    CU_ASSERT_EQUAL(p2_map_points_flagged(out, &c, f, &H215, 2, xy, NAN), P2_EINVAL);
    CU_ASSERT_EQUAL(p2_map_points_flagged(out, &c, f, &hn, 2, xy, TOL), P2_ENONFINITE);
    CU_ASSERT_EQUAL(p2_map_points_flagged(out, &c, f, &z, 2, xy, TOL), P2_EDEGENERATE);
    CU_ASSERT(c == 42 && f[0] == 9 && f[1] == 9 && out[0] == 7 && out[3] == 7);
    /* n = 0: the arrays may be NULL */
    CU_ASSERT_EQUAL(p2_map_points_flagged(NULL, &c, NULL, &H215, 0, NULL, TOL), P2_OK);
    CU_ASSERT_EQUAL(c, 0);
}

/* similarity [s c, -s n, tx; s n, s c, ty; 0 0 1] of angle a */
static p2_mat3 sim(double s, double a, double tx, double ty)
{
    p2_mat3 m = {{{s * cos(a), -s * sin(a), tx}, {s * sin(a), s * cos(a), ty}, {0, 0, 1}}};
    return m;
}

/* the rounding bound of coordinate k of the image (u/w, v/w) of (x, y)
 * by h: eps (|h_k0 x| + |h_k1 y| + |h_k2| + |y_k| (|h20 x| + |h21 y| +
 * |h22|)) / |w|, the sums' terms being what their roundings scale with */
static double lane_bound(const p2_mat3 *h, double x, double y, int k, double yk)
{
    const double *a = h->m[k], *c = h->m[2];
    double w = c[0] * x + c[1] * y + c[2];
    return DBL_EPSILON * (fabs(a[0] * x) + fabs(a[1] * y) + fabs(a[2])
                          + fabs(yk) * (fabs(c[0] * x) + fabs(c[1] * y) + fabs(c[2]))) / fabs(w);
}

/* p2_map_points_flagged in another frame and for k H: the source moved by
 * a seeded similarity S (translated by 1e8 x the points' size, scaled by
 * 10^+-100), the destination by D; H' = D H S^-1 maps S x to D (H x).
 * The flags are the same, the images D's of the first frame's to the
 * rounding of the translations; k H gives the same bits
 * for k = -2^-900 and the same flags and images to an ulp for k = 3.
 * The frames are compared with tol = 0, the exact test: with tol > 0 an
 * image is ideal beyond 1/tol in the destination's own units (the page's
 * rule), which a scale of 1e100 of the destination crosses by design. */
static void test_map_points_flagged_frames(void)
{
    t_rng r = {206};
    enum { N = 60 };
    double xy[2 * N], y0[2 * N], xs[2 * N], ys[2 * N], yk[2 * N];
    unsigned char f0[N], fs[N], fk[N];
    for (int t = 0; t < 12; t++) {
        p2_mat3 h = t_homography(&r);
        for (int i = 0; i < 2 * N; i++)
            xy[i] = t_uniform(&r, -5, 5); /* size L = 10 */
        xy[2 * 7] = NAN;
        xy[2 * 11 + 1] = INFINITY;
        size_t c0, cs, ck;
        CU_ASSERT_EQUAL_FATAL(p2_map_points_flagged(y0, &c0, f0, &h, N, xy, 0.0), P2_OK);
        double ks = t % 2 ? 1e100 : 1e-100, kd = t % 3 ? 1e-100 : 1e100;
        double a = t_uniform(&r, -3, 3);
        p2_mat3 S = sim(ks, a, 1e9 * ks, -1e9 * ks);
        p2_mat3 D = sim(kd, t_uniform(&r, -3, 3), -1e9 * kd, 1e9 * kd);
        /* S^-1 = [R^T / s, -R^T t / s], written out (an inverse of this
         * range is beyond the tolerance tests of a general inverse) */
        p2_mat3 si = sim(1.0 / ks, -a, 0, 0), dh, hp;
        si.m[0][2] = -(si.m[0][0] * S.m[0][2] + si.m[0][1] * S.m[1][2]);
        si.m[1][2] = -(si.m[1][0] * S.m[0][2] + si.m[1][1] * S.m[1][2]);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_mul(&dh, &D, &h), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_mul(&hp, &dh, &si), P2_OK);
        for (int i = 0; i < N; i++) {
            const double *x = xy + 2 * i, *m = S.m[0], *n = S.m[1];
            xs[2 * i] = m[0] * x[0] + m[1] * x[1] + m[2];
            xs[2 * i + 1] = n[0] * x[0] + n[1] * x[1] + n[2];
        }
        CU_ASSERT_EQUAL_FATAL(p2_map_points_flagged(ys, &cs, fs, &hp, N, xs, 0.0), P2_OK);
        CU_ASSERT_EQUAL(cs, c0);
        CU_ASSERT(memcmp(fs, f0, N) == 0);
        for (int i = 0; i < N; i++) {
            if (f0[i] != P2_POINT_FINITE) {
                CU_ASSERT(isnan(ys[2 * i]) && isnan(ys[2 * i + 1]));
                continue;
            }
            const double *y = y0 + 2 * i, *m = D.m[0], *n = D.m[1];
            double u = m[0] * y[0] + m[1] * y[1] + m[2], v = n[0] * y[0] + n[1] * y[1] + n[2];
            /* the roundings of the moved frame, whose terms carry the
             * translations (H' itself is two products of them) */
            const double *x = xs + 2 * i;
            CU_ASSERT(fabs(ys[2 * i] - u) <= 64 * lane_bound(&hp, x[0], x[1], 0, u));
            CU_ASSERT(fabs(ys[2 * i + 1] - v) <= 64 * lane_bound(&hp, x[0], x[1], 1, v));
        }
        /* k H */
        p2_mat3 hk = mat_scaled(&h, -0x1p-900);
        CU_ASSERT_EQUAL_FATAL(p2_map_points_flagged(yk, &ck, fk, &hk, N, xy, 0.0), P2_OK);
        CU_ASSERT(ck == c0 && memcmp(fk, f0, N) == 0);
        for (int i = 0; i < 2 * N; i++)
            CU_ASSERT(yk[i] == y0[i] || (isnan(yk[i]) && isnan(y0[i])));
        hk = mat_scaled(&h, 3.0);
        CU_ASSERT_EQUAL_FATAL(p2_map_points_flagged(yk, &ck, fk, &hk, N, xy, 0.0), P2_OK);
        CU_ASSERT(ck == c0 && memcmp(fk, f0, N) == 0);
        for (int i = 0; i < 2 * N; i++)
            CU_ASSERT((isnan(yk[i]) && isnan(y0[i])) ||
                      fabs(yk[i] - y0[i]) <= 8 * lane_bound(&h, xy[i & ~1], xy[i | 1], i & 1,
                                                            y0[i]));
    }
}

static CU_TestInfo tests[] = {
    {"x' = Hx, map then unmap, ideal points, h33 = 0", test_map_point},
    {"l' = H^-T l: incidence preserved, singular H", test_map_line},
    {"C' = H^-T C H^-1 and C*' = H C* H^T agree", test_map_conics},
    {"batch of (n, 2) points: bit for bit, in place", test_map_points_batch},
    {"batch: images at infinity flagged and counted", test_map_points_ideal},
    {"batch of (n, 3) points", test_map_points_h},
    {"batch in one pass: points not finite flagged, not refused", test_map_points_flagged},
    {"batch in one pass: a change of frame, k H", test_map_points_flagged_frames},
    {"batch: NULL, NaN, Inf, bad tolerances, untouched", test_batch_bad_input},
    {"NULL, NaN, Inf and bad tolerances", test_fixed_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_map = {"map", NULL, NULL, NULL, NULL, tests};
