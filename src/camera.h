/*
 * camera.h — the camera behind a plane homography (camera_*.c), in the
 * estimation layer (it solves through the DLT driver and the one LM
 * iteration).  Private.
 *
 * The pinhole model without lens distortion (HZ §6.1): a point X of the
 * camera's frame is seen at x ~ K X, K = [fx s cx; 0 fy cy; 0 0 1].  The
 * plane Z = 0 of a target's frame is seen through H ~ K [r1 r2 t]
 * (HZ §8.8.1); two views of a plane n^T X = d through
 * H ~ K2 (R + t n^T / d) K^-1 (HZ (13.2), whose plane is written
 * n^T X + d = 0: hence its minus sign).
 */
#ifndef P2_CAMERA_H
#define P2_CAMERA_H

#include <stddef.h>

#include "internal.h"
#include "condition.h"
#include "lm.h"

/* K checked: finite (P2_ENONFINITE), upper triangular with k33 != 0 and,
 * divided by k33, fx > 0 and fy > 0 (else P2_EINVAL); kn = K / k33. */
int p2__k_check(p2_mat3 *kn, const p2_mat3 *k);

/* K^-1 of a checked K (k33 = 1), by back substitution */
void p2__k_inverse(p2_mat3 *ki, const p2_mat3 *kn);

/* out = a b and a x for 3x3 row-major arrays */
void p2__mul33(p2_mat3 *out, const p2_mat3 *a, const p2_mat3 *b);

/* R <- exp([w]x) R (Rodrigues' formula) */
void p2__rotate_left(p2_mat3 *r, const double w[3]);

/*
 * The pose of the plane Z = 0 from M = K^-1 H (any scale and sign): with
 * [m1 m2] = U S V^T, [r1 r2] = U V^T (the nearest pair of orthonormal
 * columns, the polar factor), r3 = r1 x r2, t = m3 (s1 + s2) / (s1^2 + s2^2)
 * (the scale of least squares), the sign that puts the plane in front:
 * most of the n plane points (X, Y) at positive depth, or (n = 0) t3 >= 0.
 * P2_EDEGENERATE when s2 <= tol s1 (the plane seen edge on), P2_ERANGE when
 * t is beyond the range of a double.
 */
int p2__pose_from_m(p2_mat3 *r, double t[3], const p2_mat3 *m, size_t n, const double *plane_xy,
                    double tol);

/* The intrinsics as parameters: fx, fy, cx, cy, skew, and k1 (the radial
 * term of the distortion test, x_d = x (1 + k1 r^2) in the normalised
 * image). */
enum { P2__K_FX, P2__K_FY, P2__K_CX, P2__K_CY, P2__K_S, P2__K_K1, P2__K_ALL };

/* The normal equations of one view (the least squares of its reprojection
 * errors) in the pose (w, t) (6) and the nk intrinsics listed by kidx:
 *   vv = Jp^T Jp (6 x 6), wk = Jk^T Jp (nk x 6), uu = Jk^T Jk (nk x nk),
 *   gp = Jp^T e, gk = Jk^T e, cost = e^T e. */
typedef struct p2__view_sums {
    double cost, vv[36], gp[6], wk[36], uu[36], gk[6];
} p2__view_sums;

/* The sums of one view at (K, R, t) for its n points (plane_xy, image_xy),
 * in the conditioned image frame tc (K the conditioned Tc K, the image
 * points conditioned as they are read); 0 when a point is at depth <= 0
 * (outside the model's domain).  nk = 0 for the pose alone (wk, uu, gk
 * then untouched). */
int p2__view_sums_at(p2__view_sums *s, const p2_mat3 *k, const p2_mat3 *r, const double t[3],
                     size_t n, const double *plane_xy, const double *image_xy,
                     const p2__sim2 *tc, const int *kidx, int nk);

/* The options of the refinements (p2_refine_options, 0: defaults) */
int p2__refine_control(p2__lm_control *c, const p2_refine_options *opt);

#endif /* P2_CAMERA_H */
