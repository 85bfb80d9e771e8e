// Stage gv through the GV tops (C-sim or RTL): navion_gv_mono_top and
// navion_gv_stereo_top, up to 200 correspondences, the xorshift32 generator
// shared with golden (same seed gv.seed, same samples).
//   in   bearings -> gvk::bearing (fixed<18,2>, 16 fraction bits), points ->
//        gvk::point (fixed<24,8>, 16 fraction bits, +-128 m), R_curr_prev
//        row-major -> gvk::rot (fixed<18,2>)
//   raw  thr2 = round(gv.mono_threshold^2 2^32); stereo threshold =
//        round(gv.stereo_threshold 2^16); the iteration budget per inlier
//        count from golden's ransac_iterations (the host's table, as the
//        chip's controller would hold it)
//   out  result = {status (golden's RansacStatus order), inliers,
//        iterations}, flags per correspondence, t at 16 fraction bits
//        (mono: a direction, normalized here)
#pragma once

#include "kernel_stages.h"
#include "navion/gv/gv_tops.h"

namespace navion::stages {

template <class Top>
class KernelGv final : public golden::vfe::VerifyStage {
 public:
  KernelGv(const StageContext& c, const char* impl) : VerifyStage("gv", impl), p_(c.params.gv) {
    require(c.params.keyframe.max_features <= tops::kGvMaxMatches, "gv", impl,
            "keyframe.max_features must be <= 200");
    require(p_.max_iterations <= tops::kGvMaxIterations, "gv", impl,
            "gv.max_iterations must be <= 100");
    a_.resize(3 * tops::kGvMaxMatches);
    b_.resize(3 * tops::kGvMaxMatches);
    fa_.resize(3 * tops::kGvMaxMatches);
    fb_.resize(3 * tops::kGvMaxMatches);
    in_.resize(tops::kGvMaxMatches);
    table_.resize(tops::kGvMaxMatches + 1);
    R_.resize(9);
  }

  golden::vfe::RansacResult mono(std::span<const Eigen::Vector3d> f_prev,
                                 std::span<const Eigen::Vector3d> f_curr,
                                 const Eigen::Matrix3d& R_curr_prev) override {
    ++stats_.calls;
    const int n = count(f_prev.size());
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        fa_[3 * i + k] = tops::gv_bearing(f_prev[i][k]);
        fb_[3 * i + k] = tops::gv_bearing(f_curr[i][k]);
      }
    budget(n, 2);
    rotation(R_curr_prev);
    const int thr2 =
        static_cast<int>(std::lround(p_.mono_threshold * p_.mono_threshold * 4294967296.0));
    Top::mono(fa_.data(), fb_.data(), R_.data(), n, p_.max_iterations, p_.min_inliers_mono, thr2,
              p_.seed, table_.data(), in_.data(), t_, res_);
    add_cycles(Top::mono_cycles());
    golden::vfe::RansacResult r = result(n);
    if (r.translation.norm() > 0) r.translation.normalize();
    return r;
  }

  golden::vfe::RansacResult stereo(std::span<const Eigen::Vector3d> p_prev,
                                   std::span<const Eigen::Vector3d> p_curr,
                                   const Eigen::Matrix3d& R_curr_prev) override {
    ++stats_.calls;
    const int n = count(p_prev.size());
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        a_[3 * i + k] = tops::gv_point(p_prev[i][k]);
        b_[3 * i + k] = tops::gv_point(p_curr[i][k]);
      }
    budget(n, 1);
    rotation(R_curr_prev);
    Top::stereo(a_.data(), b_.data(), R_.data(), n, p_.max_iterations, p_.min_inliers_stereo,
                static_cast<int>(std::lround(p_.stereo_threshold * 65536)), p_.seed, table_.data(),
                in_.data(), t_, res_);
    add_cycles(Top::stereo_cycles());
    return result(n);
  }

 private:
  int count(std::size_t n) const {
    if (n > static_cast<std::size_t>(tops::kGvMaxMatches))
      throw StageError("stage gv=" + stats_.implementation + ": " + std::to_string(n) +
                       " correspondences, the top takes at most 200");
    return static_cast<int>(n);
  }
  void budget(int n, int sample) {
    for (int c = 0; c <= tops::kGvMaxMatches; ++c)
      table_[c] = n == 0 ? 0
                         : static_cast<std::uint8_t>(golden::vfe::ransac_iterations(
                               static_cast<double>(std::min(c, n)) / n, sample, p_.probability,
                               p_.max_iterations));
  }
  void rotation(const Eigen::Matrix3d& R) {
    for (int k = 0; k < 9; ++k) R_[k] = tops::gv_rot(R(k / 3, k % 3));
  }
  golden::vfe::RansacResult result(int n) const {
    golden::vfe::RansacResult r;
    r.status = static_cast<golden::vfe::RansacStatus>(res_[0]);
    r.inlier_count = res_[1];
    r.iterations = res_[2];
    r.translation = Eigen::Vector3d(t_[0], t_[1], t_[2]) / 65536.0;
    r.inliers.assign(in_.begin(), in_.begin() + n);
    return r;
  }
  golden::vfe::GvParams p_;
  std::vector<tops::gv_point> a_, b_;
  std::vector<tops::gv_bearing> fa_, fb_;
  std::vector<tops::gv_rot> R_;
  std::vector<std::uint8_t> in_, table_;
  std::int32_t t_[3] = {0, 0, 0}, res_[3] = {0, 0, 0};
};

}  // namespace navion::stages
