/* kernel3.c — the out-of-line piece of the kernel layer (internal.h). */
#include "internal.h"

/* p2__all_finite's rule, x 0 summed, in eight independent partial sums so
 * that the check of a long array vectorises */
P2_CLONES int p2__finite_array(const double *a, size_t n)
{
    double s[8] = {0};
    size_t i = 0;
    for (; i + 8 <= n; i += 8)
        for (int l = 0; l < 8; l++)
            s[l] += a[i + l] * 0.0;
    for (; i < n; i++)
        s[0] += a[i] * 0.0;
    return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7])) == 0.0;
}
