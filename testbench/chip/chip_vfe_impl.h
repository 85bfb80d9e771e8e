// The implementations of the chip's front-end top the host drives, each
// with the top's signature: its C simulation (the Verilated model of
// rtl_gen's Verilog joins it when the chip's RTL is built).
#pragma once

#include <atomic>
#include <cstdint>

#include "navion/chip/chip_vfe_top.h"

namespace navion::chip {

struct CsimTop {
  static constexpr const char* kName = "csim";
  static inline std::atomic<bool> in_use{false};
  template <class... A>
  static void call(A... a) {
    navion_chip_vfe_top(a...);
  }
  static std::uint64_t cycles() { return 0; }  // C simulation: no clock
};

}  // namespace navion::chip
