/* p2geom classify [--tol T] [h11 h12 ... h33] */
#include "cli_homography.h"

int cmd_classify(int argc, char **argv)
{
    double tol = 1e-9;
    int i = 1, r;
    while (i < argc && (r = cli_tol(&tol, &i, argc, argv)) != 0)
        if (r < 0)
            return CLI_USAGE;
    p2_mat3 h;
    if (!cli_read_mat3(&h, argc, argv, i)) {
        fprintf(stderr, "usage: p2geom classify [--tol T] [h11 h12 h13 h21 ... h33]\n");
        return CLI_USAGE;
    }
    int rc = cli_print_class(&h, tol);
    return rc == P2_OK ? CLI_OK : cli_fail("classify", rc);
}
