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
