// The ground truth of a synthetic sequence as the oracle stages need it: the
// generator's scene (for ray casts and occlusion), its motion (camera poses,
// the ideal IMU) and the true IMU biases of the sequence's ground truth. Made
// from the generator's options, so the sequence must be one that `navion run`
// or `navion synth` generated with them (kGeneratorVersion).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "navion/dataset/types.h"
#include "navion/synth/camera.h"
#include "navion/synth/generator.h"

namespace navion::oracle {

class SyntheticTruth {
 public:
  // `ground_truth`: the sequence's ground-truth states (their biases are the
  // true ones; with the IMU oracle, zero_biases() makes them zero).
  SyntheticTruth(const synth::GeneratorOptions& options,
                 std::vector<dataset::GroundTruthState> ground_truth);

  const synth::Generator& generator() const { return *generator_; }
  std::int64_t start_ns() const { return generator_->start_ns(); }
  double seconds(std::int64_t t_ns) const { return 1e-9 * static_cast<double>(t_ns - start_ns()); }

  // Camera `cam` (0 left, 1 right) in the world at t_ns.
  Eigen::Isometry3d T_w_c(int cam, std::int64_t t_ns) const;
  const synth::PinholeRadTan& camera(int cam) const {
    return cameras_[static_cast<std::size_t>(cam)];
  }
  // The body (IMU) state at t_ns: pose, velocity, angular rate, acceleration.
  synth::BodyState body(std::int64_t t_ns) const;

  // The scene point seen by camera `cam` at t_ns through a ray given in the
  // camera frame; nullopt when the ray hits nothing.
  std::optional<Eigen::Vector3d> ray_cast(int cam, std::int64_t t_ns,
                                          const Eigen::Vector3d& ray_c) const;
  // The same through raw (distorted) pixel `px`; nullopt also when the pixel
  // does not undistort.
  std::optional<Eigen::Vector3d> ray_cast_pixel(int cam, std::int64_t t_ns,
                                                const Eigen::Vector2d& px) const;

  enum class Visibility { kVisible, kBehind, kOutside, kOccluded };
  // Whether camera `cam` sees world point p_w at t_ns: in front, its raw
  // pixel within `border` pixels of the image edge (returned in `px`), and no
  // surface more than kOcclusionM before it on the line of sight.
  Visibility visible(int cam, std::int64_t t_ns, const Eigen::Vector3d& p_w, double border,
                     Eigen::Vector2d& px) const;
  static constexpr double kOcclusionM = 0.01;

  // The true gyro and accel biases at t_ns (the ground-truth state nearest in
  // time); zero after zero_biases().
  Eigen::Vector3d gyro_bias(std::int64_t t_ns) const;
  Eigen::Vector3d accel_bias(std::int64_t t_ns) const;
  void zero_biases();

 private:
  const dataset::GroundTruthState* nearest(std::int64_t t_ns) const;
  std::unique_ptr<synth::Generator> generator_;
  std::array<synth::PinholeRadTan, 2> cameras_;
  std::vector<dataset::GroundTruthState> ground_truth_;
  bool zero_biases_ = false;
};

// Why a sequence has no SyntheticTruth: "stage <stage>=oracle needs the
// generator's scene and ground truth; <dataset> is not a sequence navion
// generated for this run (...)": the error of an oracle on such a dataset.
std::string no_truth_error(const std::string& stage, const std::string& dataset);

}  // namespace navion::oracle
