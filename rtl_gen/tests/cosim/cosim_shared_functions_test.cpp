// A function called from several sites kept as one sub-module
// (--no-inline-min-size, shared_functions.h) on the generality suite's NTT:
// powmod, called from four sites, becomes one module with one instance; the
// RTL stays bit-exact against the native build and a direct DFT, and has
// fewer FSM states than the inlined build of the same program.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "gen_ntt_kept_rtl.h"

namespace {

nlohmann::json report(const char* path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  return nlohmann::json::parse(in);
}

TEST(CosimSharedFunctions, NttWithPowmodKeptIsBitExact) {
  std::mt19937 rng(2307);
  const uint64_t p = 65537;
  uint64_t root = 1;
  for (int i = 0; i < 4096; ++i) root = root * 3 % p;  // 3^(65536/16)
  for (int t = 0; t < 3; ++t) {
    uint32_t x[16], y[16], orig[16];
    for (uint32_t& v : orig) v = uint32_t(rng() % p);
    std::memcpy(x, orig, sizeof x);
    std::memcpy(y, orig, sizeof y);
    ASSERT_EQ(rtl::ntt(x), 0) << "the RTL's round trip";
    ASSERT_EQ(ntt(y), 0) << "the native round trip";
    for (int k = 0; k < 16; ++k) {
      uint64_t wk = 1;
      for (int i = 0; i < k; ++i) wk = wk * root % p;
      uint64_t sum = 0, w = 1;
      for (int i = 0; i < 16; ++i, w = w * wk % p) sum = (sum + orig[i] * w) % p;
      EXPECT_EQ(x[k], sum) << "X[" << k << "], case " << t;
      EXPECT_EQ(y[k], x[k]) << "native X[" << k << "]";
    }
  }
}

TEST(CosimSharedFunctions, KeptPowmodHasOneModuleAndFewerStates) {
  const nlohmann::json kept = report(GEN_NTT_KEPT_STATS);
  const nlohmann::json inlined = report(GEN_NTT_STATS);
  ASSERT_TRUE(kept.contains("submodules")) << GEN_NTT_KEPT_STATS;
  ASSERT_EQ(kept.at("submodules").size(), 1u);
  EXPECT_EQ(kept.at("submodules")[0].at("module").get<std::string>(), "gen_ntt_kept_powmod");
  EXPECT_FALSE(inlined.contains("submodules"));
  const std::string v = [] {
    std::ifstream in(GEN_NTT_KEPT_V);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  size_t instances = 0;
  for (size_t at = v.find("\n  gen_ntt_kept_powmod u_"); at != std::string::npos;
       at = v.find("\n  gen_ntt_kept_powmod u_", at + 1))
    ++instances;
  EXPECT_EQ(instances, 1u) << "one instance for the four calls";
  const int keptStates = kept.at("states").get<int>(),
            inlinedStates = inlined.at("states").get<int>();
  uint32_t x[16];
  for (uint32_t i = 0; i < 16; ++i) x[i] = i * 977;
  ASSERT_EQ(rtl::ntt(x), 0);
  std::printf(
      "NTT-16: %d states kept (powmod %d), %d inlined; %llu cycles kept; register bits "
      "%llu kept, %llu inlined\n",
      keptStates, kept.at("submodules")[0].at("states").get<int>(), inlinedStates,
      static_cast<unsigned long long>(rtl::ntt_cycles()),
      kept.at("register_bits").get<unsigned long long>(),
      inlined.at("register_bits").get<unsigned long long>());
  EXPECT_LT(keptStates, inlinedStates) << "powmod's states once instead of per call site";
}

}  // namespace
