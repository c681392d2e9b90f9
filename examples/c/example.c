/* The C consumer: H from four correspondences, the image of a point, and
 * a refused call with its message.  The other examples print the same. */
#include <p2geom.h>
#include <stdio.h>

int main(void)
{
    const double src[] = {0, 0, 1, 0, 1, 1, 0, 1};
    const double dst[] = {10, 10, 20, 11, 21, 22, 9, 19};
    p2_mat3 h;
    p2_vec3 x = {{0.5, 0.5, 1}}, y, l;
    int rc = p2_homography_4pt(&h, src, dst, 1e-12);
    if (rc == P2_OK)
        rc = p2_map_point(&y, &h, &x, 1e-12);
    if (rc != P2_OK) {
        fprintf(stderr, "%s\n", p2_strerror(rc));
        return 1;
    }
    printf("p2geom %s\n", p2_version());
    printf("H(0.5, 0.5) = (%.6f, %.6f)\n", y.v[0] / y.v[2], y.v[1] / y.v[2]);
    /* the line through a point and itself: refused */
    rc = p2_join(&l, &x, &x, 1e-12);
    printf("join(x, x): %s\n", p2_strerror(rc));
    return rc == P2_EDEGENERATE ? 0 : 1;
}
