// Camera model and ray table against OpenCV's projectPoints / undistortPoints.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "navion/synth/camera.h"
#include "navion/synth/random.h"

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

TEST(SynthCamera, ProjectionMatchesOpenCV) {
  for (const auto& cal : euroc_calibration().cameras) {
    const PinholeRadTan cam = PinholeRadTan::from(cal);
    Rng rng(3);
    std::vector<cv::Point3d> pts;
    for (int i = 0; i < 500; ++i)
      pts.emplace_back(rng.uniform(-3, 3), rng.uniform(-2, 2), rng.uniform(1.5, 8));
    std::vector<cv::Point2d> ref;
    cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_of(cal), D_of(cal), ref);
    double worst = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d uv = cam.project({pts[i].x, pts[i].y, pts[i].z});
      worst = std::max(worst, std::hypot(uv.x() - ref[i].x, uv.y() - ref[i].y));
    }
    EXPECT_LT(worst, 1e-9) << "max |project - cv::projectPoints| = " << worst << " px";
  }
}

TEST(SynthCamera, UndistortionMatchesOpenCV) {
  const auto cal = euroc_calibration().cameras[0];
  const PinholeRadTan cam = PinholeRadTan::from(cal);
  std::vector<cv::Point2d> px;
  for (int v = 0; v < cal.height; v += 37)
    for (int u = 0; u < cal.width; u += 41) px.emplace_back(u, v);
  px.emplace_back(0, 0);
  px.emplace_back(cal.width - 1, cal.height - 1);
  std::vector<cv::Point2d> ref;
  cv::undistortPoints(
      px, ref, K_of(cal), D_of(cal), cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-15));
  double worst = 0, worst_rt = 0;
  for (std::size_t i = 0; i < px.size(); ++i) {
    const auto xy = cam.undistort({px[i].x, px[i].y});
    ASSERT_TRUE(xy.has_value()) << px[i];
    worst = std::max(worst, std::hypot(xy->x() - ref[i].x, xy->y() - ref[i].y));
    const Eigen::Vector2d back = cam.project({xy->x(), xy->y(), 1.0});
    worst_rt = std::max(worst_rt, std::hypot(back.x() - px[i].x, back.y() - px[i].y));
  }
  // OpenCV's fixed-point iteration stops short at the strongly distorted corners.
  EXPECT_LT(worst, 1e-5) << "max |undistort - cv::undistortPoints| = " << worst << " (normalized)";
  EXPECT_LT(worst_rt, 1e-9) << "max reprojection error of undistort = " << worst_rt << " px";
}

TEST(SynthCamera, DistortionJacobianMatchesNumericalDerivative) {
  const PinholeRadTan cam = PinholeRadTan::from(euroc_calibration().cameras[1]);
  Rng rng(5);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector2d xy(rng.uniform(-0.8, 0.8), rng.uniform(-0.55, 0.55));
    const double h = 1e-6;
    Eigen::Matrix2d num;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d d = Eigen::Vector2d::Zero();
      d[k] = h;
      num.col(k) = (cam.distort(xy + d) - cam.distort(xy - d)) / (2 * h);
    }
    EXPECT_LT((num - cam.distort_jacobian(xy)).cwiseAbs().maxCoeff(), 1e-8)
        << "at " << xy.transpose();
  }
}

TEST(SynthCamera, RayTableHoldsUndistortedRays) {
  const PinholeRadTan cam = PinholeRadTan::from(euroc_calibration().cameras[0]);
  const RayTable t = RayTable::build(cam, 0.2);
  ASSERT_EQ(t.x.size(), 752u * 480u);
  double worst = 0, worst_fp = 0;
  for (int v = 0; v < 480; v += 29) {
    for (int u = 0; u < 752; u += 31) {
      const std::size_t i = static_cast<std::size_t>(v) * 752 + u;
      const Eigen::Vector2d uv = cam.project({t.x[i], t.y[i], 1.0});
      worst = std::max(worst, (uv - Eigen::Vector2d(u, v)).norm());
      // The pixel's angular size against the angle between neighbouring pixels' rays.
      if (u > 0 && u + 1 < 752 && v > 0 && v + 1 < 480) {
        auto unit = [&](std::size_t k) {
          return Eigen::Vector3d(t.x[k], t.y[k], 1.0).normalized();
        };
        const double ax = std::acos(unit(i - 1).dot(unit(i + 1))) / 2,
                     ay = std::acos(unit(i - 752).dot(unit(i + 752))) / 2;
        const double rn = Eigen::Vector3d(t.x[i], t.y[i], 1.0).norm();
        const double angle = t.footprint[i] / std::pow(rn, 1.5);
        worst_fp = std::max(worst_fp, std::abs(angle / std::sqrt(ax * ay) - 1.0));
      }
    }
  }
  EXPECT_LT(worst, 2e-3) << "max reprojection of the float ray table = " << worst << " px";
  EXPECT_LT(worst_fp, 0.02) << "pixel angular size off by " << worst_fp * 100 << " %";
  EXPECT_FLOAT_EQ(t.vignette[240 * 752 + 367],
                  1.0f - 0.2f * (0.215f * 0.215f + 8.375f * 8.375f) /
                             (0.25f * (752.f * 752.f + 480.f * 480.f)));
}

}  // namespace
}  // namespace navion::synth
