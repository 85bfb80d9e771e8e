#include "navion/ft/ft_tops.h"

using namespace navion::tops;
using navion::kernels::fc::word;

extern "C" void navion_ft_pyramid_top(const std::uint8_t pixels[kFtRows * kFtCols],
                                      word l0[kFtWords0], std::uint8_t l1[kFtPixels1],
                                      std::uint8_t l2[kFtPixels2]) {
  navion::kernels::build_pyramid<kFtRows, kFtCols, kFtLevels>(pixels, l0, l1, l2);
}
