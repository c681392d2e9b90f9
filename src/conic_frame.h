/*
 * conic_frame.h — a conic in its own frame (conic_frame.c).  Nothing here
 * is part of the ABI.
 *
 * The class of a conic, its rank, centre and axes are facts of its
 * geometry: the same for C and for H^T C H, H a similarity.  They are
 * decided in a frame conditioned to the conic, where tol has one meaning
 * whatever the caller's origin and unit.  With C^ = [A b; b^T f] the unit
 * representative in the caller's frame and A = mu1 e1 e1^T + mu2 e2 e2^T
 * (|mu1| >= |mu2|), there are three families:
 *
 *   - INFINITY (A = 0): l_inf is a component: C = l_inf m^T + m l_inf^T,
 *     m = (b, f/2); b = 0 gives l_inf twice;
 *   - PARALLEL (|mu2| <= ROUND |mu1|: A singular to its rounding): with
 *     beta = e2.b, gamma = e1.b,
 *         mu1 (e1.x + gamma/mu1)^2 + 2 beta (e2.x) + f'' = 0,
 *         f'' = f - gamma^2 / mu1;
 *     beta != 0 (beyond ROUND |b|) is a parabola, otherwise two parallel
 *     lines e1.x + gamma/mu1 = +-sqrt(-f''/mu1), real, complex, or one
 *     line twice when f'' is zero to its rounding; f'' is kept as
 *     mu1 f'' = f mu1 - gamma^2, which cannot overflow;
 *   - CENTRAL (otherwise): the centre x0 = -A^-1 b, and the centred form
 *         (x - x0)^T A (x - x0) + f' = 0,   f' = x~^T C^ x~,  x~ = (x0, 1).
 *     f' is zero when it is within its rounding bound
 *         delta = ROUND sum_ij |x~_i| |C^_ij| |x~_j|
 *     (then two lines through x0).  Otherwise the plane is translated to x0
 *     and scaled by sqrt(|f'/mu1|): the conic of the frame is
 *         C_f = [A / |mu1|, 0; 0, sign f'],
 *     its largest entries +-1; the tests of p2_conic_classify with tol are
 *     made on C_f / |C_f|_F.  There tol measures the shape only (the ratio
 *     mu2 / mu1 and the roundness |mu1 - mu2| / |mu1|), which no similarity
 *     changes: a small ellipse is an ellipse, a far one too.
 *
 * Exact zeros (A = 0, a singular A, beta, f', f'') are decided against the
 * rounding of the given matrix, never against tol: they are the facts a
 * similarity keeps exactly.  The frame can be known only as well as f' is:
 * its relative rounding delta / |f'| grows as (distance / size)^2.  The
 * metric outputs (axes, distances, fits in the caller's frame) need it to
 * half the digits, delta <= HOLD |f'|, and say P2_ERANGE otherwise.
 */
#ifndef P2_CONIC_FRAME_H
#define P2_CONIC_FRAME_H

#include "conic_internal.h"

/* the rounding bound of the quantities above, relative to the sum of the
 * magnitudes they are computed from */
#define P2__CONIC_ROUND (4.0 * P2_ROUND_SUM)
/* f' must be known to this relative precision for the metric outputs */
#define P2__CONIC_HOLD 0x1p-20

enum { P2__FAMILY_INFINITY = 1, P2__FAMILY_PARALLEL = 2, P2__FAMILY_CENTRAL = 3 };

typedef struct p2__conic_frame {
    double q[3][3];     /* C^, the unit representative in the caller's frame */
    int family;         /* P2__FAMILY_* */
    double mu1, mu2;    /* eigenvalues of A, |mu1| >= |mu2| */
    double e1[2], e2[2]; /* their unit eigenvectors, (e1, e2) right-handed */
    double beta, gamma; /* e2.b, e1.b */
    double x0[2];       /* CENTRAL: the centre */
    double fc, fc_err;  /* CENTRAL: f' and delta; PARALLEL: mu1 f'' and its bound */
    int fc_zero;        /* |fc| <= fc_err */
    int beta_zero;      /* PARALLEL: beta zero to rounding */
    double cf[3][3];    /* CENTRAL: C_f / |C_f|_F, the conic of the frame */
    int proj, aff, rank;
} p2__conic_frame;

/*
 * The frame of a conic and its classes to tol.  Returns P2_OK,
 * P2_EDEGENERATE for the zero matrix, P2_ERANGE when the centre lies
 * beyond the range of a double.  c must be finite.
 */
int p2__conic_frame_make(p2__conic_frame *f, const p2_mat3 *c, double tol);

/* The same from q = C^ (p2__conic_unit of c, non-zero), without the
 * classes (proj, aff and rank are not set, cf is): the family, centre, f'
 * and the conic of the frame only, which do not depend on tol. */
int p2__conic_frame_bare(p2__conic_frame *f, double q[3][3]);

/* In a public function: the argument checks of tol and c, then the frame f
 * of c; returns the status of the first that fails. */
#define P2_REQUIRE_CONIC_FRAME(f, c, tol) do { \
        P2_REQUIRE_TOL(tol); \
        P2_REQUIRE_FINITE((c)->m, 9); \
        int rc_ = p2__conic_frame_make(&(f), (c), (tol)); \
        if (rc_ != P2_OK) \
            return rc_; \
    } while (0)

/* the metric outputs are determined: f' known to HOLD relative */
int p2__conic_frame_held(const p2__conic_frame *f);

/* a central conic whose class the matrix cannot settle for a metric
 * output: f' neither known to HOLD nor exactly 0 (a small conic far from
 * the origin, or a matrix within rounding of the line pair at its centre) */
int p2__conic_frame_lost(const p2__conic_frame *f);

/*
 * The conic's own frame as a similarity x = G u, G = [s I, x0; 0 1],
 * g = (x0, y0, s), and the unit conic there, q ~ G^T C G: for a central
 * conic its centre and size sqrt|f' / mu1| (q = C_f); for a parabola its
 * vertex and focal length; for parallel lines the foot of their mid-line
 * and their half gap.  A conic with no size of its own (two lines through
 * a point, a line twice) takes the distance of the argument arg (a point,
 * or a line when is_line) from the anchor, so that every similarity moves
 * the argument's unit vector in the frame by a rotation only; l_inf as a
 * component, or an anchor beyond the range, gives the identity.
 */
typedef struct p2__conic_sim {
    double g[3];
    double q[3][3];
} p2__conic_sim;

void p2__conic_sim_make(p2__conic_sim *s, const p2__conic_frame *f, const double arg[3],
                        int is_line);

/* The same from the matrix, after the argument checks of tol, c and arg,
 * and arg moved into it (p2__sim_point_in, p2__sim_line_in) as u:
 * P2_EDEGENERATE for the zero matrix or a zero arg; a centre beyond the
 * range gives the caller's frame; *rank the rank to tol there (that of
 * p2_conic_rank), when rank is not NULL (else the classes are not made). */
int p2__conic_sim_of(p2__conic_sim *s, int *rank, double u[3], const p2_mat3 *c,
                     const double arg[3], int is_line, double tol);

/* The tangents from x (u = G^-1 x, unit, in the frame s of f) to a
 * degenerate conic of the frame f: its component line through x (both
 * lines at the vertex), else the line from x to the vertex, the line of
 * the degenerate dual adj C = v v^T through x (conic_degenerate.c); the
 * incidences to tol in the frame. */
int p2__tangents_degenerate(int *count, p2_vec3 l[2], const p2__conic_frame *f,
                            const p2__conic_sim *s, const double u[3], double tol);

/* points and lines, unit, into the frame (u = G^-1 x, l_f = G^T l) and out
 * of it (x = G u, l = G^-T l_f), at a power-of-two scale that cannot
 * overflow */
void p2__sim_point_in(double u[3], const p2__conic_sim *s, const double x[3]);
void p2__sim_line_in(double lf[3], const p2__conic_sim *s, const double l[3]);
void p2__sim_point_out(double x[3], const p2__conic_sim *s, const double u[3]);
void p2__sim_line_out(double l[3], const p2__conic_sim *s, const double lf[3]);

/* q <- unit(G^T q G), g = (x0, y0, s): A' = s^2 A, b' = s (A x0 + b),
 * f' = x~^T q x~; 0 when it does not fit a double (q then untouched) */
int p2__conic_to_frame(double q[3][3], const double g[3]);

/* The vertex v and focal length of a parabola of the frame f (PARALLEL,
 * beta != 0): with s = e1.x, r = e2.x,
 *     mu1 (s - s_v)^2 = -2 beta (r - r_v),
 *     s_v = -gamma / mu1,  r_v = -(mu1 f'') / (2 beta mu1),
 * focal |beta / mu1| / 2.  The vertex is known to the rounding of mu1 f''
 * over 2 beta mu1: relative to the focal length fc_err / beta^2, which must
 * be within HOLD, as f' for a central conic; P2_ERANGE otherwise, or when
 * the vertex is beyond the range. */
int p2__parabola_vertex(double v[2], double *focal, const p2__conic_frame *f);

/* the projective and affine classes of a unit-norm symmetric q to tol, by
 * its eigenvalues and those of its upper-left block */
void p2__conic_classes(int *proj, int *aff, double q[3][3], double tol);

/* The signed orthogonal distance of x to the ellipse p = (x0, y0, a, b,
 * theta), negative inside, and its foot; y is x in the ellipse's frame
 * (centred, rotated by -theta) and ft the foot there (conic_distance.c). */
double p2__ellipse_foot(double foot[2], double y[2], double ft[2], const double p[5],
                        const double x[2]);

#endif
