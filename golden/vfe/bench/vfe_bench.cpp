// Golden VFE speed on one core at the maximum configuration (200 features,
// 3 levels, 15x15 window, 30 iterations): tracking rate in frames/s and the
// keyframe front-end time in ms, on a rendered 752x480 stereo sequence of a
// textured plane through the EuRoC calibration.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include "../tests/plane_world.h"
#include "../tests/synthetic.h"
#include "navion/golden/common/euroc.h"
#include "navion/golden/vfe/frontend.h"

using namespace navion::golden::vfe;
namespace st = navion::golden::vfe::testing;

namespace {

constexpr int kFrames = 24;

struct Sequence {
  navion::golden::PinholeRadtan cam0 = navion::golden::euroc_cam0(),
                                cam1 = navion::golden::euroc_cam1();
  std::vector<cv::Mat> left, right;
  std::vector<Eigen::Matrix3d> R_bprev_bcurr;

  Sequence() {
    const cv::Mat1f tex = st::make_texture(1800, 1400, 41);
    const st::PlaneWorld wl(cam0, tex, 200.0, 3.0), wr(cam1, tex, 200.0, 3.0);
    const Eigen::Isometry3d T_c0_c1 = cam0.T_b_c.inverse() * cam1.T_b_c;
    const Eigen::Matrix3d R_c_b = cam0.T_b_c.rotation().transpose();
    Eigen::Matrix3d R_w_bprev = Eigen::Matrix3d::Identity();
    for (int k = 0; k < kFrames; ++k) {
      const double t = k * 0.05;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = (Eigen::AngleAxisd(0.25 * t, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(-0.1 * t, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
      T.translation() = Eigen::Vector3d(0.5 * t, 0.12 * t, 0.3 * t);
      left.push_back(wl.render(T));
      right.push_back(wr.render(T * T_c0_c1));
      const Eigen::Matrix3d R_w_b = T.rotation() * R_c_b;
      R_bprev_bcurr.push_back(k ? Eigen::Matrix3d(R_w_bprev.transpose() * R_w_b)
                                : Eigen::Matrix3d::Identity());
      R_w_bprev = R_w_b;
    }
  }
};

const Sequence& sequence() {
  static const Sequence s;
  return s;
}

// FT alone: pyramid and gradients of the new frame, then 200 features of
// the previous frame tracked through 3 levels. Every frame pair starts from
// 200 fresh detections (detected outside the timing), so all 200 are tracked
// each frame. Arg: 1 = epsilon stop (0.1 px), 0 = epsilon 0 (stops only on
// oscillation or after 30 iterations).
void BM_Tracking(benchmark::State& state) {
  const Sequence& s = sequence();
  FtParams p;
  if (state.range(0) == 0) p.epsilon = 0.0;
  ShiTomasiDetector fd{FdParams{}};
  std::vector<std::vector<cv::Point2f>> detections;
  for (const cv::Mat& img : s.left) {
    std::vector<Candidate> cands;
    fd.detect(img, cands);
    detections.push_back(fd.select(img, cands, {}, 200));
  }
  std::vector<cv::Point2f> next;
  std::vector<TrackInfo> info;
  ImagePyramid pyr[2];
  pyr[0].build(s.left[0], p.levels);
  const LkTracker lk(p);
  std::size_t k = 0;
  int cur = 0;
  std::int64_t frames = 0, features = 0, tracked = 0, iterations = 0;
  for (auto _ : state) {
    const std::size_t prev_k = k;
    k = (k + 1) % s.left.size();
    pyr[cur ^ 1].build(s.left[k], p.levels);
    if (k == 0) {  // the sequence wraps around: no motion model across the jump
      cur ^= 1;
      continue;
    }
    const std::vector<cv::Point2f>& prev = detections[prev_k];
    next = prev;
    info.resize(prev.size());
    lk.track(pyr[cur], pyr[cur ^ 1], prev, next, info);
    for (const TrackInfo& t : info) {
      tracked += t.status == TrackStatus::kTracked;
      iterations += t.iterations;
    }
    features += static_cast<std::int64_t>(prev.size());
    benchmark::DoNotOptimize(next.data());
    cur ^= 1;
    ++frames;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["features/frame"] = static_cast<double>(features) / static_cast<double>(frames);
  state.counters["tracked/frame"] = static_cast<double>(tracked) / static_cast<double>(frames);
  state.counters["L0 iters/feature"] =
      static_cast<double>(iterations) / static_cast<double>(std::max<std::int64_t>(features, 1));
}
BENCHMARK(BM_Tracking)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The whole front end on the 20 Hz sequence: non-keyframes (FT) and, every
// 0.2 s, keyframes (FT, mono and stereo RANSAC, UR, SM, FD).
void BM_FrontEndSequence(benchmark::State& state) {
  const Sequence& s = sequence();
  VfeParams p;
  p.keyframe.interval = state.range(0) ? 0.01 : 0.2;  // 1: every frame a keyframe
  std::int64_t frames = 0, keyframes = 0;
  for (auto _ : state) {
    VisionFrontEnd fe(p, s.cam0, s.cam1);
    for (int k = 0; k < kFrames; ++k) {
      const FrameOutput& out = fe.process(k * 50'000'000LL, s.left[static_cast<std::size_t>(k)],
                                          s.right[static_cast<std::size_t>(k)],
                                          s.R_bprev_bcurr[static_cast<std::size_t>(k)]);
      keyframes += out.keyframe;
      benchmark::DoNotOptimize(out.features.data());
    }
    frames += kFrames;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["s/frame"] = benchmark::Counter(
      static_cast<double>(frames), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["KF share"] = static_cast<double>(keyframes) / static_cast<double>(frames);
}
BENCHMARK(BM_FrontEndSequence)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The stages of a keyframe, one by one.
void BM_KeyframeStage(benchmark::State& state) {
  const Sequence& s = sequence();
  const VfeParams p;
  const int stage = static_cast<int>(state.range(0));
  ShiTomasiDetector fd(p.fd);
  std::vector<Candidate> cands;
  fd.detect(s.left[0], cands);
  const std::vector<cv::Point2f> pts = fd.select(s.left[0], cands, {}, 200);
  const StereoRectifier ur(s.cam0, s.cam1, p.ur);
  cv::Mat lr, rr;
  ur.rectify(s.left[0], s.right[0], lr, rr);
  const StereoMatcher sm(p.sm, ur.rectification());
  std::vector<Eigen::Vector3d> f0, f1;
  for (const auto& q : pts) {
    f0.push_back(s.cam0.bearing({q.x, q.y}));
    f1.push_back(s.cam0.bearing({q.x + 3.0, q.y + 0.5}));
  }
  for (auto _ : state) {
    switch (stage) {
      case 0:
        benchmark::DoNotOptimize(fd.detect(s.left[0], cands));
        break;
      case 1:
        benchmark::DoNotOptimize(fd.select(s.left[0], cands, {}, 200));
        break;
      case 2:
        ur.rectify(s.left[0], s.right[0], lr, rr);
        break;
      case 3:
        for (const auto& q : pts)
          benchmark::DoNotOptimize(sm.match(lr, rr, ur.rectify_left({q.x, q.y})));
        break;
      case 4:
        benchmark::DoNotOptimize(mono_ransac(f0, f1, Eigen::Matrix3d::Identity(), p.gv));
        break;
    }
  }
  static const char* names[] = {"FD detect (score + 1824 candidates)", "FD select 200 + subpixel",
                                "UR rectify pair", "SM 200 features", "GV mono RANSAC 200"};
  state.SetLabel(names[stage]);
}
BENCHMARK(BM_KeyframeStage)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
