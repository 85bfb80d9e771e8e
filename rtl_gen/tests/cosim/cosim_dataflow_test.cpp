// Co-simulation of dataflow regions (NAVION_DATAFLOW) and stream ports:
// producer/consumer, a chain with a slow stage, fork/join with two instances
// of one process, an array handed between processes, a region inside a
// region, a kernel with stream parameters, the deadlock report, and calls of
// a NAVION_NO_INLINE function (a sub-module with start/done). Each
// kernel's C simulation is checked against a plain host computation, and
// the RTL against the C simulation, bit for bit.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "df_buffer_rtl.h"
#include "df_chain_rtl.h"
#include "df_deadlock_rtl.h"
#include "df_fork_join_rtl.h"
#include "df_nested_rtl.h"
#include "df_pair_rtl.h"
#include "df_stream_sum_rtl.h"
#include "df_sub_arrays_rtl.h"
#include "df_sub_calls_rtl.h"
#include "df_sub_lanes_rtl.h"
#include "file_bits.h"

namespace {

template <class T>
std::vector<T> randomVector(unsigned seed, int lo, int hi) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(lo, hi);
  std::vector<T> v(kDfN);
  for (T& x : v) x = T(d(rng));
  return v;
}

TEST(CosimDataflow, PairRunsConcurrentlyThroughADepthOneFifo) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const std::vector<int32_t> in = randomVector<int32_t>(seed, -100000, 100000);
    std::vector<int32_t> ref(kDfN), csim(kDfN), rtl(kDfN, 0x5a5a5a5a);
    for (int i = 0; i < kDfN; ++i) ref[size_t(i)] = (in[size_t(i)] - 7) * 5;
    df_pair(in.data(), csim.data());
    ASSERT_EQ(csim, ref) << "C simulation against the host, seed " << seed;
    rtl::df_pair(in.data(), rtl.data());
    ASSERT_EQ(rtl, csim) << "seed " << seed;
  }
  // Run one after the other, 48 words could not pass a FIFO of one word:
  // the processes overlap, so the region takes about as long as one of them.
  const uint64_t cycles = rtl::df_pair_cycles();
  std::printf("df_pair: %llu cycles for %d words\n", static_cast<unsigned long long>(cycles), kDfN);
  EXPECT_LT(cycles, uint64_t(8 * kDfN)) << "cycles " << cycles;
}

TEST(CosimDataflow, ChainWithASlowStage) {
  for (uint32_t gain : {1u, 77u, 65535u}) {
    const std::vector<uint8_t> in = randomVector<uint8_t>(gain, 0, 255);
    std::vector<uint32_t> ref(kDfN), csim(kDfN), rtl(kDfN);
    for (int i = 0; i < kDfN; ++i) {
      const uint32_t v = uint16_t(in[size_t(i)] * 3 + 1);
      ref[size_t(i)] = ((v * gain) / (v % 7 + 1)) ^ uint32_t(i);
    }
    df_chain(in.data(), csim.data(), gain);
    ASSERT_EQ(csim, ref) << "C simulation against the host, gain " << gain;
    rtl::df_chain(in.data(), rtl.data(), gain);
    ASSERT_EQ(rtl, csim) << "gain " << gain;
  }
  std::printf("df_chain: %llu cycles\n", static_cast<unsigned long long>(rtl::df_chain_cycles()));
}

TEST(CosimDataflow, ForkJoinWithTwoInstancesOfOneProcess) {
  for (unsigned seed = 5; seed <= 7; ++seed) {
    const std::vector<int16_t> in = randomVector<int16_t>(seed, -32768, 32767);
    std::vector<int32_t> ref(kDfN), csim(kDfN), rtl(kDfN);
    for (int i = 0; i < kDfN; ++i) {
      const int32_t v = in[size_t(i)], k = i % 2 ? -5 : 3;
      ref[size_t(i)] = v * v - k * v;
    }
    df_fork_join(in.data(), csim.data());
    ASSERT_EQ(csim, ref) << "C simulation against the host, seed " << seed;
    rtl::df_fork_join(in.data(), rtl.data());
    ASSERT_EQ(rtl, csim) << "seed " << seed;
  }
}

TEST(CosimDataflow, ArrayHandedFromOneProcessToTheNext) {
  const std::vector<uint16_t> in = randomVector<uint16_t>(9, 0, 65535);
  std::vector<uint32_t> ref(kDfN), csim(kDfN), rtl(kDfN);
  std::vector<uint32_t> prefix(kDfN);
  uint32_t acc = 0;
  for (int i = 0; i < kDfN; ++i) prefix[size_t(i)] = acc += in[size_t(i)];
  for (int i = 0; i < kDfN; ++i) ref[size_t(i)] = prefix[size_t(kDfN - 1 - i)] * 3u;
  df_buffer(in.data(), csim.data());
  ASSERT_EQ(csim, ref);
  rtl::df_buffer(in.data(), rtl.data());
  ASSERT_EQ(rtl, csim);
}

TEST(CosimDataflow, RegionInsideARegion) {
  const std::vector<int32_t> in = randomVector<int32_t>(10, -1000000, 1000000);
  std::vector<int32_t> ref(kDfN), csim(kDfN), rtl(kDfN);
  for (int i = 0; i < kDfN; ++i) ref[size_t(i)] = -((in[size_t(i)] + i) * 2);
  df_nested(in.data(), csim.data());
  ASSERT_EQ(csim, ref);
  rtl::df_nested(in.data(), rtl.data());
  ASSERT_EQ(rtl, csim);
}

TEST(CosimDataflow, StreamParameters) {
  for (int n : {0, 1, 5, 40}) {
    navion::stream<uint16_t, 4> in_c("in"), in_r("in");
    navion::stream<uint32_t, 4> out_c("out"), out_r("out");
    std::mt19937 rng(unsigned(n) + 3);
    for (int i = 0; i < n; ++i) {
      const uint16_t v = uint16_t(rng());
      in_c.write(v);
      in_r.write(v);
    }
    df_stream_sum(in_c, out_c, n);
    rtl::df_stream_sum(in_r, out_r, n);
    ASSERT_TRUE(in_r.empty()) << "the RTL left " << in_r.size() << " input words, n " << n;
    ASSERT_EQ(out_r.size(), out_c.size()) << "n " << n;
    while (!out_c.empty()) ASSERT_EQ(out_r.read(), out_c.read()) << "n " << n;
  }
}

TEST(CosimDataflow, ReadPastTheEndOfAStreamParameterIsReported) {
  navion::stream<uint16_t, 4> in_c("in"), in_r("in");
  navion::stream<uint32_t, 4> out_c("out"), out_r("out");
  for (int i = 0; i < 3; ++i) {
    in_c.write(uint16_t(i));
    in_r.write(uint16_t(i));
  }
  EXPECT_THROW(df_stream_sum(in_c, out_c, 5), navion::stream_error);
  try {
    rtl::df_stream_sum(in_r, out_r, 5);
    FAIL() << "the RTL returned although it reads 5 words of 3";
  } catch (const navion::rtl::deadlock_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("waits to read stream 'in' at"), std::string::npos) << m;
    EXPECT_NE(m.find("df_stream_sum.cpp:6"), std::string::npos) << m;
    EXPECT_NE(m.find("read past its end"), std::string::npos) << m;
  }
  EXPECT_EQ(out_r.size(), 3u);
  // The model was reset: the next call works.
  navion::stream<uint16_t, 4> in2("in");
  navion::stream<uint32_t, 4> out2("out");
  in2.write(7);
  rtl::df_stream_sum(in2, out2, 1);
  ASSERT_EQ(out2.size(), 1u);
  EXPECT_EQ(out2.read(), 7u);
}

TEST(CosimDataflow, DeadlockIsReportedWithTheWaitingProcessesAndStreams) {
  const std::vector<int16_t> in = randomVector<int16_t>(12, -500, 500);
  std::vector<int32_t> ref(kDfN), csim(kDfN), rtl(kDfN);
  const size_t half = size_t(kDfN) / 2;
  for (size_t i = 0; i < half; ++i) {
    ref[i] = in[2 * i];
    ref[half + i] = in[2 * i + 1];
  }
  df_deadlock(in.data(), csim.data());  // sequential: fine
  ASSERT_EQ(csim, ref);
  for (int call = 0; call < 2; ++call) {
    try {
      rtl::df_deadlock(in.data(), rtl.data());
      FAIL() << "the RTL returned although its FIFOs cannot hold what join reads out of order";
    } catch (const navion::rtl::deadlock_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("process 'dl_split' waits to write stream 'hi'"), std::string::npos) << m;
      EXPECT_NE(m.find("process 'dl_join' waits to read stream 'lo'"), std::string::npos) << m;
      EXPECT_NE(m.find("df_deadlock.cpp:8"), std::string::npos) << m;
      EXPECT_NE(m.find("df_deadlock.cpp:15"), std::string::npos) << m;
    }
  }
}

uint32_t hostGcd(uint32_t a, uint32_t b) {
  while (b != 0) {
    const uint32_t t = a % b;
    a = b;
    b = t;
  }
  return a;
}

TEST(CosimDataflow, SubmoduleCallsWithStartAndDone) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<uint32_t> a(16), b(16), csim(16), rtl(16);
    for (int i = 0; i < 16; ++i) {
      a[size_t(i)] = rng() % 100000;
      b[size_t(i)] = trial == 0 && i < 3 ? 0u : rng() % 5000;
    }
    uint32_t ref = 0;
    for (int i = 0; i < 16; ++i) {
      const uint32_t g = hostGcd(a[size_t(i)], b[size_t(i)]);
      ref += hostGcd(g + 1u, a[size_t(i)] | 1u);
    }
    const uint32_t c = df_sub_calls(a.data(), b.data(), csim.data());
    ASSERT_EQ(c, ref) << "C simulation against the host, trial " << trial;
    for (int i = 0; i < 16; ++i)
      ASSERT_EQ(csim[size_t(i)], hostGcd(a[size_t(i)], b[size_t(i)])) << i;
    ASSERT_EQ(rtl::df_sub_calls(a.data(), b.data(), rtl.data()), c) << "trial " << trial;
    ASSERT_EQ(rtl, csim) << "trial " << trial;
  }
}

uint32_t hostFnv(const std::vector<int32_t>& v) {
  uint32_t h = 2166136261u;
  for (int32_t x : v) h = (h ^ uint32_t(x)) * 16777619u;
  return h;
}

TEST(CosimDataflow, SubmoduleCallsOnTheCallersArrays) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<int32_t> in(32), csim(32), rtl(32, 0x11111111), tmp(32), ref(32);
    for (int32_t& x : in) x = int32_t(rng() % 2000001) - 1000000;
    int32_t acc = 0;
    for (int i = 0; i < 32; ++i) tmp[size_t(i)] = (acc += in[size_t(i)] * 3) - i;
    acc = 0;
    for (int i = 0; i < 32; ++i) ref[size_t(i)] = acc += -tmp[size_t(i)];
    const uint32_t expect = hostFnv(ref) ^ hostFnv(tmp);
    ASSERT_EQ(df_sub_arrays(in.data(), csim.data()), expect) << "C simulation, trial " << trial;
    ASSERT_EQ(csim, ref);
    ASSERT_EQ(rtl::df_sub_arrays(in.data(), rtl.data()), expect) << "trial " << trial;
    ASSERT_EQ(rtl, csim) << "trial " << trial;
  }
}

// Instances of `module` in a generated Verilog text.
int instancesOf(const std::string& verilog, const std::string& module) {
  int n = 0;
  for (size_t at = verilog.find("\n  " + module + " u_"); at != std::string::npos;
       at = verilog.find("\n  " + module + " u_", at + 1))
    ++n;
  return n;
}

TEST(CosimDataflow, OneInstancePerCalledFunction) {
  // gcd_u32 is called from two sites, sa_prefix and sa_check from two each
  // (on different banks): one instance each, shared by its calls.
  const std::string calls = rtlgen_test::text(DF_SUB_CALLS_V);
  EXPECT_EQ(instancesOf(calls, "df_sub_calls_gcd_u32"), 1) << DF_SUB_CALLS_V;
  const std::string arrays = rtlgen_test::text(DF_SUB_ARRAYS_V);
  EXPECT_EQ(instancesOf(arrays, "df_sub_arrays_sa_prefix"), 1) << DF_SUB_ARRAYS_V;
  EXPECT_EQ(instancesOf(arrays, "df_sub_arrays_sa_check"), 1) << DF_SUB_ARRAYS_V;
}

TEST(CosimDataflow, SubmoduleWritesTheCallersArrayThroughByteLanes) {
  std::mt19937 rng(47);
  const auto blend = [](int32_t d, int32_t x) { return (d + x) >> 1; };  // 20-bit values: no wrap
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<int16_t> in(16);
    for (int16_t& x : in) x = int16_t(rng());
    std::vector<int32_t> ref(16), csim(16), rtl(16, 0x5a5a5a5a);
    int32_t sum = 0;
    for (int i = 0; i < 16; ++i) {
      const int32_t x = in[size_t(i)];
      ref[size_t(i)] = blend(blend(i * 1000 - 7000, x) + 3, x);
      sum += ref[size_t(i)];
    }
    ASSERT_EQ(df_sub_lanes(in.data(), csim.data()), sum) << "C simulation, trial " << trial;
    ASSERT_EQ(csim, ref);
    ASSERT_EQ(rtl::df_sub_lanes(in.data(), rtl.data()), sum) << "trial " << trial;
    ASSERT_EQ(rtl, csim) << "trial " << trial;
  }
}

}  // namespace
