// The golden VIO (golden/vio) over a dataset sequence: each frame's images
// are read as they are needed and fed with the sequence's IMU to the
// pipeline, with any stage implementations (navion/stages).
#pragma once

#include <cstddef>
#include <functional>

#include "navion/dataset/types.h"
#include "navion/golden/vio/config.h"
#include "navion/golden/vio/pipeline.h"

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
golden::vio::VioResult run_vio(const dataset::Sequence& sequence,
                               const golden::vio::VioConfig& config,
                               const ProgressCallback& progress = {},
                               const golden::vio::PipelineStages& stages = {});

}  // namespace navion::run
