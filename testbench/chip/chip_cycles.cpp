#include "navion/chip/chip_cycles.h"

#include <algorithm>
#include <numeric>

namespace navion::chip {

CycleStats cycle_stats(std::vector<std::uint64_t> v) {
  CycleStats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.mean = static_cast<double>(std::accumulate(v.begin(), v.end(), std::uint64_t{0})) /
           static_cast<double>(v.size());
  // Nearest rank: the smallest value with at least 95 % of the set at or below it.
  const std::size_t rank = (95 * v.size() + 99) / 100;
  s.p95 = v[std::max<std::size_t>(rank, 1) - 1];
  s.max = v.back();
  return s;
}

namespace {

nlohmann::json stats_json(const CycleStats& s, double clock_hz, const char* rate_key) {
  nlohmann::json j = {{"count", s.count}, {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}};
  j[rate_key] = s.mean > 0 ? clock_hz / s.mean : 0.0;
  return j;
}

// Each block's busy cycles over the cycles of the calls of one kind.
nlohmann::json busy_json(const ChipCycles& c) {
  nlohmann::json j = nlohmann::json::object();
  const std::size_t n = c.blocks.size();
  std::vector<double> busy[3] = {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                                 std::vector<double>(n, 0.0)};
  double cycles[3] = {0, 0, 0};
  for (const ChipCycles::Frame& f : c.frames) {
    const int kinds[2] = {f.keyframe ? 1 : 0, f.be_keyframe ? 2 : -1};
    for (int kind : kinds) {
      if (kind < 0) continue;
      cycles[kind] += static_cast<double>(f.cycles);
      for (std::size_t b = 0; b < n && b < f.busy.size(); ++b)
        busy[kind][b] += static_cast<double>(f.busy[b]);
    }
  }
  const char* names[3] = {"non_keyframe", "keyframe", "be_keyframe"};
  for (std::size_t b = 0; b < n; ++b)
    for (int kind = 0; kind < 3; ++kind)
      j[c.blocks[b]][names[kind]] = cycles[kind] > 0 ? busy[kind][b] / cycles[kind] : 0.0;
  return j;
}

}  // namespace

nlohmann::json cycles_json(const ChipCycles& c) {
  std::vector<std::uint64_t> non_kf, kf, be_kf;
  std::uint64_t total = c.configure + c.imu + c.initialize + c.finish;
  for (const ChipCycles::Frame& f : c.frames) {
    (f.keyframe ? kf : non_kf).push_back(f.cycles);
    if (f.be_keyframe) be_kf.push_back(f.cycles);
    total += f.cycles;
  }
  return {{"non_keyframe", stats_json(cycle_stats(non_kf), kFrameClockHz, "fps_at_62_5MHz")},
          {"keyframe", stats_json(cycle_stats(kf), kFrameClockHz, "fps_at_62_5MHz")},
          {"be_keyframe", stats_json(cycle_stats(be_kf), kBackEndClockHz, "per_s_at_83_3MHz")},
          {"configure", c.configure},
          {"imu", c.imu},
          {"initialize", c.initialize},
          {"finish", c.finish},
          {"total", total},
          {"busy", busy_json(c)}};
}

}  // namespace navion::chip
