// The FSM state profile of models built with PROFILE: every cycle of a call
// is counted in the state the FSM is in, the counts go to
// $NAVION_QOR_DIR/<n>.profile.json, and summed per loop (by "state_loops"
// of <n>.qor.json) they give each loop's cycles, which for constant trip
// counts are the figures the schedule predicts.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>

#include <nlohmann/json.hpp>

#include "navion/qor_record.h"
#include "nested_loops_prof_rtl.h"
#include "profile_mix_rtl.h"
#include "qor_tool.h"
#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using Json = navion::qor::Json;

Json readJson(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return Json::parse(in);
}

// NAVION_QOR_DIR of this process, set before the first rtl:: call; a fresh
// directory removed when the process exits.
const fs::path& qorDir() {
  static const fs::path d = [] {
    fs::path p = rtlgen::testing::processScratchDir("qor_profile");
    ::setenv("NAVION_QOR_DIR", p.c_str(), 1);
    return p;
  }();
  return d;
}

uint64_t sum(const Json& visits) {
  uint64_t s = 0;
  for (const Json& v : visits) s += v.get<uint64_t>();
  return s;
}

// The profile on disk with the checks every profile must pass.
Json profileOf(const std::string& module, const Json& report, uint64_t calls, uint64_t cycles) {
  EXPECT_EQ(navion::rtl::flush_measurements(), qorDir().string());
  Json p = readJson(qorDir() / (module + ".profile.json"));
  EXPECT_EQ(p["module"], module);
  EXPECT_EQ(p["calls"], calls);
  EXPECT_EQ(p["cycles_total"], cycles);
  EXPECT_EQ(sum(p["state_visits"]), cycles);  // every counted cycle in one state
  EXPECT_EQ(p["state_visits"].size(), report["state_loops"].size());
  EXPECT_EQ(p["state_visits"].size(), report["latency"]["fsm_states"].get<size_t>());
  EXPECT_EQ(p["state_visits"][0], calls);  // S_IDLE: the cycle that takes start
  EXPECT_EQ(p["state_visits"].back(), 0);  // S_DONE: the call returns on entering it
  p["file"] = (qorDir() / (module + ".profile.json")).string();
  return p;
}

TEST(QorProfile, NestedLoopsTakeTheirScheduledCyclesPerEntry) {
  qorDir();
  const Json q = readJson(NESTED_LOOPS_PROF_QOR);
  std::mt19937 rng(11);
  int16_t a[6][6], b[6][6];
  int32_t want[6][6], got[6][6];
  uint64_t cycles = 0;
  const int calls = 3;
  for (int call = 0; call < calls; ++call) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        a[i][j] = int16_t(rng());
        b[i][j] = int16_t(rng());
      }
    nested_loops(a, b, want);
    rtl::nested_loops(a, b, got);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) ASSERT_EQ(got[i][j], want[i][j]) << i << "," << j;
    cycles += rtl::nested_loops_cycles();
  }
  ASSERT_TRUE(q["latency"]["scheduled_cycles"].is_number());
  EXPECT_EQ(cycles, calls * q["latency"]["scheduled_cycles"].get<uint64_t>());
  const Json p = profileOf("nested_loops_prof", q, calls, cycles);
  const navion::qor::ProfileSummary s = navion::qor::summarizeProfile(q, p);
  ASSERT_EQ(s.loops.size(), 3u);  // rows, cols, the k loop
  // Constant trip counts, no branch: each loop's cycles per entry are exactly
  // its "cycles"; a loop is entered once per iteration of the loops around it.
  uint64_t entries = 1;
  for (const navion::qor::LoopCycles& c : s.loops) {
    const Json& l = q["loops"][c.loop];
    ASSERT_TRUE(l["cycles"].is_number()) << l.dump();
    std::printf(
        "nested_loops_prof: %s %llu cycles in %llu calls (%llu own), scheduled %llu x %llu\n",
        l["name"].get<std::string>().c_str(), (unsigned long long)c.inclusive,
        (unsigned long long)calls, (unsigned long long)c.self, (unsigned long long)entries,
        (unsigned long long)l["cycles"].get<uint64_t>());
    EXPECT_EQ(c.inclusive, calls * entries * l["cycles"].get<uint64_t>()) << l["name"];
    entries *= l["trip_count"].get<uint64_t>();
  }
  EXPECT_EQ(s.loops[0].inclusive, s.loops[0].self + s.loops[1].inclusive);
  EXPECT_EQ(s.loops[1].inclusive, s.loops[1].self + s.loops[2].inclusive);
  EXPECT_EQ(s.outside + s.loops[0].inclusive, cycles);
  // A second flush adds to the file.
  int16_t z[6][6] = {};
  rtl::nested_loops(z, z, got);
  const uint64_t more = rtl::nested_loops_cycles();
  profileOf("nested_loops_prof", q, calls + 1, cycles + more);
}

TEST(QorProfile, PipelinedAndDataDependentLoops) {
  qorDir();
  const Json q = readJson(PROFILE_MIX_QOR);
  ASSERT_EQ(q["loops"].size(), 4u) << q["loops"].dump(2);
  const Json& rows = q["loops"][0];
  const Json& pipe = q["loops"][2];
  const Json& scan = q["loops"][3];
  ASSERT_EQ(pipe["name"], "sum");
  ASSERT_TRUE(pipe["pipelined"].get<bool>());
  ASSERT_EQ(scan["name"], "scan");
  ASSERT_TRUE(scan["trip_count"].is_null());
  std::mt19937 rng(5);
  int16_t x[64];
  int32_t y[16], yWant[16];
  uint64_t cycles = 0, trips = 0;
  const std::vector<int> ns = {0, 5, 13, 40};
  for (int n : ns) {
    for (int16_t& v : x) v = int16_t(rng());
    const int32_t want = profile_mix(x, yWant, n);
    ASSERT_EQ(rtl::profile_mix(x, y, n), want) << n;
    for (int i = 0; i < 16; ++i) ASSERT_EQ(y[i], yWant[i]) << i;
    cycles += rtl::profile_mix_cycles();
    trips += uint64_t(n);
  }
  const uint64_t calls = ns.size();
  // A profile of an earlier build with another state count is replaced, with a note.
  const fs::path file = qorDir() / "profile_mix.profile.json";
  std::ofstream(file)
      << R"({"module": "profile_mix", "calls": 9, "cycles_total": 6, "state_visits": [1, 2, 3]})";
  testing::internal::CaptureStderr();
  const Json p = profileOf("profile_mix", q, calls, cycles);
  const std::string note = testing::internal::GetCapturedStderr();
  EXPECT_NE(note.find(file.string() + " holds 3 states"), std::string::npos) << note;
  EXPECT_EQ(std::count(note.begin(), note.end(), '\n'), 1) << note;
  const navion::qor::ProfileSummary s = navion::qor::summarizeProfile(q, p);
  ASSERT_EQ(s.loops.size(), 4u);
  // The nest: constant trip counts, exactly its scheduled cycles per call.
  EXPECT_EQ(s.loops[0].inclusive, calls * rows["cycles"].get<uint64_t>());
  // The data-dependent loop: II cycles per iteration (its body's branch is
  // if-converted into one path).
  EXPECT_EQ(s.loops[3].inclusive, trips * scan["ii_achieved"].get<uint64_t>());
  // The pipelined loop runs in its header's II states from its first
  // iteration's start until the last one has left the pipeline: (trip - 1)
  // x II + depth, the figure the report tool takes from the scheduler's
  // "pipelines" (the loop's "cycles" counts one iteration as II cycles, not depth).
  uint64_t depth = 0;
  for (const Json& l : q["pipelines"])
    if (l["name"] == "sum") depth = l["depth"].get<uint64_t>();
  ASSERT_GT(depth, 0u) << q["pipelines"].dump();
  const uint64_t trip = pipe["trip_count"].get<uint64_t>(),
                 ii = pipe["ii_achieved"].get<uint64_t>();
  const uint64_t perCall = (trip - 1) * ii + depth;
  std::printf(
      "profile_mix: sum loop %llu cycles per call; (trip - 1) x II + depth = %llu, qor.json %llu\n",
      (unsigned long long)(s.loops[2].inclusive / calls), (unsigned long long)perCall,
      (unsigned long long)pipe["cycles"].get<uint64_t>());
  EXPECT_EQ(s.loops[2].inclusive, calls * perCall);
  EXPECT_EQ(s.outside + s.loops[0].inclusive + s.loops[2].inclusive + s.loops[3].inclusive, cycles);
}

}  // namespace
