/* cli_homography.h — what `p2geom classify` and `p2geom decompose` share:
 * reading a 3x3 matrix from the arguments or the standard input, and
 * printing a class and its invariants. */
#include <string.h>

#ifndef P2_CLI_HOMOGRAPHY_H
#define P2_CLI_HOMOGRAPHY_H

#include "cli.h"
#include "cli_args.h"
#include "readpts.h"

/* H, row by row: nine numbers from the operands or, when there are none,
 * from stdin (readpts.h's grammar).  1 on success, else 0 after a message. */
static inline int cli_read_mat3(p2_mat3 *h, int argc, char **argv, const char *cmd)
{
    double v[9];
    if (cli_read_numbers(v, 9, argc, argv, cmd) != CLI_OK)
        return 0;
    for (int k = 0; k < 9; k++)
        h->m[k / 3][k % 3] = v[k];
    return 1;
}

static inline const char *cli_orientation(int o)
{
    return o > 0 ? "preserving" : o < 0 ? "reversing" : "undefined";
}

/* class, dof, orientation and invariants of HZ table 2.1: one line each, or
 * with json an object's opening brace and its members "class", "dof",
 * "orientation" and "invariants", whose closing brace the caller writes;
 * nothing is written on failure */
static inline int cli_print_class(const p2_mat3 *h, double tol, int json)
{
    static const char *inv_names[] = {
        "concurrency", "collinearity", "order-of-contact", "cross-ratio", "parallelism",
        "area-ratio", "parallel-length-ratio", "centroid", "line-at-infinity", "length-ratio",
        "angle", "circular-points", "length", "area"};
    int cls, orient, dof;
    unsigned inv;
    int rc = p2_classify(&cls, &orient, h, tol);
    if (rc == P2_OK)
        rc = p2_class_dof(&dof, cls);
    if (rc == P2_OK)
        rc = p2_invariants_preserved(&inv, cls);
    if (rc != P2_OK)
        return rc;
    if (json)
        printf("{\"class\": \"%s\", \"dof\": %d, \"orientation\": \"%s\", \"invariants\": [",
               p2_class_name(cls), dof, cli_orientation(orient));
    else
        printf("class: %s\ndof: %d\norientation: %s\ninvariants:", p2_class_name(cls), dof,
               cli_orientation(orient));
    const char *sep = json ? "\"" : " ";
    for (unsigned b = 0; b < sizeof inv_names / sizeof inv_names[0]; b++)
        if (inv & (1u << b)) {
            printf(json ? "%s%s\"" : "%s%s", sep, inv_names[b]);
            sep = json ? ", \"" : " ";
        }
    printf(json ? "]" : "\n");
    return P2_OK;
}

#endif
