// The register map's constants (chip_regmap.h from chip_registers.def):
// addresses and the decoder, reset words against the table's reset values
// (within half a quantization step), the order keys against the order of
// the values, the range check at and beyond every register's bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "navion/chip/chip_regmap.h"

using namespace navion::chip;

namespace {

std::uint32_t f32_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

TEST(ChipRegmap, AddressesAndDecoder) {
  EXPECT_EQ(addr::CHIP_ID, 0x000u);
  EXPECT_EQ(addr::FT_LEVELS, 0x010u);
  EXPECT_EQ(addr::BE_HORIZON, 0x080u);
  EXPECT_EQ(kRegs[reg::FT_LEVELS].addr, addr::FT_LEVELS);
  std::set<std::uint32_t> seen;
  for (int i = 0; i < kRegCount; ++i) {
    EXPECT_TRUE(seen.insert(kRegs[i].addr).second) << kRegs[i].name;
    EXPECT_EQ(index_of_address(kRegs[i].addr), i) << kRegs[i].name;
  }
  int holes = 0;
  for (std::uint32_t a = 0; a < kAddrWords; ++a)
    if (seen.count(a) == 0) {
      EXPECT_EQ(index_of_address(a), -1) << a;
      ++holes;
    }
  EXPECT_EQ(holes, static_cast<int>(kAddrWords) - kRegCount);
  EXPECT_EQ(index_of_address(kAddrWords), -1);
  EXPECT_EQ(index_of_address(0xFFFFFFFFu), -1);
}

TEST(ChipRegmap, CountsAndBits) {
  int bits = 0;
  for (const reg_info& r : kRegs) bits += r.width;
  EXPECT_EQ(kRegBits, bits);
  std::printf("register map: %d registers, %d register bits, hash 0x%08X\n", kRegCount, kRegBits,
              kRegmapHash);
}

// Every reset word stands for the table's reset value to within half a step
// (integers exactly), and lies in the register's range.
TEST(ChipRegmap, ResetWordsDecodeToTheResetValues) {
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    if (i == reg::REGMAP_HASH) continue;
    const double v = decode_word(r, kRegReset[i]);
    EXPECT_LE(std::fabs(v - r.reset), 0.5 * quantization_step(r, r.reset))
        << r.name << ": reset " << r.reset << " reads back " << v;
    EXPECT_TRUE(in_range(i, kRegReset[i])) << r.name;
  }
  EXPECT_EQ(kRegReset[reg::CHIP_ID], 0x4E415649u);
  EXPECT_EQ(kRegReset[reg::REGMAP_HASH], kRegmapHash);
  EXPECT_EQ(kRegReset[reg::FT_EPSILON], 410u);  // 0.1 * 2^12 = 409.6
  EXPECT_EQ(kRegReset[reg::IMU_GRAVITY], f32_bits(9.81f));
}

TEST(ChipRegmap, OrderKeysOrderAsTheValues) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1e6f, 1e6f);
  std::uniform_int_distribution<std::int32_t> si(std::numeric_limits<std::int32_t>::min(),
                                                 std::numeric_limits<std::int32_t>::max());
  for (int k = 0; k < 20000; ++k) {
    const float a = u(rng) * (k % 3 == 0 ? 1e-30f : 1.0f), b = u(rng);
    EXPECT_EQ(a < b, order_key(kKeyFloat, f32_bits(a)) < order_key(kKeyFloat, f32_bits(b)))
        << a << " " << b;
    const std::int32_t x = si(rng), y = si(rng);
    EXPECT_EQ(x < y, order_key(kKeySigned, static_cast<std::uint32_t>(x)) <
                         order_key(kKeySigned, static_cast<std::uint32_t>(y)));
  }
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_LT(order_key(kKeyFloat, f32_bits(-inf)), order_key(kKeyFloat, f32_bits(-1e38f)));
  EXPECT_LT(order_key(kKeyFloat, f32_bits(-0.0f)), order_key(kKeyFloat, f32_bits(0.0f)));
  EXPECT_GT(order_key(kKeyFloat, f32_bits(std::nanf(""))), order_key(kKeyFloat, f32_bits(inf)));
}

// At MIN and MAX in range; one step (raw unit, binary32 ulp) beyond out of
// range; NaN and the infinities out for every F32 register.
TEST(ChipRegmap, RangeCheckAtTheBounds) {
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    const std::uint32_t lo = encode_word(r, r.min), hi = encode_word(r, r.max);
    EXPECT_TRUE(in_range(i, lo)) << r.name;
    EXPECT_TRUE(in_range(i, hi)) << r.name;
    if (r.kind == reg_kind::kF32) {
      const float flo = static_cast<float>(r.min), fhi = static_cast<float>(r.max);
      const float below = std::nextafter(flo, -std::numeric_limits<float>::infinity());
      const float above = std::nextafter(fhi, std::numeric_limits<float>::infinity());
      EXPECT_FALSE(in_range(i, f32_bits(below))) << r.name << " " << below;
      EXPECT_FALSE(in_range(i, f32_bits(above))) << r.name << " " << above;
      EXPECT_FALSE(in_range(i, f32_bits(std::nanf("")))) << r.name;
      EXPECT_FALSE(in_range(i, f32_bits(-std::nanf("")))) << r.name;
      EXPECT_FALSE(in_range(i, f32_bits(std::numeric_limits<float>::infinity()))) << r.name;
      EXPECT_FALSE(in_range(i, f32_bits(-std::numeric_limits<float>::infinity()))) << r.name;
    } else {
      if (lo != 0) EXPECT_FALSE(in_range(i, lo - 1)) << r.name;
      if (hi != 0xFFFFFFFFu) EXPECT_FALSE(in_range(i, hi + 1)) << r.name;
      if (r.width < 32) EXPECT_FALSE(in_range(i, 1u << r.width)) << r.name;
    }
  }
}

TEST(ChipRegmap, EncodeRoundsToNearest) {
  const reg_info& eps = kRegs[reg::FT_EPSILON];  // ufix<16,4>: 12 fraction bits
  EXPECT_EQ(quantization_step(eps, 0.1), std::ldexp(1.0, -12));
  EXPECT_EQ(encode_word(eps, 0.5 / 4096), 1u);  // half a step rounds away from zero
  EXPECT_EQ(encode_word(eps, 0.49 / 4096), 0u);
  const reg_info& g = kRegs[reg::IMU_GRAVITY];
  EXPECT_EQ(encode_word(g, -0.0), 0u);  // +0.0
  EXPECT_EQ(quantization_step(g, 9.81), std::ldexp(1.0, 3 - 23));
}

}  // namespace
