// FD candidate detection (fd_grid.h has the overview): the candidate list
// of a frame, per grid cell the best local maxima of the Shi-Tomasi score.
#pragma once

#include <cstdint>

#include "navion/fd/fd_grid.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

// Candidate list of a frame: per cell, cand_* [cell * PER_CELL + k] for
// k < cand_count[cell], best first (slots past the count hold zeros).
//
// One pass of the score stream, one pipelined loop (shi_tomasi_stream_held):
// per pixel the score, the best score inside the border, the 3x3 window of
// scores fed by two score line buffers, and, at a local maximum, the
// insertion into its cell's list, all straight-line code. The lists of the
// GC cells of the grid row being scanned (a band) live in registers
// (`band`, GC x PER_CELL entries, partitioned completely): an insertion
// compares the new score with all PER_CELL entries of its cell at once and
// shifts the lower ones down by one (a systolic insertion, no inner loop).
// When the stream has passed the last pixel of a band, the loop holds the
// stream for GC x PER_CELL iterations and writes the band's lists out, one
// entry per iteration, shifting the registers (they are empty afterwards).
//
// The threshold max(quality * best, min_score) needs the best score of the
// whole frame, known only at the end: the lists keep the PER_CELL best
// maxima of each cell whatever their score, and a last loop over the
// written lists counts the entries at or above the threshold. The lists
// are sorted, so those entries are a prefix: the PER_CELL best maxima of a
// cell above the threshold are exactly the entries counted. Memory: two
// score line buffers (2 x COLS x 25 bits) and the band registers; no score
// frame. Returns the number of candidates.
template <int ROWS, int COLS, int GC, int GR, int PER_CELL>
int fd_detect(const std::uint8_t in[ROWS * COLS], std::uint16_t cand_x[GC * GR * PER_CELL],
              std::uint16_t cand_y[GC * GR * PER_CELL], fd::score cand_score[GC * GR * PER_CELL],
              std::uint8_t cand_count[GC * GR], const fd::params& prm) {
  static_assert(PER_CELL < 256, "cell counts are 8 bits");
  static_assert(ROWS >= 2 * GR + 4 && COLS >= GC, "every band needs rows of its own");
  using namespace fd;
  // A list entry packs score, y and x into one word: score in the top bits,
  // so that comparing entries against (v << kPosBits) compares scores.
  constexpr int kXBits = st::bits_for(COLS - 1);  // 10 bits for 752 columns
  constexpr int kYBits = st::bits_for(ROWS - 1);  // 9 bits for 480 rows
  constexpr int kPosBits = kXBits + kYBits;
  static_assert(kPosBits + 25 <= 64, "an entry is one 64-bit word");
  constexpr int kBand = GC * PER_CELL;  // entries of one band (364)
  constexpr std::uint64_t kXMask = (std::uint64_t{1} << kXBits) - 1;
  constexpr std::uint64_t kYMask = (std::uint64_t{1} << kYBits) - 1;
  const int b = prm.border < 1 ? 1 : prm.border;  // the 3x3 window stays inside

  std::uint64_t band[kBand];
  NAVION_ARRAY_PARTITION(band, complete, 0);
fd_band_clear:
  NAVION_UNROLL_FULL
  for (int e = 0; e < kBand; ++e) band[e] = 0;

  // Hold side: the stream position (i, j) of stage 1 (the window centre of
  // that iteration is pixel (i - 3, j - 3)), the band being scanned, and
  // the flush of a finished band.
  int hi = 0, hj = 0;
  int hband = 0;
  int flush_left = 0;
  int out_addr = 0;
  // Selects only, except the if around the three stores: every register
  // of the hold side gets its next value from a short chain at the start
  // of the iteration (a merge after a branch would wait for the branch).
  auto hold = [&]() -> bool {
    const bool flushing = flush_left > 0;
    const std::uint64_t e = band[0];
    if (flushing) {
      cand_x[out_addr] = static_cast<std::uint16_t>(e & kXMask);
      cand_y[out_addr] = static_cast<std::uint16_t>((e >> kXBits) & kYMask);
      cand_score[out_addr] = score::from_raw(raw_score(e >> kPosBits).raw());
    }
  fd_band_shift:
    NAVION_UNROLL_FULL
    for (int k = 0; k + 1 < kBand; ++k) band[k] = flushing ? band[k + 1] : band[k];
    band[kBand - 1] = flushing ? std::uint64_t{0} : band[kBand - 1];
    // The last stream iteration of band hband: its last window centre row
    // is the row before the next band's first (ceil(m ROWS / GR)); the last
    // band ends with the stream (centre row ROWS - 2, stage-1 row ROWS + 1).
    int end_i = ROWS + 1;
  fd_band_end:
    NAVION_UNROLL_FULL
    for (int m = 0; m + 1 < GR; ++m)
      end_i = hband == m ? ((m + 1) * ROWS + GR - 1) / GR + 2 : end_i;
    const bool last_col = hj == COLS + 1;
    const bool band_done = !flushing & (hi == end_i) & last_col;
    flush_left = flushing ? flush_left - 1 : (band_done ? kBand : 0);
    hband = band_done ? hband + 1 : hband;
    hj = flushing ? hj : (last_col ? 0 : hj + 1);
    hi = flushing ? hi : (last_col ? hi + 1 : hi);
    out_addr = flushing ? out_addr + 1 : out_addr;
    return flushing;
  };

  // Sink side: score coordinates (r, c), the best score, the window.
  // Scores as plain 32-bit words here (25 bits used): the sink is written
  // with bitwise conditions and selects only, no short-circuit && or ||
  // on late values. A branch on a value that comes late in the iteration
  // (the score arrives some 20 cycles in) delays the predicate of every
  // block after it and, through the loop's merge points, the next value of
  // every stream register: the loop would no longer start one pixel per
  // cycle.
  std::uint32_t best = 0;
  std::uint32_t lb0[COLS];
  std::uint32_t lb1[COLS];
  std::uint32_t w[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // w[3 * row + col], col 2 newest
  // Cleared, so that the sink reads them unconditionally (one block, no
  // branch around the reads).
fd_lb_clear:
  NAVION_PIPELINE(1)
  for (int k = 0; k < COLS; ++k) {
    lb0[k] = 0;
    lb1[k] = 0;
  }
  int r = 0, c = 0;
  auto sink = [&](const score& s) {
    const std::uint32_t l0 = lb0[c];
    const std::uint32_t l1 = lb1[c];
    const std::uint32_t v0 = r >= 2 ? l0 : 0u;
    const std::uint32_t v1 = r >= 1 ? l1 : 0u;
    const auto v2 = static_cast<std::uint32_t>(s.template slc<25>(0).to_int64());
    lb0[c] = v1;
    lb1[c] = v2;
    const bool inside_s = (r >= b) & (r < ROWS - b) & (c >= b) & (c < COLS - b);
    best = (inside_s & (v2 > best)) ? v2 : best;
  fd_window_shift:
    NAVION_UNROLL_FULL
    for (int k = 0; k < 3; ++k) {
      w[3 * k] = w[3 * k + 1];
      w[3 * k + 1] = w[3 * k + 2];
    }
    w[2] = v0;
    w[5] = v1;
    w[8] = v2;
    const int y = r - 1, x = c - 1;  // the window's centre
    const std::uint32_t v = w[4];
    // Not below the earlier neighbours, above the later ones (ties broken
    // towards the later pixel, as golden); v > w[5] >= 0, so v >= 1.
    const bool peak = (w[0] <= v) & (w[1] <= v) & (w[2] <= v) & (w[3] <= v) & (w[5] < v) &
                      (w[6] < v) & (w[7] < v) & (w[8] < v);
    const bool ins =
        (r >= 2) & (c >= 2) & (y >= b) & (y < ROWS - b) & (x >= b) & (x < COLS - b) & peak;
    // Column of the cell: x * GC / COLS by comparisons with the first
    // column of each cell (ceil(m COLS / GC)), no divider.
    int cx = 0;
  fd_cell_col:
    NAVION_UNROLL_FULL
    for (int m = 1; m < GC; ++m) cx = x >= (m * COLS + GC - 1) / GC ? m : cx;
    const std::uint64_t vkey = static_cast<std::uint64_t>(v) << kPosBits;
    const std::uint64_t key = vkey | (static_cast<std::uint64_t>(y < 0 ? 0 : y) << kXBits) |
                              static_cast<std::uint64_t>(x < 0 ? 0 : x);
    // The cell's list (entries sorted by falling score, zeros past the
    // end): entries scoring at least v stay, the new one goes after them,
    // the rest move down by one and the last drops out.
    std::uint64_t cur[PER_CELL];
  fd_cell_read:
    NAVION_UNROLL_FULL
    for (int k = 0; k < PER_CELL; ++k) {
      std::uint64_t e = band[k];
    fd_cell_read_mux:
      NAVION_UNROLL_FULL
      for (int cc = 1; cc < GC; ++cc) e = cx == cc ? band[cc * PER_CELL + k] : e;
      cur[k] = e;
    }
  fd_cell_insert:
    NAVION_UNROLL_FULL
    for (int k = 0; k < PER_CELL; ++k) {
      const bool stay = cur[k] >= vkey;
      const bool after = (k == 0) | (cur[k == 0 ? 0 : k - 1] >= vkey);
      const std::uint64_t e = stay ? cur[k] : (after ? key : cur[k == 0 ? 0 : k - 1]);
    fd_cell_write:
      NAVION_UNROLL_FULL
      for (int cc = 0; cc < GC; ++cc) {
        const int idx = cc * PER_CELL + k;
        band[idx] = (ins & (cx == cc)) ? e : band[idx];
      }
    }
    ++c;
    if (c == COLS) {
      c = 0;
      ++r;
    }
  };
  shi_tomasi_stream_held<ROWS, COLS, GR * kBand>(in, hold, sink);

  // Threshold: max(quality * best, min_score), quality * best at 2^-20
  // rounded up (a candidate scores at least the exact product), and at
  // least 1 so that empty slots (score 0) never count; every local maximum
  // scores at least 1, so this changes no candidate.
  using q_t = integer<46, false>;
  const q_t product = q_t(raw_score(best) * integer<21, false>(prm.quality_raw));
  raw_score thr = raw_score(product >> kQualityFrac);
  if (q_t(q_t(thr) << kQualityFrac) < product) thr = raw_score(thr + 1);
  if (thr < raw_score(prm.min_score)) thr = raw_score(prm.min_score);
  if (thr < raw_score(1)) thr = raw_score(1);
  // best == 0 or best < thr leaves no entry at or above thr (every entry is
  // a maximum inside the border, so it scores at most best).
  int total = 0;
  int run = 0, k = 0, cell = 0;
fd_count:
  NAVION_PIPELINE(1)
  for (int e = 0; e < GC * GR * PER_CELL; ++e) {
    const int add = raw_score(cand_score[e].template slc<25>(0)) >= thr ? 1 : 0;
    const int cnt = run + add;
    if (k == PER_CELL - 1) {
      cand_count[cell] = static_cast<std::uint8_t>(cnt);
      total += cnt;
      run = 0;
      k = 0;
      ++cell;
    } else {
      run = cnt;
      ++k;
    }
  }
  return total;
}

}  // namespace navion::kernels

NAVION_KERNEL_END
