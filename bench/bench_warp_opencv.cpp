// bench_warp_opencv.cpp — p2_warp against cv::warpPerspective on the same
// H, in the same run: 1920 x 1080, u8 with 1, 3 and 4 channels, bilinear
// and bicubic, at one thread (cv::setNumThreads(1); the thread's CPU time)
// and at the default threads of both (p2_warp on hardware_concurrency()
// threads of the caller's, a band of rows each; OpenCV's own pool; wall
// time).  For each point: the fastest time of both, their ratio, and the
// largest error of both against a double-precision evaluation of the same
// interpolation at the exact preimage (pixels whose taps are all inside).
// Then the borders and sample types of 1.2 against OpenCV's (largest
// difference).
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
    im.type = m.depth() == CV_8U ? P2_SAMPLE_U8 : m.depth() == CV_16S ? P2_SAMPLE_S16
            : m.depth() == CV_64F ? P2_SAMPLE_F64 : P2_SAMPLE_F32;
    im.data = m.data;
    return im;
}

// p2_warp on n threads of the caller's, a band of rows each (the way
// p2_warp(3) says a warp is threaded: the library starts none)
void warp_threads(const p2_image &dst, const p2_image &src, const p2_mat3 &h,
                  const p2_warp_options &o, int n)
{
    if (n <= 1) {
        if (p2_warp(&dst, &src, &h, &o) != P2_OK)
            std::abort();
        return;
    }
    std::vector<std::thread> th;
    for (int k = 0; k < n; k++)
        th.emplace_back([&, k] {
            p2_warp_options ok = o;
            ok.row_begin = dst.height * (size_t)k / (size_t)n;
            ok.row_end = dst.height * (size_t)(k + 1) / (size_t)n;
            if (ok.row_begin < ok.row_end && p2_warp(&dst, &src, &h, &ok) != P2_OK)
                std::abort();
        });
    for (auto &x : th)
        x.join();
}

} // namespace

// The borders and sample types of 1.2 against OpenCV's on a perspective H
// that reads well beyond the source (640 x 480, 3 channels): the largest
// |p2geom - OpenCV| over all pixels and over those whose preimage lies 2 or
// more inside the source (f64: relative to the image's range).
void new_options()
{
    const int w = 640, h = 480;
    const p2_mat3 hn = {{{0.6, 0.1, 120.0}, {-0.08, 0.65, 90.0}, {6e-4, 3e-4, 1.0}}};
    p2_mat3 g;
    if (p2_mat3_inverse(&g, &hn, 1e-13) != P2_OK)
        std::abort();
    cv::Matx33d hm(hn.m[0][0], hn.m[0][1], hn.m[0][2], hn.m[1][0], hn.m[1][1], hn.m[1][2],
                   hn.m[2][0], hn.m[2][1], hn.m[2][2]);
    struct Case { const char *name; int border, cvborder, depth; };
    const Case cases[] = {{"reflect u8", P2_BORDER_REFLECT, cv::BORDER_REFLECT, CV_8U},
                          {"reflect101 u8", P2_BORDER_REFLECT101, cv::BORDER_REFLECT_101, CV_8U},
                          {"wrap u8", P2_BORDER_WRAP, cv::BORDER_WRAP, CV_8U},
                          {"constant s16", P2_BORDER_CONSTANT, cv::BORDER_CONSTANT, CV_16S},
                          {"constant f64", P2_BORDER_CONSTANT, cv::BORDER_CONSTANT, CV_64F},
                          {"reflect101 f64", P2_BORDER_REFLECT101, cv::BORDER_REFLECT_101, CV_64F}};
    std::printf("\nnew borders and types, %dx%d 3 channels, max |p2geom - OpenCV| (f64: / range)\n", w, h);
    std::printf("%-15s %-9s %10s %10s\n", "case", "interp", "all", "inner");
    for (const Case &k : cases) {
        cv::Mat src(h, w, CV_MAKETYPE(k.depth, 3));
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                for (int c = 0; c < 3; c++) {
                    double v = 0.5 + 0.25 * std::sin(x / 9.0 + c) * std::cos(y / 13.0)
                             + 0.2 * std::sin((x + 0.7 * y) / 31.0 + 0.5 * c);
                    if (k.depth == CV_8U)
                        src.ptr<unsigned char>(y)[x * 3 + c] = (unsigned char)std::lround(v * 255);
                    else if (k.depth == CV_16S)
                        src.ptr<short>(y)[x * 3 + c] = (short)std::lround(v * 65535 - 32768);
                    else
                        src.ptr<double>(y)[x * 3 + c] = v;
                }
        const double span = k.depth == CV_64F ? 0.9 : 1.0;
        for (int i = 0; i < 2; i++) {
            cv::Mat a(h, w, src.type()), b(h, w, src.type());
            p2_image si = image_of(src), ai = image_of(a);
            p2_warp_options o;
            std::memset(&o, 0, sizeof o);
            o.size = sizeof o;
            o.interpolation = i ? P2_INTERP_BICUBIC : P2_INTERP_BILINEAR;
            o.border = k.border;
            if (p2_warp(&ai, &si, &hn, &o) != P2_OK)
                std::abort();
            cv::warpPerspective(src, b, hm, b.size(), i ? cv::INTER_CUBIC : cv::INTER_LINEAR,
                                k.cvborder);
            double all = 0, inner = 0;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    double X = g.m[0][0] * x + g.m[0][1] * y + g.m[0][2];
                    double Y = g.m[1][0] * x + g.m[1][1] * y + g.m[1][2];
                    double Wd = g.m[2][0] * x + g.m[2][1] * y + g.m[2][2];
                    double u = X / Wd, v = Y / Wd;
                    bool in = Wd > 0 && u >= 2 && v >= 2 && u <= w - 3 && v <= h - 3;
                    for (int c = 0; c < 3; c++) {
                        double pa, pb;
                        if (k.depth == CV_8U) {
                            pa = a.ptr<unsigned char>(y)[x * 3 + c];
                            pb = b.ptr<unsigned char>(y)[x * 3 + c];
                        } else if (k.depth == CV_16S) {
                            pa = a.ptr<short>(y)[x * 3 + c];
                            pb = b.ptr<short>(y)[x * 3 + c];
                        } else {
                            pa = a.ptr<double>(y)[x * 3 + c];
                            pb = b.ptr<double>(y)[x * 3 + c];
                        }
                        double d = std::fabs(pa - pb) / span;
                        all = std::max(all, d);
                        if (in)
                            inner = std::max(inner, d);
                    }
                }
            std::printf("%-15s %-9s %10.3g %10.3g\n", k.name, i ? "bicubic" : "bilinear", all, inner);
        }
    }
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? std::atoi(argv[1]) : 9;
    if (runs < 1 || runs > 101)
        runs = 9;
    const int cv_default = cv::getNumThreads();
    const int ours = (int)std::max(1u, std::thread::hardware_concurrency());
    // a mild perspective view of the source: most of the output covered
    const p2_mat3 h = {{{0.93, 0.08, 40.0}, {-0.05, 0.97, 30.0}, {4e-5, 6e-5, 1.0}}};
    p2_mat3 g;
    if (p2_mat3_inverse(&g, &h, 1e-13) != P2_OK)
        return 1;
    cv::Matx33d hm(h.m[0][0], h.m[0][1], h.m[0][2], h.m[1][0], h.m[1][1], h.m[1][2],
                   h.m[2][0], h.m[2][1], h.m[2][2]);
    std::printf("p2geom %s, OpenCV %s, %dx%d u8, %d runs, fastest of runs taken in turns; "
                "1 thread: thread CPU ms; default threads (p2geom %d row bands, OpenCV %d): wall ms\n",
                p2_version(), CV_VERSION, W, H, runs, ours, cv_default);
    std::printf("%-3s %-9s %8s %8s %6s | %8s %8s %6s | %10s %10s\n", "ch", "interp", "p2geom",
                "OpenCV", "ratio", "p2geom", "OpenCV", "ratio", "err p2geom", "err OpenCV");
    const int cvi[2] = {cv::INTER_LINEAR, cv::INTER_CUBIC};
    const int p2i[2] = {P2_INTERP_BILINEAR, P2_INTERP_BICUBIC};
    const char *inames[2] = {"bilinear", "bicubic"};
    const int chans[3] = {1, 3, 4};
    double worst = 0;
    for (int t = 0; t < 3; t++) {
        const int cn = chans[t];
        cv::Mat src(H, W, CV_MAKETYPE(CV_8U, cn)), a(H, W, src.type()), b(H, W, src.type());
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                for (int c = 0; c < cn; c++) {
                    double v = 0.5 + 0.25 * std::sin(x / 9.0 + c) * std::cos(y / 13.0)
                             + 0.2 * std::sin((x + 0.7 * y) / 31.0 + 0.5 * c);
                    src.ptr<unsigned char>(y)[x * cn + c] = (unsigned char)std::lround(v * 255);
                }
        p2_image si = image_of(src), ai = image_of(a);
        for (int i = 0; i < 2; i++) {
            p2_warp_options o;
            std::memset(&o, 0, sizeof o);
            o.size = sizeof o;
            o.interpolation = p2i[i];
            double t1p, t1c, tdp, tdc;
            cv::setNumThreads(1);
            pair_times(t1p, t1c, [&] { warp_threads(ai, si, h, o, 1); },
                       [&] { cv::warpPerspective(src, b, hm, b.size(), cvi[i], cv::BORDER_CONSTANT); }, runs);
            cv::setNumThreads(cv_default);
            pair_times(tdp, tdc, [&] { warp_threads(ai, si, h, o, ours); },
                       [&] { cv::warpPerspective(src, b, hm, b.size(), cvi[i], cv::BORDER_CONSTANT); },
                       runs, bench_now);
            worst = std::max(worst, std::max(t1p / t1c, tdp / tdc));
            std::printf("%-3d %-9s %8.2f %8.2f %6.2f | %8.2f %8.2f %6.2f | %10.3g %10.3g\n", cn,
                        inames[i], 1e3 * t1p, 1e3 * t1c, t1p / t1c, 1e3 * tdp, 1e3 * tdc, tdp / tdc,
                        max_error(a, src, g, i + 1), max_error(b, src, g, i + 1));
        }
    }
    std::printf("largest ratio %.2f (goal <= 0.70)\n", worst);
    new_options();
    return 0;
}
