/* p2geom demo — the main job on a built-in example: correspondences from a
 * known homography with noise in both images, estimated four ways. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "image_cli.h"

#define N_DEMO 48     /* an 8 x 6 grid over a 640 x 480 image */
#define SIGMA 0.5     /* pixels, in both images */

/* splitmix64 and Box-Muller: the same noise on every machine */
static double uniform01(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) * 0x1.0p-53;
}

static double normal(uint64_t *s)
{
    double u = uniform01(s), v = uniform01(s);
    return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

static void apply(double out[2], const p2_mat3 *h, const double x[2])
{
    double w = h->m[2][0] * x[0] + h->m[2][1] * x[1] + h->m[2][2];
    out[0] = (h->m[0][0] * x[0] + h->m[0][1] * x[1] + h->m[0][2]) / w;
    out[1] = (h->m[1][0] * x[0] + h->m[1][1] * x[1] + h->m[1][2]) / w;
}

/* H as the library returns it: the natural form (p2_homography_natural(3)) */
static void print_h(const char *title, const p2_mat3 *h, int json)
{
    const p2_mat3 v = *h;
    if (json) {
        printf("\"%s\": ", title);
        cli_json_mat3(&v);
        return;
    }
    printf("%s (natural form)\n", title);
    for (int i = 0; i < 3; i++)
        printf("  %14.8g %14.8g %14.8g\n", v.m[i][0], v.m[i][1], v.m[i][2]);
}

int cmd_demo(int argc, char **argv)
{
    int json = 0, n;
    const char *image_dir = NULL;
    char **operands;
    const struct cli_option opts[] = {
        CLI_STRING("--image", &image_dir, "DIR",
                   "write HZ example 2.12's photo.png and rectified.png into DIR"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("demo", "",
        "Estimate a homography on a built-in example: 48 correspondences on a grid\n"
        "over 640 x 480 pixels with Gaussian noise of 0.5 pixel in both images; print\n"
        "the true H, then for each refinement its RMS residual and its error to the\n"
        "truth, then the estimated H of the gold standard.  With --image DIR, the\n"
        "pictures of HZ example 2.12 instead.",
        opts, 0, 0);
    int status = cli_parse(&spec, argc, argv, &operands, &n);
    if (status != CLI_CONTINUE)
        return status;
    if (image_dir) {
        if (json)
            return cli_usage_error("demo", "--image writes pictures: --json does not apply");
        return demo_image(image_dir); /* the pictures of HZ example 2.12 */
    }
    /* a plane seen obliquely: a projective map of the 640 x 480 image */
    const p2_mat3 truth = {{{0.9, 0.05, 30.0}, {-0.04, 1.1, 20.0}, {2e-4, -1e-4, 1.0}}};
    double clean[2 * N_DEMO], src[2 * N_DEMO], dst[2 * N_DEMO], shat[2 * N_DEMO];
    uint64_t seed = 20261212;
    for (int i = 0; i < N_DEMO; i++) {
        clean[2 * i] = 40.0 + 80.0 * (i % 8);
        clean[2 * i + 1] = 40.0 + 80.0 * (i / 8);
        apply(dst + 2 * i, &truth, clean + 2 * i);
        src[2 * i] = clean[2 * i] + SIGMA * normal(&seed);
        src[2 * i + 1] = clean[2 * i + 1] + SIGMA * normal(&seed);
        dst[2 * i] += SIGMA * normal(&seed);
        dst[2 * i + 1] += SIGMA * normal(&seed);
    }
    if (json) {
        printf("{\"points\": %d, \"sigma\": %g, ", N_DEMO, SIGMA);
        print_h("truth", &truth, 1);
        printf(", \"runs\": [");
    } else {
        printf("%d correspondences x <-> x' = H x on a grid over 640 x 480 pixels,\n"
               "Gaussian noise of %g pixel in both images\n\n", N_DEMO, SIGMA);
        print_h("true H", &truth, 0);
        printf("\n%-9s %14s %12s   %s\n", "refine", "RMS residual", "metric",
               "error to the truth, RMS |H x - H_true x| (pixels)");
    }
    static const char *const names[] = {"none", "transfer", "sampson", "gold"};
    static const int metrics[] = {P2_METRIC_TRANSFER, P2_METRIC_TRANSFER, P2_METRIC_SAMPSON,
                                  P2_METRIC_REPROJECTION};
    static const char *const metric_names[] = {"transfer", "transfer", "sampson",
                                               "reprojection"};
    p2_mat3 best;
    for (int c = P2_COST_NONE; c <= P2_COST_GOLD; c++) {
        p2_mat3 h;
        double rms, err = 0.0;
        int rc = p2_homography_estimate(&h, shat, NULL, N_DEMO, src, dst, c, NULL, P2_TOL_DEFAULT, NULL,
                                        0);
        if (rc == P2_OK)
            rc = p2_residuals(&rms, NULL, &h, N_DEMO, src, dst, shat, metrics[c]);
        if (rc != P2_OK)
            return cli_fail("demo", rc);
        for (int i = 0; i < N_DEMO; i++) {
            double a[2], b[2];
            apply(a, &h, clean + 2 * i);
            apply(b, &truth, clean + 2 * i);
            err += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
        }
        if (json)
            printf("%s{\"refine\": \"%s\", \"metric\": \"%s\", \"rms\": %.17g, "
                   "\"error\": %.17g}", c ? ", " : "", names[c], metric_names[c], rms,
                   sqrt(err / N_DEMO));
        else
            printf("%-9s %14.6f %12s   %.6f\n", names[c], rms, metric_names[c],
                   sqrt(err / N_DEMO));
        if (c == P2_COST_GOLD)
            best = h;
    }
    if (json) {
        printf("], ");
        print_h("estimated", &best, 1);
        printf("}\n");
    } else {
        printf("\n");
        print_h("estimated H (gold standard)", &best, 0);
    }
    return CLI_OK;
}
