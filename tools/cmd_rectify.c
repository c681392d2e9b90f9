/* p2geom rectify — the frontal view of a photographed rectangle from its
 * four corners (HZ example 2.12), with the true aspect ratio from the photo's
 * size (p2_rectify_corners_camera) or the mean sides (p2_rectify_corners);
 * or of a photographed plane from its line segments, with no corners
 * (--auto: p2_line_segments, p2_rectify_auto); then p2_warp. */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "image_cli.h"
#include "image_io.h"
#include "photo_segments.h"

static const char *const aspect_names[] = {"camera", "mean", NULL};
enum { ASPECT_CAMERA, ASPECT_MEAN };
static const char *const level_names[] = {"none", "affine", "metric"};
static const char *const source_names[] = {"none", "camera", "pairs", "frontal"};

/* out = S h, S the scale about the pixel edges that fits a w x h output
 * into want (x -> s (x + 1/2) - 1/2), centred */
static void fit_size(p2_mat3 *h, size_t size[2], const size_t want[2])
{
    double sx = (double)want[0] / (double)size[0], sy = (double)want[1] / (double)size[1];
    double s = sx < sy ? sx : sy;
    double tx = 0.5 * ((double)want[0] - s * (double)size[0]) + 0.5 * s - 0.5;
    double ty = 0.5 * ((double)want[1] - s * (double)size[1]) + 0.5 * s - 0.5;
    for (int j = 0; j < 3; j++) {
        h->m[0][j] = s * h->m[0][j] + tx * h->m[2][j];
        h->m[1][j] = s * h->m[1][j] + ty * h->m[2][j];
    }
    size[0] = want[0];
    size[1] = want[1];
}

/* the automatic rectification of the picture in path: H, the size, info */
static int auto_h(p2_mat3 *h, size_t size[2], p2_rectify_auto_info *info, const p2_image *im)
{
    double *seg = NULL;
    size_t n = 0;
    int status = photo_segments(&seg, &n, "rectify", im);
    if (status != CLI_OK)
        return status;
    const size_t isz[2] = {im->width, im->height};
    memset(info, 0, sizeof *info);
    info->size = sizeof *info;
    int rc = p2_rectify_auto(h, size, info, NULL, n, seg, isz, NULL);
    free(seg);
    if (rc == P2_EDEGENERATE) {
        fprintf(stderr, "p2geom rectify: --auto: %zu segments, no two families of parallel "
                "lines of one plane: nothing to rectify\n", n);
        return CLI_FAIL;
    }
    return rc == P2_OK ? CLI_OK : cli_fail("rectify", rc);
}

static void report_auto(const char *out, const size_t size[2], const p2_mat3 *h,
                        const p2_rectify_auto_info *info, int json)
{
    if (!json) {
        image_cli_report(out, size, NULL, 0);
        printf("level: %s (%s", level_names[info->level], source_names[info->source]);
        if (info->focal > 0)
            printf(", focal %.6g px", info->focal);
        printf("), families of %zu and %zu segments\n", info->support[0], info->support[1]);
        return;
    }
    printf("{\"output\": ");
    cli_json_string(out);
    printf(", \"width\": %zu, \"height\": %zu, \"h\": ", size[0], size[1]);
    cli_json_mat3(h);
    printf(", \"level\": \"%s\", \"source\": \"%s\", \"focal\": ", level_names[info->level],
           source_names[info->source]);
    cli_json_number(info->focal);
    printf(", \"vanishing_points\": [");
    cli_json_vec(info->vp[0].v, 3);
    printf(", ");
    cli_json_vec(info->vp[1].v, 3);
    printf("], \"support\": [%zu, %zu]}\n", info->support[0], info->support[1]);
}

int cmd_rectify(int argc, char **argv)
{
    const char *corners_arg = NULL, *size_arg = NULL;
    int interp = IMAGE_CLI_BILINEAR, json = 0, automatic = 0, aspect = ASPECT_CAMERA, n;
    struct image_cli_options io = IMAGE_CLI_DEFAULTS;
    char **operands;
    const struct cli_option opts[] = {
        CLI_STRING("--corners", &corners_arg, "x1,y1,...,x4,y4",
                   "the imaged corners: top-left, top-right, bottom-right, bottom-left"),
        CLI_FLAG("--auto", &automatic,
                 "no corners: the plane's two families of parallel lines, from its segments"),
        CLI_CHOICE("--aspect", &aspect, aspect_names,
                   "with --corners: the true aspect ratio from IN's size (camera, the "
                   "default) or the mean side lengths (mean)"),
        CLI_STRING("--size", &size_arg, "WxH",
                   "the size of OUT (default from the corners, or the plane's region)"),
        CLI_CHOICE("--interp", &interp, image_cli_interp_names,
                   "the interpolation (default bilinear, as in warp)"),
        IMAGE_CLI_OPTIONS(&io),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("rectify", "IN OUT",
        "The frontal view of a rectangle photographed in IN, from its four imaged\n"
        "corners, or with --auto of the plane IN shows, from its line segments,\n"
        "written to OUT (PNG, JPEG, PGM or PPM, by OUT's name); prints OUT's size\n"
        "(and with --auto what was recovered: metric or affine), with --json the\n"
        "rectifying H too.",
        opts, 2, 2);
    int status = cli_parse(&spec, argc, argv, &operands, &n);
    if (status != CLI_CONTINUE || (status = image_cli_check(&io, "rectify")) != CLI_CONTINUE)
        return status;
    double corners[8];
    size_t want[2] = {0, 0}, size[2];
    if (automatic && corners_arg)
        return cli_usage_error("rectify", "--auto and --corners exclude each other");
    if (!corners_arg && !automatic)
        return cli_usage_error("rectify", "--corners is required: 8 numbers x1,y1,...,x4,y4 "
                                          "(or --auto)");
    if (corners_arg && parse_list(corners, 8, corners_arg) != 0)
        return cli_usage_error("rectify", "--corners '%s': needs 8 numbers x1,y1,...,x4,y4",
                               corners_arg);
    if (size_arg && parse_size(want, size_arg) != 0)
        return cli_usage_error("rectify", "--size '%s': needs WxH, 1 <= W, H <= 2^30",
                               size_arg);
    /* the photo's size (and with --auto its pixels) first */
    p2_image photo;
    status = image_read_max(&photo, operands[0], io.max_pixels);
    if (status != 0)
        return status;
    p2_mat3 h;
    p2_rectify_auto_info info;
    int rc = P2_OK, how = 0;
    double focal = 0.0;
    if (automatic) {
        status = auto_h(&h, size, &info, &photo);
        if (status == CLI_OK && size_arg)
            fit_size(&h, size, want);
    } else if (aspect == ASPECT_CAMERA) {
        const size_t isz[2] = {photo.width, photo.height};
        rc = p2_rectify_corners_camera(&h, size, &how, &focal, corners, want[0], want[1], isz,
                                       P2_TOL_DEFAULT);
    } else {
        rc = p2_rectify_corners(&h, size, corners, want[0], want[1], P2_TOL_DEFAULT);
    }
    free(photo.data);
    if (rc != P2_OK)
        return cli_explain("rectify",
                          "--corners: not the corners of a convex quadrilateral, in order", rc);
    if (status != CLI_OK)
        return status;
    status = warp_file_io("rectify", operands[0], operands[1], &h, size,
                          image_cli_interp[interp], &io);
    if (status != CLI_OK)
        return status;
    if (automatic)
        report_auto(operands[1], size, &h, &info, json);
    else
        image_cli_report(operands[1], size, &h, json);
    if (!automatic && aspect == ASPECT_CAMERA && !json) {
        printf("aspect: %s", how == P2_ASPECT_CAMERA ? "camera" : how == P2_ASPECT_MEAN
                             ? "mean (the focal length is not recoverable from these corners)"
                             : "given");
        if (focal > 0)
            printf(" (focal %.6g px)", focal);
        printf("\n");
    }
    return status;
}
