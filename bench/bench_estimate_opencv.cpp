// bench_estimate_opencv.cpp — the estimators against OpenCV in the same
// run, single thread: p2_homography_4pt against cv::getPerspectiveTransform,
// p2_homography_dlt at n = 1000 against cv::findHomography(..., 0).
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

extern "C" {
#include "bench_estimate.h"
}

template <class F> static double best_per_call(F f, int batch)
{
    double best = INFINITY;
    for (int round = 0; round < 5; round++) {
        long calls = 0;
        double t0 = b_now(), t1;
        do {
            f();
            calls += batch;
            t1 = b_now();
        } while (t1 - t0 < 0.2);
        best = std::fmin(best, (t1 - t0) / (double)calls);
    }
    return best;
}

static p2_mat3 from_cv(const cv::Mat &m)
{
    p2_mat3 h;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            h.m[i][j] = m.at<double>(i, j);
    return h;
}

int main()
{
    cv::setNumThreads(1);
    b_rng r = {11};
    const int NQ = 1024;
    std::vector<double> qs(8 * NQ), qd(8 * NQ);
    std::vector<cv::Point2f> cs(4 * NQ), cd(4 * NQ);
    for (int k = 0; k < NQ; k++) {
        p2_mat3 g = b_homography(&r);
        b_problem(&r, &g, 4, &qs[8 * k], &qd[8 * k], 0.0);
        for (int i = 0; i < 4; i++) {
            cs[4 * k + i] = cv::Point2f((float)qs[8 * k + 2 * i], (float)qs[8 * k + 2 * i + 1]);
            cd[4 * k + i] = cv::Point2f((float)qd[8 * k + 2 * i], (float)qd[8 * k + 2 * i + 1]);
        }
    }
    double sink = 0;
    double t_p2 = best_per_call([&] {
        for (int k = 0; k < NQ; k++) {
            p2_mat3 e;
            if (p2_homography_4pt(&e, &qs[8 * k], &qd[8 * k], 1e-12) == P2_OK)
                sink += e.m[2][2];
        }
    }, NQ);
    double t_cv = best_per_call([&] {
        for (int k = 0; k < NQ; k++) {
            cv::Mat m = cv::getPerspectiveTransform(&cs[4 * k], &cd[4 * k]);
            sink += m.at<double>(2, 2);
        }
    }, NQ);
    std::printf("4 points:  p2_homography_4pt %8.1f ns   cv::getPerspectiveTransform %8.1f ns   ratio %5.1fx\n",
                1e9 * t_p2, 1e9 * t_cv, t_cv / t_p2);

    const size_t n = 1000;
    p2_mat3 h = b_homography(&r);
    std::vector<double> src(2 * n), dst(2 * n);
    b_problem(&r, &h, n, src.data(), dst.data(), 0.5);
    std::vector<cv::Point2d> ps(n), pd(n);
    for (size_t i = 0; i < n; i++) {
        ps[i] = cv::Point2d(src[2 * i], src[2 * i + 1]);
        pd[i] = cv::Point2d(dst[2 * i], dst[2 * i + 1]);
    }
    p2_mat3 e;
    double d_p2 = best_per_call([&] {
        if (p2_homography_dlt(&e, NULL, n, src.data(), dst.data(), NULL, 1e-12) != P2_OK)
            sink += 1;
    }, 1);
    cv::Mat m;
    double d_cv = best_per_call([&] { m = cv::findHomography(ps, pd, 0); }, 1);
    p2_mat3 c = from_cv(m);
    std::printf("n = 1000:  p2_homography_dlt %8.1f us   cv::findHomography(..., 0)  %8.1f us   ratio %5.1fx\n",
                1e6 * d_p2, 1e6 * d_cv, d_cv / d_p2);
    std::printf("           RMS to the truth (sigma 0.5 px): p2 DLT %.4f px, OpenCV %.4f px\n",
                b_rms_to_truth(&e, &h, n, src.data()), b_rms_to_truth(&c, &h, n, src.data()));
    return sink == 12345.0;
}
