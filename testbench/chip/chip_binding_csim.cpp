#include "navion/chip/chip_binding.h"

namespace navion::chip {

const ChipBinding& chip_csim_binding() {
  static const ChipBinding b{"csim", &navion_chip_top, nullptr, nullptr, nullptr, nullptr,
                             0,      nullptr,          nullptr};
  return b;
}

}  // namespace navion::chip
