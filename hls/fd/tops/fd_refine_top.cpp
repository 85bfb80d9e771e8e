#include "navion/fd/fd_tops.h"

using namespace navion::tops;

extern "C" void navion_fd_refine_top(const std::uint8_t pixels[kFdRows * kFdCols],
                                     const std::uint16_t x[kFdFeatures],
                                     const std::uint16_t y[kFdFeatures], int n,
                                     fd_coord out_x[kFdFeatures], fd_coord out_y[kFdFeatures],
                                     int iterations, int eps2_raw) {
  const navion::kernels::fd::refine_params prm{iterations, eps2_raw};
  navion::kernels::fd_refine<kFdRows, kFdCols, kFdRefineHalfWindow, kFdFeatures>(pixels, x, y, n,
                                                                                 out_x, out_y, prm);
}
