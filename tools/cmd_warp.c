/* p2geom warp — a picture resampled under a homography (p2_warp). */
#include "cli.h"
#include "cli_args.h"
#include "image_cli.h"

int cmd_warp(int argc, char **argv)
{
    const char *h_arg = NULL, *size_arg = NULL;
    int interp = IMAGE_CLI_BILINEAR, json = 0, n;
    struct image_cli_options io = IMAGE_CLI_DEFAULTS;
    char **operands;
    const struct cli_option opts[] = {
        CLI_STRING("--h", &h_arg, "h11,...,h33",
                   "H, from IN's pixel coordinates to OUT's, row by row (required)"),
        CLI_STRING("--size", &size_arg, "WxH", "the size of OUT (default IN's)"),
        CLI_CHOICE("--interp", &interp, image_cli_interp_names,
                   "the interpolation (default bilinear)"),
        IMAGE_CLI_OPTIONS(&io),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("warp", "IN OUT",
        "Resample the picture IN (PNG, JPEG, PGM or PPM) under x' = H x into OUT\n"
        "(the format by OUT's name: .png, .jpg, .jpeg, .pgm, .ppm, .pnm); a pixel of\n"
        "OUT whose preimage is behind the camera, or outside IN, shows the border.",
        opts, 2, 2);
    int status = cli_parse(&spec, argc, argv, &operands, &n);
    if (status != CLI_CONTINUE)
        return status;
    if ((status = image_cli_check(&io, "warp")) != CLI_CONTINUE)
        return status;
    p2_mat3 h;
    size_t size[2] = {0, 0};
    if (!h_arg)
        return cli_usage_error("warp", "--h is required: nine numbers h11,...,h33");
    if (parse_list(&h.m[0][0], 9, h_arg) != 0)
        return cli_usage_error("warp", "--h '%s': needs 9 numbers h11,...,h33", h_arg);
    if (size_arg && parse_size(size, size_arg) != 0)
        return cli_usage_error("warp", "--size '%s': needs WxH, 1 <= W, H <= 2^30", size_arg);
    if (size_arg && image_cli_check_size("warp", "--size", size, io.max_pixels) != 0)
        return CLI_USAGE;
    status = warp_file_io("warp", operands[0], operands[1], &h, size, image_cli_interp[interp], &io);
    if (status == CLI_OK)
        image_cli_report(operands[1], size, NULL, json);
    return status;
}
