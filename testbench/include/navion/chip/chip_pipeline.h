// The whole chip (hls/chip, navion_chip_top in C simulation or RTL) as the VIO:
// the front end, the IMU front end and the back end run on the chip; the
// host streams the IMU samples (binary32 words) and the frames, runs
// golden's initializer (rest, motion, gravity) on the keyframes the chip
// reports before it holds a state, and keeps the run's outputs: the
// trajectories, the map, and the messages it decodes from the chip's status
// words (golden's words). Same outputs as golden::vio::VioPipeline.
#pragma once

#include <cstdint>
#include <string>

#include "navion/chip/chip_binding.h"
#include "navion/chip/chip_cycles.h"
#include "navion/chip/chip_frontend.h"
#include "navion/dataset/types.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/run_vio.h"

namespace navion::chip {

// Runs `sequence` through the chip configured by `words` (chip_run()'s;
// `config` and the sequence's calibration are the settings decoded from
// them). A configuration outside the chip's fixed sizes is a
// std::invalid_argument naming the field; the chip top is one per process
// (a second run at once is a std::logic_error). Times: vfe_ms is the
// chip's frame calls (front end, IFE and, at keyframes, BE), vfe_keyframe_ms
// the keyframes' share; the BE's own fields stay 0.
// Which chip, and its waveform: frames trace_first .. trace_last (indices
// from 0) of the RTL into trace_path (FST) when it is not empty.
struct ChipRunOptions {
  const ChipBinding* binding = nullptr;  // null: the C simulation
  std::string trace_path;
  std::uint64_t trace_first = 0, trace_last = 0;
};

golden::vio::VioResult run_chip(const dataset::Sequence& sequence,
                                const golden::vio::VioConfig& config, const RegisterWords& words,
                                const run::ProgressCallback& progress = {},
                                const ChipRunOptions& options = {}, ChipCycles* cycles = nullptr);

}  // namespace navion::chip
