#include "navion/fd/fd_tops.h"

using namespace navion::tops;

extern "C" void navion_fd_refine_small_top(const std::uint8_t pixels[kFdSmallRows * kFdSmallCols],
                                           const std::uint16_t x[kFdSmallFeatures],
                                           const std::uint16_t y[kFdSmallFeatures], int n,
                                           fd_coord out_x[kFdSmallFeatures],
                                           fd_coord out_y[kFdSmallFeatures], int iterations,
                                           int eps2_raw) {
  const navion::kernels::fd::refine_params prm{iterations, eps2_raw};
  navion::kernels::fd_refine<kFdSmallRows, kFdSmallCols, kFdRefineHalfWindow, kFdSmallFeatures>(
      pixels, x, y, n, out_x, out_y, prm);
}
