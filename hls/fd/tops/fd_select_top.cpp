#include "navion/fd/fd_tops.h"

using namespace navion::tops;

extern "C" int navion_fd_select_top(const std::uint16_t cand_x[kFdCandidates],
                                    const std::uint16_t cand_y[kFdCandidates],
                                    const std::uint8_t cand_count[kFdCells],
                                    const fd_coord ex_x[kFdFeatures],
                                    const fd_coord ex_y[kFdFeatures], int n_existing, int needed,
                                    std::uint16_t out_x[kFdFeatures],
                                    std::uint16_t out_y[kFdFeatures], int min_dist2) {
  const navion::kernels::fd::params prm{0, 0, 0, min_dist2};
  return navion::kernels::fd_select<kFdRows, kFdCols, kFdGridCols, kFdGridRows, kFdPerCell,
                                    kFdFeatures>(cand_x, cand_y, cand_count, ex_x, ex_y, n_existing,
                                                 needed, out_x, out_y, prm);
}
