// The golden VIO (golden/vio) over a dataset sequence: each frame's images
// are read as they are needed and fed with the sequence's IMU to the
// pipeline, with any stage implementations (navion/stages).
#pragma once

#include <cstddef>
#include <chrono>
#include <functional>
#include <string>

#include <opencv2/core.hpp>

#include "navion/dataset/error.h"
#include "navion/dataset/types.h"
#include "navion/golden/be/cpu_timer.h"
#include "navion/golden/vio/config.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/interrupt.h"

namespace navion::run {

struct Progress {
  std::size_t frames_done = 0, frames_total = 0;
  std::size_t keyframes = 0;
  double fps = 0;  // frames per second of wall-clock time so far
};
using ProgressCallback = std::function<void(const Progress&)>;

// Runs the pipeline over the whole sequence. A frame whose image cannot be
// read is skipped with a message ("frame skipped: <file>: <why>"). The
// result's image_load_ms, total_ms and wall_ms are measured here; `progress`
// is called every vio.progress_every frames and after the last. After each
// frame a signal caught by install_interrupt_handlers() (interrupt.h) stops
// the run with Interrupted.
// The frame loop of run_vio, for any pipeline with process(t_ns, left,
// right, imu), result() and finish() (golden's VioPipeline, the chip's).
template <class Pipeline>
golden::vio::VioResult drive(Pipeline& pipeline, const dataset::Sequence& seq,
                             const golden::vio::VioConfig& config,
                             const ProgressCallback& progress);

golden::vio::VioResult run_vio(const dataset::Sequence& sequence,
                               const golden::vio::VioConfig& config,
                               const ProgressCallback& progress = {},
                               const golden::vio::PipelineStages& stages = {});

template <class Pipeline>
golden::vio::VioResult drive(Pipeline& pipeline, const dataset::Sequence& seq,
                             const golden::vio::VioConfig& config,
                             const ProgressCallback& progress) {
  using Clock = std::chrono::steady_clock;
  using golden::be::CpuTimer;
  const auto t0 = Clock::now();
  const CpuTimer cpu;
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
      pipeline.result().messages.push_back(std::string("frame skipped: ") + e.what());
      continue;
    }
    load_ms += tl.ms();
    pipeline.process(seq.frames[i].timestamp_ns, left, right, seq.imu);
    if (interrupt_signal() != 0)
      throw Interrupted(interrupt_signal(),
                        "after " + std::to_string(i + 1) + " of " + std::to_string(n) + " frames");
    if (progress &&
        ((i + 1) % static_cast<std::size_t>(config.vio.progress_every) == 0 || i + 1 == n)) {
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      progress(
          {i + 1, n, pipeline.result().be_keyframes, s > 0 ? static_cast<double>(i + 1) / s : 0.0});
    }
  }
  pipeline.result().times.image_load_ms = load_ms;
  pipeline.result().times.total_ms = cpu.ms();
  pipeline.result().times.wall_ms =
      std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return pipeline.finish();
}

}  // namespace navion::run
