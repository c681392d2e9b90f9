// bench_robust_opencv.cpp — robust homographies against OpenCV in the same
// run, single thread: p2_homography_robust (each score) against
// cv::findHomography with RANSAC, USAC_DEFAULT, USAC_MAGSAC, USAC_ACCURATE,
// all with the same threshold (3 px) and confidence (0.999); OpenCV with a
// cap of 10000 samples, p2 with its defaults (a cap of 100000, which the
// confidence ends before on this grid, and the robust final fit).
//
// Data: n matches in a 1000-pixel image, H with a moderate perspective, a
// share of the matches replaced by uniform points (outliers), sigma = 1 px
// Gaussian noise on the inliers' second image.  Per configuration and
// method over S seeds (argv[1], default 100; argv[2] and argv[3], if given,
// restrict the run to one n and one outlier share): the median time (of a
// seed: the best of 3 calls on the same data, for every method), the median
// RMS of |H^ x - H x| over the true inliers and its ratio to the
// maximum-likelihood bound sigma sqrt(8 / n_in), the mean precision and
// recall of the inlier mask, and the failure rate (no H, or RMS > 5 px).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

extern "C" {
#include "bench_common.h"
#include "p2geom.h"
}

static const double SIZE = 1000.0, SIGMA = 1.0, THRESHOLD = 3.0, FAIL_RMS = 5.0;
static const int REPEAT = 3; /* timed calls per method and seed; the best counts */

struct problem {
    p2_mat3 h;
    std::vector<double> src, dst;
    std::vector<unsigned char> truth;
    size_t in;
};

static double normal(uint64_t *s)
{
    double u = bench_uniform(s, 1.1102230246251565e-16, 1.0), v = bench_uniform(s, 0.0, 1.0);
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
}

static void map(double *out, const p2_mat3 &h, const double *x)
{
    double w = h.m[2][0] * x[0] + h.m[2][1] * x[1] + h.m[2][2];
    out[0] = (h.m[0][0] * x[0] + h.m[0][1] * x[1] + h.m[0][2]) / w;
    out[1] = (h.m[1][0] * x[0] + h.m[1][1] * x[1] + h.m[1][2]) / w;
}

static problem make(uint64_t seed, size_t n, double outliers)
{
    uint64_t s = seed * 7919 + n * 31 + (uint64_t)(outliers * 100);
    problem p;
    p2_mat3 h = {{{1 + 0.1 * bench_uniform(&s, -1, 1), 0.1 * bench_uniform(&s, -1, 1), 50 * bench_uniform(&s, -1, 1)},
                  {0.1 * bench_uniform(&s, -1, 1), 1 + 0.1 * bench_uniform(&s, -1, 1), 50 * bench_uniform(&s, -1, 1)},
                  {2e-4 * bench_uniform(&s, -1, 1), 2e-4 * bench_uniform(&s, -1, 1), 1}}};
    p.h = h;
    p.src.resize(2 * n);
    p.dst.resize(2 * n);
    p.truth.resize(n);
    p.in = 0;
    for (size_t i = 0; i < n; i++) {
        double *x = &p.src[2 * i], *y = &p.dst[2 * i];
        x[0] = bench_uniform(&s, 0, SIZE);
        x[1] = bench_uniform(&s, 0, SIZE);
        p.truth[i] = bench_uniform(&s, 0, 1) >= outliers;
        if (p.truth[i]) {
            map(y, h, x);
            y[0] += SIGMA * normal(&s);
            y[1] += SIGMA * normal(&s);
            p.in++;
        } else {
            y[0] = bench_uniform(&s, 0, SIZE);
            y[1] = bench_uniform(&s, 0, SIZE);
        }
    }
    return p;
}

struct result {
    double time, rms, precision, recall;
    int failed;
};

static result judge(const problem &p, int ok, const p2_mat3 &e, const unsigned char *mask,
                    double time)
{
    result r = {time, INFINITY, 0, 0, 1};
    if (!ok)
        return r;
    double s = 0;
    size_t tp = 0, fp = 0, n = p.truth.size();
    for (size_t i = 0; i < n; i++) {
        tp += mask[i] && p.truth[i];
        fp += mask[i] && !p.truth[i];
        if (!p.truth[i])
            continue;
        double a[2], b[2];
        map(a, e, &p.src[2 * i]);
        map(b, p.h, &p.src[2 * i]);
        s += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
    }
    r.rms = std::sqrt(s / (double)p.in);
    r.precision = tp + fp ? (double)tp / (double)(tp + fp) : 0;
    r.recall = (double)tp / (double)p.in;
    r.failed = !(r.rms <= FAIL_RMS);
    return r;
}

static result run_p2(const problem &p, int scoring, std::vector<unsigned char> &mask,
                     std::vector<char> &work)
{
    size_t n = p.truth.size();
    p2_robust_options o = {sizeof o, 0, 0, 0, 0, 0, 0, NULL, 0};
    o.scoring = scoring;
    size_t bytes;
    if (p2_robust_work_size(&bytes, n, &o) != P2_OK)
        std::abort();
    work.resize(bytes);
    p2_mat3 e;
    double t0 = bench_now();
    int rc = p2_homography_robust(&e, NULL, mask.data(), n, p.src.data(), p.dst.data(),
                                  THRESHOLD, &o, work.data(), bytes);
    double t = bench_now() - t0;
    return judge(p, rc == P2_OK, e, mask.data(), t);
}

static result run_cv(const problem &p, int method, std::vector<unsigned char> &mask)
{
    size_t n = p.truth.size();
    std::vector<cv::Point2d> s(n), d(n);
    for (size_t i = 0; i < n; i++) {
        s[i] = cv::Point2d(p.src[2 * i], p.src[2 * i + 1]);
        d[i] = cv::Point2d(p.dst[2 * i], p.dst[2 * i + 1]);
    }
    cv::Mat m;
    double t0 = bench_now();
    cv::Mat h = cv::findHomography(s, d, method, THRESHOLD, m, 10000, 0.999);
    double t = bench_now() - t0;
    p2_mat3 e;
    int ok = !h.empty();
    std::fill(mask.begin(), mask.end(), 0);
    if (ok) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                e.m[i][j] = h.at<double>(i, j);
        for (size_t i = 0; i < n && !m.empty(); i++)
            mask[i] = m.at<unsigned char>((int)i);
    }
    return judge(p, ok, e, mask.data(), t);
}

static double median(std::vector<double> v)
{
    if (v.empty())
        return NAN;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int main(int argc, char **argv)
{
    cv::setNumThreads(1);
    int seeds = argc > 1 ? std::atoi(argv[1]) : 100;
    static const size_t sizes[] = {200, 1000, 5000};
    static const double ratios[] = {0.3, 0.5, 0.8};
    struct method { const char *name; int p2, code; };
    static const method methods[] = {
        {"p2 MSAC", 1, P2_SCORE_MSAC},       {"p2 COUNT", 1, P2_SCORE_COUNT},
        {"p2 MAGSAC", 1, P2_SCORE_MAGSAC},   {"cv RANSAC", 0, cv::RANSAC},
        {"cv USAC_DEFAULT", 0, cv::USAC_DEFAULT}, {"cv USAC_MAGSAC", 0, cv::USAC_MAGSAC},
        {"cv USAC_ACCURATE", 0, cv::USAC_ACCURATE}};
    const int nm = sizeof methods / sizeof methods[0];
    std::printf("# %d seeds, threshold %g px, sigma %g px, confidence 0.999, cv cap 10000, 1 thread\n",
                seeds, THRESHOLD, SIGMA);
    std::printf("%-5s %-4s %-17s %10s %8s %9s %8s %8s %6s %9s\n", "n", "out", "method",
                "median_ms", "x_RANSAC", "RMS_px", "RMS/bnd", "prec", "recall", "fail_%");
    std::vector<char> work;
    size_t only_n = argc > 2 ? (size_t)std::atol(argv[2]) : 0;
    double only_out = argc > 3 ? std::atof(argv[3]) : -1;
    for (size_t n : sizes)
        for (double out : ratios) {
            if ((only_n && n != only_n) || (only_out >= 0 && std::fabs(out - only_out) > 1e-9))
                continue;
            std::vector<unsigned char> mask(n);
            std::vector<std::vector<double>> times(nm), rms(nm), ratio(nm);
            std::vector<double> prec(nm), rec(nm);
            std::vector<int> fails(nm);
            for (int sd = 0; sd < seeds; sd++) {
                problem p = make((uint64_t)sd, n, out);
                double bound = SIGMA * std::sqrt(8.0 / (double)p.in);
                for (int k = 0; k < nm; k++) {
                    /* the best of REPEAT calls on the same data (the
                     * result judged is the last's): less of other load in
                     * the figure */
                    result r;
                    double best = INFINITY;
                    for (int rep = 0; rep < REPEAT; rep++) {
                        r = methods[k].p2 ? run_p2(p, methods[k].code, mask, work)
                                          : run_cv(p, methods[k].code, mask);
                        best = std::min(best, r.time);
                    }
                    r.time = best;
                    times[k].push_back(r.time);
                    fails[k] += r.failed;
                    if (!r.failed) {
                        rms[k].push_back(r.rms);
                        ratio[k].push_back(r.rms / bound);
                        prec[k] += r.precision;
                        rec[k] += r.recall;
                    }
                }
            }
            double t_ransac = median(times[3]);
            for (int k = 0; k < nm; k++) {
                int good = seeds - fails[k];
                double t = median(times[k]);
                std::printf("%-5zu %-4.0f %-17s %10.3f %8.2f %9.4f %8.3f %8.4f %6.4f %9.1f\n", n,
                            100 * out, methods[k].name, 1e3 * t, t / t_ransac, median(rms[k]),
                            median(ratio[k]), good ? prec[k] / good : NAN,
                            good ? rec[k] / good : NAN, 100.0 * fails[k] / seeds);
            }
            std::fflush(stdout);
        }
    return 0;
}
