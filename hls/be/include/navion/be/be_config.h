// Sizes of the BE tops: the chip's maximum configuration (a window of 20
// keyframes, tracks of age 10, 200 features per keyframe, 4,000 dense
// observations in the track memory). The co-simulation runs the same tops.
#pragma once

namespace navion::tops {
inline constexpr int kBeHorizon = 20;
inline constexpr int kBeAge = 10;
inline constexpr int kBeDenseDim = 15 * kBeHorizon;
inline constexpr int kBeFeatures = 200;   // track rows per keyframe
inline constexpr int kBeDenseObs = 4000;  // dense observation words of the track memory
}  // namespace navion::tops
