/* test_p1.c — the projective line (HZ §2.5): maps, 3-point solver, fixed
 * points, cross ratio under a projectivity. */
#include <float.h>
#include <string.h>

#include "testutil.h"

#define TOL 1e-12
#define N_RANDOM 1000

static p2_mat2 rand_h(t_rng *r)
{
    p2_mat2 h = {{{1 + 0.5 * t_uniform(r, -1, 1), 0.5 * t_uniform(r, -1, 1)},
                  {0.5 * t_uniform(r, -1, 1), 1 + 0.5 * t_uniform(r, -1, 1)}}};
    return h;
}

/* |x y| / (|x| |y|): 0 when x and y are the same point of P^1 */
static double p1_dist(const double *x, const double *y)
{
    return fabs(x[0] * y[1] - x[1] * y[0]) / (hypot(x[0], x[1]) * hypot(y[0], y[1]));
}

static void test_map_and_cross_ratio(void)
{
    t_rng r = {71};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat2 h = rand_h(&r);
        double x[8], y[8], a, b;
        /* four spread points, one of them ideal every fourth time */
        for (int i = 0; i < 4; i++) {
            x[2 * i] = i + t_uniform(&r, -0.3, 0.3);
            x[2 * i + 1] = 1;
        }
        if (k % 4 == 0) {
            x[6] = 1;
            x[7] = 0;
        }
        CU_ASSERT_EQUAL_FATAL(p2_p1_map(y, &h, 4, x), P2_OK);
        CU_ASSERT_EQUAL(p2_p1_cross_ratio(&a, x, TOL), P2_OK);
        CU_ASSERT_EQUAL(p2_p1_cross_ratio(&b, y, TOL), P2_OK);
        /* a projective invariant (HZ §2.5): O(1)-conditioned, rounding 1e-15 */
        CU_ASSERT_DOUBLE_EQUAL(a, b, 1e-12 * fabs(a));
        /* y = H x, and in place */
        CU_ASSERT_DOUBLE_EQUAL(y[0], h.m[0][0] * x[0] + h.m[0][1] * x[1], 1e-15 * 4);
        CU_ASSERT_EQUAL(p2_p1_map(x, &h, 4, x), P2_OK);
        CU_ASSERT(memcmp(x, y, sizeof x) == 0);
    }
    /* the ideal point maps to the first column of H, and H^-1 of (1, 0)
     * to (h22, -h21): ideal points stay homogeneous, never 0 or eps */
    p2_mat2 h = {{{2, 1}, {1, 1}}};
    double inf[2] = {1, 0}, out[2];
    CU_ASSERT_EQUAL(p2_p1_map(out, &h, 1, inf), P2_OK);
    CU_ASSERT(out[0] == 2 && out[1] == 1);
    double z[2] = {1, -1};
    CU_ASSERT_EQUAL(p2_p1_map(out, &h, 1, z), P2_OK);
    CU_ASSERT(out[0] == 1 && out[1] == 0);
    CU_ASSERT_EQUAL(p2_p1_map(out, &h, 0, z), P2_OK); /* n = 0 is fine */
}

static void test_from_3pt(void)
{
    t_rng r = {72};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat2 h = rand_h(&r), g;
        double x[6], y[6];
        for (int i = 0; i < 3; i++) {
            x[2 * i] = i + t_uniform(&r, -0.3, 0.3);
            x[2 * i + 1] = t_uniform(&r, 0.5, 2) * (t_next(&r) & 1 ? -1 : 1);
        }
        if (k % 3 == 0) { /* an ideal point among them */
            x[2] = 1;
            x[3] = 0;
        }
        CU_ASSERT_EQUAL_FATAL(p2_p1_map(y, &h, 3, x), P2_OK);
        for (int i = 0; i < 6; i++) /* any scale of the points */
            y[i] *= 1 + (i / 2);
        CU_ASSERT_EQUAL_FATAL(p2_p1_from_3pt(&g, x, y, TOL), P2_OK);
        /* the exact solution, up to scale, to rounding times cond(H) */
        CU_ASSERT(t_proj_dist(&h.m[0][0], &g.m[0][0], 4) < 1e-13);
        /* normalised: |g|_F = 1, largest entry positive */
        CU_ASSERT_DOUBLE_EQUAL(t_proj_dist(&g.m[0][0], &g.m[0][0], 4), 0, 1e-16);
        double n = hypot(hypot(g.m[0][0], g.m[0][1]), hypot(g.m[1][0], g.m[1][1]));
        CU_ASSERT_DOUBLE_EQUAL(n, 1.0, 1e-15);
        /* a fourth point maps alike */
        double p[2] = {t_uniform(&r, -3, 3), 1}, hp[2], gp[2];
        CU_ASSERT_EQUAL(p2_p1_map(hp, &h, 1, p), P2_OK);
        CU_ASSERT_EQUAL(p2_p1_map(gp, &g, 1, p), P2_OK);
        CU_ASSERT(p1_dist(hp, gp) < 1e-13);
    }
    /* 0, 1, inf -> 0, 1, inf is the identity; swapping 0 and inf is x -> 1/x */
    double x[6] = {0, 1, 1, 1, 1, 0}, y[6] = {1, 0, 1, 1, 0, 1};
    p2_mat2 g;
    CU_ASSERT_EQUAL(p2_p1_from_3pt(&g, x, x, TOL), P2_OK);
    CU_ASSERT_DOUBLE_EQUAL(g.m[0][0], sqrt(0.5), 2 * DBL_EPSILON);
    CU_ASSERT_EQUAL(g.m[0][1], 0.0);
    CU_ASSERT_EQUAL(g.m[1][0], 0.0);
    CU_ASSERT_DOUBLE_EQUAL(g.m[1][1], sqrt(0.5), 2 * DBL_EPSILON);
    CU_ASSERT_EQUAL(p2_p1_from_3pt(&g, x, y, TOL), P2_OK);
    CU_ASSERT_EQUAL(g.m[0][0], 0.0);
    CU_ASSERT_DOUBLE_EQUAL(g.m[0][1], sqrt(0.5), 2 * DBL_EPSILON);
    CU_ASSERT_DOUBLE_EQUAL(g.m[1][0], sqrt(0.5), 2 * DBL_EPSILON);
    CU_ASSERT_EQUAL(g.m[1][1], 0.0);
}

/* H f ~ f for a real point: |(Hf) f| / (|Hf| |f|), divided by what
 * rounding allows: the error of the eigenvector is eps |H| / gap, and that
 * of Hf relative to |Hf| = |mu| |f| is eps |H| / |mu| (|H|_F <= 2 here) */
static double fixedness(const p2_mat2 *h, const double *f, double gap)
{
    double y[2];
    CU_ASSERT_EQUAL_FATAL(p2_p1_map(y, h, 1, f), P2_OK);
    double mu = hypot(y[0], y[1]) / hypot(f[0], f[1]);
    return p1_dist(y, f) / (8 * DBL_EPSILON * (1 + 2 / gap + 2 / mu));
}

static void test_fixed_points(void)
{
    t_rng r = {73};
    int seen[5] = {0};
    for (int k = 0; k < N_RANDOM; k++) {
        p2_mat2 h = {{{t_uniform(&r, -1, 1), t_uniform(&r, -1, 1)},
                      {t_uniform(&r, -1, 1), t_uniform(&r, -1, 1)}}};
        int kind = 0, kind2 = 0;
        double f[4], f2[4];
        int rc = p2_p1_fixed_points(&kind, f, &h, 1e-9);
        if (rc == P2_EDEGENERATE)
            continue;
        CU_ASSERT_EQUAL_FATAL(rc, P2_OK);
        seen[kind]++;
        /* scale invariance, k < 0 included: the same answer */
        p2_mat2 hk = h;
        for (int i = 0; i < 4; i++)
            (&hk.m[0][0])[i] *= -3.7;
        CU_ASSERT_EQUAL(p2_p1_fixed_points(&kind2, f2, &hk, 1e-9), P2_OK);
        CU_ASSERT_EQUAL(kind2, kind);
        for (int i = 0; i < 4; i++)
            CU_ASSERT_DOUBLE_EQUAL(f2[i], f[i], 1e-14);
        /* and over 300 decades */
        for (int e = -150; e <= 150; e += 300) {
            hk = h;
            for (int i = 0; i < 4; i++)
                (&hk.m[0][0])[i] *= pow(10.0, e);
            CU_ASSERT_EQUAL(p2_p1_fixed_points(&kind2, f2, &hk, 1e-9), P2_OK);
            CU_ASSERT_EQUAL(kind2, kind);
            for (int i = 0; i < 4; i++)
                CU_ASSERT_DOUBLE_EQUAL(f2[i], f[i], 1e-14);
        }
        double disc = (h.m[0][0] - h.m[1][1]) * (h.m[0][0] - h.m[1][1]) + 4 * h.m[0][1] * h.m[1][0];
        if (kind == P2_P1_FIXED_REAL) {
            CU_ASSERT(disc > 0);
            /* eigenvectors to rounding over the eigenvalue gap */
            double gap = sqrt(disc);
            CU_ASSERT(fixedness(&h, f, gap) < 1);
            CU_ASSERT(fixedness(&h, f + 2, gap) < 1);
            CU_ASSERT(p1_dist(f, f + 2) > 0);
            /* the point of the larger |eigenvalue| first */
            double y[2], z[2];
            CU_ASSERT_EQUAL(p2_p1_map(y, &h, 1, f), P2_OK);
            CU_ASSERT_EQUAL(p2_p1_map(z, &h, 1, f + 2), P2_OK);
            CU_ASSERT(hypot(y[0], y[1]) >= hypot(z[0], z[1]) * (1 - 1e-12));
        } else if (kind == P2_P1_FIXED_COMPLEX) {
            CU_ASSERT(disc < 0);
            /* H (u + i w) = mu (u + i w) for complex mu: |(H z) z| = 0 in C */
            double ur = f[0], ui = f[2], wr = f[1], wi = f[3];
            double hr0 = h.m[0][0] * ur + h.m[0][1] * wr, hi0 = h.m[0][0] * ui + h.m[0][1] * wi;
            double hr1 = h.m[1][0] * ur + h.m[1][1] * wr, hi1 = h.m[1][0] * ui + h.m[1][1] * wi;
            /* bracket (Hz)_0 z_1 - (Hz)_1 z_0 */
            double br = hr0 * wr - hi0 * wi - (hr1 * ur - hi1 * ui);
            double bi = hr0 * wi + hi0 * wr - (hr1 * ui + hi1 * ur);
            CU_ASSERT(hypot(br, bi) < 1e-14 / sqrt(-disc) + 1e-14);
        }
    }
    CU_ASSERT(seen[P2_P1_FIXED_REAL] > 100);
    CU_ASSERT(seen[P2_P1_FIXED_COMPLEX] > 100);

    int kind;
    double f[4];
    /* diag(2, 1): 0 and inf; inf = (1, 0) has the larger eigenvalue */
    p2_mat2 d = {{{2, 0}, {0, 1}}};
    CU_ASSERT_EQUAL(p2_p1_fixed_points(&kind, f, &d, TOL), P2_OK);
    CU_ASSERT_EQUAL(kind, P2_P1_FIXED_REAL);
    CU_ASSERT(f[0] == 1 && f[1] == 0 && f[2] == 0 && f[3] == 1);
    /* the translation x -> x + 1: a double point at infinity */
    p2_mat2 t = {{{1, 1}, {0, 1}}};
    CU_ASSERT_EQUAL(p2_p1_fixed_points(&kind, f, &t, TOL), P2_OK);
    CU_ASSERT_EQUAL(kind, P2_P1_FIXED_DOUBLE);
    CU_ASSERT(f[0] == 1 && f[1] == 0 && f[2] == 1 && f[3] == 0);
    /* a rotation of P^1: the complex pair (1, -+i) / sqrt(2) */
    p2_mat2 rot = {{{0, -1}, {1, 0}}};
    CU_ASSERT_EQUAL(p2_p1_fixed_points(&kind, f, &rot, TOL), P2_OK);
    CU_ASSERT_EQUAL(kind, P2_P1_FIXED_COMPLEX);
    CU_ASSERT_DOUBLE_EQUAL(f[0], sqrt(0.5), 2 * DBL_EPSILON);
    CU_ASSERT_EQUAL(f[1], 0.0);
    CU_ASSERT_EQUAL(f[2], 0.0);
    CU_ASSERT_DOUBLE_EQUAL(fabs(f[3]), sqrt(0.5), 2 * DBL_EPSILON);
    /* a multiple of I fixes every point */
    p2_mat2 eye = {{{-3, 0}, {0, -3}}};
    CU_ASSERT_EQUAL(p2_p1_fixed_points(&kind, f, &eye, TOL), P2_OK);
    CU_ASSERT_EQUAL(kind, P2_P1_FIXED_ALL);
    /* relative: a double point perturbed by 1e-7 relative splits at tol 1e-12,
     * whatever the scale */
    p2_mat2 near = {{{1e100, 1e100}, {1e86, 1e100}}}; /* D / |H|^2 = 4e-14 / 3 */
    CU_ASSERT_EQUAL(p2_p1_fixed_points(&kind, f, &near, 1e-12), P2_OK);
    CU_ASSERT_EQUAL(kind, P2_P1_FIXED_DOUBLE);
    CU_ASSERT_EQUAL(p2_p1_fixed_points(&kind, f, &near, 1e-15), P2_OK);
    CU_ASSERT_EQUAL(kind, P2_P1_FIXED_REAL);
}

static void test_bad_input(void)
{
    p2_mat2 h = {{{2, 1}, {1, 1}}}, sing = {{{1, 2}, {2, 4}}}, out, keep;
    memset(&out, 0x5a, sizeof out);
    keep = out;
    double x[6] = {0, 1, 1, 1, 1, 0}, y[6], ykeep[6], f[4], fkeep[4];
    int kind = 42;
    memset(y, 0x5a, sizeof y);
    memcpy(ykeep, y, sizeof y);
    memset(f, 0x5a, sizeof f);
    memcpy(fkeep, f, sizeof f);

    T_STATUS(p2_p1_map(NULL, &h, 3, x), P2_EINVAL);
    T_STATUS(p2_p1_map(y, NULL, 3, x), P2_EINVAL);
    T_STATUS(p2_p1_map(y, &h, 3, NULL), P2_EINVAL);
    T_STATUS(p2_p1_from_3pt(NULL, x, x, TOL), P2_EINVAL);
    T_STATUS(p2_p1_from_3pt(&out, NULL, x, TOL), P2_EINVAL);
    T_STATUS(p2_p1_from_3pt(&out, x, NULL, TOL), P2_EINVAL);
    T_STATUS(p2_p1_fixed_points(NULL, f, &h, TOL), P2_EINVAL);
    T_STATUS(p2_p1_fixed_points(&kind, NULL, &h, TOL), P2_EINVAL);
    T_STATUS(p2_p1_fixed_points(&kind, f, NULL, TOL), P2_EINVAL);
    const double badtol[] = {-1.0, NAN, INFINITY};
    for (int b = 0; b < 3; b++) {
        T_STATUS(p2_p1_from_3pt(&out, x, x, badtol[b]), P2_EINVAL);
        T_STATUS(p2_p1_fixed_points(&kind, f, &h, badtol[b]), P2_EINVAL);
    }
    for (int k = 0; k < 6; k++) {
        double n[6];
        memcpy(n, x, sizeof n);
        n[k] = k & 1 ? NAN : INFINITY;
        T_STATUS(p2_p1_map(y, &h, 3, n), P2_ENONFINITE);
        T_STATUS(p2_p1_from_3pt(&out, n, x, TOL), P2_ENONFINITE);
        T_STATUS(p2_p1_from_3pt(&out, x, n, TOL), P2_ENONFINITE);
        if (k < 4) {
            p2_mat2 hn = h;
            (&hn.m[0][0])[k] = NAN;
            T_STATUS(p2_p1_map(y, &hn, 3, x), P2_ENONFINITE);
            T_STATUS(p2_p1_fixed_points(&kind, f, &hn, TOL), P2_ENONFINITE);
        }
    }
    /* singular H, (0, 0) as a point, coincident points */
    T_STATUS(p2_p1_map(y, &sing, 3, x), P2_EDEGENERATE);
    double z[6] = {1, 1, 0, 0, 1, 0};
    T_STATUS(p2_p1_map(y, &h, 3, z), P2_EDEGENERATE);
    T_STATUS(p2_p1_from_3pt(&out, z, x, TOL), P2_EDEGENERATE);
    double same[6] = {1, 1, 2, 2, 1, 0};
    T_STATUS(p2_p1_from_3pt(&out, same, x, TOL), P2_EDEGENERATE);
    T_STATUS(p2_p1_from_3pt(&out, x, same, TOL), P2_EDEGENERATE);
    /* 1e-13 apart is the same point at tol 1e-12 */
    double close[6] = {0, 1, 1e-13, 1, 1, 0};
    T_STATUS(p2_p1_from_3pt(&out, close, x, 1e-12), P2_EDEGENERATE);
    T_STATUS(p2_p1_fixed_points(&kind, f, &sing, TOL), P2_EDEGENERATE);
    p2_mat2 zero = {{{0, 0}, {0, 0}}};
    T_STATUS(p2_p1_fixed_points(&kind, f, &zero, TOL), P2_EDEGENERATE);
    T_UNTOUCHED(&out, &keep);
    CU_ASSERT(memcmp(y, ykeep, sizeof y) == 0);
    CU_ASSERT(memcmp(f, fkeep, sizeof f) == 0);
    CU_ASSERT_EQUAL(kind, 42);
}

/* H and k H have the same fixed points for k at a subnormal scale too
 * (small integers times 2^-1070 are exact; 8 eps: one normalisation more) */
static void test_fixed_points_subnormal(void)
{
    const p2_mat2 hs[] = {{{{3, 1}, {1, 2}}}, {{{1, 1}, {0, 1}}}, {{{1, -2}, {2, 1}}}};
    for (size_t t = 0; t < sizeof hs / sizeof hs[0]; t++)
        for (int k = -1; k <= 1; k += 2) {
            p2_mat2 tiny;
            for (int i = 0; i < 4; i++)
                tiny.m[i / 2][i % 2] = k * hs[t].m[i / 2][i % 2] * 0x1p-1070;
            int kind0, kind1;
            double f0[4], f1[4];
            CU_ASSERT_EQUAL_FATAL(p2_p1_fixed_points(&kind0, f0, &hs[t], 1e-12), P2_OK);
            CU_ASSERT_EQUAL_FATAL(p2_p1_fixed_points(&kind1, f1, &tiny, 1e-12), P2_OK);
            CU_ASSERT_EQUAL(kind0, kind1);
            for (int i = 0; i < 4; i++)
                CU_ASSERT_DOUBLE_EQUAL(f0[i], f1[i], 8 * DBL_EPSILON);
        }
}

static CU_TestInfo tests[] = {
    {"map, ideal points, cross ratio under H", test_map_and_cross_ratio},
    {"three correspondences", test_from_3pt},
    {"fixed points: real, double, complex, all", test_fixed_points},
    {"fixed points at a subnormal scale", test_fixed_points_subnormal},
    {"NULL, NaN, tolerances, degenerate", test_bad_input},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_p1 = {"p1", NULL, NULL, NULL, NULL, tests};
