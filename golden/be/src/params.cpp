#include "navion/golden/be/params.h"

namespace navion::golden::be {

void BeParams::check(const YamlReader& r) const {
  r.require(horizon >= 2 && horizon <= 200, "horizon", "must be in 2..200");
  r.require(iterations >= 1, "iterations", "must be at least 1");
  r.require(step_tolerance >= 0, "step_tolerance", "must not be negative");
  r.require(max_track_age >= 2, "max_track_age", "must be at least 2");
  r.require(pixel_sigma > 0, "pixel_sigma", "must be positive");
  r.require(huber_pixels >= 0, "huber_pixels", "must not be negative (0 = off)");
  r.require(outlier_pixels > 0, "outlier_pixels", "must be positive");
  r.require(min_depth > 0, "min_depth", "must be positive");
  r.require(max_depth > min_depth, "max_depth", "must exceed min_depth");
  r.require(min_parallax_deg >= 0 && min_parallax_deg < 90, "min_parallax_deg",
            "must be in [0, 90)");
  r.require(triangulation_iterations >= 0, "triangulation_iterations", "must not be negative");
  r.require(landmark_condition >= 0 && landmark_condition < 1, "landmark_condition",
            "must be in [0, 1)");
  r.require(prior_roll_pitch_sigma > 0, "prior_roll_pitch_sigma", "must be positive");
  r.require(prior_yaw_sigma > 0, "prior_yaw_sigma", "must be positive");
  r.require(prior_position_sigma > 0, "prior_position_sigma", "must be positive");
  r.require(prior_velocity_sigma > 0, "prior_velocity_sigma", "must be positive");
  r.require(prior_gyro_bias_sigma > 0, "prior_gyro_bias_sigma", "must be positive");
  r.require(prior_accel_bias_sigma > 0, "prior_accel_bias_sigma", "must be positive");
  r.require(pivot_floor > 0 && pivot_floor < 1, "pivot_floor", "must be in (0, 1)");
  r.require(condition_limit > 1, "condition_limit", "must exceed 1");
  r.require(damping_initial > 0, "damping_initial", "must be positive");
  r.require(damping_factor > 1, "damping_factor", "must exceed 1");
  r.require(damping_retries >= 0, "damping_retries", "must not be negative");
  r.require(max_step_rotation > 0, "max_step_rotation", "must be positive");
  r.require(max_step_position > 0, "max_step_position", "must be positive");
}

BeParams load_be_params(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (root && !root.IsNull() && !root.IsMap())
    throw ParamError(path + ": expected a map of sections");
  BeParams p;
  YamlReader top(root, path, "");
  top.known("be");
  load_fields(p, root["be"], path, "be");
  top.reject_unknown();
  return p;
}

std::ostream& operator<<(std::ostream& os, const BeParams& p) {
  print_fields(os, p, "be");
  return os;
}

}  // namespace navion::golden::be
