/* p2geom estimate [--model M] [--refine R] [--robust T [--scoring S] [--max-iter N] [--seed S]]
 *                 [--residuals] [--json] [FILE] */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "readpts.h"

#define TOL P2_TOL_DEFAULT

static const char *const models[] = {"homography", "affine", "similarity", "euclidean", NULL};
/* the library's words: enum p2_cost, and "robust" (P2_ROBUST_IRLS) with --robust;
 * then the noise models' names of the Python binding, "second" (noise in the
 * second image: the transfer cost) and "both" (in both: the Sampson cost),
 * which the parse takes to the cost they name */
static const char *const refines[] = {"none", "transfer", "sampson", "gold", "robust",
                                      "second", "both", NULL};
#define REFINE_ROBUST 4
#define REFINE_SECOND 5
#define REFINE_BOTH 6
/* the metric each refinement minimises, and its name */
static const int metric_of[] = {P2_METRIC_TRANSFER, P2_METRIC_TRANSFER, P2_METRIC_SAMPSON,
                                P2_METRIC_REPROJECTION, P2_METRIC_TRANSFER};
/* enum p2_score, in its order from 1 */
static const char *const scorings[] = {"msac", "count", "magsac", "lmeds", NULL};
static const char *const stops[] = {"", "confidence", "maxiter", "minimal"};
static const size_t sample_size[] = {4, 3, 2, 2};
static const char *const model_nouns[] = {"homography", "affinity", "similarity", "rigid motion"};
static const char *const metric_names[] = {"algebraic", "transfer", "symmetric", "sampson",
                                           "reprojection"};

struct fit {
    p2_mat3 h;
    double rms, *res;
    int metric, iterations, converged;
    /* --robust: the threshold (0: not robust, NAN: not given), the seed,
     * the scoring and the cap, the inlier mask and what the info said */
    double threshold;
    unsigned long long seed;
    int scoring, max_iter;
    unsigned char *in;
    p2_robust_info info;
    const char *fn; /* the library function called last, for a failure */
};

/* which rule refused the matches, with its numbers (info.failure) */
static void robust_refusal(const struct fit *f, int model, size_t n)
{
    const p2_robust_info *i = &f->info;
    size_t m = sample_size[model];
    const char *flat = m == 2 ? "coincide" : "are collinear";
    const char *image = i->failure == P2_ROBUST_FAIL_COLLINEAR_SRC ? "first" : "second";
    fprintf(stderr, "p2geom estimate: ");
    switch (i->failure) {
    case P2_ROBUST_FAIL_COLLINEAR_SRC:
    case P2_ROBUST_FAIL_COLLINEAR_DST:
        if (i->stop == 0)
            fprintf(stderr, "the %zu points of the %s image all coincide\n", n, image);
        else if (i->stop == P2_ROBUST_STOP_MINIMAL)
            fprintf(stderr, "the %zu matches are a degenerate sample: the points %s in the %s "
                            "image\n", n, flat, image);
        else
            fprintf(stderr, "all %d samples degenerate: the points %s in the %s image\n",
                    i->iterations, flat, image);
        break;
    case P2_ROBUST_FAIL_FOLDED:
        fprintf(stderr, "all %d samples degenerate: each model maps a point of its sample "
                        "behind the camera (it folds the plane)\n", i->iterations);
        break;
    case P2_ROBUST_FAIL_SINGULAR:
        fprintf(stderr, "all %d samples degenerate: each model is all but singular\n",
                i->iterations);
        break;
    case P2_ROBUST_FAIL_LINE:
        fprintf(stderr, "the %zu inliers lie on one line but for fewer than 2 (within 1 %% of "
                        "their extent): they do not determine the %s\n", i->inliers,
                model_nouns[model]);
        break;
    default:
        fprintf(stderr, "no model supported beyond its sample in %d samples (the best: %zu of "
                        "%zu matches within %g px, a sample is %zu; %d samples degenerate)\n",
                i->iterations, i->inliers, n, i->threshold, m, i->degenerate);
    }
}

/*
 * The robust fit of the model: the result's inliers in f->in, and the
 * transfer error of each match (infinite for one mapped to infinity).
 */
static int fit_robust(struct fit *f, int model, int refine, size_t n, const double *src,
                      const double *dst)
{
    p2_robust_options opt;
    memset(&opt, 0, sizeof opt);
    opt.size = sizeof opt;
    opt.seed = f->seed;
    opt.scoring = f->scoring;
    opt.max_iter = f->max_iter;
    opt.refine = refine == REFINE_ROBUST ? P2_ROBUST_IRLS
                 : refine == P2_COST_NONE ? P2_ROBUST_OFF : refine;
    memset(&f->info, 0, sizeof f->info);
    f->info.size = sizeof f->info;
    int (*const fns[])(p2_mat3 *, p2_robust_info *, unsigned char *, size_t, const double *,
                       const double *, double, const p2_robust_options *, void *, size_t) = {
        p2_homography_robust, p2_affine_robust, p2_similarity_robust, p2_euclidean_robust};
    static const char *const names[] = {"p2_homography_robust", "p2_affine_robust",
                                        "p2_similarity_robust", "p2_euclidean_robust"};
    double t = isnan(f->threshold) ? 0.0 : f->threshold;
    f->fn = names[model];
    int rc = fns[model](&f->h, &f->info, f->in, n, src, dst, t, &opt, NULL, 0);
    if (rc != P2_OK)
        return rc;
    f->metric = P2_METRIC_TRANSFER;
    f->rms = f->info.rms;
    f->iterations = f->info.iterations;
    for (size_t i = 0; i < n; i++)
        if (p2_residuals(&f->res[i], NULL, &f->h, 1, src + 2 * i, dst + 2 * i, NULL,
                         P2_METRIC_TRANSFER) != P2_OK)
            f->res[i] = INFINITY;
    return P2_OK;
}

/* --robust given (a threshold, or LMedS's 0) */
static int robust_fit(const struct fit *f) { return f->threshold != 0.0; }

static int fit(struct fit *out, int model, int refine, size_t n, const double *src,
               const double *dst)
{
    int rc;
    double *shat = NULL;
    out->iterations = 0;
    out->converged = 1;
    out->metric = metric_of[refine];
    if (robust_fit(out))
        return fit_robust(out, model, refine, n, src, dst);
    if (model == 0) {
        p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
        if (refine == P2_COST_GOLD && !(shat = malloc(2 * n * sizeof *shat)))
            return P2_ENOMEM;
        out->fn = "p2_homography_estimate";
        rc = p2_homography_estimate(&out->h, shat, &info, n, src, dst, refine, NULL, TOL, NULL,
                                    0);
        out->iterations = info.iterations;
        out->converged = info.converged;
    } else if (model == 1) {
        out->fn = "p2_affine_fit";
        rc = p2_affine_fit(&out->h, n, src, dst, NULL, TOL);
    } else if (model == 2) {
        out->fn = "p2_similarity_fit";
        rc = p2_similarity_fit(&out->h, n, src, dst, NULL, P2_ORIENTATION_UNDEFINED, TOL);
    } else {
        out->fn = "p2_euclidean_fit";
        rc = p2_euclidean_fit(&out->h, n, src, dst, NULL, P2_ORIENTATION_UNDEFINED, TOL);
    }
    if (rc == P2_OK) {
        out->fn = "p2_residuals";
        rc = p2_residuals(&out->rms, out->res, &out->h, n, src, dst, shat, out->metric);
    }
    free(shat);
    return rc;
}

static void print_plain(const struct fit *f, int model, int refine, size_t n, int residuals)
{
    /* the estimators' H as it is: the natural form (p2_homography_natural(3)) */
    const p2_mat3 v = f->h;
    printf("model %s\nrefine %s\npoints %zu\nH\n", models[model], refines[refine], n);
    for (int i = 0; i < 3; i++)
        printf("  %.10g %.10g %.10g\n", v.m[i][0], v.m[i][1], v.m[i][2]);
    printf("rms %.6g (%s%s)\n", f->rms, metric_names[f->metric],
           robust_fit(f) ? ", inliers" : "");
    if (robust_fit(f))
        printf("inliers %zu of %zu (threshold %.6g, %d %s, stop %s%s)\n", f->info.inliers,
               n, f->info.threshold, f->iterations,
               cli_noun((unsigned)f->iterations, "iteration", "iterations"), stops[f->info.stop],
               f->info.flags & P2_ROBUST_MINIMAL ? ", minimal: no redundancy" : "");
    else if (model == 0 && refine != 0)
        printf("iterations %d%s\n", f->iterations, f->converged ? "" : " (not converged)");
    if (residuals)
        for (size_t i = 0; i < n; i++)
            printf("residual %zu %.6g%s\n", i + 1, f->res[i],
                   robust_fit(f) ? (f->in[i] ? " inlier" : " outlier") : "");
}

static void print_json(const struct fit *f, int model, int refine, size_t n, int residuals)
{
    const p2_mat3 v = f->h;
    printf("{\"model\": \"%s\", \"refine\": \"%s\", \"points\": %zu, \"H\": ", models[model],
           refines[refine], n);
    cli_json_mat3(&v);
    printf(", \"metric\": \"%s\", \"rms\": ", metric_names[f->metric]);
    cli_json_number(f->rms);
    printf(", \"iterations\": %d, \"converged\": %s", f->iterations,
           f->converged ? "true" : "false");
    if (robust_fit(f)) {
        /* the library's and Python's names: inliers the count, mask the flags */
        printf(", \"threshold\": %.17g, \"inliers\": %zu, \"stop\": \"%s\", \"minimal\": %s, "
               "\"score\": ", f->info.threshold, f->info.inliers, stops[f->info.stop],
               f->info.flags & P2_ROBUST_MINIMAL ? "true" : "false");
        cli_json_number(f->info.score);
        printf(", \"mask\": [");
        for (size_t i = 0; i < n; i++)
            printf("%s%s", i ? ", " : "", f->in[i] ? "true" : "false");
        printf("]");
    }
    if (residuals) {
        /* JSON has no infinity: a match mapped to infinity has null */
        printf(", \"residuals\": ");
        cli_json_vec(f->res, n);
    }
    printf("}\n");
}

int cmd_estimate(int argc, char **argv)
{
    int model = 0, refine = -1, residuals = 0, json = 0, n_operands, scoring = -1;
    double threshold = NAN;
    const char *seed_arg = NULL, *max_iter_arg = NULL;
    unsigned long long seed = 0;
    char **operands;
    const struct cli_option opts[] = {
        CLI_CHOICE("--model", &model, models, "the group to fit (default homography)"),
        CLI_CHOICE("--refine", &refine, refines,
                   "the final fit: a homography's cost (default sampson; second = transfer,\n"
                   "noise in the second image, both = sampson, noise in both), or with\n"
                   "--robust the robust reweighted fit (robust, the default), a cost, or none"),
        CLI_NUMBER("--robust", &threshold, "T",
                   "fit robustly: T > 0 is the inlier threshold in pixels of the second image\n"
                   "(0 with --scoring lmeds: the threshold its median gives)"),
        CLI_CHOICE("--scoring", &scoring, scorings,
                   "the robust score (default msac; lmeds needs no threshold)"),
        CLI_STRING("--max-iter", &max_iter_arg, "N",
                   "cap on the robust samples (default 100000; the search ends earlier\n"
                   "when its confidence is met)"),
        CLI_STRING("--seed", &seed_arg, "S", "the robust sampler's 64-bit seed (default 0)"),
        CLI_FLAG("--residuals", &residuals, "print each correspondence's residual"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("estimate", "[FILE]",
        "Estimate x' = H x from correspondences, one 'x y x' y'' a line, read from\n"
        "FILE or stdin; print H in its natural form (the points in front, h33 = +-1),\n"
        "the RMS residual in the metric of the\n"
        "refinement, and with --residuals each point's.  With --robust T, matches\n"
        "with outliers: the inlier count, and each line marked inlier or outlier.",
        opts, 0, 1);
    int status = cli_parse(&spec, argc, argv, &operands, &n_operands);
    if (status != CLI_CONTINUE)
        return status;
    if (refine == REFINE_SECOND)
        refine = P2_COST_TRANSFER;
    else if (refine == REFINE_BOTH)
        refine = P2_COST_SAMPSON;
    const char *path = n_operands ? operands[0] : NULL;
    int robust = !isnan(threshold);
    int lmeds = scoring == P2_SCORE_LMEDS - 1;
    if (!robust)
        threshold = 0; /* not robust */
    else if (!(threshold > 0) && !(threshold == 0 && lmeds))
        return cli_usage_error("estimate", "--robust %g: the threshold must be > 0%s", threshold,
                               lmeds ? "" : " (0 with --scoring lmeds)");
    else if (threshold == 0)
        threshold = NAN; /* robust, LMedS's own threshold */
    if (seed_arg) {
        if (cli_unsigned(&seed, seed_arg, ~0ull) != 0)
            return cli_usage_error("estimate", "--seed '%s': not an unsigned 64-bit integer",
                                   seed_arg);
        if (!robust)
            return cli_usage_error("estimate", "--seed needs --robust");
    }
    long max_iter = 0;
    if (max_iter_arg) {
        char *end;
        errno = 0;
        max_iter = strtol(max_iter_arg, &end, 10);
        if (errno || *end || !*max_iter_arg || max_iter < 1 || max_iter > 2147483647L)
            return cli_usage_error("estimate", "--max-iter '%s': not an integer in [1, 2^31 - 1]",
                                   max_iter_arg);
        if (!robust)
            return cli_usage_error("estimate", "--max-iter needs --robust");
    }
    if (scoring >= 0 && !robust)
        return cli_usage_error("estimate", "--scoring needs --robust");
    if (refine == REFINE_ROBUST && !robust)
        return cli_usage_error("estimate", "--refine robust needs --robust");
    /* the subgroups' least-squares fits are not refined; the robust fit
     * is reweighted by default */
    if (refine < 0)
        refine = robust ? REFINE_ROBUST : model != 0 ? P2_COST_NONE : P2_COST_SAMPSON;
    if (model != 0 && refine != P2_COST_NONE && refine != REFINE_ROBUST) {
        fprintf(stderr, "p2geom estimate: --refine %s applies to --model homography only\n",
                refines[refine]);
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

    /* the minimal sample; robust with exactly that many, the exact model */
    if (n < sample_size[model]) {
        fprintf(stderr, "p2geom estimate: %s: %zu %s, %s needs %zu\n", name, n,
                cli_noun(n, "correspondence", "correspondences"), models[model],
                sample_size[model]);
        free(rows);
        return CLI_USAGE;
    }

    /* the rows are x y x' y': split them into the two images */
    double *src = malloc((2 * n + 1) * sizeof *src), *dst = malloc((2 * n + 1) * sizeof *dst);
    struct fit r;
    memset(&r, 0, sizeof r);
    r.res = malloc((n + 1) * sizeof(double));
    r.in = malloc(n + 1);
    r.threshold = threshold;
    r.seed = seed;
    r.scoring = scoring + 1; /* 0: the default */
    r.max_iter = (int)max_iter;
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
    if (rc == P2_EDEGENERATE && robust_fit(&r)) {
        robust_refusal(&r, model, n);
        status = CLI_FAIL;
        goto done;
    }
    if (rc != P2_OK) {
        status = cli_fail_in("estimate", r.fn, rc);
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
