#include "navion/ft/ft_tops.h"

using namespace navion::tops;
using navion::kernels::fc::word;

extern "C" void navion_ft_track_top(
    const word p0[kFtWords0], const std::uint8_t p1[kFtPixels1], const std::uint8_t p2[kFtPixels2],
    const word n0[kFtWords0], const std::uint8_t n1[kFtPixels1], const std::uint8_t n2[kFtPixels2],
    const ft_coord prev_x[kFtFeatures], const ft_coord prev_y[kFtFeatures],
    ft_coord next_x[kFtFeatures], ft_coord next_y[kFtFeatures], std::uint8_t status[kFtFeatures],
    int count, int max_iterations, int eps2, int min_eig2, int max_sad) {
  const navion::kernels::lk::params prm{max_iterations, eps2, min_eig2, max_sad};
  navion::kernels::lk_track<kFtRows, kFtCols, kFtLevels, kFtWindow, kFtFeatures, kFtIterations>(
      p0, p1, p2, n0, n1, n2, prev_x, prev_y, next_x, next_y, status, count, prm);
}
