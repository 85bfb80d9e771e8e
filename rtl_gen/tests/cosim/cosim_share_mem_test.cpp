// Local RAM sharing: share_mem built with rtl_gen's default (local arrays
// that are never live at once share a RAM) and as share_mem_nm with
// --no-share-memories. Both are bit-exact against the native function on
// both arms, take the same cycles, and the shared build's memory bits are
// those of its pools: a, b, d in one RAM of 64 words, c in its own of 48
// (a reference worked out from the kernel's liveness, share_mem.h).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "file_bits.h"
#include "loop_stats.h"
#include "share_mem.h"
#include "share_mem_nm_rtl.h"
#include "share_mem_rtl.h"

namespace {

using rtlgen_test::stats;
using rtlgen_test::text;

TEST(ShareMemCosim, BothBuildsBitExactInTheSameCycles) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<uint32_t> d(0, 0xffffffffu);
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<uint32_t> x(64);
    for (uint32_t& v : x) v = d(rng);
    const int32_t mode = trial;  // both arms, three times each
    uint32_t ow[4] = {0}, os[4] = {0}, on[4] = {0};
    share_mem(x.data(), mode, ow);
    rtl::share_mem(x.data(), mode, os);
    const uint64_t cs = rtl::share_mem_cycles();
    rtl::share_mem_nm(x.data(), mode, on);
    const uint64_t cn = rtl::share_mem_nm_cycles();
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(os[i], ow[i]) << "shared RAM, mode " << mode << " out[" << i << "]";
      EXPECT_EQ(on[i], ow[i]) << "own RAMs, mode " << mode << " out[" << i << "]";
    }
    EXPECT_EQ(cs, cn) << "mode " << mode;
  }
}

TEST(ShareMemCosim, MemoryBitsAreThoseOfThePools) {
  const auto shared = stats(SHARE_MEM_STATS), own = stats(SHARE_MEM_NM_STATS);
  EXPECT_EQ(shared.value("states", 0), own.value("states", -1));
  EXPECT_EQ(own.value("memory_bits", 0L), (64 + 32 + 48 + 40) * 32L)
      << "a, b, c, d each their own RAM";
  EXPECT_EQ(shared.value("memory_bits", 0L), (64 + 48) * 32L)
      << "a, b, d in one RAM; c, live across them, alone";
  const std::string v = text(SHARE_MEM_VERILOG), n = text(SHARE_MEM_NM_VERILOG);
  EXPECT_NE(v.find("reg [31:0] ram_w32_0_mem [0:63];"), std::string::npos)
      << "the shared RAM of 64 words";
  EXPECT_EQ(v.find("ram_w32_1"), std::string::npos) << "one pool only";
  EXPECT_EQ(n.find("ram_w32_"), std::string::npos);
}

}  // namespace
