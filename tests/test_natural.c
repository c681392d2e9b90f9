/*
 * test_natural.c — the natural form of a homography (p2_homography_natural)
 * and its use by every estimator and rectification: the sign by the
 * points' vote, |h33| = 1 unless the origin maps to the horizon (as the
 * points see it) or H / |h33| overflows, then |H|_F = 1.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "testutil.h"

#define EPS DBL_EPSILON

static const double SQ[8] = {0, 0, 1, 0, 1, 1, 0, 1};

/* the images' w: in front when > 0 */
static double w_of(const p2_mat3 *h, const double *x)
{
    return h->m[2][0] * x[0] + h->m[2][1] * x[1] + h->m[2][2];
}

static long balance(const p2_mat3 *h, size_t n, const double *xy)
{
    long b = 0;
    for (size_t i = 0; i < n; i++) {
        double w = w_of(h, xy + 2 * i);
        b += (w > 0) - (w < 0);
    }
    return b;
}

static double frob(const p2_mat3 *h)
{
    double s = 0;
    for (int k = 0; k < 9; k++)
        s += h->m[k / 3][k % 3] * h->m[k / 3][k % 3];
    return sqrt(s);
}

/* every entry of a within ulps * eps of b's (relative to the entry) */
static int close_ulps(const p2_mat3 *a, const p2_mat3 *b, double ulps)
{
    for (int k = 0; k < 9; k++) {
        double x = a->m[k / 3][k % 3], y = b->m[k / 3][k % 3];
        if (!(fabs(x - y) <= ulps * EPS * fmax(fabs(x), fabs(y))))
            return 0;
    }
    return 1;
}

/* h is in the natural form for the n points src: the rule gives it back
 * (to an ulp: the unit norm is a sum of squares), the majority in front,
 * and h33 exactly +-1 or |H|_F = 1 */
static int is_natural(const p2_mat3 *h, size_t n, const double *src, double tol)
{
    p2_mat3 c = *h;
    if (p2_homography_natural(&c, n, src, tol) != P2_OK || !close_ulps(&c, h, 2))
        return 0;
    if (n > 0 && balance(h, n, src) < 0)
        return 0;
    return fabs(h->m[2][2]) == 1.0 || fabs(frob(h) - 1.0) <= 8 * EPS;
}

static p2_mat3 scaled(const p2_mat3 *h, double k)
{
    p2_mat3 r;
    for (int k2 = 0; k2 < 9; k2++)
        r.m[k2 / 3][k2 % 3] = k * h->m[k2 / 3][k2 % 3];
    return r;
}

/* n points in [0, 640) x [0, 480) */
static void points(double *xy, size_t n, t_rng *r)
{
    for (size_t i = 0; i < n; i++) {
        xy[2 * i] = t_uniform(r, 0, 640);
        xy[2 * i + 1] = t_uniform(r, 0, 480);
    }
}

static void map_xy(double *out, const p2_mat3 *h, size_t n, const double *xy)
{
    for (size_t i = 0; i < n; i++) {
        const double *x = xy + 2 * i;
        double w = w_of(h, x);
        out[2 * i] = (h->m[0][0] * x[0] + h->m[0][1] * x[1] + h->m[0][2]) / w;
        out[2 * i + 1] = (h->m[1][0] * x[0] + h->m[1][1] * x[1] + h->m[1][2]) / w;
    }
}

/* a mild perspective of the 640 x 480 picture, scaled to pixels */
static p2_mat3 view(t_rng *r)
{
    p2_mat3 h = t_homography(r);
    h.m[0][2] = t_uniform(r, -50, 50);
    h.m[1][2] = t_uniform(r, -50, 50);
    h.m[2][0] = t_uniform(r, -3e-4, 3e-4);
    h.m[2][1] = t_uniform(r, -3e-4, 3e-4);
    h.m[2][2] = 1.0;
    return h;
}

static void test_natural_errors(void)
{
    p2_mat3 h = {{{2, 0, 0}, {0, 2, 0}, {0, 0, 2}}}, c = h;
    T_STATUS(p2_homography_natural(NULL, 0, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_homography_natural(&h, 1, NULL, 1e-12), P2_EINVAL);
    T_STATUS(p2_homography_natural(&h, (size_t)-1 / 8, SQ, 1e-12), P2_EINVAL);
    T_STATUS(p2_homography_natural(&h, 4, SQ, -1e-12), P2_EINVAL);
    T_STATUS(p2_homography_natural(&h, 4, SQ, NAN), P2_EINVAL);
    T_STATUS(p2_homography_natural(&h, 4, SQ, INFINITY), P2_EINVAL);
    T_UNTOUCHED(&h, &c);
    p2_mat3 bad = h, bc;
    bad.m[1][2] = NAN;
    bc = bad;
    T_STATUS(p2_homography_natural(&bad, 4, SQ, 1e-12), P2_ENONFINITE);
    CU_ASSERT(memcmp(&bad, &bc, sizeof bad) == 0);
    bad.m[1][2] = -INFINITY;
    T_STATUS(p2_homography_natural(&bad, 0, NULL, 1e-12), P2_ENONFINITE);
    double sq[8];
    memcpy(sq, SQ, sizeof sq);
    sq[5] = INFINITY;
    T_STATUS(p2_homography_natural(&h, 4, sq, 1e-12), P2_ENONFINITE);
    T_UNTOUCHED(&h, &c);
    p2_mat3 zero, zc;
    memset(&zero, 0, sizeof zero);
    zero.m[0][1] = -0.0;
    zc = zero;
    T_STATUS(p2_homography_natural(&zero, 4, SQ, 1e-12), P2_EDEGENERATE);
    CU_ASSERT(memcmp(&zero, &zc, sizeof zero) == 0);
    /* n = 0 takes a NULL src; a tol >= 1 always gives the unit norm */
    T_STATUS(p2_homography_natural(&h, 0, NULL, 1e-12), P2_OK);
    CU_ASSERT(h.m[0][0] == 1 && h.m[2][2] == 1 && h.m[0][1] == 0);
    T_STATUS(p2_homography_natural(&h, 0, NULL, 1.0), P2_OK);
    CU_ASSERT(fabs(frob(&h) - 1) <= 4 * EPS && h.m[2][2] > 0);
}

/* the sign: the majority of the points in front, a tie keeping H's */
static void test_natural_vote(void)
{
    /* w = x - 1.5: three of 5 points in front (x = 2, 3, 4), two behind */
    const double xs[10] = {0, 0, 1, 5, 2, 0, 3, 9, 4, 1};
    p2_mat3 h = {{{1, 0, 0}, {0, 1, 0}, {1, 0, -1.5}}};
    for (int s = -1; s <= 1; s += 2) {
        p2_mat3 a = scaled(&h, s * 3.0);
        T_STATUS(p2_homography_natural(&a, 5, xs, 1e-12), P2_OK);
        CU_ASSERT(balance(&a, 5, xs) == 1);
        CU_ASSERT(a.m[2][2] == -1.0 && a.m[2][0] == 2.0 / 3.0);
    }
    /* a tie (2 and 2, and an ideal image): H's sign is kept */
    const double tie[10] = {0, 0, 1, 0, 2, 0, 3, 0, 1.5, 7};
    for (int s = -1; s <= 1; s += 2) {
        p2_mat3 a = scaled(&h, s * 2.0);
        T_STATUS(p2_homography_natural(&a, 5, tie, 1e-12), P2_OK);
        CU_ASSERT(a.m[2][2] == s * -1.0);
        CU_ASSERT(balance(&a, 5, tie) == 0);
        /* n = 0 alike */
        a = scaled(&h, s * 2.0);
        T_STATUS(p2_homography_natural(&a, 0, NULL, 1e-12), P2_OK);
        CU_ASSERT(a.m[2][2] == s * -1.0);
    }
}

/* the scale: the origin on the horizon as the points see it, and the
 * overflow of H / |h33|, take the unit norm */
static void test_natural_scale(void)
{
    /* w = x + y + h33 over points near (100, 100): h33 = 1e-13 of 200 */
    const double pts[4] = {100, 100, 90, 110};
    p2_mat3 h = {{{1, 0, 0}, {0, 1, 0}, {1, 1, 2e-11}}}, a = h;
    T_STATUS(p2_homography_natural(&a, 2, pts, 1e-12), P2_OK);
    CU_ASSERT(fabs(frob(&a) - 1) <= 4 * EPS && a.m[2][2] > 0 && a.m[2][2] < 2e-11);
    /* ten times more: the origin is 1e-12 away from the horizon, no more */
    h.m[2][2] = 4.0001e-10;
    a = h;
    T_STATUS(p2_homography_natural(&a, 2, pts, 1e-12), P2_OK);
    CU_ASSERT(a.m[2][2] == 1.0 && a.m[2][0] == 1.0 / 4.0001e-10);
    /* the same H without points: only h33 = 0 is the horizon */
    a = h;
    T_STATUS(p2_homography_natural(&a, 0, NULL, 1e-12), P2_OK);
    CU_ASSERT(a.m[2][2] == 1.0);
    h.m[2][2] = 0.0;
    a = h;
    T_STATUS(p2_homography_natural(&a, 0, NULL, 1e-12), P2_OK);
    CU_ASSERT(fabs(frob(&a) - 1) <= 4 * EPS && a.m[2][2] == 0);
    /* the overflow guard: h11 / h33 = 1e300 / 1e-10 */
    p2_mat3 o = {{{1e300, 0, 0}, {0, 1, 0}, {0, 0, 1e-10}}};
    T_STATUS(p2_homography_natural(&o, 1, pts, 0.0), P2_OK);
    CU_ASSERT(o.m[0][0] == 1.0 && fabs(o.m[2][2] - 1e-310) <= 1e-323 && o.m[1][1] == 1e-300);
    /* and where the unit norm cannot hold H either (1e-500): P2_ERANGE */
    p2_mat3 far = {{{1e300, 0, 0}, {0, 1, 0}, {0, 0, 1e-200}}}, fc = far;
    T_STATUS(p2_homography_natural(&far, 1, pts, 0.0), P2_ERANGE);
    CU_ASSERT(memcmp(&far, &fc, sizeof far) == 0);
    /* a subnormal H: the same as its normal multiple */
    p2_mat3 sub = {{{3e-310, 0, 0}, {0, 3e-310, 0}, {0, 0, 6e-310}}};
    T_STATUS(p2_homography_natural(&sub, 1, pts, 1e-12), P2_OK);
    CU_ASSERT(sub.m[2][2] == 1.0 && fabs(sub.m[0][0] - 0.5) <= EPS);
}

/* H and kH, k of either sign and |k| = 1e+-100: one natural form, bit for
 * bit for a power of 2 (kH is then exact), to 4 ulps for a decimal k (kH
 * rounds each entry once, the quotient h_ij / h33 once more) */
static void test_natural_invariance(void)
{
    t_rng r = {2112};
    double xy[2 * 20];
    const double ks[] = {0x1p332, -0x1p332, 0x1p-332, -0x1p-332, -1.0, 1e100, -1e100, 1e-100,
                         -1e-100, -3.0};
    for (int t = 0; t < 200; t++) {
        p2_mat3 h = t < 100 ? view(&r) : t_mat3(&r);
        points(xy, 20, &r);
        if (t % 4 == 3) /* the unit-norm branch: the origin on the horizon */
            h.m[2][2] = 1e-16 * (fabs(h.m[2][0]) + fabs(h.m[2][1]));
        p2_mat3 ref = h;
        CU_ASSERT_EQUAL_FATAL(p2_homography_natural(&ref, 20, xy, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&ref, 20, xy, 1e-12));
        /* a tie keeps each one's sign: then kH's form is sign(k) ref */
        int tie = balance(&ref, 20, xy) == 0;
        for (size_t j = 0; j < sizeof ks / sizeof ks[0]; j++) {
            p2_mat3 a = scaled(&h, ks[j]), want = scaled(&ref, tie && ks[j] < 0 ? -1.0 : 1.0);
            CU_ASSERT_EQUAL_FATAL(p2_homography_natural(&a, 20, xy, 1e-12), P2_OK);
            if (j < 5) {
                CU_ASSERT(memcmp(&a, &want, sizeof a) == 0);
            } else {
                CU_ASSERT(close_ulps(&a, &want, 4));
            }
        }
    }
}

/* A change of frame.  The destination's similarity D leaves the third row
 * and so the whole decision alone: natural(D H) has H's natural third row,
 * bit for bit.  The source's, S: natural(H S^-1) for the points S x is
 * natural(H) S^-1 up to a positive factor, with the same form (|h33| = 1)
 * when S only scales (10^+-100), and the same sign under a translation by
 * 10^8 the picture's size too. */
static void test_natural_frames(void)
{
    t_rng r = {77};
    double xy[2 * 12], sx[2 * 12];
    for (int t = 0; t < 100; t++) {
        p2_mat3 h = view(&r), ref = h;
        points(xy, 12, &r);
        CU_ASSERT_EQUAL_FATAL(p2_homography_natural(&ref, 12, xy, 1e-12), P2_OK);
        double s = pow(10.0, t_uniform(&r, -100, 100));
        double tr[2] = {s * t_uniform(&r, -1e3, 1e3), s * t_uniform(&r, -1e3, 1e3)};
        p2_mat3 d, dh;
        CU_ASSERT_EQUAL_FATAL(p2_similarity_make(&d, s, t_uniform(&r, -3, 3), tr, t % 2 ? 1 : -1),
                              P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_mul(&dh, &d, &h), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_homography_natural(&dh, 12, xy, 1e-12), P2_OK);
        CU_ASSERT(memcmp(dh.m[2], ref.m[2], sizeof ref.m[2]) == 0);
        /* the source scaled by s, then also translated by 1e8 x 640 s */
        for (int moved = 0; moved < 2; moved++) {
            double c[2] = {moved ? 6.4e10 * s : 0.0, moved ? -4.8e10 * s : 0.0};
            /* H S^-1, S = [s 0 c; 0 s c; 0 0 1]: columns 1, 2 over s, column
             * 3 minus their c */
            p2_mat3 hs = h;
            for (int i = 0; i < 3; i++) {
                hs.m[i][0] = h.m[i][0] / s;
                hs.m[i][1] = h.m[i][1] / s;
                hs.m[i][2] = h.m[i][2] - (hs.m[i][0] * c[0] + hs.m[i][1] * c[1]);
            }
            for (int i = 0; i < 12; i++) {
                sx[2 * i] = s * xy[2 * i] + c[0];
                sx[2 * i + 1] = s * xy[2 * i + 1] + c[1];
            }
            CU_ASSERT_EQUAL_FATAL(p2_homography_natural(&hs, 12, sx, 1e-12), P2_OK);
            CU_ASSERT(is_natural(&hs, 12, sx, 1e-12));
            /* back in the first frame: hs S, proportional to ref with k > 0 */
            p2_mat3 back = hs;
            for (int i = 0; i < 3; i++) {
                back.m[i][0] = hs.m[i][0] * s;
                back.m[i][1] = hs.m[i][1] * s;
                back.m[i][2] = hs.m[i][2] + hs.m[i][0] * c[0] + hs.m[i][1] * c[1];
            }
            double k = back.m[0][0] / ref.m[0][0];
            CU_ASSERT(k > 0);
            int eq = 0;
            CU_ASSERT_EQUAL(p2_mat3_proportional(&eq, &back, &ref, moved ? 1e-5 : 1e-13), P2_OK);
            CU_ASSERT(eq);
            if (!moved) {
                CU_ASSERT(hs.m[2][2] == 1.0 && close_ulps(&back, &ref, 8));
            }
        }
    }
}

/* ---- every estimator's result is natural -------------------------------- */

static void test_natural_estimators(void)
{
    t_rng r = {4242};
    enum { N = 40 };
    double src[2 * N], dst[2 * N], lines_s[3 * N], lines_d[3 * N];
    for (int t = 0; t < 30; t++) {
        p2_mat3 h = view(&r), e;
        if (t % 2)
            h = scaled(&h, -1.0); /* the truth's sign does not matter */
        points(src, N, &r);
        map_xy(dst, &h, N, src);
        for (int i = 0; i < 2 * N; i++)
            dst[i] += 0.3 * t_normal(&r);
        /* the minimal solver, single and batched */
        CU_ASSERT_EQUAL_FATAL(p2_homography_4pt(&e, src, dst, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, 4, src, 1e-12));
        p2_mat3 hb[3];
        int st[3];
        CU_ASSERT_EQUAL_FATAL(p2_homography_4pt_batch(hb, st, 3, src, dst, 1e-12), P2_OK);
        for (int j = 0; j < 3; j++)
            CU_ASSERT(st[j] == P2_OK && is_natural(&hb[j], 4, src + 8 * j, 1e-12));
        /* the DLT, the ML fits, the refinement */
        CU_ASSERT_EQUAL_FATAL(p2_homography_dlt(&e, NULL, N, src, dst, NULL, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, N, src, 1e-12) && e.m[2][2] == 1.0);
        for (int cost = P2_COST_NONE; cost <= P2_COST_GOLD; cost++) {
            CU_ASSERT_EQUAL_FATAL(p2_homography_estimate(&e, NULL, NULL, N, src, dst, cost, NULL,
                                                         1e-12, NULL, 0), P2_OK);
            CU_ASSERT(is_natural(&e, N, src, 1e-12) && e.m[2][2] == 1.0);
        }
        p2_mat3 h0 = scaled(&h, -7.0), hr;
        CU_ASSERT_EQUAL_FATAL(p2_homography_refine(&hr, NULL, NULL, &h0, N, src, dst,
                                                   P2_COST_SAMPSON, NULL, NULL, 0), P2_OK);
        CU_ASSERT(is_natural(&hr, N, src, P2_TOL_DEFAULT) && hr.m[2][2] == 1.0);
        /* the robust fits, of a homography and of its subgroups */
        int (*robust[4])(p2_mat3 *, p2_robust_info *, unsigned char *, size_t, const double *,
                         const double *, double, const p2_robust_options *, void *, size_t) = {
            p2_homography_robust, p2_affine_robust, p2_similarity_robust, p2_euclidean_robust};
        for (int m = 0; m < 4; m++) {
            CU_ASSERT_EQUAL_FATAL(robust[m](&e, NULL, NULL, N, src, dst, m ? 1e3 : 2.0, NULL,
                                            NULL, 0), P2_OK);
            CU_ASSERT(is_natural(&e, N, src, P2_TOL_DEFAULT) && e.m[2][2] == 1.0);
        }
        /* the subgroups' fits are affine: h33 = 1 */
        CU_ASSERT_EQUAL(p2_affine_fit(&e, N, src, dst, NULL, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, N, src, 1e-12) && e.m[2][2] == 1.0);
        CU_ASSERT_EQUAL(p2_similarity_fit(&e, N, src, dst, NULL, 0, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, N, src, 1e-12) && e.m[2][2] == 1.0);
        CU_ASSERT_EQUAL(p2_euclidean_fit(&e, N, src, dst, NULL, 0, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, N, src, 1e-12) && e.m[2][2] == 1.0);
        /* lines: the lines orient H, the scale rule without points */
        p2_mat3 hit = t_inverse(&h), hit_t;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_transpose(&hit_t, &hit), P2_OK);
        for (int i = 0; i < N; i++) {
            p2_vec3 l = {{t_uniform(&r, -1, 1), t_uniform(&r, -1, 1), t_uniform(&r, -300, 300)}}, m;
            CU_ASSERT_EQUAL_FATAL(p2_mat3_mul_vec(&m, &hit_t, &l), P2_OK);
            memcpy(lines_s + 3 * i, l.v, sizeof l.v);
            memcpy(lines_d + 3 * i, m.v, sizeof m.v);
        }
        CU_ASSERT_EQUAL_FATAL(p2_homography_lines(&e, NULL, N, lines_s, lines_d, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, 0, NULL, 1e-12) && fabs(e.m[2][2]) == 1.0);
        /* each line mapped to a positive multiple of its image */
        p2_mat3 et, eit;
        CU_ASSERT_EQUAL_FATAL(p2_mat3_inverse(&et, &e, 1e-13), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_mat3_transpose(&eit, &et), P2_OK);
        p2_vec3 l0 = {{lines_s[0], lines_s[1], lines_s[2]}}, m0;
        CU_ASSERT_EQUAL(p2_mat3_mul_vec(&m0, &eit, &l0), P2_OK);
        CU_ASSERT(m0.v[0] * lines_d[0] + m0.v[1] * lines_d[1] + m0.v[2] * lines_d[2] > 0);
        /* points and lines, oriented alike (the lines of the view whose
         * points are in front) */
        if (t % 2 == 0) {
            CU_ASSERT_EQUAL_FATAL(p2_homography_mixed(&e, NULL, 4, src, dst, N, lines_s,
                                                      lines_d, 1e-12), P2_OK);
            CU_ASSERT(is_natural(&e, 4, src, 1e-12) && e.m[2][2] == 1.0);
        }
    }
}

static void test_natural_rectify(void)
{
    t_rng r = {99};
    for (int t = 0; t < 30; t++) {
        p2_mat3 h = view(&r), e;
        const double rect[8] = {0, 0, 400, 0, 400, 300, 0, 300};
        double c[8];
        map_xy(c, &h, 4, rect);
        size_t size[2];
        CU_ASSERT_EQUAL_FATAL(p2_rectify_corners(&e, size, c, 0, 0, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, 4, c, 1e-12) && e.m[2][2] == 1.0 && balance(&e, 4, c) == 4);
        const size_t img[2] = {1280, 960};
        int aspect;
        double focal;
        CU_ASSERT_EQUAL_FATAL(p2_rectify_corners_camera(&e, size, &aspect, &focal, c, 0, 0, img,
                                                        1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, 4, c, 1e-12) && e.m[2][2] == 1.0);
        /* the vanishing line of the plane: H^-T (0, 0, 1) */
        p2_mat3 hi = t_inverse(&h);
        p2_vec3 vl = {{hi.m[2][0], hi.m[2][1], hi.m[2][2]}};
        const double inside[2] = {c[0] + 10, c[1] + 10};
        CU_ASSERT_EQUAL_FATAL(p2_rectify_affine(&e, &vl, inside, 1e-12), P2_OK);
        CU_ASSERT(is_natural(&e, 1, inside, 1e-12) && e.m[2][2] == 1.0);
        /* the image of the circular points' dual conic: H C*inf H^T */
        p2_mat3 cinf = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}}, dual;
        CU_ASSERT_EQUAL_FATAL(p2_map_dual_conic(&dual, &h, &cinf), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_rectify_metric(&e, &dual, inside, 1e-9), P2_OK);
        CU_ASSERT(is_natural(&e, 1, inside, 1e-9) && e.m[2][2] == 1.0);
        /* the fit of a warp into an output picture, the picture's corners
         * voting, whatever the scale and sign H comes in (the corners of a
         * 400 x 300 picture all in front of h, so of -7 h too) */
        const double fr[8] = {-0.5, -0.5, 399.5, -0.5, -0.5, 299.5, 399.5, 299.5};
        p2_mat3 h7 = scaled(&e, t % 2 ? 7.0 : 1e-200), f, f7;
        CU_ASSERT_EQUAL_FATAL(p2_warp_fit(&f, &e, 400, 300, 800, 600), P2_OK);
        CU_ASSERT_EQUAL_FATAL(p2_warp_fit(&f7, &h7, 400, 300, 800, 600), P2_OK);
        CU_ASSERT(is_natural(&f, 4, fr, P2_TOL_DEFAULT) && f.m[2][2] == 1.0);
        double dmax = 0.0, fmax_ = 0.0; /* the same map, to rounding */
        for (int k = 0; k < 9; k++) {
            dmax = fmax(dmax, fabs(f.m[k / 3][k % 3] - f7.m[k / 3][k % 3]));
            fmax_ = fmax(fmax_, fabs(f.m[k / 3][k % 3]));
        }
        CU_ASSERT(dmax <= 64 * EPS * fmax_);
    }
}

/* lines alone whose truth has h33 = 0, (x, y) -> (1/x, y/x): the h33 the
 * solve leaves is rounding, negligible beside w at the lines' own place
 * and size, so H takes |H|_F = 1, not 1/h33 ~ 1e16; in any frame */
static void test_natural_lines_horizon(void)
{
    t_rng r = {7};
    const p2_mat3 h = {{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}}};
    p2_mat3 hit = t_inverse(&h), hit_t;
    CU_ASSERT_EQUAL_FATAL(p2_mat3_transpose(&hit_t, &hit), P2_OK);
    enum { N = 12 };
    double ls[3 * N], ld[3 * N];
    for (int f = 0; f < 3; f++) {
        double k = f == 0 ? 1.0 : f == 1 ? 1e100 : 1e-100; /* x -> k x: c -> c / k */
        for (int i = 0; i < N; i++) {
            double x0 = t_uniform(&r, 1, 2), y0 = t_uniform(&r, 1, 2);
            double x1 = t_uniform(&r, 1, 2), y1 = t_uniform(&r, 1, 2);
            p2_vec3 l = {{y0 - y1, x1 - x0, (x0 * y1 - x1 * y0) * k}}, m;
            CU_ASSERT_EQUAL_FATAL(p2_mat3_mul_vec(&m, &hit_t, &(p2_vec3){{l.v[0], l.v[1],
                                                                         l.v[2] / k}}), P2_OK);
            memcpy(ls + 3 * i, l.v, sizeof l.v);
            memcpy(ld + 3 * i, m.v, sizeof m.v);
        }
        p2_mat3 e;
        CU_ASSERT_EQUAL_FATAL(p2_homography_lines(&e, NULL, N, ls, ld, 1e-12), P2_OK);
        CU_ASSERT(fabs(frob(&e) - 1.0) <= 8 * EPS);
        CU_ASSERT(fabs(e.m[2][2]) <= 1e-9 * fabs(e.m[2][0]) * k);
    }
}

/* where H's entries lie more than 2^1074 apart neither natural form holds
 * it: P2_ERANGE, nothing written (the fuzzer's cases) */
static void test_natural_rectify_range(void)
{
    p2_mat3 h = {{{7, 7, 7}, {7, 7, 7}, {7, 7, 7}}};
    size_t size[2] = {3, 3};
    int aspect = 5;
    double focal = 9;
    /* the vanishing line x = 0 seen from x0 = -1.27e294: H has 1.27e294,
     * 1 and 7.9e-295 */
    const p2_vec3 l = {{-1e-6, 0, 0}};
    const double inside[2] = {-1.2712328748024673e+294, 0};
    CU_ASSERT_EQUAL(p2_rectify_affine(&h, &l, inside, 0.5), P2_ERANGE);
    const double c[8] = {2.5673517441512862e-289, 2.5673517441512862e-289, 0, 0,
                         2.5673517441512862e-289, 2.7802438573415471e+66,
                         1.2641747413256397e-308, -14.75};
    const size_t img[2] = {640, 480};
    CU_ASSERT_EQUAL(p2_rectify_corners(&h, size, c, 15, 7, 2.5673517441512862e-289), P2_ERANGE);
    CU_ASSERT_EQUAL(p2_rectify_corners_camera(&h, size, &aspect, &focal, c, 15, 7, img,
                                              2.5673517441512862e-289), P2_ERANGE);
    CU_ASSERT(h.m[0][0] == 7 && h.m[2][2] == 7 && size[0] == 3 && size[1] == 3);
}

static CU_TestInfo tests[] = {
    {"natural: every invalid input gets its code, h untouched", test_natural_errors},
    {"natural: the sign by the points' vote, a tie keeps it", test_natural_vote},
    {"natural: h33 on the horizon and overflow take |H|_F = 1", test_natural_scale},
    {"natural: H and kH give the same bits", test_natural_invariance},
    {"natural: a change of frame", test_natural_frames},
    {"natural: every estimator's result", test_natural_estimators},
    {"natural: every rectification's result", test_natural_rectify},
    {"natural: lines alone, h33 on the horizon, in any frame", test_natural_lines_horizon},
    {"natural: entries beyond 2^1074 apart are P2_ERANGE", test_natural_rectify_range},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_natural = {"natural", NULL, NULL, NULL, NULL, tests};
