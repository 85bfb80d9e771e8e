#include "navion/chip/chip_binding.h"

namespace navion::chip {

// This build has no Verilated chip (-DNAVION_CHIP_RTL=OFF).
const ChipBinding* chip_rtl_binding() { return nullptr; }

}  // namespace navion::chip
