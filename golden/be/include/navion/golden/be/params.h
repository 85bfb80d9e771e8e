// Parameters of the back end (fixed-lag smoother). In-class defaults are the
// chip's maximum configuration (horizon 20, track age 10, one Gauss-Newton
// iteration per keyframe); config/be.yaml repeats them.
#pragma once

#include <ostream>
#include <string>

#include "navion/golden/common/yaml_params.h"

namespace navion::golden::be {

struct BeParams {
  int horizon = 20;              // keyframes in the window (H is 15 * horizon square)
  int iterations = 1;            // Gauss-Newton iterations per keyframe
  double step_tolerance = 1e-6;  // stop iterating when |dx| drops below this
  int max_track_age = 10;        // a landmark uses at most this many (newest) observations
  // Vision measurement model.
  double pixel_sigma =
      0.2;  // standard deviation of a feature position, pixels (LK on the rectified pair)
  double huber_pixels = 1.0;  // robust (Huber) threshold on an observation's error, pixels; 0 = off
  double outlier_pixels =
      6.0;  // a landmark with an observation this far off after triangulation is dropped
  double min_depth = 0.1;   // landmarks nearer than this to any observing camera are dropped, m
  double max_depth = 40.0;  // landmarks farther than this are dropped, m
  double min_parallax_deg =
      1.0;  // mono: largest angle between the bearings of a landmark at least this
  int triangulation_iterations = 3;  // Gauss-Newton steps on the landmark before eliminating it
  double landmark_condition =
      1e-6;  // smallest / largest eigenvalue of the landmark's 3x3 information, at least
  bool stereo_right_rows =
      true;  // stereo: use the right image coordinate (false: left only, as mono)
  // Prior on the first keyframe (the gauge: position and yaw are unobservable).
  double prior_roll_pitch_sigma = 0.02;  // rad
  double prior_yaw_sigma = 1e-4;         // rad
  double prior_position_sigma = 1e-4;    // m
  double prior_velocity_sigma = 0.05;    // m/s
  double prior_gyro_bias_sigma = 5e-3;   // rad/s
  double prior_accel_bias_sigma = 0.1;   // m/s^2
  // Numerical safeguards.
  double pivot_floor =
      1e-12;  // a Cholesky pivot below this (relative to the diagonal) is a failure
  double condition_limit =
      1e14;  // (largest / smallest Cholesky pivot)^2 above this is ill-conditioned
  double damping_initial = 1e-6;   // first Levenberg damping, relative to diag(H)
  double damping_factor = 100.0;   // damping grows by this on every retry
  int damping_retries = 4;         // after this many failed retries the window is reset
  double max_step_rotation = 0.5;  // a step rotating a keyframe more than this is rejected, rad
  double max_step_position = 5.0;  // a step moving a keyframe more than this is rejected, m

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("horizon", s.horizon, Range{2, 200, "keyframes"});
    v("iterations", s.iterations, Range{1, 100, ""});
    v("step_tolerance", s.step_tolerance, Range{0, 1e3, ""});
    v("max_track_age", s.max_track_age, Range{2, 1000, "observations"});
    v("pixel_sigma", s.pixel_sigma, Range{1e-6, 1e3, "px"});
    v("huber_pixels", s.huber_pixels, Range{0, 1e3, "px"});
    v("outlier_pixels", s.outlier_pixels, Range{1e-6, 1e6, "px"});
    v("min_depth", s.min_depth, Range{1e-6, 1e4, "m"});
    v("max_depth", s.max_depth, Range{1e-6, 1e6, "m"});
    v("min_parallax_deg", s.min_parallax_deg, Range{0, 90, "deg"});
    v("triangulation_iterations", s.triangulation_iterations, Range{0, 100, ""});
    v("landmark_condition", s.landmark_condition, Range{0, 1, ""});
    v("stereo_right_rows", s.stereo_right_rows);
    v("prior_roll_pitch_sigma", s.prior_roll_pitch_sigma, Range{1e-12, 10, "rad"});
    v("prior_yaw_sigma", s.prior_yaw_sigma, Range{1e-12, 10, "rad"});
    v("prior_position_sigma", s.prior_position_sigma, Range{1e-12, 1e6, "m"});
    v("prior_velocity_sigma", s.prior_velocity_sigma, Range{1e-12, 1e3, "m/s"});
    v("prior_gyro_bias_sigma", s.prior_gyro_bias_sigma, Range{1e-12, 10, "rad/s"});
    v("prior_accel_bias_sigma", s.prior_accel_bias_sigma, Range{1e-12, 100, "m/s^2"});
    v("pivot_floor", s.pivot_floor, Range{0, 1, ""});
    v("condition_limit", s.condition_limit, Range{1, 1e300, ""});
    v("damping_initial", s.damping_initial, Range{1e-15, 1e15, ""});
    v("damping_factor", s.damping_factor, Range{1, 1e6, ""});
    v("damping_retries", s.damping_retries, Range{0, 100, ""});
    v("max_step_rotation", s.max_step_rotation, Range{1e-9, 10, "rad"});
    v("max_step_position", s.max_step_position, Range{1e-9, 1e6, "m"});
  }
  void check(const YamlReader& r) const;
  bool operator==(const BeParams&) const = default;
};

// Zero-velocity updates on the keyframes the pipeline finds at rest
// (zero_velocity_factor.h, zero_motion_factor.h): configuration section
// `zupt`. Golden only: the chip's back end has no such factor yet.
struct ZuptParams {
  bool enabled = true;            // add them (false: rest keyframes get no extra factor)
  double velocity_sigma = 0.01;   // velocity of a rest keyframe, m/s
  double position_sigma = 0.003;  // position change between consecutive rest keyframes, m
  double rotation_sigma = 0.002;  // rotation between consecutive rest keyframes, rad

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("enabled", s.enabled);
    v("velocity_sigma", s.velocity_sigma, Range{1e-9, 100, "m/s"});
    v("position_sigma", s.position_sigma, Range{1e-9, 100, "m"});
    v("rotation_sigma", s.rotation_sigma, Range{1e-9, 10, "rad"});
  }
  void check(const YamlReader&) const {}
  bool operator==(const ZuptParams&) const = default;
};

// Loads a back-end parameter file with one section `be`; every field is
// optional. A bad field or an unknown key is a ParamError naming the file,
// the field and the line.
BeParams load_be_params(const std::string& path);

std::ostream& operator<<(std::ostream& os, const BeParams& p);

}  // namespace navion::golden::be
