#include "navion/golden/vio/initializer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <Eigen/Dense>

#include "navion/golden/vio/stationarity.h"

namespace navion::golden::vio {

ImuWindowStats imu_window_stats(std::span<const ImuSample> imu, std::int64_t t0_ns,
                                std::int64_t t1_ns) {
  ImuWindowStats s;
  Eigen::Vector3d g2 = Eigen::Vector3d::Zero(), a2 = Eigen::Vector3d::Zero();
  for (const auto& x : imu) {
    if (x.t_ns < t0_ns || x.t_ns > t1_ns || !x.gyro.allFinite() || !x.accel.allFinite()) continue;
    s.gyro_mean += x.gyro;
    s.accel_mean += x.accel;
    g2 += x.gyro.cwiseAbs2();
    a2 += x.accel.cwiseAbs2();
    ++s.n;
  }
  if (s.n == 0) return s;
  s.gyro_mean /= s.n;
  s.accel_mean /= s.n;
  s.gyro_std = (g2 / s.n - s.gyro_mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  s.accel_std = (a2 / s.n - s.accel_mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  return s;
}

Eigen::Matrix3d gravity_aligned(const Eigen::Vector3d& up_b) {
  return Eigen::Quaterniond::FromTwoVectors(up_b, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Initializer::Initializer(const VioParams& params, double gravity, const Eigen::Isometry3d& T_b_c,
                         const RestParams& rest)
    : params_(params),
      rest_(rest),
      gravity_(gravity),
      T_b_c_(T_b_c),
      // At most 1e9 s: the cast of a larger window would overflow int64.
      rest_window_ns_(static_cast<std::int64_t>(std::min(1e9, params.rest_window) * 1e9)) {}

std::optional<be::KeyframeState> Initializer::from_rest(std::span<const ImuSample> imu,
                                                        std::int64_t t_ns) const {
  const ImuWindowStats s = imu_window_stats(imu, t_ns - rest_window_ns_, t_ns);
  if (!imu_at_rest(s, params_, rest_, gravity_, nullptr)) return std::nullopt;
  be::KeyframeState x;
  x.t_ns = t_ns;
  x.R_w_b = gravity_aligned(s.accel_mean.normalized());
  x.bg = s.gyro_mean;
  return x;
}

MotionInit Initializer::from_motion(std::span<const MotionKeyframe> keyframes) const {
  MotionInit result;
  const std::size_t M = keyframes.size() - 1;
  const Eigen::Isometry3d T_b_c = T_b_c_;
  const Eigen::Matrix3d R_c_b = T_b_c.linear().transpose();
  // Relative motion of consecutive keyframes from the stereo points, rotation from the gyro.
  std::vector<Eigen::Isometry3d> T_b0_bk{Eigen::Isometry3d::Identity()};
  for (std::size_t k = 1; k <= M; ++k) {
    const Eigen::Matrix3d R_bp_bk = keyframes[k].pim.delta_R();
    const Eigen::Matrix3d R_cp_ck = R_c_b * R_bp_bk * T_b_c.linear();
    std::map<std::uint64_t, Eigen::Vector3d> prev;
    for (const auto& o : keyframes[k - 1].features)
      if (o.stereo.status == vfe::StereoStatus::kValid) prev[o.id] = o.stereo.p_c0;
    std::vector<Eigen::Vector3d> t;  // candidates for t_ck_cp
    for (const auto& o : keyframes[k].features) {
      if (o.stereo.status != vfe::StereoStatus::kValid) continue;
      const auto it = prev.find(o.id);
      if (it != prev.end()) t.push_back(o.stereo.p_c0 - R_cp_ck.transpose() * it->second);
    }
    if (t.size() < 8) {
      result.message = "initialization from motion: only " + std::to_string(t.size()) +
                       " stereo matches between keyframes";
      return result;
    }
    // Robust mean: the per-axis median, then the mean of the points near it.
    Eigen::Vector3d med;
    for (int a = 0; a < 3; ++a) {
      std::vector<double> v;
      for (const auto& x : t) v.push_back(x[a]);
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      med[a] = v[v.size() / 2];
    }
    std::vector<double> d;
    for (const auto& x : t) d.push_back((x - med).norm());
    std::vector<double> ds = d;
    std::nth_element(ds.begin(), ds.begin() + static_cast<long>(ds.size() / 2), ds.end());
    const double gate = 3.0 * ds[ds.size() / 2] + 1e-3;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (d[i] <= gate) {
        mean += t[i];
        ++n;
      }
    mean /= n;
    Eigen::Isometry3d T_ck_cp = Eigen::Isometry3d::Identity();
    T_ck_cp.linear() = R_cp_ck.transpose();
    T_ck_cp.translation() = mean;
    const Eigen::Isometry3d T_bp_bk = T_b_c * T_ck_cp.inverse() * T_b_c.inverse();
    T_b0_bk.push_back(T_b0_bk.back() * T_bp_bk);
  }
  // Preintegrated deltas from keyframe 0, composed.
  std::vector<double> T{0.0};
  std::vector<Eigen::Vector3d> dv{Eigen::Vector3d::Zero()}, dp{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d dR = Eigen::Matrix3d::Identity();
  for (std::size_t k = 1; k <= M; ++k) {
    const ife::Preintegration& q = keyframes[k].pim;
    dp.push_back(dp.back() + dv.back() * q.delta_t() + dR * q.delta_p());
    dv.push_back(dv.back() + dR * q.delta_v());
    dR = dR * q.delta_R();
    T.push_back(T.back() + q.delta_t());
  }
  // p_k - dp_0k = v0 T_k + g0 T_k^2 / 2 in the frame of keyframe 0.
  Eigen::MatrixXd A(3 * M, 6);
  Eigen::VectorXd b(3 * M);
  for (std::size_t k = 1; k <= M; ++k) {
    const auto r = static_cast<Eigen::Index>(3 * (k - 1));
    A.block<3, 3>(r, 0) = Eigen::Matrix3d::Identity() * T[k];
    A.block<3, 3>(r, 3) = Eigen::Matrix3d::Identity() * 0.5 * T[k] * T[k];
    b.segment<3>(r) = T_b0_bk[k].translation() - dp[k];
  }
  const Eigen::VectorXd sol = A.colPivHouseholderQr().solve(b);
  Eigen::Vector3d g0 = sol.tail<3>();
  result.gravity_b0 = g0;
  if (!(std::abs(g0.norm() - gravity_) < 0.3 * gravity_)) {
    std::ostringstream os;
    os << "initialization from motion: gravity estimate " << g0.norm() << " m/s^2 rejected";
    result.message = os.str();
    return result;
  }
  g0 = g0.normalized() * gravity_;
  Eigen::Vector3d v0 = Eigen::Vector3d::Zero();
  double tt = 0;
  for (std::size_t k = 1; k <= M; ++k) {
    v0 += T[k] * (T_b0_bk[k].translation() - dp[k] - 0.5 * g0 * T[k] * T[k]);
    tt += T[k] * T[k];
  }
  v0 /= tt;
  const Eigen::Matrix3d R_w_b0 = gravity_aligned(-g0.normalized());
  be::KeyframeState x;
  x.t_ns = keyframes[M].t_ns;
  x.R_w_b = R_w_b0 * T_b0_bk[M].linear();
  x.p_w_b = R_w_b0 * T_b0_bk[M].translation();
  x.v_w_b = R_w_b0 * (v0 + g0 * T[M] + dv[M]);
  result.state = x;
  return result;
}

std::optional<be::KeyframeState> Initializer::from_gravity(std::span<const ImuSample> imu,
                                                           std::int64_t t_ns) const {
  const ImuWindowStats s = imu_window_stats(imu, t_ns - rest_window_ns_, t_ns);
  if (s.n < 5) return std::nullopt;
  be::KeyframeState x;
  x.t_ns = t_ns;
  x.R_w_b = gravity_aligned(s.accel_mean.normalized());
  return x;
}

}  // namespace navion::golden::vio
