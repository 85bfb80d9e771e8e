// Rendered images against geometry: OpenCV's LK between two frames follows the motion
// of known 3D points projected by OpenCV, and rectified stereo disparity is fx * b / z.
#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "navion/synth/generator.h"

namespace navion::synth {
namespace {

cv::Mat K_of(const CameraCalibration& c) {
  return (cv::Mat_<double>(3, 3) << c.intrinsics[0], 0, c.intrinsics[2], 0, c.intrinsics[1],
          c.intrinsics[3], 0, 0, 1);
}
cv::Mat D_of(const CameraCalibration& c) {
  return (cv::Mat_<double>(1, 4) << c.distortion[0], c.distortion[1], c.distortion[2],
          c.distortion[3]);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// A generator shared by the tests of this file (scene and ray tables are built once).
Generator& generator() {
  static Generator g([] {
    GeneratorOptions o;
    o.preset = "easy";
    o.seed = 3;
    o.duration_s = 10;
    return o;
  }());
  return g;
}

// World point seen at camera-frame normalized coordinates (x, y), if the surface around
// it is one face (no silhouette within `margin` of the ray).
std::optional<Eigen::Vector3d> surface_point(const Scene& scene, const Eigen::Isometry3d& T_w_c,
                                             double x, double y, double margin) {
  auto cast = [&](double dx, double dy) {
    return scene.intersect(T_w_c.translation(),
                           T_w_c.linear() * Eigen::Vector3d(x + dx, y + dy, 1.0));
  };
  const auto h = cast(0, 0);
  if (!h) return std::nullopt;
  for (auto [dx, dy] : {std::pair{margin, 0.0}, {-margin, 0.0}, {0.0, margin}, {0.0, -margin}}) {
    const auto n = cast(dx, dy);
    if (!n || n->object != h->object || n->face != h->face) return std::nullopt;
  }
  return h->point;
}

TEST(SynthRender, LucasKanadeFollowsProjectedMotion) {
  Generator& g = generator();
  const auto cal = g.calibration().cameras[0];
  std::vector<double> errors;
  std::size_t tracked = 0, candidates = 0;
  for (double t1 : {4.0, 6.35, 8.7}) {
    const double t2 = t1 + 0.05;
    const std::uint64_t f1 = static_cast<std::uint64_t>(t1 * 20), f2 = f1 + 1;
    const cv::Mat I1 = g.render_stereo(t1, f1).first, I2 = g.render_stereo(t2, f2).first;
    std::vector<cv::Point2f> p1;
    cv::goodFeaturesToTrack(I1, p1, 300, 0.01, 12, cv::noArray(), 5);
    std::vector<cv::Point2d> p1d(p1.begin(), p1.end()), xy;
    cv::undistortPoints(
        p1d, xy, K_of(cal), D_of(cal), cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
    const Eigen::Isometry3d T1 = g.T_w_c(0, t1), T2 = g.T_w_c(0, t2);
    std::vector<cv::Point2f> good1;
    std::vector<cv::Point3d> world_in_c2;
    for (std::size_t i = 0; i < p1.size(); ++i) {
      const auto P = surface_point(g.scene(), T1, xy[i].x, xy[i].y, 12.0 / cal.intrinsics[0]);
      if (!P) continue;
      const Eigen::Vector3d Pc2 = T2.inverse() * *P;
      good1.push_back(p1[i]);
      world_in_c2.emplace_back(Pc2.x(), Pc2.y(), Pc2.z());
    }
    candidates += good1.size();
    std::vector<cv::Point2d> predicted;
    cv::projectPoints(world_in_c2, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_of(cal), D_of(cal),
                      predicted);
    std::vector<cv::Point2f> p2;
    std::vector<unsigned char> status;
    std::vector<float> err;
    cv::calcOpticalFlowPyrLK(
        I1, I2, good1, p2, status, err, cv::Size(21, 21), 3,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-4));
    for (std::size_t i = 0; i < good1.size(); ++i) {
      if (!status[i] || predicted[i].x < 10 || predicted[i].y < 10 ||
          predicted[i].x > cal.width - 11 || predicted[i].y > cal.height - 11) {
        continue;
      }
      ++tracked;
      errors.push_back(std::hypot(p2[i].x - predicted[i].x, p2[i].y - predicted[i].y));
    }
  }
  ASSERT_GT(tracked, 300u) << "too few trackable corners (" << candidates << " candidates)";
  const double med = percentile(errors, 0.5), p90 = percentile(errors, 0.9);
  std::printf("LK vs projected motion: %zu features, median %.4f px, 90%% %.4f px\n", tracked, med,
              p90);
  EXPECT_LT(med, 0.1) << "median |LK - projection| over " << tracked << " features";
  EXPECT_LT(p90, 0.3) << "90th percentile |LK - projection|";
}

TEST(SynthRender, RectifiedStereoDisparityIsFocalTimesBaselineOverDepth) {
  Generator& g = generator();
  const auto c0 = g.calibration().cameras[0], c1 = g.calibration().cameras[1];
  const cv::Size size(c0.width, c0.height);
  // X_c1 = R X_c0 + T.
  const Eigen::Isometry3d T_c1_c0 = g.T_w_c(1, 0).inverse() * g.T_w_c(0, 0);
  cv::Mat R(3, 3, CV_64F), T(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) {
    T.at<double>(r) = T_c1_c0.translation()[r];
    for (int c = 0; c < 3; ++c) R.at<double>(r, c) = T_c1_c0.linear()(r, c);
  }
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K_of(c0), D_of(c0), K_of(c1), D_of(c1), size, R, T, R1, R2, P1, P2, Q,
                    cv::CALIB_ZERO_DISPARITY, 0);
  cv::Mat m0x, m0y, m1x, m1y;
  cv::initUndistortRectifyMap(K_of(c0), D_of(c0), R1, P1, size, CV_32FC1, m0x, m0y);
  cv::initUndistortRectifyMap(K_of(c1), D_of(c1), R2, P2, size, CV_32FC1, m1x, m1y);
  const double f = P1.at<double>(0, 0), cx = P1.at<double>(0, 2), cy = P1.at<double>(1, 2);
  const double baseline = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
  EXPECT_NEAR(baseline, 0.1101, 5e-4);
  Eigen::Matrix3d R1e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R1e(r, c) = R1.at<double>(r, c);

  std::vector<double> errors, row_errors;
  for (double t : {3.0, 5.55, 7.9}) {
    const auto [left, right] = g.render_stereo(t, static_cast<std::uint64_t>(t * 20));
    cv::Mat rl, rr;
    cv::remap(left, rl, m0x, m0y, cv::INTER_LINEAR);
    cv::remap(right, rr, m1x, m1y, cv::INTER_LINEAR);
    std::vector<cv::Point2f> pl;
    cv::goodFeaturesToTrack(rl, pl, 300, 0.01, 12, cv::noArray(), 5);
    const Eigen::Isometry3d T_w_c0 = g.T_w_c(0, t);
    std::vector<cv::Point2f> keep;
    std::vector<double> expected;
    for (const cv::Point2f& p : pl) {
      if (p.x < 60 || p.x > size.width - 20 || p.y < 20 || p.y > size.height - 20) continue;
      // Rectified ray -> cam0 ray (R1 rotates cam0 into the rectified frame).
      const Eigen::Vector3d ray_rect((p.x - cx) / f, (p.y - cy) / f, 1.0);
      const Eigen::Vector3d ray_c0 = R1e.transpose() * ray_rect;
      const auto P = surface_point(g.scene(), T_w_c0, ray_c0.x() / ray_c0.z(),
                                   ray_c0.y() / ray_c0.z(), 12.0 / f);
      if (!P) continue;
      const double z = (R1e * (T_w_c0.inverse() * *P)).z();
      keep.push_back(p);
      expected.push_back(f * baseline / z);
    }
    std::vector<cv::Point2f> pr;
    std::vector<unsigned char> status;
    std::vector<float> err;
    cv::calcOpticalFlowPyrLK(
        rl, rr, keep, pr, status, err, cv::Size(21, 21), 4,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-4));
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (!status[i]) continue;
      errors.push_back(std::abs((keep[i].x - pr[i].x) - expected[i]));
      row_errors.push_back(std::abs(keep[i].y - pr[i].y));
    }
  }
  ASSERT_GT(errors.size(), 300u);
  const double med = percentile(errors, 0.5), p90 = percentile(errors, 0.9),
               row = percentile(row_errors, 0.5);
  std::printf(
      "stereo disparity vs fx*b/z: %zu features, median %.4f px, 90%% %.4f px, row offset median "
      "%.4f px\n",
      errors.size(), med, p90, row);
  EXPECT_LT(med, 0.1) << "median |disparity - f b / z|";
  EXPECT_LT(p90, 0.3);
  EXPECT_LT(row, 0.1) << "median vertical offset after rectification";
}

TEST(SynthRender, DeterministicPerSeedAndFrame) {
  Generator& g = generator();
  const auto a = g.render_stereo(5.0, 100), b = g.render_stereo(5.0, 100),
             c = g.render_stereo(5.0, 101);
  EXPECT_EQ(cv::countNonZero(a.first != b.first), 0);
  EXPECT_EQ(cv::countNonZero(a.second != b.second), 0);
  EXPECT_GT(cv::countNonZero(a.first != c.first), 1000) << "noise must change with the frame index";
}

TEST(SynthRender, TextureHasCornersAtManyScales) {
  // Shi-Tomasi corners found at three pyramid levels of a rendered image.
  Generator& g = generator();
  cv::Mat img = g.render_stereo(6.0, 120).first;
  for (int level = 0; level < 3; ++level) {
    std::vector<cv::Point2f> corners;
    cv::goodFeaturesToTrack(img, corners, 1000, 0.01, 5);
    EXPECT_GT(corners.size(), level == 0 ? 400u : 100u) << "pyramid level " << level;
    cv::pyrDown(img, img);
  }
}

}  // namespace
}  // namespace navion::synth
