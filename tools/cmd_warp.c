/* p2geom warp — a picture resampled under a homography (p2_warp). */
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "image_cli.h"

int cmd_warp(int argc, char **argv)
{
    int json = 0, interp = 1, n;
    const char *h_arg = NULL, *size_arg = NULL;
    char **operands;
    const struct cli_option opts[] = {
        CLI_STRING("--h", &h_arg, "h11,...,h33", "H, row by row: IN's pixels to OUT's"),
        CLI_STRING("--size", &size_arg, "WxH", "the output's size (default: IN's)"),
        CLI_CHOICE("--interp", &interp, image_interp_names, "the interpolation (bilinear)"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("warp", "IN OUT",
        "Resample the picture IN under H into OUT (PNG, PGM or PPM by the name);\n"
        "pixels whose preimage is behind the camera are black, never mirrored.",
        opts, 2, 2);
    int rc = cli_parse(&spec, argc, argv, &operands, &n);
    if (rc != CLI_CONTINUE)
        return rc;
    p2_mat3 h;
    size_t size[2] = {0, 0};
    if (!h_arg)
        return cli_usage_error("warp", "--h h11,...,h33 is required");
    if (parse_list(&h.m[0][0], 9, h_arg) != 0)
        return cli_usage_error("warp", "--h needs 9 numbers h11,...,h33, got '%s'", h_arg);
    if (size_arg && parse_size(size, size_arg) != 0)
        return cli_usage_error("warp", "--size needs WxH, 1 <= W, H <= 2^30, got '%s'", size_arg);
    rc = warp_file("warp", operands[0], operands[1], &h, size, image_interp(interp));
    if (rc != CLI_OK)
        return rc;
    if (json) {
        printf("{\"output\": ");
        cli_json_string(operands[1]);
        printf(", \"H\": ");
        cli_json_mat3(&h);
        printf("}\n");
    }
    return CLI_OK;
}
