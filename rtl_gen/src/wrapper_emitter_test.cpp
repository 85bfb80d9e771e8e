#include "wrapper_emitter.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace rtlgen {
namespace {

TEST(WrapperEmitter, DeclaresTheKernelSignatureInNamespaceRtl) {
  auto c = testing::compileSnippet(
      "int top(const int* a, int n) { int s = 0; for (int i = 0; i < n; ++i) s += a[i]; return s; "
      "}\n",
      "top");
  const WrapperFiles& w = c->result.wrapper;
  EXPECT_NE(w.header.find("namespace rtl {"), std::string::npos);
  EXPECT_NE(w.header.find("int top(navion::rtl::id<int const*> a, navion::rtl::id<int> n);"),
            std::string::npos)
      << w.header;
  EXPECT_NE(w.header.find("std::uint64_t top_cycles();"), std::string::npos);
  EXPECT_NE(w.header.find("bool top_trace(const char* path);"), std::string::npos);
  // The port of a is served with its 4-byte stride and one cycle of read latency.
  EXPECT_NE(w.source.find("std::size_t(rtl_gen_v.a_addr) * 4"), std::string::npos) << w.source;
  EXPECT_NE(w.source.find("put_bits(rtl_gen_v.a_rdata"), std::string::npos);
}

TEST(WrapperEmitter, ProfileCountsTheStateOfEveryCycleWhenEnabled) {
  auto c = testing::compileSnippet(
      "int top(const int* a, int n) { int s = 0; for (int i = 0; i < n; ++i) s += a[i]; return s; "
      "}\n",
      "top");
  const WrapperFiles& w = c->result.wrapper;
  const int states = c->result.verilog.stats.states;
  EXPECT_EQ(c->result.verilog.interface.states, states);
  EXPECT_NE(w.source.find("std::vector<std::uint64_t>(" + std::to_string(states) + ")"),
            std::string::npos)
      << w.source;
  // Sampled after the clk = 0 evaluation, before the rising edge that counts the cycle.
  const size_t low = w.source.find("rtl_gen_v.clk = 0;"),
               sample = w.source.find("++rtl_gen_m.visits[rtl_gen_v.profile_state]"),
               high = w.source.find("rtl_gen_v.clk = 1;"),
               count = w.source.find("++rtl_gen_cycles;");
  ASSERT_NE(sample, std::string::npos) << w.source;
  EXPECT_LT(low, sample);
  EXPECT_LT(sample, high);
  EXPECT_LT(high, count);
  EXPECT_NE(
      w.source.find(
          "navion::rtl::record_profile(\"m\", rtl_gen_m.visits.data(), rtl_gen_m.visits.size());"),
      std::string::npos)
      << w.source;
  // Only under NAVION_RTL_PROFILE: every use of the port is guarded.
  for (size_t at = w.source.find("profile_state"); at != std::string::npos;
       at = w.source.find("profile_state", at + 1)) {
    EXPECT_LT(w.source.rfind("#if NAVION_RTL_PROFILE", at), at);
    EXPECT_GT(w.source.rfind("#if NAVION_RTL_PROFILE", at), w.source.rfind("#endif", at));
  }
  // The Verilog port exists only under NAVION_PROFILE.
  const std::string& v = c->result.verilog.text;
  const size_t port = v.find("profile_state");
  ASSERT_NE(port, std::string::npos);
  EXPECT_GT(port, v.rfind("`ifdef NAVION_PROFILE", port));
  EXPECT_EQ(v.rfind("`endif", port), std::string::npos);
}

}  // namespace
}  // namespace rtlgen
