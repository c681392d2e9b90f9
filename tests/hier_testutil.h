/* hier_testutil.h — random members of the groups of HZ table 2.1, for the
 * hierarchy, decompose and invariant suites. */
#ifndef P2_HIER_TESTUTIL_H
#define P2_HIER_TESTUTIL_H

#include "testutil.h"

#define T_PI 3.14159265358979323846

static inline void t_scale_mat3(p2_mat3 *h, double k)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            h->m[i][j] *= k;
}

/* a non-zero scale in +-[1e-3, 1e3], negative half of the time */
static inline double t_scale(t_rng *r)
{
    double k = pow(10.0, t_uniform(r, -3, 3));
    return t_next(r) & 1 ? -k : k;
}

/* A random member of a class, as its constructor makes it (h33 = 1).  The
 * affine maps have lambda2 / lambda1 in +-[0.2, 0.8] (far from a similarity)
 * and the projective ones |(h31, h32)| >= 0.1 (far from an affinity). */
static inline p2_mat3 t_member(t_rng *r, int cls)
{
    p2_mat3 h;
    double t[2] = {t_uniform(r, -5, 5), t_uniform(r, -5, 5)};
    double theta = t_uniform(r, -T_PI, T_PI);
    int eps = t_next(r) & 1 ? -1 : 1;
    switch (cls) {
    case P2_CLASS_EUCLIDEAN:
        CU_ASSERT_EQUAL_FATAL(p2_isometry_make(&h, theta, t, 1), P2_OK);
        break;
    case P2_CLASS_ISOMETRY:
        CU_ASSERT_EQUAL_FATAL(p2_isometry_make(&h, theta, t, -1), P2_OK);
        break;
    case P2_CLASS_SIMILARITY: {
        double s = pow(2.0, t_uniform(r, 0.3, 2)) * (t_next(r) & 1 ? 1 : -1);
        s = s < 0 ? 1.0 / -s : s; /* s in [1/4, 0.8] or [1.2, 4]: not 1 */
        CU_ASSERT_EQUAL_FATAL(p2_similarity_make(&h, s, theta, t, eps), P2_OK);
        break;
    }
    case P2_CLASS_AFFINE: {
        p2_affine_parts p = {sizeof p, theta, t_uniform(r, 0, T_PI), 0, 0, {t[0], t[1]}};
        p.lambda1 = pow(10.0, t_uniform(r, -0.5, 0.5));
        p.lambda2 = p.lambda1 * t_uniform(r, 0.2, 0.8) * eps;
        CU_ASSERT_EQUAL_FATAL(p2_affine_compose(&h, &p), P2_OK);
        break;
    }
    default: {
        h = t_homography(r);
        double v0 = t_uniform(r, 0.1, 0.3) * (t_next(r) & 1 ? -1 : 1);
        h.m[2][0] = v0;
        break;
    }
    }
    return h;
}

#endif
