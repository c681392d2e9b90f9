/* kernel3.c — the out-of-line pieces of the kernel layer (kernel3.h). */
#include "internal.h"

P2_CLONES int p2__finite_array(const double *a, size_t n)
{
    return p2__all_finite(a, n);
}
