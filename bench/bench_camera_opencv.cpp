// bench_camera_opencv.cpp — the camera from a plane homography against
// OpenCV's calib3d, single thread, one run, the contenders interleaved:
//   1. p2_homography_motion vs cv::decomposeHomographyMat: time per call,
//      the agreement of the two solution sets, the error to the truth;
//   2. p2_plane_pose (DLT, closed form, ML on the points) vs
//      cv::solvePnP(SOLVEPNP_IPPE): accuracy and time at sigma 0.5 px;
//   3. p2_calibrate_from_homographies (with the points) vs
//      cv::calibrateCamera with the distortion fixed to zero: accuracy of
//      fx, fy, cx, cy and time, 10 views of an 8 x 6 grid at sigma 0.5 px.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

extern "C" {
#include "bench_common.h"
#include "p2geom.h"
}

static uint64_t seed = 2026;
static double U(double lo, double hi) { return bench_uniform(&seed, lo, hi); }
static double N01()
{
    double u = U(1e-300, 1), v = U(0, 1);
    return std::sqrt(-2 * std::log(u)) * std::cos(6.283185307179586 * v);
}

typedef double M3[3][3];

static void rotation(M3 r, double max_angle)
{
    double u[3] = {N01(), N01(), N01()}, nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double &x : u)
        x /= nu;
    double a = U(0, max_angle), c = std::cos(a), s = std::sin(a), v = 1 - c;
    double m[3][3] = {{c + u[0] * u[0] * v, u[0] * u[1] * v - u[2] * s, u[0] * u[2] * v + u[1] * s},
                      {u[1] * u[0] * v + u[2] * s, c + u[1] * u[1] * v, u[1] * u[2] * v - u[0] * s},
                      {u[2] * u[0] * v - u[1] * s, u[2] * u[1] * v + u[0] * s, c + u[2] * u[2] * v}};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r[i][j] = m[i][j];
}

static double rot_angle_deg(const double *a, const double *b)
{
    double tr = 0;
    for (int i = 0; i < 9; i++)
        tr += a[i] * b[i];
    return std::acos(std::max(-1.0, std::min(1.0, (tr - 1) / 2))) * 180 / M_PI;
}

static double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? NAN : v[v.size() / 2];
}

static double maxdiff(const double *a, const double *b, int n)
{
    double d = 0;
    for (int i = 0; i < n; i++)
        d = std::max(d, std::fabs(a[i] - b[i]));
    return d;
}

static const double KK[3][3] = {{800, 0, 320}, {0, 780, 240}, {0, 0, 1}};

// ---- 1. the decomposition ---------------------------------------------

struct motion_scene {
    p2_mat3 h;
    double r[9], t[3], n[3];
    cv::Mat hcv;
};

static double sol_err(const double *r, const double *t, const double *n, const double *r2,
                      const double *t2, const double *n2)
{
    return std::max(maxdiff(r, r2, 9), std::max(maxdiff(t, t2, 3), maxdiff(n, n2, 3)));
}

static void bench_motion()
{
    const int scenes = 2000, rounds = 7;
    std::vector<motion_scene> s(scenes);
    cv::Mat k = (cv::Mat_<double>(3, 3) << KK[0][0], 0, KK[0][2], 0, KK[1][1], KK[1][2], 0, 0, 1);
    cv::Mat ki = k.inv();
    for (auto &m : s) {
        M3 r;
        rotation(r, 0.5);
        double n[3] = {U(-0.5, 0.5), U(-0.5, 0.5), 1}, nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + 1);
        double t[3] = {N01(), N01(), N01()}, tn = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        double len = U(0.1, 0.6);
        cv::Mat e(3, 3, CV_64F);
        for (int i = 0; i < 3; i++) {
            m.n[i] = n[i] / nn;
            m.t[i] = t[i] * len / tn;
        }
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                m.r[3 * i + j] = r[i][j];
                e.at<double>(i, j) = r[i][j] + m.t[i] * m.n[j];
            }
        m.hcv = k * e * ki;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                m.h.m[i][j] = m.hcv.at<double>(i, j);
    }
    p2_mat3 kp = {{{KK[0][0], 0, KK[0][2]}, {0, KK[1][1], KK[1][2]}, {0, 0, 1}}};
    double t_p2 = INFINITY, t_cv = INFINITY;
    std::vector<double> agree, e_p2, e_cv;
    int same_count = 0;
    for (int round = 0; round < rounds; round++) {
        double t0 = bench_now();
        int total = 0;
        for (auto &m : s) {
            p2_motion mo[4];
            int c;
            if (p2_homography_motion(mo, &c, &m.h, &kp, NULL, 1e-9) == P2_OK)
                total += c;
        }
        double t1 = bench_now();
        std::vector<cv::Mat> rs, ts, ns;
        for (auto &m : s)
            total += cv::decomposeHomographyMat(m.hcv, k, rs, ts, ns);
        double t2 = bench_now();
        t_p2 = std::min(t_p2, (t1 - t0) / scenes);
        t_cv = std::min(t_cv, (t2 - t1) / scenes);
        if (total < 0)
            std::printf("?");
    }
    for (auto &m : s) {
        p2_motion mo[4];
        int c = 0;
        if (p2_homography_motion(mo, &c, &m.h, &kp, NULL, 1e-9) != P2_OK)
            c = 0;
        std::vector<cv::Mat> rs, ts, ns;
        int cc = cv::decomposeHomographyMat(m.hcv, k, rs, ts, ns);
        same_count += cc == c;
        double best_p2 = INFINITY, best_cv = INFINITY, worst = 0;
        for (int i = 0; i < c; i++)
            best_p2 = std::min(best_p2, sol_err(&mo[i].r.m[0][0], mo[i].t, mo[i].n, m.r, m.t, m.n));
        for (int j = 0; j < cc; j++) {
            double r[9], t[3], n[3];
            for (int a = 0; a < 9; a++)
                r[a] = rs[j].at<double>(a / 3, a % 3);
            for (int a = 0; a < 3; a++) {
                t[a] = ts[j].at<double>(a);
                n[a] = ns[j].at<double>(a);
            }
            best_cv = std::min(best_cv, sol_err(r, t, n, m.r, m.t, m.n));
            double nearest = INFINITY;
            for (int i = 0; i < c; i++)
                nearest = std::min(nearest, sol_err(&mo[i].r.m[0][0], mo[i].t, mo[i].n, r, t, n));
            worst = std::max(worst, nearest);
        }
        agree.push_back(worst);
        e_p2.push_back(best_p2);
        e_cv.push_back(best_cv);
    }
    std::printf("1. decomposition, %d scenes (|t/d| 0.1..0.6, exact H)\n", scenes);
    std::printf("   p2_homography_motion      %8.0f ns/call   error to truth: median %.1e max %.1e\n",
                1e9 * t_p2, median(e_p2), *std::max_element(e_p2.begin(), e_p2.end()));
    std::printf("   cv::decomposeHomographyMat %7.0f ns/call   error to truth: median %.1e max %.1e\n",
                1e9 * t_cv, median(e_cv), *std::max_element(e_cv.begin(), e_cv.end()));
    std::printf("   time ratio p2/OpenCV %.2f; same solution count on %d of %d; each OpenCV\n"
                "   solution's distance to the nearest p2 one: median %.1e max %.1e\n",
                t_p2 / t_cv, same_count, scenes, median(agree),
                *std::max_element(agree.begin(), agree.end()));
}

// ---- 2. the pose --------------------------------------------------------

static void project(double *out, const double *r, const double *t, double X, double Y)
{
    double x = r[0] * X + r[1] * Y + t[0], y = r[3] * X + r[4] * Y + t[1],
           z = r[6] * X + r[7] * Y + t[2];
    out[0] = KK[0][0] * x / z + KK[0][2];
    out[1] = KK[1][1] * y / z + KK[1][2];
}

static void bench_pose()
{
    const int scenes = 500, npts = 20;
    const double sigma = 0.5;
    p2_mat3 kp = {{{KK[0][0], 0, KK[0][2]}, {0, KK[1][1], KK[1][2]}, {0, 0, 1}}};
    cv::Mat k = (cv::Mat_<double>(3, 3) << KK[0][0], 0, KK[0][2], 0, KK[1][1], KK[1][2], 0, 0, 1);
    std::vector<double> er_p2, er_h, er_cv, et_p2, et_h, et_cv;
    double t_p2 = 0, t_cv = 0;
    for (int sc = 0; sc < scenes; sc++) {
        M3 rm;
        rotation(rm, 0.9);
        double r[9], t[3] = {U(-0.5, 0.5), U(-0.5, 0.5), U(4, 8)};
        for (int a = 0; a < 9; a++)
            r[a] = rm[a / 3][a % 3];
        std::vector<double> plane(2 * npts), img(2 * npts);
        std::vector<cv::Point3d> obj;
        std::vector<cv::Point2d> ip;
        for (int i = 0; i < npts; i++) {
            plane[2 * i] = U(-1, 1);
            plane[2 * i + 1] = U(-1, 1);
            project(&img[2 * i], r, t, plane[2 * i], plane[2 * i + 1]);
            img[2 * i] += sigma * N01();
            img[2 * i + 1] += sigma * N01();
            obj.push_back(cv::Point3d(plane[2 * i], plane[2 * i + 1], 0));
            ip.push_back(cv::Point2d(img[2 * i], img[2 * i + 1]));
        }
        double t0 = bench_now();
        p2_mat3 h, rr, rh;
        double tt[3], th[3];
        int rc = p2_homography_dlt(&h, NULL, npts, plane.data(), img.data(), NULL, 1e-12);
        if (rc == P2_OK)
            rc = p2_plane_pose(&rr, tt, NULL, &h, &kp, npts, plane.data(), img.data(), NULL, 1e-12);
        double t1 = bench_now();
        cv::Mat rv, tv, rcv;
        bool ok = cv::solvePnP(obj, ip, k, cv::noArray(), rv, tv, false, cv::SOLVEPNP_IPPE);
        double t2 = bench_now();
        if (rc != P2_OK || !ok || p2_plane_pose(&rh, th, NULL, &h, &kp, 0, NULL, NULL, NULL, 1e-12))
            continue;
        t_p2 += t1 - t0;
        t_cv += t2 - t1;
        cv::Rodrigues(rv, rcv);
        double rc9[9], tc[3];
        for (int a = 0; a < 9; a++)
            rc9[a] = rcv.at<double>(a / 3, a % 3);
        for (int a = 0; a < 3; a++)
            tc[a] = tv.at<double>(a);
        double tn = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        auto terr = [&](const double *x) {
            return std::sqrt((x[0] - t[0]) * (x[0] - t[0]) + (x[1] - t[1]) * (x[1] - t[1]) +
                             (x[2] - t[2]) * (x[2] - t[2])) / tn;
        };
        er_p2.push_back(rot_angle_deg(&rr.m[0][0], r));
        er_h.push_back(rot_angle_deg(&rh.m[0][0], r));
        er_cv.push_back(rot_angle_deg(rc9, r));
        et_p2.push_back(terr(tt));
        et_h.push_back(terr(th));
        et_cv.push_back(terr(tc));
    }
    size_t m = er_p2.size();
    std::printf("\n2. plane pose, %zu scenes of %d points, sigma %.1f px\n", m, npts, sigma);
    std::printf("   %-38s rotation median %.3f deg, translation median %.2e (rel)\n",
                "p2 DLT + p2_plane_pose(H) closed form", median(er_h), median(et_h));
    std::printf("   %-38s rotation median %.3f deg, translation median %.2e, %5.1f us\n",
                "p2 DLT + p2_plane_pose(points) ML", median(er_p2), median(et_p2), 1e6 * t_p2 / m);
    std::printf("   %-38s rotation median %.3f deg, translation median %.2e, %5.1f us\n",
                "cv::solvePnP(SOLVEPNP_IPPE)", median(er_cv), median(et_cv), 1e6 * t_cv / m);
    std::printf("   time ratio p2/OpenCV %.2f\n", t_p2 / t_cv);
}

// ---- 3. the calibration -------------------------------------------------

static void bench_calibrate()
{
    const int trials = 30, views = 10, gx = 8, gy = 6, np = gx * gy;
    const double sigma = 0.5, truth[4] = {KK[0][0], KK[1][1], KK[0][2], KK[1][2]};
    double se_p2[4] = {0}, se_cv[4] = {0}, t_p2 = 0, t_cv = 0, rms_p2 = 0, rms_cv = 0;
    int done = 0;
    for (int tr = 0; tr < trials; tr++) {
        std::vector<double> plane(2 * np), img(2 * np * views);
        std::vector<std::vector<cv::Point3f>> obj(views);
        std::vector<std::vector<cv::Point2f>> ip(views);
        for (int j = 0, i = 0; j < gy; j++)
            for (int q = 0; q < gx; q++, i++) {
                plane[2 * i] = q - (gx - 1) / 2.0;
                plane[2 * i + 1] = j - (gy - 1) / 2.0;
            }
        for (int v = 0; v < views; v++) {
            M3 rm;
            rotation(rm, 0.8);
            double r[9], t[3] = {U(-1.5, 1.5), U(-1, 1), U(8, 14)};
            for (int a = 0; a < 9; a++)
                r[a] = rm[a / 3][a % 3];
            for (int i = 0; i < np; i++) {
                double *o = &img[2 * (np * v + i)];
                project(o, r, t, plane[2 * i], plane[2 * i + 1]);
                o[0] += sigma * N01();
                o[1] += sigma * N01();
                obj[v].push_back(cv::Point3f((float)plane[2 * i], (float)plane[2 * i + 1], 0));
                ip[v].push_back(cv::Point2f((float)o[0], (float)o[1]));
            }
        }
        double t0 = bench_now();
        std::vector<p2_mat3> hs(views);
        int rc = P2_OK;
        for (int v = 0; v < views && rc == P2_OK; v++)
            rc = p2_homography_estimate(&hs[v], NULL, NULL, np, plane.data(), &img[2 * np * v],
                                        P2_COST_TRANSFER, NULL, 1e-12, NULL, 0);
        p2_mat3 kp;
        p2_calib_info info = {sizeof info, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        if (rc == P2_OK)
            rc = p2_calibrate_from_homographies(&kp, NULL, NULL, &info, views, hs.data(), np,
                                                plane.data(), img.data(), NULL, 1e-10);
        double t1 = bench_now();
        cv::Mat kc = cv::Mat::eye(3, 3, CV_64F), dc = cv::Mat::zeros(5, 1, CV_64F);
        std::vector<cv::Mat> rvs, tvs;
        int flags = cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 |
                    cv::CALIB_ZERO_TANGENT_DIST;
        double cv_rms = cv::calibrateCamera(obj, ip, cv::Size(640, 480), kc, dc, rvs, tvs, flags);
        double t2 = bench_now();
        if (rc != P2_OK) {
            std::printf("   trial %d: p2 status %d\n", tr, rc);
            continue;
        }
        done++;
        t_p2 += t1 - t0;
        t_cv += t2 - t1;
        rms_p2 += info.final_rms * std::sqrt(2.0); /* per point, as OpenCV's */
        rms_cv += cv_rms;
        double p2v[4] = {kp.m[0][0], kp.m[1][1], kp.m[0][2], kp.m[1][2]};
        double cvv[4] = {kc.at<double>(0, 0), kc.at<double>(1, 1), kc.at<double>(0, 2),
                         kc.at<double>(1, 2)};
        for (int a = 0; a < 4; a++) {
            se_p2[a] += (p2v[a] - truth[a]) * (p2v[a] - truth[a]);
            se_cv[a] += (cvv[a] - truth[a]) * (cvv[a] - truth[a]);
        }
    }
    std::printf("\n3. calibration, %d trials of %d views x %d points, sigma %.1f px, no distortion\n",
                done, views, np, sigma);
    const char *names[4] = {"fx", "fy", "cx", "cy"};
    std::printf("   RMS error to the truth (px):");
    for (int a = 0; a < 4; a++)
        std::printf("  %s p2 %.3f / cv %.3f", names[a], std::sqrt(se_p2[a] / done),
                    std::sqrt(se_cv[a] / done));
    std::printf("\n   reprojection RMS per point: p2 %.4f, cv %.4f px\n", rms_p2 / done, rms_cv / done);
    std::printf("   time per calibration: p2 %.2f ms (10 H estimates + calibration), "
                "cv::calibrateCamera %.2f ms, ratio %.4f\n",
                1e3 * t_p2 / done, 1e3 * t_cv / done, t_p2 / t_cv);
}

int main()
{
    cv::setNumThreads(1);
    bench_motion();
    bench_pose();
    bench_calibrate();
    return 0;
}
