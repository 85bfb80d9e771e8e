#include "navion/synth/exposure.h"

#include <algorithm>
#include <cmath>

#include "navion/synth/random.h"

namespace navion::synth {

ExposureModel::ExposureModel(std::uint64_t seed, const Preset& p, double duration_s) {
  Rng rng(hash_combine(seed, 0xE7905E));
  steps_.push_back({0.0, p.exposure_step > 0 ? p.exposure_step * rng.normal() : 0.0});
  if (p.exposure_step > 0 && p.exposure_interval_s > 0) {
    for (double t = 0;;) {
      double u = rng.uniform();
      while (u <= 0) u = rng.uniform();
      t += -p.exposure_interval_s * std::log(u);
      if (t > duration_s) break;
      steps_.push_back({t, p.exposure_step * rng.normal()});
    }
  }
  if (p.exposure_drift > 0) {
    const auto n = static_cast<std::size_t>(std::ceil(duration_s / kDriftGrid)) + 2;
    grid_.resize(n);
    const double a = std::exp(-kDriftGrid / kDriftTime), b = std::sqrt(1 - a * a);
    grid_[0] = p.exposure_drift * rng.normal();
    for (std::size_t k = 1; k < n; ++k)
      grid_[k] = a * grid_[k - 1] + b * p.exposure_drift * rng.normal();
  }
}

double ExposureModel::drift(double t) const {
  if (grid_.empty()) return 0.0;
  const double x = std::max(0.0, t) / kDriftGrid;
  const auto k = std::min(static_cast<std::size_t>(x), grid_.size() - 2);
  const double f = std::min(1.0, x - static_cast<double>(k));
  return grid_[k] + f * (grid_[k + 1] - grid_[k]);
}

double ExposureModel::factor(double t) const {
  // Level reached at t: each step moves the log level toward its target with lag kSettle.
  double level = steps_.front().level;
  for (std::size_t k = 1; k < steps_.size() && steps_[k].t <= t; ++k) {
    const double end = k + 1 < steps_.size() ? std::min(t, steps_[k + 1].t) : t;
    level += (steps_[k].level - level) * (1.0 - std::exp(-(end - steps_[k].t) / kSettle));
  }
  return std::exp(level + drift(t));
}

}  // namespace navion::synth
