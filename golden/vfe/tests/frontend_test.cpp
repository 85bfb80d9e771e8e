// Keyframe logic and feature-track management on rendered sequences of a
// textured plane through the EuRoC stereo calibration: tracks against the
// projected truth, stereo points against the true geometry, RANSAC motion
// against the true motion; track ages; degenerate frames.
#include "navion/golden/vfe/frontend.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <map>

#include "navion/golden/common/euroc.h"
#include "plane_world.h"
#include "synthetic.h"

using namespace navion::golden::vfe;
namespace st = navion::golden::vfe::testing;
using navion::golden::PinholeRadtan;

namespace {

constexpr std::int64_t kFrameNs = 50'000'000;  // 20 Hz

struct Rig {
  PinholeRadtan cam0 = navion::golden::euroc_cam0(), cam1 = navion::golden::euroc_cam1();
  Eigen::Isometry3d T_c0_c1 = cam0.T_b_c.inverse() * cam1.T_b_c;
  cv::Mat1f texture = st::make_texture(1800, 1400, 41);
  st::PlaneWorld left{cam0, texture, 200.0, 3.0};
  st::PlaneWorld right{cam1, texture, 200.0, 3.0};

  // Left camera in the world at frame k: drifting sideways and forward,
  // turning about its y and x axes.
  Eigen::Isometry3d T_w_c0(int k) const {
    const double t = k * 0.05;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(0.25 * t, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(-0.1 * t, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.5 * t, 0.12 * t, 0.3 * t);
    return T;
  }
  // Body rotation between frames k-1 and k (what the IMU would give).
  Eigen::Matrix3d R_bprev_bcurr(int k) const {
    if (k == 0) return Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d R_c_b = cam0.T_b_c.rotation().transpose();
    const Eigen::Matrix3d R_w_bprev = T_w_c0(k - 1).rotation() * R_c_b;
    const Eigen::Matrix3d R_w_bcurr = T_w_c0(k).rotation() * R_c_b;
    return R_w_bprev.transpose() * R_w_bcurr;
  }
};

const Rig& rig() {
  static const Rig r;
  return r;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

TEST(FrontEnd, StereoSequenceAgainstGroundTruth) {
  const Rig& r = rig();
  VisionFrontEnd fe(VfeParams{}, r.cam0, r.cam1);
  std::map<std::uint64_t, Eigen::Vector3d>
      landmark;  // world point of each track, from its first pixel
  std::vector<double> track_err, depth_err;
  int keyframes = 0, last_kf = -1;
  for (int k = 0; k < 13; ++k) {
    const Eigen::Isometry3d T_w_c0 = r.T_w_c0(k);
    const cv::Mat left = r.left.render(T_w_c0), right = r.right.render(T_w_c0 * r.T_c0_c1);
    const FrameOutput& out = fe.process(k * kFrameNs, left, right, r.R_bprev_bcurr(k));
    ASSERT_NE(out.status, FrameStatus::kNoFeatures) << "frame " << k;
    // Keyframes every 0.2 s: frames 0, 4, 8, 12.
    EXPECT_EQ(out.keyframe, k % 4 == 0) << "frame " << k;
    for (const Observation& o : out.features) {
      ASSERT_LT((r.cam0.normalized_to_pixel(o.xn) - Eigen::Vector2d(o.px.x, o.px.y)).norm(), 1e-4)
          << "normalized coordinates of track " << o.id;
      const auto it = landmark.find(o.id);
      if (it == landmark.end()) {
        landmark[o.id] = r.left.intersect(T_w_c0, Eigen::Vector2d(o.px.x, o.px.y));
        continue;
      }
      const Eigen::Vector2d truth = r.cam0.project(T_w_c0.inverse() * it->second);
      track_err.push_back((truth - Eigen::Vector2d(o.px.x, o.px.y)).norm());
    }
    if (!out.keyframe) continue;
    ++keyframes;
    EXPECT_EQ(static_cast<int>(out.features.size()), 200) << "frame " << k << " topped up to 200";
    int valid = 0;
    for (const Observation& o : out.features) {
      if (o.stereo.status != StereoStatus::kValid) continue;
      ++valid;
      const Eigen::Vector3d truth =
          T_w_c0.inverse() * r.left.intersect(T_w_c0, Eigen::Vector2d(o.px.x, o.px.y));
      depth_err.push_back((o.stereo.p_c0 - truth).norm() / truth.norm());
    }
    std::map<StereoStatus, int> hist;
    for (const Observation& o : out.features) ++hist[o.stereo.status];
    std::string h;
    for (auto [s, c] : hist) h += std::string(to_string(s)) + ": " + std::to_string(c) + "; ";
    // With the mean fv as rectified focal length (stereoRectify, alpha -1)
    // the barrel-distorted frame edges map outside the rectified frame: a
    // template there is out of image, and only there.
    EXPECT_GE(valid, 130) << "frame " << k << ": stereo points " << h;
    for (const Observation& o : out.features)
      if (o.stereo.status == StereoStatus::kOutOfImage) {
        const Eigen::Vector2d q = o.stereo.left_rect;
        EXPECT_TRUE(q.x() < 25.5 || q.y() < 2.5 || q.x() > 752 - 26.5 || q.y() > 480 - 3.5)
            << "out of image at rectified " << q.transpose();
      }
    if (last_kf >= 0) {
      // Motion since the last keyframe, in the current left camera frame.
      const Eigen::Isometry3d T_curr_kf = T_w_c0.inverse() * r.T_w_c0(last_kf);
      ASSERT_EQ(out.mono.status, RansacStatus::kOk) << to_string(out.mono.status);
      EXPECT_LT(angle_deg(out.mono.translation, T_curr_kf.translation()), 3.0)
          << "mono direction " << out.mono.translation.transpose() << " vs "
          << T_curr_kf.translation().transpose();
      ASSERT_EQ(out.stereo.status, RansacStatus::kOk) << to_string(out.stereo.status);
      EXPECT_LT((out.stereo.translation - T_curr_kf.translation()).norm(), 0.02)
          << "stereo translation " << out.stereo.translation.transpose() << " vs "
          << T_curr_kf.translation().transpose();
      EXPECT_LT(Eigen::AngleAxisd(out.R_ckf_c * T_curr_kf.rotation()).angle(), 1e-9)
          << "rotation since the keyframe";
      EXPECT_LE(out.mono_removed + out.stereo_removed, 6)
          << "an outlier-free scene loses few tracks";
    }
    last_kf = k;
  }
  EXPECT_EQ(keyframes, 4);
  ASSERT_GT(track_err.size(), 1500u);
  std::cout << "[ measured ] tracking error median " << st::percentile(track_err, 0.5)
            << " px, 95th " << st::percentile(track_err, 0.95) << " px over " << track_err.size()
            << " observations; stereo relative 3D error median " << st::percentile(depth_err, 0.5)
            << ", 95th " << st::percentile(depth_err, 0.95) << "\n";
  // Tracks over up to 12 frames, relative to the first detection.
  EXPECT_LT(st::percentile(track_err, 0.5), 0.1) << "median tracking error px";
  EXPECT_LT(st::percentile(track_err, 0.95), 0.35) << "95th pct tracking error px";
  EXPECT_LT(st::percentile(depth_err, 0.5), 0.01) << "median relative stereo error";
  EXPECT_LT(st::percentile(depth_err, 0.95), 0.03) << "95th pct relative stereo error";
}

TEST(FrontEnd, MonoModeAndTrackAges) {
  const Rig& r = rig();
  VfeParams p;
  p.keyframe.stereo = false;
  p.keyframe.interval = 0.05;  // every frame a keyframe
  p.keyframe.max_track_age = 3;
  VisionFrontEnd fe(p, r.cam0, r.cam1);
  std::map<std::uint64_t, int> first_seen;
  for (int k = 0; k < 8; ++k) {
    const FrameOutput& out =
        fe.process(k * kFrameNs, r.left.render(r.T_w_c0(k)), cv::Mat(), r.R_bprev_bcurr(k));
    ASSERT_TRUE(out.keyframe);
    for (const Observation& o : out.features) {
      EXPECT_LE(o.age, 3) << "track " << o.id;
      EXPECT_EQ(o.stereo.status, StereoStatus::kNoRightImage) << "mono mode has no stereo";
      const auto [it, inserted] = first_seen.emplace(o.id, k);
      EXPECT_EQ(o.age, k - it->second + 1) << "track " << o.id << " age counts its keyframes";
    }
    // The 200 features of frame 0 end at frame 3, their replacements at 6.
    if (k == 3 || k == 6)
      EXPECT_GT(out.aged_out, 150) << "frame " << k << ": tracks end after 3 keyframes";
    if (k >= 1)
      EXPECT_EQ(out.mono.status, RansacStatus::kOk)
          << "frame " << k << ": " << to_string(out.mono.status);
    EXPECT_EQ(out.stereo.status, RansacStatus::kTooFewPoints) << "no stereo RANSAC in mono mode";
  }
}

// keyframe.interval 1e300 s: no interval keyframe after the first, and no
// float-to-int overflow converting it to nanoseconds (UBSan: float-cast-overflow).
TEST(FrontEnd, HugeKeyframeIntervalNeverElapses) {
  const Rig& r = rig();
  VfeParams p;
  p.keyframe.stereo = false;
  p.keyframe.interval = 1e300;
  p.keyframe.min_tracked = 0;
  VisionFrontEnd fe(p, r.cam0, r.cam1);
  for (int k = 0; k < 3; ++k) {
    const FrameOutput& out =
        fe.process(k * kFrameNs, r.left.render(r.T_w_c0(k)), cv::Mat(), r.R_bprev_bcurr(k));
    EXPECT_EQ(out.keyframe, k == 0) << "frame " << k;
  }
}

TEST(FrontEnd, TexturelessFrameAndLostTracks) {
  const Rig& r = rig();
  VisionFrontEnd fe(VfeParams{}, r.cam0, r.cam1);
  const cv::Mat wall(480, 752, CV_8U, cv::Scalar(235));
  // A white wall: nothing to detect, a clear status, no crash.
  const FrameOutput& a = fe.process(0, wall, wall, Eigen::Matrix3d::Identity());
  EXPECT_TRUE(a.keyframe);
  EXPECT_EQ(a.status, FrameStatus::kNoFeatures);
  EXPECT_EQ(a.detect_status, DetectStatus::kNoCandidates);
  // Texture appears: too few features forces a keyframe, which detects.
  const cv::Mat l1 = r.left.render(r.T_w_c0(1)), r1 = r.right.render(r.T_w_c0(1) * r.T_c0_c1);
  const FrameOutput& b = fe.process(kFrameNs, l1, r1, Eigen::Matrix3d::Identity());
  EXPECT_TRUE(b.keyframe);
  EXPECT_EQ(b.status, FrameStatus::kOk);
  EXPECT_EQ(b.features.size(), 200u);
  // The wall again: every track is lost; the keyframe finds nothing new.
  const FrameOutput& c = fe.process(2 * kFrameNs, wall, wall, Eigen::Matrix3d::Identity());
  EXPECT_EQ(c.lost, 200);
  EXPECT_TRUE(c.keyframe) << "below min_tracked";
  EXPECT_EQ(c.status, FrameStatus::kNoFeatures);
  EXPECT_EQ(c.mono.status, RansacStatus::kTooFewPoints);
  // Back to texture: all features were lost, detection starts afresh.
  const FrameOutput& d = fe.process(3 * kFrameNs, l1, r1, Eigen::Matrix3d::Identity());
  EXPECT_EQ(d.status, FrameStatus::kOk);
  EXPECT_EQ(d.features.size(), 200u);
}

TEST(FrontEnd, AllTracksLostToAnotherView) {
  const Rig& r = rig();
  VisionFrontEnd fe(VfeParams{}, r.cam0, r.cam1);
  const cv::Mat l0 = r.left.render(r.T_w_c0(0)), r0 = r.right.render(r.T_w_c0(0) * r.T_c0_c1);
  fe.process(0, l0, r0, Eigen::Matrix3d::Identity());
  // An unrelated frame: LK finds no window like its template (a few may
  // match by chance), and the keyframe that follows re-detects.
  const cv::Mat other = st::render(st::make_texture(752, 480, 77), cv::Matx33d::eye(), 752, 480);
  const FrameOutput& out = fe.process(kFrameNs, other, other, Eigen::Matrix3d::Identity());
  EXPECT_GE(out.lost, 190) << "tracked " << out.tracked;
  EXPECT_TRUE(out.keyframe);
  EXPECT_EQ(out.features.size(), 200u) << "re-detected";
}

TEST(FrontEnd, ZeroDisparityGivesNoStereoPoints) {
  // A plane 2 km away: the disparity is 0.02 px, below the search step; no
  // depth, a clear status, no crash, features still tracked.
  const Rig& r = rig();
  const double z = 2000.0, texels = 200.0 * 3.0 / z;
  const st::PlaneWorld far_left(r.cam0, r.texture, texels, z),
      far_right(r.cam1, r.texture, texels, z);
  VisionFrontEnd fe(VfeParams{}, r.cam0, r.cam1);
  const FrameOutput& out =
      fe.process(0, far_left.render(r.T_w_c0(0)), far_right.render(r.T_w_c0(0) * r.T_c0_c1),
                 Eigen::Matrix3d::Identity());
  std::map<StereoStatus, int> hist;
  for (const Observation& o : out.features) ++hist[o.stereo.status];
  EXPECT_EQ(out.status, FrameStatus::kOk);
  EXPECT_EQ(out.features.size(), 200u);
  EXPECT_EQ(hist[StereoStatus::kValid], 0) << "no depth from zero disparity";
  EXPECT_GT(hist[StereoStatus::kTooFar], 120) << "zero disparity is reported as too far";
}

TEST(FrontEnd, BadFramesAreClearErrors) {
  const Rig& r = rig();
  VisionFrontEnd fe(VfeParams{}, r.cam0, r.cam1);
  const auto message = [&](const cv::Mat& l, const cv::Mat& rr, std::int64_t t) {
    try {
      fe.process(t, l, rr, Eigen::Matrix3d::Identity());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const cv::Mat good = r.left.render(r.T_w_c0(0));
  EXPECT_NE(message(cv::Mat(), cv::Mat(), 0).find("left frame"), std::string::npos);
  EXPECT_NE(message(cv::Mat(480, 752, CV_8UC3), cv::Mat(), 0).find("3 channel"), std::string::npos);
  EXPECT_NE(message(cv::Mat(240, 376, CV_8UC1), cv::Mat(), 0).find("expected 8-bit grey 752x480"),
            std::string::npos);
  EXPECT_NE(message(good, cv::Mat(480, 752, CV_16UC1), 0).find("right frame"), std::string::npos);
  EXPECT_EQ(message(good, cv::Mat(), 100), "");
  EXPECT_NE(message(good, cv::Mat(), 100).find("does not follow"), std::string::npos);
}
