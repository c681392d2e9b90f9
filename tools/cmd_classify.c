/* p2geom classify [--tol T] [--json] [h11 h12 ... h33] */
#include "cli_homography.h"

int cmd_classify(int argc, char **argv)
{
    double tol = P2_TOL_CLASSIFY;
    int json = 0, n;
    char **operands;
    const struct cli_option opts[] = {
        CLI_NUMBER("--tol", &tol, "T", "relative tolerance (default 1e-9)"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("classify", "[h11 h12 h13 h21 h22 h23 h31 h32 h33]",
        "Print the smallest group of HZ table 2.1 that contains H (p2_classify(3)): its\n"
        "class, degrees of freedom, orientation and the invariants it preserves.\n"
        "H is nine numbers, row by row, given as arguments or on stdin.",
        opts, 0, -1);
    int rc = cli_parse(&spec, argc, argv, &operands, &n);
    if (rc != CLI_CONTINUE)
        return rc;
    p2_mat3 h;
    if (!cli_read_mat3(&h, n, operands, "classify"))
        return CLI_USAGE;
    rc = cli_print_class(&h, tol, json);
    if (rc != P2_OK)
        return rc == P2_EDEGENERATE
                   ? cli_explain("classify", "H is singular to the tolerance: no homography", rc)
                   : cli_fail_in("classify", "p2_classify", rc);
    if (json)
        printf("}\n");
    return CLI_OK;
}
