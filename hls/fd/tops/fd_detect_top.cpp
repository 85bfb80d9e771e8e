#include "navion/fd/fd_tops.h"

using namespace navion::tops;

extern "C" int navion_fd_detect_top(const std::uint8_t pixels[kFdRows * kFdCols],
                                    std::uint16_t cand_x[kFdCandidates],
                                    std::uint16_t cand_y[kFdCandidates],
                                    fd_score cand_score[kFdCandidates],
                                    std::uint8_t cand_count[kFdCells], int border, int quality_raw,
                                    int min_score) {
  const navion::kernels::fd::params prm{border, quality_raw, min_score, 0};
  return navion::kernels::fd_detect<kFdRows, kFdCols, kFdGridCols, kFdGridRows, kFdPerCell>(
      pixels, cand_x, cand_y, cand_score, cand_count, prm);
}
