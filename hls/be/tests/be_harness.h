// The golden fixed-lag smoother on golden's simulated world (golden/be/tests/
// sim_world.h), mirrored into the kernels' data: the window (states, IMU
// preintegrations, prior in the fixed pattern) and the two-stage track
// memory, filled with the same features as golden's landmarks (a track's
// row is the keyframe where its landmark was first seen). Used by the BE
// C-sim tests.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "navion/be/be_tops.h"
#include "navion/golden/be/mono_factor.h"
#include "navion/golden/be/smoother.h"
#include "navion/golden/be/stereo_factor.h"
#include "sim_world.h"

namespace navion::test {

namespace gb = navion::golden::be;
namespace gi = navion::golden::ife;
using namespace navion::tops;

inline be_state to_kernel(const gb::KeyframeState& s) {
  be_state k;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) k.R[3 * r + c] = s.R_w_b(r, c);
    k.p[r] = s.p_w_b[r], k.v[r] = s.v_w_b[r], k.bg[r] = s.bg[r], k.ba[r] = s.ba[r];
  }
  return k;
}

inline be_preint to_kernel(const gi::Preintegration& p) {
  be_preint k;
  const auto m3 = [](double* d, const Eigen::Matrix3d& m) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) d[3 * r + c] = m(r, c);
  };
  for (int r = 0; r < 3; ++r) {
    k.bg[r] = p.bias_gyro()[r], k.ba[r] = p.bias_accel()[r];
    k.dv[r] = p.delta_v()[r], k.dp[r] = p.delta_p()[r];
  }
  m3(k.dR, p.delta_R());
  m3(k.dR_dbg, p.dR_dbg());
  m3(k.dv_dbg, p.dv_dbg());
  m3(k.dv_dba, p.dv_dba());
  m3(k.dp_dbg, p.dp_dbg());
  m3(k.dp_dba, p.dp_dba());
  k.dt_sum = p.delta_t();
  k.steps = p.steps();
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 9; ++c) k.cov9[9 * r + c] = p.covariance()(r, c);
  for (int r = 0; r < 15; ++r)
    for (int c = 0; c < 15; ++c) k.cov15[15 * r + c] = p.covariance15()(r, c);
  return k;
}

inline be_camera to_kernel(const gb::VisionCamera& c) {
  be_camera k;
  for (int r = 0; r < 3; ++r) {
    for (int cc = 0; cc < 3; ++cc) k.R_c_b[3 * r + cc] = c.R_c_b(r, cc);
    k.t_c_b[r] = c.t_c_b[r];
  }
  k.f = c.f, k.cx = c.cx, k.cy = c.cy, k.cx_right = c.cx_right, k.baseline = c.baseline;
  return k;
}

inline be_params to_kernel(const gb::BeParams& p, const gi::ImuParams& imu, bool stereo) {
  be_params k;
  k.vision = {p.pixel_sigma, p.huber_pixels,     p.outlier_pixels,     p.min_depth,
              p.max_depth,   p.min_parallax_deg, p.landmark_condition, p.triangulation_iterations,
              stereo ? 1 : 0};
  k.gyro_random_walk = imu.gyro_random_walk;
  k.accel_random_walk = imu.accel_random_walk;
  k.gravity = imu.gravity;
  k.pivot_floor = p.pivot_floor;
  k.condition_limit = p.condition_limit;
  return k;
}

// Golden's smoother and its mirror.
class Harness {
 public:
  static constexpr int kRows = be_track_store::kKeyframes;

  // max_features per keyframe, track_length keyframes per track id.
  Harness(bool stereo, std::uint32_t seed, int max_features = 120, int track_length = 8)
      : opt_(options(stereo, seed, max_features, track_length)),
        world_(opt_),
        params_(model(opt_)),
        stereo_factor_(world_.camera(), params_),
        mono_factor_(world_.camera(), params_) {
    imu_.gyro_noise_density = opt_.gyro_noise * std::sqrt(1.0 / opt_.imu_rate);
    imu_.accel_noise_density = opt_.accel_noise * std::sqrt(1.0 / opt_.imu_rate);
    smoother_ = std::make_unique<gb::Smoother>(params_, world_.camera(), stereo);
    tracks_ = std::make_unique<be_track_store>();
    navion::kernels::be::track_init(*tracks_);
    cam_ = to_kernel(world_.camera());
    kprm_ = to_kernel(params_, imu_, stereo);
    gb::KeyframeState x0 = world_.truth(0);
    x0.bg.setZero();
    x0.ba.setZero();
    const auto f0 = world_.features(0);
    smoother_->initialize(x0.t_ns, x0, gb::Smoother::prior_information(params_, x0.R_w_b), f0);
    add_tracks(0, f0);
  }

  // Next keyframe's preintegration and features (golden's inputs).
  struct Input {
    std::int64_t t_ns;
    gi::Preintegration pim;
    std::vector<gb::FeatureObservation> features;
  };
  Input next_input() {
    const gb::KeyframeState& last = smoother_->latest();
    Input in{world_.truth(kf_ + 1).t_ns, world_.preintegrate(kf_ + 1, imu_, last.bg, last.ba), {}};
    in.features = world_.features(kf_ + 1);
    return in;
  }

  // Feeds golden one keyframe and mirrors its track bookkeeping.
  const gb::KeyframeReport& step(const Input& in) {
    if (static_cast<int>(smoother_->states().size()) >= params_.horizon)
      age_out(smoother_->first_id());
    ++kf_;
    const gb::KeyframeReport& r = smoother_->add_keyframe(in.t_ns, in.pim, in.features);
    add_tracks(static_cast<std::uint64_t>(kf_), in.features);
    return r;
  }

  // The kernels' window equal to golden's current one; returns the number
  // of prior entries outside the fixed pattern (must be 0).
  int window(be_window& w) const {
    const auto& st = smoother_->states();
    w.n = static_cast<int>(st.size());
    w.oldest_row = static_cast<int>(smoother_->first_id() % kRows);
    for (int k = 0; k < w.n; ++k) w.x[k] = to_kernel(st[static_cast<std::size_t>(k)]);
    for (int k = 0; k + 1 < w.n; ++k)
      w.imu[k] = to_kernel(smoother_->imu_factors()[static_cast<std::size_t>(k)].preintegration());
    const gb::LinearPrior& p = smoother_->prior();
    navion::kernels::be::band_clear(w.prior.sys);
    using PL = std::remove_reference_t<decltype(w.prior.sys)>::layout;
    int outside = 0;
    const auto& ids = p.ids();
    for (std::size_t a = 0; a < ids.size(); ++a) {
      const int sa = static_cast<int>(ids[a] - smoother_->first_id());
      if (sa >= PL::kBand + 1 || sa < 0) return 1 << 20;
      w.prior.sys.touched[sa] = true;
      w.prior.lin[sa] = to_kernel(p.linearization_point()[a]);
      for (int r = 0; r < 15; ++r)
        w.prior.sys.e[15 * sa + r] = p.e()(static_cast<Eigen::Index>(15 * a) + r);
      for (std::size_t b = 0; b <= a; ++b) {
        const int sb = static_cast<int>(ids[b] - smoother_->first_id());
        const int i = std::max(sa, sb), j = std::min(sa, sb);
        const std::size_t ai = sa >= sb ? a : b, bj = sa >= sb ? b : a;
        for (int r = 0; r < 15; ++r)
          for (int c = 0; c < 15; ++c) {
            const double v = p.H()(static_cast<Eigen::Index>(15 * ai) + r,
                                   static_cast<Eigen::Index>(15 * bj) + c);
            if (PL::in_band(i, j) && r < PL::rows(i, j)) {
              w.prior.sys.h[PL::offset(i, j) + 15 * r + c] = v;
            } else if (v != 0.0) {
              ++outside;
            }
          }
      }
    }
    return outside;
  }

  gb::Smoother& golden() { return *smoother_; }
  be_track_store& tracks() { return *tracks_; }
  const be_camera& camera() const { return cam_; }
  const be_params& params() const { return kprm_; }
  const gb::BeParams& golden_params() const { return params_; }
  const gi::ImuParams& imu_params() const { return imu_; }
  int keyframe() const { return kf_; }
  const gb::StereoFactor& stereo_factor() const { return stereo_factor_; }
  const gb::MonoFactor& mono_factor() const { return mono_factor_; }
  bool stereo() const { return opt_.stereo; }

  // The golden landmarks' observations (kernel form) by track: window slots,
  // measurements and flags, oldest first.
  struct Track {
    std::vector<int> slots;
    std::vector<Eigen::Vector3d> z;
    std::vector<int> right;
  };
  std::vector<Track> window_tracks() const {
    std::vector<Track> out;
    for (const auto& [id, t] : live_) {
      Track tr;
      for (const auto& o : t.obs) {
        tr.slots.push_back(static_cast<int>(o.kf - smoother_->first_id()));
        tr.z.push_back(o.z);
        tr.right.push_back(o.right);
      }
      out.push_back(tr);
    }
    return out;
  }

 private:
  // The measurement model matches the simulated pixel noise (as golden's
  // smoother test).
  static gb::BeParams model(const golden::be::test::SimOptions& o) {
    gb::BeParams p;
    p.pixel_sigma = o.pixel_noise;
    p.huber_pixels = 3.0 * o.pixel_noise;
    return p;
  }

  static golden::be::test::SimOptions options(bool stereo, std::uint32_t seed, int max_features,
                                              int track_length) {
    golden::be::test::SimOptions o;
    o.max_features = max_features;
    o.track_length = track_length;
    o.stereo = stereo;
    o.gyro_noise = 2e-3;
    o.accel_noise = 2e-2;
    o.bg = Eigen::Vector3d(0.004, -0.003, 0.002);
    o.ba = Eigen::Vector3d(0.05, -0.04, 0.03);
    o.seed = seed;
    return o;
  }

  struct Obs {
    std::uint64_t kf;
    Eigen::Vector3d z;
    int right;
  };
  struct Live {
    int row, f;
    std::vector<Obs> obs;
  };

  void add_tracks(std::uint64_t kf, const std::vector<gb::FeatureObservation>& features) {
    const int row = static_cast<int>(kf % kRows);
    for (const auto& ft : features) {
      auto it = live_.find(ft.id);
      if (it == live_.end()) {
        ASSERT_LT(next_f_[row], be_track_store::kFeatures) << "more new tracks than a row holds";
        it = live_.emplace(ft.id, Live{row, next_f_[row]++, {}}).first;
      }
      Live& l = it->second;
      ASSERT_LT(static_cast<int>(l.obs.size()), be_track_store::kAge)
          << "a track longer than the track age";
      const int right = opt_.stereo && ft.has_right && params_.stereo_right_rows ? 1 : 0;
      const std::uint64_t z[3] = {std::bit_cast<std::uint64_t>(ft.z[0]),
                                  std::bit_cast<std::uint64_t>(ft.z[1]),
                                  std::bit_cast<std::uint64_t>(ft.z[2])};
      ASSERT_EQ(
          navion::kernels::be::track_insert(*tracks_, l.row, l.f, static_cast<int>(l.obs.size()),
                                            static_cast<int>(kf % kRows), z, right != 0),
          navion::kernels::be::kTrackOk);
      l.obs.push_back({kf, ft.z, right});
    }
  }

  void age_out(std::uint64_t oldest) {
    const int row = static_cast<int>(oldest % kRows);
    navion::kernels::be::track_age_out(*tracks_, row);
    next_f_[row] = 0;
    for (auto it = live_.begin(); it != live_.end();) {
      if (it->second.row == row) {
        it = live_.erase(it);
      } else {
        ++it;
      }
    }
  }

  golden::be::test::SimOptions opt_;
  golden::be::test::SimWorld world_;
  gb::BeParams params_;
  gb::StereoFactor stereo_factor_;
  gb::MonoFactor mono_factor_;
  gi::ImuParams imu_;
  std::unique_ptr<gb::Smoother> smoother_;
  std::unique_ptr<be_track_store> tracks_;
  be_camera cam_{};
  be_params kprm_{};
  std::map<std::uint64_t, Live> live_;
  int next_f_[kRows] = {};
  int kf_ = 0;
};

// Golden's linear system (dense H, e) of its window after `keyframes`
// keyframes of the stereo harness world (seed 7).
inline void golden_window_system(int keyframes, Eigen::MatrixXd& H, Eigen::VectorXd& e) {
  Harness h(true, 7u);
  for (int k = 1; k <= keyframes; ++k) ASSERT_FALSE(h.step(h.next_input()).reset);
  gb::Smoother g = h.golden();
  gb::BlockSystem s;
  g.linearize(s);
  H = s.dense();
  e = s.e();
}

}  // namespace navion::test
