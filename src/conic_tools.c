/*
 * conic_tools.c — small constructions and measures around conics: the
 * parabola from its vertex, axis and focal length.
 */
#include <string.h>

#include "conic_frame.h"

/*
 * The parabola of vertex v, axis direction d (towards the focus) and focal
 * length f: with the unit axis d and its normal n = (-d1, d0),
 *     (n.(x - v))^2 = 4 f d.(x - v),
 * i.e. A = n n^T, b = k n - 2 f d, c = k^2 + 4 f (d.v), k = -n.v.
 */
P2_API int p2_conic_parabola(p2_mat3 *c, const double vertex[2], const double axis[2],
                             double focal)
{
    P2_REQUIRE(c && vertex && axis);
    P2_REQUIRE_FINITE(vertex, 2);
    P2_REQUIRE_FINITE(axis, 2);
    P2_REQUIRE_FINITE(&focal, 1);
    P2_REQUIRE(focal > 0);
    double h = hypot(axis[0], axis[1]);
    if (h == 0.0)
        return P2_EDEGENERATE;
    const double d[2] = {axis[0] / h, axis[1] / h}, n[2] = {-d[1], d[0]};
    const double k = -(n[0] * vertex[0] + n[1] * vertex[1]);
    const double dv = d[0] * vertex[0] + d[1] * vertex[1];
    const double b0 = k * n[0] - 2.0 * focal * d[0], b1 = k * n[1] - 2.0 * focal * d[1];
    p2_mat3 m = {{{n[0] * n[0], n[0] * n[1], b0},
                  {n[0] * n[1], n[1] * n[1], b1},
                  {b0, b1, k * k + 4.0 * focal * dv}}};
    if (!p2__all_finite(&m.m[0][0], 9))
        return P2_ERANGE;
    *c = m;
    return P2_OK;
}
