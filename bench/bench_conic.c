/*
 * bench_conic.c — ns per call of the conic toolkit, each against a peer
 * measured in the same run:
 *   the conic through 5 points      vs the null vector of the same 5 x 6
 *                                     system by LAPACKE_dgesvd;
 *   classification                  vs the eigenvalues alone by
 *                                     LAPACKE_dsyev (no class logic);
 *   conic-line intersection         vs the textbook quadratic in x + t d
 *                                     (no tolerance, no tangency test);
 * and, without a peer, the fits over 100 points and the conic-conic
 * intersection.  Each figure is the median over the runs of the time of a
 * run divided by its calls, the minimum in brackets; the ratios are
 * median/median and min/min.  Usage: bench_conic [runs]
 */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_common.h"
#include "p2geom.h"

#define N_INPUT 256

static uint64_t seed = 20261212;
static double uniform(double lo, double hi) { return bench_uniform(&seed, lo, hi); }

static volatile double sink;

static p2_vec3 pts[N_INPUT][5];
static p2_mat3 conics[N_INPUT];
static p2_vec3 lines[N_INPUT];
static double cloud[N_INPUT][200];

static void peer_svd_null(const p2_vec3 x[5])
{
    double a[30], s[6], u[1], vt[36], superb[5];
    for (int i = 0; i < 5; i++) {
        const double *p = x[i].v;
        double r[6] = {p[0] * p[0], p[0] * p[1], p[1] * p[1], p[0] * p[2], p[1] * p[2], p[2] * p[2]};
        for (int j = 0; j < 6; j++)
            a[i * 6 + j] = r[j];
    }
    if (LAPACKE_dgesvd(LAPACK_ROW_MAJOR, 'N', 'A', 5, 6, a, 6, s, u, 1, vt, 6, superb) == 0)
        sink += vt[35];
}

static void peer_eigenvalues(const p2_mat3 *c)
{
    double a[9], w[3];
    for (int i = 0; i < 9; i++)
        a[i] = c->m[i / 3][i % 3];
    if (LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'N', 'U', 3, a, 3, w) == 0)
        sink += w[0];
}

/* points x0 + t d of the line, (x0, d) from two points of l: the quadratic
 * A t^2 + 2 B t + C with A = d^T C d, ... solved by the textbook formula */
static void peer_line(const p2_mat3 *c, const p2_vec3 *l)
{
    const double *n = l->v;
    double x0[3] = {-n[0] * n[2], -n[1] * n[2], n[0] * n[0] + n[1] * n[1]};
    double d[3] = {-n[1], n[0], 0};
    double cx[3], cd[3];
    for (int i = 0; i < 3; i++) {
        cx[i] = c->m[i][0] * x0[0] + c->m[i][1] * x0[1] + c->m[i][2] * x0[2];
        cd[i] = c->m[i][0] * d[0] + c->m[i][1] * d[1] + c->m[i][2] * d[2];
    }
    double A = d[0] * cd[0] + d[1] * cd[1] + d[2] * cd[2];
    double B = x0[0] * cd[0] + x0[1] * cd[1] + x0[2] * cd[2];
    double C = x0[0] * cx[0] + x0[1] * cx[1] + x0[2] * cx[2];
    double disc = B * B - A * C;
    if (disc >= 0 && A != 0) {
        double t = (-B + sqrt(disc)) / A;
        sink += x0[0] + t * d[0];
    }
}

typedef void (*job)(int);

#define CALLS 20000 /* calls per run */

typedef struct { double median, min; } timing;

static timing time_ns(job f, long calls, int runs)
{
    double t[64];
    for (int k = 0; k < runs; k++) {
        double t0 = bench_now();
        for (long r = 0; r < calls; r++)
            f((int)(r % N_INPUT));
        t[k] = (bench_now() - t0) * 1e9 / (double)calls;
    }
    qsort(t, (size_t)runs, sizeof t[0], bench_cmp_double);
    timing out = {t[runs / 2], t[0]};
    return out;
}

static void j_five(int i)
{
    p2_mat3 c;
    if (p2_conic_through_points(&c, pts[i], 1e-12) == P2_OK)
        sink += c.m[0][0];
}
static void j_five_peer(int i) { peer_svd_null(pts[i]); }
static void j_classify(int i)
{
    int p, a;
    if (p2_conic_classify(&p, &a, &conics[i], 1e-12) == P2_OK)
        sink += a;
}
static void j_classify_peer(int i) { peer_eigenvalues(&conics[i]); }
static void j_line(int i)
{
    p2_vec3 x[2];
    int n;
    if (p2_conic_intersect_line(&n, x, &conics[i], &lines[i], 1e-12) == P2_OK)
        sink += n;
}
static void j_line_peer(int i) { peer_line(&conics[i], &lines[i]); }
static void j_fit(int i)
{
    p2_mat3 c;
    if (p2_conic_fit(&c, 100, cloud[i], 1e-12) == P2_OK)
        sink += c.m[0][0];
}
static void j_fit_ellipse(int i)
{
    p2_mat3 c;
    if (p2_conic_fit_ellipse(&c, 100, cloud[i], 1e-12) == P2_OK)
        sink += c.m[0][0];
}
static void j_intersect(int i)
{
    p2_vec3 x[4];
    int n, m[4];
    if (p2_conic_intersect(&n, x, m, &conics[i], &conics[(i + 1) % N_INPUT], 1e-9) == P2_OK)
        sink += n;
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 15;
    if (runs <= 0 || runs > 64)
        runs = 15;
    for (int i = 0; i < N_INPUT; i++) {
        for (int k = 0; k < 5; k++) {
            p2_vec3 x = {{uniform(-1, 1), uniform(-1, 1), 1}};
            pts[i][k] = x;
        }
        double p[5] = {uniform(-1, 1), uniform(-1, 1), uniform(0.5, 2), uniform(0.5, 2),
                       uniform(-1.5, 1.5)};
        if (p2_conic_from_axes(&conics[i], i % 2 ? P2_CONIC_ELLIPSE : P2_CONIC_HYPERBOLA, p)
            != P2_OK)
            return 1;
        p2_vec3 l = {{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}};
        lines[i] = l;
        for (int k = 0; k < 100; k++) {
            double t = 6.283185307179586 * k / 100.0;
            cloud[i][2 * k] = p[0] + p[2] * cos(t) + 0.01 * uniform(-1, 1);
            cloud[i][2 * k + 1] = p[1] + p[3] * sin(t) + 0.01 * uniform(-1, 1);
        }
    }
    struct {
        const char *name;
        job ours, peer;
        const char *peer_name;
        long div;
    } rows[] = {
        {"conic through 5 points", j_five, j_five_peer, "LAPACKE_dgesvd 5x6 null vector", 1},
        {"classification", j_classify, j_classify_peer, "LAPACKE_dsyev 3x3 eigenvalues", 1},
        {"conic-line intersection", j_line, j_line_peer, "textbook quadratic", 1},
        {"least-squares fit, n = 100", j_fit, NULL, NULL, 20},
        {"direct ellipse fit, n = 100", j_fit_ellipse, NULL, NULL, 20},
        {"conic-conic intersection", j_intersect, NULL, NULL, 4},
    };
    printf("%-28s %22s %16s  %s\n", "operation", "ns/call median [min]", "ratio [min]",
           "peer: ns/call median [min]");
    for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++) {
        long n = CALLS / rows[k].div;
        rows[k].ours(0); /* warm up */
        timing ours = time_ns(rows[k].ours, n, runs);
        printf("%-28s %12.1f [%7.1f]", rows[k].name, ours.median, ours.min);
        if (rows[k].peer) {
            timing peer = time_ns(rows[k].peer, n, runs);
            printf(" %7.2fx [%5.2fx]  %s: %.1f [%.1f]\n", ours.median / peer.median,
                   ours.min / peer.min, rows[k].peer_name, peer.median, peer.min);
        } else {
            printf("\n");
        }
    }
    return sink == 12345.678 ? 2 : 0;
}
