// Synthesizable entry point of the chip's vision front end
// (tops/chip_vfe_top.cpp, navion/chip/chip_vfe.h): its memories held by the
// top across calls; one call configures it or processes one frame.
#pragma once

#include <cstdint>

#include "navion/chip/chip_vfe.h"

namespace navion::kernels::chip {
inline constexpr int kVfeOpConfigure = 0;  // decode regs, load the UR grids, reset the memories
inline constexpr int kVfeOpFrame = 1;      // one frame
}  // namespace navion::kernels::chip

// op kVfeOpConfigure: regs (the register file, chip_regmap.h) and maps (UR's
// remap grids: left x, left y, right x, right y, kUrNodes each) are read,
// the other arguments are not. op kVfeOpFrame: the frame at t_ns (left and
// right 8-bit, raster order; right read in stereo mode) with the body
// rotation since the previous frame (row-major); *out the frame's report and
// *tracks the tracking data memory after it.
extern "C" void navion_chip_vfe_top(
    int op, const std::uint32_t regs[navion::chip::kRegCount],
    const navion::kernels::ur::node maps[4 * navion::tops::kUrNodes], std::int64_t t_ns,
    const std::uint8_t left[navion::kernels::chip::kPixels],
    const std::uint8_t right[navion::kernels::chip::kPixels], const double R_bprev_bcurr[9],
    navion::kernels::chip::vfe_frame_out* out, navion::kernels::chip::track_memory* tracks);
