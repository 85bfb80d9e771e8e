#include "navion/fd/fd_tops.h"

using namespace navion::tops;

extern "C" int navion_fd_select_small_top(const std::uint16_t cand_x[kFdSmallCandidates],
                                          const std::uint16_t cand_y[kFdSmallCandidates],
                                          const std::uint8_t cand_count[kFdSmallCells],
                                          const fd_coord ex_x[kFdSmallFeatures],
                                          const fd_coord ex_y[kFdSmallFeatures], int n_existing,
                                          int needed, std::uint16_t out_x[kFdSmallFeatures],
                                          std::uint16_t out_y[kFdSmallFeatures], int min_dist2) {
  const navion::kernels::fd::params prm{0, 0, 0, min_dist2};
  return navion::kernels::fd_select<kFdSmallRows, kFdSmallCols, kFdSmallGridCols, kFdSmallGridRows,
                                    kFdSmallPerCell, kFdSmallFeatures>(
      cand_x, cand_y, cand_count, ex_x, ex_y, n_existing, needed, out_x, out_y, prm);
}
