/*
 * robust_sprt.c — the sequential probability ratio test that rejects bad
 * hypotheses after a few matches instead of all n (Matas and Chum,
 * "Randomized RANSAC with sequential probability ratio test", 2005, and
 * "Optimal randomized RANSAC", 2008).
 *
 * With C = (1 - d) log((1 - d)/(1 - e)) + d log(d / e) the information one
 * match brings on average against a bad model, the threshold A minimising
 * the expected time per sample solves A = K + 1 + log A, K = t_M C / m_S,
 * t_M the time of a minimal solve in match verifications and m_S = 1 model
 * per sample; A_0 = K + 1 and the fixed-point iteration converge in a few
 * steps.  d is re-estimated from the models the test rejects.
 */
#include <math.h>

#include "robust.h"

#define DELTA_START 0.01   /* a bad model's inlier ratio before any is seen */
#define DELTA_MIN 1e-4
#define MODEL_TIME 20.0    /* t_M: a 4-point solve and its checks, in verifications */
#define REESTIMATE 16      /* rejections between two estimates of d */

static void threshold(p2__sprt *t)
{
    double d = t->delta, e = t->eps;
    t->on = e > d && e < 1.0;
    if (!t->on)
        return;
    t->step_in = log(d / e);
    t->step_out = log((1.0 - d) / (1.0 - e));
    double c = (1.0 - d) * t->step_out + d * t->step_in;
    double k = MODEL_TIME * c, a = k + 1.0;
    for (int i = 0; i < 10; i++)
        a = k + 1.0 + log(a);
    t->log_a = log(a);
}

void p2__sprt_init(p2__sprt *t)
{
    t->on = 0;
    t->delta = DELTA_START;
    t->eps = 0.0;
    t->tested = t->found = 0.0;
    t->rejected = 0;
    t->step_in = t->step_out = t->log_a = 0.0;
}

void p2__sprt_good(p2__sprt *t, double eps)
{
    t->eps = eps;
    threshold(t);
}

void p2__sprt_reject(p2__sprt *t, size_t tested, size_t found)
{
    t->tested += (double)tested;
    t->found += (double)found;
    if (++t->rejected % REESTIMATE == 0) {
        double d = t->found / t->tested;
        t->delta = d > DELTA_MIN ? d : DELTA_MIN;
        threshold(t);
    }
}

double p2__sprt_keep(const p2__sprt *t)
{
    return t->on ? 1.0 - exp(-t->log_a) : 1.0;
}
