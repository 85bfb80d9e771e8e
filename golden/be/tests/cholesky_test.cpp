// Block-sparse Cholesky against the dense reference and Eigen's sparse
// (SimplicialLLT, SimplicialLDLT) and dense (LLT) Cholesky, on H with the
// window's structure: IMU blocks between neighbours, vision blocks on the
// poses of keyframes up to age - 1 apart, and a dense prior on the first ones.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "navion/golden/be/cholesky.h"

namespace {

using namespace navion::golden::be;

BlockSystem window_system(int n, int age, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const auto random = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = g(rng);
    return m;
  };
  BlockSystem H(n);
  for (int k = 0; k + 1 < n; ++k) {  // IMU
    const Eigen::MatrixXd J = random(15, 30);
    const Eigen::MatrixXd JJ = J.transpose() * J;
    H.block(k, k) += JJ.block(0, 0, 15, 15);
    H.block(k + 1, k) += JJ.block(15, 0, 15, 15);
    H.block(k + 1, k + 1) += JJ.block(15, 15, 15, 15);
  }
  std::uniform_int_distribution<int> start(0, n - 2), len(2, age);
  for (int l = 0; l < 40 * n; ++l) {  // vision, pose blocks only
    const int s = start(rng), m = std::min(len(rng), n - s);
    const Eigen::MatrixXd J = random(3 * m, 6 * m) * 0.3;
    const Eigen::MatrixXd JJ = J.transpose() * J;
    for (int a = 0; a < m; ++a)
      for (int c = 0; c <= a; ++c) H.add(s + a, 0, s + c, 0, JJ.block(6 * a, 6 * c, 6, 6));
  }
  const int p = std::min(n, age);  // prior
  const Eigen::MatrixXd J = random(15 * p, 15 * p) * 0.1;
  std::vector<int> slots;
  for (int k = 0; k < p; ++k) slots.push_back(k);
  H.add_dense(slots, J.transpose() * J + Eigen::MatrixXd::Identity(15 * p, 15 * p));
  for (int k = 0; k < H.dim(); ++k) H.e()(k) = g(rng);
  return H;
}

double rel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() / b.norm(); }

TEST(BlockCholesky, AgreesWithDenseAndEigen) {
  for (int n : {3, 10, 20}) {
    SCOPED_TRACE(n);
    const BlockSystem H = window_system(n, 10, static_cast<std::uint32_t>(n));
    const Eigen::MatrixXd Hd = H.dense();

    BlockCholesky block;
    const CholeskyReport rb = block.factor(H);
    ASSERT_EQ(rb.status, CholeskyStatus::kOk) << to_string(rb.status);
    DenseCholesky dense;
    const CholeskyReport rd = dense.factor(Hd);
    ASSERT_EQ(rd.status, CholeskyStatus::kOk);
    const Eigen::VectorXd xb = block.solve(H.e()), xd = dense.solve(H.e());

    const Eigen::SparseMatrix<double> S = Hd.sparseView();
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(S);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(S);
    ASSERT_EQ(llt.info(), Eigen::Success);
    ASSERT_EQ(ldlt.info(), Eigen::Success);
    const Eigen::VectorXd xl = llt.solve(H.e()), xldl = ldlt.solve(H.e()),
                          xe = Hd.llt().solve(H.e());

    EXPECT_LT(rel(xb, xe), 1e-9) << "block vs Eigen LLT";
    EXPECT_LT(rel(xd, xe), 1e-9) << "dense vs Eigen LLT";
    EXPECT_LT(rel(xl, xe), 1e-9) << "SimplicialLLT vs Eigen LLT";
    EXPECT_LT(rel(xldl, xe), 1e-9) << "SimplicialLDLT vs Eigen LLT";
    EXPECT_LT(rel(xb, xl), 1e-9) << "block vs SimplicialLLT";
    EXPECT_LT((Hd * xb - H.e()).norm() / H.e().norm(), 1e-9) << "residual of the block solve";
    const double dL =
        (block.L_dense() - dense.L()).cwiseAbs().maxCoeff() / dense.L().cwiseAbs().maxCoeff();
    EXPECT_LT(dL, 1e-10) << "L differs between block and dense";
    EXPECT_NEAR(rb.condition(), rd.condition(), 1e-6 * rd.condition());
  }
}

TEST(BlockCholesky, SkipsStructuralZerosAndKeepsTheBand) {
  const int n = 20, age = 10;
  const BlockSystem H = window_system(n, age, 5);
  BlockCholesky block;
  const CholeskyReport r = block.factor(H);
  ASSERT_EQ(r.status, CholeskyStatus::kOk);
  // Blocks farther apart than age - 1 are zero in H and stay zero in L.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      if (i - j >= age) {
        EXPECT_FALSE(H.nonzero(i, j)) << i << "," << j;
        EXPECT_FALSE(block.nonzero(i, j)) << "fill outside the band at " << i << "," << j;
      }
    }
  const Eigen::MatrixXd L = block.L_dense();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j + age <= i; ++j)
      EXPECT_EQ((L.block(15 * i, 15 * j, 15, 15).cwiseAbs().maxCoeff()), 0.0);
  EXPECT_GT(r.skipped_products, 0);
  long dense_products =
      0;  // a dense block algorithm: j products per block of column j, plus one solve
  for (int j = 0; j < n; ++j) dense_products += j + static_cast<long>(n - 1 - j) * (j + 1);
  EXPECT_LT(r.block_products, dense_products)
      << "performed " << r.block_products << " skipped " << r.skipped_products;
  std::printf("n=%d: %d of %d blocks of L nonzero, %ld block products performed, %ld skipped\n", n,
              r.nonzero_blocks_L, n * (n + 1) / 2, r.block_products, r.skipped_products);
}

TEST(BlockCholesky, DetectsNonPositiveAndIllConditioned) {
  BlockSystem H = window_system(6, 10, 9);
  BlockSystem bad = H;
  bad.block(3, 3)(4, 4) = -1.0;
  BlockCholesky block;
  DenseCholesky dense;
  CholeskyReport r = block.factor(bad);
  EXPECT_EQ(r.status, CholeskyStatus::kNotPositive);
  EXPECT_EQ(r.failed_row, 3 * 15 + 4);
  EXPECT_EQ(dense.factor(bad.dense()).status, CholeskyStatus::kNotPositive);
  // One variable nearly unconstrained: pivot ratio beyond the limit.
  BlockSystem weak = H;
  Eigen::MatrixXd D = weak.dense();
  D.row(20) *= 1e-8;
  D.col(20) *= 1e-8;
  weak = BlockSystem::from_dense(D, H.e());
  r = block.factor(weak, 1e-30, 1e12);
  EXPECT_EQ(r.status, CholeskyStatus::kIllConditioned) << "condition " << r.condition();
  EXPECT_EQ(dense.factor(D, 1e-30, 1e12).status, CholeskyStatus::kIllConditioned);
}

}  // namespace
