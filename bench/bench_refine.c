/* bench_refine.c — DLT + maximum-likelihood refinement: time per call for
 * each cost at n = 10^3, 10^4, 10^5, steps taken, error to the truth. */
#include <stdio.h>
#include <stdlib.h>

#include "bench_refine_common.h"

static const char *const names[] = {"dlt only", "transfer", "sampson", "gold"};

int main(void)
{
    const size_t sizes[] = {1000, 10000, 100000};
    const double sigma = 1.0;
    printf("p2_homography_estimate, sigma = %g pixel (second image for none/transfer, both "
           "for sampson/gold)\n", sigma);
    printf("%8s %-9s %12s %6s %14s\n", "n", "cost", "us/call", "steps", "err to truth");
    double first[4] = {0}, last[4] = {0};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        size_t n = sizes[k];
        double *truth = malloc(2 * n * sizeof *truth), *src = malloc(2 * n * sizeof *src),
               *dst = malloc(2 * n * sizeof *dst);
        if (!truth || !src || !dst)
            return 1;
        for (int c = P2_COST_NONE; c <= P2_COST_GOLD; c++) {
            b_rng r = {1000 + n};
            p2_mat3 h = br_homography(&r), e;
            br_problem(&r, &h, n, truth, src, dst, sigma, c >= P2_COST_SAMPSON);
            p2_refine_info info = {sizeof info, 0, 0, 0, 0, 0};
            double best = INFINITY;
            int reps = n >= 100000 ? 3 : 20;
            for (int round = 0; round < reps; round++) {
                double t0 = b_now();
                if (p2_homography_estimate(&e, NULL, &info, n, src, dst, c, NULL, 1e-12, NULL, 0)
                    != P2_OK)
                    return 1;
                best = fmin(best, b_now() - t0);
            }
            printf("%8zu %-9s %12.1f %6d %14.4f\n", n, names[c], 1e6 * best, info.iterations,
                   br_error(&e, &h, n, truth));
            if (k == 0)
                first[c] = best / (info.iterations + 1);
            last[c] = best / (info.iterations + 1);
        }
        free(truth);
        free(src);
        free(dst);
    }
    printf("time per step (one pass over the points), t(n = 1e5) / t(n = 1e3):");
    for (int c = P2_COST_NONE; c <= P2_COST_GOLD; c++)
        printf(" %s %.0f%s", names[c], last[c] / first[c], c < P2_COST_GOLD ? "," : "\n");
    return 0;
}
