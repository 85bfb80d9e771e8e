// The configuration port's RTL (rtl_gen's Verilog of navion_chip_config_top,
// Verilated) against the same top compiled natively, over one sequence of
// accesses: every RW register written at its bounds, then a random run of
// writes and reads with unknown addresses, out-of-range words (one step
// beyond the bounds, NaN, random bits), writes to read-only registers, W1C
// of the error bits and soft resets. Every response and read word must be
// equal, then every word address is read on both sides. Clock cycles per
// access are printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "chip_config_rtl.h"
#include "navion/chip/chip_tops.h"

using namespace navion::chip;

namespace {

std::uint32_t f32_bits(float f) {
  std::uint32_t w;
  std::memcpy(&w, &f, sizeof w);
  return w;
}

struct Access {
  int write;
  std::uint32_t addr, data;
};

struct Tally {
  int accesses = 0, rejected = 0, mismatches = 0, resets = 0;
  std::uint64_t cycles = 0, reset_cycles = 0;
};

void run_both(const Access& x, Tally& t) {
  std::uint32_t c = 0xA5A5A5A5u, r = 0x5A5A5A5Au;
  const int rc = navion_chip_config_top(x.write, x.addr, x.data, &c);
  const int rr = rtl::navion_chip_config_top(x.write, x.addr, x.data, &r);
  const std::uint64_t cyc = rtl::navion_chip_config_top_cycles();
  if (x.write != 0 && x.addr == addr::SOFT_RESET && x.data == 1) {
    t.reset_cycles = cyc;
    ++t.resets;
  } else {
    t.cycles += cyc;
  }
  ++t.accesses;
  t.rejected += rc != kCfgOk;
  if (rc != rr || c != r) {
    if (++t.mismatches <= 8)
      std::printf(
          "  access %d: %s 0x%03X data 0x%08X: csim response %d word 0x%08X, rtl %d 0x%08X\n",
          t.accesses, x.write ? "write" : "read", static_cast<unsigned>(x.addr),
          static_cast<unsigned>(x.data), rc, static_cast<unsigned>(c), rr,
          static_cast<unsigned>(r));
  }
}

std::vector<Access> sequence() {
  std::vector<Access> s;
  s.push_back({1, addr::SOFT_RESET, 1});
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    if (r.access != reg_access::kRW) continue;
    s.push_back({1, r.addr, encode_word(r, r.max)});
    s.push_back({1, r.addr,
                 r.kind == reg_kind::kF32
                     ? f32_bits(std::nextafter(static_cast<float>(r.max), HUGE_VALF))
                     : encode_word(r, r.max) + 1});
    s.push_back({0, r.addr, 0});
    s.push_back({1, r.addr, encode_word(r, r.min)});
  }
  std::mt19937 rng(99);
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  for (int k = 0; k < 3000; ++k) {
    Access x{pick(3) != 0 ? 1 : 0, kRegs[pick(kRegCount)].addr, static_cast<std::uint32_t>(rng())};
    if (pick(6) == 0) x.addr = static_cast<std::uint32_t>(pick(kAddrWords + 8));
    const int i = index_of_address(x.addr);
    if (i >= 0 && pick(2) == 0) {
      const reg_info& r = kRegs[i];
      const int m = pick(4);
      if (m == 0) x.data = encode_word(r, r.min) - static_cast<std::uint32_t>(pick(2));
      if (m == 1) x.data = encode_word(r, r.max) + static_cast<std::uint32_t>(pick(2));
      if (m == 2) x.data = encode_word(r, r.reset);
      if (m == 3) x.data = f32_bits(std::nanf(""));
    }
    if (x.addr == addr::SOFT_RESET && pick(8) != 0) x.data = 0;
    s.push_back(x);
  }
  s.push_back({1, addr::ERR_STATUS, 0x5});
  s.push_back({1, addr::CHIP_ID, 0});
  return s;
}

TEST(CosimChipConfig, SequenceBitExact) {
  Tally t;
  for (const Access& x : sequence()) run_both(x, t);
  for (std::uint32_t a = 0; a < kAddrWords + 4; ++a) run_both({0, a, 0}, t);
  run_both({0, 0xFFFFFFFFu, 0}, t);
  EXPECT_EQ(t.mismatches, 0) << t.mismatches << " of " << t.accesses
                             << " accesses differ in response or word";
  EXPECT_GT(t.rejected, 1000);
  std::printf(
      "%d accesses (%d rejected, %d soft resets): %.1f cycles per access; soft reset %llu "
      "cycles\n",
      t.accesses, t.rejected, t.resets, static_cast<double>(t.cycles) / (t.accesses - t.resets),
      static_cast<unsigned long long>(t.reset_cycles));
}

}  // namespace
