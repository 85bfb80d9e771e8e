// Co-simulation of the double-precision kernels: the RTL (binary64 units of
// rtl_gen/lib/fp64) against the native build, bit for bit, on random values
// and edge cases (subnormals, infinities, NaNs, signed zeros). Results are
// compared as bit patterns, NaNs included.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "fp_accum_rtl.h"
#include "fp_compare_rtl.h"
#include "fp_convert_rtl.h"
#include "fp_imu_rtl.h"
#include "fp_matvec_rtl.h"
#include "fp_newton_rtl.h"
#include "fp_reduce_rtl.h"

namespace {

uint64_t bitsOf(double x) {
  uint64_t u;
  std::memcpy(&u, &x, 8);
  return u;
}
uint32_t bitsOf(float x) {
  uint32_t u;
  std::memcpy(&u, &x, 4);
  return u;
}
double fromBits(uint64_t u) {
  double x;
  std::memcpy(&x, &u, 8);
  return x;
}

// NaN inputs: the default quiet NaN, a signalling NaN with a payload, a
// negative quiet NaN with a payload.
const uint64_t kNaNs[] = {0x7ff8000000000000ull, 0x7ff4000000000001ull, 0xfff8000000000123ull};

// Edge cases of every class. `nan` < 3 puts one NaN pattern in place of all
// three (see NaNPayloadsOfCommutativeOperations below); otherwise all three.
std::vector<double> edgeValues(int nan = 3) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.5,
                           3.0,
                           -2.5,
                           1e300,
                           -1e300,
                           1e-300,
                           inf,
                           -inf,
                           std::numeric_limits<double>::denorm_min(),
                           -4.9e-320,
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           1.0 + 0x1p-52};
  for (int k = 0; k < 3; ++k) v.push_back(fromBits(kNaNs[nan < 3 ? nan : k]));
  return v;
}

// Which of two NaN operands of a commutative operation (fadd, fmul) the host
// returns is decided by clang's register allocation, not by the source:
// fp_matvec's `s += m * x` compiles to `addsd s, p` with the product as the
// first operand, so the product's NaN survives natively while the RTL (a =
// s, b = m * x) returns s's. With two different NaNs the reference is not
// defined by the C++ source, so the kernels that add or multiply NaNs get
// one NaN pattern per call (all three patterns over the trials): one and two
// NaN operands are both exercised, and every result is compared exactly.
// Invalid operations (inf / inf, 0 * inf) make the default NaN
// 0xfff8000000000000, a second pattern: the kernels are written so that
// such a NaN never meets another NaN in an add or multiply (fp_newton
// subtracts its last term). fp_compare keeps all three patterns in one call
// (it only subtracts, which clang cannot commute).

// A random value; a random NaN is replaced by pattern `nan` when nan < 3.
double randomDouble(std::mt19937_64& rng, int nan = 3) {
  switch (rng() % 4) {
    case 0: {
      const double x = fromBits(rng());  // any pattern
      return std::isnan(x) && nan < 3 ? fromBits(kNaNs[nan]) : x;
    }
    case 1:
      return std::ldexp(double(int64_t(rng())) / 0x1p63, int(rng() % 40) - 20);  // moderate
    case 2:
      return fromBits(rng() & 0x800fffffffffffffull);  // subnormal
    default:
      return double(int32_t(rng() % 2001) - 1000) / 8.0;  // short significands
  }
}

template <class T>
void expectSameBits(const std::vector<T>& got, const std::vector<T>& want, const char* what) {
  ASSERT_EQ(got.size(), want.size());
  int bad = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    if (bitsOf(got[i]) != bitsOf(want[i])) {
      if (bad++ < 8)
        ADD_FAILURE() << what << "[" << i << "]: rtl " << std::hexfloat << got[i] << " (0x"
                      << std::hex << uint64_t(bitsOf(got[i])) << ") native " << want[i] << " (0x"
                      << uint64_t(bitsOf(want[i])) << ")" << std::dec;
    }
  }
  EXPECT_EQ(bad, 0) << what << ": " << bad << " of " << got.size() << " differ";
}

// How many results of each class a test produced (so a weakened input set
// that no longer reaches NaN, inf or subnormal results fails).
struct Classes {
  int nan = 0, inf = 0, subnormal = 0, zero = 0;
  void add(double x) {
    nan += std::isnan(x);
    inf += std::isinf(x);
    subnormal += std::fpclassify(x) == FP_SUBNORMAL;
    zero += x == 0.0;
  }
};

TEST(CosimFp64, MatrixVectorAndDot) {
  std::mt19937_64 rng(71);
  Classes seen;
  for (int trial = 0; trial < 42; ++trial) {
    const std::vector<double> e = edgeValues(trial % 3);
    std::vector<double> m(9), x(3), yw(3), yg(3);
    for (double& v : m) v = trial < 12 ? e[rng() % e.size()] : randomDouble(rng, trial % 3);
    for (double& v : x) v = trial < 6 ? e[rng() % e.size()] : randomDouble(rng, trial % 3);
    const double dw = fp_matvec(m.data(), x.data(), yw.data());
    const double dg = rtl::fp_matvec(m.data(), x.data(), yg.data());
    expectSameBits(std::vector<double>{dg}, std::vector<double>{dw}, "dot");
    expectSameBits(yg, yw, "y");
    for (double v : yw) seen.add(v);
    seen.add(dw);
  }
  EXPECT_GT(seen.nan, 5);
  EXPECT_GT(seen.inf, 0);
  EXPECT_GT(seen.zero, 0);
  EXPECT_GT(seen.subnormal, 0);
}

TEST(CosimFp64, NewtonDivisionSqrt) {
  std::mt19937_64 rng(72);
  Classes seen;
  for (int nan = 0; nan < 3; ++nan) {
    std::vector<double> as = edgeValues(nan), bs = edgeValues(nan);
    for (int i = 0; i < 20; ++i) {
      as.push_back(std::fabs(randomDouble(rng, nan)));
      bs.push_back(randomDouble(rng, nan));
    }
    for (size_t i = 0; i < as.size(); ++i) {
      const double a = as[i], b = bs[(i * 7) % bs.size()];
      std::vector<double> rw(4), rg(4);
      fp_newton(a, b, 6, rw.data());
      rtl::fp_newton(a, b, 6, rg.data());
      expectSameBits(rg, rw, "newton");
      for (double v : rw) seen.add(v);
    }
  }
  EXPECT_GT(seen.nan, 10);
  EXPECT_GT(seen.inf, 0);
}

TEST(CosimFp64, CompareSelectMinMax) {
  std::mt19937_64 rng(73);
  const std::vector<double> e = edgeValues();
  std::vector<double> a, b;
  for (double x : e)
    for (double y : e) a.push_back(x), b.push_back(y);  // every edge pair (400)
  for (int i = 0; i < 100; ++i) {
    const double x = randomDouble(rng);
    a.push_back(x);
    b.push_back(rng() % 4 == 0 ? x : randomDouble(rng));
  }
  const int n = int(a.size());
  std::vector<double> ow(static_cast<size_t>(4 * n + 2)), og(static_cast<size_t>(4 * n + 2));
  std::vector<int32_t> fw(static_cast<size_t>(n)), fg(static_cast<size_t>(n));
  const int32_t cw = fp_compare(a.data(), b.data(), ow.data(), fw.data(), n);
  const int32_t cg = rtl::fp_compare(a.data(), b.data(), og.data(), fg.data(), n);
  EXPECT_EQ(cg, cw);
  for (int i = 0; i < n; ++i)
    ASSERT_EQ(fg[size_t(i)], fw[size_t(i)]) << "flags of " << a[size_t(i)] << ", " << b[size_t(i)];
  expectSameBits(og, ow, "compare");
}

TEST(CosimFp64, IntDoubleConversions) {
  std::mt19937_64 rng(74);
  std::vector<double> in = {0.0,
                            -0.0,
                            0.5,
                            -0.5,
                            0.9999999999999999,
                            -1.5,
                            2147483647.0,
                            -2147483648.0,
                            4294967295.0 / 2,
                            1e-310,
                            65536.0 * 3.75,
                            -65536.0 * 7.25};
  std::vector<int64_t> ints = {0,
                               1,
                               -1,
                               std::numeric_limits<int64_t>::max(),
                               std::numeric_limits<int64_t>::min(),
                               (int64_t(1) << 53) + 1,
                               -((int64_t(1) << 53) + 1),
                               0x7fffffffLL,
                               -0x80000000LL,
                               int64_t(0x8000000000000401ull),
                               0xffffffffLL,
                               12345};
  for (int i = 0; i < 40; ++i) {
    in.push_back(std::ldexp(double(int64_t(rng())) / 0x1p63, int(rng() % 32) - 1));  // |x| < 2^31
    ints.push_back(int64_t(rng()) >> (rng() % 64));
  }
  const int n = int(in.size());
  std::vector<int64_t> ow(static_cast<size_t>(6 * n)), og(static_cast<size_t>(6 * n));
  std::vector<double> bw(static_cast<size_t>(5 * n)), bg(static_cast<size_t>(5 * n));
  fp_convert(in.data(), ints.data(), ow.data(), bw.data(), n);
  rtl::fp_convert(in.data(), ints.data(), og.data(), bg.data(), n);
  for (int i = 0; i < 6 * n; ++i)
    ASSERT_EQ(og[size_t(i)], ow[size_t(i)])
        << "conversion " << i % 6 << " of " << in[size_t(i / 6)];
  expectSameBits(bg, bw, "int to double");
}

TEST(CosimFp64, FloatStructWidenedToDouble) {
  std::mt19937 rng(75);
  std::uniform_real_distribution<float> gyro(-4.0f, 4.0f), accel(-20.0f, 20.0f);
  std::vector<ImuSample> s(24);
  for (ImuSample& x : s) {
    for (float& g : x.gyro) g = gyro(rng);
    for (float& a : x.accel) a = accel(rng);
    x.dt = 0.005f + float(rng() % 100) * 1e-5f;
  }
  s[3].gyro[1] = std::numeric_limits<float>::denorm_min();
  s[5].accel[0] = -0.0f;
  s[7].gyro[2] = std::numeric_limits<float>::infinity();  // state 2 becomes inf, narrowed stays inf
  std::vector<double> sw = {0.1, -0.2, 0.3, 0, 0, 0}, sg = sw;
  std::vector<float> nw(6), ng(6);
  const float rw = fp_imu(s.data(), int(s.size()), 0.75f, sw.data(), nw.data());
  const float rg = rtl::fp_imu(s.data(), int(s.size()), 0.75f, sg.data(), ng.data());
  EXPECT_EQ(bitsOf(rg), bitsOf(rw));
  expectSameBits(sg, sw, "state");
  expectSameBits(ng, nw, "narrowed");
  // And a NaN through the float path.
  s[1].accel[1] = std::numeric_limits<float>::quiet_NaN();
  sw = {0, 0, 0, 0, 0, 0};
  sg = sw;
  fp_imu(s.data(), 4, -1.25f, sw.data(), nw.data());
  rtl::fp_imu(s.data(), 4, -1.25f, sg.data(), ng.data());
  expectSameBits(sg, sw, "state (NaN)");
  expectSameBits(ng, nw, "narrowed (NaN)");
}

TEST(CosimFp64, AccumulateInArray) {
  std::mt19937_64 rng(76);
  for (int n : {1, 7, 32}) {
    std::vector<double> x(static_cast<size_t>(n)), aw(static_cast<size_t>(n)),
        ag(static_cast<size_t>(n));
    for (double& v : x) v = randomDouble(rng, n % 3);
    if (n == 7) x[3] = -x[2];  // exact cancellation
    const double mw = fp_accum(x.data(), aw.data(), n);
    const double mg = rtl::fp_accum(x.data(), ag.data(), n);
    expectSameBits(std::vector<double>{mg}, std::vector<double>{mw}, "mean");
    expectSameBits(ag, aw, "acc");
  }
}

TEST(CosimFp64, ReductionMergedAtReturn) {
  std::mt19937_64 rng(77);
  for (int n : {0, 1, 5, 16}) {
    for (int nan = 0; nan < 3; ++nan) {
      std::vector<double> x(static_cast<size_t>(n) + 1);
      for (double& v : x) v = randomDouble(rng, nan);
      if (n == 5) x[2] = fromBits(kNaNs[nan]);
      const double k = nan == 1 ? -0.0 : 1.5;
      const double rw = fp_reduce(x.data(), n, k);
      const double rg = rtl::fp_reduce(x.data(), n, k);
      expectSameBits(std::vector<double>{rg}, std::vector<double>{rw}, "reduce");
    }
  }
}

}  // namespace
