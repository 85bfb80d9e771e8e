// Band (fixed-pattern) and dense Cholesky kernels against golden's
// BlockCholesky and DenseCholesky on window-structured H (IMU blocks between
// neighbours, vision pose blocks up to age - 1 apart, a prior with the
// marginalization prior's pattern on the first age - 1 keyframes) at
// horizons 3, 10, 20. Relative Frobenius error of L and relative 2-norm
// error of the solution at most 1e-12 (kernels against each other and
// against golden); a non-positive pivot reported at golden's row; an
// ill-conditioned H reported as golden does.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "band_convert.h"
#include "navion/be/be_tops.h"
#include "navion/golden/be/cholesky.h"

namespace gb = navion::golden::be;
using namespace navion::tops;
using navion::test::band_from_dense;
using navion::test::band_to_dense;
using navion::test::rel_fro;

namespace {

Eigen::MatrixXd random(std::mt19937& rng, int r, int c, double s) {
  std::normal_distribution<double> g(0.0, s);
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = g(rng);
  return m;
}

// H = sum of J^T J over factors with the window's structure.
Eigen::MatrixXd window_h(int n, int age, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const int m = 15 * n;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m, m);
  for (int k = 0; k + 1 < n; ++k) {  // IMU
    const Eigen::MatrixXd J = random(rng, 15, 30, 1.0);
    H.block(15 * k, 15 * k, 30, 30) += J.transpose() * J;
  }
  std::uniform_int_distribution<int> start(0, n - 2), len(2, age);
  for (int l = 0; l < 40 * n; ++l) {  // vision: pose columns of up to age keyframes
    const int s = start(rng), cnt = std::min(len(rng), n - s);
    const Eigen::MatrixXd J = random(rng, 3 * cnt, 6 * cnt, 0.3);
    const Eigen::MatrixXd JJ = J.transpose() * J;
    for (int a = 0; a < cnt; ++a)
      for (int c = 0; c < cnt; ++c)
        H.block(15 * (s + a), 15 * (s + c), 6, 6) += JJ.block(6 * a, 6 * c, 6, 6);
  }
  // Prior: keyframe 0 in full and the poses of keyframes 1 .. age - 2, plus
  // an IMU-like full coupling of 0 and 1.
  const int p = std::min(n, age - 1);
  std::vector<int> cols;
  for (int v = 0; v < 15; ++v) cols.push_back(v);
  for (int k = 1; k < p; ++k)
    for (int v = 0; v < 6; ++v) cols.push_back(15 * k + v);
  const int q = static_cast<int>(cols.size());
  const Eigen::MatrixXd J = random(rng, q, q, 0.1);
  const Eigen::MatrixXd JJ = J.transpose() * J + Eigen::MatrixXd::Identity(q, q);
  for (int a = 0; a < q; ++a)
    for (int b = 0; b < q; ++b) H(cols[a], cols[b]) += JJ(a, b);
  return H;
}

struct Result {
  Eigen::MatrixXd L;
  Eigen::VectorXd x;
  int status, row;
};

Result band_run(const Eigen::MatrixXd& H, const Eigen::VectorXd& e, int n, double floor = 1e-12,
                double limit = 1e14) {
  auto sys = std::make_unique<be_system>();
  EXPECT_EQ(band_from_dense(*sys, H, e, n), 0) << "H has entries outside the fixed pattern";
  int rep[2];
  double piv[2];
  navion_be_solve_top(sys.get(), n, floor, limit, rep, piv);
  Result r{band_to_dense(*sys, n, true), navion::test::band_e(*sys, n), rep[0], rep[1]};
  return r;
}

Result dense_run(const Eigen::MatrixXd& H, const Eigen::VectorXd& e, int n, double floor = 1e-12,
                 double limit = 1e14) {
  const int m = 15 * n;
  std::vector<double> A(static_cast<std::size_t>(kBeDenseDim) * kBeDenseDim, 0.0),
      x(kBeDenseDim, 0.0);
  for (int r = 0; r < m; ++r) {
    x[static_cast<std::size_t>(r)] = e(r);
    for (int c = 0; c < m; ++c) A[static_cast<std::size_t>(r) * m + c] = H(r, c);
  }
  int rep[2];
  double piv[2];
  navion_be_dense_solve_top(A.data(), x.data(), n, floor, limit, rep, piv);
  Result out{Eigen::MatrixXd(m, m), Eigen::VectorXd(m), rep[0], rep[1]};
  for (int r = 0; r < m; ++r) {
    out.x(r) = x[static_cast<std::size_t>(r)];
    for (int c = 0; c < m; ++c) out.L(r, c) = A[static_cast<std::size_t>(r) * m + c];
  }
  return out;
}

TEST(BeCholesky, BandDenseAndGoldenAgree) {
  for (int n : {3, 10, 20}) {
    const Eigen::MatrixXd H = window_h(n, 10, static_cast<std::uint32_t>(n));
    std::mt19937 rng(100 + n);
    const Eigen::VectorXd e = random(rng, 15 * n, 1, 1.0);
    const gb::BlockSystem G = gb::BlockSystem::from_dense(H, e);
    gb::BlockCholesky gc;
    ASSERT_EQ(gc.factor(G).status, gb::CholeskyStatus::kOk);
    const Eigen::VectorXd xg = gc.solve(e);
    const Result b = band_run(H, e, n), d = dense_run(H, e, n);
    ASSERT_EQ(b.status, 0);
    ASSERT_EQ(d.status, 0);
    const double eLb = rel_fro(b.L, gc.L_dense()), eLd = rel_fro(d.L, b.L);
    const double exb = (b.x - xg).norm() / xg.norm(), exd = (d.x - b.x).norm() / b.x.norm();
    const double res = (H * b.x - e).norm() / e.norm();
    std::printf(
        "n = %2d: L band vs golden %.1e, dense vs band %.1e; x band vs golden %.1e, dense vs band "
        "%.1e; "
        "residual %.1e\n",
        n, eLb, eLd, exb, exd, res);
    EXPECT_LE(eLb, 1e-12);
    EXPECT_LE(eLd, 1e-12);
    EXPECT_LE(exb, 1e-12);
    EXPECT_LE(exd, 1e-12);
  }
}

TEST(BeCholesky, NonPositiveAndIllConditionedAsGolden) {
  const int n = 6;
  Eigen::MatrixXd H = window_h(n, 10, 9);
  const Eigen::VectorXd e = Eigen::VectorXd::Ones(15 * n);
  // Make row 40 dependent on the others: zero its pivot.
  Eigen::MatrixXd Hs = H;
  Hs.row(40).setZero();
  Hs.col(40).setZero();
  gb::BlockCholesky gc;
  const gb::CholeskyReport gr = gc.factor(gb::BlockSystem::from_dense(Hs, e));
  ASSERT_EQ(gr.status, gb::CholeskyStatus::kNotPositive);
  const Result b = band_run(Hs, e, n), d = dense_run(Hs, e, n);
  EXPECT_EQ(b.status, 1);
  EXPECT_EQ(d.status, 1);
  EXPECT_EQ(b.row, gr.failed_row);
  EXPECT_EQ(d.row, gr.failed_row);
  // A negative definite direction.
  Eigen::MatrixXd Hn = H;
  Hn(77, 77) = -1.0;
  const gb::CholeskyReport gn = gc.factor(gb::BlockSystem::from_dense(Hn, e));
  const Result bn = band_run(Hn, e, n);
  EXPECT_EQ(bn.status, 1);
  EXPECT_EQ(bn.row, gn.failed_row);
  // Ill-conditioned: one direction scaled down to 1e-16 of the rest.
  Eigen::MatrixXd Hi = H;
  Hi.row(20) *= 1e-8;
  Hi.col(20) *= 1e-8;
  const gb::CholeskyReport gi = gc.factor(gb::BlockSystem::from_dense(Hi, e));
  ASSERT_EQ(gi.status, gb::CholeskyStatus::kIllConditioned);
  EXPECT_EQ(band_run(Hi, e, n).status, 2);
  EXPECT_EQ(dense_run(Hi, e, n).status, 2);
  std::printf("not positive at row %d (golden %d); ill-conditioned, golden pivot ratio %.2e\n",
              b.row, gr.failed_row, gi.condition());
}

}  // namespace
