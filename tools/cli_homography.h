/* cli_homography.h — what `p2geom classify` and `p2geom decompose` share:
 * reading a 3x3 matrix from the arguments or the standard input, and
 * printing a class and its invariants. */
#ifndef P2_CLI_HOMOGRAPHY_H
#define P2_CLI_HOMOGRAPHY_H

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* One number; NaN and infinities are read as such (the library refuses
 * them with its own message). */
static inline int cli_number(double *x, const char *s)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE)
        return 0;
    *x = v;
    return 1;
}

/* Nine numbers, row by row: from argv[first..argc-1] when there are any,
 * else from stdin (separated by white space or commas). */
static inline int cli_read_mat3(p2_mat3 *h, int argc, char **argv, int first)
{
    double v[9];
    int n = 0;
    if (first < argc) {
        for (int i = first; i < argc; i++) {
            if (n == 9 || !cli_number(&v[n], argv[i])) {
                fprintf(stderr, "p2geom: expected nine numbers, got '%s'\n", argv[i]);
                return 0;
            }
            n++;
        }
    } else {
        char tok[128];
        int len = 0, c;
        do {
            c = getchar();
            if (c == EOF || c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                if (len == 0)
                    continue;
                tok[len] = '\0';
                len = 0;
                if (n == 9 || !cli_number(&v[n], tok)) {
                    fprintf(stderr, "p2geom: expected nine numbers, got '%s'\n", tok);
                    return 0;
                }
                n++;
            } else if (len < (int)sizeof tok - 1) {
                tok[len++] = (char)c;
            } else {
                fprintf(stderr, "p2geom: a number is too long\n");
                return 0;
            }
        } while (c != EOF);
    }
    if (n != 9) {
        fprintf(stderr, "p2geom: expected nine numbers, got %d\n", n);
        return 0;
    }
    for (int k = 0; k < 9; k++)
        h->m[k / 3][k % 3] = v[k];
    return 1;
}

/* "--tol T" */
static inline int cli_tol(double *tol, int *i, int argc, char **argv)
{
    if (strcmp(argv[*i], "--tol") != 0)
        return 0;
    if (*i + 1 >= argc || !cli_number(tol, argv[*i + 1])) {
        fprintf(stderr, "p2geom: --tol needs a number\n");
        return -1;
    }
    *i += 2;
    return 1;
}

static inline const char *cli_orientation(int o)
{
    return o > 0 ? "preserving" : o < 0 ? "reversing" : "undefined";
}

/* class, dof, orientation and invariants of table 2.1 */
static inline int cli_print_class(const p2_mat3 *h, double tol)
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
    printf("class: %s\ndof: %d\norientation: %s\ninvariants:", p2_class_name(cls), dof,
           cli_orientation(orient));
    for (unsigned b = 0; b < sizeof inv_names / sizeof inv_names[0]; b++)
        if (inv & (1u << b))
            printf(" %s", inv_names[b]);
    printf("\n");
    return P2_OK;
}

#endif
