/* p2geom decompose [--tol T] [--order SAP|PAS] [--json] [h11 h12 ... h33] */
#include <math.h>

#include "cli_homography.h"

static void print_mat3(const char *name, const p2_mat3 *m)
{
    printf("%s:", name);
    for (int i = 0; i < 3; i++)
        printf(" %.10g %.10g %.10g%s", m->m[i][0] + 0.0, m->m[i][1] + 0.0, m->m[i][2] + 0.0,
               i < 2 ? ";" : "\n"); /* + 0.0: no "-0" */
}

static void print_plain(const p2_decomposition *d, int pas, const p2_affine_parts *a)
{
    printf("order: %s\n", pas ? "PAS (H = scale HP HA HS, 2.17)" : "SAP (H = HS HA HP, 2.16)");
    printf("scale: %.10g\n", d->scale);
    print_mat3("HS", &d->hs);
    print_mat3("HA", &d->ha);
    print_mat3("HP", &d->hp);
    printf("s: %.10g\ntheta: %.10g (%.10g degrees)\neps: %d\nt: %.10g %.10g\n", d->s,
           d->theta, d->theta * 180.0 / 3.14159265358979323846, d->eps, d->t[0], d->t[1]);
    printf("K: %.10g %.10g; 0 %.10g\nv: %.10g %.10g\nv33: %.10g\n", d->k.m[0][0],
           d->k.m[0][1], d->k.m[1][1], d->v[0], d->v[1], d->v33);
    if (a)
        printf("affine: theta %.10g phi %.10g lambda1 %.10g lambda2 %.10g\n", a->theta, a->phi,
               a->lambda1, a->lambda2);
}

/* the members after those of cli_print_class, and the closing brace */
static void print_json(const p2_decomposition *d, int pas, const p2_affine_parts *a)
{
    const struct { const char *name; const p2_mat3 *m; } mats[] = {
        {"HS", &d->hs}, {"HA", &d->ha}, {"HP", &d->hp}};
    const struct { const char *name; double x; } nums[] = {
        {"scale", d->scale}, {"s", d->s}, {"theta", d->theta}, {"v33", d->v33}};
    printf(", \"order\": \"%s\"", pas ? "PAS" : "SAP");
    for (size_t i = 0; i < sizeof mats / sizeof mats[0]; i++) {
        printf(", \"%s\": ", mats[i].name);
        cli_json_mat3(mats[i].m);
    }
    for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++) {
        printf(", \"%s\": ", nums[i].name);
        cli_json_number(nums[i].x);
    }
    printf(", \"K\": [");
    cli_json_vec(d->k.m[0], 2);
    printf(", ");
    cli_json_vec(d->k.m[1], 2);
    printf("], \"eps\": %d, \"t\": ", d->eps);
    cli_json_vec(d->t, 2);
    printf(", \"v\": ");
    cli_json_vec(d->v, 2);
    if (a) {
        const double aff[] = {a->theta, a->phi, a->lambda1, a->lambda2};
        printf(", \"affine\": {\"theta\": ");
        cli_json_number(aff[0]);
        printf(", \"phi\": ");
        cli_json_number(aff[1]);
        printf(", \"lambda1\": ");
        cli_json_number(aff[2]);
        printf(", \"lambda2\": ");
        cli_json_number(aff[3]);
        printf("}");
    }
    printf("}\n");
}

int cmd_decompose(int argc, char **argv)
{
    static const char *const orders[] = {"SAP", "PAS", NULL};
    double tol = P2_TOL_CLASSIFY;
    int pas = 0, json = 0, n;
    char **operands;
    const struct cli_option opts[] = {
        CLI_NUMBER("--tol", &tol, "T", "relative tolerance (default 1e-9)"),
        CLI_CHOICE("--order", &pas, orders, "H = HS HA HP, HZ (2.16), or scale HP HA HS, HZ (2.17)"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("decompose", "[h11 h12 h13 h21 h22 h23 h31 h32 h33]",
        "Print what classify prints, then the factors of H in the order asked\n"
        "(p2_decompose_sap(3), p2_decompose_pas(3)) and, for an affine H, the\n"
        "parameters of A = R(theta) R(-phi) D R(phi), HZ (2.12).",
        opts, 0, -1);
    int rc = cli_parse(&spec, argc, argv, &operands, &n);
    if (rc != CLI_CONTINUE)
        return rc;
    p2_mat3 h;
    if (!cli_read_mat3(&h, n, operands, "decompose"))
        return CLI_USAGE;
    p2_decomposition d = {sizeof d, 0, {{{0}}}, {{{0}}}, {{{0}}}, 0, 0, 0, {0}, {{{0}}}, {0}, 0};
    rc = pas ? p2_decompose_pas(&d, &h, tol) : p2_decompose_sap(&d, &h, tol);
    if (rc == P2_EDEGENERATE)
        return cli_explain("decompose",
                           pas ? "H is singular, or its upper-left 2x2 block A is, to the "
                                 "tolerance: no PAS decomposition"
                               : "H is singular, or h33 is 0, to the tolerance: no SAP "
                                 "decomposition (--order PAS may have one)", rc);
    if (rc != P2_OK)
        return cli_fail("decompose", rc);
    rc = cli_print_class(&h, tol, json);
    if (rc != P2_OK)
        return cli_fail("decompose", rc);
    /* an affine H also has its 2.12 decomposition */
    p2_affine_parts a = {sizeof a, 0, 0, 0, 0, {0, 0}};
    int affine = p2_affine_decompose(&a, &h, tol) == P2_OK;
    if (json)
        print_json(&d, pas, affine ? &a : NULL);
    else
        print_plain(&d, pas, affine ? &a : NULL);
    return CLI_OK;
}
