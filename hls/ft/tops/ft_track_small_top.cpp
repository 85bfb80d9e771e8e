#include "navion/ft/ft_tops.h"

using namespace navion::tops;
using navion::kernels::fc::word;

extern "C" void navion_ft_track_small_top(
    const word p0[kFtSmallWords0], const std::uint8_t p1[kFtSmallPixels1],
    const std::uint8_t p2[kFtSmallPixels2], const word n0[kFtSmallWords0],
    const std::uint8_t n1[kFtSmallPixels1], const std::uint8_t n2[kFtSmallPixels2],
    const ft_coord prev_x[kFtSmallFeatures], const ft_coord prev_y[kFtSmallFeatures],
    ft_coord next_x[kFtSmallFeatures], ft_coord next_y[kFtSmallFeatures],
    std::uint8_t status[kFtSmallFeatures], int count, int max_iterations, int eps2, int min_eig2,
    int max_sad) {
  const navion::kernels::lk::params prm{max_iterations, eps2, min_eig2, max_sad};
  navion::kernels::lk_track<kFtSmallRows, kFtSmallCols, kFtLevels, kFtWindow, kFtSmallFeatures,
                            kFtIterations>(p0, p1, p2, n0, n1, n2, prev_x, prev_y, next_x, next_y,
                                           status, count, prm);
}
