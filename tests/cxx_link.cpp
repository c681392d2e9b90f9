// The public header compiles as C++11 with -Wall -Wextra -Wpedantic -Werror
// and a C++ program links the library; the sized structs are set up as the
// man pages show, without a warning.
#include <p2geom.h>

#include <cstdio>
#include <cstring>

int main()
{
    p2_mat3 h = {{{2, 0, 1}, {0, 3, 0}, {0, 0, 1}}};
    p2_mat3 inv;
    if (p2_mat3_inverse(&inv, &h, 1e-12) != P2_OK)
        return 1;
    if (inv.m[0][0] != 0.5 || inv.m[0][2] != -0.5)
        return 1;
    if (std::strcmp(p2_version(), P2_VERSION_STRING) != 0)
        return 1;
    // exact correspondences of h: the refined estimate has a zero residual
    const double src[] = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.25};
    double dst[10];
    for (int i = 0; i < 5; i++) {
        dst[2 * i] = 2 * src[2 * i] + 1;
        dst[2 * i + 1] = 3 * src[2 * i + 1];
    }
    p2_mat3 est;
    p2_refine_info info;
    std::memset(&info, 0, sizeof info); // the man pages' form
    info.size = sizeof info;
    if (p2_homography_estimate(&est, NULL, &info, 5, src, dst, P2_COST_GOLD, NULL, 1e-12, NULL,
                               0) != P2_OK
        || !(info.final_rms < 1e-9))
        return 1;
    std::printf("C++: p2geom %s, inverse and estimate ok\n", p2_version());
    return 0;
}
