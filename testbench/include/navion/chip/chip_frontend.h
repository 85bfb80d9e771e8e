// The chip's vision front end (hls/chip, navion_chip_vfe_top) as the VIO
// pipeline's front end: frames in, golden's FrameOutput out. The chip is
// configured through its register words (the configuration port's content,
// register_writes.h); the host derives UR's remap grids from the cameras
// and the rectification, as it does for the UR stage.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "navion/chip/chip_vfe_top.h"
#include "navion/chip/register_writes.h"
#include "navion/golden/vfe/frontend.h"
#include "navion/golden/vfe/rectify.h"

namespace navion::chip {

// A run's settings as the chip holds them, and its register words: the
// calibration and configuration decoded from the words, with the host's
// rectification derived from that calibration and rounded to binary32
// (vfe.ur.binary32) so that host and chip use the same one. Golden, C-sim
// and RTL runs given these settings see the same values.
struct ChipRun {
  ChipSettings settings;
  RegisterWords words{};
};
ChipRun chip_run(const golden::vio::VioConfig& config, const Calibration& calibration);

// The front end of the chip in C simulation. The top holds the chip's
// memories, so one instance lives at a time in a process (a second is a
// std::logic_error). A configuration the chip's fixed sizes do not
// cover (FT 3 levels and a 15 x 15 window, FD's 7 x 5 grid of 52 candidates, SM's 51 x 5 template
// in 421 x 5, at most 200 features, 752 x 480 frames) is a std::invalid_argument naming the field.
std::unique_ptr<golden::vfe::FrontEnd> make_chip_frontend(const golden::vfe::VfeParams& params,
                                                          const golden::PinholeRadtan& left,
                                                          const golden::PinholeRadtan& right,
                                                          const RegisterWords& words);

// The checks of make_chip_frontend: a std::invalid_argument naming the
// field the chip's fixed sizes do not cover.
void check_chip_vfe(const golden::vfe::VfeParams& params, const golden::PinholeRadtan& left,
                    const golden::PinholeRadtan& right);

// UR's remap grids for the chip (left x, left y, right x, right y; zero in
// mono mode) from the cameras and the host's rectification, which is made
// into `rectifier` (stereo mode; left empty in mono).
std::vector<kernels::ur::node> chip_ur_maps(
    const golden::vfe::VfeParams& params, const golden::PinholeRadtan& left,
    const golden::PinholeRadtan& right, std::unique_ptr<golden::vfe::StereoRectifier>& rectifier);

// The chip's frame report and tracking data memory as golden's FrameOutput
// (stereo fields at keyframes).
void to_frame_output(std::int64_t t_ns, const kernels::chip::vfe_frame_out& out,
                     const kernels::chip::track_memory& tracks, golden::vfe::FrameOutput& frame);

// make_chip_frontend with `words` for a pipeline (PipelineStages::frontend).
golden::vfe::FrontEndFactory chip_frontend_factory(const RegisterWords& words);

}  // namespace navion::chip
