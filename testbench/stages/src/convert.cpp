// Conversions between golden's back-end / IFE types and the tops' structs
// (backend_stages.h).
#include <cmath>

#include <Eigen/Core>

#include "backend_stages.h"

namespace navion::stages {

namespace {
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
void put(double* d, const Eigen::Matrix3d& m) {
  Eigen::Map<RowMat3> md(d);
  md = m;
}
Eigen::Matrix3d get(const double* d) { return Eigen::Map<const RowMat3>(d); }
}  // namespace

tops::be_state to_kernel(const golden::be::KeyframeState& s) {
  tops::be_state k;
  put(k.R, s.R_w_b);
  for (int r = 0; r < 3; ++r)
    k.p[r] = s.p_w_b[r], k.v[r] = s.v_w_b[r], k.bg[r] = s.bg[r], k.ba[r] = s.ba[r];
  return k;
}

golden::be::KeyframeState from_kernel(const tops::be_state& k, std::int64_t t_ns) {
  golden::be::KeyframeState s;
  s.t_ns = t_ns;
  s.R_w_b = get(k.R);
  for (int r = 0; r < 3; ++r)
    s.p_w_b[r] = k.p[r], s.v_w_b[r] = k.v[r], s.bg[r] = k.bg[r], s.ba[r] = k.ba[r];
  return s;
}

tops::be_preint to_kernel(const golden::ife::Preintegration& p) {
  tops::be_preint k;
  for (int r = 0; r < 3; ++r) {
    k.bg[r] = p.bias_gyro()[r], k.ba[r] = p.bias_accel()[r];
    k.dv[r] = p.delta_v()[r], k.dp[r] = p.delta_p()[r];
  }
  put(k.dR, p.delta_R());
  put(k.dR_dbg, p.dR_dbg());
  put(k.dv_dbg, p.dv_dbg());
  put(k.dv_dba, p.dv_dba());
  put(k.dp_dbg, p.dp_dbg());
  put(k.dp_dba, p.dp_dba());
  k.dt_sum = p.delta_t();
  k.steps = p.steps();
  Eigen::Map<Eigen::Matrix<double, 9, 9, Eigen::RowMajor>> m_k_cov9(k.cov9);
  m_k_cov9 = p.covariance();
  Eigen::Map<Eigen::Matrix<double, 15, 15, Eigen::RowMajor>> m_k_cov15(k.cov15);
  m_k_cov15 = p.covariance15();
  return k;
}

void from_kernel(const tops::ife_preint& k, golden::ife::Preintegration& p) {
  const auto v3 = [](const double* d) { return Eigen::Vector3d(d[0], d[1], d[2]); };
  p.assign(v3(k.bg), v3(k.ba), get(k.dR), v3(k.dv), v3(k.dp), k.dt_sum, k.steps, get(k.dR_dbg),
           get(k.dv_dbg), get(k.dv_dba), get(k.dp_dbg), get(k.dp_dba),
           Eigen::Map<const Eigen::Matrix<double, 9, 9, Eigen::RowMajor>>(k.cov9),
           Eigen::Map<const Eigen::Matrix<double, 15, 15, Eigen::RowMajor>>(k.cov15));
}

tops::be_camera to_kernel(const golden::be::VisionCamera& c) {
  tops::be_camera k;
  put(k.R_c_b, c.R_c_b);
  for (int r = 0; r < 3; ++r) k.t_c_b[r] = c.t_c_b[r];
  k.f = c.f, k.cx = c.cx, k.cy = c.cy, k.cx_right = c.cx_right, k.baseline = c.baseline;
  return k;
}

tops::be_params to_kernel(const golden::be::BeParams& p, bool stereo) {
  tops::be_params k{};
  k.vision = {p.pixel_sigma, p.huber_pixels,     p.outlier_pixels,     p.min_depth,
              p.max_depth,   p.min_parallax_deg, p.landmark_condition, p.triangulation_iterations,
              stereo ? 1 : 0};
  k.pivot_floor = p.pivot_floor;
  k.condition_limit = p.condition_limit;
  to_kernel_imu(golden::ife::ImuParams{}, k);
  return k;
}

tops::be_step_params to_kernel_step(const golden::be::BeParams& p) {
  tops::be_step_params k{};
  k.pivot_floor = p.pivot_floor;
  k.condition_limit = p.condition_limit;
  k.damping_initial = p.damping_initial;
  k.damping_factor = p.damping_factor;
  k.damping_retries = p.damping_retries;
  k.max_step_rotation = p.max_step_rotation;
  k.max_step_position = p.max_step_position;
  k.step_tolerance = p.step_tolerance;
  return k;
}

void to_kernel_imu(const golden::ife::ImuParams& imu, tops::be_params& k) {
  k.gyro_random_walk = imu.gyro_random_walk;
  k.accel_random_walk = imu.accel_random_walk;
  k.gravity = imu.gravity;
}

tops::ife_params to_kernel(const golden::ife::ImuParams& p) {
  tops::ife_params k{};
  k.gyro_noise_density = p.gyro_noise_density;
  k.gyro_random_walk = p.gyro_random_walk;
  k.accel_noise_density = p.accel_noise_density;
  k.accel_random_walk = p.accel_random_walk;
  k.gravity = p.gravity;
  k.max_gap_ns = static_cast<std::int64_t>(std::llround(p.max_gap * 1e9));
  k.bias_random_walk = p.bias_random_walk ? 1 : 0;
  return k;
}

}  // namespace navion::stages
