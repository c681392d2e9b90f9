/*
 * bench_map.c — time per call of the 3x3 routines, the point and line
 * functions and the maps, and the batch map of 10^3 and 10^6 points against
 * a memcpy of the same bytes measured in the same run.
 *
 *   bench_map [runs]        (default 15 runs; median and minimum reported)
 *
 * Each figure is the median (and minimum) over the runs of the time of one
 * run divided by the calls it made.  The batch ratio "x memcpy" is the map's
 * median over memcpy's median (and min over min): 16 bytes are read and 16
 * written per point in both.  bench_map_opencv adds cv::perspectiveTransform.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "p2geom.h"
#include "bench_common.h"

#define MAX_RUNS 101

static volatile double sink;
static int failures;

static void check(int rc)
{
    if (rc != P2_OK)
        failures++;
}

typedef void (*bench_fn)(long reps);

static p2_mat3 H = {{{1.707, 0.586, 1.0}, {2.707, 8.242, 2.0}, {1.0, 2.0, 1.0}}}; /* ex. 2.15 */
static p2_mat3 C = {{{1, 0, -0.5}, {0, 2, 0.25}, {-0.5, 0.25, -3}}};
static p2_vec3 X = {{0.3, -0.7, 1.2}}, Y = {{1.1, 0.4, 0.9}}, Z = {{-0.2, 0.5, 1.0}};
static p2_vec3 L = {{0.6, 0.8, -2.0}}, M = {{-0.3, 1.0, 0.5}};

#define SCALAR_BENCH(name, stmt)                                  \
    static void name(long reps)                                   \
    {                                                             \
        for (long k = 0; k < reps; k++) {                         \
            stmt;                                                 \
        }                                                         \
    }

SCALAR_BENCH(b_mul, { p2_mat3 r; check(p2_mat3_mul(&r, &H, &H)); sink = r.m[1][1]; })
SCALAR_BENCH(b_det, { double d; check(p2_mat3_det(&d, &H)); sink = d; })
SCALAR_BENCH(b_inverse, { p2_mat3 r; check(p2_mat3_inverse(&r, &H, 1e-12)); sink = r.m[1][1]; })
SCALAR_BENCH(b_normalize, { p2_mat3 r; check(p2_mat3_normalize(&r, &H)); sink = r.m[1][1]; })
SCALAR_BENCH(b_join, { p2_vec3 r; check(p2_join(&r, &X, &Y, 1e-12)); sink = r.v[0]; })
SCALAR_BENCH(b_meet, { p2_vec3 r; check(p2_meet(&r, &L, &M, 1e-12)); sink = r.v[0]; })
SCALAR_BENCH(b_pnorm, { p2_vec3 r; check(p2_point_normalize(&r, &X, 1e-12)); sink = r.v[0]; })
SCALAR_BENCH(b_lnorm, { p2_vec3 r; check(p2_line_normalize(&r, &L, 1e-12)); sink = r.v[0]; })
SCALAR_BENCH(b_incident, { int on; check(p2_incident(&on, &X, &L, 1e-12)); sink = on; })
SCALAR_BENCH(b_collinear, { int on; check(p2_collinear(&on, &X, &Y, &Z, 1e-12)); sink = on; })
SCALAR_BENCH(b_distance, { double d; check(p2_point_line_distance(&d, &X, &L, 1e-12)); sink = d; })
SCALAR_BENCH(b_angle, { double d; check(p2_line_angle(&d, &L, &M, 1e-12)); sink = d; })
SCALAR_BENCH(b_parallel, { p2_vec3 r; check(p2_line_parallel_through(&r, &L, &X, 1e-12)); sink = r.v[0]; })
SCALAR_BENCH(b_map_point, { p2_vec3 r; check(p2_map_point(&r, &H, &X, 1e-12)); sink = r.v[0]; })
SCALAR_BENCH(b_map_line, { p2_vec3 r; check(p2_map_line(&r, &H, &L, 1e-12)); sink = r.v[0]; })
SCALAR_BENCH(b_map_conic, { p2_mat3 r; check(p2_map_conic(&r, &H, &C, 1e-12)); sink = r.m[0][0]; })
SCALAR_BENCH(b_map_dual, { p2_mat3 r; check(p2_map_dual_conic(&r, &H, &C)); sink = r.m[0][0]; })

/* median and minimum of the seconds per call of runs runs of reps calls */
static void time_fn(double *median, double *min, bench_fn f, long reps, int runs)
{
    double t[MAX_RUNS];
    f(reps); /* warm up */
    for (int r = 0; r < runs; r++) {
        double t0 = bench_now();
        f(reps);
        t[r] = (bench_now() - t0) / (double)reps;
    }
    qsort(t, (size_t)runs, sizeof t[0], bench_cmp_double);
    *median = t[runs / 2];
    *min = t[0];
}

/* the batches */
static size_t batch_n;
static double *batch_in, *batch_out, *batch_hom_in, *batch_hom_out;
static unsigned char *batch_flags;

static void b_memcpy(long reps)
{
    for (long k = 0; k < reps; k++) {
        memcpy(batch_out, batch_in, 2 * batch_n * sizeof(double));
        sink = batch_out[batch_n];
    }
}

static void b_map_points(long reps)
{
    for (long k = 0; k < reps; k++) {
        size_t n_ideal;
        check(p2_map_points(batch_out, &n_ideal, NULL, &H, batch_n, batch_in, 1e-12));
        sink = batch_out[batch_n] + (double)n_ideal;
    }
}

static void b_map_points_flags(long reps)
{
    for (long k = 0; k < reps; k++) {
        size_t n_ideal;
        check(p2_map_points(batch_out, &n_ideal, batch_flags, &H, batch_n, batch_in, 1e-12));
        sink = batch_out[batch_n] + (double)n_ideal;
    }
}

/* the one-pass batch: finiteness flagged per point in the map's loop */
static void b_map_points_flagged(long reps)
{
    for (long k = 0; k < reps; k++) {
        size_t n_flagged;
        check(p2_map_points_flagged(batch_out, &n_flagged, batch_flags, &H, batch_n, batch_in,
                                    1e-12));
        sink = batch_out[batch_n] + (double)n_flagged;
    }
}

static void b_memcpy_h(long reps)
{
    for (long k = 0; k < reps; k++) {
        memcpy(batch_hom_out, batch_hom_in, 3 * batch_n * sizeof(double));
        sink = batch_hom_out[batch_n];
    }
}

static void b_map_points_h(long reps)
{
    for (long k = 0; k < reps; k++) {
        check(p2_map_points_h(batch_hom_out, &H, batch_n, batch_hom_in));
        sink = batch_hom_out[batch_n];
    }
}

static void print_row(const char *name, double med, double min)
{
    printf("  %-34s %10.1f ns/call  (min %10.1f)\n", name, med * 1e9, min * 1e9);
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 15;
    if (runs < 1 || runs > MAX_RUNS)
        runs = 15;
    printf("p2geom %s, %d runs, median (min)\n\nfixed-size routines\n", p2_version(), runs);
    const struct { const char *name; bench_fn f; } fixed[] = {
        {"p2_mat3_mul", b_mul},
        {"p2_mat3_det", b_det},
        {"p2_mat3_inverse", b_inverse},
        {"p2_mat3_normalize", b_normalize},
        {"p2_join", b_join},
        {"p2_meet", b_meet},
        {"p2_point_normalize", b_pnorm},
        {"p2_line_normalize", b_lnorm},
        {"p2_incident", b_incident},
        {"p2_collinear", b_collinear},
        {"p2_point_line_distance", b_distance},
        {"p2_line_angle", b_angle},
        {"p2_line_parallel_through", b_parallel},
        {"p2_map_point", b_map_point},
        {"p2_map_line", b_map_line},
        {"p2_map_conic", b_map_conic},
        {"p2_map_dual_conic", b_map_dual},
    };
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++) {
        double med, min;
        time_fn(&med, &min, fixed[i].f, 200000, runs);
        print_row(fixed[i].name, med, min);
    }

    const size_t sizes[] = {1000, 1000000};
    for (size_t s = 0; s < 2; s++) {
        batch_n = sizes[s];
        long reps = batch_n < 10000 ? 20000 : 20;
        batch_in = malloc(2 * batch_n * sizeof(double));
        batch_out = malloc(2 * batch_n * sizeof(double));
        batch_hom_in = malloc(3 * batch_n * sizeof(double));
        batch_hom_out = malloc(3 * batch_n * sizeof(double));
        batch_flags = malloc(batch_n);
        if (!batch_in || !batch_out || !batch_hom_in || !batch_hom_out || !batch_flags)
            return 2;
        uint64_t seed = 12;
        for (size_t i = 0; i < 2 * batch_n; i++)
            batch_in[i] = bench_uniform(&seed, 0.0, 1000.0);
        for (size_t i = 0; i < 3 * batch_n; i++)
            batch_hom_in[i] = bench_uniform(&seed, 0.0, 1000.0);
        memcpy(batch_out, batch_in, 2 * batch_n * sizeof(double));

        double m_cpy, n_cpy, m_map, n_map, m_flag, n_flag, m_one, n_one, m_cpyh, n_cpyh, m_h, n_h;
        time_fn(&m_cpy, &n_cpy, b_memcpy, reps, runs);
        time_fn(&m_map, &n_map, b_map_points, reps, runs);
        time_fn(&m_flag, &n_flag, b_map_points_flags, reps, runs);
        time_fn(&m_one, &n_one, b_map_points_flagged, reps, runs);
        time_fn(&m_cpyh, &n_cpyh, b_memcpy_h, reps, runs);
        time_fn(&m_h, &n_h, b_map_points_h, reps, runs);
        double per = 1e9 / (double)batch_n;
        printf("\n%zu points (%zu bytes in, %zu out)\n", batch_n,
               2 * batch_n * sizeof(double), 2 * batch_n * sizeof(double));
        printf("  %-34s %10.3f ns/point (min %8.3f)\n", "memcpy (n,2)", m_cpy * per, n_cpy * per);
        printf("  %-34s %10.3f ns/point (min %8.3f)  %.2fx memcpy (min/min %.2fx)\n",
               "p2_map_points", m_map * per, n_map * per, m_map / m_cpy, n_map / n_cpy);
        printf("  %-34s %10.3f ns/point (min %8.3f)  %.2fx memcpy (min/min %.2fx)\n",
               "p2_map_points + flags", m_flag * per, n_flag * per, m_flag / m_cpy,
               n_flag / n_cpy);
        printf("  %-34s %10.3f ns/point (min %8.3f)  %.2fx memcpy (min/min %.2fx)\n",
               "p2_map_points_flagged (one pass)", m_one * per, n_one * per, m_one / m_cpy,
               n_one / n_cpy);
        printf("  %-34s %10.3f ns/point (min %8.3f)\n", "memcpy (n,3)", m_cpyh * per, n_cpyh * per);
        printf("  %-34s %10.3f ns/point (min %8.3f)  %.2fx memcpy (min/min %.2fx)\n",
               "p2_map_points_h", m_h * per, n_h * per, m_h / m_cpyh, n_h / n_cpyh);
        free(batch_in);
        free(batch_out);
        free(batch_hom_in);
        free(batch_hom_out);
        free(batch_flags);
    }
    if (failures) {
        fprintf(stderr, "%d calls failed\n", failures);
        return 1;
    }
    return 0;
}
