/* orient.c — the sign rule's count over many points (orient.h). */
#include <string.h>

#include "orient.h"

/* p2__front_point summed over the n points xy, 4 at a time in the lanes of
 * a vector (each lane the operations of p2__front_point, so the same w) */
P2_CLONES long p2__orient_balance(const p2_mat3 *h, size_t n, const double *xy)
{
    size_t i = 0;
    long b = 0;
    const double h0 = h->m[2][0], h1 = h->m[2][1], h2 = h->m[2][2];
    p2_v4l acc = {0, 0, 0, 0};
    for (; i + 4 <= n; i += 4) {
        p2_v4d a, c;
        memcpy(&a, xy + 2 * i, sizeof a);
        memcpy(&c, xy + 2 * i + 4, sizeof c);
        /* lanes: points 0, 2, 1, 3 */
        p2_v4d x = P2_SHUFFLE4(a, c, 0, 4, 2, 6), y = P2_SHUFFLE4(a, c, 1, 5, 3, 7);
        p2_v4d w = h0 * x + h1 * y + h2;
        acc += (w < 0.0) - (w > 0.0); /* a true comparison is -1 */
    }
    b = (long)((acc[0] + acc[1]) + (acc[2] + acc[3]));
    for (; i < n; i++)
        b += p2__front_point(h, xy[2 * i], xy[2 * i + 1]);
    return b;
}
