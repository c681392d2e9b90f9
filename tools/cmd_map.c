/* p2geom map [--json] h11 h12 h13 h21 h22 h23 h31 h32 h33 < points */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "cli_homography.h"

/* one image: "x' y'", or "ideal dx dy" for a point at infinity */
static void print_point(const p2_vec3 *y, int ideal, int json, size_t i)
{
    double xy[2] = {y->v[0], y->v[1]};
    if (!ideal) {
        xy[0] /= y->v[2];
        xy[1] /= y->v[2];
    }
    if (json) {
        printf("%s{\"x\": ", i ? ", " : "");
        cli_json_number(xy[0]);
        printf(", \"y\": ");
        cli_json_number(xy[1]);
        printf(", \"ideal\": %s}", ideal ? "true" : "false");
    } else {
        printf("%s%.17g %.17g\n", ideal ? "ideal " : "", xy[0], xy[1]);
    }
}

int cmd_map(int argc, char **argv)
{
    int json = 0, n;
    char **operands;
    const struct cli_option opts[] = {CLI_JSON(&json)};
    const struct cli_spec spec = CLI_SPEC("map", "h11 h12 h13 h21 h22 h23 h31 h32 h33 < points",
        "Apply H, nine numbers row by row, to the points x y read from stdin, one a\n"
        "line; print x' y' each, or 'ideal dx dy' for an image at infinity (and exit 1).",
        opts, 1, -1);
    int rc = cli_parse(&spec, argc, argv, &operands, &n);
    if (rc != CLI_CONTINUE)
        return rc;
    p2_mat3 h;
    if (!cli_read_mat3(&h, n, operands, "map"))
        return CLI_USAGE;
    double *xy = NULL;
    size_t count = 0;
    int status = read_rows(&xy, &count, stdin, 2, "map", "<stdin>");
    if (status != CLI_OK)
        return status;
    int ideals = 0;
    if (json)
        printf("{\"points\": [");
    for (size_t i = 0; i < count && cli_stdout_ok(); i++) {
        p2_vec3 x = {{xy[2 * i], xy[2 * i + 1], 1.0}}, y;
        rc = p2_mat3_mul_vec(&y, &h, &x);
        if (rc != P2_OK) {
            status = cli_fail("map", rc);
            break;
        }
        /* the image is ideal when its w is zero to rounding (relative to
         * the terms it sums): print its direction, and fail at the end */
        double bound = fabs(h.m[2][0] * x.v[0]) + fabs(h.m[2][1] * x.v[1]) + fabs(h.m[2][2]);
        int ideal = !(fabs(y.v[2]) > 8.0 * DBL_EPSILON * bound);
        if (ideal) {
            fprintf(stderr, "p2geom map: point %zu maps to a point at infinity\n", i + 1);
            ideals++;
        }
        print_point(&y, ideal, json, i);
    }
    if (json && status == CLI_OK)
        printf("], \"ideal\": %d}\n", ideals);
    free(xy);
    return status == CLI_OK && ideals ? CLI_FAIL : status;
}
