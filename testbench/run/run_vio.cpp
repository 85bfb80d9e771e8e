#include "navion/run/run_vio.h"

#include <chrono>
#include <string>

#include <opencv2/core.hpp>

#include "navion/dataset/error.h"
#include "navion/golden/be/cpu_timer.h"
#include "navion/run/interrupt.h"

namespace navion::run {

golden::vio::VioResult run_vio(const dataset::Sequence& seq, const golden::vio::VioConfig& config,
                               const ProgressCallback& progress,
                               const golden::vio::PipelineStages& stages) {
  using Clock = std::chrono::steady_clock;
  using golden::be::CpuTimer;
  const auto t0 = Clock::now();
  const CpuTimer cpu;
  golden::vio::VioPipeline vio(config, seq.calibration, stages);
  double load_ms = 0;
  const std::size_t n = seq.frames.size();
  for (std::size_t i = 0; i < n; ++i) {
    const CpuTimer tl;
    cv::Mat left, right;
    try {
      left = seq.left(i);
      // The right image only matters at keyframes, but whether a frame
      // becomes one is decided inside the front end: load it in stereo mode.
      if (config.stereo()) right = seq.right(i);
    } catch (const dataset::DatasetError& e) {
      vio.result().messages.push_back(std::string("frame skipped: ") + e.what());
      continue;
    }
    load_ms += tl.ms();
    vio.process(seq.frames[i].timestamp_ns, left, right, seq.imu);
    if (interrupt_signal() != 0)
      throw Interrupted(interrupt_signal(),
                        "after " + std::to_string(i + 1) + " of " + std::to_string(n) + " frames");
    if (progress &&
        ((i + 1) % static_cast<std::size_t>(config.vio.progress_every) == 0 || i + 1 == n)) {
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      progress({i + 1, n, vio.result().be_keyframes, s > 0 ? static_cast<double>(i + 1) / s : 0.0});
    }
  }
  vio.result().times.image_load_ms = load_ms;
  vio.result().times.total_ms = cpu.ms();
  vio.result().times.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return vio.finish();
}

}  // namespace navion::run
