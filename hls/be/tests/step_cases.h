// The systems of the BE step tests (step_test.cpp against golden,
// step_cosim_test.cpp RTL against C-sim): golden's H and e of its window
// after four keyframes of golden's simulated stereo world (five keyframes),
// and variants that reach every branch of the damped step:
//   good            the window as it is: a good first step
//   damped          row/column 40 cleared (a zero pivot), and the same with
//                   a diagonal of -1e-5 there: not positive definite, then
//                   ill-conditioned, good after three damping retries
//   exhausted       a -1 on the diagonal at 62: not positive on every retry
//   implausible     e times 1e7: steps too large on every attempt
//   ill-conditioned one direction scaled by 1e-8
//   NaN in H        a NaN entry off the diagonal
//   NaN in e        the factorization succeeds, the step is not finite
//   n = 0           clamped to one keyframe
// and golden's damped step (Smoother::solve_step, golden/be/src/smoother.cpp,
// private there) written out on golden's own BlockSystem::damp and
// BlockCholesky, the reference of step_test.cpp.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "band_convert.h"
#include "be_harness.h"
#include "navion/golden/be/cholesky.h"
#include "navion/be/be_gn_step.h"

namespace navion::test {

struct StepCase {
  std::string label;
  Eigen::MatrixXd H;
  Eigen::VectorXd e;
  int n;  // passed to the kernel
  int m;  // keyframes filled
};

inline std::vector<StepCase> step_cases() {
  Eigen::MatrixXd H;
  Eigen::VectorXd e;
  golden_window_system(4, H, e);
  const int n = static_cast<int>(e.size()) / 15;
  std::vector<StepCase> out;
  out.push_back({"good", H, e, n, n});
  Eigen::MatrixXd Hz = H;
  Hz.row(40).setZero();
  Hz.col(40).setZero();
  Eigen::VectorXd ez = e;
  ez(40) = 0;
  out.push_back({"damped (zero pivot)", Hz, ez, n, n});
  Eigen::MatrixXd Hd = Hz;
  Hd(40, 40) = -1e-5;
  out.push_back({"damped (-1e-5 pivot)", Hd, ez, n, n});
  Eigen::MatrixXd Hn = H;
  Hn.row(62).setZero();
  Hn.col(62).setZero();
  Hn(62, 62) = -1.0;
  out.push_back({"exhausted (-1 pivot)", Hn, e, n, n});
  out.push_back({"implausible (e 1e7)", H, e * 1e7, n, n});
  Eigen::MatrixXd Hi = H;
  Hi.row(20) *= 1e-8;
  Hi.col(20) *= 1e-8;
  out.push_back({"ill-conditioned", Hi, e, n, n});
  Eigen::MatrixXd Hq = H;
  Hq(31, 16) = Hq(16, 31) = std::numeric_limits<double>::quiet_NaN();
  out.push_back({"NaN in H", Hq, e, n, n});
  Eigen::VectorXd eq = e;
  eq(50) = std::numeric_limits<double>::quiet_NaN();
  out.push_back({"NaN in e", H, eq, n, n});
  out.push_back({"n = 0", H, e, 0, 1});
  return out;
}

inline navion::kernels::be::step_params step_params_of(const gb::BeParams& p) {
  return {p.pivot_floor,     p.condition_limit,   p.damping_initial,   p.damping_factor,
          p.damping_retries, p.max_step_rotation, p.max_step_position, p.step_tolerance};
}

// Golden's damped step on H (n keyframes): the reason, failed row, pivots and
// step norms of every attempt, the damping of a good damped step, dx.
struct GoldenStep {
  bool ok = false;
  int attempts = 0;
  std::vector<int> reason, row;
  std::vector<double> min_pivot, max_pivot, rot, pos;
  double lambda = 0;
  Eigen::VectorXd dx;
};

inline GoldenStep golden_step(const Eigen::MatrixXd& H_dense, const Eigen::VectorXd& e,
                              const gb::BeParams& p) {
  namespace bk = navion::kernels::be;
  const gb::BlockSystem H = gb::BlockSystem::from_dense(H_dense, e);
  gb::BlockCholesky chol;
  GoldenStep g;
  double lambda = p.damping_initial;
  for (int attempt = 0; attempt <= p.damping_retries; ++attempt) {
    gb::BlockSystem D = H;
    if (attempt > 0) {
      D.damp(lambda, lambda);
      lambda *= p.damping_factor;
    }
    g.attempts = attempt + 1;
    const gb::CholeskyReport r = chol.factor(D, p.pivot_floor, p.condition_limit);
    g.row.push_back(r.failed_row);
    g.min_pivot.push_back(r.min_pivot);
    g.max_pivot.push_back(r.max_pivot);
    g.rot.push_back(0);
    g.pos.push_back(0);
    if (r.status == gb::CholeskyStatus::kNotPositive) {
      g.reason.push_back(bk::kStepNotPositive);
      continue;
    }
    if (r.status == gb::CholeskyStatus::kIllConditioned) {
      g.reason.push_back(bk::kStepIllConditioned);
      continue;
    }
    const Eigen::VectorXd dx = chol.solve(D.e());
    double rot = 0, pos = 0;
    for (int k = 0; k < H.blocks(); ++k) {
      rot = std::max(rot, dx.segment<3>(k * gb::kStateDim + gb::kRot).norm());
      pos = std::max(pos, dx.segment<3>(k * gb::kStateDim + gb::kPos).norm());
    }
    g.rot.back() = rot;
    g.pos.back() = pos;
    if (dx.allFinite() && rot <= p.max_step_rotation && pos <= p.max_step_position) {
      g.reason.push_back(bk::kStepGood);
      g.ok = true;
      g.dx = dx;
      if (attempt > 0) g.lambda = lambda / p.damping_factor;
      return g;
    }
    g.reason.push_back(bk::kStepImplausible);
  }
  return g;
}

}  // namespace navion::test
