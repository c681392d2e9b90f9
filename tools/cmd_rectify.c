/* p2geom rectify — the frontal view of a photographed rectangle from its
 * four corners (example 2.12): p2_rectify_corners, then p2_warp. */
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "image_cli.h"

int cmd_rectify(int argc, char **argv)
{
    int json = 0, interp = 2, n;
    const char *corners_arg = NULL, *size_arg = NULL;
    char **operands;
    const struct cli_option opts[] = {
        CLI_STRING("--corners", &corners_arg, "x1,y1,...,x4,y4",
                   "the imaged corners: top-left, top-right, bottom-right, bottom-left"),
        CLI_STRING("--size", &size_arg, "WxH", "the output's size (default: the mean sides)"),
        CLI_CHOICE("--interp", &interp, image_interp_names, "the interpolation (bicubic)"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("rectify", "IN OUT",
        "Rectify the photograph IN of a rectangle from its four imaged corners into\n"
        "OUT (PNG, PGM or PPM by the name), and print OUT's size.",
        opts, 2, 2);
    int rc = cli_parse(&spec, argc, argv, &operands, &n);
    if (rc != CLI_CONTINUE)
        return rc;
    double corners[8];
    size_t want[2] = {0, 0}, size[2];
    if (!corners_arg)
        return cli_usage_error("rectify", "--corners x1,y1,...,x4,y4 is required");
    if (parse_list(corners, 8, corners_arg) != 0)
        return cli_usage_error("rectify", "--corners needs 8 numbers x1,y1,...,x4,y4, got '%s'",
                               corners_arg);
    if (size_arg && parse_size(want, size_arg) != 0)
        return cli_usage_error("rectify", "--size needs WxH, 1 <= W, H <= 2^30, got '%s'",
                               size_arg);
    p2_mat3 h;
    rc = p2_rectify_corners(&h, size, corners, want[0], want[1], 1e-12);
    if (rc != P2_OK)
        return cli_fail("rectify", rc);
    rc = warp_file("rectify", operands[0], operands[1], &h, size, image_interp(interp));
    if (rc != CLI_OK)
        return rc;
    if (json) {
        printf("{\"output\": ");
        cli_json_string(operands[1]);
        printf(", \"width\": %zu, \"height\": %zu, \"H\": ", size[0], size[1]);
        cli_json_mat3(&h);
        printf("}\n");
    } else {
        printf("%s: %zux%zu\n", operands[1], size[0], size[1]);
    }
    return CLI_OK;
}
