#include "navion/fd/fd_tops.h"

using namespace navion::tops;

extern "C" int navion_fd_detect_small_top(const std::uint8_t pixels[kFdSmallRows * kFdSmallCols],
                                          std::uint16_t cand_x[kFdSmallCandidates],
                                          std::uint16_t cand_y[kFdSmallCandidates],
                                          fd_score cand_score[kFdSmallCandidates],
                                          std::uint8_t cand_count[kFdSmallCells], int border,
                                          int quality_raw, int min_score) {
  const navion::kernels::fd::params prm{border, quality_raw, min_score, 0};
  return navion::kernels::fd_detect<kFdSmallRows, kFdSmallCols, kFdSmallGridCols, kFdSmallGridRows,
                                    kFdSmallPerCell>(pixels, cand_x, cand_y, cand_score, cand_count,
                                                     prm);
}
