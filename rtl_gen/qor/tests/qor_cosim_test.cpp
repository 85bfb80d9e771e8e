// Scheduled latency of <n>.qor.json against the cycles the rtl:: wrapper
// measures and records (NAVION_QOR_DIR -> <n>.measured.json), and the gate
// flow on a generated kernel whose ROM must stay a memory macro.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "global_rom_rtl.h"
#include "navion/qor_record.h"
#include "nested_loops_rtl.h"
#include "qor_tool.h"
#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

Json readJson(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return Json::parse(in);
}

// A fresh NAVION_QOR_DIR for this process (set before the first rtl:: call),
// removed when the process exits.
fs::path measureInto(const std::string& name) {
  fs::path d = rtlgen::testing::processScratchDir("qor_cosim_" + name);
  ::setenv("NAVION_QOR_DIR", d.c_str(), 1);
  return d;
}

TEST(QorCosim, MeasuredCyclesEqualTheScheduledLatency) {
  const fs::path dir = measureInto("nested");
  const Json q = readJson(NESTED_LOOPS_QOR);
  ASSERT_TRUE(q["latency"]["scheduled_cycles"].is_number()) << q["latency"].dump();
  const uint64_t scheduled = q["latency"]["scheduled_cycles"];
  std::mt19937 rng(7);
  int16_t a[6][6], b[6][6];
  int32_t want[6][6], got[6][6];
  for (int call = 0; call < 3; ++call) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        a[i][j] = int16_t(rng());
        b[i][j] = int16_t(rng());
      }
    nested_loops(a, b, want);
    rtl::nested_loops(a, b, got);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) ASSERT_EQ(got[i][j], want[i][j]) << i << "," << j;
    EXPECT_EQ(rtl::nested_loops_cycles(), scheduled) << "call " << call;
  }
  ASSERT_EQ(navion::rtl::flush_measurements(), dir.string());
  const Json m = readJson(dir / "nested_loops.measured.json");
  std::printf("nested_loops: scheduled %llu cycles, measured %s\n", (unsigned long long)scheduled,
              m.dump().c_str());
  EXPECT_EQ(m["calls"], 3);
  EXPECT_EQ(m["cycles_min"], scheduled);
  EXPECT_EQ(m["cycles_max"], scheduled);
  EXPECT_EQ(m["cycles_total"], 3 * scheduled);
  EXPECT_GT(m["sim_seconds"].get<double>(), 0.0);
  EXPECT_NEAR(m["cycles_per_second"].get<double>(),
              3.0 * double(scheduled) / m["sim_seconds"].get<double>(), 1e-6);
  // A second flush merges into the same file.
  int16_t z[6][6] = {};
  int32_t out[6][6];
  rtl::nested_loops(z, z, out);
  navion::rtl::flush_measurements();
  EXPECT_EQ(readJson(dir / "nested_loops.measured.json")["calls"], 4);
  fs::remove_all(dir);
}

// A loop with a data-dependent trip count n: one pass through the straight
// path (the loop once) plus n - 1 more iterations of its II.
TEST(QorCosim, DataDependentLoopTakesItsIiPerIteration) {
  const fs::path dir = measureInto("rom");
  const Json q = readJson(GLOBAL_ROM_QOR);
  ASSERT_EQ(q["loops"].size(), 1u);
  EXPECT_TRUE(q["loops"][0]["trip_count"].is_null());
  const uint64_t path = q["latency"]["straight_path_states"], ii = q["loops"][0]["ii_achieved"];
  std::mt19937 rng(3);
  std::vector<uint8_t> data(64);
  for (auto& d : data) d = uint8_t(rng());
  for (int n : {1, 7, 40}) {
    ASSERT_EQ(rtl::global_rom(data.data(), n), global_rom(data.data(), n)) << n;
    EXPECT_EQ(rtl::global_rom_cycles(), 1 + path + uint64_t(n - 1) * ii) << "n = " << n;
  }
  navion::rtl::flush_measurements();
  const Json m = readJson(dir / "global_rom.measured.json");
  EXPECT_EQ(m["calls"], 3);
  EXPECT_EQ(m["cycles_min"], 1 + path);
  EXPECT_EQ(m["cycles_max"], 1 + path + 39 * ii);
  fs::remove_all(dir);
}

// The CRC table is a 256 x 32 ROM: Yosys keeps it as one memory of the
// declared size, and the logic has far fewer flip-flops than its 8,192 bits.
TEST(QorCosim, GatesOfAGeneratedKernelKeepItsRomAsAMemory) {
  navion::qor::Options o;
  o.gatesScript = NAVION_QOR_GATES_SCRIPT;
  o.timeoutS = 240;
  const Json q = readJson(GLOBAL_ROM_QOR);
  const Json g = navion::qor::runGates(GLOBAL_ROM_QOR, "global_rom", o);
  ASSERT_EQ(g["status"], "ok") << g.dump(2);
  std::printf("global_rom: %s NAND2 eq., %s flip-flops, %s s\n", g["nand2_eq"].dump().c_str(),
              g["flip_flops"].dump().c_str(), g["seconds"].dump().c_str());
  ASSERT_EQ(g["memories"].size(), 1u) << g.dump(2);
  uint64_t romBits = 0;
  for (const Json& mem : q["memories"])
    if (mem["kind"] == "rom") romBits += mem["bits"].get<uint64_t>();
  EXPECT_EQ(romBits, 8192u);
  EXPECT_EQ(g["memories"][0]["words"].get<uint64_t>() * g["memories"][0]["width"].get<uint64_t>(),
            romBits);
  EXPECT_LE(g["flip_flops"].get<uint64_t>(), q["registers"]["bits"].get<uint64_t>());
  EXPECT_GT(g["flip_flops"].get<uint64_t>(), 32u);  // at least the CRC register and the counter
}

}  // namespace
