// The VFE's run-time parameters as the chip's control reads them: decoded
// from the register file (chip_regmap.h) into the kernels' raw units, with
// the integer arithmetic the hardware does. Each raw value equals the one
// the host adapters (testbench/stages/src/*_adapter.h) compute in double from
// the same register value: the registers' fraction bits are the kernels',
// so the conversions are shifts and exact products (noted per field).
#pragma once

#include <cstdint>

#include "navion/chip/chip_config.h"
#include "navion/chip/chip_geometry.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

struct vfe_params {
  // FT (lk::params): eps2 = floor(eps^2 2^16), min_eig2 = ceil(2 min_eigen
  // 1024 area), max_sad = floor(max_residual 16 area), area = window^2.
  int ft_max_iterations, ft_eps2, ft_min_eig2, ft_max_sad;
  bool ft_gyro_prediction;
  // FD (fd::params, fd::refine_params).
  int fd_border, fd_quality_raw, fd_min_score, fd_min_dist2;
  bool fd_subpixel;
  int fd_refine_iterations, fd_refine_eps2;
  // UR: Gauss-Newton steps of point undistortion.
  int ur_iterations;
  // SM (sm::params) and the row offset of a match's centre row.
  int sm_max_ssd, sm_min_contrast, sm_min_disp, sm_max_disp, sm_subpixel, sm_extra_rows;
  // GV.
  bool gv_mono, gv_stereo;
  int gv_max_iterations, gv_min_inliers_mono, gv_min_inliers_stereo;
  int gv_thr2, gv_stereo_thr;
  std::uint32_t gv_seed;
  double gv_probability;
  // Keyframes.
  bool stereo;
  std::int64_t kf_interval_ns;  // int64(interval 1e9), as golden's front end
  int kf_min_tracked, kf_max_features, kf_max_track_age;
  // Calibration.
  geom_camera left;
  double R_b_c[9];  // left camera in body (IMU^T camera), row-major
  geom_rectification rect;
  double rect_M[9];  // K_left R_rl_c0 (rect_matrix)
};

namespace detail {

NAVION_INLINE double f32(std::uint32_t w) {
  float f;
  __builtin_memcpy(&f, &w, sizeof f);
  return static_cast<double>(f);
}

// floor(x) and ceil(x) of a double in [0, 2^31) as int (fptosi truncates).
NAVION_INLINE int floor_pos(double x) {
  if (!(x > 0)) return 0;
  if (x >= 2147483647.0) return 2147483647;
  return static_cast<int>(x);
}
NAVION_INLINE int ceil_pos(double x) {
  const int t = floor_pos(x);
  return static_cast<double>(t) < x && t < 2147483647 ? t + 1 : t;
}

}  // namespace detail

// The parameters of `regs` (values in their registers' ranges: the
// configuration port refuses others).
NAVION_INLINE void decode_vfe(const regfile& regs, vfe_params& p) {
  namespace reg = navion::chip::reg;
  using detail::f32;
  const auto u = [&](int i) { return static_cast<std::uint64_t>(regs[i]); };
  const std::uint64_t win = u(reg::FT_WINDOW);
  const std::uint64_t area = win * win;
  p.ft_max_iterations = static_cast<int>(u(reg::FT_MAX_ITERATIONS));
  // epsilon: 12 fraction bits; eps^2 2^16 = raw^2 2^-8.
  p.ft_eps2 = static_cast<int>((u(reg::FT_EPSILON) * u(reg::FT_EPSILON)) >> 8);
  // min_eigen: 24 fraction bits; 2 2^10 area raw 2^-24 = raw area 2^-13.
  p.ft_min_eig2 = static_cast<int>((u(reg::FT_MIN_EIGEN) * area + 8191) >> 13);
  // max_residual: 4 fraction bits; raw 2^-4 16 area.
  p.ft_max_sad = static_cast<int>(u(reg::FT_MAX_RESIDUAL) * area);
  p.ft_gyro_prediction = regs[reg::FT_GYRO_PREDICTION] != 0;

  p.fd_border = static_cast<int>(u(reg::FD_BORDER));
  p.fd_quality_raw = static_cast<int>(u(reg::FD_QUALITY_LEVEL));  // 20 fraction bits
  // min_score: 30 fraction bits; ceil(2 raw 2^-30 3060^2).
  p.fd_min_score = static_cast<int>((u(reg::FD_MIN_SCORE) * 9363600u + ((1u << 29) - 1)) >> 29);
  // min_distance: 8 fraction bits; round(d^2 2^16) = raw^2.
  p.fd_min_dist2 = static_cast<int>(u(reg::FD_MIN_DISTANCE) * u(reg::FD_MIN_DISTANCE));
  p.fd_subpixel = regs[reg::FD_SUBPIXEL] != 0;
  p.fd_refine_iterations = static_cast<int>(u(reg::FD_SUBPIXEL_ITERATIONS));
  // subpixel_epsilon: 16 fraction bits; round(eps^2 2^24) = round(raw^2 2^-8).
  p.fd_refine_eps2 =
      static_cast<int>((u(reg::FD_SUBPIXEL_EPSILON) * u(reg::FD_SUBPIXEL_EPSILON) + 128) >> 8);

  p.ur_iterations = static_cast<int>(u(reg::UR_UNDISTORT_ITERATIONS));

  const std::uint64_t sm_area = u(reg::SM_TEMPLATE_COLS) * u(reg::SM_TEMPLATE_ROWS);
  // max_mean_ssd: 8 fraction bits; floor(ssd area).
  p.sm_max_ssd = static_cast<int>((u(reg::SM_MAX_MEAN_SSD) * sm_area) >> 8);
  // min_template_std: 8 fraction bits; ceil(std^2 area^2).
  // Clamped to 2^31 - 1 as the host's sm::params_from: std above 181 would
  // not fit an int; no template's contrast comes near it.
  const std::uint64_t contrast =
      (u(reg::SM_MIN_TEMPLATE_STD) * u(reg::SM_MIN_TEMPLATE_STD) * sm_area * sm_area + 65535) >> 16;
  p.sm_min_contrast = contrast > 2147483647u ? 2147483647 : static_cast<int>(contrast);
  p.sm_subpixel = regs[reg::SM_SUBPIXEL] != 0 ? 1 : 0;
  p.sm_extra_rows = static_cast<int>((u(reg::SM_SEARCH_ROWS) - u(reg::SM_TEMPLATE_ROWS)) / 2);

  p.gv_mono = regs[reg::GV_MONO] != 0;
  p.gv_stereo = regs[reg::GV_STEREO] != 0;
  p.gv_max_iterations = static_cast<int>(u(reg::GV_MAX_ITERATIONS));
  p.gv_min_inliers_mono = static_cast<int>(u(reg::GV_MIN_INLIERS_MONO));
  p.gv_min_inliers_stereo = static_cast<int>(u(reg::GV_MIN_INLIERS_STEREO));
  // mono_threshold: 24 fraction bits; round(t^2 2^32) = round(raw^2 2^-16).
  p.gv_thr2 =
      static_cast<int>((u(reg::GV_MONO_THRESHOLD) * u(reg::GV_MONO_THRESHOLD) + (1u << 15)) >> 16);
  p.gv_stereo_thr = static_cast<int>(u(reg::GV_STEREO_THRESHOLD));  // 16 fraction bits
  p.gv_seed = regs[reg::GV_SEED];
  p.gv_probability = static_cast<double>(regs[reg::GV_PROBABILITY]) * 0x1p-16;

  p.stereo = regs[reg::KF_STEREO] != 0;
  // interval: 16 fraction bits; exact times 2^-16, then golden's interval 1e9.
  p.kf_interval_ns =
      static_cast<std::int64_t>(static_cast<double>(regs[reg::KF_INTERVAL]) * 0x1p-16 * 1e9);
  p.kf_min_tracked = static_cast<int>(u(reg::KF_MIN_TRACKED));
  p.kf_max_features = static_cast<int>(u(reg::KF_MAX_FEATURES));
  p.kf_max_track_age = static_cast<int>(u(reg::KF_MAX_TRACK_AGE));

  p.left = geom_camera{f32(regs[reg::CAM0_FU]), f32(regs[reg::CAM0_FV]), f32(regs[reg::CAM0_CU]),
                       f32(regs[reg::CAM0_CV]), f32(regs[reg::CAM0_K1]), f32(regs[reg::CAM0_K2]),
                       f32(regs[reg::CAM0_P1]), f32(regs[reg::CAM0_P2])};
  // R_b_c = R_imu^T R_cam0 (golden: T_b_c = T_B_imu^-1 T_B_cam0; Eigen sums
  // every row of a transposed product in index order).
  const int cam[9] = {reg::CAM0_T_B_S_00, reg::CAM0_T_B_S_01, reg::CAM0_T_B_S_02,
                      reg::CAM0_T_B_S_10, reg::CAM0_T_B_S_11, reg::CAM0_T_B_S_12,
                      reg::CAM0_T_B_S_20, reg::CAM0_T_B_S_21, reg::CAM0_T_B_S_22};
  const int imu[9] = {reg::IMU_T_B_S_00, reg::IMU_T_B_S_01, reg::IMU_T_B_S_02,
                      reg::IMU_T_B_S_10, reg::IMU_T_B_S_11, reg::IMU_T_B_S_12,
                      reg::IMU_T_B_S_20, reg::IMU_T_B_S_21, reg::IMU_T_B_S_22};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = f32(regs[imu[0 * 3 + i]]) * f32(regs[cam[0 * 3 + j]]);
      s += f32(regs[imu[1 * 3 + i]]) * f32(regs[cam[1 * 3 + j]]);
      s += f32(regs[imu[2 * 3 + i]]) * f32(regs[cam[2 * 3 + j]]);
      p.R_b_c[3 * i + j] = s;
    }
  for (int k = 0; k < 9; ++k) p.rect.R_rl_c0[k] = f32(regs[reg::RECT_R_RL_C0_00 + k]);
  const double f = f32(regs[reg::RECT_F]);
  const double K[9] = {f,   0.0, f32(regs[reg::RECT_CX0]), 0.0, f, f32(regs[reg::RECT_CY]), 0.0,
                       0.0, 1.0};
  for (int k = 0; k < 9; ++k) p.rect.K_left[k] = K[k];
  p.rect.baseline = f32(regs[reg::RECT_BASELINE]);
  rect_matrix(p.rect.K_left, p.rect.R_rl_c0, p.rect_M);

  // SM's disparity bounds: fb = f b 256; min = max(1, ceil(fb / max_depth)),
  // max = floor(fb / min_depth); depths at 12 fraction bits.
  const double fb = f * p.rect.baseline * 256.0;
  const int min_disp =
      detail::ceil_pos(fb / (static_cast<double>(regs[reg::SM_MAX_DEPTH]) * 0x1p-12));
  p.sm_min_disp = min_disp < 1 ? 1 : min_disp;
  p.sm_max_disp = detail::floor_pos(fb / (static_cast<double>(regs[reg::SM_MIN_DEPTH]) * 0x1p-12));
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
