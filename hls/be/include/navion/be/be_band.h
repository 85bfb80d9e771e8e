// Fixed-pattern storage of the back end's linear system H dx = e (paper
// 4.3): H is symmetric with 15x15 blocks per keyframe pair, and for a window
// of N keyframes and tracks of at most AGE observations only these lower
// blocks (i >= j) can be nonzero:
//   (j, j), (j+1, j)       full 15x15 (IMU factor, prior),
//   (j+d, j), 2 <= d < AGE the 6 pose rows [dtheta, dp] of keyframe j+d
//                          against all 15 variables of j (vision factors,
//                          the marginalization prior's fill; and so in L).
// Blocks are stored column by column (diagonal, sub-diagonal, then the far
// blocks by distance) in one flat memory of kSize words; the offset of
// column j comes from a constant table. The same layout holds the Cholesky
// factor L in place of H.
#pragma once

#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

inline constexpr int kS = 15;    // variables per keyframe
inline constexpr int kPose = 6;  // [dtheta, dp]

template <int N, int AGE>
struct band_layout {
  static_assert(N >= 1 && AGE >= 2, "a window of at least one keyframe, tracks of at least two");
  static constexpr int kBand = AGE - 1;  // largest block distance i - j
  static constexpr int far_count(int j) {
    const int below = N - 1 - j;
    const int d = below < kBand ? below : kBand;
    return d > 1 ? d - 1 : 0;
  }
  static constexpr int col_size(int j) {
    return kS * kS + (j + 1 < N ? kS * kS : 0) + kPose * kS * far_count(j);
  }
  struct table {
    int v[N + 1];
  };
  static constexpr table make_offsets() {
    table t{};
    t.v[0] = 0;
    for (int j = 0; j < N; ++j) t.v[j + 1] = t.v[j] + col_size(j);
    return t;
  }
  static constexpr table kCol = make_offsets();
  static constexpr int kSize = kCol.v[N];
  // Is block (i, j), i >= j, in the pattern; its rows; its first word.
  static constexpr bool in_band(int i, int j) {
    return i >= j && i - j <= kBand && i < N && j >= 0;
  }
  static constexpr int rows(int i, int j) { return i - j <= 1 ? kS : kPose; }
  static constexpr int offset(int i, int j) {
    return kCol.v[j] +
           (i == j ? 0 : (i == j + 1 ? kS * kS : 2 * kS * kS + (i - j - 2) * kPose * kS));
  }
};

template <class T, int N, int AGE>
struct band_system {
  using layout = band_layout<N, AGE>;
  static constexpr int kSlots = N;
  static constexpr int kAge = AGE;
  T h[layout::kSize];
  T e[N * kS];
  bool touched[N];  // a factor wrote the diagonal block of this keyframe
};

// Clears the system; with cols < kSlots only the block columns 0 .. cols-1
// of H and their rows of e (all that a system of the first cols keyframes
// reads), every touched flag.
template <class Sys>
void band_clear(Sys& s, int cols = Sys::kSlots) {
  const int c = cols < 0 ? 0 : (cols > Sys::kSlots ? Sys::kSlots : cols);
  const int words = Sys::layout::kCol.v[c];
band_clear_h:
  for (int k = 0; k < words; ++k) s.h[k] = 0.0;
band_clear_e:
  for (int k = 0; k < c * kS; ++k) s.e[k] = 0.0;
  for (int k = 0; k < Sys::kSlots; ++k) s.touched[k] = false;
}

// Word of element (r, c) of lower block (i, j); the caller checks the pattern.
template <class Sys>
NAVION_INLINE int band_word(int i, int r, int j, int c) {
  return Sys::layout::offset(i, j) + r * kS + c;
}

// H(15 i + r, 15 j + c) of the symmetric matrix (0 outside the pattern).
template <class Sys>
auto band_get(const Sys& s, int i, int r, int j, int c) {
  if (i < j) {
    const int t = i;
    i = j, j = t;
    const int u = r;
    r = c, c = u;
  }
  using T = decltype(s.h[0] + s.h[0]);
  if (!Sys::layout::in_band(i, j) || r >= Sys::layout::rows(i, j)) return T(0.0);
  return T(s.h[band_word<Sys>(i, r, j, c)]);
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
