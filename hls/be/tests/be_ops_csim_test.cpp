// Operation counts of the BE kernels, with the kernels instantiated on an
// arithmetic-counting scalar (counted.h): the same template source as the
// double C-sim. Checked exactly against independent counts:
//  - dense Cholesky and substitution: the closed forms (m^3 - m)/6
//    multiplications, m(m-1)/2 divisions, m square roots (plus one
//    multiplication per pivot test and one division for the pivot ratio); m(m-1)
//    multiplications and 2m divisions for the two substitutions;
//  - band Cholesky and substitution: an element-by-element enumeration of
//    the fixed pattern of L (multiplications of row pairs over shared
//    structural nonzeros, one division per off-diagonal entry, one square
//    root per column; two multiplications per off-diagonal entry for the
//    substitutions).
// Printed figures: per keyframe at horizon 20, 200 features, track age 10
// (golden's simulated world) split into linearization, solve,
// marginalization and retraction; band against dense solver at horizons 5,
// 10, 15, 20; memory bits of every array against the paper's Table IV.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "band_convert.h"
#include "be_harness.h"
#include "counted.h"

using namespace navion::test;
namespace bk = navion::kernels::be;

namespace {

using C = counted;
using csys = bk::band_system<C, kBeHorizon, kBeAge>;
using cwin = bk::be_window<C, kBeHorizon, kBeAge>;
using PL = be_system::layout;

static_assert(sizeof(C) == sizeof(double));

template <class To, class From>
std::unique_ptr<To> as_counted(const From& f) {
  static_assert(sizeof(To) == sizeof(From));
  auto t = std::make_unique<To>();
  std::memcpy(static_cast<void*>(t.get()), static_cast<const void*>(&f), sizeof(To));
  return t;
}

op_counts measure(const auto& fn) {
  counts() = op_counts{};
  fn();
  return counts();
}

// Is L(a, b), a >= b, structurally nonzero in the fixed pattern of n keyframes?
bool in_pattern(int a, int b) {
  const int i = a / 15, r = a % 15, j = b / 15, c = b % 15;
  if (a < b || !PL::in_band(i, j) || r >= PL::rows(i, j)) return false;
  return i != j || r >= c;
}

struct Expected {
  std::int64_t mul = 0, div = 0, sqrt = 0, solve_mul = 0, solve_div = 0;
};

Expected band_reference(int n) {
  const int m = 15 * n;
  Expected x;
  for (int b = 0; b < m; ++b) {
    ++x.sqrt;
    if (b % 15 == 0) x.div += 15;  // the reciprocals of block column b / 15's pivots
    for (int q = 0; q < b; ++q) x.mul += in_pattern(b, q);  // the pivot
    for (int a = b + 1; a < m; ++a) {
      if (!in_pattern(a, b)) continue;
      // Inside the diagonal block divided by the pivot, below it multiplied by its reciprocal.
      if (a / 15 == b / 15) {
        ++x.div;
      } else {
        ++x.mul;
      }
      x.solve_mul += 2;
      for (int q = 0; q < b; ++q) x.mul += in_pattern(a, q) && in_pattern(b, q);
    }
  }
  x.solve_div = 2 * m;
  return x;
}

struct SolverOps {
  op_counts band_factor, band_solve, dense_factor, dense_solve;
};

// A positive definite H in the pattern (diagonally dominant).
SolverOps solver_ops(int n) {
  auto s = std::make_unique<be_system>();
  bk::band_clear(*s);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - PL::kBand); j <= i; ++j)
      for (int r = 0; r < PL::rows(i, j); ++r)
        for (int c = 0; c < 15; ++c)
          s->h[PL::offset(i, j) + 15 * r + c] =
              (i == j && r == c) ? 1000.0 : 0.01 * ((r + c + i + j) % 7 - 3);
  for (int k = 0; k < 15 * n; ++k) s->e[k] = 1.0;
  const Eigen::MatrixXd Hd = band_to_dense(*s, n);
  auto cs = as_counted<csys>(*s);
  SolverOps o;
  o.band_factor =
      measure([&] { EXPECT_EQ(bk::band_cholesky<C>(*cs, n, C(1e-12), C(1e14)).status, 0); });
  o.band_solve = measure([&] { bk::band_solve<C>(*cs, n, cs->e); });
  const int m = 15 * n;
  std::vector<C> A(static_cast<std::size_t>(m) * m), x(static_cast<std::size_t>(m), C(1.0));
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < m; ++c) A[static_cast<std::size_t>(r) * m + c] = Hd(r, c);
  o.dense_factor =
      measure([&] { EXPECT_EQ(bk::dense_cholesky<C>(A.data(), m, C(1e-12), C(1e14)).status, 0); });
  o.dense_solve = measure([&] { bk::dense_solve<C>(A.data(), m, x.data()); });
  return o;
}

TEST(BeOps, SolverCountsMatchTheirReferences) {
  std::printf(
      "horizon | band factor+solve: mul div sqrt | dense factor+solve: mul div sqrt | dense/band "
      "flops\n");
  for (int n : {5, 10, 15, 20}) {
    const SolverOps o = solver_ops(n);
    const std::int64_t m = 15 * n;
    // Plus, in both forms, one multiplication per pivot test (floor x
    // |diagonal|) and one division for the pivot ratio.
    EXPECT_EQ(o.dense_factor.mul, (m * m * m - m) / 6 + m);
    EXPECT_EQ(o.dense_factor.div, m * (m - 1) / 2 + 1);
    EXPECT_EQ(o.dense_factor.sqrt, m);
    EXPECT_EQ(o.dense_solve.mul, m * (m - 1));
    EXPECT_EQ(o.dense_solve.div, 2 * m);
    const Expected b = band_reference(n);
    EXPECT_EQ(o.band_factor.mul, b.mul + m) << n;
    EXPECT_EQ(o.band_factor.div, b.div + 1) << n;
    EXPECT_EQ(o.band_factor.sqrt, b.sqrt) << n;
    EXPECT_EQ(o.band_solve.mul, b.solve_mul) << n;
    EXPECT_EQ(o.band_solve.div, b.solve_div) << n;
    const double ratio = static_cast<double>(o.dense_factor.flops() + o.dense_solve.flops()) /
                         static_cast<double>(o.band_factor.flops() + o.band_solve.flops());
    std::printf("%7d | %9lld %6lld %4lld | %9lld %6lld %4lld | %.2f\n", n,
                static_cast<long long>(o.band_factor.mul) + o.band_solve.mul,
                static_cast<long long>(o.band_factor.div) + o.band_solve.div,
                static_cast<long long>(o.band_factor.sqrt),
                static_cast<long long>(o.dense_factor.mul) + o.dense_solve.mul,
                static_cast<long long>(o.dense_factor.div) + o.dense_solve.div,
                static_cast<long long>(o.dense_factor.sqrt), ratio);
  }
}

void print_ops(const char* what, const op_counts& c) {
  std::printf("  %-34s mul %9lld  add %9lld  div %6lld  sqrt %5lld  cmp %6lld\n", what,
              static_cast<long long>(c.mul), static_cast<long long>(c.add),
              static_cast<long long>(c.div), static_cast<long long>(c.sqrt),
              static_cast<long long>(c.cmp));
}

TEST(BeOps, PerKeyframeAtTheMaximumConfiguration) {
  Harness h(true, 21u, 200, 10);
  for (int k = 1; k <= 22; ++k) ASSERT_FALSE(h.step(h.next_input()).reset);
  auto w = std::make_unique<be_window>();
  ASSERT_EQ(h.window(*w), 0);
  ASSERT_EQ(w->n, 20);
  auto cw = as_counted<cwin>(*w);
  auto cs = std::make_unique<csys>();
  auto lm = std::make_unique<bk::landmark_lin<C, kBeAge>>();
  bk::vision_camera cam = h.camera();
  bk::lin_report<C> rep{};
  const op_counts lin = measure(
      [&] { rep = bk::linearize_window(*cw, h.tracks(), cam, h.params(), false, *cs, *lm); });
  const op_counts fac =
      measure([&] { EXPECT_EQ(bk::band_cholesky<C>(*cs, 20, C(1e-12), C(1e14)).status, 0); });
  const op_counts sol = measure([&] { bk::band_solve<C>(*cs, 20, cs->e); });
  std::vector<C> dx(cs->e, cs->e + 300);
  auto cm = std::make_unique<csys>();
  bk::prior_store<C, kBeAge> prior_out;
  const op_counts mlin =
      measure([&] { bk::linearize_window(*cw, h.tracks(), cam, h.params(), true, *cm, *lm); });
  const op_counts msc = measure([&] { bk::marginalize_oldest(*cm, 20, cw->x, prior_out); });
  const op_counts ret = measure([&] { bk::retract_window<C, kBeHorizon>(cw->x, 20, dx.data()); });
  // Linearization by factor kind.
  const op_counts prior = measure([&] {
    bk::band_clear(*cs);
    bk::prior_linearize(cw->prior, cw->x, *cs);
  });
  op_counts imu{};
  {
    counts() = op_counts{};
    for (int k = 0; k < 19; ++k) {
      C U[225], Jw[450], rw[15];
      bk::imu_sqrt_information(cw->imu[k], C(h.params().gyro_random_walk),
                               C(h.params().accel_random_walk), U);
      bk::imu_linearize(cw->imu[k], U, C(h.params().gravity), cw->x[k], cw->x[k + 1], Jw, rw);
      bk::imu_accumulate(*cs, k, Jw, rw);
    }
    imu = counts();
  }
  std::printf(
      "per keyframe, horizon 20, up to 200 features, track age 10 (stereo, %d vision factors, %d "
      "landmarks with one observation, %d rejected):\n",
      rep.vision_factors, rep.status[1],
      rep.status[2] + rep.status[3] + rep.status[4] + rep.status[5]);
  print_ops("linearization", lin);
  print_ops("  of which the prior", prior);
  print_ops("  of which 19 IMU factors", imu);
  print_ops("solve: band Cholesky", fac);
  print_ops("solve: substitutions", sol);
  print_ops("marginalization: its factors", mlin);
  print_ops("marginalization: Schur complement", msc);
  print_ops("retraction", ret);
  const std::int64_t total =
      lin.flops() + fac.flops() + sol.flops() + mlin.flops() + msc.flops() + ret.flops();
  std::printf("  total %lld floating-point operations (mul + add + div + sqrt)\n",
              static_cast<long long>(total));
  EXPECT_GT(rep.vision_factors, 300);
  EXPECT_EQ(rep.status[6], 0);
}

TEST(BeOps, MemoryBits) {
  using TL = be_track_store;
  const long h_bits = 64L * PL::kSize, e_bits = 64L * 300;
  const long dense_h = 64L * 300 * 300, lower_h = 64L * 300 * 301 / 2;
  const long states = 20L * 21 * 64;
  // Per IMU factor the back end reads dR, dv, dp, the five bias Jacobians,
  // the 9x9 covariance, T and the bias point: 9+3+3+45+81+1+6 doubles.
  const long imu = 19L * (9 + 3 + 3 + 45 + 81 + 1 + 6) * 64;
  const long prior = 64L * (bk::band_layout<9, 10>::kSize + 9 * 15 + 9 * 21);
  const long tracks = TL::bits_sparse() + TL::bits_dense() + TL::bits_free_list();
  // A landmark's scratch while its Schur complement streams into H
  // (band_sink): F^T, its copy, C and C A^-1 in rows of four words per
  // observation (24 each), E (9) and the whitened residual (3) per
  // observation.
  const long landmark = 64L * 10 * (4 * 24 + 9 + 3);
  std::printf(
      "memory (bits; kB = 1024 bytes, as the paper's Table IV: 40,000 x 197 bits = 962 kB):\n");
  std::printf(
      "  linear solver: H/L fixed pattern %ld words = %ld bits + e %ld = %.1f kB "
      "(dense 300x300 %.1f kB, its triangle %.1f kB; Table IV 163.5 kB after, 882.4 before)\n",
      static_cast<long>(PL::kSize), h_bits, e_bits, (h_bits + e_bits) / 8192.0, dense_h / 8192.0,
      lower_h / 8192.0);
  std::printf(
      "  factor graph: track memory %.1f kB (pointers %.1f, observations %.1f, free list %.1f), "
      "IMU factors "
      "%.1f kB, prior %.1f kB, landmark scratch %.1f kB: %.1f kB (Table IV 205.6 kB)\n",
      tracks / 8192.0, TL::bits_sparse() / 8192.0, TL::bits_dense() / 8192.0,
      TL::bits_free_list() / 8192.0, imu / 8192.0, prior / 8192.0, landmark / 8192.0,
      (tracks + imu + prior + landmark) / 8192.0);
  std::printf("  horizon states: 20 x 21 doubles = %.1f kB (Table IV 5.2 kB)\n", states / 8192.0);
  std::printf(
      "  track memory against one memory of 40,000 full observations (%.1f kB): %.2fx smaller\n",
      40000.0 * 197 / 8192.0, 40000.0 * 197 / tracks);
  // The pattern's share of the lower triangle (the paper: 38 %).
  long lower_words = 0, pattern_words = 0;
  for (int a = 0; a < 300; ++a)
    for (int b = 0; b <= a; ++b) {
      ++lower_words;
      pattern_words += in_pattern(a, b) || (a / 15 == b / 15);
    }
  std::printf("  pattern: %.1f %% of the lower triangle of H\n",
              100.0 * pattern_words / lower_words);
  EXPECT_EQ(PL::kSize, 20 * 225 + 19 * 225 + 116 * 90);
}

}  // namespace
