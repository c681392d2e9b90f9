/*
 * conic_degenerate.c — degenerate conics: the line pair l m^T + m l^T
 * (HZ example 2.8), the rank, splitting a rank-2 or rank-1 conic into its lines,
 * and the vertex (null vector) of a line pair.
 *
 * The rank is read on the conic in its own frame (conic_frame.h): C and
 * H^T C H, H any similarity, have the same rank.  A conic is degenerate
 * when its block A is singular to its rounding with the linear part on the
 * axis of A (parallel lines), when its centred constant f' vanishes to its
 * rounding (two lines through the centre), when l_inf is a component
 * (A = 0), or when its shape in the frame is within tol of one of these
 * (a thin ellipse or hyperbola, |mu2 / mu1| <= ~tol: two parallel lines;
 * two lines at an angle below ~tol: one line twice).
 */
#include <string.h>

#include "conic_frame.h"

/* C = l m^T + m l^T (HZ example 2.8), from the unit vectors of l and m. */
P2_API int p2_conic_from_lines(p2_mat3 *c, const p2_vec3 *l, const p2_vec3 *m)
{
    P2_REQUIRE(c && l && m);
    return p2__conic_pair(c, l->v, m->v);
}

P2_API int p2_conic_rank(int *rank, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(rank && c);
    p2__conic_frame f;
    P2_REQUIRE_CONIC_FRAME(f, c, tol);
    *rank = f.rank;
    return P2_OK;
}

/* the line k0 x + k1 y + k2 w (unit) into out */
static void line_out(p2_vec3 *out, double k0, double k1, double k2)
{
    const double k[3] = {k0, k1, k2};
    p2__unit3(out->v, k);
}

/* The lines a + b, a - b (real) or a +- i b, as a / |a|, b / |a|
 * (complex) into l, m; their kind. */
static int pair_out(p2_vec3 *l, p2_vec3 *m, const double a[3], const double b[3], int real)
{
    if (real) {
        line_out(l, a[0] + b[0], a[1] + b[1], a[2] + b[2]);
        line_out(m, a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        return P2_CONIC_PROJ_LINE_PAIR;
    }
    double na = p2__norm3(a);
    for (int i = 0; i < 3; i++) {
        l->v[i] = a[i] / na;
        m->v[i] = b[i] / na;
    }
    return P2_CONIC_PROJ_COMPLEX_PAIR;
}

/*
 * Parallel lines e.X + c w = +-d w, given at any common positive scale of
 * (e, c, d) (brought to a largest of [0.5, 1) by a power of two, so that
 * c +- d cannot overflow): real, (e, c - d) and (e, c + d); complex,
 * (e.X + c w)^2 + (d w)^2, returned as the real and imaginary parts
 * a = (e, c), b = (0, 0, d) scaled by 1/|a| (pair_out, real with b =
 * (0, 0, -d)); repeated, (e, c) twice.
 */
static int parallel_lines(p2_vec3 *l, p2_vec3 *m, const double e[2], double c, double d,
                          int kind)
{
    double v[4] = {e[0], e[1], c, d};
    p2__scale_down(v, v, 4, p2__exponent(v, 4));
    if (kind == P2_CONIC_PROJ_REPEATED_LINE) {
        line_out(l, v[0], v[1], v[2]);
        *m = *l;
        return kind;
    }
    const double b[3] = {0.0, 0.0, kind == P2_CONIC_PROJ_LINE_PAIR ? -v[3] : v[3]};
    return pair_out(l, m, v, b, kind == P2_CONIC_PROJ_LINE_PAIR);
}

/* the kind of the parallel pair of a centred constant g beside mu1: real
 * when -g / mu1 > 0 */
static int parallel_kind(double g, double mu1, int zero)
{
    if (zero)
        return P2_CONIC_PROJ_REPEATED_LINE;
    return g != 0.0 && (g < 0) != (mu1 < 0) ? P2_CONIC_PROJ_LINE_PAIR : P2_CONIC_PROJ_COMPLEX_PAIR;
}

/*
 * Two lines through the centre x0: with x0 = -(gamma / mu1) e1 -
 * (beta / mu2) e2, the lines p1 = (e1, gamma / mu1), p2 = (e2, beta / mu2)
 * through it (no x0 needed, so nearly parallel lines keep their accuracy),
 *     mu1 (p1.X)^2 + mu2 (p2.X)^2 = 0:
 * mu1 mu2 < 0: a = sqrt|mu1| p1, b = sqrt|mu2| p2, lines a + b, a - b;
 * mu1 mu2 > 0: the complex lines a +- i b, returned as a / |a|, b / |a|.
 */
static int crossing_lines(p2_vec3 *l, p2_vec3 *m, const p2__conic_frame *f)
{
    double sa = sqrt(fabs(f->mu1)), sb = sqrt(fabs(f->mu2));
    double a[3] = {sa * f->e1[0], sa * f->e1[1], f->gamma / f->mu1 * sa};
    double b[3] = {sb * f->e2[0], sb * f->e2[1], f->beta / (f->mu2 > 0 ? sb : -sb)};
    /* the signs, not the product, which may underflow */
    return pair_out(l, m, a, b, (f->mu1 < 0) != (f->mu2 < 0));
}

/* |q - k M|_F for the best k, M = l m^T + m l^T (real) or l l^T + m m^T
 * (complex): how well a split reproduces the conic */
static double split_residual(const p2__conic_frame *f, const p2_vec3 *l, const p2_vec3 *m,
                             int complex_pair)
{
    double mm[3][3], qm = 0.0, m2 = 0.0, r = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            mm[i][j] = complex_pair ? l->v[i] * l->v[j] + m->v[i] * m->v[j]
                                    : l->v[i] * m->v[j] + m->v[i] * l->v[j];
            qm += f->q[i][j] * mm[i][j];
            m2 += mm[i][j] * mm[i][j];
        }
    double k = qm / m2;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r += (f->q[i][j] - k * mm[i][j]) * (f->q[i][j] - k * mm[i][j]);
    return sqrt(r);
}

/* The lines from the eigen-decomposition of C^ = w1 u1 u1^T + w2 u2 u2^T
 * (+ w3 u3 u3^T dropped): accurate to eps / |w2| near the origin, where
 * the pair's two eigenvalues are apart; kind 0 when its signs disagree
 * with the frame's class. */
static int eigen_lines(p2_vec3 *l, p2_vec3 *m, const p2__conic_frame *f, int want)
{
    double w[3], v[3][3], q[3][3], a[3], b[3];
    memcpy(q, f->q, sizeof q);
    p2__sym3_eigen(w, v, q);
    int real = (w[0] < 0) != (w[1] < 0);
    if (real != (want == P2_CONIC_PROJ_LINE_PAIR))
        return 0;
    double sa = sqrt(fabs(w[0])), sb = sqrt(fabs(w[1]));
    for (int i = 0; i < 3; i++) {
        a[i] = sa * v[i][0];
        b[i] = sb * v[i][1];
    }
    return pair_out(l, m, a, b, real);
}

/* Two lines through the centre: from the frame, or from the eigen-
 * decomposition of C^ when that reproduces C^ better (lines near the
 * origin: the frame's beta / mu2 loses digits for nearly parallel ones) */
static int centre_lines(p2_vec3 *l, p2_vec3 *m, const p2__conic_frame *f)
{
    int kind = crossing_lines(l, m, f);
    p2_vec3 l2, m2;
    int cx = kind == P2_CONIC_PROJ_COMPLEX_PAIR;
    if (eigen_lines(&l2, &m2, f, kind)
        && split_residual(f, &l2, &m2, cx) < split_residual(f, l, m, cx)) {
        *l = l2;
        *m = m2;
    }
    return kind;
}

/* The lines of a degenerate conic of the frame f into l, m (see above). */
static int split_frame(p2_vec3 *l, p2_vec3 *m, const p2__conic_frame *f)
{
    const double (*q)[3] = f->q;
    if (f->family == P2__FAMILY_INFINITY) {
        /* C = l_inf m^T + m l_inf^T, m = (b, f/2) */
        line_out(l, 0.0, 0.0, 1.0);
        if (f->proj == P2_CONIC_PROJ_REPEATED_LINE)
            *m = *l;
        else
            line_out(m, q[0][2], q[1][2], 0.5 * q[2][2]);
        return f->proj;
    }
    if (f->family == P2__FAMILY_PARALLEL) {
        /* at the scale |mu1|: e |mu1|, c = sign(mu1) gamma, d = sqrt|mu1 f''| */
        const double am = fabs(f->mu1), e[2] = {am * f->e1[0], am * f->e1[1]};
        return parallel_lines(l, m, e, f->mu1 < 0 ? -f->gamma : f->gamma, sqrt(fabs(f->fc)),
                              parallel_kind(f->fc, 1.0, f->fc_zero));
    }
    /* CENTRAL: through the centre, or (a thin central conic) parallel to
     * its long axis e2, p1 = (e1, -e1.x0) its mid-line; at an angle below
     * tol, the lines are p1 twice */
    double c1 = -(f->e1[0] * f->x0[0] + f->e1[1] * f->x0[1]);
    if (f->rank == 1)
        return parallel_lines(l, m, f->e1, c1, 0.0, P2_CONIC_PROJ_REPEATED_LINE);
    if (f->fc_zero)
        return centre_lines(l, m, f);
    return parallel_lines(l, m, f->e1, c1, sqrt(fabs(f->fc)) / sqrt(fabs(f->mu1)),
                          parallel_kind(f->fc, f->mu1, 0));
}

/*
 * C in its frame is one of: the line pair l m^T + m l^T (real lines), the
 * complex pair a a^T + b b^T (a +- i b, returned as l = a / |a|,
 * m = b / |a|, their one real point l x m is the vertex), or a line twice.
 */
P2_API int p2_conic_split(int *kind, p2_vec3 *l, p2_vec3 *m, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(kind && l && m && c);
    p2__conic_frame f;
    P2_REQUIRE_CONIC_FRAME(f, c, tol);
    if (f.rank == 3)
        return P2_EDEGENERATE;
    p2_vec3 a, b;
    *kind = split_frame(&a, &b, &f);
    *l = a;
    *m = b;
    return P2_OK;
}

/* The vertex of a rank-2 conic: the meet of its two lines, real or complex
 * (HZ example 2.8: l x m for C = l m^T + m l^T): the centre x0 of two crossing
 * lines, the ideal point (e2, 0) of parallel ones, l_inf x m for a line and
 * l_inf. */
P2_API int p2_conic_vertex(p2_vec3 *x, const p2_mat3 *c, double tol)
{
    P2_REQUIRE(x && c);
    p2__conic_frame f;
    P2_REQUIRE_CONIC_FRAME(f, c, tol);
    if (f.rank != 2)
        return P2_EDEGENERATE;
    double y[3] = {f.e2[0], f.e2[1], 0.0};
    if (f.family == P2__FAMILY_INFINITY) {
        y[0] = -f.q[1][2];
        y[1] = f.q[0][2];
    } else if (f.family == P2__FAMILY_CENTRAL && f.fc_zero) {
        /* p1 x p2 of crossing_lines: (x0, 1) up to the factor 1 / mu1 mu2,
         * without dividing by the small mu2 of nearly parallel lines */
        const double g1 = f.gamma / f.mu1;
        y[0] = f.e1[1] * f.beta - g1 * f.mu2 * f.e2[1];
        y[1] = g1 * f.mu2 * f.e2[0] - f.e1[0] * f.beta;
        y[2] = f.mu2 * (f.e1[0] * f.e2[1] - f.e1[1] * f.e2[0]);
    }
    p2__point_out(x, y);
    return P2_OK;
}

int p2__tangents_degenerate(int *count, p2_vec3 l[2], const p2__conic_frame *f,
                            const p2__conic_sim *s, const double u[3], double tol)
{
    /* the lines of the conic of the frame, where u is (through its origin
     * exactly for lines through the centre): the incidences to tol there;
     * the caller's lines moved in if that conic does not split */
    p2_vec3 a, b, fa, fb;
    p2_mat3 cf;
    p2__conic_frame ff;
    memcpy(cf.m, s->q, sizeof cf.m);
    int kind;
    if (p2__conic_frame_make(&ff, &cf, tol) == P2_OK && ff.rank < 3) {
        kind = split_frame(&fa, &fb, &ff);
    } else {
        kind = split_frame(&a, &b, f);
        p2__sim_line_in(fa.v, s, a.v);
        fb = b;
        if (kind != P2_CONIC_PROJ_COMPLEX_PAIR) /* b: an imaginary part, not a line */
            p2__sim_line_in(fb.v, s, b.v);
    }
    /* the lines in the caller's frame (b of a complex pair: a vertex's) */
    p2__sim_line_out(a.v, s, fa.v);
    if (kind != P2_CONIC_PROJ_COMPLEX_PAIR)
        p2__sim_line_out(b.v, s, fb.v);
    const double *af = fa.v, *bf = fb.v;
    int on_a = !(fabs(p2__dot3(af, u)) > tol), on_b = !(fabs(p2__dot3(bf, u)) > tol);
    if (kind == P2_CONIC_PROJ_REPEATED_LINE) {
        /* off the line every line through x meets it twice: all tangent */
        if (!on_a)
            return P2_EDEGENERATE;
        l[0] = a;
        *count = 1;
        return P2_OK;
    }
    if (kind == P2_CONIC_PROJ_LINE_PAIR && (on_a || on_b)) {
        l[0] = on_a ? a : b;
        if (on_a && on_b)
            l[1] = b;
        *count = on_a && on_b ? 2 : 1;
        return P2_OK;
    }
    /* the line x v to the vertex v = a x b (real or complex pair), in the
     * frame */
    double vf[3], xv[3];
    p2__cross3(vf, af, bf);
    if (p2__maxabs(vf, 3) == 0.0)
        return P2_EDEGENERATE;
    p2__unit3(vf, vf);
    p2__cross3(xv, u, vf);
    if (!(p2__unit3(xv, xv) > tol))
        return P2_EDEGENERATE; /* x is the real point of a complex pair */
    p2__sim_line_out(l[0].v, s, xv);
    *count = 1;
    return P2_OK;
}
