/* Built after `meson install --destdir` with nothing but
 * `pkg-config --cflags --libs p2geom`: the installed tree is complete. */
#include <p2geom.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    p2_mat3 a = {{{1, 2, 0}, {0, 1, 0}, {0, 0, 2}}}, inv, prod, eye;
    if (p2_mat3_inverse(&inv, &a, 1e-12) != P2_OK || p2_mat3_mul(&prod, &a, &inv) != P2_OK
        || p2_mat3_identity(&eye) != P2_OK)
        return 1;
    int same = 0;
    if (p2_mat3_proportional(&same, &prod, &eye, 1e-15) != P2_OK || !same)
        return 1;
    if (strcmp(p2_version(), P2_VERSION_STRING) != 0)
        return 1;
    printf("installed p2geom %s works\n", p2_version());
    return 0;
}
