// The marginalization kernel against golden's schur_complement on the
// same system: keyframe 0 in full, the keyframes it shares factors with
// (1 .. 9, one of them untouched so that the kept set has a gap) in the
// fixed pattern, with H_00 positive definite (Cholesky path) and with H_00
// indefinite and singular (golden's regularization on the eigenvalues above
// 1e-12 max(1, |lambda|max), reported). Relative Frobenius error of the new
// prior's H and e at most 1e-9; the kept keyframes and their
// linearization points exact.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "band_convert.h"
#include "navion/be/be_tops.h"
#include "navion/golden/be/marginalization.h"

using namespace navion::tops;
using navion::test::band_from_dense;
using navion::test::rel_fro;
namespace bk = navion::kernels::be;
namespace gb = navion::golden::be;

namespace {

constexpr int kSlots = 10, kGap = 4;

struct Case {
  Eigen::MatrixXd H;
  Eigen::VectorXd e;
};

Case make_case(std::uint32_t seed, bool indefinite) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const int m = 15 * kSlots;
  Eigen::MatrixXd J(2 * m, m);
  for (int r = 0; r < 2 * m; ++r)
    for (int c = 0; c < m; ++c) J(r, c) = g(rng);
  Eigen::MatrixXd H = J.transpose() * J / m;
  // The pattern: far blocks only in the pose rows of the newer keyframe; the
  // gap keyframe untouched.
  for (int i = 0; i < kSlots; ++i)
    for (int j = 0; j < i; ++j)
      for (int r = 0; r < 15; ++r)
        for (int c = 0; c < 15; ++c)
          if ((i - j >= 2 && r >= 6) || i == kGap || j == kGap) {
            H(15 * i + r, 15 * j + c) = 0;
            H(15 * j + c, 15 * i + r) = 0;
          }
  H.block(15 * kGap, 15 * kGap, 15, 15).setZero();
  if (indefinite) {
    // H_00 = Q diag(5, 4.7, ..., 0.8, 0, -1) Q^T.
    Eigen::MatrixXd A(15, 15);
    for (int r = 0; r < 15; ++r)
      for (int c = 0; c < 15; ++c) A(r, c) = g(rng);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
    const Eigen::MatrixXd Q = qr.householderQ();
    Eigen::VectorXd d(15);
    for (int k = 0; k < 13; ++k) d(k) = 5.0 - 0.35 * k;
    d(13) = 0.0;
    d(14) = -1.0;
    H.block(0, 0, 15, 15) = Q * d.asDiagonal() * Q.transpose();
  }
  Eigen::VectorXd e(m);
  for (int k = 0; k < m; ++k) e(k) = g(rng);
  return {H, e};
}

void check(const Case& c, bool expect_regularized) {
  // Golden: the Schur complement on [keyframe 0, kept keyframes].
  std::vector<int> keep;
  for (int s = 1; s < kSlots; ++s)
    if (s != kGap) keep.push_back(s);
  std::vector<int> order{0};
  order.insert(order.end(), keep.begin(), keep.end());
  const int q = 15 * static_cast<int>(order.size());
  Eigen::MatrixXd D(q, q);
  Eigen::VectorXd de(q);
  for (std::size_t a = 0; a < order.size(); ++a) {
    de.segment<15>(15 * static_cast<Eigen::Index>(a)) = c.e.segment<15>(15 * order[a]);
    for (std::size_t b = 0; b < order.size(); ++b)
      D.block<15, 15>(15 * static_cast<Eigen::Index>(a), 15 * static_cast<Eigen::Index>(b)) =
          c.H.block<15, 15>(15 * order[a], 15 * order[b]);
  }
  const gb::SchurComplement sc = gb::schur_complement(D, de, 15);
  ASSERT_EQ(sc.regularized, expect_regularized);

  auto hm = std::make_unique<be_system>();
  ASSERT_EQ(band_from_dense(*hm, c.H, c.e, kSlots), 0);
  for (int s = 0; s < kSlots; ++s) hm->touched[s] = s != kGap;
  std::vector<be_state> x(kBeHorizon);
  for (int s = 0; s < kBeHorizon; ++s) {
    x[static_cast<std::size_t>(s)] = be_state{};
    x[static_cast<std::size_t>(s)].p[0] = s;  // identifies the keyframe
  }
  auto prior = std::make_unique<bk::prior_store<double, kBeAge>>();
  const bk::marg_report r = bk::marginalize_oldest(*hm, kBeHorizon, x.data(), *prior);
  EXPECT_EQ(r.kept, static_cast<int>(keep.size()));
  EXPECT_EQ(r.regularized, expect_regularized ? 1 : 0);

  // The kernel's prior over slots s - 1, gathered in golden's kept order.
  const int kq = 15 * static_cast<int>(keep.size());
  Eigen::MatrixXd Hk = Eigen::MatrixXd::Zero(kq, kq);
  Eigen::VectorXd ek(kq);
  for (std::size_t a = 0; a < keep.size(); ++a) {
    const int sa = keep[a] - 1;
    EXPECT_TRUE(prior->sys.touched[sa]);
    EXPECT_EQ(prior->lin[sa].p[0], keep[a]);
    for (int r2 = 0; r2 < 15; ++r2)
      ek(15 * static_cast<Eigen::Index>(a) + r2) = prior->sys.e[15 * sa + r2];
    for (std::size_t b = 0; b < keep.size(); ++b) {
      const int sb = keep[b] - 1;
      for (int r2 = 0; r2 < 15; ++r2)
        for (int c2 = 0; c2 < 15; ++c2)
          Hk(15 * static_cast<Eigen::Index>(a) + r2, 15 * static_cast<Eigen::Index>(b) + c2) =
              bk::band_get(prior->sys, sa, r2, sb, c2);
    }
  }
  EXPECT_FALSE(prior->sys.touched[kGap - 1]);
  const double eH = rel_fro(Hk, sc.H), ee = rel_fro(ek, sc.e);
  std::printf("%s: prior on %d keyframes, relative error H %.1e, e %.1e\n",
              expect_regularized ? "indefinite H_00 (regularized)" : "positive definite H_00",
              r.kept, eH, ee);
  EXPECT_LE(eH, 1e-9);
  EXPECT_LE(ee, 1e-9);
}

TEST(BeMarginalize, SchurComplementAsGolden) { check(make_case(3, false), false); }

TEST(BeMarginalize, RegularizedAsGolden) { check(make_case(4, true), true); }

}  // namespace
