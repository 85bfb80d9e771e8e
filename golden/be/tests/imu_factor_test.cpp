// IMU factor: zero residual on the true trajectory, and its analytic
// Jacobian against central differences at perturbed states with a bias away
// from the preintegration's linearization point.
#include <gtest/gtest.h>

#include <random>

#include "navion/golden/be/imu_factor.h"
#include "numerical.h"
#include "sim_world.h"

namespace {

using namespace navion::golden::be;
using navion::golden::ife::ImuParams;

TEST(ImuFactor, ResidualVanishesOnTheTrueTrajectory) {
  test::SimOptions o;
  o.bg = Vec3(0.01, -0.02, 0.005);
  o.ba = Vec3(0.1, -0.05, 0.2);
  // Fine sampling, so that the preintegration's discretization error (the
  // midpoint rule between samples) is well below the bounds.
  o.imu_rate = 4000.0;
  test::SimWorld w(o);
  for (int kf = 1; kf <= 5; ++kf) {
    const ImuFactor f(w.preintegrate(kf, ImuParams{}, o.bg, o.ba));
    const Vec15 r = f.residual(w.truth(kf - 1), w.truth(kf));

    EXPECT_LT(r.segment<3>(0).norm(), 1e-5) << "rotation residual " << r.segment<3>(0).transpose();
    EXPECT_LT(r.segment<3>(3).norm(), 1e-4) << "velocity residual " << r.segment<3>(3).transpose();
    EXPECT_LT(r.segment<3>(6).norm(), 1e-5) << "position residual " << r.segment<3>(6).transpose();
    EXPECT_EQ(r.tail<6>().norm(), 0.0);
  }
}

TEST(ImuFactor, JacobianMatchesCentralDifferences) {
  test::SimWorld w(test::SimOptions{});
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto perturb = [&](const KeyframeState& x, double s) {
    Vec15 d;
    for (int k = 0; k < 15; ++k) d(k) = s * n(rng);
    return x.retract(d);
  };
  for (int trial = 0; trial < 5; ++trial) {
    const ImuFactor f(
        w.preintegrate(trial + 1, ImuParams{}, Vec3(0.01, 0, -0.01), Vec3(0.05, 0.1, 0)));
    std::vector<KeyframeState> x = {perturb(w.truth(trial), 0.1), perturb(w.truth(trial + 1), 0.1)};
    Mat15x30 J;
    f.linearize(x[0], x[1], J);
    const Eigen::MatrixXd num = test::numerical_jacobian(
        [&](const std::vector<KeyframeState>& s) -> Eigen::VectorXd {
          return f.residual(s[0], s[1]);
        },
        x);
    const double d = test::relative_difference(J, num);
    EXPECT_LT(d, 1e-6) << "trial " << trial << "\nanalytic\n" << J << "\nnumerical\n" << num;
  }
}

TEST(ImuFactor, InformationIsTheInverseCovariance) {
  test::SimWorld w(test::SimOptions{});
  const ImuFactor f(w.preintegrate(1, ImuParams{}));
  const Mat15 info = f.sqrt_information().transpose() * f.sqrt_information();
  Mat15 cov = Mat15::Zero();
  cov.block<9, 9>(0, 0) = f.preintegration().covariance();
  const double T = f.preintegration().delta_t();
  const ImuParams p;
  cov.block<3, 3>(9, 9).diagonal().setConstant(p.gyro_random_walk * p.gyro_random_walk * T);
  cov.block<3, 3>(12, 12).diagonal().setConstant(p.accel_random_walk * p.accel_random_walk * T);
  const double d = (info * cov - Mat15::Identity()).cwiseAbs().maxCoeff();
  EXPECT_LT(d, 1e-6) << "|info * cov - I| = " << d;
}

}  // namespace
