/* refine_lm.c — the small dense algebra of the refinement (refine.c). */
#include <string.h>

#include "refine_lm.h"

static void mul3(double out[9], const double a[9], const double b[9])
{
    double c[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    memcpy(out, c, sizeof c);
}

void p2__frame_apply(double out[9], const double h[9], const struct p2__frame *f, int back)
{
    const double *c1 = f->c1, *c2 = f->c2;
    double s1 = f->s1, s2 = f->s2, left[9], right[9];
    if (!back) {
        /* T2 = [s2 0 -s2 c2x; 0 s2 -s2 c2y; 0 0 1], T1^-1 = [1/s1 0 c1x; ...] */
        double l[9] = {s2, 0, -s2 * c2[0], 0, s2, -s2 * c2[1], 0, 0, 1};
        double r[9] = {1 / s1, 0, c1[0], 0, 1 / s1, c1[1], 0, 0, 1};
        memcpy(left, l, sizeof l);
        memcpy(right, r, sizeof r);
    } else {
        double l[9] = {1 / s2, 0, c2[0], 0, 1 / s2, c2[1], 0, 0, 1};
        double r[9] = {s1, 0, -s1 * c1[0], 0, s1, -s1 * c1[1], 0, 0, 1};
        memcpy(left, l, sizeof l);
        memcpy(right, r, sizeof r);
    }
    double t[9];
    mul3(t, h, right);
    mul3(out, left, t);
}

void p2__tangent_at(struct p2__tangent *t, const double h[9])
{
    int k = 0;
    for (int i = 1; i < 9; i++)
        if (fabs(h[i]) > fabs(h[k]))
            k = i;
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
        if (!(d > 64.0 * DBL_EPSILON * big))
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
