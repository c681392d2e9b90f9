/* p2geom estimate [--model M] [--refine R] [--robust T [--seed S]] [--residuals] [--json] [FILE] */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "readpts.h"

#define TOL 1e-12

static const char *const models[] = {"homography", "affine", "similarity", "euclidean", NULL};
static const char *const refines[] = {"none", "transfer", "sampson", "gold", NULL};
/* the metric each refinement minimises, and its name */
static const int metric_of[] = {P2_METRIC_TRANSFER, P2_METRIC_TRANSFER, P2_METRIC_SAMPSON,
                                P2_METRIC_REPROJECTION};
static const char *const metric_names[] = {"algebraic", "transfer", "symmetric", "sampson",
                                           "reprojection"};

/* The h33 = 1 view when h33 is not zero to rounding, else |H|_F = 1. */
static p2_mat3 view(const p2_mat3 *h)
{
    p2_mat3 v;
    if (p2_mat3_normalize_h33(&v, h, TOL) != P2_OK && p2_mat3_normalize(&v, h) != P2_OK)
        v = *h;
    return v;
}

struct fit {
    p2_mat3 h;
    double rms, *res;
    int metric, iterations, converged;
    /* --robust: the threshold (0: not robust), the seed, the inlier mask */
    double threshold;
    unsigned long long seed;
    unsigned char *in;
    size_t inliers;
};

/*
 * The robust fit of the model: the result's inliers in f->in, and the
 * transfer error of each match (infinite for one mapped to infinity).
 */
static int fit_robust(struct fit *f, int model, int refine, size_t n, const double *src,
                      const double *dst)
{
    p2_robust_options opt = {sizeof opt, 0, 0, 0, 0, 0, 0, NULL, 0};
    p2_robust_info info = {sizeof info, 0, 0, 0, 0, 0, 0, 0, 0};
    opt.seed = f->seed;
    opt.refine = refine == P2_COST_NONE ? P2_ROBUST_OFF : refine;
    int (*const fns[])(p2_mat3 *, p2_robust_info *, unsigned char *, size_t, const double *,
                       const double *, double, const p2_robust_options *, void *, size_t) = {
        p2_homography_robust, p2_affine_robust, p2_similarity_robust};
    int rc = fns[model](&f->h, &info, f->in, n, src, dst, f->threshold, &opt, NULL, 0);
    if (rc != P2_OK)
        return rc;
    f->metric = P2_METRIC_TRANSFER;
    f->rms = info.rms;
    f->iterations = info.iterations;
    f->inliers = info.inliers;
    for (size_t i = 0; i < n; i++)
        if (p2_residuals(&f->res[i], NULL, &f->h, 1, src + 2 * i, dst + 2 * i, NULL,
                         P2_METRIC_TRANSFER) != P2_OK)
            f->res[i] = INFINITY;
    return P2_OK;
}

static int fit(struct fit *out, int model, int refine, size_t n, const double *src,
               const double *dst)
{
    int rc;
    double *shat = NULL;
    out->iterations = 0;
    out->converged = 1;
    out->metric = metric_of[refine];
    if (out->threshold > 0)
        return fit_robust(out, model, refine, n, src, dst);
    if (model == 0) {
        p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
        if (refine == P2_COST_GOLD && !(shat = malloc(2 * n * sizeof *shat)))
            return P2_ENOMEM;
        rc = p2_homography_estimate(&out->h, shat, &info, n, src, dst, refine, NULL, TOL, NULL,
                                    0);
        out->iterations = info.iterations;
        out->converged = info.converged;
    } else if (model == 1) {
        rc = p2_affine_fit(&out->h, n, src, dst, NULL, TOL);
    } else if (model == 2) {
        rc = p2_similarity_fit(&out->h, n, src, dst, NULL, P2_ORIENTATION_UNDEFINED, TOL);
    } else {
        rc = p2_euclidean_fit(&out->h, n, src, dst, NULL, P2_ORIENTATION_UNDEFINED, TOL);
    }
    if (rc == P2_OK)
        rc = p2_residuals(&out->rms, out->res, &out->h, n, src, dst, shat, out->metric);
    free(shat);
    return rc;
}

static void print_plain(const struct fit *f, int model, int refine, size_t n, int residuals)
{
    p2_mat3 v = view(&f->h);
    printf("model %s\nrefine %s\npoints %zu\nH\n", models[model], refines[refine], n);
    for (int i = 0; i < 3; i++)
        printf("  %.10g %.10g %.10g\n", v.m[i][0], v.m[i][1], v.m[i][2]);
    printf("rms %.6g (%s%s)\n", f->rms, metric_names[f->metric],
           f->threshold > 0 ? ", inliers" : "");
    if (f->threshold > 0)
        printf("inliers %zu of %zu (threshold %.6g, %d %s)\n", f->inliers, n, f->threshold,
               f->iterations, cli_noun((unsigned)f->iterations, "iteration", "iterations"));
    else if (model == 0 && refine != 0)
        printf("iterations %d%s\n", f->iterations, f->converged ? "" : " (not converged)");
    if (residuals)
        for (size_t i = 0; i < n; i++)
            printf("residual %zu %.6g%s\n", i + 1, f->res[i],
                   f->threshold > 0 ? (f->in[i] ? " inlier" : " outlier") : "");
}

static void print_json(const struct fit *f, int model, int refine, size_t n, int residuals)
{
    p2_mat3 v = view(&f->h);
    printf("{\"model\": \"%s\", \"refine\": \"%s\", \"points\": %zu, \"H\": ", models[model],
           refines[refine], n);
    cli_json_mat3(&v);
    printf(", \"metric\": \"%s\", \"rms\": ", metric_names[f->metric]);
    cli_json_number(f->rms);
    printf(", \"iterations\": %d, \"converged\": %s", f->iterations,
           f->converged ? "true" : "false");
    if (f->threshold > 0)
        printf(", \"threshold\": %.17g, \"inliers\": %zu", f->threshold, f->inliers);
    if (residuals) {
        /* JSON has no infinity: a match mapped to infinity has null */
        printf(", \"residuals\": ");
        cli_json_vec(f->res, n);
        if (f->threshold > 0) {
            printf(", \"inlier\": [");
            for (size_t i = 0; i < n; i++)
                printf("%s%s", i ? ", " : "", f->in[i] ? "true" : "false");
            printf("]");
        }
    }
    printf("}\n");
}

int cmd_estimate(int argc, char **argv)
{
    int model = 0, refine = -1, residuals = 0, json = 0, n_operands;
    double threshold = NAN;
    const char *seed_arg = NULL;
    unsigned long long seed = 0;
    char **operands;
    const struct cli_option opts[] = {
        CLI_CHOICE("--model", &model, models, "the group to fit (default homography)"),
        CLI_CHOICE("--refine", &refine, refines,
                   "the cost a homography is refined in (default sampson; transfer with --robust)"),
        CLI_NUMBER("--robust", &threshold, "T",
                   "fit robustly: T > 0 is the inlier threshold in pixels of the second image"),
        CLI_STRING("--seed", &seed_arg, "S", "the robust sampler's 64-bit seed (default 0)"),
        CLI_FLAG("--residuals", &residuals, "print each correspondence's residual"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("estimate", "[FILE]",
        "Estimate x' = H x from correspondences, one 'x y x' y'' a line, read from\n"
        "FILE or stdin; print H (h33 = 1), the RMS residual in the metric of the\n"
        "refinement, and with --residuals each point's.  With --robust T, matches\n"
        "with outliers: the inlier count, and each line marked inlier or outlier.",
        opts, 0, 1);
    int status = cli_parse(&spec, argc, argv, &operands, &n_operands);
    if (status != CLI_CONTINUE)
        return status;
    const char *path = n_operands ? operands[0] : NULL;
    if (isnan(threshold))
        threshold = 0; /* not robust */
    else if (!(threshold > 0))
        return cli_usage_error("estimate", "--robust %g: the threshold must be > 0", threshold);
    if (seed_arg) {
        if (cli_unsigned(&seed, seed_arg, ~0ull) != 0)
            return cli_usage_error("estimate", "--seed '%s': not an unsigned 64-bit integer",
                                   seed_arg);
        if (!(threshold > 0))
            return cli_usage_error("estimate", "--seed needs --robust");
    }
    if (threshold > 0 && model == 3)
        return cli_usage_error("estimate",
                               "--robust takes --model homography, affine or similarity");
    /* the subgroups' least-squares fits are not refined; the robust
     * homography is refined by the transfer error its threshold measures */
    if (refine < 0)
        refine = model != 0 ? P2_COST_NONE : threshold > 0 ? P2_COST_TRANSFER : P2_COST_SAMPSON;
    if (model != 0 && refine != P2_COST_NONE) {
        fprintf(stderr, "p2geom estimate: --refine applies to --model homography only\n");
        return CLI_USAGE;
    }

    FILE *f = stdin;
    const char *name = "<stdin>";
    if (path && strcmp(path, "-") != 0) {
        if (!(f = fopen(path, "r"))) {
            fprintf(stderr, "p2geom estimate: cannot open %s: %s\n", path, strerror(errno));
            return CLI_USAGE;
        }
        name = path;
    }
    double *rows = NULL;
    size_t n = 0;
    status = read_rows(&rows, &n, f, 4, "estimate", name);
    if (f != stdin)
        fclose(f);
    if (status != CLI_OK)
        return status;

    static const size_t min_points[] = {4, 3, 2, 2};
    /* a robust model needs more matches than its sample */
    if (n < min_points[model] + (threshold > 0)) {
        fprintf(stderr, "p2geom estimate: %s: %zu %s, %s needs %zu\n", name, n,
                cli_noun(n, "correspondence", "correspondences"), models[model],
                min_points[model] + (threshold > 0));
        free(rows);
        return CLI_USAGE;
    }

    /* the rows are x y x' y': split them into the two images */
    double *src = malloc((2 * n + 1) * sizeof *src), *dst = malloc((2 * n + 1) * sizeof *dst);
    struct fit r = {{{{0}}}, 0, malloc((n + 1) * sizeof(double)), 0, 0, 0, threshold, seed,
                    malloc(n + 1), 0};
    if (!src || !dst || !r.res || !r.in) {
        status = cli_fail("estimate", P2_ENOMEM);
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        src[2 * i] = rows[4 * i];
        src[2 * i + 1] = rows[4 * i + 1];
        dst[2 * i] = rows[4 * i + 2];
        dst[2 * i + 1] = rows[4 * i + 3];
    }
    int rc = fit(&r, model, refine, n, src, dst);
    if (rc != P2_OK) {
        status = cli_fail("estimate", rc);
        goto done;
    }
    if (json)
        print_json(&r, model, refine, n, residuals);
    else
        print_plain(&r, model, refine, n, residuals);
    status = CLI_OK;
done:
    free(rows);
    free(src);
    free(dst);
    free(r.res);
    free(r.in);
    return status;
}
