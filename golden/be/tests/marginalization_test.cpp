// Marginalization: the Schur complement against the covariance identity
// (its inverse is the marginal covariance), the linear prior's gradient
// against central differences, and the smoother's prior after dropping its
// oldest keyframe against the dense Schur complement of the whole window.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "navion/golden/be/marginalization.h"
#include "navion/golden/be/prior_factor.h"
#include "navion/golden/be/smoother.h"
#include "numerical.h"
#include "sim_world.h"

namespace {

using namespace navion::golden::be;

TEST(SchurComplement, InverseIsTheMarginalCovariance) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd A(60, 60);
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) A(i, j) = g(rng);
  const Eigen::MatrixXd H = A.transpose() * A + 0.1 * Eigen::MatrixXd::Identity(60, 60);
  Eigen::VectorXd e(60);
  for (int i = 0; i < 60; ++i) e(i) = g(rng);
  const SchurComplement s = schur_complement(H, e, 15);
  EXPECT_FALSE(s.regularized);
  const Eigen::MatrixXd cov = H.inverse();
  const Eigen::MatrixXd marginal = cov.bottomRightCorner(45, 45);
  EXPECT_LT(test::relative_difference(s.H.inverse(), marginal), 1e-8);
  // The marginal mean is the tail of the joint solution.
  const Eigen::VectorXd x = H.ldlt().solve(e);
  const Eigen::VectorXd xr = s.H.ldlt().solve(s.e);
  EXPECT_LT((xr - x.tail(45)).norm() / x.norm(), 1e-9);
}

TEST(LinearPrior, GradientMatchesCentralDifferences) {
  test::SimWorld w(test::SimOptions{});
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd A(30, 30);
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) A(i, j) = g(rng);
  Eigen::VectorXd e0(30);
  for (int i = 0; i < 30; ++i) e0(i) = g(rng);
  const LinearPrior prior({0, 1}, {w.truth(0), w.truth(1)}, A.transpose() * A, e0);
  Vec15 d0, d1;
  for (int k = 0; k < 15; ++k) {
    d0(k) = 0.2 * g(rng);
    d1(k) = 0.2 * g(rng);
  }
  const std::vector<KeyframeState> x = {w.truth(0).retract(d0), w.truth(1).retract(d1)};
  Eigen::MatrixXd H;
  Eigen::VectorXd e;
  prior.linearize({&x[0], &x[1]}, H, e);
  const Eigen::MatrixXd grad = test::numerical_jacobian(
      [&](const std::vector<KeyframeState>& s) -> Eigen::VectorXd {
        return Eigen::VectorXd::Constant(1, prior.cost({&s[0], &s[1]}));
      },
      x);
  // H dx = e with e = -gradient.
  EXPECT_LT(test::relative_difference(-e.transpose(), grad), 1e-6)
      << "e " << e.transpose() << "\ngrad " << grad;
}

TEST(SmootherMarginalization, PriorEqualsDenseSchurOfTheWindow) {
  test::SimOptions o;
  o.max_features = 60;
  test::SimWorld w(o);
  BeParams p;
  p.horizon = 6;
  Smoother s(p, w.camera(), true);
  s.initialize(w.truth(0).t_ns, w.truth(0), Smoother::prior_information(p, w.truth(0).R_w_b),
               w.features(0));
  for (int kf = 1; kf < p.horizon; ++kf)
    s.add_keyframe(w.truth(kf).t_ns, w.preintegrate(kf, {}), w.features(kf));
  ASSERT_EQ(static_cast<int>(s.states().size()), p.horizon);

  // The whole window, then its dense Schur complement on all but the oldest.
  BlockSystem full;
  s.linearize(full);
  const Eigen::MatrixXd Hf = full.dense();
  const Eigen::Index m = 15, r = Hf.rows() - 15;
  const Eigen::MatrixXd Hmm_inv = Hf.topLeftCorner(m, m).inverse();
  const Eigen::MatrixXd Hs =
      Hf.bottomRightCorner(r, r) - Hf.bottomLeftCorner(r, m) * Hmm_inv * Hf.topRightCorner(m, r);
  const Eigen::VectorXd es =
      full.e().tail(r) - Hf.bottomLeftCorner(r, m) * Hmm_inv * full.e().head(m);

  // After marginalization the window's system (new prior + remaining
  // factors, same linearization point) must be exactly that.
  s.marginalize_oldest();
  ASSERT_EQ(static_cast<int>(s.states().size()), p.horizon - 1);
  BlockSystem after;
  s.linearize(after);
  EXPECT_LT(test::relative_difference(after.dense(), Hs), 1e-8)
      << "H after marginalization differs";
  EXPECT_LT(test::relative_difference(after.e(), es), 1e-8) << "e after marginalization differs";
  EXPECT_GE(s.prior().ids().size(), 1u);
  EXPECT_EQ(s.prior().ids().front(), s.first_id());
}

}  // namespace
