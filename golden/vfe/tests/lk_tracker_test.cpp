// FT against cv::calcOpticalFlowPyrLK and against the exact motion of warped
// synthetic textures; pyramid against cv::pyrDown; degenerate inputs.
#include "navion/golden/vfe/lk_tracker.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "synthetic.h"

using namespace navion::golden::vfe;
namespace st = navion::golden::vfe::testing;

namespace {

constexpr int kW = 752, kH = 480;

struct Errors {
  double median = 0, p95 = 0, max = 0;
  int tracked = 0;
};

Errors errors(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b,
              const std::vector<TrackInfo>& info) {
  std::vector<double> e;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (info[i].status == TrackStatus::kTracked) e.push_back(cv::norm(a[i] - b[i]));
  Errors r;
  r.tracked = static_cast<int>(e.size());
  r.median = st::percentile(e, 0.5);
  r.p95 = st::percentile(e, 0.95);
  r.max = st::percentile(e, 1.0);
  return r;
}

std::ostream& operator<<(std::ostream& os, const Errors& e) {
  return os << "tracked " << e.tracked << ", median " << e.median << " px, 95th " << e.p95
            << " px, max " << e.max << " px";
}

struct Scene {
  cv::Mat a, b;
  std::vector<cv::Point2f> pts, truth;
};

Scene make_scene(const cv::Matx33d& Hb, std::uint64_t seed = 1) {
  const cv::Mat1f canvas = st::make_texture(kW, kH, seed);
  Scene s;
  s.a = st::render(canvas, cv::Matx33d::eye(), kW, kH);
  s.b = st::render(canvas, Hb, kW, kH);
  s.pts = st::grid_points(kW, kH, 20, 10, 40);
  for (const auto& p : s.pts) s.truth.push_back(st::apply(Hb, p));
  return s;
}

}  // namespace

TEST(Pyramid, MatchesOpenCvPyrDown) {
  const cv::Mat img = st::render(st::make_texture(kW, kH, 3), cv::Matx33d::eye(), kW, kH);
  ImagePyramid pyr;
  pyr.build(img, 3);
  cv::Mat ref;
  img.convertTo(ref, CV_32F);
  for (int l = 1; l < 3; ++l) {
    cv::Mat next;
    cv::pyrDown(ref, next);  // 5x5 Gaussian, BORDER_REFLECT_101
    ref = next;
    ASSERT_EQ(pyr.level(l).image.size(), ref.size()) << "level " << l;
    const double err = cv::norm(pyr.level(l).image, ref, cv::NORM_INF);
    EXPECT_LT(err, 1e-3) << "level " << l << " max |ours - cv::pyrDown| = " << err;
  }
  // Gradients against cv::Scharr / 32 on the interior (same kernel).
  cv::Mat gx;
  cv::Scharr(pyr.level(1).image, gx, CV_32F, 1, 0, 1.0 / 32.0, 0, cv::BORDER_REFLECT_101);
  const double gerr = cv::norm(pyr.level(1).grad_x, gx, cv::NORM_INF);
  EXPECT_LT(gerr, 1e-3) << "max |grad_x - cv::Scharr/32| = " << gerr;
}

TEST(LkTracker, MatchesOpenCvPyrLK) {
  // Rotation 1 deg, scale 1.01, shift (6.3, -4.1) px.
  const Scene s = make_scene(st::similarity(0.0175, 1.01, 6.3, -4.1, kW / 2.0, kH / 2.0));
  FtParams p;
  p.epsilon =
      0.01;  // tight stop so that the two implementations are compared, not their stop rules
  ImagePyramid pa, pb;
  pa.build(s.a, p.levels);
  pb.build(s.b, p.levels);
  std::vector<cv::Point2f> ours = s.pts;
  std::vector<TrackInfo> info(s.pts.size());
  LkTracker(p).track(pa, pb, s.pts, ours, info);

  std::vector<cv::Point2f> ref;
  std::vector<unsigned char> status;
  std::vector<float> err;
  cv::calcOpticalFlowPyrLK(s.a, s.b, s.pts, ref, status, err, cv::Size(p.window, p.window),
                           p.levels - 1,
                           cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                            p.max_iterations, p.epsilon));
  for (std::size_t i = 0; i < status.size(); ++i)
    ASSERT_TRUE(status[i]) << "OpenCV lost point " << i;
  const Errors vs_cv = errors(ours, ref, info);
  const Errors vs_truth = errors(ours, s.truth, info);
  const Errors cv_truth = errors(ref, s.truth, info);
  EXPECT_EQ(vs_cv.tracked, static_cast<int>(s.pts.size()));
  // OpenCV interpolates with 14-bit fixed-point weights; agreement to a few
  // hundredths of a pixel is the expected match of the two implementations.
  EXPECT_LT(vs_cv.median, 0.01) << "ours vs OpenCV: " << vs_cv;
  EXPECT_LT(vs_cv.p95, 0.03) << "ours vs OpenCV: " << vs_cv;
  // The rendering (cubic warp, 8-bit rounding) and the translation-only window
  // model leave ~0.04 px for both implementations.
  EXPECT_LT(vs_truth.median, 0.06)
      << "ours vs truth: " << vs_truth << " (OpenCV vs truth: " << cv_truth << ")";
  EXPECT_LT(vs_truth.p95, 0.12) << "ours vs truth: " << vs_truth
                                << " (OpenCV vs truth: " << cv_truth << ")";
}

TEST(LkTracker, DefaultParamsTrackToTruth) {
  const Scene s = make_scene(st::similarity(-0.01, 0.995, -9.6, 7.2, kW / 2.0, kH / 2.0), 5);
  const FtParams p;  // epsilon 0.1: the last step is below 0.1 px
  ImagePyramid pa, pb;
  pa.build(s.a, p.levels);
  pb.build(s.b, p.levels);
  std::vector<cv::Point2f> ours = s.pts;
  std::vector<TrackInfo> info(s.pts.size());
  LkTracker(p).track(pa, pb, s.pts, ours, info);
  const Errors e = errors(ours, s.truth, info);
  // 16 px of motion on a texture with fine detail: a point may converge to a
  // wrong place, and the photometric check must then reject it.
  EXPECT_GE(e.tracked, 198) << e;
  EXPECT_LT(e.max, 0.3) << "no wrong match is reported as tracked: " << e;
  EXPECT_LT(e.median, 0.05) << e;
  EXPECT_LT(e.p95, 0.12) << e;
}

TEST(LkTracker, PyramidReachesLargeMotion) {
  // 18 px is far beyond one 15x15 window but within 3 levels; OpenCV with the
  // same window and levels is the reference for how many points make it.
  const Scene s = make_scene(st::similarity(0, 1, 16.0, -8.5, 0, 0), 7);
  for (int levels : {1, 3}) {
    FtParams p;
    p.levels = levels;
    ImagePyramid pa, pb;
    pa.build(s.a, p.levels);
    pb.build(s.b, p.levels);
    std::vector<cv::Point2f> ours = s.pts;
    std::vector<TrackInfo> info(s.pts.size());
    LkTracker(p).track(pa, pb, s.pts, ours, info);
    std::vector<cv::Point2f> ref;
    std::vector<unsigned char> status;
    std::vector<float> err;
    cv::calcOpticalFlowPyrLK(
        s.a, s.b, s.pts, ref, status, err, cv::Size(p.window, p.window), levels - 1,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, p.epsilon));
    int good = 0, cv_good = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      good += info[i].status == TrackStatus::kTracked && cv::norm(ours[i] - s.truth[i]) < 0.2;
      cv_good += status[i] && cv::norm(ref[i] - s.truth[i]) < 0.2;
    }
    if (levels == 3) {
      EXPECT_GE(good, 175) << "3 levels: " << good << " of " << ours.size()
                           << " within 0.2 px (OpenCV " << cv_good << ")";
      EXPECT_GE(good, cv_good - 4)
          << "3 levels: ours " << good << ", OpenCV " << cv_good << " within 0.2 px";
    } else {
      EXPECT_LT(good, 40) << "1 level should not reach 18 px: " << good << " within 0.2 px (OpenCV "
                          << cv_good << ")";
    }
  }
}

TEST(LkTracker, GyroPredictionHandlesFastRotation) {
  // Pure rotation of a pinhole camera: the image moves by the homography
  // K R K^-1 exactly; 4 deg of yaw is ~32 px, 3 deg of pitch ~24 px, beyond
  // the pyramid's reach together with the roll.
  navion::golden::PinholeRadtan cam;
  cam.fu = cam.fv = 458.0;
  cam.cu = kW / 2.0;
  cam.cv = kH / 2.0;
  const Eigen::Matrix3d R_curr_prev = (Eigen::AngleAxisd(0.07, Eigen::Vector3d::UnitY()) *
                                       Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitX()) *
                                       Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitZ()))
                                          .toRotationMatrix();
  const Eigen::Matrix3d He = cam.K() * R_curr_prev * cam.K().inverse();
  cv::Matx33d H;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) H(r, c) = He(r, c);
  Scene s = make_scene(H, 9);
  const FtParams p;
  ImagePyramid pa, pb;
  pa.build(s.a, p.levels);
  pb.build(s.b, p.levels);
  const LkTracker lk(p);
  for (bool predict : {false, true}) {
    std::vector<cv::Point2f> ours = s.pts;
    if (predict) predict_from_rotation(cam, R_curr_prev, s.pts, ours);
    std::vector<TrackInfo> info(s.pts.size());
    lk.track(pa, pb, s.pts, ours, info);
    int good = 0, inside = 0;
    std::vector<double> e;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      const bool in = s.truth[i].x > 10 && s.truth[i].y > 10 && s.truth[i].x < kW - 10 &&
                      s.truth[i].y < kH - 10;
      if (!in) continue;
      ++inside;
      const double d =
          info[i].status == TrackStatus::kTracked ? cv::norm(ours[i] - s.truth[i]) : 1e9;
      good += d < 0.5;
      e.push_back(d);
    }
    // The window model is a translation; the perspective change of the
    // patches under 4 deg of yaw leaves a few tenths of a pixel at the edges.
    if (predict) {
      EXPECT_GE(good, inside * 97 / 100)
          << "with gyro prediction " << good << " of " << inside << " within 0.5 px";
      EXPECT_LT(st::percentile(e, 0.5), 0.1) << "median error with prediction";
    } else {
      EXPECT_LT(good, inside / 2) << "without prediction " << good << " of " << inside
                                  << " within 0.5 px";
    }
  }
}

TEST(LkTracker, TexturelessFrameIsLowTexture) {
  const cv::Mat wall(kH, kW, CV_8U, cv::Scalar(200));
  const FtParams p;
  ImagePyramid pa, pb;
  pa.build(wall, p.levels);
  pb.build(wall, p.levels);
  const auto pts = st::grid_points(kW, kH, 10, 5, 40);
  std::vector<cv::Point2f> out = pts;
  std::vector<TrackInfo> info(pts.size());
  LkTracker(p).track(pa, pb, pts, out, info);
  for (std::size_t i = 0; i < pts.size(); ++i)
    EXPECT_EQ(info[i].status, TrackStatus::kLowTexture)
        << "point " << i << ": " << to_string(info[i].status);
}

TEST(LkTracker, PointsLeavingTheFrameAreOutOfBounds) {
  const Scene s = make_scene(st::similarity(0, 1, 5, 0, 0, 0), 11);
  const FtParams p;
  ImagePyramid pa, pb;
  pa.build(s.a, p.levels);
  pb.build(s.b, p.levels);
  // On the edge, outside, and pushed out by the initial guess.
  const std::vector<cv::Point2f> pts = {
      {3.f, 100.f}, {-20.f, 50.f}, {400.f, 478.f}, {748.f, 240.f}, {300.f, 200.f}};
  std::vector<cv::Point2f> out = pts;
  out[4] = {900.f, 200.f};
  std::vector<TrackInfo> info(pts.size());
  LkTracker(p).track(pa, pb, pts, out, info);
  for (std::size_t i = 0; i < pts.size(); ++i)
    EXPECT_EQ(info[i].status, TrackStatus::kOutOfBounds)
        << "point " << i << ": " << to_string(info[i].status);
}

// Points far beyond int (a prediction from a focal length of 1e300 or 1e-300)
// and NaN are out of bounds, without the float-to-int overflow of a plain cast
// (UBSan flags it: float-cast-overflow).
TEST(LkTracker, PointsBeyondIntAndNanAreOutOfBounds) {
  const Scene s = make_scene(st::similarity(0, 1, 5, 0, 0, 0), 11);
  const FtParams p;
  ImagePyramid pa, pb;
  pa.build(s.a, p.levels);
  pb.build(s.b, p.levels);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<cv::Point2f> pts = {{3e30f, 100.f}, {100.f, -3e30f}, {nan, 100.f},
                                        {300.f, 200.f}, {300.f, 200.f},  {300.f, 200.f}};
  std::vector<cv::Point2f> out = pts;
  out[3] = {3e30f, 200.f};
  out[4] = {-inf, 200.f};
  out[5] = {300.f, nan};
  std::vector<TrackInfo> info(pts.size());
  LkTracker(p).track(pa, pb, pts, out, info);
  for (std::size_t i = 0; i < pts.size(); ++i)
    EXPECT_EQ(info[i].status, TrackStatus::kOutOfBounds)
        << "point " << i << ": " << to_string(info[i].status);
}
