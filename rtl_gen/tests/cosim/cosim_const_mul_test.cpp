// Multiplies by constants lowered to shifts and adds: every product of
// const_mul bit-exact against the native build on edge and random inputs;
// only the two constants with many non-zero digits keep a multiplier.
#include <gtest/gtest.h>

#include <climits>
#include <cstdint>
#include <fstream>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "const_mul.h"
#include "const_mul_rtl.h"

namespace {

TEST(CosimConstMul, ProductsBitExact) {
  std::ifstream in(CONST_MUL_STATS);
  ASSERT_TRUE(in) << CONST_MUL_STATS;
  nlohmann::json s;
  in >> s;
  // 0x9e3779b1 and 0x5555: at most these two multipliers are left.
  EXPECT_LE(s.value("multipliers", 99), 2) << s.dump();
  std::vector<int32_t> a = {0,      1,        -1,  INT32_MAX, INT32_MIN, INT32_MIN + 1,
                            0x5555, -0x10001, 127, -128,      255,       65535};
  std::mt19937 rng(63);
  for (int k = 0; k < 300; ++k) a.push_back(int32_t(rng()));
  const int n = int(a.size());
  std::vector<int64_t> want(size_t(n) * kConstMulOutputs), got(want.size(), -7);
  const uint64_t hw = const_mul(a.data(), want.data(), n);
  ASSERT_EQ(rtl::const_mul(a.data(), got.data(), n), hw);
  for (size_t i = 0; i < want.size(); ++i)
    ASSERT_EQ(got[i], want[i]) << "x=" << a[i / kConstMulOutputs] << " product "
                               << i % kConstMulOutputs;
}

}  // namespace
