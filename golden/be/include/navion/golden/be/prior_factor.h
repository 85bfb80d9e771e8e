// A Gaussian prior on some keyframes of the window, kept as the linear system
// it contributed at its linearization point x_lin (the marginalization prior
// of a fixed-lag smoother, and the prior on the first keyframe):
//   cost(x) = 0.5 d^T H d - e^T d + const,   d = [x_lin,k.local(x_k)]_k
// At x it adds J^T H J to H and J^T (e - H d) to e, with
// J = diag(Jr^-1(d_theta,k), I) the derivative of d in the retraction.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "navion/golden/be/state.h"

namespace navion::golden::be {

class LinearPrior {
 public:
  LinearPrior() = default;
  LinearPrior(std::vector<std::uint64_t> ids, std::vector<KeyframeState> lin, Eigen::MatrixXd H,
              Eigen::VectorXd e);

  // A prior x ~ N(x0, information^-1) on one keyframe.
  static LinearPrior on_state(std::uint64_t id, const KeyframeState& x0, const Mat15& information);

  bool empty() const { return ids_.empty(); }
  // Keyframe ids, in the block order of H.
  const std::vector<std::uint64_t>& ids() const { return ids_; }
  const std::vector<KeyframeState>& linearization_point() const { return lin_; }
  const Eigen::MatrixXd& H() const { return H_; }
  const Eigen::VectorXd& e() const { return e_; }

  // Contribution at x (x[k] is the keyframe ids()[k]); returns the cost.
  double linearize(const std::vector<const KeyframeState*>& x, Eigen::MatrixXd& H,
                   Eigen::VectorXd& e) const;
  double cost(const std::vector<const KeyframeState*>& x) const;

 private:
  Eigen::VectorXd delta(const std::vector<const KeyframeState*>& x) const;
  std::vector<std::uint64_t> ids_;
  std::vector<KeyframeState> lin_;
  Eigen::MatrixXd H_;
  Eigen::VectorXd e_;
};

}  // namespace navion::golden::be
