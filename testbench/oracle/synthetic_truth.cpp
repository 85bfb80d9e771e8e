#include "navion/oracle/synthetic_truth.h"

#include <algorithm>

namespace navion::oracle {

SyntheticTruth::SyntheticTruth(const synth::GeneratorOptions& options,
                               std::vector<dataset::GroundTruthState> ground_truth)
    : generator_(std::make_unique<synth::Generator>(options)),
      ground_truth_(std::move(ground_truth)) {
  for (int c = 0; c < 2; ++c)
    cameras_[static_cast<std::size_t>(c)] =
        synth::PinholeRadTan::from(generator_->calibration().cameras[static_cast<std::size_t>(c)]);
}

Eigen::Isometry3d SyntheticTruth::T_w_c(int cam, std::int64_t t_ns) const {
  return generator_->T_w_c(cam, seconds(t_ns));
}

synth::BodyState SyntheticTruth::body(std::int64_t t_ns) const {
  return generator_->trajectory().at(seconds(t_ns));
}

std::optional<Eigen::Vector3d> SyntheticTruth::ray_cast(int cam, std::int64_t t_ns,
                                                        const Eigen::Vector3d& ray_c) const {
  const Eigen::Isometry3d T = T_w_c(cam, t_ns);
  const std::optional<synth::Hit> hit =
      generator_->scene().intersect(T.translation(), T.linear() * ray_c);
  if (!hit) return std::nullopt;
  return hit->point;
}

std::optional<Eigen::Vector3d> SyntheticTruth::ray_cast_pixel(int cam, std::int64_t t_ns,
                                                              const Eigen::Vector2d& px) const {
  const std::optional<Eigen::Vector2d> xy = camera(cam).undistort(px);
  if (!xy) return std::nullopt;
  return ray_cast(cam, t_ns, xy->homogeneous());
}

SyntheticTruth::Visibility SyntheticTruth::visible(int cam, std::int64_t t_ns,
                                                   const Eigen::Vector3d& p_w, double border,
                                                   Eigen::Vector2d& px) const {
  const Eigen::Isometry3d T = T_w_c(cam, t_ns);
  const Eigen::Vector3d p_c = T.inverse() * p_w;
  if (!(p_c.z() > 1e-3)) return Visibility::kBehind;
  const synth::PinholeRadTan& c = camera(cam);
  px = c.project(p_c);
  if (!(px.x() >= border && px.y() >= border && px.x() <= c.width - 1 - border &&
        px.y() <= c.height - 1 - border))
    return Visibility::kOutside;
  // Along origin + s (p_w - origin), s = 1 at the point.
  const Eigen::Vector3d d = p_w - T.translation();
  const std::optional<synth::Hit> hit = generator_->scene().intersect(T.translation(), d);
  if (hit && hit->t < 1.0 - kOcclusionM / d.norm()) return Visibility::kOccluded;
  return Visibility::kVisible;
}

const dataset::GroundTruthState* SyntheticTruth::nearest(std::int64_t t_ns) const {
  if (ground_truth_.empty()) return nullptr;
  const auto it = std::lower_bound(
      ground_truth_.begin(), ground_truth_.end(), t_ns,
      [](const dataset::GroundTruthState& g, std::int64_t t) { return g.timestamp_ns < t; });
  if (it == ground_truth_.end()) return &ground_truth_.back();
  if (it != ground_truth_.begin() && t_ns - std::prev(it)->timestamp_ns < it->timestamp_ns - t_ns)
    return &*std::prev(it);
  return &*it;
}

Eigen::Vector3d SyntheticTruth::gyro_bias(std::int64_t t_ns) const {
  const dataset::GroundTruthState* g = nearest(t_ns);
  return zero_biases_ || !g ? Eigen::Vector3d::Zero() : g->gyro_bias;
}

Eigen::Vector3d SyntheticTruth::accel_bias(std::int64_t t_ns) const {
  const dataset::GroundTruthState* g = nearest(t_ns);
  return zero_biases_ || !g ? Eigen::Vector3d::Zero() : g->accel_bias;
}

void SyntheticTruth::zero_biases() { zero_biases_ = true; }

std::string no_truth_error(const std::string& stage, const std::string& dataset) {
  return "stage " + stage + "=oracle needs the generator's scene and ground truth; " + dataset +
         " is not a sequence this run generated (the oracles run on the synthetic sequence of "
         "--preset/--duration/--seed, without --dataset)";
}

}  // namespace navion::oracle
