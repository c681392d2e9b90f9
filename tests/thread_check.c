/*
 * thread_check.c — the library has no global state (p2geom(3)): T threads
 * run the same calls on the same shared, read-only inputs, each many
 * times, and every result is compared bit for bit with the one of a single
 * thread.  Under ThreadSanitizer (.ci/run) it also shows there is no race.
 *
 *     thread_check [THREADS [ROUNDS]]      (default 8 threads, 20 rounds)
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

#define NPTS 64

/* the shared inputs, written once before any thread starts */
static double src[2 * NPTS], dst[2 * NPTS], w[NPTS], ellipse[2 * NPTS];
static p2_mat3 h_true;

/* everything one round computes */
typedef struct result {
    p2_mat3 h_dlt, h_est, h_sim, conic, dual, mapped_conic;
    double mapped[2 * NPTS], rms[5], per_point[NPTS], src_hat[2 * NPTS];
    p2_decomposition sap;
    p2_refine_info info;
    size_t n_ideal;
    int rc[13];
} result;

static void one_round(result *r)
{
    memset(r, 0, sizeof *r);
    int k = 0;
    r->rc[k++] = p2_homography_dlt(&r->h_dlt, NULL, NPTS, src, dst, w, 1e-12);
    r->info.size = sizeof r->info;
    r->rc[k++] = p2_homography_estimate(&r->h_est, r->src_hat, &r->info, NPTS, src, dst,
                                        P2_COST_GOLD, NULL, 1e-12, NULL, 0);
    r->rc[k++] = p2_similarity_fit(&r->h_sim, NPTS, src, dst, w, P2_ORIENTATION_UNDEFINED, 1e-12);
    r->rc[k++] = p2_map_points(r->mapped, &r->n_ideal, NULL, &h_true, NPTS, src, 1e-12);
    for (int m = 0; m < 5; m++)
        r->rc[k++] = p2_residuals(&r->rms[m], m == 4 ? r->per_point : NULL, &r->h_est, NPTS,
                                  src, dst, r->src_hat, m);
    r->rc[k++] = p2_conic_fit(&r->conic, NPTS, ellipse, 1e-12);
    r->rc[k++] = p2_conic_dual(&r->dual, &r->conic);
    r->sap.size = sizeof r->sap;
    r->rc[k++] = p2_decompose_sap(&r->sap, &h_true, 1e-12);
    r->rc[k++] = p2_map_conic(&r->mapped_conic, &h_true, &r->conic, 1e-12);
}

typedef struct job {
    int rounds;
    const result *want;
    int mismatches;
} job;

static void *worker(void *arg)
{
    job *j = arg;
    result *r = malloc(sizeof *r);
    if (!r)
        return NULL;
    for (int i = 0; i < j->rounds; i++) {
        one_round(r);
        if (memcmp(r, j->want, sizeof *r) != 0)
            j->mismatches++;
    }
    free(r);
    return NULL;
}

int main(int argc, char **argv)
{
    int threads = argc > 1 ? atoi(argv[1]) : 8, rounds = argc > 2 ? atoi(argv[2]) : 20;
    if (threads < 1 || threads > 256 || rounds < 1)
        return 2;
    t_rng rng = {12};
    h_true = t_homography(&rng);
    for (int i = 0; i < NPTS; i++) {
        double x = t_uniform(&rng, -1, 1), y = t_uniform(&rng, -1, 1);
        const double *h = &h_true.m[0][0];
        double c = h[6] * x + h[7] * y + h[8];
        src[2 * i] = x;
        src[2 * i + 1] = y;
        dst[2 * i] = (h[0] * x + h[1] * y + h[2]) / c + 1e-3 * t_normal(&rng);
        dst[2 * i + 1] = (h[3] * x + h[4] * y + h[5]) / c + 1e-3 * t_normal(&rng);
        w[i] = t_uniform(&rng, 0.5, 1.5);
        double t = 6.283185307179586 * i / NPTS;
        ellipse[2 * i] = 3 + 2 * cos(t) + 1e-3 * t_normal(&rng);
        ellipse[2 * i + 1] = -1 + sin(t) + 1e-3 * t_normal(&rng);
    }
    result *want = malloc(sizeof *want);
    if (!want)
        return 2;
    one_round(want); /* one thread: the reference */
    for (int k = 0; k < 13; k++)
        if (want->rc[k] != P2_OK) {
            fprintf(stderr, "thread_check: call %d of the reference failed: %d\n", k, want->rc[k]);
            return 1;
        }
    pthread_t *tid = calloc((size_t)threads, sizeof *tid);
    job *jobs = calloc((size_t)threads, sizeof *jobs);
    if (!tid || !jobs)
        return 2;
    for (int t = 0; t < threads; t++) {
        jobs[t] = (job){rounds, want, 0};
        if (pthread_create(&tid[t], NULL, worker, &jobs[t]) != 0)
            return 2;
    }
    int bad = 0;
    for (int t = 0; t < threads; t++) {
        pthread_join(tid[t], NULL);
        bad += jobs[t].mismatches;
    }
    printf("thread_check: %d threads x %d rounds, %d results differ from one thread's\n",
           threads, rounds, bad);
    free(tid);
    free(jobs);
    free(want);
    return bad != 0;
}
