// bench_warp_opencv.cpp — p2_warp against cv::warpPerspective on the same
// H, in the same run, single thread (cv::setNumThreads(1)): 1920 x 1080,
// u8 with 1 and 3 channels and f32 with 1 channel (and, after them, u8
// with 4 channels); nearest, bilinear and bicubic.  For each point: the median time of both, their ratio, and the
// largest error of both against a double-precision evaluation of the same
// interpolation at the exact preimage (pixels whose taps are all inside).
// Then the scaling of p2_warp's row range over 2 threads.
//
//   bench_warp_opencv [runs]     (default 9; the fastest of each, the two taken in turns)
//
// Built only when OpenCV 4 is found (meson option opencv_bench).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "p2geom.h"
#include "bench_common.h"

namespace {

const int W = 1920, H = 1080;

// the calling thread's CPU time: on a shared machine the wall clock also
// counts the time other jobs held the core (single-thread points only)
double cpu_now()
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

// the fastest of runs calls of f and of g, taken in turns so that both see
// the same load of the machine
template <class F, class G>
void pair_times(double &tf, double &tg, F f, G g, int runs, double (*clock)() = cpu_now)
{
    f();
    g();
    tf = tg = 1e30;
    for (int r = 0; r < runs; r++) {
        double t0 = clock();
        f();
        double t1 = clock();
        g();
        double t2 = clock();
        tf = std::min(tf, t1 - t0);
        tg = std::min(tg, t2 - t1);
    }
}

double cubic(double d)
{
    const double a = -0.75;
    d = std::fabs(d);
    if (d <= 1)
        return ((a + 2) * d - (a + 3)) * d * d + 1;
    if (d < 2)
        return ((a * d - 5 * a) * d + 8 * a) * d - 4 * a;
    return 0;
}

double sample(const cv::Mat &m, int x, int y, int c)
{
    if (m.depth() == CV_8U)
        return m.ptr<unsigned char>(y)[x * m.channels() + c];
    return m.ptr<float>(y)[x * m.channels() + c];
}

// the interpolation in double at (u, v); interp 0 nearest, 1 bilinear, 2 bicubic
double reference(const cv::Mat &m, double u, double v, int c, int interp)
{
    if (interp == 0)
        return sample(m, (int)std::floor(u + 0.5), (int)std::floor(v + 0.5), c);
    int k = interp == 2 ? 2 : 1;
    double fu = std::floor(u), fv = std::floor(v), s = 0;
    for (int j = 1 - k; j <= k; j++)
        for (int i = 1 - k; i <= k; i++) {
            double wx = k == 1 ? 1 - std::fabs(u - fu - i) : cubic(u - fu - i);
            double wy = k == 1 ? 1 - std::fabs(v - fv - j) : cubic(v - fv - j);
            s += wx * wy * sample(m, (int)fu + i, (int)fv + j, c);
        }
    return s;
}

// the largest |out - reference| over every 5th pixel whose taps are inside
double max_error(const cv::Mat &out, const cv::Mat &src, const p2_mat3 &g, int interp)
{
    double worst = 0;
    for (int y = 0; y < out.rows; y += 5)
        for (int x = y % 5; x < out.cols; x += 5) {
            double X = g.m[0][0] * x + g.m[0][1] * y + g.m[0][2];
            double Y = g.m[1][0] * x + g.m[1][1] * y + g.m[1][2];
            double Wd = g.m[2][0] * x + g.m[2][1] * y + g.m[2][2];
            if (!(Wd > 0))
                continue;
            double u = X / Wd, v = Y / Wd;
            if (!(u >= 2 && v >= 2 && u <= src.cols - 3 && v <= src.rows - 3))
                continue;
            if (interp == 0 && (std::fabs(u - std::floor(u) - 0.5) < 1e-6
                                || std::fabs(v - std::floor(v) - 0.5) < 1e-6))
                continue;
            for (int c = 0; c < src.channels(); c++)
                worst = std::max(worst, std::fabs(sample(out, x, y, c) - reference(src, u, v, c, interp)));
        }
    return worst;
}

p2_image image_of(const cv::Mat &m)
{
    p2_image im;
    im.width = (size_t)m.cols;
    im.height = (size_t)m.rows;
    im.stride = m.step;
    im.channels = m.channels();
    im.type = m.depth() == CV_8U ? P2_SAMPLE_U8 : P2_SAMPLE_F32;
    im.data = m.data;
    return im;
}

} // namespace

int main(int argc, char **argv)
{
    int runs = argc > 1 ? std::atoi(argv[1]) : 9;
    if (runs < 1 || runs > 101)
        runs = 9;
    cv::setNumThreads(1);
    // a mild perspective view of the source: most of the output covered
    const p2_mat3 h = {{{0.93, 0.08, 40.0}, {-0.05, 0.97, 30.0}, {4e-5, 6e-5, 1.0}}};
    p2_mat3 g;
    if (p2_mat3_inverse(&g, &h, 1e-13) != P2_OK)
        return 1;
    cv::Matx33d hm(h.m[0][0], h.m[0][1], h.m[0][2], h.m[1][0], h.m[1][1], h.m[1][2],
                   h.m[2][0], h.m[2][1], h.m[2][2]);
    std::printf("p2geom %s, OpenCV %s, %dx%d, %d runs, single thread, fastest of runs taken in turns, ms\n",
                p2_version(), CV_VERSION, W, H, runs);
    std::printf("%-8s %-9s %9s %9s %7s %11s %11s\n", "image", "interp", "p2geom", "OpenCV",
                "ratio", "err p2geom", "err OpenCV");
    const int types[4][2] = {{CV_8U, 1}, {CV_8U, 3}, {CV_32F, 1}, {CV_8U, 4}};
    const char *tnames[4] = {"u8 1ch", "u8 3ch", "f32 1ch", "u8 4ch"};
    const int cvi[3] = {cv::INTER_NEAREST, cv::INTER_LINEAR, cv::INTER_CUBIC};
    const int p2i[3] = {P2_INTERP_NEAREST, P2_INTERP_BILINEAR, P2_INTERP_BICUBIC};
    const char *inames[3] = {"nearest", "bilinear", "bicubic"};
    for (int t = 0; t < 4; t++) {
        int depth = types[t][0], cn = types[t][1];
        cv::Mat src(H, W, CV_MAKETYPE(depth, cn)), a(H, W, src.type()), b(H, W, src.type());
        double top = depth == CV_8U ? 255 : 1;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                for (int c = 0; c < cn; c++) {
                    double v = 0.5 + 0.25 * std::sin(x / 9.0 + c) * std::cos(y / 13.0)
                             + 0.2 * std::sin((x + 0.7 * y) / 31.0 + 0.5 * c);
                    if (depth == CV_8U)
                        src.ptr<unsigned char>(y)[x * cn + c] = (unsigned char)std::lround(v * top);
                    else
                        src.ptr<float>(y)[x * cn + c] = (float)v;
                }
        p2_image si = image_of(src), ai = image_of(a);
        for (int i = 0; i < 3; i++) {
            p2_warp_options o;
            std::memset(&o, 0, sizeof o);
            o.size = sizeof o;
            o.interpolation = p2i[i];
            double tp, tc;
            pair_times(tp, tc, [&] { if (p2_warp(&ai, &si, &h, &o) != P2_OK) std::abort(); },
                       [&] { cv::warpPerspective(src, b, hm, b.size(), cvi[i], cv::BORDER_CONSTANT); }, runs);
            std::printf("%-8s %-9s %9.2f %9.2f %7.2f %11.3g %11.3g\n", tnames[t], inames[i],
                        1e3 * tp, 1e3 * tc, tp / tc, max_error(a, src, g, i), max_error(b, src, g, i));
        }
        if (t == 0) { // the row split over 2 threads, bilinear
            p2_warp_options o;
            std::memset(&o, 0, sizeof o);
            o.size = sizeof o;
            double t1, t2;
            pair_times(t1, t2, [&] { if (p2_warp(&ai, &si, &h, &o) != P2_OK) std::abort(); }, [&] {
                std::thread th[2];
                for (int k = 0; k < 2; k++)
                    th[k] = std::thread([&, k] {
                        p2_warp_options ok = o;
                        ok.row_begin = (size_t)(k * H / 2);
                        ok.row_end = (size_t)((k + 1) * H / 2);
                        if (p2_warp(&ai, &si, &h, &ok) != P2_OK) std::abort();
                    });
                for (auto &x : th)
                    x.join();
            }, runs, bench_now);
            std::printf("row split, u8 1ch bilinear: 1 thread %.2f ms, 2 threads %.2f ms, speed-up %.2f\n",
                        1e3 * t1, 1e3 * t2, t1 / t2);
        }
    }
    return 0;
}
