// The configuration port's C simulation (navion_chip_config_top) against a
// reference model written from the register map's rules (values compared
// as doubles of the table, not through the kernel's order keys): reset
// values, writes at every register's bounds, rejected writes (one step
// beyond the range, NaN, unknown addresses, read-only registers) that keep
// every register as it was, the sticky error registers, W1C, the soft
// reset, and a random sequence of accesses where every response, read word
// and finally the whole register file must equal the model's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "navion/chip/chip_tops.h"

using namespace navion::chip;

namespace {

float bits_f32(std::uint32_t w) {
  float f;
  std::memcpy(&f, &w, sizeof f);
  return f;
}
std::uint32_t f32_bits(float f) {
  std::uint32_t w;
  std::memcpy(&w, &f, sizeof w);
  return w;
}

// Whether word w of register r is a value in [min, max], by value.
bool model_in_range(const reg_info& r, std::uint32_t w) {
  switch (r.kind) {
    case reg_kind::kF32: {
      const float f = bits_f32(w);
      if (f == 0.0f && std::signbit(f)) return false;  // -0.0: the port takes +0.0 only
      return f >= static_cast<float>(r.min) && f <= static_cast<float>(r.max);
    }
    case reg_kind::kSINT:
    case reg_kind::kSFIX: {
      const double v = std::ldexp(static_cast<double>(static_cast<std::int32_t>(w)), -frac_bits(r));
      return v >= r.min && v <= r.max;
    }
    default: {
      const double v = std::ldexp(static_cast<double>(w), -frac_bits(r));
      return v >= r.min && v <= r.max;
    }
  }
}

// The register file as the map's rules say it behaves.
struct Model {
  std::vector<std::uint32_t> regs;
  Model() { reset(); }
  void reset() {
    regs.assign(kRegCount, 0);
    for (int i = 0; i < kRegCount; ++i) {
      const reg_info& r = kRegs[i];
      regs[i] = i == reg::REGMAP_HASH ? kRegmapHash : encode_word(r, r.reset);
    }
  }
  int index(std::uint32_t a) const {
    for (int i = 0; i < kRegCount; ++i)
      if (kRegs[i].addr == a) return i;
    return -1;
  }
  void error(int response, std::uint32_t a, std::uint32_t d) {
    if (regs[reg::ERR_STATUS] == 0) {
      regs[reg::ERR_ADDR] = a;
      regs[reg::ERR_DATA] = d;
    }
    regs[reg::ERR_STATUS] |= 1u << (response - 1);
    if (regs[reg::ERR_COUNT] < 0xFFFF) ++regs[reg::ERR_COUNT];
  }
  int access(int write, std::uint32_t a, std::uint32_t d, std::uint32_t* rdata) {
    const int i = index(a);
    if (i < 0) {
      error(write ? kCfgUnknownWrite : kCfgUnknownRead, a, write ? d : 0);
      *rdata = 0;
      return write ? kCfgUnknownWrite : kCfgUnknownRead;
    }
    const reg_info& r = kRegs[i];
    int response = kCfgOk;
    if (write) {
      if (r.access == reg_access::kRO) {
        response = kCfgReadOnly;
      } else if (!model_in_range(r, d)) {
        response = kCfgOutOfRange;
      } else if (r.access == reg_access::kW1C) {
        regs[i] &= ~d;
      } else if (r.access == reg_access::kWO) {
        if (d != 0) reset();
      } else {
        regs[i] = d;
      }
      if (response != kCfgOk) error(response, a, d);
    }
    *rdata = r.access == reg_access::kWO ? 0 : regs[i];
    return response;
  }
};

std::uint32_t rd(std::uint32_t a) {
  std::uint32_t v = 0;
  navion_chip_config_top(0, a, 0, &v);
  return v;
}
int wr(std::uint32_t a, std::uint32_t d) {
  std::uint32_t v = 0;
  return navion_chip_config_top(1, a, d, &v);
}
void soft_reset() { ASSERT_EQ(wr(addr::SOFT_RESET, 1), kCfgOk); }

// Every register read through the port.
std::vector<std::uint32_t> read_all() {
  std::vector<std::uint32_t> v(kRegCount);
  for (int i = 0; i < kRegCount; ++i) v[i] = rd(kRegs[i].addr);
  return v;
}

TEST(ChipConfigCsim, ResetValuesRead) {
  soft_reset();
  for (int i = 0; i < kRegCount; ++i) {
    const std::uint32_t expect = kRegs[i].access == reg_access::kWO ? 0u : kRegReset[i];
    EXPECT_EQ(rd(kRegs[i].addr), expect) << kRegs[i].name;
  }
  EXPECT_EQ(rd(addr::CHIP_ID), 0x4E415649u);
  EXPECT_EQ(rd(addr::REGMAP_HASH), kRegmapHash);
  EXPECT_EQ(rd(addr::ERR_STATUS), 0u);
}

TEST(ChipConfigCsim, WritesAtTheBoundsLand) {
  soft_reset();
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    if (r.access != reg_access::kRW) continue;
    for (const double v : {r.min, r.max, r.reset}) {
      const std::uint32_t w = encode_word(r, v);
      std::uint32_t back = 0;
      EXPECT_EQ(navion_chip_config_top(1, r.addr, w, &back), kCfgOk) << r.name << " " << v;
      EXPECT_EQ(back, w) << r.name;
      EXPECT_EQ(rd(r.addr), w) << r.name;
    }
  }
  EXPECT_EQ(rd(addr::ERR_STATUS), 0u);
  EXPECT_EQ(rd(addr::ERR_COUNT), 0u);
}

// Words just outside each RW register's range: rejected, every register
// unchanged, the first one in ERR_ADDR / ERR_DATA, all counted.
TEST(ChipConfigCsim, OutOfRangeWritesKeepTheOldValue) {
  soft_reset();
  const std::vector<std::uint32_t> before = read_all();
  struct Bad {
    std::uint32_t a, d;
  };
  std::vector<Bad> bad;
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    if (r.access != reg_access::kRW) continue;
    if (r.kind == reg_kind::kF32) {
      const float inf = std::numeric_limits<float>::infinity();
      bad.push_back({r.addr, f32_bits(std::nextafter(static_cast<float>(r.max), inf))});
      bad.push_back({r.addr, f32_bits(std::nextafter(static_cast<float>(r.min), -inf))});
      bad.push_back({r.addr, f32_bits(std::nanf(""))});
    } else {
      const std::uint32_t lo = encode_word(r, r.min), hi = encode_word(r, r.max);
      if (hi != 0xFFFFFFFFu) bad.push_back({r.addr, hi + 1});
      if (lo != 0) bad.push_back({r.addr, lo - 1});
    }
  }
  ASSERT_GT(bad.size(), 200u);
  for (const Bad& b : bad) {
    std::uint32_t back = 0;
    EXPECT_EQ(navion_chip_config_top(1, b.a, b.d, &back), kCfgOutOfRange)
        << kRegs[index_of_address(b.a)].name << " word 0x" << std::hex << b.d;
    EXPECT_EQ(back, before[index_of_address(b.a)]);
  }
  std::vector<std::uint32_t> after = read_all();
  EXPECT_EQ(after[reg::ERR_STATUS], 1u << (kCfgOutOfRange - 1));
  EXPECT_EQ(after[reg::ERR_ADDR], bad.front().a);
  EXPECT_EQ(after[reg::ERR_DATA], bad.front().d);
  EXPECT_EQ(after[reg::ERR_COUNT], bad.size());
  for (int i = 0; i < kRegCount; ++i) {
    if (i == reg::ERR_STATUS || i == reg::ERR_ADDR || i == reg::ERR_DATA || i == reg::ERR_COUNT)
      continue;
    EXPECT_EQ(after[i], before[i]) << kRegs[i].name;
  }
}

TEST(ChipConfigCsim, UnknownAddressesAndReadOnlyRejected) {
  soft_reset();
  const std::vector<std::uint32_t> before = read_all();
  std::uint32_t back = 7;
  EXPECT_EQ(navion_chip_config_top(1, 0x007, 1, &back), kCfgUnknownWrite);  // hole in CTRL
  EXPECT_EQ(back, 0u);
  EXPECT_EQ(wr(0x1FF, 5), kCfgUnknownWrite);
  EXPECT_EQ(wr(kAddrWords, 5), kCfgUnknownWrite);
  EXPECT_EQ(wr(0xFFFFFFFFu, 5), kCfgUnknownWrite);
  EXPECT_EQ(navion_chip_config_top(0, 0x0FF, 0, &back), kCfgUnknownRead);
  EXPECT_EQ(wr(addr::CHIP_ID, 0), kCfgReadOnly);
  EXPECT_EQ(wr(addr::ERR_COUNT, 0), kCfgReadOnly);
  const std::vector<std::uint32_t> after = read_all();
  EXPECT_EQ(after[reg::ERR_STATUS], 0xDu);  // unknown write, read-only, unknown read
  EXPECT_EQ(after[reg::ERR_ADDR], 0x007u);
  EXPECT_EQ(after[reg::ERR_DATA], 1u);
  EXPECT_EQ(after[reg::ERR_COUNT], 7u);
  EXPECT_EQ(after[reg::CHIP_ID], before[reg::CHIP_ID]);
  for (int i = reg::ERR_COUNT + 1; i < kRegCount; ++i)
    EXPECT_EQ(after[i], before[i]) << kRegs[i].name;
}

TEST(ChipConfigCsim, StickyErrorsClearByWritingOnes) {
  soft_reset();
  EXPECT_EQ(wr(0x00F, 1), kCfgUnknownWrite);
  EXPECT_EQ(wr(addr::FT_LEVELS, 4), kCfgOutOfRange);
  EXPECT_EQ(rd(addr::ERR_STATUS), 0x3u);
  EXPECT_EQ(rd(addr::ERR_ADDR), 0x00Fu);  // the first error stays
  EXPECT_EQ(wr(addr::ERR_STATUS, 0x1), kCfgOk);
  EXPECT_EQ(rd(addr::ERR_STATUS), 0x2u);
  EXPECT_EQ(wr(addr::ERR_STATUS, 0x10), kCfgOutOfRange);  // 4 bits
  EXPECT_EQ(wr(addr::ERR_STATUS, 0xF), kCfgOk);
  EXPECT_EQ(rd(addr::ERR_STATUS), 0u);
  EXPECT_EQ(wr(addr::FT_LEVELS, 0), kCfgOutOfRange);  // a new first error
  EXPECT_EQ(rd(addr::ERR_ADDR), addr::FT_LEVELS);
  EXPECT_EQ(rd(addr::ERR_DATA), 0u);
  EXPECT_EQ(rd(addr::FT_LEVELS), 3u);
}

TEST(ChipConfigCsim, SoftResetRestoresEverything) {
  soft_reset();
  EXPECT_EQ(wr(addr::BE_HORIZON, 10), kCfgOk);
  EXPECT_EQ(wr(addr::SOFT_RESET, 2), kCfgOutOfRange);  // one bit
  EXPECT_EQ(rd(addr::BE_HORIZON), 10u);
  EXPECT_EQ(wr(addr::SOFT_RESET, 0), kCfgOk);  // 0: nothing
  EXPECT_EQ(rd(addr::BE_HORIZON), 10u);
  EXPECT_EQ(rd(addr::SOFT_RESET), 0u);
  soft_reset();
  EXPECT_EQ(rd(addr::BE_HORIZON), 20u);
  EXPECT_EQ(rd(addr::ERR_STATUS), 0u);
  EXPECT_EQ(rd(addr::ERR_COUNT), 0u);
}

TEST(ChipConfigCsim, ErrorCountSaturates) {
  soft_reset();
  for (int k = 0; k < 0x10005; ++k) wr(0x1FE, 0);
  EXPECT_EQ(rd(addr::ERR_COUNT), 0xFFFFu);
}

// A random sequence: any address near the map, words at and around the
// bounds, reset words, random bits and floats, reads, W1C and soft resets.
TEST(ChipConfigCsim, RandomSequenceMatchesTheModel) {
  soft_reset();
  Model m;
  std::mt19937 rng(2024);
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  int rejected = 0;
  for (int k = 0; k < 20000; ++k) {
    std::uint32_t a = kRegs[pick(kRegCount)].addr;
    if (pick(8) == 0) a = static_cast<std::uint32_t>(pick(kAddrWords + 16));
    const int i = m.index(a);
    std::uint32_t d = rng();
    if (i >= 0) {
      const reg_info& r = kRegs[i];
      switch (pick(6)) {
        case 0:
          d = encode_word(r, r.min) + static_cast<std::uint32_t>(pick(3)) - 1;
          break;
        case 1:
          d = encode_word(r, r.max) + static_cast<std::uint32_t>(pick(3)) - 1;
          break;
        case 2:
          d = encode_word(r, r.reset);
          break;
        case 3:
          d = f32_bits(std::ldexp(static_cast<float>(pick(2000) - 1000), pick(40) - 20));
          break;
        default:
          break;
      }
    }
    if (a == addr::SOFT_RESET && pick(4) != 0) d = 0;  // soft resets now and then
    const int write = pick(3) != 0 ? 1 : 0;
    std::uint32_t got = 0, want = 0;
    const int rg = navion_chip_config_top(write, a, d, &got);
    const int rw = m.access(write, a, d, &want);
    ASSERT_EQ(rg, rw) << "access " << k << ": " << (write ? "write" : "read") << " 0x" << std::hex
                      << a << " data 0x" << d;
    ASSERT_EQ(got, want) << "access " << k;
    rejected += rw != kCfgOk;
  }
  EXPECT_GT(rejected, 2000);
  for (int i = 0; i < kRegCount; ++i) {
    std::uint32_t want = 0;
    m.access(0, kRegs[i].addr, 0, &want);
    EXPECT_EQ(rd(kRegs[i].addr), want) << kRegs[i].name;
  }
}

}  // namespace
