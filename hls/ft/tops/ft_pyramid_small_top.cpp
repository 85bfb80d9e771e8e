#include "navion/ft/ft_tops.h"

using namespace navion::tops;
using navion::kernels::fc::word;

extern "C" void navion_ft_pyramid_small_top(const std::uint8_t pixels[kFtSmallRows * kFtSmallCols],
                                            word l0[kFtSmallWords0],
                                            std::uint8_t l1[kFtSmallPixels1],
                                            std::uint8_t l2[kFtSmallPixels2]) {
  navion::kernels::build_pyramid<kFtSmallRows, kFtSmallCols, kFtLevels>(pixels, l0, l1, l2);
}
