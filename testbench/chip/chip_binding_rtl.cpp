#include "chip_top_rtl.h"
#include "navion/chip/chip_binding.h"

namespace navion::chip {

const ChipBinding* chip_rtl_binding() {
  static const ChipBinding b{"rtl",
                             &::rtl::navion_chip_top,
                             &::rtl::navion_chip_top_cycles,
                             &::rtl::navion_chip_top_trace,
                             &::rtl::navion_chip_top_trace_close,
                             NAVION_CHIP_TOP_QOR,
                             ::rtl::navion_chip_top_busy_blocks,
                             &::rtl::navion_chip_top_busy_names,
                             &::rtl::navion_chip_top_busy_cycles};
  return &b;
}

}  // namespace navion::chip
