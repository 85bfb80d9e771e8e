// Fixed-pattern noise of one camera's sensor, the same in every frame: a per-pixel
// gain 1 + g (photo-response non-uniformity, g ~ N(0, gain_sigma^2)) on the signal
// and a per-pixel offset o ~ N(0, offset_sigma^2) grey levels (dark-signal
// non-uniformity) added after it, both drawn once from (seed, camera).
#pragma once

#include <cstdint>
#include <vector>

namespace navion::synth {

struct FixedPattern {
  int width = 0, height = 0;
  std::vector<float> gain;    // row-major, multiplies the signal
  std::vector<float> offset;  // row-major, grey levels

  static FixedPattern generate(std::uint64_t seed, int camera, int width, int height,
                               double gain_sigma, double offset_sigma);
  bool empty() const { return gain.empty(); }
};

}  // namespace navion::synth
