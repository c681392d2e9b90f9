/*
 * p2geom.h — the geometry of the projective plane P^2.
 *
 * The one public header of libp2geom.  C99, and C++11 through extern "C".
 *
 * Conventions (see p2geom(3)):
 *   - a point or a line of P^2 is a p2_vec3 of homogeneous coordinates;
 *   - a homography H, a conic C and a dual conic C* are row-major p2_mat3;
 *   - output first, const inputs after;
 *   - every call that can fail returns P2_OK (0) or a negative P2_E* code,
 *     and leaves its outputs untouched on failure;
 *   - tolerances are explicit, relative and scale-invariant;
 *   - arrays of measured points are (size_t n, const double *xy) with x, y
 *     interleaved: the layout of a C-contiguous (n, 2) float64 numpy array;
 *   - no global state: every function is reentrant and thread-safe.
 *
 * Between the P2_CDEF markers the header is also the cffi cdef of the
 * Python binding: keep it to plain declarations (no macros with arguments,
 * no inline functions, one declaration per statement).
 */
#ifndef P2GEOM_H
#define P2GEOM_H

#include <stddef.h>

#define P2_VERSION_MAJOR 1
#define P2_VERSION_MINOR 2
#define P2_VERSION_MICRO 0
#define P2_VERSION_STRING "1.2.0"

/* The default tolerances (since 1.2; p2geom(3), TOLERANCES), the values the
 * command-line tool and the Python binding pass when none is given: */
/* relative rounding tolerance of most calls (incidence, fits, estimators) */
#define P2_TOL_DEFAULT 1e-12
/* decisions that need a margin above rounding: the class of H, the
 * intersections of conics, the motions of a camera, the rectifications */
#define P2_TOL_CLASSIFY 1e-9
/* the singularity test of an inverse (p2_mat3_inverse, p2_warp) */
#define P2_TOL_SINGULAR 1e-13

#ifndef P2_API
#  if defined(_WIN32) && defined(P2GEOM_BUILDING)
#    define P2_API __declspec(dllexport)
#  elif defined(__GNUC__) && __GNUC__ >= 4
#    define P2_API __attribute__((visibility("default")))
#  else
#    define P2_API
#  endif
#endif

#ifndef P2_NODISCARD
#  if defined(__GNUC__) && __GNUC__ >= 4
#    define P2_NODISCARD __attribute__((warn_unused_result))
#  else
#    define P2_NODISCARD
#  endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* P2_CDEF_BEGIN */

/* ---- types --------------------------------------------------------- */

typedef struct p2_vec3 { double v[3]; } p2_vec3;    /* point or line of P^2 */
typedef struct p2_mat3 { double m[3][3]; } p2_mat3; /* row-major H, C or C* */
typedef struct p2_mat2 { double m[2][2]; } p2_mat2; /* row-major, P^1 maps  */

/* ---- status codes (status.c) -------------------------------------- */

enum p2_status {
    P2_OK = 0,
    P2_EINVAL = -1,      /* NULL pointer, n too small, bad option or tolerance */
    P2_ENONFINITE = -2,  /* NaN or Inf in an input */
    P2_EDEGENERATE = -3, /* the configuration does not determine the answer */
    P2_EIDEAL = -4,      /* a point at infinity where a finite one is needed */
    P2_ENOCONV = -5,     /* an iteration or LAPACK did not converge */
    P2_ENOMEM = -6,      /* memory could not be allocated */
    P2_ERANGE = -7       /* a result beyond the range of a double, or beyond */
                         /* what the input's doubles hold */
};

P2_API const char *p2_strerror(int code);
P2_API const char *p2_version(void);

/* ---- 3x3 algebra (mat3.c) ----------------------------------------- */

P2_API P2_NODISCARD int p2_mat3_identity(p2_mat3 *out);
P2_API P2_NODISCARD int p2_mat3_mul(p2_mat3 *out, const p2_mat3 *a, const p2_mat3 *b);
P2_API P2_NODISCARD int p2_mat3_transpose(p2_mat3 *out, const p2_mat3 *a);
P2_API P2_NODISCARD int p2_mat3_det(double *det, const p2_mat3 *a);
P2_API P2_NODISCARD int p2_mat3_adjugate(p2_mat3 *out, const p2_mat3 *a);
P2_API P2_NODISCARD int p2_mat3_inverse(p2_mat3 *out, const p2_mat3 *a, double tol);
P2_API P2_NODISCARD int p2_mat3_normalize(p2_mat3 *out, const p2_mat3 *a);
P2_API P2_NODISCARD int p2_mat3_normalize_h33(p2_mat3 *out, const p2_mat3 *a, double tol);
P2_API P2_NODISCARD int p2_mat3_proportional(int *equal, const p2_mat3 *a, const p2_mat3 *b, double tol);
P2_API P2_NODISCARD int p2_mat3_mul_vec(p2_vec3 *out, const p2_mat3 *a, const p2_vec3 *x);

/* ---- points and lines (incidence.c) -------------------------------- */

P2_API P2_NODISCARD int p2_join(p2_vec3 *l, const p2_vec3 *x, const p2_vec3 *y, double tol);
P2_API P2_NODISCARD int p2_meet(p2_vec3 *x, const p2_vec3 *l, const p2_vec3 *m, double tol);
P2_API P2_NODISCARD int p2_point_normalize(p2_vec3 *out, const p2_vec3 *x, double tol);
P2_API P2_NODISCARD int p2_line_normalize(p2_vec3 *out, const p2_vec3 *l, double tol);
P2_API P2_NODISCARD int p2_point_is_ideal(int *ideal, const p2_vec3 *x, double tol);
P2_API P2_NODISCARD int p2_line_at_infinity(p2_vec3 *l);
P2_API P2_NODISCARD int p2_incident(int *on, const p2_vec3 *x, const p2_vec3 *l, double tol);
P2_API P2_NODISCARD int p2_collinear(int *yes, const p2_vec3 *x, const p2_vec3 *y, const p2_vec3 *z, double tol);
P2_API P2_NODISCARD int p2_concurrent(int *yes, const p2_vec3 *l, const p2_vec3 *m, const p2_vec3 *n, double tol);
P2_API P2_NODISCARD int p2_point_line_distance(double *d, const p2_vec3 *x, const p2_vec3 *l, double tol);
P2_API P2_NODISCARD int p2_line_angle(double *theta, const p2_vec3 *l, const p2_vec3 *m, double tol);
P2_API P2_NODISCARD int p2_line_direction(p2_vec3 *d, const p2_vec3 *l, double tol);
P2_API P2_NODISCARD int p2_line_parallel_through(p2_vec3 *out, const p2_vec3 *l, const p2_vec3 *x, double tol);
P2_API P2_NODISCARD int p2_line_perpendicular_through(p2_vec3 *out, const p2_vec3 *l, const p2_vec3 *x, double tol);

/* ---- applying a homography (map.c) --------------------------------- */

P2_API P2_NODISCARD int p2_map_point(p2_vec3 *out, const p2_mat3 *h, const p2_vec3 *x, double tol);
P2_API P2_NODISCARD int p2_map_line(p2_vec3 *out, const p2_mat3 *h, const p2_vec3 *l, double tol);
P2_API P2_NODISCARD int p2_map_conic(p2_mat3 *out, const p2_mat3 *h, const p2_mat3 *c, double tol);
P2_API P2_NODISCARD int p2_map_dual_conic(p2_mat3 *out, const p2_mat3 *h, const p2_mat3 *cs);
P2_API P2_NODISCARD int p2_map_points(double *out, size_t *n_ideal, unsigned char *ideal, const p2_mat3 *h, size_t n, const double *xy, double tol);
P2_API P2_NODISCARD int p2_map_points_h(double *out, const p2_mat3 *h, size_t n, const double *xyw);
/* k sets of n points, set j mapped by h[j] (since 1.1) */
P2_API P2_NODISCARD int p2_map_points_stack(double *out, size_t *n_ideal, unsigned char *ideal, size_t k, const p2_mat3 *h, size_t n, const double *xy, double tol);

/* ---- the hierarchy of transformations (hierarchy.c) ---------------- */

/* The groups of HZ table 2.1, smallest first: class c is contained in every
 * class c' >= c. */
enum p2_class {
    P2_CLASS_EUCLIDEAN = 1,  /* orientation-preserving isometry, 3 dof */
    P2_CLASS_ISOMETRY = 2,   /* isometry that reverses orientation, 3 dof */
    P2_CLASS_SIMILARITY = 3, /* 4 dof */
    P2_CLASS_AFFINE = 4,     /* 6 dof */
    P2_CLASS_PROJECTIVE = 5  /* 8 dof */
};

/* Orientation of an affine map (sign of det A); undefined for P^2 maps. */
enum p2_orientation {
    P2_ORIENTATION_REVERSING = -1,
    P2_ORIENTATION_UNDEFINED = 0,
    P2_ORIENTATION_PRESERVING = 1
};

/* The invariant properties of HZ table 2.1, as bits. */
enum p2_invariant {
    P2_INV_CONCURRENCY = 0x0001,
    P2_INV_COLLINEARITY = 0x0002,
    P2_INV_ORDER_OF_CONTACT = 0x0004,   /* intersection, tangency, inflection */
    P2_INV_CROSS_RATIO = 0x0008,
    P2_INV_PARALLELISM = 0x0010,
    P2_INV_AREA_RATIO = 0x0020,
    P2_INV_PARALLEL_LENGTH_RATIO = 0x0040, /* on collinear or parallel lines */
    P2_INV_CENTROID = 0x0080,           /* linear combinations of vectors */
    P2_INV_LINE_AT_INFINITY = 0x0100,
    P2_INV_LENGTH_RATIO = 0x0200,
    P2_INV_ANGLE = 0x0400,
    P2_INV_CIRCULAR_POINTS = 0x0800,
    P2_INV_LENGTH = 0x1000,
    P2_INV_AREA = 0x2000
};

/* The parameters of A = R(theta) R(-phi) D R(phi), D = diag(lambda1,
 * lambda2) HZ (2.12), and the translation t of H_A HZ (2.11).  Frozen in 1.0;
 * the caller sets size = sizeof(p2_affine_parts). */
typedef struct p2_affine_parts {
    size_t size;
    double theta;   /* (-pi, pi] */
    double phi;     /* [0, pi) */
    double lambda1; /* lambda1 >= |lambda2| > 0 */
    double lambda2; /* its sign is the sign of det A */
    double t[2];
} p2_affine_parts;

P2_API P2_NODISCARD int p2_classify(int *cls, int *orientation, const p2_mat3 *h, double tol);
P2_API P2_NODISCARD int p2_class_dof(int *dof, int cls);
P2_API const char *p2_class_name(int cls);
P2_API P2_NODISCARD int p2_invariants_preserved(unsigned *flags, int cls);

P2_API P2_NODISCARD int p2_isometry_make(p2_mat3 *h, double theta, const double t[2], int eps);
P2_API P2_NODISCARD int p2_isometry_params(double *theta, double t[2], int *eps, const p2_mat3 *h, double tol);
P2_API P2_NODISCARD int p2_similarity_make(p2_mat3 *h, double s, double theta, const double t[2], int eps);
P2_API P2_NODISCARD int p2_similarity_params(double *s, double *theta, double t[2], int *eps, const p2_mat3 *h, double tol);
P2_API P2_NODISCARD int p2_affine_make(p2_mat3 *h, const p2_mat2 *a, const double t[2]);
P2_API P2_NODISCARD int p2_affine_params(p2_mat2 *a, double t[2], const p2_mat3 *h, double tol);
P2_API P2_NODISCARD int p2_affine_compose(p2_mat3 *h, const p2_affine_parts *parts);
P2_API P2_NODISCARD int p2_affine_decompose(p2_affine_parts *parts, const p2_mat3 *h, double tol);
P2_API P2_NODISCARD int p2_projective_make(p2_mat3 *h, const p2_mat2 *a, const double t[2], const double v[2], double v33);
P2_API P2_NODISCARD int p2_projective_blocks(p2_mat2 *a, double t[2], double v[2], double *v33, const p2_mat3 *h);
P2_API P2_NODISCARD int p2_elation_make(p2_mat3 *h, const double v[2], double v33);
P2_API P2_NODISCARD int p2_elation_params(double v[2], double *v33, const p2_mat3 *h, double tol);

/* ---- invariants and 1D geometry (invariant.c, p1.c) ---------------- */

P2_API P2_NODISCARD int p2_cross_ratio(double *cr, const p2_vec3 x[4], double tol);
P2_API P2_NODISCARD int p2_cross_ratio_lines(double *cr, const p2_vec3 l[4], double tol);
P2_API P2_NODISCARD int p2_length_ratio(double *ratio, const p2_vec3 x[4], double tol);
P2_API P2_NODISCARD int p2_area_ratio(double *ratio, const p2_vec3 x[6], double tol);
P2_API P2_NODISCARD int p2_angle(double *angle, const p2_vec3 *l, const p2_vec3 *m, double tol);

/* The fixed points of a homography of P^1. */
enum p2_p1_fixed {
    P2_P1_FIXED_REAL = 1,    /* two distinct real points */
    P2_P1_FIXED_DOUBLE = 2,  /* one real point, counted twice */
    P2_P1_FIXED_COMPLEX = 3, /* a complex conjugate pair */
    P2_P1_FIXED_ALL = 4      /* H is a multiple of I: every point */
};

P2_API P2_NODISCARD int p2_p1_cross_ratio(double *cr, const double x[8], double tol);
P2_API P2_NODISCARD int p2_p1_map(double *y, const p2_mat2 *h, size_t n, const double *x);
P2_API P2_NODISCARD int p2_p1_from_3pt(p2_mat2 *h, const double x[6], const double y[6], double tol);
P2_API P2_NODISCARD int p2_p1_fixed_points(int *kind, double f[4], const p2_mat2 *h, double tol);

/* ---- decompositions (decompose.c) ---------------------------------- */

/* H = scale * hs * ha * hp HZ (2.16) or H = scale * hp * ha * hs HZ (2.17), with
 * hs = [s R t; 0 1], R = R(theta) diag(eps, 1), s > 0; ha = [K 0; 0 1], K
 * upper-triangular, det K = 1, k11 > 0; hp = [I 0; v^T v33].  Frozen in
 * 1.0; the caller sets size = sizeof(p2_decomposition). */
typedef struct p2_decomposition {
    size_t size;
    double scale;   /* 1 for 2.16; det H / det A for 2.17 */
    p2_mat3 hs;
    p2_mat3 ha;
    p2_mat3 hp;
    double s;       /* > 0 */
    double theta;   /* (-pi, pi] */
    int eps;        /* +1, or -1 when det H / h33 < 0 HZ (2.16), det A < 0 HZ (2.17) */
    double t[2];
    p2_mat2 k;
    double v[2];
    double v33;     /* h33 for 2.16, 1 for 2.17 */
} p2_decomposition;

P2_API P2_NODISCARD int p2_decompose_sap(p2_decomposition *d, const p2_mat3 *h, double tol);
P2_API P2_NODISCARD int p2_decompose_pas(p2_decomposition *d, const p2_mat3 *h, double tol);

/* ---- conics and dual conics (conic*.c) ----------------------------- */

/* The projective class of a real conic (p2_conic_classify); the last three
 * are also the kinds of p2_conic_split. */
enum p2_conic_projective_class {
    P2_CONIC_PROJ_REAL = 1,          /* non-degenerate, with real points */
    P2_CONIC_PROJ_IMAGINARY = 2,     /* non-degenerate, no real point */
    P2_CONIC_PROJ_LINE_PAIR = 3,     /* rank 2: two real lines */
    P2_CONIC_PROJ_COMPLEX_PAIR = 4,  /* rank 2: two complex lines, one real point */
    P2_CONIC_PROJ_REPEATED_LINE = 5  /* rank 1: a line counted twice */
};

/* The affine class of a real conic, relative to the line at infinity
 * (0, 0, 1) (p2_conic_classify, p2_conic_axes). */
enum p2_conic_affine_class {
    P2_CONIC_ELLIPSE = 1,
    P2_CONIC_CIRCLE = 2,
    P2_CONIC_PARABOLA = 3,
    P2_CONIC_HYPERBOLA = 4,
    P2_CONIC_IMAGINARY = 5,               /* no real point */
    P2_CONIC_LINES_CROSSING = 6,          /* two real lines, finite meet */
    P2_CONIC_LINES_PARALLEL = 7,          /* two real finite lines, ideal meet */
    P2_CONIC_LINE_AND_INFINITY = 8,       /* a finite line and the line at infinity */
    P2_CONIC_COMPLEX_LINES_CROSSING = 9,  /* complex pair, finite real point */
    P2_CONIC_COMPLEX_LINES_PARALLEL = 10, /* complex pair, ideal real point */
    P2_CONIC_REPEATED_LINE = 11,          /* a finite line counted twice */
    P2_CONIC_REPEATED_INFINITY = 12,      /* the line at infinity counted twice */
    P2_CONIC_IMAGINARY_CIRCLE = 13        /* no real point, through I and J */
};

/* representation, evaluation, tangents and polarity (conic.c) */
P2_API P2_NODISCARD int p2_conic_from_coeffs(p2_mat3 *c, const double coef[6]);
P2_API P2_NODISCARD int p2_conic_to_coeffs(double coef[6], const p2_mat3 *c);
P2_API P2_NODISCARD int p2_conic_symmetrize(p2_mat3 *out, const p2_mat3 *a);
P2_API P2_NODISCARD int p2_conic_eval(double *value, const p2_mat3 *c, const p2_vec3 *x);
P2_API P2_NODISCARD int p2_conic_contains(int *on, const p2_mat3 *c, const p2_vec3 *x, double tol);
P2_API P2_NODISCARD int p2_conic_polar(p2_vec3 *l, const p2_mat3 *c, const p2_vec3 *x, double tol);
P2_API P2_NODISCARD int p2_conic_tangent(p2_vec3 *l, const p2_mat3 *c, const p2_vec3 *x, double tol);
P2_API P2_NODISCARD int p2_conic_pole(p2_vec3 *x, const p2_mat3 *c, const p2_vec3 *l, double tol);
/* duality (conic.c) */
P2_API P2_NODISCARD int p2_conic_dual(p2_mat3 *dual, const p2_mat3 *c);
P2_API P2_NODISCARD int p2_dual_conic_from_points(p2_mat3 *dual, const p2_vec3 *x, const p2_vec3 *y);
P2_API P2_NODISCARD int p2_dual_conic_circular_points(p2_mat3 *dual);
/* through points, fits (conic_fit.c) */
P2_API P2_NODISCARD int p2_conic_through_points(p2_mat3 *c, const p2_vec3 x[5], double tol);
P2_API P2_NODISCARD int p2_dual_conic_through_lines(p2_mat3 *dual, const p2_vec3 l[5], double tol);
P2_API P2_NODISCARD int p2_conic_fit(p2_mat3 *c, size_t n, const double *xy, double tol);
P2_API P2_NODISCARD int p2_conic_fit_ellipse(p2_mat3 *c, size_t n, const double *xy, double tol);
/* degenerate conics (conic_degenerate.c) */
P2_API P2_NODISCARD int p2_conic_from_lines(p2_mat3 *c, const p2_vec3 *l, const p2_vec3 *m);
P2_API P2_NODISCARD int p2_conic_rank(int *rank, const p2_mat3 *c, double tol);
P2_API P2_NODISCARD int p2_conic_split(int *kind, p2_vec3 *l, p2_vec3 *m, const p2_mat3 *c, double tol);
P2_API P2_NODISCARD int p2_conic_vertex(p2_vec3 *x, const p2_mat3 *c, double tol);
/* classification and metric properties (conic_classify.c) */
P2_API P2_NODISCARD int p2_conic_classify(int *projective, int *affine, const p2_mat3 *c, double tol);
P2_API P2_NODISCARD int p2_conic_center(p2_vec3 *x, const p2_mat3 *c, double tol);
P2_API P2_NODISCARD int p2_conic_axes(int *kind, double params[5], const p2_mat3 *c, double tol);
P2_API P2_NODISCARD int p2_conic_from_axes(p2_mat3 *c, int kind, const double params[5]);
/* intersections (conic_intersect.c) */
P2_API P2_NODISCARD int p2_conic_intersect_line(int *count, p2_vec3 x[2], const p2_mat3 *c, const p2_vec3 *l, double tol);
P2_API P2_NODISCARD int p2_conic_is_tangent_line(int *tangent, const p2_mat3 *c, const p2_vec3 *l, double tol);
P2_API P2_NODISCARD int p2_conic_tangents_from_point(int *count, p2_vec3 l[2], const p2_mat3 *c, const p2_vec3 *x, double tol);
P2_API P2_NODISCARD int p2_conic_intersect(int *count, p2_vec3 x[4], int mult[4], const p2_mat3 *c1, const p2_mat3 *c2, double tol);
/* conics from geometry, fits in the data's frame, distances, small tools
 * (conic_tools.c, conic_ellipse.c, conic_circle.c, conic_distance.c) */
P2_API P2_NODISCARD int p2_conic_parabola(p2_mat3 *c, const double vertex[2], const double axis[2], double focal);
P2_API P2_NODISCARD int p2_ellipse_fit(double params[5], size_t n, const double *xy, double tol);
P2_API P2_NODISCARD int p2_ellipse_fit_geometric(double params[5], double *rms, size_t n, const double *xy, double tol);
P2_API P2_NODISCARD int p2_circle_fit(double circle[3], size_t n, const double *xy, double tol);
P2_API P2_NODISCARD int p2_circle_fit_geometric(double circle[3], double *rms, size_t n, const double *xy, double tol);
P2_API P2_NODISCARD int p2_ellipse_distances(double *d, double *foot, size_t n, const double *xy, const double params[5]);
P2_API P2_NODISCARD int p2_conic_distance(double *d, double foot[2], const p2_mat3 *c, const double xy[2], double tol);
P2_API P2_NODISCARD int p2_ellipse_bbox(double box[4], const double params[5]);
P2_API P2_NODISCARD int p2_ellipse_arc_bbox(double box[4], const double params[5], double t0, double t1);
P2_API P2_NODISCARD int p2_conic_curvature(double *kappa, const p2_mat3 *c, const double xy[2], double tol);
P2_API P2_NODISCARD int p2_harmonic_conjugate(p2_vec3 *d, const p2_vec3 *a, const p2_vec3 *b, const p2_vec3 *c, double tol);
P2_API P2_NODISCARD int p2_p1_harmonic_conjugate(double d[2], const double a[2], const double b[2], const double c[2], double tol);

/* ---- conditioning and estimation (normalize.c, estimate*.c) -------- */

/*
 * What a linear estimator says about its fit: the singular values of the
 * conditioned design matrix.  The caller sets size = sizeof(p2_dlt_info).
 */
typedef struct p2_dlt_info {
    size_t size;        /* sizeof(p2_dlt_info), set by the caller */
    double sigma_min;   /* smallest singular value of the conditioned system */
    double sigma_next;  /* the second smallest: sigma_min / sigma_next says */
                        /* how well the data determine the estimate         */
    double sigma_max;   /* the largest */
    int rank;           /* singular values > tol * sigma_max: the number of  */
                        /* unknowns minus 1 for exact data, all of them with */
                        /* noise; less gives P2_EDEGENERATE                  */
} p2_dlt_info;

/* The orientation argument of p2_similarity_fit and p2_euclidean_fit is an
 * enum p2_orientation: P2_ORIENTATION_PRESERVING (a rotation),
 * P2_ORIENTATION_REVERSING (a reflection), or P2_ORIENTATION_UNDEFINED
 * (whichever fits the data better). */
P2_API P2_NODISCARD int p2_normalize_points(p2_mat3 *t, size_t n, const double *xy, const double *w);
P2_API P2_NODISCARD int p2_homography_4pt(p2_mat3 *h, const double src[8], const double dst[8], double tol);
/* k quadruples, status[j] the outcome of quadruple j (since 1.1) */
P2_API P2_NODISCARD int p2_homography_4pt_batch(p2_mat3 *h, int *status, size_t k, const double *src, const double *dst, double tol);
P2_API P2_NODISCARD int p2_homography_dlt(p2_mat3 *h, p2_dlt_info *info, size_t n, const double *src, const double *dst, const double *w, double tol);
P2_API P2_NODISCARD int p2_homography_lines(p2_mat3 *h, p2_dlt_info *info, size_t n, const double *src, const double *dst, double tol);
P2_API P2_NODISCARD int p2_homography_mixed(p2_mat3 *h, p2_dlt_info *info, size_t np, const double *src_xy, const double *dst_xy, size_t nl, const double *src_lines, const double *dst_lines, double tol);
P2_API P2_NODISCARD int p2_affine_fit(p2_mat3 *h, size_t n, const double *src, const double *dst, const double *w, double tol);
P2_API P2_NODISCARD int p2_similarity_fit(p2_mat3 *h, size_t n, const double *src, const double *dst, const double *w, int orientation, double tol);
P2_API P2_NODISCARD int p2_euclidean_fit(p2_mat3 *h, size_t n, const double *src, const double *dst, const double *w, int orientation, double tol);
P2_API P2_NODISCARD int p2_p1_homography_dlt(p2_mat2 *h, p2_dlt_info *info, size_t n, const double *src, const double *dst, const double *w, double tol);

/* ---- residuals and refinement (residual.c, refine*.c, estimate_ml.c) */

/* The error of a correspondence x <-> x' under H (p2_residuals(3)). */
enum p2_metric {
    P2_METRIC_ALGEBRAIC = 0,    /* |first two rows of x' x (H/|H|_F) x| (DLT) */
    P2_METRIC_TRANSFER = 1,     /* d(x', H x) */
    P2_METRIC_SYMMETRIC = 2,    /* sqrt(d(x, H^-1 x')^2 + d(x', H x)^2) */
    P2_METRIC_SAMPSON = 3,      /* first-order geometric error, both images */
    P2_METRIC_REPROJECTION = 4  /* sqrt(d(x, xhat)^2 + d(x', H xhat)^2) */
};

/* The cost a refinement minimises, i.e. the noise model (p2_homography_refine(3)). */
enum p2_cost {
    P2_COST_NONE = 0,      /* no refinement: the DLT alone (estimate only) */
    P2_COST_TRANSFER = 1,  /* noise in the second image only: ML exactly */
    P2_COST_SAMPSON = 2,   /* noise in both images: ML to first order */
    P2_COST_GOLD = 3       /* noise in both images: ML, corrected points too */
};

/* Why a refinement stopped (p2_refine_info.stop). */
enum p2_stop {
    P2_STOP_NONE = 0,      /* no iteration ran (P2_COST_NONE) */
    P2_STOP_FTOL = 1,      /* relative decrease of the cost below ftol */
    P2_STOP_XTOL = 2,      /* relative step below xtol */
    P2_STOP_ZERO = 3,      /* the cost is zero: exact data */
    P2_STOP_STALLED = 4,   /* no step decreases the cost in double precision */
    P2_STOP_MAXITER = 5    /* the iteration cap was reached: not converged */
};

typedef struct p2_refine_options {
    size_t size;       /* sizeof(p2_refine_options) */
    int max_iter;      /* cap on the trial steps, >= 0 (0: default 100) */
    double ftol;       /* relative decrease to stop at, >= 0 (0: default 1e-10) */
    double xtol;       /* relative step to stop at, >= 0 (0: default 1e-12) */
} p2_refine_options;

typedef struct p2_refine_info {
    size_t size;          /* sizeof(p2_refine_info), set by the caller */
    int iterations;       /* trial steps, accepted or rejected */
    int stop;             /* an enum p2_stop */
    int converged;        /* 1 unless stop is P2_STOP_MAXITER */
    double initial_rms;   /* RMS residual of the start, in the cost's metric */
    double final_rms;     /* RMS residual of the result */
} p2_refine_info;

P2_API P2_NODISCARD int p2_residuals(double *rms, double *per_point, const p2_mat3 *h, size_t n, const double *src, const double *dst, const double *src_hat, int metric);
P2_API P2_NODISCARD int p2_homography_refine_work_size(size_t *bytes, size_t n, int cost);
P2_API P2_NODISCARD int p2_homography_refine(p2_mat3 *h, double *src_hat, p2_refine_info *info, const p2_mat3 *h0, size_t n, const double *src, const double *dst, int cost, const p2_refine_options *opt, void *work, size_t work_size);
P2_API P2_NODISCARD int p2_homography_estimate(p2_mat3 *h, double *src_hat, p2_refine_info *info, size_t n, const double *src, const double *dst, int cost, const p2_refine_options *opt, double tol, void *work, size_t work_size);

/* ---- robust estimation (robust*.c) --------------------------------- */

/* The score a robust estimator minimises over the hypotheses
 * (p2_homography_robust(3)); r is a match's transfer error d(x', H x) and
 * t the threshold, and an outlier (r >= t, or x mapped behind the camera)
 * costs 1 under every score but LMEDS. */
enum p2_score {
    P2_SCORE_MSAC = 1,   /* truncated quadratic: min(r^2 / t^2, 1) (default) */
    P2_SCORE_COUNT = 2,  /* 0 for an inlier: the number of outliers (RANSAC) */
    P2_SCORE_MAGSAC = 3, /* marginalised over sigma in (0, t / 3.03]: MAGSAC++-style */
    P2_SCORE_LMEDS = 4   /* the median of r^2: no threshold needed (since 1.2) */
};

/* Why a robust estimator stopped drawing samples (p2_robust_info.stop). */
enum p2_robust_stop {
    P2_ROBUST_STOP_CONFIDENCE = 1, /* enough samples for the confidence */
    P2_ROBUST_STOP_MAXITER = 2,    /* max_iter samples drawn before that */
    P2_ROBUST_STOP_MINIMAL = 3     /* n is the minimal sample: nothing to search (since 1.2) */
};

/* P2_ROBUST_OFF in p2_robust_options.lo_iter or .refine turns that step off;
 * P2_ROBUST_IRLS in .refine is the robust final fit (since 1.2). */
enum p2_robust_flag { P2_ROBUST_OFF = -1, P2_ROBUST_IRLS = -2 };

/* Bits of p2_robust_info.flags (since 1.2). */
enum p2_robust_info_flag {
    P2_ROBUST_MINIMAL = 1  /* n is the minimal sample: the exact model through */
                           /* it, no redundancy, no evidence against outliers */
};

/* Which rule refused the matches (p2_robust_info.failure, since 1.2). */
enum p2_robust_failure {
    P2_ROBUST_FAIL_NONE = 0,
    P2_ROBUST_FAIL_COLLINEAR_SRC = 1, /* samples with 3 points collinear (2 coincident, */
                                      /* for 2-point models) in the first image */
    P2_ROBUST_FAIL_COLLINEAR_DST = 2, /* the same in the second image */
    P2_ROBUST_FAIL_FOLDED = 3,        /* models mapping a sample point behind the camera */
    P2_ROBUST_FAIL_SINGULAR = 4,      /* models all but singular */
    P2_ROBUST_FAIL_SUPPORT = 5,       /* no model supported beyond its sample */
    P2_ROBUST_FAIL_LINE = 6           /* the inliers on one line but for fewer than 2 */
};

/* 0 in any field means its default. */
typedef struct p2_robust_options {
    size_t size;            /* sizeof(p2_robust_options) */
    double confidence;      /* in (0, 1) (0: 0.999) */
    int max_iter;           /* cap on the samples drawn, >= 0 (0: 100000) */
    int min_iter;           /* samples drawn at least, 0 <= min_iter <= max_iter (0: none) */
    int scoring;            /* an enum p2_score (0: P2_SCORE_MSAC) */
    int lo_iter;            /* local-optimisation refits per new best model, */
                            /* 0..100 (0: 8; P2_ROBUST_OFF: none)            */
    int refine;             /* the final fit: P2_ROBUST_IRLS (0: the default),  */
                            /* an enum p2_cost (the ML fit to the inliers, of a */
                            /* homography), P2_ROBUST_OFF (the refit alone)    */
    const double *quality;  /* NULL, or n finite match qualities, higher     */
                            /* better: PROSAC's ordered sampling              */
    unsigned long long seed; /* the generator's seed: same seed, same result */
} p2_robust_options;

/* Filled on P2_OK, and on P2_EDEGENERATE too (then inliers is the largest
 * support found, failure says which rule refused, score and rms are NaN);
 * the 1.2 members are written when size covers them. */
typedef struct p2_robust_info {
    size_t size;        /* sizeof(p2_robust_info), set by the caller */
    int iterations;     /* samples drawn */
    int degenerate;     /* samples rejected as degenerate */
    int lo_runs;        /* local optimisations run */
    int stop;           /* an enum p2_robust_stop */
    size_t inliers;     /* the inlier count: matches with r < threshold under the result */
    double score;       /* the result's score over all n matches, an outlier counting 1 */
                        /* (LMEDS: the median r, pixels of the second image) */
    double rms;         /* RMS transfer error of the inliers, in pixels of the second image */
    double threshold;   /* the inlier threshold applied, in pixels of the second image */
    /* since 1.2 */
    int flags;          /* enum p2_robust_info_flag bits */
    int failure;        /* an enum p2_robust_failure (0 on P2_OK) */
} p2_robust_info;

P2_API P2_NODISCARD int p2_robust_work_size(size_t *bytes, size_t n, const p2_robust_options *opt);
P2_API P2_NODISCARD int p2_homography_robust(p2_mat3 *h, p2_robust_info *info, unsigned char *mask, size_t n, const double *src, const double *dst, double threshold, const p2_robust_options *opt, void *work, size_t work_size);
P2_API P2_NODISCARD int p2_affine_robust(p2_mat3 *h, p2_robust_info *info, unsigned char *mask, size_t n, const double *src, const double *dst, double threshold, const p2_robust_options *opt, void *work, size_t work_size);
P2_API P2_NODISCARD int p2_similarity_robust(p2_mat3 *h, p2_robust_info *info, unsigned char *mask, size_t n, const double *src, const double *dst, double threshold, const p2_robust_options *opt, void *work, size_t work_size);
/* ---- images: warping and rectification (warp*.c, rectify*.c) ------- */

/* The sample type of a p2_image. */
enum p2_sample {
    P2_SAMPLE_U8 = 1,   /* unsigned char, 0..255 */
    P2_SAMPLE_U16 = 2,  /* unsigned short, 0..65535 */
    P2_SAMPLE_F32 = 3,  /* float */
    P2_SAMPLE_F64 = 4,  /* double (since 1.2) */
    P2_SAMPLE_S16 = 5   /* short, -32768..32767 (since 1.2) */
};

/* A row-major image of width x height pixels of `channels` interleaved
 * samples; row y starts at (char *)data + y * stride.  Pixel (x, y) has
 * its centre at the point (x, y) (OpenCV's convention); it covers
 * [x - 1/2, x + 1/2) x [y - 1/2, y + 1/2).  Frozen in 1.1. */
typedef struct p2_image {
    size_t width;
    size_t height;
    size_t stride;   /* bytes from one row to the next, >= width * channels * sample size */
    int channels;    /* 1 to 4 */
    int type;        /* an enum p2_sample */
    void *data;
} p2_image;

enum p2_interp {
    P2_INTERP_DEFAULT = 0,  /* bilinear */
    P2_INTERP_NEAREST = 1,
    P2_INTERP_BILINEAR = 2,
    P2_INTERP_BICUBIC = 3   /* cubic convolution, a = -0.75 (OpenCV's) */
};

enum p2_border {
    P2_BORDER_CONSTANT = 0,    /* taps outside the source read fill[] */
    P2_BORDER_REPLICATE = 1,   /* taps outside the source read its nearest edge pixel */
    P2_BORDER_TRANSPARENT = 2, /* pixels whose preimage is outside are left */
    P2_BORDER_REFLECT = 3,     /* fedcba|abcdef|fedcba: mirrored, edge pixel twice (since 1.2) */
    P2_BORDER_REFLECT101 = 4,  /* fedcb|abcdef|edcba: mirrored about the edge pixel (since 1.2) */
    P2_BORDER_WRAP = 5         /* cdef|abcdef|abcd: the source repeated (since 1.2) */
};

/* p2_warp_options.flags */
#define P2_WARP_INVERSE 1u /* h maps destination to source coordinates */

/* Frozen in 1.1; the caller sets size = sizeof(p2_warp_options), and 0 in
 * a field is its default. */
typedef struct p2_warp_options {
    size_t size;
    int interpolation;  /* an enum p2_interp */
    int border;         /* an enum p2_border */
    unsigned flags;     /* P2_WARP_INVERSE */
    double fill[4];     /* the constant border, per channel, in sample units */
    size_t row_begin;   /* the destination rows [row_begin, row_end) */
    size_t row_end;     /* 0: the destination's height */
    double tol;         /* singularity tolerance of the inverse (0: P2_TOL_SINGULAR) */
} p2_warp_options;

P2_API P2_NODISCARD int p2_warp(const p2_image *dst, const p2_image *src, const p2_mat3 *h, const p2_warp_options *opt);
P2_API P2_NODISCARD int p2_warp_bounds(double box[4], const p2_mat3 *h, double width, double height);
P2_API P2_NODISCARD int p2_warp_fit(p2_mat3 *out, const p2_mat3 *h, double width, double height, double out_width, double out_height);
P2_API P2_NODISCARD int p2_rectify_corners(p2_mat3 *h, size_t size[2], const double corners[8], size_t width, size_t height, double tol);
P2_API P2_NODISCARD int p2_rectify_affine(p2_mat3 *h, const p2_vec3 *l, const double inside[2], double tol);
P2_API P2_NODISCARD int p2_rectify_metric(p2_mat3 *h, const p2_mat3 *dual, const double inside[2], double tol);
P2_API P2_NODISCARD int p2_dual_conic_from_orthogonal_lines(p2_mat3 *dual, size_t n, const double *lines, double tol);
P2_API P2_NODISCARD int p2_dual_conic_from_orthogonal_lines_affine(p2_mat3 *dual, size_t n, const double *lines, double tol);

/* ---- robust estimation, 1.2 (robust*.c) ---------------------------- */

P2_API P2_NODISCARD int p2_euclidean_robust(p2_mat3 *h, p2_robust_info *info, unsigned char *mask, size_t n, const double *src, const double *dst, double threshold, const p2_robust_options *opt, void *work, size_t work_size);
/* ---- the camera from a plane homography (camera*.c) ---------------- */

/* One motion of two views of a plane n^T X = d (d > 0, X in the first
 * camera's frame): X2 = R X1 + t, H ~ K2 (R + t n^T / d) K^-1. */
typedef struct p2_motion {
    p2_mat3 r;    /* the rotation of the second camera's frame */
    double t[3];  /* the translation over the plane's distance, t / d */
    double n[3];  /* the plane's unit normal in the first camera (0 for t = 0) */
} p2_motion;

/* p2_calib_options.flags */
enum p2_calib_flag {
    P2_CALIB_SKEW = 1,                /* estimate the skew s of K (default: s = 0) */
    P2_CALIB_FIX_PRINCIPAL_POINT = 2  /* (cx, cy) = principal_point */
};

/* 0 in a field is its default; the caller sets size = sizeof(p2_calib_options). */
typedef struct p2_calib_options {
    size_t size;
    unsigned flags;             /* enum p2_calib_flag, or-ed */
    double principal_point[2];  /* with P2_CALIB_FIX_PRINCIPAL_POINT */
    int max_iter;               /* the refinement's cap on trial steps (0: 100) */
    double ftol;                /* its relative decrease to stop at (0: 1e-10) */
    double xtol;                /* its relative step to stop at (0: 1e-12) */
    double distortion_z;        /* reject a radial term of z-score above it */
                                /* (0: 10; < 0: no test) */
} p2_calib_options;

typedef struct p2_calib_info {
    size_t size;          /* sizeof(p2_calib_info), set by the caller */
    int rank;             /* of the closed form's system (as p2_dlt_info) */
    double sigma_min;     /* its singular values: smallest, */
    double sigma_next;    /* second smallest, */
    double sigma_max;     /* largest */
    int iterations;       /* the refinement's trial steps (0 without points) */
    int stop;             /* an enum p2_stop */
    int converged;        /* 1 unless stop is P2_STOP_MAXITER */
    double initial_rms;   /* RMS reprojection error of the closed form, pixels */
    double final_rms;     /* RMS reprojection error of the result, pixels */
    double distortion_z;  /* the radial term's z-score (NaN without points) */
} p2_calib_info;

P2_API P2_NODISCARD int p2_homography_motion(p2_motion motions[4], int *count, const p2_mat3 *h, const p2_mat3 *k, const p2_mat3 *k2, double tol);
P2_API P2_NODISCARD int p2_homography_motion_select(p2_motion kept[4], int *kept_count, size_t behind[8], const p2_motion motions[4], int count, const p2_mat3 *k, const p2_mat3 *k2, size_t n, const double *src, const double *dst);
P2_API P2_NODISCARD int p2_plane_pose(p2_mat3 *r, double t[3], p2_refine_info *info, const p2_mat3 *h, const p2_mat3 *k, size_t n, const double *src, const double *dst, const p2_refine_options *opt, double tol);
P2_API P2_NODISCARD int p2_calibrate_from_homographies(p2_mat3 *kmat, p2_mat3 *rotations, p2_vec3 *translations, p2_calib_info *info, size_t k, const p2_mat3 *hs, size_t n, const double *plane, const double *image, const p2_calib_options *opt, double tol);
/* ---- images: line segments (segments*.c) ---------------------------- */

/* 0 in a field means its default; NULL options are all defaults. */
typedef struct p2_segments_options {
    size_t size;     /* sizeof(p2_segments_options) */
    double scale;    /* the image is resampled by scale in [1/256, 1] first, */
                     /* after a Gaussian of deviation 0.6 / scale (0: 0.8) */
    double log_eps;  /* a segment has -log10 NFA > log_eps: 10^-log_eps */
                     /* false detections expected in noise (0: 0, one)   */
} p2_segments_options;

/* segments: capacity rows of x1, y1, x2, y2, width, -log10 NFA */
P2_API P2_NODISCARD int p2_line_segments_work_size(size_t *bytes, size_t width, size_t height, const p2_segments_options *opt);
P2_API P2_NODISCARD int p2_line_segments(double *segments, size_t *count, size_t capacity, const p2_image *image, const p2_segments_options *opt, void *work, size_t work_size);

/* ---- vanishing points and automatic rectification (vanishing.c, --- */
/* ---- rectify_auto.c, rectify_camera.c) ----------------------------- */

/* A segment is 4 doubles x1, y1, x2, y2 (an (n, 4) float64 array); the rows
 * of p2_line_segments hold 6, whose first 4 are the segment. */

/* The vanishing points p2_vanishing_points looks for, at most. */
#define P2_VP_MAX 8

/* 0 in any field means its default. */
typedef struct p2_vp_options {
    size_t size;             /* sizeof(p2_vp_options) */
    int max_iter;            /* pair samples drawn per vanishing point, */
                             /* 0..1000000 (0: 2000)                    */
    int min_support;         /* segments a vanishing point needs, >= 2 */
                             /* (0: 5)                                 */
    double confidence;       /* in (0, 1) (0: 0.999) */
    unsigned long long seed; /* the generator's seed: same seed, same result */
} p2_vp_options;

/* What p2_rectify_auto recovered (p2_rectify_auto_info.level). */
enum p2_rectify_level {
    P2_RECTIFY_NONE = 0,    /* nothing: no two families of the plane */
    P2_RECTIFY_AFFINE = 1,  /* parallels and the families' right angle; */
                            /* the aspect ratio is not known             */
    P2_RECTIFY_METRIC = 2   /* angles and length ratios of the plane */
};

/* How the metric was found (p2_rectify_auto_info.source). */
enum p2_rectify_source {
    P2_SOURCE_NONE = 0,
    P2_SOURCE_CAMERA = 1,   /* square pixels, principal point at the centre: */
                            /* the focal length from the two families        */
    P2_SOURCE_PAIRS = 2,    /* two orthogonal pairs of families, no camera */
    P2_SOURCE_FRONTAL = 3   /* both families parallel in the photo: the plane */
                            /* faces the camera, the photo is a similarity    */
};

/* 0 in any field means its default. */
typedef struct p2_rectify_auto_options {
    size_t size;             /* sizeof(p2_rectify_auto_options) */
    double threshold;        /* segment-to-vanishing-point consistency, the */
                             /* endpoints' distance in pixels, > 0 (0: 1.5) */
    int max_vps;             /* families looked for, 2..P2_VP_MAX (0: 4) */
    int level;               /* the most wanted, an enum p2_rectify_level */
                             /* >= P2_RECTIFY_AFFINE (0: metric)          */
    double max_scale;        /* the output's longer side at most max_scale */
                             /* times the photo's, > 0 (0: 2)              */
    unsigned long long seed; /* the generator's seed */
} p2_rectify_auto_options;

typedef struct p2_rectify_auto_info {
    size_t size;        /* sizeof(p2_rectify_auto_info), set by the caller */
    int level;          /* an enum p2_rectify_level */
    int source;         /* an enum p2_rectify_source */
    p2_vec3 vp[2];      /* the two families' vanishing points, the one made */
                        /* vertical first                                  */
    size_t support[2];  /* their segments */
    p2_vec3 horizon;    /* the vanishing line of the plane, vp[0] x vp[1] */
    double focal;       /* the focal length found, pixels (0: none) */
    int families;       /* the vanishing points found in the segments */
} p2_rectify_auto_info;

/* How p2_rectify_corners_camera sized the output (its *aspect). */
enum p2_aspect {
    P2_ASPECT_GIVEN = 1,   /* width and height given */
    P2_ASPECT_MEAN = 2,    /* the mean side lengths (p2_rectify_corners) */
    P2_ASPECT_CAMERA = 3   /* the true aspect ratio, from the focal length */
};

P2_API P2_NODISCARD int p2_vanishing_point_fit(p2_vec3 *vp, p2_mat3 *cov, double *rms, size_t n, const double *segments, const double *w, double tol);
P2_API P2_NODISCARD int p2_vanishing_points(size_t *count, p2_vec3 vps[8], int *labels, size_t n, const double *segments, size_t max_vps, double threshold, const p2_vp_options *opt);
P2_API P2_NODISCARD int p2_rectify_auto(p2_mat3 *h, size_t size[2], p2_rectify_auto_info *info, int *labels, size_t n, const double *segments, const size_t image_size[2], const p2_rectify_auto_options *opt);
P2_API P2_NODISCARD int p2_rectify_corners_camera(p2_mat3 *h, size_t size[2], int *aspect, double *focal, const double corners[8], size_t width, size_t height, const size_t image_size[2], double tol);

/* ---- one policy for every face of the library, 1.2 (orient.c, ----- */
/* ---- status_rules.c) ------------------------------------------------ */

/* The natural form of an estimated homography (p2geom(3), NATURAL FORM):
 * the sign under which most of the n source points xy map in front (w > 0;
 * a tie keeps H's sign), then |h33| = 1, or |H|_F = 1 where |h33| <= tol
 * max_i (|h31 x_i| + |h32 y_i| + |h33|) (h33 = 0 for n = 0) or H / |h33|
 * overflows.  Every estimator and rectification of the library returns its
 * H in that form. */
P2_API P2_NODISCARD int p2_homography_natural(p2_mat3 *h, size_t n, const double *src, double tol);
/* What a status code of a function means: the one-sentence rule of the
 * ERRORS entry of its man page, as plain text in static storage, or NULL
 * when function is unknown or does not return code. */
P2_API const char *p2_status_rule(const char *function, int code);

/* ---- the batch map in one pass, 1.2 (map_batch.c) ------------------- */

/* What p2_map_points_flagged says of each point. */
enum {
    P2_POINT_FINITE = 0,    /* a finite image */
    P2_POINT_IDEAL = 1,     /* the image is at infinity (or beyond the doubles) */
    P2_POINT_NONFINITE = 2  /* a coordinate of the point is NaN or infinite */
};

/* p2_map_points in one pass over the points: a point with a NaN or
 * infinite coordinate is not an error but flagged P2_POINT_NONFINITE, its
 * image NaN; *n_flagged counts the points not P2_POINT_FINITE. */
P2_API P2_NODISCARD int p2_map_points_flagged(double *out, size_t *n_flagged, unsigned char *flags, const p2_mat3 *h, size_t n, const double *xy, double tol);

/* P2_CDEF_END */

#ifdef __cplusplus
}
#endif

#endif /* P2GEOM_H */
