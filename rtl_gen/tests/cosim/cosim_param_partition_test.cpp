// Partitioned array parameters: bit-exact against the native build (the
// return value and every element of the output parameter), one port per
// bank, II with and without the directives from the report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "loop_stats.h"

#include "part_kernels.h"
#include "part_param_plain_rtl.h"
#include "part_param_rtl.h"

namespace {

using rtlgen_test::stats;

nlohmann::json loop(const nlohmann::json& s, const std::string& name) {
  for (const auto& l : s.value("pipelines", nlohmann::json::array()))
    if (l.value("name", "") == name) return l;
  return nlohmann::json::object();
}

std::vector<std::string> ports(const nlohmann::json& s) {
  std::vector<std::string> p;
  for (const auto& m : s.value("memories", nlohmann::json::array()))
    if (m.value("kind", "") == "port") p.push_back(m.value("name", ""));
  std::sort(p.begin(), p.end());
  return p;
}

TEST(CosimParamPartition, BanksArePortsAndTheLoopReachesIIOne) {
  const nlohmann::json s = stats(PART_PARAM_STATS), plain = stats(PART_PARAM_PLAIN_STATS);
  EXPECT_EQ(ports(s), (std::vector<std::string>{"t_p0", "t_p1", "t_p2", "t_p3", "x_p0", "x_p1",
                                                "x_p2", "x_p3", "y_p0", "y_p1"}));
  EXPECT_EQ(ports(plain), (std::vector<std::string>{"t", "x", "y"}));
  const nlohmann::json q = loop(s, "quads"), qp = loop(plain, "quads");
  ASSERT_TRUE(q.value("pipelined", false)) << q.dump();
  ASSERT_TRUE(qp.value("pipelined", false)) << qp.dump();
  std::printf("quads: II %d with x cyclic 4 / y cyclic 2, II %d without (%s)\n",
              q.value("ii_achieved", 0), qp.value("ii_achieved", 0),
              qp.value("reason", "").c_str());
  EXPECT_EQ(q.value("ii_achieved", 0), 1) << q.dump();
  EXPECT_EQ(qp.value("ii_achieved", 0), 4) << qp.dump();  // four reads of x on one port
}

TEST(CosimParamPartition, BitExactThroughEveryBank) {
  const nlohmann::json s = stats(PART_PARAM_STATS);
  const nlohmann::json q = loop(s, "quads");
  std::mt19937 rng(91);
  int64_t firstRest = -1;
  for (int n : {4, 5, 9, 40}) {
    for (int rep = 0; rep < 3; ++rep) {
      std::vector<int16_t> x(size_t(4 * n));
      for (int16_t& v : x) v = int16_t(rng());
      uint8_t t[16];
      for (uint8_t& v : t) v = uint8_t(rng());
      // Guard elements after y catch a write past the end.
      std::vector<int32_t> want(size_t(2 * n + 4), 0x1234567), got = want, plain = want;
      const int32_t sw = part_param(x.data(), want.data(), t, n);
      ASSERT_EQ(rtl::part_param(x.data(), got.data(), t, n), sw) << "n=" << n;
      ASSERT_EQ(got, want) << "n=" << n;
      const uint64_t cycles = rtl::part_param_cycles();
      ASSERT_EQ(rtl::part_param_plain(x.data(), plain.data(), t, n), sw) << "n=" << n;
      ASSERT_EQ(plain, want) << "n=" << n;
      const uint64_t plainCycles = rtl::part_param_plain_cycles();
      // quads at II 1: one more cycle per quad, the rest of the run (pipeline
      // fill, the read-modify-writes, the table loop) the same for every n.
      const int64_t rest = int64_t(cycles) - int64_t(n) * q.value("ii_achieved", 0);
      if (firstRest < 0) firstRest = rest;
      EXPECT_EQ(rest, firstRest) << "n=" << n << ": " << cycles << " cycles";
      EXPECT_LE(uint64_t(rest), uint64_t(q.value("depth", 0)) + 8 * uint64_t(s.value("states", 0)))
          << "n=" << n;
      EXPECT_LT(cycles, plainCycles) << "n=" << n;
      if (rep == 0)
        std::printf("n=%d: %llu cycles partitioned, %llu without\n", n,
                    static_cast<unsigned long long>(cycles),
                    static_cast<unsigned long long>(plainCycles));
    }
  }
}

}  // namespace
