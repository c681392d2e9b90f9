/* p2geom warp — a picture resampled under a homography (p2_warp). */
#include <string.h>

#include "cli.h"
#include "image_cli.h"

static int usage(void)
{
    fprintf(stderr, "usage: p2geom warp IN OUT --h h11,h12,h13,h21,h22,h23,h31,h32,h33 "
                    "[--size WxH] [--interp nearest|bilinear|bicubic]\n"
                    "  h maps IN's pixel coordinates to OUT's; size: of OUT, default IN's\n");
    return CLI_USAGE;
}

int cmd_warp(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    p2_mat3 h;
    int have_h = 0, interp = P2_INTERP_BILINEAR;
    size_t size[2] = {0, 0};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--h") == 0 && i + 1 < argc) {
            if (parse_list(&h.m[0][0], 9, argv[++i]) != 0) {
                fprintf(stderr, "p2geom warp: --h needs 9 numbers h11,...,h33\n");
                return CLI_USAGE;
            }
            have_h = 1;
        } else if (strcmp(a, "--size") == 0 && i + 1 < argc) {
            if (parse_size(size, argv[++i]) != 0) {
                fprintf(stderr, "p2geom warp: --size needs WxH, 1 <= W, H <= 2^30\n");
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
    if (!in || !out || !have_h)
        return usage();
    return warp_file("warp", in, out, &h, size, interp);
}
