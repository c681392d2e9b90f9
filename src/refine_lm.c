/* refine_lm.c — the small dense algebra of the refinement (refine.c). */
#include <string.h>

#include "refine_lm.h"

void p2__tangent_at(struct p2__tangent *t, const double h[9])
{
    int k = p2__argmax_abs(h, 9);
    /* w = h + sign(h_k) e_k avoids cancellation; |w|^2 = 2 (1 + |h_k|) */
    memcpy(t->w, h, sizeof t->w);
    t->w[k] += h[k] < 0 ? -1.0 : 1.0;
    double w2 = 0;
    for (int i = 0; i < 9; i++)
        w2 += t->w[i] * t->w[i];
    t->beta = 2.0 / w2;
    t->k = k;
}

/* y = Q x */
static void reflect(double y[9], const struct p2__tangent *t, const double x[9])
{
    double d = 0;
    for (int i = 0; i < 9; i++)
        d += t->w[i] * x[i];
    d *= t->beta;
    for (int i = 0; i < 9; i++)
        y[i] = x[i] - d * t->w[i];
}

void p2__tangent_project(double a8[64], double g8[8], const struct p2__tangent *t,
                         const double a9[81], const double g9[9])
{
    double qa[81], qaq[81], col[9], out[9];
    /* Q a (columns), then (Q a) Q = (Q (Q a)^T)^T, a symmetric */
    for (int j = 0; j < 9; j++) {
        for (int i = 0; i < 9; i++)
            col[i] = a9[9 * i + j];
        reflect(out, t, col);
        for (int i = 0; i < 9; i++)
            qa[9 * i + j] = out[i];
    }
    for (int i = 0; i < 9; i++) {
        reflect(out, t, qa + 9 * i); /* row i of Q a, reflected = row i of Q a Q */
        memcpy(qaq + 9 * i, out, sizeof out);
    }
    int k = t->k;
    for (int i = 0, p = 0; i < 9; i++) {
        if (i == k)
            continue;
        for (int j = 0, q = 0; j < 9; j++) {
            if (j == k)
                continue;
            a8[8 * p + q] = qaq[9 * i + j];
            q++;
        }
        p++;
    }
    p2__tangent_vec(g8, t, g9);
}

void p2__tangent_vec(double g8[8], const struct p2__tangent *t, const double g9[9])
{
    double out[9];
    reflect(out, t, g9);
    for (int i = 0, p = 0; i < 9; i++)
        if (i != t->k)
            g8[p++] = out[i];
}

void p2__tangent_lift(double dh[9], const struct p2__tangent *t, const double d8[8])
{
    double z[9];
    for (int i = 0, p = 0; i < 9; i++)
        z[i] = i == t->k ? 0.0 : d8[p++];
    reflect(dh, t, z);
}

int p2__spd_solve(double *x, const double *a, const double *b, int m)
{
    double l[81], y[9];
    double big = 0;
    for (int i = 0; i < m; i++)
        big = fmax(big, a[m * i + i]);
    if (!(big > 0) || !isfinite(big))
        return 0;
    for (int j = 0; j < m; j++) {
        double d = a[m * j + j];
        for (int p = 0; p < j; p++)
            d -= l[m * j + p] * l[m * j + p];
        if (!(d > P2_ROUND_PIVOT * big))
            return 0;
        d = sqrt(d);
        l[m * j + j] = d;
        for (int i = j + 1; i < m; i++) {
            double s = a[m * i + j];
            for (int p = 0; p < j; p++)
                s -= l[m * i + p] * l[m * j + p];
            l[m * i + j] = s / d;
        }
    }
    for (int i = 0; i < m; i++) {
        double s = b[i];
        for (int p = 0; p < i; p++)
            s -= l[m * i + p] * y[p];
        y[i] = s / l[m * i + i];
    }
    for (int i = m - 1; i >= 0; i--) {
        double s = y[i];
        for (int p = i + 1; p < m; p++)
            s -= l[m * p + i] * x[p];
        x[i] = s / l[m * i + i];
    }
    return 1;
}
