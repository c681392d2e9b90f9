/*
 * bench_hierarchy — nanoseconds per call of p2_classify, p2_decompose_sap,
 * p2_decompose_pas and p2_affine_decompose on random homographies, with
 * p2_mat3_inverse as the peer measured in the same run.
 *
 * None of them may allocate: on glibc the program counts every malloc,
 * calloc and realloc made during the timed loops (the library's calls
 * resolve to the definitions below) and fails if there is one.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "p2geom.h"

#ifdef __GLIBC__
extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
static unsigned long n_alloc;
void *malloc(size_t n) { n_alloc++; return __libc_malloc(n); }
void *calloc(size_t m, size_t n) { n_alloc++; return __libc_calloc(m, n); }
void *realloc(void *p, size_t n) { n_alloc++; return __libc_realloc(p, n); }
#define ALLOC_COUNTED 1
#else
static unsigned long n_alloc;
#define ALLOC_COUNTED 0
#endif

#define N_MAT 1024
#define ROUNDS 2000

static p2_mat3 proj[N_MAT], aff[N_MAT];
static volatile double sink;

static double uniform(unsigned long long *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(*s >> 11) * 0x1.0p-53 * 2.0 - 1.0;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

enum { INVERSE, CLASSIFY, SAP, PAS, AFFINE, N_JOBS };
static const char *names[N_JOBS] = {"p2_mat3_inverse (peer)", "p2_classify", "p2_decompose_sap",
                                    "p2_decompose_pas", "p2_affine_decompose"};

static double run(int job)
{
    double acc = 0;
    int fails = 0;
    double t0 = now();
    for (int r = 0; r < ROUNDS; r++)
        for (int k = 0; k < N_MAT; k++) {
            int rc;
            switch (job) {
            case INVERSE: {
                p2_mat3 inv;
                rc = p2_mat3_inverse(&inv, &proj[k], 1e-12);
                acc += inv.m[0][0];
                break;
            }
            case CLASSIFY: {
                int c, o;
                rc = p2_classify(&c, &o, &proj[k], 1e-9);
                acc += c;
                break;
            }
            case SAP: case PAS: {
                p2_decomposition d;
                d.size = sizeof d;
                rc = job == SAP ? p2_decompose_sap(&d, &proj[k], 1e-12)
                                : p2_decompose_pas(&d, &proj[k], 1e-12);
                acc += d.s;
                break;
            }
            default: {
                p2_affine_parts p;
                p.size = sizeof p;
                rc = p2_affine_decompose(&p, &aff[k], 1e-12);
                acc += p.lambda1;
                break;
            }
            }
            fails += rc != P2_OK;
        }
    double t = now() - t0;
    sink = acc;
    if (fails) {
        fprintf(stderr, "%s failed %d times\n", names[job], fails);
        exit(1);
    }
    return 1e9 * t / ((double)ROUNDS * N_MAT);
}

int main(void)
{
    /* the counter sees calls made through the PLT */
    free(malloc(16));
    if (ALLOC_COUNTED && n_alloc == 0) {
        fprintf(stderr, "the allocation counter does not work\n");
        return 1;
    }
    unsigned long long s = 20261212;
    for (int k = 0; k < N_MAT; k++) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                proj[k].m[i][j] = (i == j) + 0.3 * uniform(&s);
                aff[k].m[i][j] = i == 2 ? (j == 2) : proj[k].m[i][j];
            }
    }
    double ns[N_JOBS];
    for (int rep = 0; rep < 2; rep++) /* the first pass warms up */
        for (int j = 0; j < N_JOBS; j++)
            ns[j] = run(j);
    unsigned long allocs = n_alloc;
    for (int j = 0; j < N_JOBS; j++)
        ns[j] = run(j);
    allocs = n_alloc - allocs;
    printf("%-24s %8s %8s\n", "function", "ns/call", "ratio");
    for (int j = 0; j < N_JOBS; j++)
        printf("%-24s %8.1f %8.2f\n", names[j], ns[j], ns[j] / ns[INVERSE]);
    if (ALLOC_COUNTED)
        printf("allocations during the timed loops: %lu\n", allocs);
    else
        printf("allocations not counted on this C library\n");
    return allocs == 0 ? 0 : 1;
}
