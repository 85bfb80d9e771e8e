// The configuration port: one read or write of the register file per call.
// A write lands only when the address holds a register, the register is
// writable and the word lies in its range (chip_regmap.h); otherwise the
// register keeps its value, the response says why, and the error registers
// record it: ERR_STATUS gets bit (response - 1) (sticky, written ones
// clear), ERR_ADDR / ERR_DATA the first rejected access since ERR_STATUS was
// clear, ERR_COUNT counts (saturating). Reads return the register (0 for a
// WO strobe and for an unknown address, which is an error too). SOFT_RESET
// written 1 puts every register, the error registers included, back to its
// reset value.
#pragma once

#include <array>
#include <cstdint>

#include "navion/chip/chip_regmap.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

using navion::chip::kRegCount;
using regfile = std::array<std::uint32_t, kRegCount>;

NAVION_INLINE void soft_reset(regfile& regs) {
cfg_reset:
  NAVION_PIPELINE(1)
  for (int i = 0; i < kRegCount; ++i) regs[i] = navion::chip::kRegReset[i];
}

NAVION_INLINE void record_error(regfile& regs, int response, std::uint32_t a, std::uint32_t data) {
  namespace reg = navion::chip::reg;
  const std::uint32_t status = regs[reg::ERR_STATUS];
  if (status == 0) {
    regs[reg::ERR_ADDR] = a;
    regs[reg::ERR_DATA] = data;
  }
  regs[reg::ERR_STATUS] = status | (1u << (response - 1));
  const std::uint32_t count = regs[reg::ERR_COUNT];
  if (count < 0xFFFFu) regs[reg::ERR_COUNT] = count + 1;
}

// One access: write (write != 0) of `data` at word address `a`, or a read.
// *rdata gets the register's value after the access (a read's result; for a
// write, the new value or the kept one). Returns a cfg_response.
NAVION_INLINE int config_access(regfile& regs, int write, std::uint32_t a, std::uint32_t data,
                                std::uint32_t* rdata) {
  using navion::chip::reg_access;
  const int i = navion::chip::index_of_address(a);
  if (i < 0) {
    const int response =
        write != 0 ? navion::chip::kCfgUnknownWrite : navion::chip::kCfgUnknownRead;
    record_error(regs, response, a, write != 0 ? data : 0u);
    *rdata = 0;
    return response;
  }
  const auto access = static_cast<reg_access>(navion::chip::kRegAttr[i] & 3);
  int response = navion::chip::kCfgOk;
  if (write != 0) {
    if (access == reg_access::kRO) {
      response = navion::chip::kCfgReadOnly;
    } else if (!navion::chip::in_range(i, data)) {
      response = navion::chip::kCfgOutOfRange;
    } else if (access == reg_access::kW1C) {
      regs[i] = regs[i] & ~data;
    } else if (access == reg_access::kWO) {
      if (data != 0) soft_reset(regs);
    } else {
      regs[i] = data;
    }
    if (response != navion::chip::kCfgOk) record_error(regs, response, a, data);
  }
  *rdata = access == reg_access::kWO ? 0u : regs[i];
  return response;
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
