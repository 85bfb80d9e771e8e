// The random-number generator of GV (paper section 2.1: RANSAC), shared by
// C simulation and RTL: xorshift32 (Marsaglia 2003), a linear feedback
// shift register over GF(2) in its three-shift form, the same generator and
// the same sequence as golden's vfe::Rng (golden/vfe/include/.../ransac.h),
// so the kernels draw the samples golden draws. Hardware: a 32-bit register
// and three shift-xor stages, one value per cycle; below(n) is a 32 x 9-bit
// multiply whose top bits are the sample index.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/types/fixed.h"

namespace navion::kernels {

struct lfsr32 {
  using word = integer<32, false>;
  word state;

  // Seed 0 would stay 0 forever; golden maps it to the same constant.
  static NAVION_INLINE lfsr32 seeded(std::uint32_t seed) {
    lfsr32 g;
    g.state = word(seed != 0 ? seed : 0x9e3779b9u);
    return g;
  }

  NAVION_INLINE word next() {
    state = word(state ^ (state << 13));
    state = word(state ^ (state >> 17));
    state = word(state ^ (state << 5));
    return state;
  }

  // Uniform integer in [0, n) for 0 < n <= 256: (next * n) >> 32.
  NAVION_INLINE int below(int n) {
    const integer<41, false> p = next() * integer<9, false>(n);
    return static_cast<int>((p >> 32).to_int64());
  }
};

}  // namespace navion::kernels
