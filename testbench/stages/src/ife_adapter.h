// Stage ife through the IFE top navion_ife_preintegrate_top (C-sim or RTL):
// the keyframe interval's IMU, appended frame by frame by the pipeline, as
// one call of the top.
//   in   golden's integrate_interval rules decide, per appended frame
//        interval, its pieces and the rates at their ends
//        (interval_segments); the pieces of the whole keyframe interval
//        become the top's samples: one sample per piece boundary, stamped
//        with it and carrying the rates there (so the top, interpolating
//        between its samples, cuts at frame boundaries exactly where golden
//        does and takes golden's rates at every end: at a sample's own stamp
//        the interpolation is that sample), gyro and accel rounded to float
//        (the top's input width, as the chip's IMU interface);
//        [t_begin, t_end] = the interval's bounds; the bias point of the
//        last reset
//   out  the top's preint (everything golden's Preintegration exposes) ->
//        Preintegration::assign
// The top resets its output on every call, so the interval so far is
// recomputed when it is read after new samples (current(): the tracking
// prediction of a frame; keyframe(): the back end's IMU factor). Stats:
// calls = top calls; an RTL top adds its cycles (max_cycles: of one call).
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "backend_stages.h"

namespace navion::stages {

// Top::call(args of navion_ife_preintegrate_top), Top::cycles() after it.
// Keyframe is the top for keyframe(), Current the one for current().
template <class Keyframe, class Current>
class KernelIfe final : public golden::ife::PreintegrationStage {
 public:
  KernelIfe(const golden::ife::ImuParams& p, const char* impl)
      : PreintegrationStage(impl), params_(p), kp_(to_kernel(p)), pim_(p) {
    t_.resize(tops::kIfeMaxSamples);
    g_.resize(3 * tops::kIfeMaxSamples);
    a_.resize(3 * tops::kIfeMaxSamples);
  }
  void reset(const golden::ife::Vec3& bg, const golden::ife::Vec3& ba) override {
    bg_ = bg;
    ba_ = ba;
    segments_.clear();
    have_ = kNone;
  }
  void integrate(std::span<const ImuSample> samples, std::int64_t t_begin_ns,
                 std::int64_t t_end_ns) override {
    golden::ife::interval_segments(params_, samples, t_begin_ns, t_end_ns, segments_);
    have_ = kNone;
  }
  const golden::ife::Preintegration& current() override {
    if (have_ == kNone) run<Current>(kCurrent);
    return pim_;
  }
  const golden::ife::Preintegration& keyframe() override {
    // The same top computed the interval for current(): no second call.
    if (have_ != kKeyframe && !(std::is_same_v<Keyframe, Current> && have_ == kCurrent))
      run<Keyframe>(kKeyframe);
    return pim_;
  }

 private:
  enum Have { kNone, kCurrent, kKeyframe };
  template <class Top>
  void run(Have what) {
    have_ = what;
    const std::size_t m = segments_.size();
    if (m == 0) {
      pim_.reset(bg_, ba_);
      return;
    }
    const std::size_t n = m + 1;  // every piece's start, and the last one's end
    if (n > static_cast<std::size_t>(tops::kIfeMaxSamples))
      throw StageError("stage ife=" + stats_.implementation + ": " + std::to_string(n) +
                       " IMU samples in one keyframe interval, the top takes at most " +
                       std::to_string(tops::kIfeMaxSamples));
    const auto put = [&](std::size_t i, std::int64_t t, const golden::ife::Vec3& g,
                         const golden::ife::Vec3& a) {
      t_[i] = t;
      for (int c = 0; c < 3; ++c) {
        g_[3 * i + c] = static_cast<float>(g[c]);
        a_[3 * i + c] = static_cast<float>(a[c]);
      }
    };
    for (std::size_t i = 0; i < m; ++i) {
      const golden::ife::IntervalSegment& s = segments_[i];
      if (i > 0) {
        const golden::ife::IntervalSegment& p = segments_[i - 1];
        if (s.from_ns != p.to_ns)
          throw StageError("stage ife=" + stats_.implementation +
                           ": no IMU sample between t = " + std::to_string(p.to_ns) + " ns and " +
                           std::to_string(s.from_ns) + " ns inside a keyframe interval");
        if (s.gyro_from != p.gyro_to || s.accel_from != p.accel_to)
          throw StageError("stage ife=" + stats_.implementation +
                           ": at t = " + std::to_string(s.from_ns) +
                           " ns inside a keyframe interval the frame intervals on either side "
                           "have different IMU rates (one held the last sample: no sample "
                           "after the frame was given)");
      }
      put(i, s.from_ns, s.gyro_from, s.accel_from);
    }
    put(m, segments_.back().to_ns, segments_.back().gyro_to, segments_.back().accel_to);
    const double bg[3] = {bg_[0], bg_[1], bg_[2]}, ba[3] = {ba_[0], ba_[1], ba_[2]};
    Top::call(&kp_, bg, ba, t_.data(), g_.data(), a_.data(), static_cast<int>(n),
              segments_.front().from_ns, segments_.back().to_ns, &out_, &rep_);
    ++stats_.calls;
    const std::uint64_t c = Top::cycles();
    stats_.cycles += c;
    stats_.max_cycles = std::max(stats_.max_cycles, c);
    from_kernel(out_, pim_);
  }

  golden::ife::ImuParams params_;
  tops::ife_params kp_;
  golden::ife::Preintegration pim_;
  golden::ife::Vec3 bg_ = golden::ife::Vec3::Zero(), ba_ = golden::ife::Vec3::Zero();
  std::vector<golden::ife::IntervalSegment> segments_;
  Have have_ = kNone;
  std::vector<std::int64_t> t_;
  std::vector<float> g_, a_;
  tops::ife_preint out_{};
  tops::ife_report rep_{};
};

// The C simulation of the top (no cycles).
struct IfeCsim {
  template <class... A>
  static void call(A... a) {
    navion_ife_preintegrate_top(a...);
  }
  static std::uint64_t cycles() { return 0; }
};

}  // namespace navion::stages
