// Stage be through the BE tops (C-sim or RTL), driven keyframe by keyframe
// in golden Smoother's order (golden/be/src/smoother.cpp):
//   add_keyframe  marginalize when the window is full
//                 (navion_be_linearize_top with only_oldest = 1: the oldest
//                 track row's factors; navion_be_marginalize_top: Schur
//                 complement into the prior, track age-out, window shift), predict
//                 (navion_be_predict_top), then `iterations` Gauss-Newton steps:
//                 navion_be_linearize_top, navion_be_step_top (the damped step of golden's
//                 solve_step: Levenberg retries on a copy of H, the band
//                 solver, the finite / max_step_rotation / max_step_position
//                 checks, |dx| and the convergence flag |dx| <
//                 step_tolerance; kernels/be/gn_step.h),
//                 navion_be_retract_top; a window reset to the newest
//                 keyframe with a fresh, looser prior when the step top
//                 finds no good step. The host does no arithmetic of the
//                 step: it prints golden's messages, word for word, from the
//                 step top's per-attempt report, and keeps the books.
//   tracks        golden's landmark bookkeeping (one track per feature id,
//                 at most max_track_age newest observations, a track ends
//                 when the oldest keyframe it was seen in is marginalized)
//                 is kept here, and the two-stage track memory is written
//                 from it before every linearization: a track lives in the
//                 row of its oldest observation (track_init, track_insert).
//   map points    the landmarks the marginalization removes and, at the end,
//                 the window's, triangulated by navion_be_vision_factor_top
//                 at the states golden triangulates them at (the
//                 marginalization's states; the last linearization's).
// Tops is a policy struct of static call functions, one per top (linearize,
// step, retract, marginalize, predict, vision), each with its cycles()
// counterpart (*_cycles(); 0 for C simulation): be_csim.cpp and be_rtl.cpp
// instantiate KernelBackEnd<BeCsim> and KernelBackEnd<BeRtl>. Stats: calls =
// keyframes; cycles = the RTL cycles of all tops over the run, max_cycles =
// of the costliest keyframe; cycles() the split of the last keyframe.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "backend_stages.h"
#include "navion/golden/be/cpu_timer.h"
#include "navion/stages/registry.h"

namespace navion::stages {

namespace be_adapter {

namespace gb = golden::be;
namespace bk = kernels::be;
using Layout = tops::be_system::layout;
using TrackStore = tops::be_track_store;

using golden::be::CpuTimer;

// The C simulation of the tops (no cycles).
struct BeCsim {
  static constexpr const char* kName = "csim";
  template <class... A>
  static void linearize(A... a) {
    navion_be_linearize_top(a...);
  }
  template <class... A>
  static void step(A... a) {
    navion_be_step_top(a...);
  }
  template <class... A>
  static void retract(A... a) {
    navion_be_retract_top(a...);
  }
  template <class... A>
  static void marginalize(A... a) {
    navion_be_marginalize_top(a...);
  }
  template <class... A>
  static int predict(A... a) {
    return navion_be_predict_top(a...);
  }
  template <class... A>
  static void vision(A... a) {
    navion_be_vision_factor_top(a...);
  }
  static std::uint64_t linearize_cycles() { return 0; }
  static std::uint64_t step_cycles() { return 0; }
  static std::uint64_t retract_cycles() { return 0; }
  static std::uint64_t marginalize_cycles() { return 0; }
  static std::uint64_t predict_cycles() { return 0; }
};

template <class Tops>
class KernelBackEnd final : public gb::BackEnd, public BeCycleSource {
 public:
  KernelBackEnd(const gb::BeParams& p, const gb::VisionCamera& c, bool stereo)
      : BackEnd(Tops::kName),
        p_(p),
        stereo_(stereo),
        cam_(to_kernel(c)),
        prm_(to_kernel(p, stereo)),
        sprm_(to_kernel_step(p)) {
    const auto need = [](bool ok, const std::string& what) {
      if (!ok)
        throw StageError(std::string("stage be=") + Tops::kName + ": " + what +
                         " (the size the kernels' tops are built for)");
    };
    need(p.horizon >= 2 && p.horizon <= tops::kBeHorizon, "be.horizon must be 2 .. 20");
    need(p.max_track_age >= 2 && p.max_track_age <= tops::kBeAge,
         "be.max_track_age must be 2 .. 10");
    need(p.damping_retries >= 0 && p.damping_retries < bk::kStepMaxAttempts,
         "be.damping_retries must be 0 .. " + std::to_string(bk::kStepMaxAttempts - 1));
    w_ = std::make_unique<tops::be_window>();
    tracks_ = std::make_unique<TrackStore>();
    sys_ = std::make_unique<tops::be_system>();
    work_ = std::make_unique<tops::be_system>();
    scratch_ = std::make_unique<tops::be_system>();
    lm_ = std::make_unique<tops::be_landmark>();
    w_->n = 0;
  }

  bool initialized() const override { return w_->n > 0; }

  void initialize(std::int64_t t_ns, const gb::KeyframeState& x0, const gb::Mat15& prior,
                  const std::vector<gb::FeatureObservation>& features) override {
    landmarks_.clear();
    first_id_ = 0;
    t_.assign(1, t_ns);
    w_->n = 1;
    w_->oldest_row = 0;
    w_->x[0] = to_kernel(x0);
    set_prior(w_->x[0], prior);
    add_features(0, features);
    lin_valid_ = false;
    report_ = gb::KeyframeReport{};
    report_.t_ns = t_ns;
    report_.window = 1;
    report_.landmarks = static_cast<int>(landmarks_.size());
    sync();
  }

  const gb::KeyframeReport& add_keyframe(
      std::int64_t t_ns, const golden::ife::Preintegration& pim,
      const std::vector<gb::FeatureObservation>& features) override {
    ++stats_.calls;
    cycles_ = BeCycles{};
    report_ = gb::KeyframeReport{};
    report_.t_ns = t_ns;
    to_kernel_imu(pim.params(), prm_);
    if (w_->n >= p_.horizon) {
      const CpuTimer t0;
      marginalize();
      report_.marginalize_ms = t0.ms();
      report_.marginalized = true;
    }
    const tops::be_preint kp = to_kernel(pim);
    const int predicted = Tops::predict(w_.get(), &kp, &prm_);
    cycles_.predict += Tops::predict_cycles();
    if (predicted != 1)
      throw StageError(std::string("stage be=") + Tops::kName +
                       ": the window is full before the prediction");
    t_.push_back(t_ns);
    add_features(first_id_ + static_cast<std::uint64_t>(w_->n) - 1, features);
    write_tracks();

    const int n = w_->n;
    for (int it = 0; it < p_.iterations; ++it) {
      const CpuTimer t_lin;
      for (int k = 0; k < n; ++k) lin_x_[k] = w_->x[k];
      lin_first_ = first_id_;
      lin_n_ = n;
      lin_valid_ = true;
      int rep[9];
      double cost = 0;
      Tops::linearize(w_.get(), tracks_.get(), &cam_, &prm_, 0, sys_.get(), rep, &cost);
      cycles_.linearize += Tops::linearize_cycles();
      report_.linearize_ms += t_lin.ms();
      for (int s = 0; s < gb::kLandmarkStatusCount; ++s)
        report_.landmark_status[static_cast<std::size_t>(s)] = rep[s];
      report_.vision_factors = rep[7];
      if (rep[6] > 0)
        report_.messages.push_back("back end: " + std::to_string(rep[6]) +
                                   " landmarks outside the fixed pattern of H, not used");
      if (rep[8] > 0)
        report_.messages.push_back(
            "back end: " + std::to_string(rep[8]) +
            " IMU factors with a covariance that is not positive definite, not used");
      if (it == 0) report_.initial_cost = cost;
      report_.h_nonzero_blocks = nonzero_blocks(*sys_, n);
      report_.final_cost = cost;
      const CpuTimer t_solve;
      const bool ok = solve_step(n);
      report_.solve_ms += t_solve.ms();
      ++report_.iterations;
      if (!ok) {
        reset_window("the linear system could not be solved");
        break;
      }
      const CpuTimer t_ret;
      Tops::retract(w_.get(), dx_);
      cycles_.retract += Tops::retract_cycles();
      report_.retract_ms += t_ret.ms();
      report_.step_norm = sval_[bk::kStepNorm];
      if (srep_[bk::kStepConverged]) break;
    }
    report_.window = w_->n;
    const std::uint64_t c = cycles_.total();
    stats_.cycles += c;
    stats_.max_cycles = std::max(stats_.max_cycles, c);
    add_part_cycles();
    report_.landmarks = static_cast<int>(landmarks_.size());
    sync();
    return report_;
  }

  const gb::KeyframeState& latest() const override { return states_.back(); }
  const std::deque<gb::KeyframeState>& states() const override { return states_; }
  std::uint64_t first_id() const override { return first_id_; }
  const gb::KeyframeReport& report() const override { return report_; }
  const BeCycles& cycles() const override { return cycles_; }

  std::vector<gb::MapPoint> take_finished_points() override {
    std::vector<gb::MapPoint> out;
    out.swap(finished_);
    return out;
  }

  std::vector<gb::MapPoint> active_points() const override {
    std::vector<gb::MapPoint> out;
    if (!lin_valid_) return out;
    for (const auto& [id, l] : landmarks_) {
      double p[3];
      if (triangulate(l, lin_x_, lin_first_, lin_n_, p))
        out.push_back({id, gb::Vec3(p[0], p[1], p[2]), l.total});
    }
    return out;
  }

 private:
  struct Obs {
    std::uint64_t kf;
    gb::Vec3 z;
    bool right;
  };
  struct Landmark {
    std::vector<Obs> obs;  // oldest first, at most max_track_age
    int total = 0;
  };

  void set_prior(const tops::be_state& x, const gb::Mat15& information) {
    double info[225];
    Eigen::Map<Eigen::Matrix<double, 15, 15, Eigen::RowMajor>> m_info(info);
    m_info = information;
    bk::prior_on_state(w_->prior, x, info);
  }

  void add_features(std::uint64_t kf, const std::vector<gb::FeatureObservation>& features) {
    for (const gb::FeatureObservation& f : features) {
      Landmark& l = landmarks_[f.id];
      l.obs.push_back({kf, f.z, stereo_ && f.has_right && p_.stereo_right_rows});
      ++l.total;
      if (static_cast<int>(l.obs.size()) > p_.max_track_age) l.obs.erase(l.obs.begin());
    }
  }

  // The track memory from the landmarks: row = the oldest observation's
  // keyframe (mod 20), features numbered in id order within a row.
  void write_tracks() {
    bk::track_init(*tracks_);
    int next[TrackStore::kKeyframes] = {};
    for (const auto& [id, l] : landmarks_) {
      if (l.obs.empty()) continue;
      const int row = static_cast<int>(l.obs.front().kf % TrackStore::kKeyframes);
      const int f = next[row]++;
      if (f >= TrackStore::kFeatures)
        throw StageError(std::string("stage be=") + Tops::kName +
                         ": more than 200 tracks start in one keyframe (the track memory's row)");
      for (std::size_t a = 0; a < l.obs.size(); ++a) {
        const Obs& o = l.obs[a];
        const std::uint64_t z[3] = {std::bit_cast<std::uint64_t>(o.z[0]),
                                    std::bit_cast<std::uint64_t>(o.z[1]),
                                    std::bit_cast<std::uint64_t>(o.z[2])};
        const int r = bk::track_insert(*tracks_, row, f, static_cast<int>(a),
                                       static_cast<int>(o.kf % TrackStore::kKeyframes), z, o.right);
        if (r != bk::kTrackOk)
          throw StageError(std::string("stage be=") + Tops::kName +
                           ": track memory insert failed (status " + std::to_string(r) + ")");
      }
    }
  }

  // The landmark triangulated at the states x (slot 0 = keyframe first);
  // false unless its vision factor is valid there.
  bool triangulate(const Landmark& l, const tops::be_state* x, std::uint64_t first, int n,
                   double p[3]) const {
    int slot[10] = {}, right[10] = {};
    double z[30] = {};
    int m = 0;
    for (const Obs& o : l.obs) {
      if (o.kf < first || o.kf >= first + static_cast<std::uint64_t>(n) || m >= tops::kBeAge)
        return false;
      slot[m] = static_cast<int>(o.kf - first);
      right[m] = o.right ? 1 : 0;
      for (int c = 0; c < 3; ++c) z[3 * m + c] = o.z[c];
      ++m;
    }
    Tops::vision(&cam_, &prm_, x, slot, z, right, m, lm_.get());
    if (lm_->status != bk::kLmValid) return false;
    for (int c = 0; c < 3; ++c) p[c] = lm_->p_w[c];
    return true;
  }

  // The keyframe's cycles by top into the run's (stats_.part_cycles).
  void add_part_cycles() {
    const std::pair<const char*, std::uint64_t> parts[] = {{"linearize", cycles_.linearize},
                                                           {"step", cycles_.step},
                                                           {"retract", cycles_.retract},
                                                           {"marginalize", cycles_.marginalize},
                                                           {"predict", cycles_.predict}};
    if (stats_.part_cycles.empty())
      for (const auto& [name, n] : parts) stats_.part_cycles.emplace_back(name, 0);
    for (std::size_t k = 0; k < std::size(parts); ++k)
      stats_.part_cycles[k].second += parts[k].second;
  }

  void marginalize() {
    // The landmarks seen from the oldest keyframe go into the prior and
    // leave the window (golden: valid ones go to the map).
    for (const auto& [id, l] : landmarks_) {
      if (l.obs.empty() || l.obs.front().kf != first_id_) continue;
      double p[3];
      if (triangulate(l, w_->x, first_id_, w_->n, p))
        finished_.push_back({id, gb::Vec3(p[0], p[1], p[2]), l.total});
    }
    int rep[2];
    if (w_->n >= 2) {
      int lrep[9];
      double cost = 0;
      Tops::linearize(w_.get(), tracks_.get(), &cam_, &prm_, 1, scratch_.get(), lrep, &cost);
      cycles_.marginalize += Tops::linearize_cycles();
    }
    Tops::marginalize(w_.get(), tracks_.get(), scratch_.get(), rep);
    cycles_.marginalize += Tops::marginalize_cycles();
    if (rep[1])
      report_.messages.push_back(
          "back end: oldest keyframe's block not positive definite, marginalized on its positive "
          "eigenvalues");
    for (auto it = landmarks_.begin(); it != landmarks_.end();) {
      if (it->second.obs.empty() || it->second.obs.front().kf == first_id_) {
        it = landmarks_.erase(it);
      } else {
        ++it;
      }
    }
    t_.pop_front();
    ++first_id_;
  }

  static int nonzero_blocks(const tops::be_system& s, int n) {
    int c = 0;
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n && Layout::in_band(i, j); ++i) {
        const int o = Layout::offset(i, j), words = Layout::rows(i, j) * bk::kS;
        for (int k = 0; k < words; ++k)
          if (s.h[o + k] != 0.0) {
            ++c;
            break;
          }
      }
    return c;
  }

  // golden Smoother::solve_step: one call of the step top (dx_ on success),
  // golden's report fields and messages from its per-attempt report.
  bool solve_step(int n) {
    Tops::step(sys_.get(), work_.get(), n, &sprm_, dx_, srep_, sval_);
    cycles_.step += Tops::step_cycles();
    const int attempts = srep_[bk::kStepAttempts];
    report_.damping_retries += attempts - 1;
    for (int a = 0; a < attempts; ++a) {
      const int reason = srep_[bk::kStepReason + 2 * a];
      const double* v = &sval_[bk::kStepAttempt + 4 * a];
      report_.cholesky = gb::CholeskyReport{};
      report_.cholesky.status = reason == bk::kStepNotPositive ? gb::CholeskyStatus::kNotPositive
                                : reason == bk::kStepIllConditioned
                                    ? gb::CholeskyStatus::kIllConditioned
                                    : gb::CholeskyStatus::kOk;
      report_.cholesky.failed_row = srep_[bk::kStepReason + 2 * a + 1];
      report_.cholesky.min_pivot = v[0];
      report_.cholesky.max_pivot = v[1];
      std::ostringstream why;
      if (reason == bk::kStepGood) {
        if (a > 0) {
          std::ostringstream os;
          os << "back end: solved with damping " << sval_[bk::kStepLambda] << " after " << a
             << " retr" << (a == 1 ? "y" : "ies");
          report_.messages.push_back(os.str());
        }
        return srep_[bk::kStepOk] == 1;
      }
      if (reason == bk::kStepImplausible) {
        why << "implausible step (rotation " << v[2] << " rad, position " << v[3] << " m)";
      } else if (reason == bk::kStepNotPositive) {
        why << "H not positive definite (pivot at row " << report_.cholesky.failed_row << ")";
      } else {
        why << "H ill-conditioned (pivot ratio " << report_.cholesky.condition() << ")";
      }
      report_.messages.push_back("back end: " + why.str() +
                                 (a < p_.damping_retries ? ", damping" : ""));
    }
    return false;
  }

  // golden Smoother::reset_window.
  void reset_window(const std::string& why) {
    report_.reset = true;
    report_.messages.push_back("back end: reset to the newest keyframe (" + why + ")");
    const tops::be_state x = w_->x[w_->n - 1];
    const std::uint64_t id = first_id_ + static_cast<std::uint64_t>(w_->n) - 1;
    std::map<std::uint64_t, Landmark> kept;
    for (auto& [lid, l] : landmarks_) {
      if (!l.obs.empty() && l.obs.back().kf == id) {
        Landmark nl;
        nl.obs.push_back(l.obs.back());
        nl.total = 1;
        kept.emplace(lid, nl);
      }
    }
    landmarks_.swap(kept);
    w_->n = 1;
    w_->x[0] = x;
    w_->oldest_row = static_cast<int>(id % TrackStore::kKeyframes);
    t_.assign(1, t_.back());
    first_id_ = id;
    lin_valid_ = false;
    gb::BeParams loose = p_;
    loose.prior_velocity_sigma = std::max(p_.prior_velocity_sigma, 0.5);
    loose.prior_roll_pitch_sigma = std::max(p_.prior_roll_pitch_sigma, 0.05);
    set_prior(x, gb::Smoother::prior_information(loose, from_kernel(x, 0).R_w_b));
  }

  void sync() {
    states_.clear();
    for (int k = 0; k < w_->n; ++k)
      states_.push_back(from_kernel(w_->x[k], t_[static_cast<std::size_t>(k)]));
  }

  gb::BeParams p_;
  bool stereo_;
  tops::be_camera cam_;
  tops::be_params prm_;
  tops::be_step_params sprm_;
  std::unique_ptr<tops::be_window> w_;
  std::unique_ptr<TrackStore> tracks_;
  std::unique_ptr<tops::be_system> sys_, work_, scratch_;
  std::unique_ptr<tops::be_landmark> lm_;
  double dx_[tops::kBeDenseDim] = {};
  int srep_[tops::kBeStepRepWords] = {};
  double sval_[tops::kBeStepValWords] = {};
  BeCycles cycles_;
  std::deque<std::int64_t> t_;
  std::uint64_t first_id_ = 0;
  std::map<std::uint64_t, Landmark> landmarks_;
  std::vector<gb::MapPoint> finished_;
  std::deque<gb::KeyframeState> states_;
  tops::be_state lin_x_[tops::kBeHorizon] = {};  // states of the last linearization
  std::uint64_t lin_first_ = 0;
  int lin_n_ = 0;
  bool lin_valid_ = false;
  gb::KeyframeReport report_;
};

}  // namespace be_adapter

}  // namespace navion::stages
