// The chip RTL's clock cycles over a run (navion run --chip rtl): each
// frame call's, by kind, and the other ops', with the figures the paper
// quotes (cycles per non-keyframe and keyframe, frames/s at 62.5 MHz,
// keyframes/s of the back end at 83.3 MHz).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace navion::chip {

struct ChipCycles {
  struct Frame {
    std::int64_t t_ns;
    bool keyframe;     // the front end's keyframe (FD, UR, SM, RANSAC)
    bool be_keyframe;  // it went through the back end too
    std::uint64_t cycles;
    std::vector<std::uint64_t> busy;  // cycles each of `blocks` was busy in the call
  };
  std::vector<std::string> blocks;  // the chip's gated sub-modules (empty: not counted)
  std::vector<Frame> frames;
  std::uint64_t configure = 0, imu = 0, initialize = 0, finish = 0;
};

// Count, mean, 95th percentile (nearest rank) and maximum of a set.
struct CycleStats {
  std::size_t count = 0;
  double mean = 0;
  std::uint64_t p95 = 0, max = 0;
};
CycleStats cycle_stats(std::vector<std::uint64_t> values);

inline constexpr double kFrameClockHz = 62.5e6;    // the paper's VFE clock
inline constexpr double kBackEndClockHz = 83.3e6;  // the paper's BE clock

// {"non_keyframe": {count, mean, p95, max, fps_at_62_5MHz}, "keyframe":
// {...}, "be_keyframe": {...}, "configure", "imu", "initialize", "finish",
// "total"}: non-keyframes are the frames that only track, keyframes the
// front end's, be_keyframe those that also ran the back end (the whole
// frame call: the chip's front end, IFE and BE in sequence). With blocks,
// "busy": {block: {"non_keyframe", "keyframe", "be_keyframe"}}, the fraction
// of those calls' cycles the block was busy.
nlohmann::json cycles_json(const ChipCycles& c);

}  // namespace navion::chip
