// bench_refine_opencv.cpp — DLT + maximum-likelihood refinement at
// n = 1000 against cv::findHomography(..., 0) (its DLT followed by its
// Levenberg-Marquardt on the transfer error), single thread, same run:
// time per call and the RMS error to the truth |H x - H_true x| over the
// true points, averaged over problems with noise in the second image.
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

extern "C" {
#include "bench_refine_common.h"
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
    const size_t n = 1000;
    const int problems = 50, rounds = 20;
    const double sigma = 1.0;
    std::vector<double> truth(2 * n * problems), src(2 * n * problems), dst(2 * n * problems);
    std::vector<std::vector<cv::Point2d>> cs(problems), cd(problems);
    std::vector<p2_mat3> hs(problems);
    b_rng r = {77};
    for (int k = 0; k < problems; k++) {
        hs[k] = br_homography(&r);
        br_problem(&r, &hs[k], n, &truth[2 * n * k], &src[2 * n * k], &dst[2 * n * k], sigma, 0);
        for (size_t i = 0; i < n; i++) {
            cs[k].push_back(cv::Point2d(src[2 * n * k + 2 * i], src[2 * n * k + 2 * i + 1]));
            cd[k].push_back(cv::Point2d(dst[2 * n * k + 2 * i], dst[2 * n * k + 2 * i + 1]));
        }
    }
    // the three contenders interleaved round by round, so that a busy
    // machine slows them alike; the best round of each counts
    const int costs[] = {P2_COST_NONE, P2_COST_TRANSFER};
    const char *names[] = {"p2_homography_dlt (no refinement)", "p2 DLT + transfer refinement"};
    double t_cv = INFINITY, e_cv = 0, t_p2[2] = {INFINITY, INFINITY}, e_p2[2] = {0, 0};
    for (int round = 0; round < rounds; round++) {
        double t0 = b_now(), e = 0;
        for (int k = 0; k < problems; k++) {
            cv::Mat m = cv::findHomography(cs[k], cd[k], 0);
            p2_mat3 h = from_cv(m);
            e += br_error(&h, &hs[k], n, &truth[2 * n * k]);
        }
        t_cv = std::fmin(t_cv, (b_now() - t0) / problems);
        e_cv = e / problems;
        for (int c = 0; c < 2; c++) {
            t0 = b_now();
            e = 0;
            for (int k = 0; k < problems; k++) {
                p2_mat3 h;
                if (p2_homography_estimate(&h, NULL, NULL, n, &src[2 * n * k], &dst[2 * n * k],
                                           costs[c], NULL, 1e-12, NULL, 0) != P2_OK)
                    return 1;
                e += br_error(&h, &hs[k], n, &truth[2 * n * k]);
            }
            t_p2[c] = std::fmin(t_p2[c], (b_now() - t0) / problems);
            e_p2[c] = e / problems;
        }
    }
    std::printf("n = %zu, sigma = %g pixel in the second image, %d problems, best of %d rounds\n",
                n, sigma, problems, rounds);
    std::printf("%-36s %10.1f us/call   error to truth %.5f px\n",
                "cv::findHomography(..., 0)", 1e6 * t_cv, e_cv);
    for (int c = 0; c < 2; c++)
        std::printf("%-36s %10.1f us/call   error to truth %.5f px   speed-up %.2fx\n",
                    names[c], 1e6 * t_p2[c], e_p2[c], t_cv / t_p2[c]);
    std::printf("ML bound sigma sqrt(8/n) = %.5f px\n", sigma * std::sqrt(8.0 / n));
    return 0;
}
