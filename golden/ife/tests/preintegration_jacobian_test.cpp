// Every analytic derivative of the preintegration against central
// differences: the bias Jacobians, the one-step propagation matrices A and
// B, and the propagated 9x9 and 15x15 covariances (against the numerical
// linearization of the whole interval in every noise sample). Then the
// first-order accuracy of the bias correction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "navion/golden/ife/preintegration.h"
#include "navion/golden/ife/so3.h"
#include "trajectory.h"

namespace {

using namespace navion::golden::ife;
using navion::ImuSample;
namespace so3 = navion::golden::so3;
using test::Trajectory;

constexpr double kRate = 200.0;
constexpr double kDt = 1.0 / kRate;

std::vector<ImuSample> interval_samples(int n = 40) { return Trajectory().samples(0.5, kRate, n); }

Preintegration run(const std::vector<ImuSample>& s, const Vec3& bg, const Vec3& ba,
                   ImuParams params = {}) {
  Preintegration pim(params, bg, ba);
  for (const ImuSample& x : s) pim.integrate(x.gyro, x.accel, kDt);
  return pim;
}

// Error of (R, v, p) relative to a nominal, as the 9-vector [dphi, dv, dp].
Eigen::Matrix<double, 9, 1> error9(const Mat3& R0, const Vec3& v0, const Vec3& p0, const Mat3& R,
                                   const Vec3& v, const Vec3& p) {
  Eigen::Matrix<double, 9, 1> e;
  e << so3::Log(R0.transpose() * R), v - v0, p - p0;
  return e;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(PreintegrationJacobians, BiasJacobiansMatchCentralDifferences) {
  const auto s = interval_samples();
  const Vec3 bg(0.02, -0.01, 0.03), ba(0.2, 0.1, -0.15);
  const Preintegration pim = run(s, bg, ba);
  const double h = 1e-5;
  Eigen::Matrix<double, 9, 6> num;  // columns: bg x y z, ba x y z
  for (int k = 0; k < 6; ++k) {
    Vec3 dg = Vec3::Zero(), da = Vec3::Zero();
    (k < 3 ? dg[k] : da[k - 3]) = h;
    const Preintegration plus = run(s, bg + dg, ba + da), minus = run(s, bg - dg, ba - da);
    const auto ep = error9(pim.delta_R(), pim.delta_v(), pim.delta_p(), plus.delta_R(),
                           plus.delta_v(), plus.delta_p());
    const auto em = error9(pim.delta_R(), pim.delta_v(), pim.delta_p(), minus.delta_R(),
                           minus.delta_v(), minus.delta_p());
    num.col(k) = (ep - em) / (2 * h);
  }
  Eigen::Matrix<double, 9, 6> an = Eigen::Matrix<double, 9, 6>::Zero();
  an.block<3, 3>(0, 0) = pim.dR_dbg();
  an.block<3, 3>(3, 0) = pim.dv_dbg();
  an.block<3, 3>(3, 3) = pim.dv_dba();
  an.block<3, 3>(6, 0) = pim.dp_dbg();
  an.block<3, 3>(6, 3) = pim.dp_dba();
  const double err = max_abs(an - num);
  std::printf("bias Jacobians: max |analytic - numeric| %.2e (largest entry %.2e)\n", err,
              max_abs(an));
  // Central differences at h = 1e-5 are good to ~1e-9 here; an error in
  // any term of the recursions is of the size of the entries (1e-3..0.2).
  EXPECT_LT(err, 1e-7) << "analytic\n" << an << "\nnumeric\n" << num;
}

// The nonlinear step that A and B linearize: nominal (dR, dv, dp), unbiased
// measurements (w, a); error state eta = [dphi dv dp dbg dba] and noise
// n = [ng na nbg nba]. Returns eta after the step.
Eigen::Matrix<double, 15, 1> perturbed_step(const Mat3& dR, const Vec3& dv, const Vec3& dp,
                                            const Vec3& w, const Vec3& a, double dt,
                                            const Eigen::Matrix<double, 15, 1>& eta,
                                            const Eigen::Matrix<double, 12, 1>& n) {
  const auto step = [dt](const Mat3& R, const Vec3& v, const Vec3& p, const Vec3& ww,
                         const Vec3& aa, Mat3& R1, Vec3& v1, Vec3& p1) {
    p1 = p + v * dt + 0.5 * R * aa * dt * dt;
    v1 = v + R * aa * dt;
    R1 = R * so3::Exp(ww * dt);
  };
  Mat3 R0, R1;
  Vec3 v0, p0, v1, p1;
  step(dR, dv, dp, w, a, R0, v0, p0);
  const Vec3 dbg = eta.segment<3>(9), dba = eta.segment<3>(12);
  step(dR * so3::Exp(eta.segment<3>(0)), dv + eta.segment<3>(3), dp + eta.segment<3>(6),
       w + n.segment<3>(0) - dbg, a + n.segment<3>(3) - dba, R1, v1, p1);
  Eigen::Matrix<double, 15, 1> out;
  out << error9(R0, v0, p0, R1, v1, p1), dbg + n.segment<3>(6), dba + n.segment<3>(9);
  return out;
}

TEST(PreintegrationJacobians, StepMatricesMatchCentralDifferences) {
  std::mt19937 rng(17);
  std::normal_distribution<double> nd(0.0, 1.0);
  const auto rvec = [&](double s) { return Vec3(s * nd(rng), s * nd(rng), s * nd(rng)); };
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 dR = so3::Exp(rvec(1.0));
    const Vec3 dv = rvec(1.0), dp = rvec(0.5), w = rvec(2.0), a = rvec(5.0) + Vec3(0, 0, 9.81);
    const double dt = trial % 2 ? kDt : 0.02;
    const StepMatrices m = step_matrices(dR, w, a, dt);
    const double h = 1e-6;
    Mat15 numA;
    Mat15x12 numB;
    const Eigen::Matrix<double, 15, 1> z15 = Eigen::Matrix<double, 15, 1>::Zero();
    const Eigen::Matrix<double, 12, 1> z12 = Eigen::Matrix<double, 12, 1>::Zero();
    for (int k = 0; k < 15; ++k) {
      Eigen::Matrix<double, 15, 1> d = z15;
      d[k] = h;
      numA.col(k) = (perturbed_step(dR, dv, dp, w, a, dt, d, z12) -
                     perturbed_step(dR, dv, dp, w, a, dt, -d, z12)) /
                    (2 * h);
    }
    for (int k = 0; k < 12; ++k) {
      Eigen::Matrix<double, 12, 1> d = z12;
      d[k] = h;
      numB.col(k) = (perturbed_step(dR, dv, dp, w, a, dt, z15, d) -
                     perturbed_step(dR, dv, dp, w, a, dt, z15, -d)) /
                    (2 * h);
    }
    const double eA = max_abs(m.A - numA), eB = max_abs(m.B - numB);
    EXPECT_LT(eA, 1e-8) << "trial " << trial << "\nA\n" << m.A << "\nnumeric\n" << numA;
    EXPECT_LT(eB, 1e-8) << "trial " << trial << "\nB\n" << m.B << "\nnumeric\n" << numB;
    if (trial == 0)
      std::printf("step matrices: max |A - numeric| %.2e, max |B - numeric| %.2e\n", eA, eB);
  }
}

// The whole interval as a function of every noise sample: with measurement
// noise n_k added to sample k and bias errors that random-walk by nb_k per
// step, the final error state. Its numerical Jacobian J_k per sample gives
// the covariance sum_k J_k Q_k J_k^T that propagation must reproduce.
TEST(PreintegrationJacobians, CovarianceMatchesNumericalLinearization) {
  const auto s = interval_samples(30);
  const Vec3 bg(0.01, 0.0, -0.02), ba(0.1, -0.1, 0.05);
  ImuParams params;
  const Preintegration pim = run(s, bg, ba, params);
  const int N = static_cast<int>(s.size());
  const Mat12 Q = step_noise(params, kDt);

  const auto final_error = [&](int k_noise, const Eigen::Matrix<double, 12, 1>& n) {
    Preintegration p(params, bg, ba);
    Vec3 dbg = Vec3::Zero(), dba = Vec3::Zero();
    for (int k = 0; k < N; ++k) {
      Vec3 gyro = s[k].gyro - dbg, accel = s[k].accel - dba;
      if (k == k_noise) {
        gyro += n.segment<3>(0);
        accel += n.segment<3>(3);
      }
      p.integrate(gyro, accel, kDt);
      if (k == k_noise) {
        dbg += n.segment<3>(6);
        dba += n.segment<3>(9);
      }
    }
    Eigen::Matrix<double, 15, 1> e;
    e << error9(pim.delta_R(), pim.delta_v(), pim.delta_p(), p.delta_R(), p.delta_v(), p.delta_p()),
        dbg, dba;
    return e;
  };

  // cov: all noise; cov9_num: measurement noise only, as the 9x9 carries.
  Mat15 cov = Mat15::Zero();
  Mat15 cov_meas = Mat15::Zero();
  Mat12 Q_meas = Q;
  Q_meas.block<6, 6>(6, 6).setZero();
  const double h = 1e-6;
  for (int k = 0; k < N; ++k) {
    Mat15x12 J;
    for (int c = 0; c < 12; ++c) {
      Eigen::Matrix<double, 12, 1> d = Eigen::Matrix<double, 12, 1>::Zero();
      d[c] = h;
      J.col(c) = (final_error(k, d) - final_error(k, -d)) / (2 * h);
    }
    cov += J * Q * J.transpose();
    cov_meas += J * Q_meas * J.transpose();
  }
  const Mat9 cov9_num = cov_meas.block<9, 9>(0, 0);
  // Compare entries relative to the diagonal scale of their row and column.
  const auto rel_error = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    double worst = 0;
    for (int r = 0; r < a.rows(); ++r)
      for (int c = 0; c < a.cols(); ++c) {
        const double scale = std::sqrt(b(r, r) * b(c, c));
        worst = std::max(worst, std::abs(a(r, c) - b(r, c)) / scale);
      }
    return worst;
  };
  const double e9 = rel_error(pim.covariance(), cov9_num), e15 = rel_error(pim.covariance15(), cov);
  std::printf(
      "covariance vs numerical linearization: 9x9 %.2e, 15x15 %.2e (relative to sqrt(S_rr S_cc))\n",
      e9, e15);
  EXPECT_LT(e9, 1e-6) << "propagated\n" << pim.covariance() << "\nnumerical\n" << cov9_num;
  EXPECT_LT(e15, 1e-6) << "propagated\n" << pim.covariance15() << "\nnumerical\n" << cov;
}

TEST(PreintegrationJacobians, CovarianceMatchesMonteCarloOfANoisySensor) {
  // 2000 runs of a 0.2 s interval with white noise of std sigma / sqrt(dt)
  // on every sample: the sample covariance of the error state against the
  // propagated 9x9. The estimate of a variance from 2000 draws has a 3.2%
  // standard deviation; the tolerance is 12% on the diagonal and 0.12 on
  // the correlation coefficients.
  const auto s = interval_samples(40);
  ImuParams params;
  params.bias_random_walk = false;  // the 9x9 alone is compared
  const Preintegration nominal = run(s, Vec3::Zero(), Vec3::Zero(), params);
  std::mt19937 rng(23);
  std::normal_distribution<double> nd(0.0, 1.0);
  const double sg = params.gyro_noise_density / std::sqrt(kDt),
               sa = params.accel_noise_density / std::sqrt(kDt);
  const int runs = 2000;
  Mat9 acc = Mat9::Zero();
  for (int r = 0; r < runs; ++r) {
    Preintegration p(params);
    for (const ImuSample& x : s) {
      const Vec3 ng(sg * nd(rng), sg * nd(rng), sg * nd(rng)),
          na(sa * nd(rng), sa * nd(rng), sa * nd(rng));
      p.integrate(x.gyro + ng, x.accel + na, kDt);
    }
    const auto e = error9(nominal.delta_R(), nominal.delta_v(), nominal.delta_p(), p.delta_R(),
                          p.delta_v(), p.delta_p());
    acc += e * e.transpose();
  }
  const Mat9 mc = acc / runs;
  const Mat9& cov = nominal.covariance();
  double worst_var = 0, worst_corr = 0;
  for (int i = 0; i < 9; ++i) {
    worst_var = std::max(worst_var, std::abs(mc(i, i) / cov(i, i) - 1.0));
    for (int j = 0; j < i; ++j) {
      const double c_mc = mc(i, j) / std::sqrt(mc(i, i) * mc(j, j));
      const double c_an = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
      worst_corr = std::max(worst_corr, std::abs(c_mc - c_an));
    }
  }
  std::printf(
      "Monte Carlo (%d runs) vs propagated 9x9: worst variance ratio error %.3f, worst correlation "
      "error %.3f\n",
      runs, worst_var, worst_corr);
  EXPECT_LT(worst_var, 0.12) << "Monte Carlo\n" << mc << "\npropagated\n" << cov;
  EXPECT_LT(worst_corr, 0.12);
}

TEST(PreintegrationJacobians, BiasCorrectionIsFirstOrderAccurate) {
  const auto s = interval_samples();
  const Vec3 bg(0.0, 0.0, 0.0), ba(0.0, 0.0, 0.0);
  const Preintegration pim = run(s, bg, ba);
  const Vec3 dir_g = Vec3(1.0, -0.5, 0.8).normalized(), dir_a = Vec3(-0.3, 1.0, 0.6).normalized();
  double prev[3] = {0, 0, 0};
  for (double step : {2e-2, 1e-2, 5e-3}) {
    const Vec3 nbg = bg + step * dir_g, nba = ba + 10 * step * dir_a;  // rad/s and m/s^2 scales
    const Preintegration again = run(s, nbg, nba);
    const Deltas c = pim.corrected(nbg, nba);
    const double er = so3::Log(again.delta_R().transpose() * c.R).norm();
    const double ev = (again.delta_v() - c.v).norm(), ep = (again.delta_p() - c.p).norm();
    const double ur = so3::Log(again.delta_R().transpose() * pim.delta_R()).norm();
    const double uv = (again.delta_v() - pim.delta_v()).norm();
    std::printf(
        "bias step %.0e rad/s: corrected error rot %.2e vel %.2e pos %.2e; uncorrected rot %.2e "
        "vel %.2e\n",
        step, er, ev, ep, ur, uv);
    // The correction removes the first-order change...
    EXPECT_LT(er, 0.01 * ur);
    EXPECT_LT(ev, 0.01 * uv);
    // ... and what is left is second order: halving the step quarters it.
    if (prev[0] > 0) {
      EXPECT_NEAR(prev[0] / er, 4.0, 0.4) << "rotation";
      EXPECT_NEAR(prev[1] / ev, 4.0, 0.4) << "velocity";
      EXPECT_NEAR(prev[2] / ep, 4.0, 0.4) << "position";
    }
    prev[0] = er;
    prev[1] = ev;
    prev[2] = ep;
  }
}

}  // namespace
