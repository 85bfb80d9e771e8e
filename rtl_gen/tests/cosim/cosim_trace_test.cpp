// A kernel built with TRACE records an FST waveform of the calls after
// rtl::<top>_trace(path), and still computes the native bits.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "if_else_traced_rtl.h"
#include "scratch_dir.h"

namespace {

TEST(CosimTrace, WritesAnFstWaveform) {
  const rtlgen::testing::ScratchDir dir("rtl_gen_cosim_trace");
  const std::string path = (dir.path() / "if_else_traced.fst").string();
  ASSERT_TRUE(rtl::if_else_trace(path.c_str()));
  for (int a = -3; a <= 3; ++a) ASSERT_EQ(rtl::if_else(a, 1, a * 7), if_else(a, 1, a * 7)) << a;
  const std::uint64_t cycles = rtl::if_else_cycles();
  EXPECT_GT(cycles, 1u);
  rtl::if_else_trace_close();
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  ASSERT_TRUE(f.good()) << path << " was not written";
  // An FST file starts with a header block and grows with every dumped cycle.
  EXPECT_GT(static_cast<long>(f.tellg()), 200L) << path;
}

}  // namespace
