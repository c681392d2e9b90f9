/*
 * conic_intersect.c — where lines and conics meet: the points of a conic on
 * a line, the tangent test l^T C* l = 0, the tangents from a point, and the
 * real intersection points of two conics by the pencil method.
 *
 * The tolerance of a line against a conic is the one of p2__pencil_points:
 * on the line l with unit normal n and orthonormal basis p, r, the form
 * restricted to the line is M = [p r]^T C^ [p r] (C^ of unit Frobenius
 * norm), with eigenvalues |m1| >= |m2|; |m2| <= tol is a tangency (one
 * double point), and det M = n^T adj(C^) n is the dual-conic test HZ (2.4).
 * By Weyl's inequality a perturbation of C of relative size rho moves m1
 * and m2 by at most rho.
 */
#include <float.h>
#include <string.h>

#include "conic_frame.h"

/* The points of C on l, in the conic's own frame (p2__conic_sim_of, with
 * the argument checks): the line l_f = G^T l there, the pencil's tests to
 * tol on the unit conic C_f, the points back through G.  k < 0: l is a
 * component of C. */
static int line_points(int *k, p2_vec3 x[2], const p2_mat3 *c, const p2_vec3 *l, double tol)
{
    p2__conic_sim s;
    double lf[3], p[3], r[3], pts[2][3];
    int rc = p2__conic_sim_of(&s, NULL, lf, c, l->v, 1, tol);
    if (rc != P2_OK)
        return rc;
    p2__plane_basis(p, r, lf);
    *k = p2__pencil_points(pts, s.q, p, r, tol);
    for (int i = 0; i < *k; i++) {
        double y[3];
        p2__sim_point_out(y, &s, pts[i]);
        p2__point_sign(&x[i], y);
    }
    return P2_OK;
}

P2_API int p2_conic_intersect_line(int *count, p2_vec3 x[2], const p2_mat3 *c,
                                   const p2_vec3 *l, double tol)
{
    P2_REQUIRE(count && x && c && l);
    p2_vec3 pts[2];
    int k = 0, rc = line_points(&k, pts, c, l, tol);
    if (rc != P2_OK)
        return rc;
    if (k < 0)
        return P2_EDEGENERATE; /* the line is a component of C */
    for (int i = 0; i < k; i++)
        x[i] = pts[i];
    *count = k;
    return P2_OK;
}

/* l^T C* l = 0 HZ (2.4) with C* = adj C: a double point on l, or l a
 * component of C (then every point of l is a double point). */
P2_API int p2_conic_is_tangent_line(int *tangent, const p2_mat3 *c, const p2_vec3 *l, double tol)
{
    P2_REQUIRE(tangent && c && l);
    p2_vec3 pts[2];
    int k = 0, rc = line_points(&k, pts, c, l, tol);
    if (rc != P2_OK)
        return rc;
    *tangent = k == 1 || k < 0;
    return P2_OK;
}

/* The tangents through x are the lines of the pencil through x on the dual
 * conic C* = adj C: the same computation, with lines for points, in the
 * conic's frame (u = G^-1 x, C*_f = adj C_f, the lines back by G^-T). */
P2_API int p2_conic_tangents_from_point(int *count, p2_vec3 l[2], const p2_mat3 *c,
                                        const p2_vec3 *x, double tol)
{
    P2_REQUIRE(count && l && c && x);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c->m, 9);
    P2_REQUIRE_FINITE(x->v, 3);
    if (p2__maxabs(x->v, 3) == 0.0)
        return P2_EDEGENERATE;
    p2__conic_frame f;
    int rc = p2__conic_frame_make(&f, c, tol);
    if (rc != P2_OK)
        return rc;
    p2__conic_sim s;
    p2__conic_sim_make(&s, &f, x->v, 0);
    double u[3], p[3], r[3], q[3][3], lines[2][3];
    p2__sim_point_in(u, &s, x->v);
    if (f.rank < 3) /* answered by the lines of the conic (conic_degenerate.c) */
        return p2__tangents_degenerate(count, l, &f, &s, u, tol);
    p2__adj3(&q[0][0], &s.q[0][0]);
    p2_mat3 dual;
    memcpy(dual.m, q, sizeof q);
    if (!p2__conic_unit(q, &dual))
        return P2_EDEGENERATE;
    p2__plane_basis(p, r, u);
    int k = p2__pencil_points(lines, q, p, r, tol);
    if (k < 0)
        return P2_EDEGENERATE;
    for (int i = 0; i < k; i++)
        p2__sim_line_out(l[i].v, &s, lines[i]);
    *count = k;
    return P2_OK;
}

/* ---- two conics --------------------------------------------------- */

/*
 * The merge bounds of the pencil's cubic.  They are not tolerances of the
 * caller's (tol decides rank, tangency and vertex tests) but rounding
 * bounds: the cubic's coefficients are known to a few eps, and a root of
 * multiplicity k then to about eps^(1/k) only, sqrt(eps) = 1.5e-8 for a
 * double root and cbrt(eps) = 6.1e-6 for a triple one.  Roots closer than
 * these bounds, each a safe margin above that perturbation and far below
 * the separation of distinct roots at tol = 1e-9, are one multiple root
 * (relative to 1 + |t|); the man page states them.
 */
#define DOUBLE_ROOT 1e-6   /* about 67 sqrt(eps) */
#define TRIPLE_ROOT 1e-4   /* about 16 cbrt(eps) */

/* Real roots of t^3 + b t^2 + c t + d, each polished by Newton steps;
 * returns how many (1 or 3). */
static int monic_cubic(double t[3], double b, double c, double d)
{
    double Q = (b * b - 3.0 * c) / 9.0, R = (2.0 * b * b * b - 9.0 * b * c + 27.0 * d) / 54.0;
    int n;
    if (R * R < Q * Q * Q) {
        double sq = sqrt(Q), th = acos(fmax(-1.0, fmin(1.0, R / (sq * sq * sq))));
        t[0] = -2.0 * sq * cos(th / 3.0) - b / 3.0;
        t[1] = -2.0 * sq * cos((th + 2.0 * P2_PI) / 3.0) - b / 3.0;
        t[2] = -2.0 * sq * cos((th - 2.0 * P2_PI) / 3.0) - b / 3.0;
        n = 3;
    } else {
        double A = -copysign(cbrt(fabs(R) + sqrt(R * R - Q * Q * Q)), R);
        double B = A != 0.0 ? Q / A : 0.0;
        t[0] = A + B - b / 3.0;
        n = 1;
    }
    for (int i = 0; i < n; i++)
        for (int it = 0; it < 3; it++) {
            double x = t[i], f = ((x + b) * x + c) * x + d, fp = (3.0 * x + 2.0 * b) * x + c;
            if (fp == 0.0)
                break;
            double y = x - f / fp, fy = ((y + b) * y + c) * y + d;
            if (!(fabs(fy) < fabs(f)))
                break;
            t[i] = y;
        }
    /* multiple roots: a root of multiplicity k is perturbed by about
     * eps^(1/k) (1e-8 for a double one, 6e-6 for a triple one), but the
     * mean of the cluster is accurate (Vieta): clusters are merged */
    double third = -b / 3.0;
    if (n == 3) {
        double lo = fmin(t[0], fmin(t[1], t[2])), hi = fmax(t[0], fmax(t[1], t[2]));
        if (hi - lo <= TRIPLE_ROOT * (1.0 + fmax(fabs(lo), fabs(hi)))) {
            t[0] = t[1] = t[2] = third;
        } else {
            for (int i = 0; i < 3; i++)
                for (int j = i + 1; j < 3; j++)
                    if (fabs(t[i] - t[j]) <= DOUBLE_ROOT * (1.0 + fabs(t[i]))) {
                        double m = 0.5 * (t[i] + t[j]);
                        t[i] = t[j] = m;
                    }
        }
    } else if (fabs(t[0] - third) <= TRIPLE_ROOT * (1.0 + fabs(t[0]))
               && sqrt(fabs(Q)) <= TRIPLE_ROOT * (1.0 + fabs(t[0]))) {
        t[0] = third; /* a triple root seen as a single real one */
    }
    return n;
}

/* The real roots (mu, lambda), unit, of det(mu A + lambda B) =
 * k3 mu^3 + k2 mu^2 lambda + k1 mu lambda^2 + k0 lambda^3, a binary cubic:
 * always at least one.  The variable whose leading coefficient is larger
 * is the one solved for. */
static int pencil_roots(double ml[3][2], double a[3][3], double b[3][3])
{
    double adja[3][3], adjb[3][3], k3 = 0, k0 = 0, k2 = 0, k1 = 0;
    p2__adj3(&adja[0][0], &a[0][0]);
    p2__adj3(&adjb[0][0], &b[0][0]);
    for (int i = 0; i < 3; i++) {
        k3 += a[0][i] * adja[i][0];
        k0 += b[0][i] * adjb[i][0];
        for (int j = 0; j < 3; j++) {
            k2 += adja[i][j] * b[j][i];
            k1 += a[i][j] * adjb[j][i];
        }
    }
    double t[3];
    int n;
    if (k0 != 0.0 || k3 != 0.0) {
        /* j = 0: t = lambda / mu, the cubic over k0; j = 1: t = mu / lambda */
        const int j = !(fabs(k0) >= fabs(k3) && k0 != 0.0);
        const double lead = j ? k3 : k0, c2 = j ? k2 : k1, c1 = j ? k1 : k2, c0 = j ? k0 : k3;
        n = monic_cubic(t, c2 / lead, c1 / lead, c0 / lead);
        for (int i = 0; i < n; i++) {
            double h = hypot(1.0, t[i]);
            ml[i][j] = 1.0 / h;
            ml[i][!j] = t[i] / h;
        }
    } else {
        /* both degenerate: mu lambda (k2 mu + k1 lambda) */
        ml[0][0] = 1, ml[0][1] = 0;
        ml[1][0] = 0, ml[1][1] = 1;
        n = 2;
        double h = hypot(k1, k2);
        if (h > 0) {
            ml[2][0] = k1 / h;
            ml[2][1] = -k2 / h;
            n = 3;
        }
    }
    return n;
}

typedef struct {
    int n;
    double x[4][3];
    int mult[4];
} hits;

static void add_hit(hits *h, const double x[3], int mult)
{
    if (h->n < 4) {
        memcpy(h->x[h->n], x, sizeof h->x[0]);
        h->mult[h->n] = mult;
        h->n++;
    }
}

/* The points of the unit form q on the line through the point v of q and
 * the unit direction w (v, w orthonormal): v, and s v + t w with
 * (s, t) = (gamma, -2 beta), gamma = w^T q w, beta = v^T q w.  Returns -1
 * when the line lies in q, 1 when it touches q at v (the second point is v),
 * 0 otherwise with y the second point. */
static int second_point(double y[3], double q[3][3], const double v[3],
                        const double w[3], double tol)
{
    double beta = p2__form(q, v, w), gamma = p2__form(q, w, w);
    double half = 0.5 * gamma, rad = hypot(half, beta);
    double m1 = half + (half >= 0 ? rad : -rad);
    if (!(fabs(m1) > tol))
        return -1;
    if (fabs(beta * beta / m1) <= tol)
        return 1;
    for (int i = 0; i < 3; i++)
        y[i] = gamma * v[i] - 2.0 * beta * w[i];
    p2__unit3(y, y);
    return 0;
}

/* The real points of the degenerate member d (eigen-decomposition w, v) on
 * the unit form q: 0 on success, -1 when a line of d lies in q. */
static int member_points(hits *h, const double w[3], double v[3][3],
                         double q[3][3], double tol)
{
    double u1[3], u2[3], vx[3], pts[2][3];
    for (int i = 0; i < 3; i++) {
        u1[i] = v[i][0];
        u2[i] = v[i][1];
        vx[i] = v[i][2];
    }
    if (!(fabs(w[1]) > tol)) { /* the line u1 counted twice */
        double p[3], r[3];
        p2__plane_basis(p, r, u1);
        int k = p2__pencil_points(pts, q, p, r, tol);
        if (k < 0)
            return -1;
        for (int i = 0; i < k; i++)
            add_hit(h, pts[i], k == 1 ? 4 : 2);
        return 0;
    }
    int vertex_on = fabs(p2__form(q, vx, vx)) <= tol;
    if (w[0] * w[1] > 0) { /* complex lines: only their real meet */
        if (vertex_on)
            add_hit(h, vx, 2);
        return 0;
    }
    double sa = sqrt(fabs(w[0])), sb = sqrt(fabs(w[1])), lines[2][3];
    for (int i = 0; i < 3; i++) {
        lines[0][i] = sa * u1[i] + sb * u2[i];
        lines[1][i] = sa * u1[i] - sb * u2[i];
    }
    if (vertex_on) {
        int mv = 2;
        double y[2][3];
        int ny = 0;
        for (int k = 0; k < 2; k++) {
            double n[3], dir[3];
            p2__unit3(n, lines[k]);
            p2__cross3(dir, n, vx);
            p2__unit3(dir, dir);
            int s = second_point(y[ny], q, vx, dir, tol);
            if (s < 0)
                return -1;
            if (s == 1)
                mv++;
            else
                ny++;
        }
        add_hit(h, vx, mv);
        for (int k = 0; k < ny; k++)
            add_hit(h, y[k], 1);
        return 0;
    }
    for (int k = 0; k < 2; k++) {
        double n[3], p[3], r[3];
        p2__unit3(n, lines[k]);
        p2__plane_basis(p, r, n);
        int c = p2__pencil_points(pts, q, p, r, tol);
        if (c < 0)
            return -1;
        for (int i = 0; i < c; i++)
            add_hit(h, pts[i], c == 1 ? 2 : 1);
    }
    return 0;
}

/* roots of the pencil's cubic closer than this (sine of the angle between
 * the (mu, lambda) directions) count as a multiple root when the member to
 * split is chosen: a double root is perturbed by about sqrt(eps) ~ 1.5e-8,
 * far below it (about 670 sqrt(eps)); a rounding bound, as DOUBLE_ROOT */
#define SIMPLE_ROOT 1e-5

/* Newton steps on x^T a x = x^T b x = 0 for a simple intersection point,
 * the step d in the plane orthogonal to x: a few ulps for transversal
 * intersections whatever the conditioning of the degenerate member. */
static void polish(double x[3], double a[3][3], double b[3][3])
{
    /* quadratic convergence from a good start; more steps only when the
     * degenerate member was poorly conditioned, and never once the
     * residual stops decreasing */
    for (int it = 0; it < 10; it++) {
        double p[3], r[3], ax[3], bx[3];
        p2__plane_basis(p, r, x);
        for (int i = 0; i < 3; i++) {
            ax[i] = p2__dot3(a[i], x);
            bx[i] = p2__dot3(b[i], x);
        }
        double f1 = p2__dot3(ax, x), f2 = p2__dot3(bx, x);
        double j11 = 2 * p2__dot3(ax, p), j12 = 2 * p2__dot3(ax, r);
        double j21 = 2 * p2__dot3(bx, p), j22 = 2 * p2__dot3(bx, r);
        double det = j11 * j22 - j12 * j21;
        if (!(fabs(det) > 0))
            return;
        double s = -(j22 * f1 - j12 * f2) / det, t = -(j11 * f2 - j21 * f1) / det;
        double y[3];
        for (int i = 0; i < 3; i++)
            y[i] = x[i] + s * p[i] + t * r[i];
        p2__unit3(y, y);
        double g1 = p2__form(a, y, y), g2 = p2__form(b, y, y);
        if (!(hypot(g1, g2) < hypot(f1, f2)))
            return;
        memcpy(x, y, sizeof y);
    }
}

/*
 * C1 and C2 meet where any degenerate member D = mu C1^ + lambda C2^ of
 * their pencil meets either of them.  The roots of the cubic det D = 0 give
 * up to three members; the one used is a real line pair when there is one
 * (there always is unless every base point is complex or a vertex is a base
 * point), the best separated (largest |w2| of D^); its lines are met with
 * the conic that weighs less in D.
 */
/* The frame x = G u, G = [s I, x0; 0 1], of the first of c1, c2 that is a
 * central conic held by its matrix (conic_frame.h), given as their unit
 * representatives a, b: its centre, its size s = sqrt|f' / mu1|; the
 * identity when neither is. */
static void pair_frame(double g[3], double a[3][3], double b[3][3])
{
    double (*c[2])[3] = {a, b};
    g[0] = g[1] = 0.0;
    g[2] = 1.0;
    for (int k = 0; k < 2; k++) {
        p2__conic_frame f;
        if (p2__conic_frame_bare(&f, c[k]) == P2_OK && f.family == P2__FAMILY_CENTRAL
            && !f.fc_zero && p2__conic_frame_held(&f)) {
            g[0] = f.x0[0];
            g[1] = f.x0[1];
            g[2] = sqrt(fabs(f.fc / f.mu1));
            return;
        }
    }
}

P2_API int p2_conic_intersect(int *count, p2_vec3 x[4], int mult[4], const p2_mat3 *c1,
                              const p2_mat3 *c2, double tol)
{
    P2_REQUIRE(count && x && mult && c1 && c2);
    P2_REQUIRE_TOL(tol);
    P2_REQUIRE_FINITE(c1->m, 9);
    P2_REQUIRE_FINITE(c2->m, 9);
    double a[3][3], b[3][3];
    if (!p2__conic_unit(a, c1) || !p2__conic_unit(b, c2))
        return P2_EDEGENERATE;
    /* both conics in the frame of one of them, where tol has the meaning
     * of p2_conic_classify; the points come back through G */
    double g[3], a0[3][3], b0[3][3];
    pair_frame(g, a, b);
    memcpy(a0, a, sizeof a);
    memcpy(b0, b, sizeof b);
    if (!p2__conic_to_frame(a, g) || !p2__conic_to_frame(b, g)) {
        memcpy(a, a0, sizeof a);
        memcpy(b, b0, sizeof b);
        g[0] = g[1] = 0.0;
        g[2] = 1.0;
    }
    /* coincident conics: C1^ = +-C2^ to tol (Frobenius) */
    double dp = 0, dm = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            dp += (a[i][j] - b[i][j]) * (a[i][j] - b[i][j]);
            dm += (a[i][j] + b[i][j]) * (a[i][j] + b[i][j]);
        }
    if (sqrt(fmin(dp, dm)) <= tol)
        return P2_EDEGENERATE;
    double ml[3][2];
    int nr = pencil_roots(ml, a, b);
    int best = -1, best_key = -1;
    double best_w[3], best_v[3][3], best_gap = -1.0;
    for (int k = 0; k < nr; k++) {
        p2_mat3 d;
        double dq[3][3], w[3], v[3][3];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                d.m[i][j] = ml[k][0] * a[i][j] + ml[k][1] * b[i][j];
        if (!p2__conic_unit(dq, &d))
            continue;
        p2__sym3_eigen(w, v, dq);
        /* a root close to another is a near-multiple root, known to
         * sqrt(eps) only (a tangency): the simple ones come first */
        int simple = 1;
        for (int j = 0; j < nr; j++)
            if (j != k && fabs(ml[k][0] * ml[j][1] - ml[k][1] * ml[j][0]) < SIMPLE_ROOT)
                simple = 0;
        int real = w[0] * w[1] < 0 && fabs(w[1]) > tol;
        int key = 2 * simple + real;
        double gap = fabs(w[1]);
        if (key > best_key || (key == best_key && gap > best_gap)) {
            best = k;
            best_key = key;
            best_gap = gap;
            memcpy(best_w, w, sizeof w);
            memcpy(best_v, v, sizeof v);
        }
    }
    if (best < 0)
        return P2_EDEGENERATE;
    hits h = {0, {{0}}, {0}};
    double (*other)[3] = fabs(ml[best][0]) >= fabs(ml[best][1]) ? b : a;
    if (member_points(&h, best_w, best_v, other, tol) < 0)
        return P2_EDEGENERATE; /* a common component */
    for (int i = 0; i < h.n; i++) {
        if (h.mult[i] == 1)
            polish(h.x[i], a, b);
        double u[3] = {g[2] * h.x[i][0] + g[0] * h.x[i][2], g[2] * h.x[i][1] + g[1] * h.x[i][2],
                       h.x[i][2]};
        p2__point_out(&x[i], u);
        mult[i] = h.mult[i];
    }
    *count = h.n;
    return P2_OK;
}
