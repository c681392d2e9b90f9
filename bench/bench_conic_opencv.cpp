// bench_conic_opencv.cpp — the direct ellipse fit against OpenCV's
// cv::fitEllipseDirect (the same constrained problem) and cv::fitEllipse,
// ns per call on the same noisy points (rounded to float for OpenCV, which
// fits only float or integer points), and the agreement of the centres.
// Each figure is the best of 7 trials.  Usage: bench_conic_opencv [reps]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "p2geom.h"

static volatile double sink;

template <class F> static double best_ns(F f, long reps)
{
    double best = 1e300;
    for (int trial = 0; trial < 7; trial++) {
        auto t0 = std::chrono::steady_clock::now();
        for (long r = 0; r < reps; r++)
            f(r);
        std::chrono::duration<double, std::nano> d = std::chrono::steady_clock::now() - t0;
        best = std::fmin(best, d.count() / (double)reps);
    }
    return best;
}

int main(int argc, char **argv)
{
    long reps = argc > 1 ? std::atol(argv[1]) : 20000;
    if (reps <= 0)
        reps = 20000;
    const int sets = 64;
    const int sizes[] = {20, 100, 1000};
    std::printf("%-6s %14s %14s %8s %14s %8s  %s\n", "n", "p2geom ns", "fitEllipseDirect",
                "ratio", "fitEllipse", "ratio", "max centre difference");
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
        long r = reps * 100 / n;
        double ours = best_ns([&](long i) {
            const std::vector<cv::Point2d> &p = pts[i % sets];
            p2_mat3 c;
            if (p2_conic_fit_ellipse(&c, p.size(), &p[0].x, 1e-12) == P2_OK)
                sink = sink + c.m[0][0];
        }, r);
        double direct = best_ns([&](long i) {
            cv::RotatedRect e = cv::fitEllipseDirect(ptsf[i % sets]);
            sink = sink + e.center.x;
        }, r);
        double plain = best_ns([&](long i) {
            cv::RotatedRect e = cv::fitEllipse(ptsf[i % sets]);
            sink = sink + e.center.x;
        }, r);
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
        std::printf("%-6d %14.1f %14.1f %7.2fx %14.1f %7.2fx  %.2e\n", n, ours, direct,
                    ours / direct, plain, ours / plain, diff);
    }
    return 0;
}
