// FD: Shi-Tomasi corners on a grid (paper section 2.1) grown from the score
// kernel of shi_tomasi.h, as golden's ShiTomasiDetector
// (golden/vfe/src/shi_tomasi.cpp), split the way the paper reschedules it
// (section 4.4): `fd_detect` pre-detects a keyframe's candidate list while
// FT runs, `fd_select` later picks the features needed from it, masked
// around the features FT (and RANSAC) kept.
//
// fd_detect: the exact least-eigenvalue score of every pixel
// (shi_tomasi_stream_held, one pass, one pixel per cycle: no score frame is
// stored), the best score inside the border, the threshold
// max(quality * best, min_score), the 3x3 local maxima above it (ties broken
// towards the later pixel, as golden), and per grid cell the PER_CELL best
// by falling score (raster order among equal scores: golden's order), kept
// sorted by insertion. GC x GR cells; 7 x 5 x 52 = 1,820 of the chip's 1,824
// candidates.
//
// fd_select: while features are needed, the cell with the fewest features
// (existing ones counted) that still has candidates gives its next candidate
// that keeps min_distance to every existing and every chosen feature.
// Corners are integer pixels; fd_refine then refines them to subpixel
// positions as golden's refine does, in integer arithmetic.
//
// Scores are compared as the score kernel's raw integers (2 lambda_min in
// squared Sobel units); golden's float scores are the same values scaled, so
// the candidates and their order agree except where golden's float rounding
// reorders equal or nearly equal scores.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/kernels/shi_tomasi.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace fd {

using score = st::widths<8>::score;  // fixed<25, 24, false>: raw is 2 lambda_min
using raw_score = integer<25, false>;
using coord = fixed<20, 12, true, TRN, SAT>;  // feature positions (FT format)
inline constexpr int kQualityFrac = 20;       // quality level at 2^-20

// Runtime parameters in raw units.
struct params {
  int border;       // no candidate closer than this to the frame edge, pixels (>= 1)
  int quality_raw;  // quality level * 2^20
  int min_score;    // absolute floor of the raw score (2 lambda_min)
  int min_dist2;    // squared minimum distance at 16 fraction bits (px^2 * 2^16)
};

template <int ROWS, int COLS, int GC, int GR>
NAVION_INLINE int cell_of_pixel(int x, int y) {
  int cx = (x * GC) / COLS;
  int cy = (y * GR) / ROWS;
  cx = cx < 0 ? 0 : (cx > GC - 1 ? GC - 1 : cx);
  cy = cy < 0 ? 0 : (cy > GR - 1 ? GR - 1 : cy);
  return cy * GC + cx;
}

}  // namespace fd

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
    for (int m = 0; m + 1 < GR; ++m) end_i = hband == m ? ((m + 1) * ROWS + GR - 1) / GR + 2 : end_i;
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
    const bool ins = (r >= 2) & (c >= 2) & (y >= b) & (y < ROWS - b) & (x >= b) &
                     (x < COLS - b) & peak;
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

// ---- Subpixel refinement (golden's ShiTomasiDetector::refine) ----------
//
// Per selected corner, up to `iterations` steps of the cornerSubPix-like
// fixed point: a (2 HW + 3)^2 bilinear patch centred on the estimate p, the
// central-difference gradients g of its (2 HW + 1)^2 inner pixels weighted by
// w = exp(-dx^2 / HW^2) exp(-dy^2 / HW^2), the 2x2 system
//   A = sum w g g^T,  b = sum w g g^T (dx, dy)^T,  p += A^-1 b,
// stopping when A is singular (det <= 1e-9 trace^2), when the step is below
// epsilon, or returning the start when p leaves the window. Integer
// arithmetic throughout; the widths and their reasons:
namespace fd {

inline constexpr int kRefineFrac = 12;  // position and step: 2^-12 px (0.00024 px),
                                        // below the 0.001 px epsilon and the
                                        // output's 2^-8
inline constexpr int kWeightFrac = 16;  // window weights at 2^-16 (17 bits with 1.0)
inline constexpr int kGradDrop = 6;     // gradients keep 6 of the patch's 12
                                        // fraction bits: 1/64 grey level, far
                                        // below the 8-bit image's own step,
                                        // and products stay inside 64 bits
inline constexpr int kNormBits = 24;    // A, b normalised to 24 significant bits
                                        // before the solve (A^-1 b does not
                                        // change when A and b scale together)

// exp(-t) for 0 <= t <= 2 at compile time (Taylor series, 40 terms: the
// remainder is below 2^-60).
constexpr double exp_neg(double t) {
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 40; ++k) {
    term *= -t / k;
    sum += term;
  }
  return sum;
}

template <int HW>
struct refine_weights {
  static constexpr int kSide = 2 * HW + 1;
  // w[dy + HW][dx + HW] = round(2^16 exp(-dy^2/HW^2) exp(-dx^2/HW^2)), in
  // float first as golden forms each factor.
  std::uint32_t w[kSide * kSide];
  constexpr refine_weights() : w{} {
    for (int dy = -HW; dy <= HW; ++dy)
      for (int dx = -HW; dx <= HW; ++dx) {
        const float wy = static_cast<float>(exp_neg(double(dy * dy) / double(HW * HW)));
        const float wx = static_cast<float>(exp_neg(double(dx * dx) / double(HW * HW)));
        const double v = double(wy * wx) * double(1 << kWeightFrac) + 0.5;
        w[(dy + HW) * kSide + dx + HW] = static_cast<std::uint32_t>(v);
      }
  }
};

// The same weights laid out for the streaming loop: L window pixels per
// step, kSteps = ceil((2 HW + 4) / L) steps per window row; pixel (r, c)
// (c = L step + lane) forms the gradient centred on patch pixel (r - 2,
// c - 2). One word per step holds the L lanes' weights, 17 bits each (one
// ROM read per step), 0 where that centre is outside the inner
// (2 HW + 1)^2 (or c is past the window), so those terms vanish without a
// branch.
inline constexpr int kWeightBits = kWeightFrac + 1;
template <int HW, int L>
struct refine_stream_weights {
  static constexpr int kWin = 2 * HW + 4;
  static constexpr int kSteps = (kWin + L - 1) / L;
  static_assert(L * kWeightBits <= 64, "the lanes' weights fit one 64-bit word");
  std::uint64_t w[kWin * kSteps];
  constexpr refine_stream_weights() : w{} {
    const refine_weights<HW> base{};
    for (int r = 0; r < kWin; ++r)
      for (int c = 0; c < kSteps * L; ++c) {
        const int dy = r - HW - 3, dx = c - HW - 3;
        const bool inside = dy >= -HW && dy <= HW && dx >= -HW && dx <= HW;
        const std::uint64_t v = inside ? base.w[(dy + HW) * (2 * HW + 1) + dx + HW] : 0u;
        w[r * kSteps + c / L] |= v << (kWeightBits * (c % L));
      }
  }
};

struct refine_params {
  int iterations;  // at most kMaxRefineIterations
  int eps2_raw;    // epsilon^2 at 2 kRefineFrac fraction bits
};
inline constexpr int kMaxRefineIterations = 64;

// Bits of v (0 for 0): one count-leading-zeros.
NAVION_INLINE int bit_length(std::uint64_t v) { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

}  // namespace fd

// Refines the n (<= MAXF) integer corners (x, y) on the frame `in`;
// positions out at 8 fraction bits (the FT coordinate format), rounded.
template <int ROWS, int COLS, int HW, int MAXF>
void fd_refine(const std::uint8_t in[ROWS * COLS], const std::uint16_t x[MAXF],
               const std::uint16_t y[MAXF], int n, fd::coord out_x[MAXF], fd::coord out_y[MAXF],
               const fd::refine_params& prm) {
  using namespace fd;
  constexpr int kSide = 2 * HW + 3;  // patch side: the window and one pixel each side
  constexpr int kWin = kSide + 1;    // pixels the bilinear patch reads per side
  constexpr int kOne = 1 << kRefineFrac;
  constexpr int kLanes = 2;                          // window pixels per step
  constexpr int kLaneBits = kLanes == 4 ? 2 : (kLanes == 2 ? 1 : 0);
  static_assert((1 << kLaneBits) == kLanes, "lanes: 1, 2 or 4");
  constexpr int kSteps = (kWin + kLanes - 1) / kLanes;  // steps per window row
  constexpr int kPitch = kSteps * kLanes;  // pixels per row in the shift registers
  // The estimate stays within HW of the corner (else it has left), so every
  // window of the corner lies in a (2 HW + kWin) x (2 HW + kPitch) region
  // around it, loaded once per corner (edge pixels replicated: golden
  // clamps each index) into kLanes banks by column.
  constexpr int kRegRows = 2 * HW + kWin;
  constexpr int kRegCols = (2 * HW + kPitch + kLanes - 1) / kLanes * kLanes;
  static constexpr refine_stream_weights<HW, kLanes> kW{};
  std::uint8_t region[kRegRows * kRegCols];
  NAVION_ARRAY_PARTITION(region, cyclic, kLanes);
  // Shift registers of the streaming window loop (raster order at kPitch
  // pixels per row, newest at index 0): the last kPitch + kLanes + 1 pixels
  // (the bilinear patch pixel needs the one above-left of each new one) and
  // as many patch values over two rows (a pixel in column 0 makes one that
  // no weighted term uses). Cleared once, so every read is defined.
  std::uint8_t sw[kPitch + kLanes + 1] = {};
  std::uint32_t sp[2 * kPitch + kLanes + 1] = {};  // pixel at 12 fraction bits: < 255 2^12, 20 bits
  NAVION_ARRAY_PARTITION(sw, complete, 0);
  NAVION_ARRAY_PARTITION(sp, complete, 0);
fd_refine_features:
  for (int f = 0; f < MAXF; ++f) {
    if (f >= n) break;
    const std::int32_t x0 = std::int32_t(x[f]) << kRefineFrac;  // 22 bits: 751 2^12
    const std::int32_t y0 = std::int32_t(y[f]) << kRefineFrac;
    std::int32_t px = x0, py = y0;
    bool left = false;
    const int rx0 = int(x[f]) - 2 * HW - 1, ry0 = int(y[f]) - 2 * HW - 1;  // region origin
    int lr = 0, lc = 0;
  fd_refine_load:
    NAVION_PIPELINE(1)
    for (int k = 0; k < kRegRows * kRegCols; ++k) {
      int rr = ry0 + lr, cc = rx0 + lc;
      rr = rr < 0 ? 0 : (rr > ROWS - 1 ? ROWS - 1 : rr);
      cc = cc < 0 ? 0 : (cc > COLS - 1 ? COLS - 1 : cc);
      region[k] = in[rr * COLS + cc];
      const bool eol = lc == kRegCols - 1;
      lc = eol ? 0 : lc + 1;
      lr = eol ? lr + 1 : lr;
    }
  fd_refine_iterations:
    for (int it = 0; it < kMaxRefineIterations; ++it) {
      if (it >= prm.iterations) break;
      const int fx = px >> kRefineFrac, fy = py >> kRefineFrac;  // floor (arithmetic shift)
      const std::uint32_t a = std::uint32_t(px & (kOne - 1)), b = std::uint32_t(py & (kOne - 1));
      const int ix = fx - HW - 1, iy = fy - HW - 1;
      // One pipelined loop over the kWin x kWin window, kLanes pixels per
      // step (one from each bank of the region). Pixel (r, c) makes the
      // bilinear patch pixel (r - 1, c - 1): rows interpolated at 2^-12
      // (255 2^12 < 2^20), then columns (255 2^24 < 2^32), truncated back
      // to 12 fraction bits; the exact weights sum to 1 (2^12 each way). It
      // also forms the gradients centred on patch pixel (r - 2, c - 2),
      // whose four neighbours are then in sp, and adds their weighted
      // terms. Gradients are twice golden's (the difference without the
      // 1/2: A and b scale by 4 together, A^-1 b does not change), rounded
      // to 6 fraction bits: |g| < 2^14, g^2 < 2^28, w g^2 < 2^45, 121 terms
      // < 2^52; b's terms carry |dx|, |dy| <= HW as well: < 2^56. The sums
      // are exact, so their order is free.
      const int ox = ix - rx0, oy = iy - ry0;  // window in the region: 0 .. 2 HW
      std::int64_t a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
      int r = 0, cs = 0;
    fd_refine_window:
      NAVION_PIPELINE(1)
      for (int k = 0; k < kWin * kSteps; ++k) {
        // Lane t reads region column ox + kLanes cs + t, in bank
        // (ox + t) % kLanes: bank b serves lane (b - ox) % kLanes.
        const int base = (oy + r) * kRegCols + (cs << kLaneBits);
        std::uint8_t v[kLanes];
      fd_refine_banks:
        NAVION_UNROLL_FULL
        for (int bk = 0; bk < kLanes; ++bk) {
          const int t = (bk - ox) & (kLanes - 1);
          v[bk] = region[base + (((ox + t) >> kLaneBits) << kLaneBits) + bk];
        }
      fd_refine_shift_pixels:
        NAVION_UNROLL_FULL
        for (int j = kPitch + kLanes; j >= kLanes; --j) sw[j] = sw[j - kLanes];
      fd_refine_lane_pixels:
        NAVION_UNROLL_FULL
        for (int t = 0; t < kLanes; ++t) {
          std::uint8_t pix = v[0];
        fd_refine_lane_mux:
          NAVION_UNROLL_FULL
          for (int bk = 1; bk < kLanes; ++bk) pix = ((ox + t) & (kLanes - 1)) == bk ? v[bk] : pix;
          sw[kLanes - 1 - t] = pix;
        }
        std::uint32_t pv[kLanes];
      fd_refine_lane_patch:
        NAVION_UNROLL_FULL
        for (int t = 0; t < kLanes; ++t) {
          const int u = kLanes - 1 - t;  // lane t's pixel, u pixels back
          const std::uint32_t h0 =
              std::uint32_t(sw[u + kPitch + 1]) * (kOne - a) + std::uint32_t(sw[u + kPitch]) * a;
          const std::uint32_t h1 = std::uint32_t(sw[u + 1]) * (kOne - a) + std::uint32_t(sw[u]) * a;
          const std::uint64_t pval = std::uint64_t(h0) * (kOne - b) + std::uint64_t(h1) * b;
          pv[t] = static_cast<std::uint32_t>(pval >> kRefineFrac);
        }
      fd_refine_shift_patch:
        NAVION_UNROLL_FULL
        for (int j = 2 * kPitch + kLanes; j >= kLanes; --j) sp[j] = sp[j - kLanes];
      fd_refine_lane_store:
        NAVION_UNROLL_FULL
        for (int t = 0; t < kLanes; ++t) sp[kLanes - 1 - t] = pv[t];
        const std::uint64_t wstep = kW.w[k];
      fd_refine_lane_sums:
        NAVION_UNROLL_FULL
        for (int t = 0; t < kLanes; ++t) {
          const int u = kLanes - 1 - t;
          // Centre (r - 2, c - 2): right neighbour one row back, left two
          // pixels further, below one pixel back, above two rows and one
          // pixel back.
          const std::int32_t gx = (std::int32_t(sp[u + kPitch]) - std::int32_t(sp[u + kPitch + 2]) +
                                   (1 << (kGradDrop - 1))) >>
                                  kGradDrop;
          const std::int32_t gy = (std::int32_t(sp[u + 1]) - std::int32_t(sp[u + 2 * kPitch + 1]) +
                                   (1 << (kGradDrop - 1))) >>
                                  kGradDrop;
          const int dy = r - HW - 3, dx = (cs << kLaneBits) + t - HW - 3;
          const std::int64_t w =
              std::int64_t((wstep >> (kWeightBits * t)) & ((std::uint64_t(1) << kWeightBits) - 1));
          const std::int64_t gxx = w * (std::int64_t(gx) * gx);
          const std::int64_t gxy = w * (std::int64_t(gx) * gy);
          const std::int64_t gyy = w * (std::int64_t(gy) * gy);
          const std::int64_t t1 = gxx * dx + gxy * dy;
          const std::int64_t t2 = gxy * dx + gyy * dy;
          a11 += gxx;
          a12 += gxy;
          a22 += gyy;
          b1 += t1;
          b2 += t2;
        }
        const bool eol = cs == kSteps - 1;
        cs = eol ? 0 : cs + 1;
        r = eol ? r + 1 : r;
      }
      // Normalise to kNormBits significant bits of the larger diagonal
      // (arithmetic shifts, all five by the same amount).
      const std::uint64_t big = std::uint64_t(a11 > a22 ? a11 : a22);
      const int bl = bit_length(big);
      const int s = bl > kNormBits ? bl - kNormBits : 0;
      const std::int64_t n11 = a11 >> s, n12 = a12 >> s, n22 = a22 >> s;
      const std::int64_t m1 = b1 >> s, m2 = b2 >> s;
      // Bounds (every value exact, so the widths only need to hold them):
      // n11, n22 < 2^24; |n12| <= sqrt(n11 n22) + 1 (Cauchy-Schwarz, the
      // weights are positive); |b| <= HW (a11 + |a12|) <= 2 HW max(a11,
      // a22), so |m| < 2^28. det, trace^2 < 2^50 (64 bits); det * 10^9 <
      // 2^78 is compared in 80 bits.
      const std::int64_t det = n11 * n22 - n12 * n12;
      const std::int64_t tr = n11 + n22;
      using det_wide = integer<80, true>;
      if (!(det_wide(det_wide(det) * det_wide(1000000000)) > det_wide(tr * tr)))
        break;  // no corner: keep the estimate (det <= 0 too)
      // Step at 12 fraction bits, rounded to nearest, truncated towards 0
      // as a division would: q = sign(N) floor(|N| / det), N = (numerator
      // << 12) +- det / 2, |numerator| < 2^53, |N| < 2^66. A step longer
      // than 2 HW (|q| > lim, i.e. |N| >= (lim + 1) det) leaves the window
      // whatever p was; otherwise |q| <= lim < 2^16 and 16 restoring steps
      // give it (no divider: a 72-bit one takes 73 cycles per division).
      using wide = integer<72, true>;
      const wide wdet = wide(det);
      const wide half = wide(det >> 1);
      const std::int64_t tx = n22 * m1 - n12 * m2, ty = n11 * m2 - n12 * m1;
      const wide nx = wide(wide(tx) << kRefineFrac), ny = wide(wide(ty) << kRefineFrac);
      const bool negx = tx < 0, negy = ty < 0;
      wide rx = wide(negx ? wide(half - nx) : wide(nx + half));  // |N|
      wide ry = wide(negy ? wide(half - ny) : wide(ny + half));
      constexpr std::int64_t lim = std::int64_t(2 * HW) << kRefineFrac;
      static_assert(lim < (std::int64_t(1) << 16), "the step's restoring division has 16 steps");
      const wide out_lim = wide(wdet * wide(lim + 1));
      if (rx >= out_lim || ry >= out_lim) {
        left = true;
        break;
      }
      std::int64_t ux = 0, uy = 0;
    fd_refine_divide:
      NAVION_UNROLL_FULL
      for (int k = 15; k >= 0; --k) {
        const wide d = wide(wdet << k);
        const bool take_x = rx >= d, take_y = ry >= d;
        rx = take_x ? wide(rx - d) : rx;
        ry = take_y ? wide(ry - d) : ry;
        ux |= std::int64_t(take_x) << k;
        uy |= std::int64_t(take_y) << k;
      }
      const std::int64_t sx = negx ? -ux : ux, sy = negy ? -uy : uy;
      px += static_cast<std::int32_t>(sx);
      py += static_cast<std::int32_t>(sy);
      const std::int32_t ex = px - x0, ey = py - y0;
      if (ex > HW * kOne || -ex > HW * kOne || ey > HW * kOne || -ey > HW * kOne) {
        left = true;  // a refinement that leaves the window found no corner there
        break;
      }
      if (sx * sx + sy * sy <= std::int64_t(prm.eps2_raw)) break;
    }
    if (left) {
      px = x0;
      py = y0;
    }
    // 12 -> 8 fraction bits, rounded.
    constexpr int kDrop = kRefineFrac - 8;
    out_x[f] = coord::from_raw((px + (1 << (kDrop - 1))) >> kDrop);
    out_y[f] = coord::from_raw((py + (1 << (kDrop - 1))) >> kDrop);
  }
}

}  // namespace navion::kernels

NAVION_KERNEL_END
