// bench_conic_opencv.cpp — the direct ellipse fit against OpenCV's
// cv::fitEllipseDirect (the same constrained problem) and cv::fitEllipse,
// ns per call on the same noisy points (rounded to float for OpenCV, which
// fits only float or integer points), and the agreement of the centres.
// Each figure is the median over the runs of the time of a run divided by
// its calls, the minimum in brackets.  Usage: bench_conic_opencv [runs]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "p2geom.h"

static volatile double sink;

struct timing {
    double median, min;
};

template <class F> static timing time_ns(F f, long calls, int runs)
{
    std::vector<double> t;
    for (int k = 0; k < runs; k++) {
        auto t0 = std::chrono::steady_clock::now();
        for (long r = 0; r < calls; r++)
            f(r);
        std::chrono::duration<double, std::nano> d = std::chrono::steady_clock::now() - t0;
        t.push_back(d.count() / (double)calls);
    }
    std::sort(t.begin(), t.end());
    return timing{t[t.size() / 2], t[0]};
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? std::atoi(argv[1]) : 15;
    if (runs <= 0)
        runs = 15;
    const int sets = 64;
    const int sizes[] = {20, 100, 1000};
    std::printf("ns per call, median [min]; ratios median/median [min/min]\n");
    std::printf("%-5s %20s %20s %16s %20s %16s  %s\n", "n", "p2_conic_fit_ellipse",
                "cv::fitEllipseDirect", "ratio", "cv::fitEllipse", "ratio", "max centre diff");
    for (int n : sizes) {
        std::vector<std::vector<cv::Point2d>> pts(sets);
        unsigned long long s = 42;
        auto uni = [&s]() {
            s = s * 6364136223846793005ull + 1442695040888963407ull;
            return (double)(s >> 11) / 9007199254740992.0;
        };
        for (int k = 0; k < sets; k++) {
            double cx = 100 + 50 * uni(), cy = 80 + 40 * uni(), a = 30 + 20 * uni(),
                   b = 10 + 10 * uni(), th = 3 * uni();
            for (int i = 0; i < n; i++) {
                double t = 6.283185307179586 * i / n;
                double u = a * std::cos(t), v = b * std::sin(t);
                pts[k].push_back(cv::Point2d(cx + std::cos(th) * u - std::sin(th) * v + 0.2 * (uni() - 0.5),
                                             cy + std::sin(th) * u + std::cos(th) * v + 0.2 * (uni() - 0.5)));
            }
        }
        /* OpenCV fits float (or int) points: the same points, rounded */
        std::vector<std::vector<cv::Point2f>> ptsf(sets);
        for (int k = 0; k < sets; k++)
            for (const cv::Point2d &q : pts[k])
                ptsf[k].push_back(cv::Point2f((float)q.x, (float)q.y));
        long r = 2000000 / (n * 10);
        timing ours = time_ns([&](long i) {
            const std::vector<cv::Point2d> &p = pts[i % sets];
            p2_mat3 c;
            if (p2_conic_fit_ellipse(&c, p.size(), &p[0].x, 1e-12) == P2_OK)
                sink = sink + c.m[0][0];
        }, r, runs);
        timing direct = time_ns([&](long i) {
            cv::RotatedRect e = cv::fitEllipseDirect(ptsf[i % sets]);
            sink = sink + e.center.x;
        }, r, runs);
        timing plain = time_ns([&](long i) {
            cv::RotatedRect e = cv::fitEllipse(ptsf[i % sets]);
            sink = sink + e.center.x;
        }, r, runs);
        double diff = 0;
        for (int k = 0; k < sets; k++) {
            p2_mat3 c;
            double q[5];
            int kind;
            if (p2_conic_fit_ellipse(&c, pts[k].size(), &pts[k][0].x, 1e-12) != P2_OK
                || p2_conic_axes(&kind, q, &c, 1e-12) != P2_OK)
                return 1;
            cv::RotatedRect e = cv::fitEllipseDirect(ptsf[k]);
            diff = std::fmax(diff, std::hypot(q[0] - e.center.x, q[1] - e.center.y));
        }
        std::printf("%-5d %10.1f [%7.1f] %10.1f [%7.1f] %6.2fx [%5.2fx] %10.1f [%7.1f] %6.2fx [%5.2fx]  %.2e\n",
                    n, ours.median, ours.min, direct.median, direct.min, ours.median / direct.median,
                    ours.min / direct.min, plain.median, plain.min, ours.median / plain.median,
                    ours.min / plain.min, diff);
    }
    return 0;
}
