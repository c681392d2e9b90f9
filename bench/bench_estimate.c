/*
 * bench_estimate.c — the estimators alone: time per call of the 4-point
 * solve and of the DLT for n = 1e3 .. 1e6, the growth t(1e5) / t(1e3), and
 * the peak memory of a DLT at n = 1e6 against the bytes of its input; and
 * the DLT at n = 4 .. 20, where local optimisation calls it, before and
 * after the certified smallest pair (below).
 * Single thread; each figure is the best of several timed rounds.
 *
 *     bench_estimate [--base OLD/libp2geom.so]
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "bench_estimate.h"

static long maxrss_kb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss; /* kilobytes on Linux */
}

/* seconds per call of the DLT on n points, best of rounds of >= 0.1 s */
static double time_dlt(size_t n, const double *src, const double *dst)
{
    double best = INFINITY;
    for (int round = 0; round < 5; round++) {
        int calls = 0;
        double t0 = b_now(), t1;
        do {
            p2_mat3 e;
            if (p2_homography_dlt(&e, NULL, n, src, dst, NULL, 1e-12) != P2_OK)
                exit(1);
            calls++;
            t1 = b_now();
        } while (t1 - t0 < 0.1);
        best = fmin(best, (t1 - t0) / calls);
    }
    return best;
}

typedef int dlt_fn(p2_mat3 *, p2_dlt_info *, size_t, const double *, const double *,
                    const double *, double);

/*
 * The DLT at small n, three ways in one run, the rounds interleaved: without
 * an info struct (the smallest singular pair certified, no SVD), with one
 * (the singular values from LAPACK's dgesvd: the path every call took
 * before), and, given --base, the p2_homography_dlt of an older build
 * loaded beside this one (its internals are hidden, so they stay its own).
 */
static void small_dlt(b_rng *r, dlt_fn *base)
{
    printf("DLT at small n, us/call: certified | full SVD (ratio)%s\n",
           base ? " | --base build (ratio)" : "");
    for (size_t n = 4; n <= 20; n++) {
        double src[40], dst[40], best[3] = {INFINITY, INFINITY, INFINITY};
        p2_mat3 h = b_homography(r);
        b_problem(r, &h, n, src, dst, 0.5);
        /* 300 short rounds of 32 calls, interleaved: on a loaded machine
         * the best of many short rounds is the least disturbed */
        for (int round = 0; round < 300; round++)
            for (int way = 0; way < (base ? 3 : 2); way++) {
                p2_dlt_info info = {sizeof info, 0, 0, 0, 0};
                dlt_fn *f = way == 2 ? base : p2_homography_dlt;
                double t0 = b_now();
                for (int k = 0; k < 32; k++) {
                    p2_mat3 e;
                    if (f(&e, way == 1 ? &info : NULL, n, src, dst, NULL, 1e-12) != P2_OK)
                        exit(1);
                }
                best[way] = fmin(best[way], (b_now() - t0) / 32.0);
            }
        printf("  n = %-2zu %8.2f | %8.2f (%.2f)", n, 1e6 * best[0], 1e6 * best[1],
               best[0] / best[1]);
        if (base)
            printf(" | %8.2f (%.2f)", 1e6 * best[2], best[0] / best[2]);
        printf("\n");
    }
}

int main(int argc, char **argv)
{
    b_rng r = {7};
    long rss0 = maxrss_kb();
    const size_t nmax = 1000000;
    double *src = malloc(2 * nmax * sizeof *src), *dst = malloc(2 * nmax * sizeof *dst);
    if (!src || !dst)
        return 1;
    p2_mat3 h = b_homography(&r);
    b_problem(&r, &h, nmax, src, dst, 0.5);

    /* the 4-point solve over 1024 different quadruples */
    enum { NQ = 1024 };
    static double qs[NQ][8], qd[NQ][8];
    for (int k = 0; k < NQ; k++) {
        p2_mat3 g = b_homography(&r);
        b_problem(&r, &g, 4, qs[k], qd[k], 0.0);
    }
    double best4 = INFINITY, sink = 0;
    for (int round = 0; round < 5; round++) {
        long calls = 0;
        double t0 = b_now(), t1;
        do {
            for (int k = 0; k < NQ; k++) {
                p2_mat3 e;
                if (p2_homography_4pt(&e, qs[k], qd[k], 1e-12) == P2_OK)
                    sink += e.m[2][2];
            }
            calls += NQ;
            t1 = b_now();
        } while (t1 - t0 < 0.1);
        best4 = fmin(best4, (t1 - t0) / (double)calls);
    }
    printf("p2_homography_4pt            %10.1f ns/call\n", 1e9 * best4);

    double t3 = 0, t5 = 0;
    for (size_t n = 1000; n <= nmax; n *= 10) {
        double t = time_dlt(n, src, dst);
        if (n == 1000)
            t3 = t;
        if (n == 100000)
            t5 = t;
        printf("p2_homography_dlt n = %-7zu %10.1f us/call  %6.2f ns/point\n", n, 1e6 * t,
               1e9 * t / (double)n);
    }
    printf("growth t(1e5) / t(1e3)       %10.1f   (linear: 100)\n", t5 / t3);

    dlt_fn *base = NULL;
    if (argc == 3 && strcmp(argv[1], "--base") == 0) {
        void *lib = dlopen(argv[2], RTLD_NOW | RTLD_LOCAL);
        void *sym = lib ? dlsym(lib, "p2_homography_dlt") : NULL;
        if (!sym) {
            fprintf(stderr, "bench_estimate: %s\n", dlerror());
            return 1;
        }
        memcpy(&base, &sym, sizeof base); /* a function pointer from dlsym */
    }
    small_dlt(&r, base);

    /* peak memory: the process's maximum resident size, from before the
     * input was allocated to after a DLT at n = 1e6 */
    p2_mat3 e;
    if (p2_homography_dlt(&e, NULL, nmax, src, dst, NULL, 1e-12) != P2_OK)
        return 1;
    long rss1 = maxrss_kb();
    double input = 2.0 * 2.0 * (double)nmax * sizeof(double);
    printf("peak memory n = 1e6          %10.1f MB for %.1f MB of input: %.2f x\n",
           (double)(rss1 - rss0) / 1024.0, input / (1024.0 * 1024.0),
           (double)(rss1 - rss0) * 1024.0 / input);
    printf("RMS to the truth, n = 1e6, sigma 0.5 px: %.4f px\n", b_rms_to_truth(&e, &h, nmax, src));
    free(src);
    free(dst);
    return sink == 12345.0;
}
