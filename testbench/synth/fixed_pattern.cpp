#include "navion/synth/fixed_pattern.h"

#include "navion/synth/random.h"

namespace navion::synth {

FixedPattern FixedPattern::generate(std::uint64_t seed, int camera, int width, int height,
                                    double gain_sigma, double offset_sigma) {
  FixedPattern f;
  f.width = width;
  f.height = height;
  if (gain_sigma <= 0 && offset_sigma <= 0) return f;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  f.gain.resize(n);
  f.offset.resize(n);
  Rng rng(hash_combine(hash_combine(seed, 0xF1ED), static_cast<std::uint64_t>(camera)));
  for (std::size_t i = 0; i < n; ++i) {
    f.gain[i] = static_cast<float>(1.0 + gain_sigma * rng.normal());
    f.offset[i] = static_cast<float>(offset_sigma * rng.normal());
  }
  return f;
}

}  // namespace navion::synth
