// The public header compiles as C++11 with -Wall -Wextra -Wpedantic -Werror
// and a C++ program links the library.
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
    std::printf("C++: p2geom %s, inverse ok\n", p2_version());
    return 0;
}
