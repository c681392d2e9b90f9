/*
 * jacobi.c — Jacobi eigen-decompositions of symmetric matrices of at most
 * 6 x 6 (dense.h; the 3 x 3 and 6 x 6 of the conic files).  No
 * allocation, no LAPACK: every size here is fixed and at most 6.
 */
#include <string.h>

#include "dense.h"

void p2__jacobi(int n, double *a, double *w, double *v)
{
#define A(i, j) a[(i) * n + (j)]
#define V(i, j) v[(i) * n + (j)]
    double fro = 0.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            V(i, j) = i == j ? 1.0 : 0.0;
            fro += A(i, j) * A(i, j);
        }
    for (int sweep = 0; sweep < 100; sweep++) {
        /* done when the off-diagonal part is below rounding of |A|_F: the
         * eigenvalues are then exact to a few eps |A|_F */
        double off = 0.0;
        for (int p = 0; p < n; p++)
            for (int q = p + 1; q < n; q++)
                off += A(p, q) * A(p, q);
        if (off == 0.0 || off <= 1e-36 * fro)
            break;
        for (int p = 0; p < n; p++)
            for (int q = p + 1; q < n; q++) {
                double apq = A(p, q);
                if (apq == 0.0)
                    continue;
                double app = A(p, p), aqq = A(q, q), g = 100.0 * fabs(apq);
                /* negligible against both diagonal entries: exactly zero */
                if (sweep > 3 && fabs(app) + g == fabs(app) && fabs(aqq) + g == fabs(aqq)) {
                    A(p, q) = A(q, p) = 0.0;
                    continue;
                }
                /* the rotation J^T A J that zeroes a_pq: t = tan(phi) is the
                 * smaller root of t^2 + 2 theta t - 1 = 0 */
                double theta = (aqq - app) / (2.0 * apq), t;
                if (fabs(theta) > 1e150)
                    t = 0.5 / theta;
                else
                    t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < n; k++) {
                    double akp = A(k, p), akq = A(k, q);
                    A(k, p) = c * akp - s * akq;
                    A(k, q) = s * akp + c * akq;
                }
                for (int k = 0; k < n; k++) {
                    double apk = A(p, k), aqk = A(q, k);
                    A(p, k) = c * apk - s * aqk;
                    A(q, k) = s * apk + c * aqk;
                }
                A(p, q) = A(q, p) = 0.0;
                for (int k = 0; k < n; k++) {
                    double vkp = V(k, p), vkq = V(k, q);
                    V(k, p) = c * vkp - s * vkq;
                    V(k, q) = s * vkp + c * vkq;
                }
            }
    }
    for (int i = 0; i < n; i++)
        w[i] = A(i, i);
    /* sort by decreasing magnitude (selection sort, n <= 6) */
    for (int i = 0; i < n; i++) {
        int best = i;
        for (int k = i + 1; k < n; k++)
            if (fabs(w[k]) > fabs(w[best]))
                best = k;
        if (best != i) {
            double t = w[i];
            w[i] = w[best];
            w[best] = t;
            for (int k = 0; k < n; k++) {
                t = V(k, i);
                V(k, i) = V(k, best);
                V(k, best) = t;
            }
        }
    }
#undef A
#undef V
}

void p2__sym3_eigen(double w[3], double v[3][3], double a[3][3])
{
    double b[9];
    memcpy(b, a, sizeof b);
    p2__jacobi(3, b, w, &v[0][0]);
}
