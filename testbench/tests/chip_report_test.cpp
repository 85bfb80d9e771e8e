// navion chip-report's arithmetic (chip_cycles.h, chip_report.h) on a run
// written here: frame cycles with known mean, nearest-rank p95 and maximum,
// and a QoR with memories of each block, against values computed by hand;
// per-block busy fractions; a run without chip cycles (not --chip rtl) is
// refused by name.
#include <gtest/gtest.h>

#include <stdexcept>

#include "navion/chip/chip_cycles.h"
#include "navion/chip/chip_report.h"

namespace {

using navion::chip::ChipCycles;

TEST(ChipReport, FiguresFromCyclesAndQor) {
  ChipCycles c;
  // 20 tracking frames of 100..119 k cycles (their 95th percentile by
  // nearest rank is the 19th smallest, 118 k), 4 keyframes, 3 of them
  // through the back end.
  for (int k = 0; k < 20; ++k)
    c.frames.push_back({k * 50'000'000LL, false, false, 100'000u + 1000u * k, {}});
  c.frames.push_back({1'000'000'000, true, false, 400'000, {}});
  for (int k = 0; k < 3; ++k)
    c.frames.push_back({1'100'000'000LL + k, true, true, 1'000'000u + k, {}});
  c.configure = 10;
  c.imu = 20;
  c.initialize = 30;
  c.finish = 40;
  const nlohmann::json cj = navion::chip::cycles_json(c);
  EXPECT_EQ(cj["non_keyframe"]["count"], 20);
  EXPECT_DOUBLE_EQ(cj["non_keyframe"]["mean"].get<double>(), 109'500.0);
  EXPECT_EQ(cj["non_keyframe"]["p95"], 118'000u);
  EXPECT_EQ(cj["non_keyframe"]["max"], 119'000u);
  EXPECT_DOUBLE_EQ(cj["keyframe"]["mean"].get<double>(), (400'000.0 + 3'000'003.0) / 4.0);
  EXPECT_EQ(cj["be_keyframe"]["count"], 3);
  EXPECT_DOUBLE_EQ(cj["be_keyframe"]["mean"].get<double>(), 1'000'001.0);
  EXPECT_EQ(cj["total"], 20u * 109'500u + 400'000u + 3'000'003u + 100u);
  EXPECT_DOUBLE_EQ(cj["non_keyframe"]["fps_at_62_5MHz"].get<double>(), 62.5e6 / 109'500.0);

  const nlohmann::json qor = {{"register_bits", 1234},
                              {"states", 56},
                              {"critical_path_ns", 7.5},
                              {"clock_ns", 10},
                              {"memories",
                               {{{"name", "regs"}, {"kind", "port"}, {"bits", 0}},
                                {{"name", "g_vfe_pyr_a0"}, {"kind", "ram"}, {"bits", 8000}},
                                {{"name", "g_vprm_fd"}, {"kind", "ram"}, {"bits", 800}},
                                {{"name", "g_be_sys_h"}, {"kind", "ram"}, {"bits", 16000}},
                                {{"name", "g_ife_t"}, {"kind", "ram"}, {"bits", 1600}},
                                {{"name", "k_table"}, {"kind", "rom"}, {"bits", 400}}}}};
  const nlohmann::json r = navion::chip::chip_report({{"chip_cycles", cj}}, qor);
  EXPECT_DOUBLE_EQ(r["memory"]["by_block"]["vfe"]["kB"].get<double>(), 8800.0 / 8000.0);
  EXPECT_DOUBLE_EQ(r["memory"]["by_block"]["be"]["bits"].get<double>(), 16000.0);
  EXPECT_DOUBLE_EQ(r["memory"]["by_block"]["ife"]["bits"].get<double>(), 1600.0);
  EXPECT_DOUBLE_EQ(r["memory"]["by_block"]["other"]["bits"].get<double>(), 400.0);
  EXPECT_DOUBLE_EQ(r["memory"]["by_kind"]["rom"]["bits"].get<double>(), 400.0);
  EXPECT_DOUBLE_EQ(r["memory"]["total_bits"].get<double>(), 26'800.0);
  const double mean = (20 * 109'500.0 + 400'000.0 + 3'000'003.0) / 24.0;
  EXPECT_DOUBLE_EQ(r["cycles"]["mean_per_frame"].get<double>(), mean);
  EXPECT_DOUBLE_EQ(r["rates"]["fps_at_62_5MHz"].get<double>(), 62.5e6 / mean);
  EXPECT_DOUBLE_EQ(r["rates"]["be_keyframes_per_s_at_83_3MHz"].get<double>(), 83.3e6 / 1'000'001.0);
  EXPECT_DOUBLE_EQ(r["cycles"]["keyframe_over_non_keyframe"].get<double>(),
                   (3'400'003.0 / 4.0) / 109'500.0);
  EXPECT_EQ(r["register_bits"], 1234);
  const std::string md = navion::chip::chip_report_markdown(r);
  EXPECT_NE(md.find("| cycles per non-keyframe (mean / p95 / max) | 109500 / 118000 / 119000 |"),
            std::string::npos)
      << md;
}

// Busy fractions: each block's busy cycles over the cycles of the calls of
// one kind (a back-end keyframe counts as a keyframe too).
TEST(ChipReport, BusyFractionsPerBlockAndKind) {
  ChipCycles c;
  c.blocks = {"ft", "be"};
  c.frames.push_back({0, false, false, 1000, {600, 0}});
  c.frames.push_back({1, false, false, 3000, {1400, 0}});  // ft: 2000 of 4000
  c.frames.push_back({2, true, false, 2000, {500, 0}});
  c.frames.push_back({3, true, true, 8000, {1500, 6000}});  // keyframes: 10000 cycles
  const nlohmann::json b = navion::chip::cycles_json(c)["busy"];
  EXPECT_DOUBLE_EQ(b["ft"]["non_keyframe"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(b["ft"]["keyframe"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(b["ft"]["be_keyframe"].get<double>(), 1500.0 / 8000.0);
  EXPECT_DOUBLE_EQ(b["be"]["non_keyframe"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(b["be"]["keyframe"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(b["be"]["be_keyframe"].get<double>(), 0.75);
  // Without blocks (the C simulation): no busy figures.
  ChipCycles none;
  none.frames.push_back({0, false, false, 1000, {}});
  EXPECT_TRUE(navion::chip::cycles_json(none)["busy"].empty());
}

TEST(ChipReport, ARunWithoutChipCyclesIsRefusedByName) {
  try {
    navion::chip::chip_report({{"frames", 3}}, {{"memories", nlohmann::json::array()}});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("chip_cycles"), std::string::npos) << e.what();
  }
}

}  // namespace
