// Auto-exposure of the cameras over time: the exposure settles on a new level at
// random instants (a Poisson process of mean interval exposure_interval_s), each
// level drawn as exp(N(0, exposure_step^2)) and reached with a first-order lag of
// kSettle (a controller converging over ten frames), times a slow drift
// exp(d(t)), d an Ornstein-Uhlenbeck process of std exposure_drift and correlation
// time kDriftTime. The factor scales the image brightness and the exposure time
// (motion blur) of both cameras alike.
#pragma once

#include <cstdint>
#include <vector>

#include "navion/synth/preset.h"

namespace navion::synth {

class ExposureModel {
 public:
  static constexpr double kSettle = 0.5;      // time constant of a step [s]
  static constexpr double kDriftTime = 5.0;   // correlation time of the drift [s]
  static constexpr double kDriftGrid = 0.01;  // the drift is sampled on this grid [s]

  // Deterministic for (seed, preset); defined on [0, duration_s].
  ExposureModel(std::uint64_t seed, const Preset& preset, double duration_s);

  // Exposure relative to the nominal one at time t [s from the start]; 1 when off.
  double factor(double t) const;

  struct Step {
    double t;      // when the controller starts moving to the level
    double level;  // log of the level it settles on
  };
  const std::vector<Step>& steps() const { return steps_; }
  // Log drift at t (linear between grid samples).
  double drift(double t) const;

 private:
  std::vector<Step> steps_;   // the first at t = 0 (the initial level, no lag)
  std::vector<double> grid_;  // drift samples every kDriftGrid
};

}  // namespace navion::synth
