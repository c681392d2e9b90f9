/* p2geom motion --k fx,fy,cx,cy [--k2 fx,fy,cx,cy] [--robust T] [--seed S] [--json] [FILE] */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "readpts.h"

#define TOL P2_TOL_DEFAULT
#define MOTION_TOL P2_TOL_CLASSIFY

/* K from "fx,fy,cx,cy" (zero skew) */
static int read_k(p2_mat3 *k, const char *arg, const char *opt)
{
    double v[4];
    char *args[1] = {(char *)arg};
    if (cli_read_numbers(v, 4, 1, args, "motion") != CLI_OK)
        return cli_usage_error("motion", "%s '%s': give fx,fy,cx,cy", opt, arg);
    p2_mat3 out = {{{v[0], 0, v[2]}, {0, v[1], v[3]}, {0, 0, 1}}};
    if (!(v[0] > 0 && v[1] > 0))
        return cli_usage_error("motion", "%s '%s': fx and fy must be > 0", opt, arg);
    *k = out;
    return CLI_OK;
}

static void print_motion(const p2_motion *m, int json)
{
    if (json) {
        printf("{\"R\": ");
        cli_json_mat3(&m->r);
        printf(", \"t\": ");
        cli_json_vec(m->t, 3);
        printf(", \"n\": ");
        cli_json_vec(m->n, 3);
        printf("}");
        return;
    }
    for (int i = 0; i < 3; i++)
        printf("R: %.10g %.10g %.10g\n", m->r.m[i][0] + 0.0, m->r.m[i][1] + 0.0,
               m->r.m[i][2] + 0.0);
    printf("t/d: %.10g %.10g %.10g\nn: %.10g %.10g %.10g\n", m->t[0] + 0.0, m->t[1] + 0.0,
           m->t[2] + 0.0, m->n[0] + 0.0, m->n[1] + 0.0, m->n[2] + 0.0);
}

int cmd_motion(int argc, char **argv)
{
    const char *k_arg = NULL, *k2_arg = NULL, *seed_arg = NULL;
    double threshold = NAN;
    int json = 0, n_operands;
    char **operands;
    const struct cli_option opts[] = {
        CLI_STRING("--k", &k_arg, "fx,fy,cx,cy", "the first camera's intrinsics (required)"),
        CLI_STRING("--k2", &k2_arg, "fx,fy,cx,cy", "the second camera's (default: --k)"),
        CLI_NUMBER("--robust", &threshold, "T",
                   "estimate H robustly: T > 0 the inlier threshold in pixels"),
        CLI_STRING("--seed", &seed_arg, "S", "the robust sampler's 64-bit seed (default 0)"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("motion", "[FILE]",
        "The motion of a calibrated camera over a plane: from matches 'x y x' y'' of\n"
        "two views, one a line, read from FILE or stdin, estimate H, decompose it\n"
        "into (R, t/d, n) and keep the decompositions that put every match (every\n"
        "inlier with --robust) in front of both cameras.",
        opts, 0, 1);
    int status = cli_parse(&spec, argc, argv, &operands, &n_operands);
    if (status != CLI_CONTINUE)
        return status;
    if (!k_arg)
        return cli_usage_error("motion", "--k fx,fy,cx,cy is required");
    p2_mat3 k, k2;
    if ((status = read_k(&k, k_arg, "--k")) != CLI_OK)
        return status;
    k2 = k;
    if (k2_arg && (status = read_k(&k2, k2_arg, "--k2")) != CLI_OK)
        return status;
    unsigned long long seed = 0;
    if (!isnan(threshold) && !(threshold > 0))
        return cli_usage_error("motion", "--robust %g: the threshold must be > 0", threshold);
    if (seed_arg) {
        char *end;
        errno = 0;
        seed = strtoull(seed_arg, &end, 0);
        if (errno || *end || *seed_arg == '-' || !*seed_arg)
            return cli_usage_error("motion", "--seed '%s': not an unsigned 64-bit integer",
                                   seed_arg);
        if (!(threshold > 0))
            return cli_usage_error("motion", "--seed needs --robust");
    }
    const char *name;
    double *rows = NULL;
    size_t n = 0;
    status = read_rows_file(&rows, &n, n_operands ? operands[0] : NULL, 4, "motion", &name);
    if (status != CLI_OK)
        return status;
    size_t need = threshold > 0 ? 5 : 4;
    if (n < need) {
        fprintf(stderr, "p2geom motion: %s: %zu matches, %zu needed\n", name, n, need);
        free(rows);
        return CLI_USAGE;
    }
    double *src = malloc(2 * n * sizeof *src), *dst = malloc(2 * n * sizeof *dst);
    unsigned char *in = malloc(n);
    int rc = P2_ENOMEM;
    p2_mat3 h;
    p2_motion mo[4], kept[4];
    int count = 0, nk = 0;
    size_t behind[8], used = n;
    if (src && dst && in) {
        for (size_t i = 0; i < n; i++) {
            memcpy(src + 2 * i, rows + 4 * i, 2 * sizeof *src);
            memcpy(dst + 2 * i, rows + 4 * i + 2, 2 * sizeof *dst);
        }
        if (threshold > 0) {
            p2_robust_options opt = {sizeof opt, 0, 0, 0, 0, 0, 0, NULL, seed};
            p2_robust_info info = {sizeof info, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
            rc = p2_homography_robust(&h, &info, in, n, src, dst, threshold, &opt, NULL, 0);
            if (rc == P2_OK) { /* the inliers only for the depth test */
                used = 0;
                for (size_t i = 0; i < n; i++)
                    if (in[i]) {
                        memmove(src + 2 * used, src + 2 * i, 2 * sizeof *src);
                        memmove(dst + 2 * used, dst + 2 * i, 2 * sizeof *dst);
                        used++;
                    }
            }
        } else {
            rc = p2_homography_estimate(&h, NULL, NULL, n, src, dst, P2_COST_SAMPSON, NULL, TOL,
                                        NULL, 0);
        }
        if (rc == P2_OK)
            rc = p2_homography_motion(mo, &count, &h, &k, &k2, MOTION_TOL);
        if (rc == P2_OK)
            rc = p2_homography_motion_select(kept, &nk, behind, mo, count, &k, &k2, used, src,
                                             dst);
    }
    free(rows);
    free(src);
    free(dst);
    free(in);
    if (rc != P2_OK)
        return cli_fail("motion", rc);
    if (nk == 0) {
        fprintf(stderr, "p2geom motion: no decomposition puts every match in front of both "
                        "cameras (behind the first, second camera:");
        for (int i = 0; i < count; i++)
            fprintf(stderr, " %zu/%zu", behind[2 * i], behind[2 * i + 1]);
        fprintf(stderr, "): outliers, a wrong K, or matches of another plane\n");
        return CLI_FAIL;
    }
    if (json) {
        printf("{\"H\": ");
        cli_json_mat3(&h);
        printf(", \"matches\": %zu, \"decompositions\": %d, \"motions\": [", used, count);
        for (int i = 0; i < nk; i++) {
            printf(i ? ", " : "");
            print_motion(&kept[i], 1);
        }
        printf("]}\n");
    } else {
        printf("matches: %zu\ndecompositions: %d\nselected: %d\n", used, count, nk);
        for (int i = 0; i < nk; i++) {
            printf("motion %d:\n", i + 1);
            print_motion(&kept[i], 0);
        }
    }
    return CLI_OK;
}
