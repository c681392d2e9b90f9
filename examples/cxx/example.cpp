// The C++ consumer: what the C one prints, then a refined estimate whose
// info struct is set up as the man pages show (memset, then the size):
// clean under -Wall -Wextra -Werror.
#include <p2geom.h>

#include <cstdio>
#include <cstring>

int main()
{
    const double src[] = {0, 0, 1, 0, 1, 1, 0, 1};
    const double dst[] = {10, 10, 20, 11, 21, 22, 9, 19};
    p2_mat3 h;
    p2_vec3 x = {{0.5, 0.5, 1}}, y, l;
    int rc = p2_homography_4pt(&h, src, dst, 1e-12);
    if (rc == P2_OK)
        rc = p2_map_point(&y, &h, &x, 1e-12);
    if (rc != P2_OK) {
        std::fprintf(stderr, "%s\n", p2_strerror(rc));
        return 1;
    }
    std::printf("p2geom %s\n", p2_version());
    std::printf("H(0.5, 0.5) = (%.6f, %.6f)\n", y.v[0] / y.v[2], y.v[1] / y.v[2]);
    rc = p2_join(&l, &x, &x, 1e-12);
    std::printf("join(x, x): %s\n", p2_strerror(rc));

    // the same four correspondences, refined: a zero residual
    p2_refine_info info;
    std::memset(&info, 0, sizeof info);
    info.size = sizeof info;
    p2_mat3 est;
    if (p2_homography_estimate(&est, NULL, &info, 4, src, dst, P2_COST_GOLD, NULL, 1e-12, NULL,
                               0) != P2_OK
        || !(info.final_rms < 1e-9)) {
        std::fprintf(stderr, "estimate failed\n");
        return 1;
    }
    return rc == P2_EDEGENERATE ? 0 : 1;
}
