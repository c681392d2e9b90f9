/* test_hierarchy.c — classification, constructors and their parameters. */
#include <float.h>
#include <string.h>

#include "hier_testutil.h"

#define N_RANDOM 500
/* The classification tolerance of these tests; perturbations are made
 * 10 times below and 10 times above it, so that rounding (1e-16) and the
 * change of |H|_F by the perturbation itself (1e-8 relative) cannot move a
 * case across the threshold. */
#define TOL 1e-9

static const int classes[] = {P2_CLASS_EUCLIDEAN, P2_CLASS_ISOMETRY, P2_CLASS_SIMILARITY,
                              P2_CLASS_AFFINE, P2_CLASS_PROJECTIVE};

static void test_classify_members(void)
{
    t_rng r = {41};
    for (int k = 0; k < N_RANDOM; k++)
        for (int c = 0; c < 5; c++) {
            p2_mat3 h = t_member(&r, classes[c]);
            int cls = 0, o = 7;
            CU_ASSERT_EQUAL_FATAL(p2_classify(&cls, &o, &h, TOL), P2_OK);
            CU_ASSERT_EQUAL(cls, classes[c]);
            double det;
            CU_ASSERT_EQUAL(p2_mat3_det(&det, &h), P2_OK);
            /* h33 = 1: det H = det A for the affine classes */
            int want = classes[c] == P2_CLASS_PROJECTIVE ? P2_ORIENTATION_UNDEFINED
                     : det > 0 ? P2_ORIENTATION_PRESERVING : P2_ORIENTATION_REVERSING;
            CU_ASSERT_EQUAL(o, want);
            /* H and kH, k < 0 included, classify alike, over 300 decades */
            for (int s = 0; s < 6; s++) {
                p2_mat3 hk = h;
                t_scale_mat3(&hk, s == 4 ? -1e150 : s == 5 ? 1e-150 : t_scale(&r));
                int ck = 0, ok = 7;
                CU_ASSERT_EQUAL(p2_classify(&ck, &ok, &hk, TOL), P2_OK);
                CU_ASSERT_EQUAL(ck, cls);
                CU_ASSERT_EQUAL(ok, o);
            }
        }
}

/* Perturb h out of its class by f tol |H|_F in the Frobenius distance the
 * classification measures (see p2_classify(3)). */
static p2_mat3 perturb(const p2_mat3 *h, int cls, double f)
{
    p2_mat3 p = *h;
    double d = f * TOL * t_norm_mat3(h);
    if (cls <= P2_CLASS_ISOMETRY) {
        /* scale A by 1 + x: distance sqrt(2) x */
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++)
                p.m[i][j] *= 1.0 + d / (sqrt(2.0) * fabs(h->m[2][2]));
    } else if (cls == P2_CLASS_SIMILARITY) {
        /* add the other (anti)conformal part x [1 0; 0 -1] or x I:
         * distance sqrt(2) x */
        double det = h->m[0][0] * h->m[1][1] - h->m[0][1] * h->m[1][0];
        p.m[0][0] += d / sqrt(2.0);
        p.m[1][1] += det > 0 ? -d / sqrt(2.0) : d / sqrt(2.0);
    } else {
        p.m[2][1] += d;
    }
    return p;
}

static void test_classify_perturbed(void)
{
    t_rng r = {42};
    for (int k = 0; k < N_RANDOM; k++)
        for (int c = 0; c < 4; c++) {
            p2_mat3 h = t_member(&r, classes[c]);
            t_scale_mat3(&h, t_scale(&r));
            p2_mat3 below = perturb(&h, classes[c], 0.1), above = perturb(&h, classes[c], 10.0);
            int cls, o;
            CU_ASSERT_EQUAL(p2_classify(&cls, &o, &below, TOL), P2_OK);
            CU_ASSERT_EQUAL(cls, classes[c]);
            CU_ASSERT_EQUAL(p2_classify(&cls, &o, &above, TOL), P2_OK);
            int up = classes[c] <= P2_CLASS_ISOMETRY ? P2_CLASS_SIMILARITY : classes[c] + 1;
            CU_ASSERT_EQUAL(cls, up);
        }
}

static void test_classify_exact(void)
{
    /* the reflection diag(-1, 1, 1) of HZ §2.4.1, and HZ table 2.1's shapes */
    p2_mat3 refl = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    p2_mat3 sim = {{{0, -2, 3}, {2, 0, 1}, {0, 0, 1}}};
    p2_mat3 aff = {{{1, 1, 0}, {0, 1, 0}, {0, 0, 1}}};
    /* h33 = 0 is a valid projectivity */
    p2_mat3 proj = {{{1, 0, 0}, {0, 0, 1}, {0, 1, 0}}};
    p2_mat3 ex215 = {{{1.707, 0.586, 1.0}, {2.707, 8.242, 2.0}, {1.0, 2.0, 1.0}}};
    int cls, o;
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &refl, 0.0), P2_OK);
    CU_ASSERT_EQUAL(cls, P2_CLASS_ISOMETRY);
    CU_ASSERT_EQUAL(o, P2_ORIENTATION_REVERSING);
    t_scale_mat3(&refl, -1.0);
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &refl, 0.0), P2_OK);
    CU_ASSERT_EQUAL(cls, P2_CLASS_ISOMETRY);
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &sim, 0.0), P2_OK);
    CU_ASSERT_EQUAL(cls, P2_CLASS_SIMILARITY);
    CU_ASSERT_EQUAL(o, P2_ORIENTATION_PRESERVING);
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &aff, 0.0), P2_OK);
    CU_ASSERT_EQUAL(cls, P2_CLASS_AFFINE);
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &proj, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(cls, P2_CLASS_PROJECTIVE);
    CU_ASSERT_EQUAL(o, P2_ORIENTATION_UNDEFINED);
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &ex215, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(cls, P2_CLASS_PROJECTIVE);
    p2_mat3 eye;
    CU_ASSERT_EQUAL(p2_mat3_identity(&eye), P2_OK);
    t_scale_mat3(&eye, -1e-200);
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &eye, 0.0), P2_OK);
    CU_ASSERT_EQUAL(cls, P2_CLASS_EUCLIDEAN);
    CU_ASSERT_EQUAL(o, P2_ORIENTATION_PRESERVING);
}

static void test_class_table(void)
{
    const int dof[] = {3, 3, 4, 6, 8};
    const char *names[] = {"euclidean", "isometry", "similarity", "affine", "projective"};
    for (int c = 0; c < 5; c++) {
        int d = -1;
        CU_ASSERT_EQUAL(p2_class_dof(&d, classes[c]), P2_OK);
        CU_ASSERT_EQUAL(d, dof[c]);
        CU_ASSERT_STRING_EQUAL(p2_class_name(classes[c]), names[c]);
    }
    CU_ASSERT_PTR_NULL(p2_class_name(0));
    CU_ASSERT_PTR_NULL(p2_class_name(6));
    /* HZ table 2.1: each group inherits the invariants of the groups above */
    unsigned f[5];
    for (int c = 0; c < 5; c++)
        CU_ASSERT_EQUAL(p2_invariants_preserved(&f[c], classes[c]), P2_OK);
    const unsigned proj = P2_INV_CONCURRENCY | P2_INV_COLLINEARITY | P2_INV_ORDER_OF_CONTACT
                        | P2_INV_CROSS_RATIO;
    const unsigned aff = proj | P2_INV_PARALLELISM | P2_INV_AREA_RATIO
                       | P2_INV_PARALLEL_LENGTH_RATIO | P2_INV_CENTROID | P2_INV_LINE_AT_INFINITY;
    const unsigned sim = aff | P2_INV_LENGTH_RATIO | P2_INV_ANGLE | P2_INV_CIRCULAR_POINTS;
    const unsigned euc = sim | P2_INV_LENGTH | P2_INV_AREA;
    CU_ASSERT_EQUAL(f[4], proj);
    CU_ASSERT_EQUAL(f[3], aff);
    CU_ASSERT_EQUAL(f[2], sim);
    CU_ASSERT_EQUAL(f[1], euc);
    CU_ASSERT_EQUAL(f[0], euc);
    CU_ASSERT_EQUAL(euc, 0x3fffu);
    /* errors, outputs untouched */
    int d = 42;
    unsigned fl = 42;
    T_STATUS(p2_class_dof(NULL, P2_CLASS_AFFINE), P2_EINVAL);
    T_STATUS(p2_class_dof(&d, 0), P2_EINVAL);
    T_STATUS(p2_class_dof(&d, 6), P2_EINVAL);
    T_STATUS(p2_invariants_preserved(NULL, P2_CLASS_AFFINE), P2_EINVAL);
    T_STATUS(p2_invariants_preserved(&fl, -1), P2_EINVAL);
    T_STATUS(p2_invariants_preserved(&fl, 6), P2_EINVAL);
    CU_ASSERT_EQUAL(d, 42);
    CU_ASSERT_EQUAL(fl, 42u);
}

/* constructor -> parameters -> constructor is the identity */
static void test_round_trips(void)
{
    t_rng r = {43};
    for (int k = 0; k < N_RANDOM; k++) {
        double theta = t_uniform(&r, -T_PI, T_PI), s = t_uniform(&r, 0.1, 10);
        double t[2] = {t_uniform(&r, -5, 5), t_uniform(&r, -5, 5)}, t2[2];
        int eps = k & 1 ? -1 : 1, e2;
        double th2, s2, kk = t_scale(&r);
        p2_mat3 h, hk, h2;
        /* isometry */
        CU_ASSERT_EQUAL_FATAL(p2_isometry_make(&h, theta, t, eps), P2_OK);
        hk = h;
        t_scale_mat3(&hk, kk);
        CU_ASSERT_EQUAL_FATAL(p2_isometry_params(&th2, t2, &e2, &hk, TOL), P2_OK);
        CU_ASSERT_EQUAL(e2, eps);
        /* theta in (-pi, pi]: the same angle, to rounding of cos and sin */
        CU_ASSERT_DOUBLE_EQUAL(th2, theta, 1e-14);
        CU_ASSERT_DOUBLE_EQUAL(t2[0], t[0], 1e-14);
        CU_ASSERT_DOUBLE_EQUAL(t2[1], t[1], 1e-14);
        CU_ASSERT_EQUAL(p2_isometry_make(&h2, th2, t2, e2), P2_OK);
        CU_ASSERT(t_rel_diff_mat3(&h, &h2) < 1e-15 * 10);
        /* similarity */
        CU_ASSERT_EQUAL_FATAL(p2_similarity_make(&h, s, theta, t, eps), P2_OK);
        hk = h;
        t_scale_mat3(&hk, kk);
        CU_ASSERT_EQUAL_FATAL(p2_similarity_params(&s2, &th2, t2, &e2, &hk, TOL), P2_OK);
        CU_ASSERT_EQUAL(e2, eps);
        CU_ASSERT_DOUBLE_EQUAL(s2, s, 1e-14 * s);
        CU_ASSERT_DOUBLE_EQUAL(th2, theta, 1e-14);
        CU_ASSERT_EQUAL(p2_similarity_make(&h2, s2, th2, t2, e2), P2_OK);
        CU_ASSERT(t_rel_diff_mat3(&h, &h2) < 1e-14);
        /* affine from A and t */
        p2_mat2 a = {{{t_uniform(&r, -2, 2), t_uniform(&r, -2, 2)},
                      {t_uniform(&r, -2, 2), t_uniform(&r, -2, 2)}}}, a2;
        CU_ASSERT_EQUAL_FATAL(p2_affine_make(&h, &a, t), P2_OK);
        hk = h;
        t_scale_mat3(&hk, kk);
        int rc = p2_affine_params(&a2, t2, &hk, TOL);
        if (rc == P2_EDEGENERATE)
            continue; /* a random A may be nearly singular */
        CU_ASSERT_EQUAL_FATAL(rc, P2_OK);
        CU_ASSERT_EQUAL(p2_affine_make(&h2, &a2, t2), P2_OK);
        CU_ASSERT(t_rel_diff_mat3(&h, &h2) < 1e-15 * 4);
        /* projective blocks: no scale is chosen, the round trip is exact */
        p2_mat3 p = t_homography(&r), p2;
        double v[2], v33;
        CU_ASSERT_EQUAL(p2_projective_blocks(&a2, t2, v, &v33, &p), P2_OK);
        CU_ASSERT_EQUAL(p2_projective_make(&p2, &a2, t2, v, v33), P2_OK);
        CU_ASSERT(memcmp(&p, &p2, sizeof p) == 0);
        /* elation */
        double ve[2] = {t_uniform(&r, -1, 1), t_uniform(&r, -1, 1)}, w = t_uniform(&r, 0.5, 2), ve2[2], w2;
        CU_ASSERT_EQUAL(p2_elation_make(&h, ve, w), P2_OK);
        hk = h;
        t_scale_mat3(&hk, kk);
        CU_ASSERT_EQUAL(p2_elation_params(ve2, &w2, &hk, TOL), P2_OK);
        CU_ASSERT_DOUBLE_EQUAL(ve2[0], ve[0], 1e-15);
        CU_ASSERT_DOUBLE_EQUAL(ve2[1], ve[1], 1e-15);
        CU_ASSERT_DOUBLE_EQUAL(w2, w, 1e-15 * 2);
    }
}

static void test_constructors_exact(void)
{
    /* (HZ §2.4.1) with theta = pi/2, eps = -1: [0 -1 tx; -1 0 ty; 0 0 1] */
    double t[2] = {3, 4};
    p2_mat3 h;
    CU_ASSERT_EQUAL(p2_isometry_make(&h, T_PI / 2, t, -1), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(h.m[0][0], 0.0, 1e-16);
    CU_ASSERT_EQUAL(h.m[0][1], -1.0);
    CU_ASSERT_EQUAL(h.m[1][0], -1.0);
    CU_ASSERT_EQUAL(h.m[0][2], 3.0);
    CU_ASSERT_EQUAL(h.m[2][2], 1.0);
    /* HZ (2.8) with s = 2, theta = 0 */
    CU_ASSERT_EQUAL(p2_similarity_make(&h, 2.0, 0.0, t, 1), P2_OK);
    CU_ASSERT_EQUAL(h.m[0][0], 2.0);
    CU_ASSERT_EQUAL(h.m[1][1], 2.0);
    CU_ASSERT_EQUAL(h.m[0][1], 0.0);
    p2_mat3 e;
    double v[2] = {1, 2};
    CU_ASSERT_EQUAL(p2_elation_make(&e, v, 1.0), P2_OK);
    const p2_mat3 e_ex = {{{1, 0, 0}, {0, 1, 0}, {1, 2, 1}}}; /* HZ example 2.15's H_P */
    CU_ASSERT(memcmp(&e, &e_ex, sizeof e) == 0);
}

static void test_bad_input(void)
{
    p2_mat3 h, keep, good = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    memset(&h, 0x5a, sizeof h);
    keep = h;
    double t[2] = {1, 2}, tn[2] = {NAN, 0}, th = 9, s = 9, tt[2] = {9, 9}, v33 = 9;
    int eps = 9, cls = 9, o = 9;
    p2_mat2 a = {{{1, 2}, {3, 4}}}, sing = {{{1, 2}, {2, 4}}}, an = {{{1, INFINITY}, {0, 1}}}, aout;
    memset(&aout, 0x5a, sizeof aout);
    p2_mat2 akeep = aout;

    /* NULL */
    T_STATUS(p2_classify(NULL, &o, &good, TOL), P2_EINVAL);
    T_STATUS(p2_classify(&cls, NULL, &good, TOL), P2_EINVAL);
    T_STATUS(p2_classify(&cls, &o, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_isometry_make(NULL, 0, t, 1), P2_EINVAL);
    T_STATUS(p2_isometry_make(&h, 0, NULL, 1), P2_EINVAL);
    T_STATUS(p2_similarity_make(NULL, 1, 0, t, 1), P2_EINVAL);
    T_STATUS(p2_similarity_make(&h, 1, 0, NULL, 1), P2_EINVAL);
    T_STATUS(p2_affine_make(NULL, &a, t), P2_EINVAL);
    T_STATUS(p2_affine_make(&h, NULL, t), P2_EINVAL);
    T_STATUS(p2_affine_make(&h, &a, NULL), P2_EINVAL);
    T_STATUS(p2_projective_make(NULL, &a, t, t, 1), P2_EINVAL);
    T_STATUS(p2_projective_make(&h, NULL, t, t, 1), P2_EINVAL);
    T_STATUS(p2_projective_make(&h, &a, NULL, t, 1), P2_EINVAL);
    T_STATUS(p2_projective_make(&h, &a, t, NULL, 1), P2_EINVAL);
    T_STATUS(p2_elation_make(NULL, t, 1), P2_EINVAL);
    T_STATUS(p2_elation_make(&h, NULL, 1), P2_EINVAL);
    T_STATUS(p2_isometry_params(NULL, tt, &eps, &good, TOL), P2_EINVAL);
    T_STATUS(p2_isometry_params(&th, NULL, &eps, &good, TOL), P2_EINVAL);
    T_STATUS(p2_isometry_params(&th, tt, NULL, &good, TOL), P2_EINVAL);
    T_STATUS(p2_isometry_params(&th, tt, &eps, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_similarity_params(NULL, &th, tt, &eps, &good, TOL), P2_EINVAL);
    T_STATUS(p2_similarity_params(&s, NULL, tt, &eps, &good, TOL), P2_EINVAL);
    T_STATUS(p2_similarity_params(&s, &th, NULL, &eps, &good, TOL), P2_EINVAL);
    T_STATUS(p2_similarity_params(&s, &th, tt, NULL, &good, TOL), P2_EINVAL);
    T_STATUS(p2_similarity_params(&s, &th, tt, &eps, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_affine_params(NULL, tt, &good, TOL), P2_EINVAL);
    T_STATUS(p2_affine_params(&aout, NULL, &good, TOL), P2_EINVAL);
    T_STATUS(p2_affine_params(&aout, tt, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_projective_blocks(NULL, tt, tt, &v33, &good), P2_EINVAL);
    T_STATUS(p2_projective_blocks(&aout, NULL, tt, &v33, &good), P2_EINVAL);
    T_STATUS(p2_projective_blocks(&aout, tt, NULL, &v33, &good), P2_EINVAL);
    T_STATUS(p2_projective_blocks(&aout, tt, tt, NULL, &good), P2_EINVAL);
    T_STATUS(p2_projective_blocks(&aout, tt, tt, &v33, NULL), P2_EINVAL);
    T_STATUS(p2_elation_params(NULL, &v33, &good, TOL), P2_EINVAL);
    T_STATUS(p2_elation_params(tt, NULL, &good, TOL), P2_EINVAL);
    T_STATUS(p2_elation_params(tt, &v33, NULL, TOL), P2_EINVAL);

    /* bad tolerance, eps, s */
    const double badtol[] = {-1.0, NAN, INFINITY};
    for (int b = 0; b < 3; b++) {
        T_STATUS(p2_classify(&cls, &o, &good, badtol[b]), P2_EINVAL);
        T_STATUS(p2_isometry_params(&th, tt, &eps, &good, badtol[b]), P2_EINVAL);
        T_STATUS(p2_similarity_params(&s, &th, tt, &eps, &good, badtol[b]), P2_EINVAL);
        T_STATUS(p2_affine_params(&aout, tt, &good, badtol[b]), P2_EINVAL);
        T_STATUS(p2_elation_params(tt, &v33, &good, badtol[b]), P2_EINVAL);
    }
    T_STATUS(p2_isometry_make(&h, 0, t, 0), P2_EINVAL);
    T_STATUS(p2_isometry_make(&h, 0, t, 2), P2_EINVAL);
    T_STATUS(p2_similarity_make(&h, 1, 0, t, -2), P2_EINVAL);
    T_STATUS(p2_similarity_make(&h, -1, 0, t, 1), P2_EINVAL);

    /* non-finite */
    T_STATUS(p2_isometry_make(&h, NAN, t, 1), P2_ENONFINITE);
    T_STATUS(p2_isometry_make(&h, 0, tn, 1), P2_ENONFINITE);
    T_STATUS(p2_isometry_make(&h, INFINITY, t, 0), P2_ENONFINITE); /* checked first */
    T_STATUS(p2_similarity_make(&h, NAN, 0, t, 1), P2_ENONFINITE);
    T_STATUS(p2_similarity_make(&h, 1, -INFINITY, t, 1), P2_ENONFINITE);
    T_STATUS(p2_similarity_make(&h, 1, 0, tn, 1), P2_ENONFINITE);
    T_STATUS(p2_affine_make(&h, &an, t), P2_ENONFINITE);
    T_STATUS(p2_affine_make(&h, &a, tn), P2_ENONFINITE);
    T_STATUS(p2_projective_make(&h, &an, t, t, 1), P2_ENONFINITE);
    T_STATUS(p2_projective_make(&h, &a, tn, t, 1), P2_ENONFINITE);
    T_STATUS(p2_projective_make(&h, &a, t, tn, 1), P2_ENONFINITE);
    T_STATUS(p2_projective_make(&h, &a, t, t, NAN), P2_ENONFINITE);
    T_STATUS(p2_elation_make(&h, tn, 1), P2_ENONFINITE);
    T_STATUS(p2_elation_make(&h, t, INFINITY), P2_ENONFINITE);
    for (int k = 0; k < 9; k++) {
        p2_mat3 n = good;
        n.m[k / 3][k % 3] = k & 1 ? NAN : -INFINITY;
        T_STATUS(p2_classify(&cls, &o, &n, TOL), P2_ENONFINITE);
        T_STATUS(p2_isometry_params(&th, tt, &eps, &n, TOL), P2_ENONFINITE);
        T_STATUS(p2_similarity_params(&s, &th, tt, &eps, &n, TOL), P2_ENONFINITE);
        T_STATUS(p2_affine_params(&aout, tt, &n, TOL), P2_ENONFINITE);
        T_STATUS(p2_projective_blocks(&aout, tt, tt, &v33, &n), P2_ENONFINITE);
        T_STATUS(p2_elation_params(tt, &v33, &n, TOL), P2_ENONFINITE);
    }

    /* degenerate: singular H, s = 0, singular A, v33 = 0 */
    p2_mat3 s3 = {{{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}}, zero = {{{0}}};
    p2_mat3 nearly = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1e-10}}};
    T_STATUS(p2_classify(&cls, &o, &s3, TOL), P2_EDEGENERATE);
    T_STATUS(p2_classify(&cls, &o, &zero, TOL), P2_EDEGENERATE);
    T_STATUS(p2_classify(&cls, &o, &nearly, TOL), P2_EDEGENERATE); /* r = 1.7e-10 */
    t_scale_mat3(&nearly, -1e100);
    T_STATUS(p2_classify(&cls, &o, &nearly, TOL), P2_EDEGENERATE);
    CU_ASSERT_EQUAL(p2_classify(&cls, &o, &nearly, 1e-11), P2_OK);
    cls = o = 9;
    T_STATUS(p2_isometry_params(&th, tt, &eps, &s3, TOL), P2_EDEGENERATE);
    T_STATUS(p2_similarity_params(&s, &th, tt, &eps, &s3, TOL), P2_EDEGENERATE);
    T_STATUS(p2_affine_params(&aout, tt, &s3, TOL), P2_EDEGENERATE);
    T_STATUS(p2_elation_params(tt, &v33, &s3, TOL), P2_EDEGENERATE);
    T_STATUS(p2_similarity_make(&h, 0.0, 0, t, 1), P2_EDEGENERATE);
    T_STATUS(p2_affine_make(&h, &sing, t), P2_EDEGENERATE);
    /* a regular A of tiny or huge entries: det A underflows or overflows
     * as a product, it is not 0 */
    const double kk[] = {1e-200, 1e200, 0x1p-1070};
    for (int i = 0; i < 3; i++) {
        p2_mat2 small = {{{2 * kk[i], kk[i]}, {-kk[i], 3 * kk[i]}}};
        p2_mat3 hk;
        CU_ASSERT_EQUAL(p2_affine_make(&hk, &small, t), P2_OK);
        CU_ASSERT_EQUAL(hk.m[1][1], 3 * kk[i]);
    }
    p2_mat2 sing_small = {{{1e-200, 2e-200}, {2e-200, 4e-200}}};
    T_STATUS(p2_affine_make(&h, &sing_small, t), P2_EDEGENERATE);
    double vz[2] = {1, 1};
    T_STATUS(p2_projective_make(&h, &sing, t, vz, 2.0), P2_EDEGENERATE); /* rank 2 */
    T_STATUS(p2_elation_make(&h, t, 0.0), P2_EDEGENERATE);

    /* not a member of the class: P2_EINVAL */
    p2_mat3 sim2 = {{{2, 0, 0}, {0, 2, 0}, {0, 0, 1}}}, aff = {{{1, 1, 0}, {0, 1, 0}, {0, 0, 1}}};
    p2_mat3 proj = {{{1, 0, 0}, {0, 1, 0}, {0.5, 0, 1}}}, tr = {{{1, 0, 1}, {0, 1, 0}, {0, 0, 1}}};
    T_STATUS(p2_isometry_params(&th, tt, &eps, &sim2, TOL), P2_EINVAL);
    T_STATUS(p2_similarity_params(&s, &th, tt, &eps, &aff, TOL), P2_EINVAL);
    T_STATUS(p2_affine_params(&aout, tt, &proj, TOL), P2_EINVAL);
    T_STATUS(p2_elation_params(tt, &v33, &aff, TOL), P2_EINVAL);
    T_STATUS(p2_elation_params(tt, &v33, &tr, TOL), P2_EINVAL);
    /* a tolerance near 1 takes A = diag(1, -1) for k I with k = 0: no
     * elation, not v = 0/0 */
    const p2_mat3 flip = {{{1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    T_STATUS(p2_elation_params(tt, &v33, &flip, 0.99), P2_EINVAL);

    /* every output untouched */
    T_UNTOUCHED(&h, &keep);
    T_UNTOUCHED(&aout, &akeep);
    CU_ASSERT(th == 9 && s == 9 && tt[0] == 9 && tt[1] == 9 && v33 == 9);
    CU_ASSERT(eps == 9 && cls == 9 && o == 9);
}

static CU_TestInfo tests[] = {
    {"random members of each class, times k < 0 too", test_classify_members},
    {"perturbations 10x below and above tol", test_classify_perturbed},
    {"exact cases, h33 = 0, example 2.15", test_classify_exact},
    {"dof, names and table 2.1's invariants", test_class_table},
    {"constructor -> parameters -> constructor", test_round_trips},
    {"constructors give (2.4.1), (2.8), H_P", test_constructors_exact},
    {"NULL, NaN, tolerances, singular, wrong class", test_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_hierarchy = {"hierarchy", NULL, NULL, NULL, NULL, tests};
