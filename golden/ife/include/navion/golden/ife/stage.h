// The IMU front end as an exchangeable pipeline stage: the preintegration of
// the IMU between two keyframes, appended frame by frame. The pipeline
// (golden/vio) starts an interval at a keyframe with the new bias point,
// appends the IMU of every frame interval, reads the interval so far for the
// tracking-rate prediction of every frame and the whole interval at the next
// keyframe (the IMU factor of the back end). The golden implementation is
// Preintegration + integrate_interval of this library; testbench/stages adds
// the IFE kernel's top in C simulation and RTL.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "navion/golden/ife/preintegration.h"

namespace navion::golden::ife {

// What a stage of the IFE or the BE reports: its implementation, calls and,
// for RTL stages, the clock cycles of the Verilated model (0 otherwise).
struct StageStats {
  std::string stage;             // ife, be
  std::string implementation;    // golden, csim, rtl
  std::uint64_t calls = 0;       // ife: intervals preintegrated; be: keyframes
  std::uint64_t cycles = 0;      // RTL clock cycles over the run
  std::uint64_t max_cycles = 0;  // largest cycle count of one call
  // RTL clock cycles over the run by part, in the stage's order (be: its
  // tops); empty when the stage has no parts. They sum to cycles.
  std::vector<std::pair<std::string, std::uint64_t>> part_cycles;
};

class PreintegrationStage {
 public:
  virtual ~PreintegrationStage() = default;
  // Starts a new keyframe interval at the bias point (bg, ba).
  virtual void reset(const Vec3& bias_gyro, const Vec3& bias_accel) = 0;
  // Appends [t_begin, t_end] from the samples (integrate_interval's rules;
  // consecutive calls continue where the previous one ended).
  virtual void integrate(std::span<const ImuSample> samples, std::int64_t t_begin_ns,
                         std::int64_t t_end_ns) = 0;
  // The interval so far, for the prediction of a frame between keyframes.
  virtual const Preintegration& current() = 0;
  // The whole interval at a keyframe: what the back end and the
  // initialization take.
  virtual const Preintegration& keyframe() = 0;
  const StageStats& stats() const { return stats_; }

 protected:
  explicit PreintegrationStage(const char* implementation) {
    stats_.stage = "ife";
    stats_.implementation = implementation;
  }
  StageStats stats_;
};

// Builds the stage for the pipeline's IMU parameters.
using PreintegrationFactory = std::function<std::unique_ptr<PreintegrationStage>(const ImuParams&)>;

// Preintegration and integrate_interval: the golden IFE.
std::unique_ptr<PreintegrationStage> golden_preintegration(const ImuParams& params);

}  // namespace navion::golden::ife
