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
#define P2_VERSION_MINOR 0
#define P2_VERSION_MICRO 0
#define P2_VERSION_STRING "1.0.0"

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
    P2_ENOMEM = -6       /* memory could not be allocated */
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

/* ---- applying a homography (map.c) --------------------------------- */

/* ---- the hierarchy of transformations (hierarchy.c) ---------------- */

/* ---- invariants and 1D geometry (invariant.c, p1.c) ---------------- */

/* ---- decompositions (decompose.c) ---------------------------------- */

/* ---- conics and dual conics (conic*.c) ----------------------------- */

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

/* Orientation of a similarity or an isometry (the sign of det of its 2x2 part). */
enum p2_orientation {
    P2_ORIENT_PRESERVE = 0, /* a rotation: det R = +1 */
    P2_ORIENT_REVERSE = 1,  /* a reflection: det R = -1 */
    P2_ORIENT_BEST = 2      /* whichever fits the data better */
};

P2_API P2_NODISCARD int p2_normalize_points(p2_mat3 *t, size_t n, const double *xy, const double *w);
P2_API P2_NODISCARD int p2_homography_4pt(p2_mat3 *h, const double *src, const double *dst, double tol);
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

/* P2_CDEF_END */

#ifdef __cplusplus
}
#endif

#endif /* P2GEOM_H */
