/* p2geom rectify — the frontal view of a photographed rectangle from its
 * four corners (example 2.12): p2_rectify_corners, then p2_warp. */
#include "cli.h"
#include "cli_args.h"
#include "image_cli.h"

int cmd_rectify(int argc, char **argv)
{
    const char *corners_arg = NULL, *size_arg = NULL;
    int interp = IMAGE_CLI_BICUBIC, json = 0, n;
    struct image_cli_options io = IMAGE_CLI_DEFAULTS;
    char **operands;
    const struct cli_option opts[] = {
        CLI_STRING("--corners", &corners_arg, "x1,y1,...,x4,y4",
                   "the imaged corners: top-left, top-right, bottom-right, bottom-left (required)"),
        CLI_STRING("--size", &size_arg, "WxH",
                   "the size of OUT (default the mean side lengths of the corners)"),
        CLI_CHOICE("--interp", &interp, image_cli_interp_names,
                   "the interpolation (default bicubic)"),
        IMAGE_CLI_OPTIONS(&io),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("rectify", "IN OUT",
        "The frontal view of a rectangle photographed in IN, from its four imaged\n"
        "corners, written to OUT (PNG, JPEG, PGM or PPM, by OUT's name); prints OUT's\n"
        "size, and with --json the rectifying H too.",
        opts, 2, 2);
    int status = cli_parse(&spec, argc, argv, &operands, &n);
    if (status != CLI_CONTINUE || (status = image_cli_check(&io, "rectify")) != CLI_CONTINUE)
        return status;
    double corners[8];
    size_t want[2] = {0, 0}, size[2];
    if (!corners_arg)
        return cli_usage_error("rectify", "--corners is required: 8 numbers x1,y1,...,x4,y4");
    if (parse_list(corners, 8, corners_arg) != 0)
        return cli_usage_error("rectify", "--corners '%s': needs 8 numbers x1,y1,...,x4,y4",
                               corners_arg);
    if (size_arg && parse_size(want, size_arg) != 0)
        return cli_usage_error("rectify", "--size '%s': needs WxH, 1 <= W, H <= 2^30",
                               size_arg);
    p2_mat3 h;
    int rc = p2_rectify_corners(&h, size, corners, want[0], want[1], 1e-12);
    if (rc != P2_OK)
        return cli_explain("rectify",
                          "--corners: not the corners of a convex quadrilateral, in order", rc);
    status = warp_file_io("rectify", operands[0], operands[1], &h, size,
                          image_cli_interp[interp], &io);
    if (status == CLI_OK)
        image_cli_report(operands[1], size, &h, json);
    return status;
}
