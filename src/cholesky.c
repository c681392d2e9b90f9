/* cholesky.c — the Cholesky solve of small symmetric positive definite
 * systems (dense.h). */
#include "dense.h"

/* Solve a x = b for a symmetric positive definite m x m (m <= 9) by
 * Cholesky; 0 when a is not positive definite to rounding. */
int p2__spd_solve(double *x, const double *a, const double *b, int m)
{
    double l[81], y[9];
    double big = p2__max_diag(a, m);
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
