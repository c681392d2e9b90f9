/* p2geom decompose [--tol T] [--order SAP|PAS] [h11 h12 ... h33] */
#include <math.h>

#include "cli_homography.h"

static void print_mat3(const char *name, const p2_mat3 *m)
{
    printf("%s:", name);
    for (int i = 0; i < 3; i++)
        printf(" %.10g %.10g %.10g%s", m->m[i][0] + 0.0, m->m[i][1] + 0.0, m->m[i][2] + 0.0,
               i < 2 ? ";" : "\n"); /* + 0.0: no "-0" */
}

int cmd_decompose(int argc, char **argv)
{
    double tol = 1e-9;
    int pas = 0, i = 1, r;
    for (;;) {
        if (i < argc && (r = cli_tol(&tol, &i, argc, argv)) != 0) {
            if (r < 0)
                return CLI_USAGE;
        } else if (i + 1 < argc && strcmp(argv[i], "--order") == 0
                   && (strcmp(argv[i + 1], "SAP") == 0 || strcmp(argv[i + 1], "PAS") == 0)) {
            pas = argv[i + 1][0] == 'P';
            i += 2;
        } else {
            break;
        }
    }
    p2_mat3 h;
    if ((i < argc && strcmp(argv[i], "--order") == 0) || !cli_read_mat3(&h, argc, argv, i)) {
        fprintf(stderr, "usage: p2geom decompose [--tol T] [--order SAP|PAS] [h11 ... h33]\n");
        return CLI_USAGE;
    }
    int rc = cli_print_class(&h, tol);
    if (rc != P2_OK)
        return cli_fail("decompose", rc);
    p2_decomposition d = {sizeof d, 0, {{{0}}}, {{{0}}}, {{{0}}}, 0, 0, 0, {0}, {{{0}}}, {0}, 0};
    rc = pas ? p2_decompose_pas(&d, &h, tol) : p2_decompose_sap(&d, &h, tol);
    if (rc != P2_OK)
        return cli_fail("decompose", rc);
    printf("order: %s\n", pas ? "PAS (H = scale HP HA HS, 2.17)" : "SAP (H = HS HA HP, 2.16)");
    printf("scale: %.10g\n", d.scale);
    print_mat3("HS", &d.hs);
    print_mat3("HA", &d.ha);
    print_mat3("HP", &d.hp);
    printf("s: %.10g\ntheta: %.10g (%.10g degrees)\neps: %d\nt: %.10g %.10g\n", d.s, d.theta,
           d.theta * 180.0 / 3.14159265358979323846, d.eps, d.t[0], d.t[1]);
    printf("K: %.10g %.10g; 0 %.10g\nv: %.10g %.10g\nv33: %.10g\n", d.k.m[0][0], d.k.m[0][1],
           d.k.m[1][1], d.v[0], d.v[1], d.v33);
    /* an affine H also has its 2.12 decomposition */
    p2_affine_parts a = {sizeof a, 0, 0, 0, 0, {0, 0}};
    if (p2_affine_decompose(&a, &h, tol) == P2_OK)
        printf("affine: theta %.10g phi %.10g lambda1 %.10g lambda2 %.10g\n", a.theta, a.phi,
               a.lambda1, a.lambda2);
    return CLI_OK;
}
