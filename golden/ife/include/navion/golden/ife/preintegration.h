// IMU preintegration between two keyframes i and j, after Forster, Carlone,
// Dellaert, Scaramuzza, "On-Manifold Preintegration for Real-Time
// Visual-Inertial Odometry" (2015/2017).
//
// Measurements (navion::ImuSample; body frame B = IMU frame): gyro w~ = w + b_g + n_g, accel
// a~ = R_w_b^T (a_w - g_w) + b_a + n_a. integrate() takes one rate held
// constant over dt; integrate_interval feeds it the mean of the measurements
// over each piece between samples (midpoint rule, see there). With unbiased
// w = w~ - b_g, a = a~ - b_a:
//   dR_{k+1} = dR_k Exp(w dt)
//   dv_{k+1} = dv_k + dR_k a dt
//   dp_{k+1} = dp_k + dv_k dt + 1/2 dR_k a dt^2
// so that, for world states (R, v, p) of body i and j and gravity g_w,
//   R_j = R_i dR,   v_j = v_i + g_w T + R_i dv,   p_j = p_i + v_i T + 1/2 g_w T^2 + R_i dp.
//
// Error state: [dphi, dv, dp] (9) or [dphi, dv, dp, db_g, db_a] (15), with
// dR_measured = dR_true Exp(dphi), dv_measured = dv_true + dv, and so on; the
// measurement noise [n_g, n_a] enters added to the measurement and a bias
// error db enters subtracted from it (w = w_true + n_g - db_g). Noise
// densities become discrete covariances sigma^2 / dt (white noise) and
// sigma^2 dt (bias random walk).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "navion/common/imu_sample.h"
#include "navion/golden/ife/params.h"

namespace navion::golden::ife {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Mat15 = Eigen::Matrix<double, 15, 15>;
using Mat15x12 = Eigen::Matrix<double, 15, 12>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

// One step of the error-state propagation eta_{k+1} = A eta_k + B n_k, with
// eta = [dphi, dv, dp, db_g, db_a] and n = [n_g, n_a, n_bg, n_ba]. The upper
// left 9x9 of A and 9x6 of B are Forster's 9-state propagation (eq. 62).
struct StepMatrices {
  Mat15 A;
  Mat15x12 B;
};

// dR: the preintegrated rotation before the step; w, a: bias-corrected
// measurements held for dt seconds.
StepMatrices step_matrices(const Mat3& dR, const Vec3& w, const Vec3& a, double dt);

// Covariance of n for a step of dt seconds: diag(sg^2/dt I, sa^2/dt I,
// sbg^2 dt I, sba^2 dt I).
Mat12 step_noise(const ImuParams& p, double dt);

// The deltas with a bias correction applied.
struct Deltas {
  Mat3 R = Mat3::Identity();
  Vec3 v = Vec3::Zero();
  Vec3 p = Vec3::Zero();
};

// A navigation state in the world frame.
struct NavState {
  Mat3 R_w_b = Mat3::Identity();
  Vec3 v_w = Vec3::Zero();
  Vec3 p_w = Vec3::Zero();
};

class Preintegration {
 public:
  explicit Preintegration(const ImuParams& params, const Vec3& bias_gyro = Vec3::Zero(),
                          const Vec3& bias_accel = Vec3::Zero());

  // Starts a new interval with the given bias linearization point.
  void reset(const Vec3& bias_gyro, const Vec3& bias_accel);

  // Integrates one sample held constant for dt > 0 seconds.
  void integrate(const Vec3& gyro, const Vec3& accel, double dt);

  const Mat3& delta_R() const { return dR_; }
  const Vec3& delta_v() const { return dv_; }
  const Vec3& delta_p() const { return dp_; }
  double delta_t() const { return dt_sum_; }
  int steps() const { return steps_; }
  const Vec3& bias_gyro() const { return bg_; }
  const Vec3& bias_accel() const { return ba_; }

  // Jacobians of the deltas with respect to the biases at the linearization
  // point (rotation through its right perturbation Exp(J db_g)).
  const Mat3& dR_dbg() const { return dR_dbg_; }
  const Mat3& dv_dbg() const { return dv_dbg_; }
  const Mat3& dv_dba() const { return dv_dba_; }
  const Mat3& dp_dbg() const { return dp_dbg_; }
  const Mat3& dp_dba() const { return dp_dba_; }

  // Covariance of [dphi, dv, dp] from measurement noise (Forster eq. 63).
  const Mat9& covariance() const { return cov9_; }
  // Covariance of [dphi, dv, dp, db_g, db_a] with bias random walk from zero
  // bias uncertainty at i (zero when params.bias_random_walk is false).
  const Mat15& covariance15() const { return cov15_; }

  // First-order bias correction (Forster eq. 44) to new biases.
  Deltas corrected(const Vec3& bias_gyro, const Vec3& bias_accel) const;

  // State j predicted from state i with the deltas at the given biases.
  NavState predict(const NavState& i, const Vec3& bias_gyro, const Vec3& bias_accel) const;

  const ImuParams& params() const { return params_; }

  // Sets every value at once (an interval preintegrated elsewhere, e.g. by
  // the IFE kernel; params stay).
  void assign(const Vec3& bias_gyro, const Vec3& bias_accel, const Mat3& dR, const Vec3& dv,
              const Vec3& dp, double dt_sum, int steps, const Mat3& dR_dbg, const Mat3& dv_dbg,
              const Mat3& dv_dba, const Mat3& dp_dbg, const Mat3& dp_dba, const Mat9& cov9,
              const Mat15& cov15);

 private:
  ImuParams params_;
  Vec3 bg_, ba_;
  Mat3 dR_;
  Vec3 dv_, dp_;
  double dt_sum_ = 0.0;
  int steps_ = 0;
  Mat3 dR_dbg_, dv_dbg_, dv_dba_, dp_dbg_, dp_dba_;
  Mat9 cov9_;
  Mat15 cov15_;
};

// What integrate_interval found in the samples. Flags combine.
enum ImuIssue : unsigned {
  kImuOk = 0,
  kImuNoSamples = 1u << 0,    // no usable sample at or before the interval's end
  kImuGap = 1u << 1,          // largest_hold of some piece exceeded params.max_gap
  kImuOutOfOrder = 1u << 2,   // a sample older than its predecessor (skipped)
  kImuDuplicate = 1u << 3,    // a sample with its predecessor's timestamp (skipped)
  kImuNonFinite = 1u << 4,    // a sample with NaN or infinite values (skipped)
  kImuBadInterval = 1u << 5,  // t_end <= t_begin: nothing integrated
};

struct IntegrationReport {
  unsigned issues = kImuOk;
  int used = 0;          // samples that contributed
  int out_of_order = 0;  // skipped samples, by reason
  int duplicates = 0;
  int non_finite = 0;
  // Longest time without a sample behind a piece, s: the spacing of the two
  // samples a piece is interpolated between, or how long one sample was held.
  double largest_hold = 0.0;
  // 1 when no sample after t_end was given (end of data, or a span cut before
  // it): the last piece held the last sample up to t_end instead of
  // interpolating; not an issue (ok() is unchanged), counted so a caller can
  // tell.
  int end_holds = 0;
  // The deltas are usable: something was integrated over the whole interval,
  // with no sample problem other than skipped duplicates.
  bool ok() const { return (issues & ~static_cast<unsigned>(kImuDuplicate)) == 0; }
  // One line naming every issue and its count ("ok" when there is none).
  std::string describe() const;
};

// Integrates [t_begin_ns, t_end_ns] from samples in arrival order, between
// samples: the interval is cut at every accepted sample's stamp inside it,
// and each piece [a, b) is integrated with the mean of the rates at a and b
// (midpoint rule), each linearly interpolated between the samples around it
// (the one at or before, the next one after). The ends t_begin and t_end are
// so interpolated too: the span should hold the last sample at or before
// t_begin and the first one at or after t_end. Where no sample follows
// (before the first sample: from t_begin to it; after the last one when no
// sample at or after t_end is given: to t_end, counted in end_holds) the
// nearest sample is held. Bad samples are skipped and reported; integration
// goes on across gaps, which are reported.
IntegrationReport integrate_interval(Preintegration& pim, std::span<const ImuSample> samples,
                                     std::int64_t t_begin_ns, std::int64_t t_end_ns);

// One piece of integrate_interval: [from_ns, to_ns) with the rates at its
// ends (interpolated, or one sample's when it is held); it integrates their
// mean over the piece.
struct IntervalSegment {
  std::int64_t from_ns = 0, to_ns = 0;
  Vec3 gyro_from = Vec3::Zero(), accel_from = Vec3::Zero();
  Vec3 gyro_to = Vec3::Zero(), accel_to = Vec3::Zero();
};

// The pieces integrate_interval would integrate (appended to `out`, in
// order), with the same report; nothing is integrated.
IntegrationReport interval_segments(const ImuParams& params, std::span<const ImuSample> samples,
                                    std::int64_t t_begin_ns, std::int64_t t_end_ns,
                                    std::vector<IntervalSegment>& out);

}  // namespace navion::golden::ife
