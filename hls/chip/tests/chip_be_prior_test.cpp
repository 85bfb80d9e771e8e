// The chip back end's prior information (chip_be.h detail::
// prior_information, the window reset's looser prior) against golden
// Smoother::prior_information on 200 random orientations and the register
// resets' sigmas: every entry bit-identical (the 3x3 product in Eigen's
// order), or the largest relative difference is printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <Eigen/Geometry>

#include "navion/chip/chip_be.h"
#include "navion/golden/be/smoother.h"

namespace {

namespace kc = navion::kernels::chip;
namespace gb = navion::golden::be;

TEST(ChipBePrior, EqualsGoldenPriorInformation) {
  gb::BeParams p;
  p.prior_velocity_sigma = 0.5;
  p.prior_roll_pitch_sigma = 0.05;
  kc::be_control c{};
  c.prior_yaw_sigma = p.prior_yaw_sigma;
  c.prior_position_sigma = p.prior_position_sigma;
  c.prior_gyro_bias_sigma = p.prior_gyro_bias_sigma;
  c.prior_accel_bias_sigma = p.prior_accel_bias_sigma;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  int differ = 0;
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    double Rr[9];
    for (int i = 0; i < 9; ++i) Rr[i] = R(i / 3, i % 3);
    double info[225];
    kc::detail::prior_information(c, p.prior_roll_pitch_sigma, p.prior_velocity_sigma, Rr, info);
    const gb::Mat15 g = gb::Smoother::prior_information(p, R);
    for (int i = 0; i < 225; ++i) {
      const double a = info[i], b = g(i / 15, i % 15);
      if (a != b) {
        ++differ;
        worst = std::max(worst, std::abs(a - b) / std::max(std::abs(b), 1e-300));
      }
    }
  }
  EXPECT_EQ(differ, 0) << "entries differ; largest relative difference " << worst;
}

}  // namespace
