// Oracle stages: pipeline stages computed from a synthetic sequence's ground
// truth (synthetic_truth.h) instead of its images or sensors, so that a run
// isolates the error of one part of the VIO (`navion run --stage X=oracle`):
//   ft    the true projection into the new frame of the feature's 3D point
//         (the scene's ray cast through its pixel when it was detected, kept
//         with the track), plus N(0, pixel_sigma^2) noise per axis; lost when
//         it leaves the image (closer than half the LK window to an edge),
//         goes behind the camera or is occluded.
//   sm    the true depth of the scene point along the left rectified ray
//         (right pixel = left - f b / depth); no match when the right camera
//         does not see the point.
//   imu   the IMU samples without noise and bias (the motion's angular rate
//         and specific force at the sequence's IMU stamps).
//   init  the true state (pose, velocity, biases) at the first keyframe.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "navion/common/imu_sample.h"
#include "navion/golden/be/state.h"
#include "navion/golden/vfe/stages.h"
#include "navion/oracle/synthetic_truth.h"

namespace navion::oracle {

struct OracleOptions {
  double pixel_sigma = 0.0;   // ft: Gaussian noise added to each true projection, px per axis
  std::uint64_t seed = 1;     // ft: seed of that noise
  bool imu_midpoint = false;  // imu: the true values at the middle of each held interval
};

std::unique_ptr<golden::vfe::TrackStage> make_ft_oracle(std::shared_ptr<const SyntheticTruth> truth,
                                                        const golden::vfe::StageContext& context,
                                                        const OracleOptions& options);

// Stereo mode only (context.rectifier set).
std::unique_ptr<golden::vfe::MatchStage> make_sm_oracle(std::shared_ptr<const SyntheticTruth> truth,
                                                        const golden::vfe::StageContext& context);

// The ideal IMU at the stamps of `samples`. `midpoint`: each sample holds the
// true values at the middle of its interval to the next sample (the last
// sample: half the interval before it past its stamp): against a
// preintegration holding each sample from its stamp to the next (golden/ife
// integrate_interval before it integrated between samples) it removed the
// half-sample lag, the attribution that found it; with the rates now
// interpolated between samples it shifts them by half a sample the other
// way. An attribution of the IMU's discretization, not a model of a real
// IMU.
std::vector<ImuSample> ideal_imu(const SyntheticTruth& truth, std::span<const ImuSample> samples,
                                 bool midpoint = false);

// The true first state at a keyframe time: R_w_b, p_w_b, v_w_b of the IMU in
// the ground truth's world and the true biases.
std::function<std::optional<golden::be::KeyframeState>(std::int64_t)> true_initial_state(
    std::shared_ptr<const SyntheticTruth> truth);

}  // namespace navion::oracle
