#include "navion/golden/be/prior_factor.h"

#include "navion/golden/ife/so3.h"

namespace navion::golden::be {

LinearPrior::LinearPrior(std::vector<std::uint64_t> ids, std::vector<KeyframeState> lin,
                         Eigen::MatrixXd H, Eigen::VectorXd e)
    : ids_(std::move(ids)), lin_(std::move(lin)), H_(std::move(H)), e_(std::move(e)) {}

LinearPrior LinearPrior::on_state(std::uint64_t id, const KeyframeState& x0,
                                  const Mat15& information) {
  return LinearPrior({id}, {x0}, information, Eigen::VectorXd::Zero(kStateDim));
}

Eigen::VectorXd LinearPrior::delta(const std::vector<const KeyframeState*>& x) const {
  Eigen::VectorXd d(static_cast<Eigen::Index>(kStateDim * ids_.size()));
  for (std::size_t k = 0; k < ids_.size(); ++k)
    d.segment<kStateDim>(static_cast<Eigen::Index>(kStateDim * k)) = lin_[k].local(*x[k]);
  return d;
}

double LinearPrior::linearize(const std::vector<const KeyframeState*>& x, Eigen::MatrixXd& H,
                              Eigen::VectorXd& e) const {
  const Eigen::VectorXd d = delta(x);
  const Eigen::Index n = d.size();
  // J is block diagonal: only the rotation blocks differ from I.
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(n, n);
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(kStateDim * k) + kRot;
    J.block<3, 3>(r, r) = so3::right_jacobian_inverse(d.segment<3>(r));
  }
  const Eigen::VectorXd g = H_ * d - e_;
  H = J.transpose() * H_ * J;
  e = -J.transpose() * g;
  return 0.5 * d.dot(H_ * d) - e_.dot(d);
}

double LinearPrior::cost(const std::vector<const KeyframeState*>& x) const {
  const Eigen::VectorXd d = delta(x);
  return 0.5 * d.dot(H_ * d) - e_.dot(d);
}

}  // namespace navion::golden::be
