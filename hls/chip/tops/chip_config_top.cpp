#include "navion/chip/chip_tops.h"

namespace {
// The register file, at its reset values from power-up (rtl_gen: a RAM with
// these initial contents; SOFT_RESET restores them).
constinit navion::kernels::chip::regfile g_regs = navion::chip::kRegReset;
}  // namespace

extern "C" int navion_chip_config_top(int write, std::uint32_t addr, std::uint32_t data,
                                      std::uint32_t* rdata) {
  return navion::kernels::chip::config_access(g_regs, write, addr, data, rdata);
}
