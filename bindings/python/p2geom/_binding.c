/*
 * _binding.c — C helpers compiled into the Python extension only (not the
 * library, not its ABI): one crossing into C where the wrappers would
 * otherwise make several, since a call through cffi costs more than the
 * work of the small functions.  Declarations in _binding.h (the cdef).
 * The stack loops of the functions of fixed-size arguments are not here:
 * p2geom_build.py generates them from the header's prototypes.
 */
#include <math.h>
#include <time.h>
#include "p2geom.h"

/*
 * The natural form of an estimated H as README "Semantics" states it, the
 * normalisation the estimators' Python wrappers apply (natural() of
 * _core.py); p2_homography_natural is the library's, whose rule for n = 0
 * (h33 negligible only when 0) is not yet this one: with the images' third
 * coordinates w_i = h31 x_i + h32 y_i + h33 of the n source points,
 *     sigma = -1 when more w_i are < 0 than > 0, else +1 (a tie, and
 *             n = 0, keep the sign of H as the library oriented it:
 *             orient.h, whose rule for points is this one),
 *     H <- sigma H / |h33|       when |h33| > tol max|h_ij| and H/|h33|
 *                                is finite,
 *     H <- sigma H / |H|_F       otherwise (h33 negligible or 0).
 * The orientation is the one under which the inputs' images have w > 0;
 * for line correspondences (n = 0 here) the library's, under which
 * H^-T l is a positive multiple of l'.
 */
int p2py_natural(p2_mat3 *h, size_t n, const double *src, double tol)
{
    double *a = &h->m[0][0], m = 0.0;
    for (int i = 0; i < 9; i++)
        m = fabs(a[i]) > m ? fabs(a[i]) : m;
    if (!(m > 0.0) || !isfinite(m))
        return P2_EDEGENERATE;
    int e;
    (void)frexp(m, &e);
    double u[9]; /* H 2^-e, exact: the votes neither overflow nor underflow */
    for (int i = 0; i < 9; i++)
        u[i] = ldexp(a[i], -e);
    long votes = 0;
    for (size_t i = 0; i < n; i++) {
        double w = u[6] * src[2 * i] + u[7] * src[2 * i + 1] + u[8];
        votes += (w > 0.0) - (w < 0.0);
    }
    double sigma = votes < 0 ? -1.0 : 1.0;
    double h33 = fabs(a[8]), k = 0.0;
    if (h33 > tol * m) {
        k = sigma / h33;
        for (int i = 0; i < 9; i++)
            if (!isfinite(a[i] * k))
                k = 0.0;
    }
    if (k == 0.0) { /* |H|_F of H 2^-e, then the exponent back */
        double s = 0.0;
        for (int i = 0; i < 9; i++)
            s += u[i] * u[i];
        for (int i = 0; i < 9; i++)
            a[i] = sigma * u[i] / sqrt(s);
        return P2_OK;
    }
    for (int i = 0; i < 9; i++)
        a[i] *= k;
    return P2_OK;
}

/* the k 4-point solves (p2_homography_4pt_batch), each in its natural form */
int p2py_homography_4pt_natural(p2_mat3 *h, int *status, size_t k, const double *src,
                                const double *dst, double tol)
{
    int rc = p2_homography_4pt_batch(h, status, k, src, dst, tol);
    if (rc != P2_OK)
        return rc;
    for (size_t j = 0; j < k; j++)
        if (status[j] == P2_OK)
            status[j] = p2_homography_natural(h + j, 4, src + 8 * j, tol);
    return P2_OK;
}

/* one 4-point solve in its natural form, h written only on success */
int p2py_homography_4pt_one(p2_mat3 *h, const double *src, const double *dst, double tol)
{
    p2_mat3 r;
    int rc = p2_homography_4pt(&r, src, dst, tol);
    if (rc == P2_OK && (rc = p2_homography_natural(&r, 4, src, tol)) == P2_OK)
        *h = r;
    return rc;
}

/* k sets of n points by one H (sh = 0) or by k of them (sh = 1): the number
 * of ideal images, or a negative status; no size_t to allocate in Python */
long p2py_map_points(double *out, unsigned char *ideal, size_t k, const p2_mat3 *h, size_t sh,
                     size_t n, const double *xy, double tol)
{
    size_t count = 0;
    int rc = sh == 0 && (n == 0 || k <= (size_t)-1 / n)
           ? p2_map_points(out, &count, ideal, h, n * k, xy, tol)
           : p2_map_points_stack(out, &count, ideal, k, h, n, xy, tol);
    return rc == P2_OK ? (long)count : rc;
}

/*
 * The gate of the GIL test (tests/test_concurrency.py): called through
 * cffi like every long call of the binding, it sets *entered, then waits
 * in C until another thread sets *open, or until timeout_s seconds pass (a
 * guard against a hang, not a measurement).  1 when it was opened: the
 * other thread ran Python while this one was inside C, which it could not
 * do if the call held the GIL; 0 on the timeout.
 */
int p2py_gate(volatile int *entered, volatile int *open, double timeout_s)
{
    time_t start = time(NULL);
    *entered = 1;
    for (unsigned long spin = 0; !*open; spin++)
        if (spin % 4096 == 0 && difftime(time(NULL), start) > timeout_s)
            return 0;
    return 1;
}
