// Sizes of the IFE top: one keyframe interval of up to 512 IMU samples (the
// chip's size; the co-simulation runs the same top).
#pragma once

namespace navion::tops {
inline constexpr int kIfeMaxSamples = 512;
}  // namespace navion::tops
