// The whole chip's entry points as the host calls them: navion_chip_top's
// C simulation (chip_top_csim) or its Verilated RTL (chip_top_rtl, built
// with -DNAVION_CHIP_RTL=ON), the same signature and the same bits. The RTL
// also counts each call's clock cycles and writes waveforms on request.
#pragma once

#include <cstdint>

#include "navion/chip/chip_top.h"

namespace navion::chip {

struct ChipBinding {
  using TopFn = int (*)(int, const std::uint32_t*, const kernels::ur::node*,
                        const kernels::be::vision_camera*, int, const std::int64_t*,
                        const std::uint32_t*, std::int64_t, const std::uint8_t*,
                        const std::uint8_t*, const kernels::chip::chip_init_in*,
                        kernels::chip::chip_frame_out*, kernels::chip::chip_points_out*);
  const char* implementation;       // "csim", "rtl" or "lockstep"
  TopFn top;                        // the top itself
  std::uint64_t (*cycles)();        // clock cycles of the latest call; null in C simulation
  bool (*trace_open)(const char*);  // starts an FST waveform; null in C simulation
  void (*trace_close)();            // flushes and closes it
  const char* qor_path;             // rtl_gen's QoR of the top; null in C simulation
  // The chip's blocks (its gated sub-modules) and the cycles each was busy in
  // the latest call; 0 blocks and null in C simulation.
  int busy_blocks;
  const char* const* (*busy_names)();
  const std::uint64_t* (*busy_cycles)();
};

// The C simulation.
const ChipBinding& chip_csim_binding();

// The RTL; null when this build has no chip RTL (configure with
// -DNAVION_CHIP_RTL=ON).
const ChipBinding* chip_rtl_binding();

// The C simulation and the RTL in lockstep: each call runs on both, from the
// same contents of the outputs, and the first call whose outputs differ ends
// the run with a std::runtime_error naming the call, the op, and each member
// of chip_frame_out that differs with its first differing byte. The RTL's results are returned.
// Null where chip_rtl_binding() is.
const ChipBinding* chip_lockstep_binding();

}  // namespace navion::chip
