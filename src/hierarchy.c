/*
 * hierarchy.c — the groups of HZ table 2.1: classification, constructors and
 * the extraction of their parameters (2.4.1 to 2.4.4, 2.7 to 2.13).
 */
#include <string.h>

#include "hierarchy_internal.h"

/*
 * Classification.  Each test is a distance to the smaller group measured in
 * the Frobenius norm and compared with tol |H|_F, so that H and kH (k != 0,
 * negative included) give the same class:
 *   affine      |(h31, h32)|                  <= tol |H|_F
 *   similarity  sqrt(2) min(rho_p, rho_q)     <= tol |H|_F   (A = P + Q)
 *   isometry    sqrt(2) |max(rho_p, rho_q) - |h33||  <= tol |H|_F
 * the distance from A to the nearest (anti)similarity, and from that to the
 * nearest one of scale 1.  An isometry is Euclidean when it preserves
 * orientation (det A > 0, 2.4.1).
 */
int p2__classify(int *cls, int *orientation, const p2_mat3 *h, double tol)
{
    p2_mat3 b;
    if (!p2__rescale(&b, h) || p2__singular3(&b, tol))
        return P2_EDEGENERATE;
    double n = p2__frob3(&b);
    if (hypot(b.m[2][0], b.m[2][1]) > tol * n) {
        *cls = P2_CLASS_PROJECTIVE;
        *orientation = P2_ORIENTATION_UNDEFINED; /* 2.4.4 */
        return P2_OK;
    }
    p2__conformal c = p2__split2(b.m[0][0], b.m[0][1], b.m[1][0], b.m[1][1]);
    /* det A = rho_p^2 - rho_q^2: the sign of det(A / h33) (HZ §2.4.3) */
    *orientation = c.rho_p > c.rho_q ? P2_ORIENTATION_PRESERVING : P2_ORIENTATION_REVERSING;
    if (sqrt(2.0) * fmin(c.rho_p, c.rho_q) > tol * n) {
        *cls = P2_CLASS_AFFINE;
        return P2_OK;
    }
    double rho = p2__max(c.rho_p, c.rho_q);
    if (sqrt(2.0) * fabs(rho - fabs(b.m[2][2])) > tol * n) {
        *cls = P2_CLASS_SIMILARITY;
        return P2_OK;
    }
    *cls = *orientation == P2_ORIENTATION_PRESERVING ? P2_CLASS_EUCLIDEAN : P2_CLASS_ISOMETRY;
    return P2_OK;
}

P2_API int p2_classify(int *cls, int *orientation, const p2_mat3 *h, double tol)
{
    P2_REQUIRE(cls && orientation && h);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    int c, o;
    int rc = p2__classify(&c, &o, h, tol);
    if (rc != P2_OK)
        return rc;
    *cls = c;
    *orientation = o;
    return P2_OK;
}

P2_API int p2_class_dof(int *dof, int cls)
{
    P2_REQUIRE(dof);
    static const int dofs[] = {0, 3, 3, 4, 6, 8};
    P2_REQUIRE(cls >= P2_CLASS_EUCLIDEAN && cls <= P2_CLASS_PROJECTIVE);
    *dof = dofs[cls];
    return P2_OK;
}

P2_API const char *p2_class_name(int cls)
{
    switch (cls) {
    case P2_CLASS_EUCLIDEAN:  return "euclidean";
    case P2_CLASS_ISOMETRY:   return "isometry";
    case P2_CLASS_SIMILARITY: return "similarity";
    case P2_CLASS_AFFINE:     return "affine";
    case P2_CLASS_PROJECTIVE: return "projective";
    default:                  return NULL;
    }
}

/* HZ table 2.1: a group inherits the invariants of every group above it. */
P2_API int p2_invariants_preserved(unsigned *flags, int cls)
{
    P2_REQUIRE(flags);
    P2_REQUIRE(cls >= P2_CLASS_EUCLIDEAN && cls <= P2_CLASS_PROJECTIVE);
    unsigned f = P2_INV_CONCURRENCY | P2_INV_COLLINEARITY | P2_INV_ORDER_OF_CONTACT
               | P2_INV_CROSS_RATIO;
    if (cls <= P2_CLASS_AFFINE)
        f |= P2_INV_PARALLELISM | P2_INV_AREA_RATIO | P2_INV_PARALLEL_LENGTH_RATIO
           | P2_INV_CENTROID | P2_INV_LINE_AT_INFINITY;
    if (cls <= P2_CLASS_SIMILARITY)
        f |= P2_INV_LENGTH_RATIO | P2_INV_ANGLE | P2_INV_CIRCULAR_POINTS;
    if (cls <= P2_CLASS_ISOMETRY)
        f |= P2_INV_LENGTH | P2_INV_AREA;
    *flags = f;
    return P2_OK;
}

/* ---- constructors ---------------------------------------------------- */

void p2__similarity(p2_mat3 *h, double s, double theta, const double t[2], int eps)
{
    double c = cos(theta), sn = sin(theta);
    p2_mat3 r = {{{eps * s * c, -s * sn, t[0]}, {eps * s * sn, s * c, t[1]}, {0, 0, 1}}};
    *h = r;
}

/* [eps cos, -sin, tx; eps sin, cos, ty; 0 0 1] (HZ §2.4.1) */
P2_API int p2_isometry_make(p2_mat3 *h, double theta, const double t[2], int eps)
{
    P2_REQUIRE(h && t);
    if (!isfinite(theta))
        return P2_ENONFINITE;
    P2_REQUIRE_FINITE(t, 2);
    P2_REQUIRE(eps == 1 || eps == -1);
    p2__similarity(h, 1.0, theta, t, eps);
    return P2_OK;
}

/* [s R diag(eps, 1), t; 0 1] (2.8, 2.9) */
P2_API int p2_similarity_make(p2_mat3 *h, double s, double theta, const double t[2], int eps)
{
    P2_REQUIRE(h && t);
    if (!isfinite(s) || !isfinite(theta))
        return P2_ENONFINITE;
    P2_REQUIRE_FINITE(t, 2);
    P2_REQUIRE(eps == 1 || eps == -1);
    P2_REQUIRE(!(s < 0.0));
    if (s == 0.0)
        return P2_EDEGENERATE;
    p2__similarity(h, s, theta, t, eps);
    return P2_OK;
}

/* [A t; 0 1] (2.10, 2.11) */
P2_API int p2_affine_make(p2_mat3 *h, const p2_mat2 *a, const double t[2])
{
    P2_REQUIRE(h && a && t);
    P2_REQUIRE_FINITE(a->m, 4);
    P2_REQUIRE_FINITE(t, 2);
    /* det A on A / max|a_ij|: the products of tiny (or huge) entries would
     * underflow to 0 (or overflow) for a regular A */
    double mx = p2__maxabs(&a->m[0][0], 4);
    if (mx == 0.0)
        return P2_EDEGENERATE;
    double b00 = a->m[0][0] / mx, b01 = a->m[0][1] / mx, b10 = a->m[1][0] / mx,
           b11 = a->m[1][1] / mx;
    if (b00 * b11 - b01 * b10 == 0.0)
        return P2_EDEGENERATE;
    p2_mat3 r = {{{a->m[0][0], a->m[0][1], t[0]}, {a->m[1][0], a->m[1][1], t[1]}, {0, 0, 1}}};
    *h = r;
    return P2_OK;
}

/* [A t; v^T v33] HZ (2.13) */
P2_API int p2_projective_make(p2_mat3 *h, const p2_mat2 *a, const double t[2],
                              const double v[2], double v33)
{
    P2_REQUIRE(h && a && t && v);
    P2_REQUIRE_FINITE(a->m, 4);
    P2_REQUIRE_FINITE(t, 2);
    P2_REQUIRE_FINITE(v, 2);
    if (!isfinite(v33))
        return P2_ENONFINITE;
    p2_mat3 r = {{{a->m[0][0], a->m[0][1], t[0]}, {a->m[1][0], a->m[1][1], t[1]},
                  {v[0], v[1], v33}}};
    p2_mat3 b;
    if (!p2__rescale(&b, &r) || p2__det3(&b) == 0.0)
        return P2_EDEGENERATE;
    *h = r;
    return P2_OK;
}

/* The elation H_P = [I 0; v^T v33] of HZ (2.16). */
P2_API int p2_elation_make(p2_mat3 *h, const double v[2], double v33)
{
    P2_REQUIRE(h && v);
    P2_REQUIRE_FINITE(v, 2);
    if (!isfinite(v33))
        return P2_ENONFINITE;
    if (v33 == 0.0)
        return P2_EDEGENERATE;
    p2_mat3 r = {{{1, 0, 0}, {0, 1, 0}, {v[0], v[1], v33}}};
    *h = r;
    return P2_OK;
}

/* ---- parameter extraction -------------------------------------------- */

/*
 * The scale of an affine H is fixed by h33 = 1: an affine H is non-singular
 * only if h33 != 0, so dividing by it is safe here (it is not for a general
 * homography).  a = A / h33, t = (h13, h23) / h33: P2_ERANGE when a
 * quotient exceeds DBL_MAX (h33 tiny beside A or t, at a lenient tol).
 */
int p2__affine_view(p2_mat2 *a, double t[2], const p2_mat3 *h, double tol, int most)
{
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    int cls, orient;
    int rc = p2__classify(&cls, &orient, h, tol);
    if (rc != P2_OK)
        return rc;
    if (cls > most)
        return P2_EINVAL;
    double w = h->m[2][2];
    if (w == 0.0)
        return P2_EDEGENERATE;
    for (int i = 0; i < 2; i++) {
        a->m[i][0] = h->m[i][0] / w;
        a->m[i][1] = h->m[i][1] / w;
        t[i] = h->m[i][2] / w;
    }
    if (!p2__all_finite(&a->m[0][0], 4) || !p2__all_finite(t, 2))
        return P2_ERANGE;
    return P2_OK;
}

/*
 * theta of the nearest member: the angle of the conformal part for eps = 1,
 * and for eps = -1 the anticonformal part [-cos, -sin; -sin, cos] of
 * R(theta) diag(-1, 1), whose angle beta is theta + pi.
 */
static void similarity_angle(double *s, double *theta, int *eps, const p2_mat2 *a)
{
    p2__conformal c = p2__split2(a->m[0][0], a->m[0][1], a->m[1][0], a->m[1][1]);
    if (c.rho_p >= c.rho_q) {
        *eps = 1;
        *s = c.rho_p;
        *theta = p2__wrap_pi(c.alpha); /* atan2(-0, -1) = -pi */
    } else {
        *eps = -1;
        *s = c.rho_q;
        *theta = p2__wrap_pi(c.beta - P2_PI);
    }
}

/* the parameters of a similarity (cls SIMILARITY) or isometry (ISOMETRY) */
static int similarity_params(double *s, double *theta, double t[2], int *eps, const p2_mat3 *h,
                             double tol, int cls)
{
    p2_mat2 a;
    double tt[2], ss, th;
    int e;
    int rc = p2__affine_view(&a, tt, h, tol, cls);
    if (rc != P2_OK)
        return rc;
    similarity_angle(&ss, &th, &e, &a);
    *s = ss;
    *theta = th;
    t[0] = tt[0];
    t[1] = tt[1];
    *eps = e;
    return P2_OK;
}

P2_API int p2_isometry_params(double *theta, double t[2], int *eps, const p2_mat3 *h, double tol)
{
    P2_REQUIRE(theta && t && eps && h);
    double s;
    return similarity_params(&s, theta, t, eps, h, tol, P2_CLASS_ISOMETRY);
}

P2_API int p2_similarity_params(double *s, double *theta, double t[2], int *eps,
                                const p2_mat3 *h, double tol)
{
    P2_REQUIRE(s && theta && t && eps && h);
    return similarity_params(s, theta, t, eps, h, tol, P2_CLASS_SIMILARITY);
}

P2_API int p2_affine_params(p2_mat2 *a, double t[2], const p2_mat3 *h, double tol)
{
    P2_REQUIRE(a && t && h);
    p2_mat2 aa;
    double tt[2];
    int rc = p2__affine_view(&aa, tt, h, tol, P2_CLASS_AFFINE);
    if (rc != P2_OK)
        return rc;
    *a = aa;
    t[0] = tt[0];
    t[1] = tt[1];
    return P2_OK;
}

/* The blocks of HZ (2.13), as they are: no scale is chosen. */
P2_API int p2_projective_blocks(p2_mat2 *a, double t[2], double v[2], double *v33,
                                const p2_mat3 *h)
{
    P2_REQUIRE(a && t && v && v33 && h);
    P2_REQUIRE_FINITE(h->m, 9);
    for (int i = 0; i < 2; i++) {
        a->m[i][0] = h->m[i][0];
        a->m[i][1] = h->m[i][1];
        t[i] = h->m[i][2];
        v[i] = h->m[2][i];
    }
    *v33 = h->m[2][2];
    return P2_OK;
}

/*
 * H = k [I 0; v^T v33]: k = (h11 + h22) / 2, and H is an elation when
 * |A - k I|_F and |(h13, h23)| are within tol |H|_F.
 */
P2_API int p2_elation_params(double v[2], double *v33, const p2_mat3 *h, double tol)
{
    P2_REQUIRE(v && v33 && h);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(h->m, 9);
    p2_mat3 b;
    if (!p2__rescale(&b, h) || p2__singular3(&b, tol))
        return P2_EDEGENERATE;
    double n = p2__frob3(&b);
    double k = 0.5 * (b.m[0][0] + b.m[1][1]);
    double off[4] = {b.m[0][0] - k, b.m[0][1], b.m[1][0], b.m[1][1] - k};
    if (p2__norm(off, 4) > tol * n || hypot(b.m[0][2], b.m[1][2]) > tol * n)
        return P2_EINVAL;
    /* A = k I with k = 0 to the tolerance is no elation (and v = b / k
     * would be NaN or Inf): possible only with a tolerance near 1 */
    if (!(fabs(k) > tol * n))
        return P2_EINVAL;
    v[0] = b.m[2][0] / k;
    v[1] = b.m[2][1] / k;
    *v33 = b.m[2][2] / k;
    return P2_OK;
}
