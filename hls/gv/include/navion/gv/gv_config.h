// Sizes of the GV tops: up to 200 correspondences, 100 iterations at most
// (the chip's size; the co-simulation runs the same tops).
#pragma once

namespace navion::tops {
inline constexpr int kGvMaxMatches = 200;
inline constexpr int kGvMaxIterations = 100;
}  // namespace navion::tops
