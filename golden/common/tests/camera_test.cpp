// Camera model against OpenCV's projectPoints / undistortPoints and a
// numerical derivative; EuRoC sensor.yaml loading.
#include "navion/golden/common/camera.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <random>

#include "navion/golden/common/euroc.h"
#include "navion/golden/common/yaml_params.h"
#include "navion/test/temp_file.h"

using navion::golden::PinholeRadtan;

namespace {

cv::Mat K_of(const PinholeRadtan& c) {
  cv::Mat k;
  cv::eigen2cv(c.K(), k);
  return k;
}
cv::Mat D_of(const PinholeRadtan& c) { return (cv::Mat_<double>(1, 4) << c.k1, c.k2, c.p1, c.p2); }

}  // namespace

TEST(Camera, ProjectMatchesOpenCvProjectPoints) {
  const PinholeRadtan cam = navion::golden::euroc_cam0();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.7, 0.7), z(0.5, 20.0);
  std::vector<cv::Point3d> pts;
  for (int i = 0; i < 500; ++i) {
    const double d = z(rng);
    pts.emplace_back(u(rng) * d, u(rng) * 0.6 * d, d);
  }
  std::vector<cv::Point2d> ref;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_of(cam), D_of(cam), ref);
  double worst = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d px = cam.project({pts[i].x, pts[i].y, pts[i].z});
    worst = std::max(worst, (px - Eigen::Vector2d(ref[i].x, ref[i].y)).norm());
  }
  EXPECT_LT(worst, 1e-9) << "max |project - cv::projectPoints| = " << worst << " px";
}

TEST(Camera, UndistortMatchesOpenCvAndRoundTrips) {
  const PinholeRadtan cam = navion::golden::euroc_cam0();
  std::vector<cv::Point2d> px;
  for (int y = 0; y < cam.height; y += 24)
    for (int x = 0; x < cam.width; x += 24) px.emplace_back(x, y);
  std::vector<cv::Point2d> ref;
  cv::undistortPoints(px, ref, K_of(cam), D_of(cam), cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT, 200, 0));
  double worst_cv = 0, worst_trip = 0;
  for (std::size_t i = 0; i < px.size(); ++i) {
    const Eigen::Vector2d p(px[i].x, px[i].y);
    const Eigen::Vector2d xn = cam.pixel_to_normalized(p);
    worst_cv = std::max(worst_cv, cam.fu * (xn - Eigen::Vector2d(ref[i].x, ref[i].y)).norm());
    worst_trip = std::max(worst_trip, (cam.normalized_to_pixel(xn) - p).norm());
  }
  // OpenCV's fixed-point iteration after 200 steps and Gauss-Newton agree to
  // far below a pixel; the round trip is exact to rounding.
  EXPECT_LT(worst_cv, 1e-6) << "max |undistort - cv::undistortPoints| = " << worst_cv << " px";
  EXPECT_LT(worst_trip, 1e-8) << "max round-trip error " << worst_trip << " px";
}

TEST(Camera, DistortJacobianMatchesNumericalDerivative) {
  const PinholeRadtan cam = navion::golden::euroc_cam1();
  const double h = 1e-6;
  for (const Eigen::Vector2d& xn :
       {Eigen::Vector2d(0.1, -0.2), Eigen::Vector2d(-0.6, 0.45), Eigen::Vector2d(0, 0)}) {
    Eigen::Matrix2d num;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d d = Eigen::Vector2d::Zero();
      d[k] = h;
      num.col(k) = (cam.distort(xn + d) - cam.distort(xn - d)) / (2 * h);
    }
    const double err = (num - cam.distort_jacobian(xn)).cwiseAbs().maxCoeff();
    EXPECT_LT(err, 1e-8) << "at " << xn.transpose() << "\nnumerical\n"
                         << num << "\nanalytic\n"
                         << cam.distort_jacobian(xn);
  }
}

namespace {

using navion::test::write_temp;

const char* kSensorYaml = R"(%YAML:1.0
sensor_type: camera
comment: VI-Sensor cam0 (MT9M034)
T_BS:
  cols: 4
  rows: 4
  data: [0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,
         0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768,
        -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,
         0.0, 0.0, 0.0, 1.0]
rate_hz: 20
resolution: [752, 480]
camera_model: pinhole
intrinsics: [458.654, 457.296, 367.215, 248.375]
distortion_model: radial-tangential
distortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]
)";

}  // namespace

TEST(Camera, LoadsEurocSensorYaml) {
  const auto path = write_temp("navion_cam0_sensor", kSensorYaml);
  const PinholeRadtan cam = navion::golden::load_euroc_camera(path);
  EXPECT_EQ(cam, navion::golden::euroc_cam0());
}

TEST(Camera, BadSensorYamlNamesFileAndField) {
  std::string text = kSensorYaml;
  text.replace(text.find("[458.654, 457.296, 367.215, 248.375]"), 36,
               "[458.654, 457.296, 367.215]");
  const auto path = write_temp("navion_bad_sensor", text);
  try {
    navion::golden::load_euroc_camera(path);
    FAIL() << "no error for 3 intrinsics";
  } catch (const navion::golden::ParamError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("intrinsics"), std::string::npos) << what;
  }
  EXPECT_THROW(navion::golden::load_euroc_camera("/nonexistent/sensor.yaml"),
               navion::golden::ParamError);
}
