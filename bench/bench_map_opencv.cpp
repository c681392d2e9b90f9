// bench_map_opencv.cpp — p2_map_points against cv::perspectiveTransform and
// a memcpy of the same bytes, in the same run, single thread.
//
//   bench_map_opencv [runs]     (default 15; median and minimum reported)
//
// Built only when OpenCV 4 is found (meson option opencv_bench).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>

#include "p2geom.h"
#include "bench_common.h"

namespace {

volatile double sink;

template <class F>
void time_it(double &median, double &min, F f, int reps, int runs)
{
    std::vector<double> t;
    f();
    for (int r = 0; r < runs; r++) {
        double t0 = bench_now();
        for (int k = 0; k < reps; k++)
            f();
        t.push_back((bench_now() - t0) / reps);
    }
    std::sort(t.begin(), t.end());
    median = t[t.size() / 2];
    min = t[0];
}

} // namespace

int main(int argc, char **argv)
{
    int runs = argc > 1 ? std::atoi(argv[1]) : 15;
    if (runs < 1 || runs > 1001)
        runs = 15;
    cv::setNumThreads(1);
    const p2_mat3 h = {{{1.707, 0.586, 1.0}, {2.707, 8.242, 2.0}, {1.0, 2.0, 1.0}}};
    cv::Matx33d hm(h.m[0][0], h.m[0][1], h.m[0][2], h.m[1][0], h.m[1][1], h.m[1][2],
                   h.m[2][0], h.m[2][1], h.m[2][2]);
    std::printf("p2geom %s, OpenCV %s, %d runs, single thread, median (min)\n", p2_version(),
                CV_VERSION, runs);
    const size_t sizes[] = {1000, 1000000};
    int failures = 0;
    for (size_t n : sizes) {
        int reps = n < 10000 ? 20000 : 20;
        std::vector<cv::Point2d> in(n), out(n), cvout(n);
        uint64_t seed = 12;
        for (auto &p : in) {
            p.x = bench_uniform(&seed, 0.0, 1000.0);
            p.y = bench_uniform(&seed, 0.0, 1000.0);
        }
        const double *xy = &in[0].x;
        double *o = &out[0].x;
        double mc, nc, mp, np, mo, no;
        time_it(mc, nc, [&] { std::memcpy(o, xy, 2 * n * sizeof(double)); sink = o[n]; }, reps, runs);
        time_it(mp, np, [&] {
            size_t n_ideal;
            if (p2_map_points(o, &n_ideal, nullptr, &h, n, xy, 1e-12) != P2_OK)
                failures++;
            sink = o[n] + double(n_ideal);
        }, reps, runs);
        time_it(mo, no, [&] { cv::perspectiveTransform(in, cvout, hm); sink = cvout[n / 2].x; },
                reps, runs);
        // the two agree (OpenCV divides by w directly; p2geom multiplies by 1/w)
        double worst = 0;
        for (size_t i = 0; i < n; i++)
            worst = std::max(worst, std::max(std::abs(out[i].x - cvout[i].x) / std::abs(cvout[i].x),
                                             std::abs(out[i].y - cvout[i].y) / std::abs(cvout[i].y)));
        double per = 1e9 / double(n);
        std::printf("\n%zu points (%zu bytes in, %zu out); largest relative difference %.1e\n", n,
                    2 * n * sizeof(double), 2 * n * sizeof(double), worst);
        std::printf("  %-28s %9.3f ns/point (min %8.3f)\n", "memcpy", mc * per, nc * per);
        std::printf("  %-28s %9.3f ns/point (min %8.3f)  %.2fx memcpy  %.2fx OpenCV"
                    "  (min/min %.2fx, %.2fx)\n",
                    "p2_map_points", mp * per, np * per, mp / mc, mp / mo, np / nc, np / no);
        std::printf("  %-28s %9.3f ns/point (min %8.3f)  %.2fx memcpy\n",
                    "cv::perspectiveTransform", mo * per, no * per, mo / mc);
    }
    if (failures) {
        std::fprintf(stderr, "%d calls failed\n", failures);
        return 1;
    }
    return 0;
}
