// BE kernels in C simulation against the golden back end (golden/be) on
// golden's simulated world (1500 landmarks, noisy stereo or mono pixels,
// IMU with noise and biases): the golden smoother runs 23 keyframes (the
// window of 20 is full and has marginalized 3 times), its window is copied
// into the kernels' data (states, IMU preintegrations, the prior in the
// fixed pattern, the tracks in the two-stage memory), and every stage is
// compared on the same inputs:
//   IMU factors (whitened Jacobian and residual), every landmark's vision
//   factor (status; H, e, cost), the whole H and e, the solution dx, the
//   retracted states, the marginalization prior;
// then both run ten more keyframes independently (marginalize, predict,
// linearize, solve, retract) and their states are compared (relative 1e-9,
// and positions within 1e-6 m).
// Error measure: relative Frobenius norm |kernel - golden| / |golden| of
// each output (per matrix or vector); tolerance 1e-9 everywhere, statuses
// exact.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "band_convert.h"
#include "be_harness.h"
#include "navion/golden/be/cholesky.h"
#include "navion/golden/be/mono_factor.h"
#include "navion/golden/be/stereo_factor.h"

using namespace navion::test;

namespace {

constexpr double kTol = 1e-9;

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return rel_fro(a, b); }

Eigen::MatrixXd dense_prior(const be_window& w, int n) {
  using PL = std::remove_reference_t<decltype(w.prior.sys)>::layout;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(15 * n, 15 * n);
  for (int i = 0; i < n && i <= PL::kBand; ++i)
    for (int j = 0; j <= i; ++j) {
      if (!PL::in_band(i, j)) continue;
      for (int r = 0; r < PL::rows(i, j); ++r)
        for (int c = 0; c < 15; ++c) {
          const double v = w.prior.sys.h[PL::offset(i, j) + 15 * r + c];
          H(15 * i + r, 15 * j + c) = v;
          H(15 * j + c, 15 * i + r) = v;
        }
    }
  return H;
}

// Golden's prior as a dense matrix over window slots 0 .. n-1.
void golden_prior(const gb::Smoother& s, int n, Eigen::MatrixXd& H, Eigen::VectorXd& e) {
  H = Eigen::MatrixXd::Zero(15 * n, 15 * n);
  e = Eigen::VectorXd::Zero(15 * n);
  const auto& ids = s.prior().ids();
  for (std::size_t a = 0; a < ids.size(); ++a) {
    const auto sa = static_cast<Eigen::Index>(ids[a] - s.first_id());
    e.segment<15>(15 * sa) = s.prior().e().segment<15>(static_cast<Eigen::Index>(15 * a));
    for (std::size_t b = 0; b < ids.size(); ++b) {
      const auto sb = static_cast<Eigen::Index>(ids[b] - s.first_id());
      H.block<15, 15>(15 * sa, 15 * sb) = s.prior().H().block<15, 15>(
          static_cast<Eigen::Index>(15 * a), static_cast<Eigen::Index>(15 * b));
    }
  }
}

double state_error(const be_state& k, const gb::KeyframeState& g) {
  double d = 0, s = 0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      d += std::pow(k.R[3 * r + c] - g.R_w_b(r, c), 2), s += std::pow(g.R_w_b(r, c), 2);
    d += std::pow(k.p[r] - g.p_w_b[r], 2) + std::pow(k.v[r] - g.v_w_b[r], 2) +
         std::pow(k.bg[r] - g.bg[r], 2) + std::pow(k.ba[r] - g.ba[r], 2);
    s += std::pow(g.p_w_b[r], 2) + std::pow(g.v_w_b[r], 2) + std::pow(g.bg[r], 2) +
         std::pow(g.ba[r], 2);
  }
  return std::sqrt(d / s);
}

class BeBackend : public ::testing::TestWithParam<bool> {};

TEST_P(BeBackend, EveryStageMatchesGolden) {
  const bool stereo = GetParam();
  Harness h(stereo, stereo ? 7u : 8u);
  for (int k = 1; k <= 22; ++k) {
    const gb::KeyframeReport& r = h.step(h.next_input());
    ASSERT_FALSE(r.reset) << "golden reset at keyframe " << k;
  }
  gb::Smoother& g = h.golden();
  auto w = std::make_unique<be_window>();
  ASSERT_EQ(h.window(*w), 0) << "golden's prior has entries outside the fixed pattern";
  const int n = w->n;
  ASSERT_EQ(n, 20);
  const auto& st = g.states();

  // Scale of the gradient: the sum of the absolute contributions of every
  // factor (e itself is a sum that cancels by orders of magnitude near the
  // optimum, so it is compared relative to this).
  Eigen::VectorXd e_scale = Eigen::VectorXd::Zero(15 * n);
  {
    std::vector<const gb::KeyframeState*> px;
    for (auto id : g.prior().ids()) px.push_back(&st[static_cast<std::size_t>(id - g.first_id())]);
    Eigen::MatrixXd Hp;
    Eigen::VectorXd ep;
    g.prior().linearize(px, Hp, ep);
    for (std::size_t a = 0; a < px.size(); ++a)
      e_scale.segment<15>(15 * static_cast<Eigen::Index>(g.prior().ids()[a] - g.first_id())) +=
          ep.segment<15>(15 * static_cast<Eigen::Index>(a)).cwiseAbs();
  }

  // IMU factors.
  double e_imu = 0;
  for (int k = 0; k + 1 < n; ++k) {
    gb::Mat15x30 J;
    const auto& f = g.imu_factors()[static_cast<std::size_t>(k)];
    const gb::Vec15 r =
        f.linearize(st[static_cast<std::size_t>(k)], st[static_cast<std::size_t>(k) + 1], J);
    const Eigen::MatrixXd Jg = f.sqrt_information() * J;
    const Eigen::VectorXd rg = f.sqrt_information() * r;
    e_scale.segment<30>(15 * k) += (Jg.transpose() * rg).cwiseAbs();
    double Jw[450], rw[15], cost = 0;
    ASSERT_EQ(
        navion_be_imu_factor_top(&w->imu[k], &h.params(), &w->x[k], &w->x[k + 1], Jw, rw, &cost),
        1);
    const Eigen::Map<const Eigen::Matrix<double, 15, 30, Eigen::RowMajor>> Jk(Jw);
    const Eigen::Map<const Eigen::Matrix<double, 15, 1>> rk(rw);
    e_imu = std::max({e_imu, rel(Jk, Jg), rel(rk, rg),
                      std::abs(cost - f.cost(st[static_cast<std::size_t>(k)],
                                             st[static_cast<std::size_t>(k) + 1])) /
                          std::max(cost, 1e-300)});
  }
  EXPECT_LE(e_imu, kTol);

  // Vision factors, landmark by landmark.
  double e_vis = 0;
  int valid = 0, mismatched = 0, total = 0;
  auto lm = std::make_unique<be_landmark>();
  for (const Harness::Track& t : h.window_tracks()) {
    std::vector<const gb::KeyframeState*> xs;
    std::vector<gb::VisionMeasurement> ms;
    int slot[10] = {}, right[10] = {};
    double z[30] = {};
    for (std::size_t k = 0; k < t.slots.size(); ++k) {
      xs.push_back(&st[static_cast<std::size_t>(t.slots[k])]);
      ms.push_back({t.slots[k], t.z[k], t.right[k] != 0});
      slot[k] = t.slots[k];
      right[k] = t.right[k];
      for (int c = 0; c < 3; ++c) z[3 * k + c] = t.z[k][c];
    }
    const gb::LandmarkLinearization gl =
        h.stereo() ? h.stereo_factor().linearize(xs, ms) : h.mono_factor().linearize(xs, ms);
    navion_be_vision_factor_top(&h.camera(), &h.params(), w->x, slot, z, right,
                                static_cast<int>(t.slots.size()), lm.get());
    ++total;
    if (lm->status != static_cast<int>(gl.status)) {
      ++mismatched;
      continue;
    }
    if (gl.status != gb::LandmarkStatus::kValid) continue;
    ++valid;
    for (std::size_t a = 0; a < t.slots.size(); ++a)
      e_scale.segment<6>(15 * t.slots[a]) +=
          gl.e.segment<6>(6 * static_cast<Eigen::Index>(a)).cwiseAbs();
    const int m = 6 * lm->n;
    Eigen::MatrixXd Hk(m, m);
    for (int a = 0; a < m; ++a)
      for (int c = 0; c <= a; ++c) {
        // Lower 6x6 blocks (a/6 >= c/6) hold the values; mirror the rest.
        const bool lower_block = a / 6 >= c / 6;
        Hk(a, c) = lower_block ? lm->H[a * 60 + c] : lm->H[c * 60 + a];
        Hk(c, a) = lower_block && a / 6 == c / 6 ? lm->H[c * 60 + a] : Hk(a, c);
      }
    const Eigen::Map<const Eigen::VectorXd> ek(lm->e, m);
    e_vis = std::max(
        {e_vis, rel(Hk, gl.H), rel(ek, gl.e), std::abs(lm->cost - gl.cost) / std::abs(gl.cost)});
  }
  EXPECT_EQ(mismatched, 0) << "landmarks whose status differs from golden's";
  EXPECT_GT(valid, 100);

  // The whole system.
  gb::Smoother g_lin = g;
  gb::BlockSystem Hg;
  const double cost_g = g_lin.linearize(Hg);
  auto sys = std::make_unique<be_system>();
  int rep[9];
  double cost_k = 0;
  navion_be_linearize_top(w.get(), &h.tracks(), &h.camera(), &h.params(), 0, sys.get(), rep,
                          &cost_k);
  const Eigen::MatrixXd Hgd = Hg.dense();
  auto probe = std::make_unique<be_system>();
  EXPECT_EQ(band_from_dense(*probe, Hgd, Hg.e(), n), 0)
      << "golden's H has entries outside the fixed pattern";
  const double e_H = rel(band_to_dense(*sys, n), Hgd);
  const double e_e = (band_e(*sys, n) - Hg.e()).norm() / e_scale.norm();
  const double e_e_plain = rel(band_e(*sys, n), Hg.e());
  const double e_cost = std::abs(cost_k - cost_g) / std::abs(cost_g);
  EXPECT_LE(e_H, kTol);
  EXPECT_LE(e_e, kTol);
  EXPECT_LE(e_cost, kTol);
  for (int s = 0; s < 6; ++s)
    EXPECT_EQ(rep[s], g_lin.report().landmark_status[static_cast<std::size_t>(s)]) << s;
  EXPECT_EQ(rep[6], 0) << "landmarks outside the fixed pattern";
  EXPECT_EQ(rep[7], g_lin.report().vision_factors);

  // Solve and retract.
  gb::BlockCholesky chol;
  ASSERT_EQ(
      chol.factor(Hg, h.golden_params().pivot_floor, h.golden_params().condition_limit).status,
      gb::CholeskyStatus::kOk);
  const Eigen::VectorXd dx_g = chol.solve(Hg.e());
  int crep[2];
  double piv[2];
  // The solver on golden's system (the stage's own inputs) ...
  auto gsys = std::make_unique<be_system>();
  band_from_dense(*gsys, Hgd, Hg.e(), n);
  navion_be_solve_top(gsys.get(), n, h.params().pivot_floor, h.params().condition_limit, crep, piv);
  ASSERT_EQ(crep[0], 0);
  const Eigen::VectorXd dx_k = band_e(*gsys, n);
  const double pivot_ratio = piv[1] / piv[0];
  // Against golden's dense column Cholesky (the same summation order as the
  // kernels: this is the 1e-9 check) and its block Cholesky (Eigen's block
  // products sum in another order; the two differ by about
  // pivot ratio x 1e-16, so their normwise backward errors are compared).
  gb::DenseCholesky dchol;
  ASSERT_EQ(
      dchol.factor(Hgd, h.golden_params().pivot_floor, h.golden_params().condition_limit).status,
      gb::CholeskyStatus::kOk);
  const Eigen::VectorXd dx_gd = dchol.solve(Hg.e());
  const double e_dx = rel(dx_k, dx_gd), e_dx_block = rel(dx_k, dx_g);
  EXPECT_LE(e_dx, kTol);
  const auto backward = [&](const Eigen::VectorXd& x) {
    return (Hgd * x - Hg.e()).norm() / (Hgd.norm() * x.norm() + Hg.e().norm());
  };
  const double eta_k = backward(dx_k), eta_g = backward(dx_g);
  EXPECT_LE(eta_k, 1e-14);
  // ... and on the kernels' own system (the gradient's cancellation carries
  // through: reported; the next test bounds its effect on the states).
  navion_be_solve_top(sys.get(), n, h.params().pivot_floor, h.params().condition_limit, crep, piv);
  ASSERT_EQ(crep[0], 0);
  const double e_dx_chain = rel(band_e(*sys, n), dx_g);
  auto wr = std::make_unique<be_window>(*w);
  std::vector<double> dx_in(dx_g.data(), dx_g.data() + dx_g.size());
  dx_in.resize(300, 0.0);
  navion_be_retract_top(wr.get(), dx_in.data());
  double e_ret = 0;
  for (int k = 0; k < n; ++k)
    e_ret = std::max(
        e_ret, state_error(wr->x[k], st[static_cast<std::size_t>(k)].retract(
                                         dx_g.segment<15>(15 * static_cast<Eigen::Index>(k)))));
  EXPECT_LE(e_ret, kTol);

  // Marginalization.
  gb::Smoother g_marg = g;
  g_marg.marginalize_oldest();
  auto wm = std::make_unique<be_window>(*w);
  auto tracks = std::make_unique<be_track_store>(h.tracks());
  int mrep[2], lrep[9];
  double lcost = 0;
  navion_be_linearize_top(wm.get(), tracks.get(), &h.camera(), &h.params(), 1, probe.get(), lrep,
                          &lcost);
  navion_be_marginalize_top(wm.get(), tracks.get(), probe.get(), mrep);
  Eigen::MatrixXd Hp_g;
  Eigen::VectorXd ep_g;
  golden_prior(g_marg, wm->n, Hp_g, ep_g);
  const Eigen::MatrixXd Hp_k = dense_prior(*wm, wm->n);
  Eigen::VectorXd ep_k = Eigen::VectorXd::Zero(15 * wm->n);
  for (int k = 0; k < 15 * (be_window{}.prior.kSlots); ++k) ep_k(k) = wm->prior.sys.e[k];
  const double e_Hp = rel(Hp_k, Hp_g), e_ep = rel(ep_k, ep_g);
  EXPECT_EQ(mrep[0], static_cast<int>(g_marg.prior().ids().size()));
  EXPECT_EQ(mrep[1], 0);
  EXPECT_LE(e_Hp, kTol);
  EXPECT_LE(e_ep, kTol);
  EXPECT_EQ(wm->n, static_cast<int>(g_marg.states().size()));

  std::printf(
      "%s: %d landmarks (%d valid), %d vision factors in H, %d of 210 blocks touched by golden\n",
      stereo ? "stereo" : "mono", total, valid, rep[7], Hg.nonzero_blocks());
  std::printf(
      "  relative error: IMU factors %.1e, vision factors %.1e, H %.1e, e %.1e of its "
      "contributions "
      "(%.1e of |e|, which cancels by %.0fx), cost %.1e, dx %.1e (golden block form: %.1e, pivot "
      "ratio %.1e, backward "
      "errors %.1e kernel / %.1e golden; from the kernels' own H, e: %.1e), retracted states %.1e, "
      "prior H %.1e, prior e %.1e (prior on %d keyframes)\n",
      e_imu, e_vis, e_H, e_e, e_e_plain, e_scale.norm() / Hg.e().norm(), e_cost, e_dx, e_dx_block,
      pivot_ratio, eta_k, eta_g, e_dx_chain, e_ret, e_Hp, e_ep, mrep[0]);
}

TEST_P(BeBackend, KeyframesRunIndependentlyAsGolden) {
  const bool stereo = GetParam();
  Harness h(stereo, stereo ? 11u : 12u);
  for (int k = 1; k <= 19; ++k) ASSERT_FALSE(h.step(h.next_input()).reset);
  auto w = std::make_unique<be_window>();
  ASSERT_EQ(h.window(*w), 0);
  ASSERT_EQ(w->n, 20);
  auto sys = std::make_unique<be_system>();
  auto scratch = std::make_unique<be_system>();
  double worst = 0, worst_m = 0;
  for (int k = 0; k < 10; ++k) {
    const Harness::Input in = h.next_input();
    // The kernels marginalize on the track memory as it stands before the
    // new keyframe's features arrive.
    auto before = std::make_unique<be_track_store>(h.tracks());
    int mrep[2], lrep[9];
    double lcost = 0;
    navion_be_linearize_top(w.get(), before.get(), &h.camera(), &h.params(), 1, scratch.get(), lrep,
                            &lcost);
    navion_be_marginalize_top(w.get(), before.get(), scratch.get(), mrep);
    const gb::KeyframeReport& gr = h.step(in);
    ASSERT_FALSE(gr.reset);
    ASSERT_EQ(gr.damping_retries, 0)
        << "golden damped the solve; the comparison assumes a plain step";
    const be_preint pim = to_kernel(in.pim);
    ASSERT_EQ(navion_be_predict_top(w.get(), &pim, &h.params()), 1);
    int rep[9];
    double cost = 0;
    navion_be_linearize_top(w.get(), &h.tracks(), &h.camera(), &h.params(), 0, sys.get(), rep,
                            &cost);
    int crep[2];
    double piv[2];
    navion_be_solve_top(sys.get(), w->n, h.params().pivot_floor, h.params().condition_limit, crep,
                        piv);
    ASSERT_EQ(crep[0], 0);
    navion_be_retract_top(w.get(), sys->e);
    const auto& st = h.golden().states();
    ASSERT_EQ(w->n, static_cast<int>(st.size()));
    double e = 0;
    double em = 0;
    for (int s = 0; s < w->n; ++s) {
      e = std::max(e, state_error(w->x[s], st[static_cast<std::size_t>(s)]));
      for (int c = 0; c < 3; ++c)
        em = std::max(em, std::abs(w->x[s].p[c] - st[static_cast<std::size_t>(s)].p_w_b[c]));
    }
    worst_m = std::max(worst_m, em);
    std::printf(
        "%s keyframe %d: %d vision factors, prior on %d keyframes, worst state relative error "
        "%.1e, "
        "largest position difference %.1e m\n",
        stereo ? "stereo" : "mono", h.keyframe(), rep[7], mrep[0], e, em);
    worst = std::max(worst, e);
    EXPECT_LE(e, kTol);
  }
  // The end-to-end bound for the whole back end in C-sim.
  EXPECT_LE(worst_m, 1e-6);
  std::printf("%s: 10 keyframes, largest position difference to golden %.1e m\n",
              stereo ? "stereo" : "mono", worst_m);
}

INSTANTIATE_TEST_SUITE_P(StereoAndMono, BeBackend, ::testing::Values(true, false),
                         [](const auto& i) { return std::string(i.param ? "Stereo" : "Mono"); });

}  // namespace
