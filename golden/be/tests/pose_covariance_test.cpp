// Smoother::pose_covariance, the marginal covariance of a window pose:
//  - equal (relative 1e-6) to the inverse of the Schur complement of the
//    window's information matrix onto that pose, an independent elimination
//    (marginalization.h);
//  - consistent on simulated measurements whose noise the factors model
//    (pixel noise = pixel_sigma, IMU noise = the densities): the mean NEES
//    of the newest pose over 3 seeds x 40 keyframes, 6 for a consistent
//    estimator; the test bounds it by [2, 18] (a factor of 3) and prints it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "navion/golden/be/marginalization.h"
#include "navion/golden/be/smoother.h"
#include "sim_world.h"

namespace {

using namespace navion::golden::be;
namespace so3 = navion::golden::so3;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct SimSetup {
  test::SimOptions o;
  BeParams p;
  navion::golden::ife::ImuParams imu;
  explicit SimSetup(std::uint32_t seed) {
    o.seed = seed;
    o.gyro_noise = 2e-3;
    o.accel_noise = 2e-2;
    p.pixel_sigma = o.pixel_noise;
    p.huber_pixels = 100.0;  // no robust down-weighting: the noise is Gaussian
    imu.gyro_noise_density = o.gyro_noise * std::sqrt(1.0 / o.imu_rate);
    imu.accel_noise_density = o.accel_noise * std::sqrt(1.0 / o.imu_rate);
  }
};

TEST(PoseCovariance, IsTheInverseOfTheSchurComplementOntoThePose) {
  SimSetup s(7);
  test::SimWorld w(s.o);
  Smoother sm(s.p, w.camera(), true);
  const KeyframeState x0 = w.truth(0);
  sm.initialize(x0.t_ns, x0, Smoother::prior_information(s.p, x0.R_w_b), w.features(0));
  Mat6 none;
  EXPECT_FALSE(sm.pose_covariance(0, none)) << "no covariance before a keyframe is optimized";
  double worst = 0;
  for (int kf = 1; kf < 30; ++kf) {
    const KeyframeState& last = sm.latest();
    sm.add_keyframe(w.truth(kf).t_ns, w.preintegrate(kf, s.imu, last.bg, last.ba), w.features(kf));
    const BlockSystem* H = sm.last_information();
    ASSERT_NE(H, nullptr) << "keyframe " << kf;
    const int n = H->blocks();
    for (int slot : {0, n / 2, n - 1}) {
      Mat6 cov;
      ASSERT_TRUE(sm.pose_covariance(slot, cov)) << "keyframe " << kf << " slot " << slot;
      // Every variable but the slot's pose first, the pose last.
      const Eigen::MatrixXd D = H->dense();
      const int dim = H->dim();
      std::vector<int> order;
      for (int i = 0; i < dim; ++i)
        if (i < slot * kStateDim || i >= slot * kStateDim + kPoseDim) order.push_back(i);
      for (int i = 0; i < kPoseDim; ++i) order.push_back(slot * kStateDim + i);
      Eigen::MatrixXd P(dim, dim);
      for (int a = 0; a < dim; ++a)
        for (int b = 0; b < dim; ++b) P(a, b) = D(order[a], order[b]);
      const SchurComplement sc = schur_complement(P, Eigen::VectorXd::Zero(dim), dim - kPoseDim);
      ASSERT_FALSE(sc.regularized);
      const Mat6 ref = sc.H.inverse();
      worst = std::max(worst, (cov - ref).norm() / ref.norm());
    }
  }
  std::printf("[ measured ] largest relative difference to the Schur complement's inverse %.3g\n",
              worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(PoseCovariance, PredictsTheErrorOnSimulatedMeasurements) {
  double sum = 0, sum_rot = 0;
  int n = 0;
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    SimSetup s(seed);
    test::SimWorld w(s.o);
    Smoother sm(s.p, w.camera(), true);
    const KeyframeState x0 = w.truth(0);
    sm.initialize(x0.t_ns, x0, Smoother::prior_information(s.p, x0.R_w_b), w.features(0));
    for (int kf = 1; kf < 41; ++kf) {
      const KeyframeState& last = sm.latest();
      sm.add_keyframe(w.truth(kf).t_ns, w.preintegrate(kf, s.imu, last.bg, last.ba),
                      w.features(kf));
      Mat6 cov;
      ASSERT_TRUE(sm.pose_covariance(static_cast<int>(sm.states().size()) - 1, cov));
      const KeyframeState t = w.truth(kf);
      const KeyframeState& e = sm.latest();
      Eigen::Matrix<double, 6, 1> err;
      err.head<3>() = so3::Log(e.R_w_b.transpose() * t.R_w_b);
      err.tail<3>() = t.p_w_b - e.p_w_b;
      sum += err.dot(cov.ldlt().solve(err));
      const Mat3 crr = cov.topLeftCorner<3, 3>();
      sum_rot += err.head<3>().dot(crr.ldlt().solve(err.head<3>()));
      ++n;
    }
  }
  const double nees = sum / n, nees_rot = sum_rot / n;
  std::printf(
      "[ measured ] mean NEES of the newest pose over %d keyframes: %.2f (6-dof, 6 if "
      "consistent), %.2f (rotation, 3)\n",
      n, nees, nees_rot);
  EXPECT_GT(nees, 2.0);
  EXPECT_LT(nees, 18.0);
}

}  // namespace
