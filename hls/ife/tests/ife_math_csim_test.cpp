// Kernel sin, cos, atan2 against glibc (itself within 1 ulp of the exact
// value) in units in the last place of the glibc result: sin/cos on
// [-40, 40] (the retraction and the right Jacobians use [0, pi]) at most
// 2 ulp, atan2 over all four quadrants at most 4 ulp; exact special cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "navion/ife/ife_math.h"

namespace km = navion::kernels::kmath;

namespace {

double ulps(double got, double ref) {
  const double u =
      std::nextafter(std::abs(ref), std::numeric_limits<double>::infinity()) - std::abs(ref);
  return std::abs(got - ref) / u;
}

TEST(KernelMath, SinCosWithinTwoUlp) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> wide(-40.0, 40.0), small(-1e-3, 1e-3), main(0.0, 3.2);
  double worst_sin = 0, worst_cos = 0, at_sin = 0, at_cos = 0;
  for (int k = 0; k < 300000; ++k) {
    const double x = k % 3 == 0 ? wide(rng) : (k % 3 == 1 ? small(rng) : main(rng));
    const double es = ulps(km::ksin(x), std::sin(x)), ec = ulps(km::kcos(x), std::cos(x));
    if (es > worst_sin) worst_sin = es, at_sin = x;
    if (ec > worst_cos) worst_cos = ec, at_cos = x;
  }
  std::printf("sin: worst %.2f ulp at %.17g; cos: worst %.2f ulp at %.17g\n", worst_sin, at_sin,
              worst_cos, at_cos);
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_cos, 2.0);
  EXPECT_EQ(km::ksin(0.0), 0.0);
  EXPECT_EQ(km::kcos(0.0), 1.0);
}

TEST(KernelMath, Atan2WithinFourUlp) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::uniform_real_distribution<double> e(-20.0, 20.0);
  double worst = 0, wy = 0, wx = 0;
  for (int k = 0; k < 300000; ++k) {
    const double y = u(rng) * std::pow(10.0, k % 2 ? e(rng) / 4 : 0.0), x = u(rng);
    const double err = ulps(km::katan2(y, x), std::atan2(y, x));
    if (err > worst) worst = err, wy = y, wx = x;
  }
  std::printf("atan2: worst %.2f ulp at (%.17g, %.17g)\n", worst, wy, wx);
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(km::katan2(0.0, 1.0), 0.0);
  EXPECT_EQ(km::katan2(1.0, 0.0), km::kPiOver2);
  EXPECT_EQ(km::katan2(0.0, -1.0), km::kPi);
  EXPECT_EQ(km::katan2(-1.0, 0.0), -km::kPiOver2);
  EXPECT_EQ(km::katan2(0.0, 0.0), 0.0);
}

}  // namespace
