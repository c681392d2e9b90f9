/* orient.c — the sign rule's count over many points (orient.h). */
#include <string.h>

#include "orient.h"

/* p2__front_point summed over the n points xy, 4 at a time in the lanes of
 * a vector (each lane the operations of p2__front_point, so the same w) */
P2_CLONES long p2__orient_balance(const p2_mat3 *h, size_t n, const double *xy)
{
    size_t i = 0;
    long b = 0;
#if defined(__GNUC__) && !defined(P2_NO_VECTOR_EXT)
    typedef double v4 __attribute__((vector_size(32)));
    typedef long long v4l __attribute__((vector_size(32)));
    const double h0 = h->m[2][0], h1 = h->m[2][1], h2 = h->m[2][2];
    v4l acc = {0, 0, 0, 0};
    for (; i + 4 <= n; i += 4) {
        v4 a, c;
        memcpy(&a, xy + 2 * i, sizeof a);
        memcpy(&c, xy + 2 * i + 4, sizeof c);
#if defined(__clang__)
        v4 x = __builtin_shufflevector(a, c, 0, 4, 2, 6), y = __builtin_shufflevector(a, c, 1, 5, 3, 7);
#else
        const v4l ix = {0, 4, 2, 6}, iy = {1, 5, 3, 7}; /* lanes: points 0, 2, 1, 3 */
        v4 x = __builtin_shuffle(a, c, ix), y = __builtin_shuffle(a, c, iy);
#endif
        v4 w = h0 * x + h1 * y + h2;
        acc += (w < 0.0) - (w > 0.0); /* a true comparison is -1 */
    }
    b = (long)((acc[0] + acc[1]) + (acc[2] + acc[3]));
#endif
    for (; i < n; i++)
        b += p2__front_point(h, xy[2 * i], xy[2 * i + 1]);
    return b;
}
