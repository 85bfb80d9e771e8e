// FD feature selection (fd_grid.h has the overview): new features from the
// candidate list, spread over the cells, away from the existing ones.
#pragma once

#include <cstdint>

#include "navion/fd/fd_grid.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

// Up to `needed` (<= MAXF) new features from the candidate list, none
// closer than min_distance to the `n_existing` (<= MAXF) features or to each
// other. Returns the number chosen; out_x / out_y are integer pixels.
template <int ROWS, int COLS, int GC, int GR, int PER_CELL, int MAXF>
int fd_select(const std::uint16_t cand_x[GC * GR * PER_CELL],
              const std::uint16_t cand_y[GC * GR * PER_CELL],
              const std::uint8_t cand_count[GC * GR], const fd::coord ex_x[MAXF],
              const fd::coord ex_y[MAXF], int n_existing, int needed, std::uint16_t out_x[MAXF],
              std::uint16_t out_y[MAXF], const fd::params& prm) {
  using namespace fd;
  constexpr int CELLS = GC * GR;
  int next[CELLS];
  int count[CELLS];
fds_init:
  for (int c = 0; c < CELLS; ++c) {
    next[c] = 0;
    count[c] = 0;
  }
  // Existing features per cell (positions at 8 fraction bits; the cell of a
  // fractional position is that of its floor, as golden's int conversion of
  // a non-negative coordinate).
fds_existing:
  for (int i = 0; i < MAXF; ++i) {
    if (i >= n_existing) break;
    const int x = static_cast<int>(ex_x[i].to_int64());
    const int y = static_cast<int>(ex_y[i].to_int64());
    ++count[cell_of_pixel<ROWS, COLS, GC, GR>(x, y)];
  }
  // Squared distance at 16 fraction bits: |dx| < 2^20 raw, d^2 < 2^41.
  using d_t = integer<22, true>;
  using d2_t = integer<44, false>;
  const d2_t lim = d2_t(prm.min_dist2);
  int chosen = 0;
fds_choose:
  for (int round = 0; round < MAXF + CELLS * PER_CELL; ++round) {
    if (chosen >= needed || chosen >= MAXF) break;
    int pick = -1;
  fds_pick:
    for (int c = 0; c < CELLS; ++c)
      if (next[c] < cand_count[c] && (pick < 0 || count[c] < count[pick])) pick = c;
    if (pick < 0) break;
    // One candidate of the picked cell per round: the cell stays picked
    // while its candidates are too close, exactly as golden's inner walk.
    const int k = pick * PER_CELL + next[pick];
    ++next[pick];
    const d_t cx = d_t(d_t(cand_x[k]) << 8);
    const d_t cy = d_t(d_t(cand_y[k]) << 8);
    bool far = true;
  fds_mask_existing:
    for (int i = 0; i < MAXF; ++i) {
      if (i >= n_existing) break;
      const d_t dx = d_t(d_t(ex_x[i].template slc<20>(0)) - cx);
      const d_t dy = d_t(d_t(ex_y[i].template slc<20>(0)) - cy);
      if (d2_t(d2_t(dx * dx) + d2_t(dy * dy)) < lim) far = false;
    }
  fds_mask_chosen:
    for (int i = 0; i < MAXF; ++i) {
      if (i >= chosen) break;
      const d_t dx = d_t(d_t(d_t(out_x[i]) << 8) - cx);
      const d_t dy = d_t(d_t(d_t(out_y[i]) << 8) - cy);
      if (d2_t(d2_t(dx * dx) + d2_t(dy * dy)) < lim) far = false;
    }
    if (far) {
      out_x[chosen] = cand_x[k];
      out_y[chosen] = cand_y[k];
      ++chosen;
      ++count[pick];
    }
  }
  return chosen;
}

}  // namespace navion::kernels

NAVION_KERNEL_END
