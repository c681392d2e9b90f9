/* p2geom map h11 h12 h13 h21 h22 h23 h31 h32 h33 < points */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "cli.h"
#include "readpts.h"

int cmd_map(int argc, char **argv)
{
    p2_mat3 h;
    if (argc != 10) {
        fprintf(stderr, "usage: p2geom map h11 h12 h13 h21 h22 h23 h31 h32 h33 < points\n");
        return CLI_USAGE;
    }
    for (int k = 0; k < 9; k++)
        if (parse_number(&h.m[k / 3][k % 3], argv[k + 1]) != 0) {
            fprintf(stderr, "p2geom map: '%s' is not a finite number\n", argv[k + 1]);
            return CLI_USAGE;
        }
    double *xy = NULL;
    size_t n = 0;
    int status = read_rows(&xy, &n, stdin, 2, "map", "<stdin>");
    if (status != CLI_OK)
        return status;
    int ideal = 0;
    for (size_t i = 0; i < n; i++) {
        p2_vec3 x = {{xy[2 * i], xy[2 * i + 1], 1.0}}, y;
        int rc = p2_mat3_mul_vec(&y, &h, &x);
        if (rc != P2_OK) {
            status = cli_fail("map", rc);
            break;
        }
        /* the image is ideal when its w is zero to rounding (relative to
         * the terms it sums): print its direction, and fail at the end */
        double bound = fabs(h.m[2][0] * x.v[0]) + fabs(h.m[2][1] * x.v[1]) + fabs(h.m[2][2]);
        if (!(fabs(y.v[2]) > 8.0 * DBL_EPSILON * bound)) {
            printf("ideal %.17g %.17g\n", y.v[0], y.v[1]);
            fprintf(stderr, "p2geom map: point %zu maps to a point at infinity\n", i + 1);
            ideal = 1;
            continue;
        }
        printf("%.17g %.17g\n", y.v[0] / y.v[2], y.v[1] / y.v[2]);
    }
    free(xy);
    return status == CLI_OK && ideal ? CLI_FAIL : status;
}
