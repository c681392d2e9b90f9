/* p2geom rectify — the frontal view of a photographed rectangle from its
 * four corners (example 2.12): p2_rectify_corners, then p2_warp. */
#include <string.h>

#include "cli.h"
#include "image_cli.h"

static int usage(void)
{
    fprintf(stderr, "usage: p2geom rectify IN OUT --corners x1,y1,x2,y2,x3,y3,x4,y4 "
                    "[--size WxH] [--interp nearest|bilinear|bicubic]\n"
                    "  corners: top-left, top-right, bottom-right, bottom-left;\n"
                    "  size: of OUT, default the mean side lengths of the corners\n");
    return CLI_USAGE;
}

int cmd_rectify(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    double corners[8];
    int have_corners = 0, interp = P2_INTERP_BICUBIC;
    size_t want[2] = {0, 0};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--corners") == 0 && i + 1 < argc) {
            if (parse_list(corners, 8, argv[++i]) != 0) {
                fprintf(stderr, "p2geom rectify: --corners needs 8 numbers x1,y1,...,x4,y4\n");
                return CLI_USAGE;
            }
            have_corners = 1;
        } else if (strcmp(a, "--size") == 0 && i + 1 < argc) {
            if (parse_size(want, argv[++i]) != 0) {
                fprintf(stderr, "p2geom rectify: --size needs WxH, 1 <= W, H <= 2^30\n");
                return CLI_USAGE;
            }
        } else if (strcmp(a, "--interp") == 0 && i + 1 < argc) {
            if ((interp = parse_interp(argv[++i])) < 0)
                return usage();
        } else if (a[0] == '-' && a[1] != '\0') {
            return usage();
        } else if (!in) {
            in = a;
        } else if (!out) {
            out = a;
        } else {
            return usage();
        }
    }
    if (!in || !out || !have_corners)
        return usage();
    p2_mat3 h;
    size_t size[2];
    int rc = p2_rectify_corners(&h, size, corners, want[0], want[1], 1e-12);
    if (rc != P2_OK)
        return cli_fail("rectify", rc);
    rc = warp_file("rectify", in, out, &h, size, interp);
    if (rc == CLI_OK)
        printf("%s: %zux%zu\n", out, size[0], size[1]);
    return rc;
}
