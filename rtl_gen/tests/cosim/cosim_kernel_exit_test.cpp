// Co-simulation of kernels that end on exit(status), _Exit, quick_exit or
// abort() (issue 23, item 8): the native build and rtl:: both throw
// navion::kernel_exit with the same status and kind, after the same writes;
// calls that return give the same value. Everything compared bit-exactly.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "exit_scan_rtl.h"
#include "exit_search_rtl.h"
#include "navion/kernel_exit.h"

namespace {

// How one call ended: its return value or the exit's (status, aborted).
struct Ending {
  std::optional<int64_t> value;
  int status = 0;
  bool aborted = false;
  bool operator==(const Ending& o) const {
    return value == o.value && status == o.status && aborted == o.aborted;
  }
};

std::string describe(const Ending& e) {
  if (e.value) return "returned " + std::to_string(*e.value);
  return e.aborted ? std::string("abort()") : "exit(" + std::to_string(e.status) + ")";
}

template <class F>
Ending run(F&& call) {
  Ending e;
  try {
    e.value = int64_t(call());
  } catch (const navion::kernel_exit& x) {
    e.status = x.status();
    e.aborted = x.aborted();
  }
  return e;
}

TEST(CosimKernelExit, ScanEndsOnExitAbortAndExitUnderscore) {
  std::mt19937 rng(2323);
  int exits = 0, aborts = 0, returns = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint32_t> in(32);
    for (uint32_t& w : in) w = rng() & 0x0fffffffu;
    const uint32_t n = rng() % 33;
    if (trial % 4 != 0 && n > 0) {
      const uint32_t at = rng() % n;
      switch (trial % 4) {
        case 1:
          in[at] = 0xdeadu;
          break;
        case 2:
          in[at] = 0xf0000000u | (rng() & 0xffu);
          break;
        default:
          in[at] = 0xe0000000u | (rng() & 0xfffffffu);
          break;
      }
    }
    std::vector<uint32_t> want(32, 0xa5a5a5a5u), got(32, 0xa5a5a5a5u);
    const Ending w = run([&] { return exit_scan(in.data(), want.data(), n); });
    const Ending g = run([&] { return rtl::exit_scan(in.data(), got.data(), n); });
    ASSERT_TRUE(g == w) << "trial " << trial << ": native " << describe(w) << ", RTL "
                        << describe(g);
    ASSERT_EQ(got, want) << "trial " << trial << " (writes before the end)";
    if (w.value)
      ++returns;
    else if (w.aborted)
      ++aborts;
    else
      ++exits;
  }
  // Every ending taken, the statuses of exit and _Exit included.
  EXPECT_GT(returns, 50);
  EXPECT_GT(aborts, 20);
  EXPECT_GT(exits, 80);
}

TEST(CosimKernelExit, ScanStatusesAtTheirExtremes) {
  // exit's status from (w & 0xff) - 100: -100 ... 155; _Exit's up to 2^28 - 1.
  for (uint32_t w : {0xf0000000u, 0xf0000064u, 0xf00000ffu, 0xe0000000u, 0xefffffffu}) {
    const uint32_t in[32] = {5, 7, w};
    uint32_t want[32] = {}, got[32] = {};
    const Ending e = run([&] { return exit_scan(in, want, 3); });
    const Ending g = run([&] { return rtl::exit_scan(in, got, 3); });
    ASSERT_FALSE(e.value.has_value()) << std::hex << w;
    const int status = (w >> 28) == 0xfu ? int(w & 0xffu) - 100 : int(w & 0xfffffffu);
    EXPECT_EQ(e.status, status) << std::hex << w;
    EXPECT_TRUE(g == e) << std::hex << w << ": native " << describe(e) << ", RTL " << describe(g);
    EXPECT_EQ(got[1], 12u);
    EXPECT_EQ(std::vector<uint32_t>(got, got + 32), std::vector<uint32_t>(want, want + 32));
  }
}

TEST(CosimKernelExit, SearchExitsFromAHelperAndAfterAPipelinedLoop) {
  std::mt19937 rng(2324);
  int byStatus[4] = {};  // returned, exit(3), exit(n), quick_exit(9)
  for (int trial = 0; trial < 200; ++trial) {
    const int n = int(rng() % 41);
    std::vector<int32_t> a(40);
    for (int32_t& v : a) v = int32_t(rng() % 2000) - 1000;
    int32_t threshold = int32_t(rng() % 1200) - 100;
    if (trial % 5 == 0 && n > 0) {
      threshold = 500;
      a[size_t(rng() % unsigned(n))] = 0x7fff;
    }
    std::vector<int32_t> want(41, -7), got(41, -7);
    const Ending w = run([&] { return exit_search(a.data(), n, threshold, want.data()); });
    const Ending g = run([&] { return rtl::exit_search(a.data(), n, threshold, got.data()); });
    ASSERT_TRUE(g == w) << "trial " << trial << " n " << n << " threshold " << threshold
                        << ": native " << describe(w) << ", RTL " << describe(g);
    ASSERT_EQ(got, want) << "trial " << trial;
    if (w.value)
      ++byStatus[0];
    else if (w.status == 3 && threshold < 0)
      ++byStatus[1];
    else if (w.status == 9)
      ++byStatus[3];
    else
      ++byStatus[2];
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(byStatus[k], 5) << "ending " << k << " never taken";
}

TEST(CosimKernelExit, CallsAfterAnExitStartClean) {
  // A returning call after an exiting one: exit_kind is cleared at start.
  const uint32_t bad[32] = {1, 0xdeadu};
  const uint32_t good[32] = {1, 2, 3};
  uint32_t out[32] = {};
  EXPECT_THROW(rtl::exit_scan(bad, out, 2), navion::kernel_exit);
  EXPECT_EQ(rtl::exit_scan(good, out, 3), 6);
  EXPECT_EQ(exit_scan(good, out, 3), 6);
}

}  // namespace
