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
 *     line twice when f'' is zero to its rounding;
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
    double fc, fc_err;  /* CENTRAL: f' and delta; PARALLEL: f'' and its bound */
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

/* the projective and affine classes of a unit-norm symmetric q to tol, by
 * its eigenvalues and those of its upper-left block */
void p2__conic_classes(int *proj, int *aff, double q[3][3], double tol);

/* The signed orthogonal distance of x to the ellipse p = (x0, y0, a, b,
 * theta), negative inside, and its foot; y is x in the ellipse's frame
 * (centred, rotated by -theta) and ft the foot there (conic_distance.c). */
double p2__ellipse_foot(double foot[2], double y[2], double ft[2], const double p[5],
                        const double x[2]);

/* The tangents from x to a degenerate conic of the frame f: its component
 * line through x (both lines at the vertex), else the line from x to the
 * vertex, the line of the degenerate dual adj C = v v^T through x
 * (conic_degenerate.c). */
int p2__tangents_degenerate(int *count, p2_vec3 l[2], const p2__conic_frame *f,
                            const p2_vec3 *x, double tol);

#endif
