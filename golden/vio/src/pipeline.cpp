#include "navion/golden/vio/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include <Eigen/Dense>

#include "navion/dataset/error.h"
#include "navion/golden/be/cpu_timer.h"
#include "navion/golden/ife/so3.h"

namespace navion::golden::vio {

namespace {

using Clock = std::chrono::steady_clock;
using be::CpuTimer;

Eigen::Isometry3d iso(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m.block<3, 3>(0, 0);
  T.translation() = m.block<3, 1>(0, 3);
  return T;
}

// The samples needed to integrate [t0, t1]: from the last one at or before t0
// to the first one at or after t1.
std::span<const ife::ImuSample> samples_for(std::span<const ife::ImuSample> imu, std::int64_t t0, std::int64_t t1) {
  const auto by_time = [](const ife::ImuSample& s, std::int64_t t) { return s.t_ns < t; };
  auto lo = std::lower_bound(imu.begin(), imu.end(), t0, by_time);
  if (lo != imu.begin() && (lo == imu.end() || lo->t_ns > t0)) --lo;
  auto hi = std::lower_bound(lo, imu.end(), t1, by_time);
  if (hi != imu.end()) ++hi;
  return {lo, hi};
}

struct ImuStats {
  Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero(), accel_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_std = Eigen::Vector3d::Zero(), accel_std = Eigen::Vector3d::Zero();
  int n = 0;
};

ImuStats imu_stats(std::span<const ife::ImuSample> imu, std::int64_t t0, std::int64_t t1) {
  ImuStats s;
  Eigen::Vector3d g2 = Eigen::Vector3d::Zero(), a2 = Eigen::Vector3d::Zero();
  for (const auto& x : imu) {
    if (x.t_ns < t0 || x.t_ns > t1 || !x.gyro.allFinite() || !x.accel.allFinite()) continue;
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

// A world orientation whose z axis is opposite to gravity (yaw left free).
Eigen::Matrix3d gravity_aligned(const Eigen::Vector3d& up_b) {
  return Eigen::Quaterniond::FromTwoVectors(up_b, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

struct VioPipeline::PendingKeyframe {
  std::int64_t t_ns;
  std::vector<vfe::Observation> features;
  ife::Preintegration pim;  // from the previous pending keyframe (empty for the first)
};

PinholeRadtan camera_from_calibration(const dataset::CameraCalibration& cam, const dataset::ImuCalibration& imu) {
  PinholeRadtan c;
  c.width = cam.width;
  c.height = cam.height;
  c.fu = cam.intrinsics[0];
  c.fv = cam.intrinsics[1];
  c.cu = cam.intrinsics[2];
  c.cv = cam.intrinsics[3];
  c.k1 = cam.distortion[0];
  c.k2 = cam.distortion[1];
  c.p1 = cam.distortion[2];
  c.p2 = cam.distortion[3];
  c.T_b_c = iso(imu.T_B_S).inverse() * iso(cam.T_B_S);
  return c;
}

VioPipeline::VioPipeline(const VioConfig& config, const dataset::Calibration& calibration,
                         const PipelineStages& stages)
    : config_(config),
      imu_params_(config.imu),
      left_(camera_from_calibration(calibration.cameras[0], calibration.imu)),
      right_(camera_from_calibration(calibration.cameras[1], calibration.imu)),
      T_B_imu_(iso(calibration.imu.T_B_S)) {
  if (config.vio.imu_noise_from_dataset) {
    imu_params_.gyro_noise_density = calibration.imu.gyroscope_noise_density;
    imu_params_.gyro_random_walk = calibration.imu.gyroscope_random_walk;
    imu_params_.accel_noise_density = calibration.imu.accelerometer_noise_density;
    imu_params_.accel_random_walk = calibration.imu.accelerometer_random_walk;
    imu_params_.rate_hz = calibration.imu.rate_hz;
  }
  ife_ = stages.ife ? stages.ife(imu_params_) : ife::golden_preintegration(imu_params_);
  vfe_ = std::make_unique<vfe::VisionFrontEnd>(config.vfe, left_, right_, stages.vfe);
  const Eigen::Isometry3d T_c0_b = left_.T_b_c.inverse();
  if (config.stereo()) {
    const vfe::StereoRectification& r = vfe_->rectifier()->rectification();
    be_camera_.R_c_b = r.R_rl_c0 * T_c0_b.linear();
    be_camera_.t_c_b = r.R_rl_c0 * T_c0_b.translation();
    be_camera_.f = r.K_left(0, 0);
    be_camera_.cx = r.K_left(0, 2);
    be_camera_.cy = r.K_left(1, 2);
    be_camera_.cx_right = r.K_right(0, 2);
    be_camera_.baseline = r.baseline;
  } else {
    be_camera_.R_c_b = T_c0_b.linear();
    be_camera_.t_c_b = T_c0_b.translation();
    be_camera_.f = 0.5 * (left_.fu + left_.fv);
  }
  backend_ = stages.be ? stages.be(config.be, be_camera_, config.stereo())
                       : be::golden_backend(config.be, be_camera_, config.stereo());
  result_.init_mode = "none";
}

VioPipeline::~VioPipeline() = default;

void VioPipeline::message(const std::string& m) {
  if (static_cast<int>(result_.messages.size()) < config_.vio.max_messages) {
    result_.messages.push_back(m);
  } else {
    ++result_.dropped_messages;
  }
}

eval::Pose VioPipeline::to_pose(std::int64_t t_ns, const Eigen::Matrix3d& R_w_b, const Eigen::Vector3d& p_w_b) const {
  Eigen::Isometry3d T_w_imu = Eigen::Isometry3d::Identity();
  T_w_imu.linear() = R_w_b;
  T_w_imu.translation() = p_w_b;
  const Eigen::Isometry3d T_w_B = T_w_imu * T_B_imu_.inverse();
  eval::Pose p;
  p.t_ns = t_ns;
  p.p = T_w_B.translation();
  p.q = Eigen::Quaterniond(T_w_B.linear()).normalized();
  return p;
}

std::vector<be::FeatureObservation> VioPipeline::features_for_backend(const vfe::FrameOutput& out) const {
  std::vector<be::FeatureObservation> f;
  f.reserve(out.features.size());
  for (const vfe::Observation& o : out.features) {
    be::FeatureObservation b;
    b.id = o.id;
    if (config_.stereo()) {
      b.z = Eigen::Vector3d(o.stereo.left_rect.x(), o.stereo.left_rect.y(), o.stereo.right_rect.x());
      b.has_right = o.stereo.status == vfe::StereoStatus::kValid;
    } else {
      b.z = Eigen::Vector3d(be_camera_.f * o.xn.x(), be_camera_.f * o.xn.y(), 0.0);
    }
    f.push_back(b);
  }
  return f;
}

void VioPipeline::start(std::int64_t t_ns, const be::KeyframeState& x, const be::Mat15& prior,
                        const std::vector<be::FeatureObservation>& features) {
  backend_->initialize(t_ns, x, prior, features);
  smoothed_next_ = 0;
  pending_.clear();
  ife_->reset(x.bg, x.ba);
  result_.init_t_ns = t_ns;
  result_.keyframes.push_back(to_pose(t_ns, x.R_w_b, x.p_w_b));
  result_.tracking.push_back(result_.keyframes.back());
  std::ostringstream os;
  os << "initialized (" << result_.init_mode << ") at t = " << eval::format_seconds(t_ns) << " s with "
     << features.size() << " features";
  message(os.str());
}

bool VioPipeline::initialize_from_rest(const vfe::FrameOutput& out, std::span<const ife::ImuSample> imu) {
  const auto w = static_cast<std::int64_t>(config_.vio.rest_window * 1e9);
  const ImuStats s = imu_stats(imu, out.timestamp_ns - w, out.timestamp_ns);
  const bool rest = s.n >= 5 && s.gyro_std.maxCoeff() < config_.vio.rest_gyro_std &&
                    s.accel_std.maxCoeff() < config_.vio.rest_accel_std &&
                    std::abs(s.accel_mean.norm() - imu_params_.gravity) < 0.5;
  if (!rest) return false;
  be::KeyframeState x;
  x.t_ns = out.timestamp_ns;
  x.R_w_b = gravity_aligned(s.accel_mean.normalized());
  x.bg = s.gyro_mean;
  be::BeParams p = config_.be;
  p.prior_velocity_sigma = std::min(p.prior_velocity_sigma, 0.01);  // standing still
  result_.init_mode = "rest";
  start(out.timestamp_ns, x, be::Smoother::prior_information(p, x.R_w_b), features_for_backend(out));
  return true;
}

bool VioPipeline::initialize_from_motion() {
  const std::size_t M = pending_.size() - 1;
  const Eigen::Isometry3d T_b_c = left_.T_b_c;
  const Eigen::Matrix3d R_c_b = T_b_c.linear().transpose();
  // Relative motion of consecutive keyframes from the stereo points, rotation from the gyro.
  std::vector<Eigen::Isometry3d> T_b0_bk{Eigen::Isometry3d::Identity()};
  for (std::size_t k = 1; k <= M; ++k) {
    const Eigen::Matrix3d R_bp_bk = pending_[k].pim.delta_R();
    const Eigen::Matrix3d R_cp_ck = R_c_b * R_bp_bk * T_b_c.linear();
    std::map<std::uint64_t, Eigen::Vector3d> prev;
    for (const auto& o : pending_[k - 1].features)
      if (o.stereo.status == vfe::StereoStatus::kValid) prev[o.id] = o.stereo.p_c0;
    std::vector<Eigen::Vector3d> t;  // candidates for t_ck_cp
    for (const auto& o : pending_[k].features) {
      if (o.stereo.status != vfe::StereoStatus::kValid) continue;
      const auto it = prev.find(o.id);
      if (it != prev.end()) t.push_back(o.stereo.p_c0 - R_cp_ck.transpose() * it->second);
    }
    if (t.size() < 8) {
      message("initialization from motion: only " + std::to_string(t.size()) + " stereo matches between keyframes");
      return false;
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
    const ife::Preintegration& q = pending_[k].pim;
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
  if (!(std::abs(g0.norm() - imu_params_.gravity) < 0.3 * imu_params_.gravity)) {
    std::ostringstream os;
    os << "initialization from motion: gravity estimate " << g0.norm() << " m/s^2 rejected";
    message(os.str());
    return false;
  }
  g0 = g0.normalized() * imu_params_.gravity;
  Eigen::Vector3d v0 = Eigen::Vector3d::Zero();
  double tt = 0;
  for (std::size_t k = 1; k <= M; ++k) {
    v0 += T[k] * (T_b0_bk[k].translation() - dp[k] - 0.5 * g0 * T[k] * T[k]);
    tt += T[k] * T[k];
  }
  v0 /= tt;
  const Eigen::Matrix3d R_w_b0 = gravity_aligned(-g0.normalized());
  be::KeyframeState x;
  x.t_ns = pending_[M].t_ns;
  x.R_w_b = R_w_b0 * T_b0_bk[M].linear();
  x.p_w_b = R_w_b0 * T_b0_bk[M].translation();
  x.v_w_b = R_w_b0 * (v0 + g0 * T[M] + dv[M]);
  be::BeParams p = config_.be;
  p.prior_velocity_sigma = config_.vio.motion_velocity_sigma;
  p.prior_roll_pitch_sigma = std::max(p.prior_roll_pitch_sigma, 0.05);
  result_.init_mode = "motion";
  vfe::FrameOutput last;
  last.features = pending_[M].features;
  start(x.t_ns, x, be::Smoother::prior_information(p, x.R_w_b), features_for_backend(last));
  return true;
}

bool VioPipeline::try_initialize(const vfe::FrameOutput& out, std::span<const ife::ImuSample> imu) {
  const std::string& mode = config_.vio.init;
  const auto w = static_cast<std::int64_t>(config_.vio.rest_window * 1e9);
  if (out.timestamp_ns - first_t_ns_ < w - 1'000'000) {
    // Not enough IMU yet for the rest check; keep the keyframe for motion.
    pending_.clear();
    pending_.push_back({out.timestamp_ns, out.features, ife::Preintegration(imu_params_)});
    ife_->reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    return false;
  }
  if (mode != "motion" && initialize_from_rest(out, imu)) return true;
  if (mode == "rest") {
    if (!waiting_reported_) message("initialization from rest: the IMU is not at rest yet, waiting");
    waiting_reported_ = true;
    ife_->reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    return false;
  }
  const CpuTimer t_ife;
  pending_.push_back({out.timestamp_ns, out.features, ife_->keyframe()});
  result_.times.ife_ms += t_ife.ms();
  ife_->reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  if (static_cast<int>(pending_.size()) <= config_.vio.motion_keyframes) return false;
  if (config_.stereo()) {
    if (initialize_from_motion()) return true;
    pending_.erase(pending_.begin());
    return false;
  }
  // Mono: gravity from the mean specific force over the window, velocity unknown.
  const ImuStats s = imu_stats(imu, out.timestamp_ns - w, out.timestamp_ns);
  if (s.n < 5) return false;
  be::KeyframeState x;
  x.t_ns = out.timestamp_ns;
  x.R_w_b = gravity_aligned(s.accel_mean.normalized());
  be::BeParams p = config_.be;
  p.prior_velocity_sigma = 1.0;
  p.prior_roll_pitch_sigma = std::max(p.prior_roll_pitch_sigma, 0.1);
  result_.init_mode = "gravity";
  start(out.timestamp_ns, x, be::Smoother::prior_information(p, x.R_w_b), features_for_backend(out));
  return true;
}

void VioPipeline::process(std::int64_t t_ns, const cv::Mat& left, const cv::Mat& right,
                          std::span<const ife::ImuSample> imu) {
  const CpuTimer t_ife;
  const Eigen::Vector3d bg = initialized() ? backend_->latest().bg : Eigen::Vector3d::Zero();
  const Eigen::Vector3d ba = initialized() ? backend_->latest().ba : Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_prev_curr = Eigen::Matrix3d::Identity();
  if (!have_prev_) {
    first_t_ns_ = t_ns;
  } else {
    const auto span = samples_for(imu, prev_t_ns_, t_ns);
    ife::Preintegration step(imu_params_, bg, ba);
    const ife::IntegrationReport rep = ife::integrate_interval(step, span, prev_t_ns_, t_ns);
    ife_->integrate(span, prev_t_ns_, t_ns);
    if (!rep.ok()) message("IMU between frames at t = " + eval::format_seconds(t_ns) + " s: " + rep.describe());
    if (rep.used > 0) R_prev_curr = step.delta_R();
  }
  result_.times.ife_ms += t_ife.ms();

  const CpuTimer t_vfe;
  const vfe::FrameOutput& out = vfe_->process(t_ns, left, right, R_prev_curr);
  const double vfe_ms = t_vfe.ms();
  result_.times.vfe_ms += vfe_ms;
  ++result_.frames;
  have_prev_ = true;
  prev_t_ns_ = t_ns;

  if (out.keyframe) {
    ++result_.vfe_keyframes;
    result_.times.vfe_keyframe_ms += vfe_ms;
  }
  if (!initialized()) {
    if (out.keyframe) try_initialize(out, imu);
    return;
  }
  if (!out.keyframe) {
    const be::KeyframeState& x = backend_->latest();
    const CpuTimer t_pred;
    const ife::NavState n = ife_->current().predict({x.R_w_b, x.v_w_b, x.p_w_b}, x.bg, x.ba);
    result_.times.ife_ms += t_pred.ms();
    result_.tracking.push_back(to_pose(t_ns, n.R_w_b, n.p_w));
    return;
  }

  // A keyframe for the back end.
  const std::deque<be::KeyframeState> before = backend_->states();
  const std::uint64_t first_before = backend_->first_id();
  const CpuTimer t_kf_ife;
  const ife::Preintegration& pim = ife_->keyframe();
  result_.times.ife_ms += t_kf_ife.ms();
  const be::KeyframeReport& rep = backend_->add_keyframe(t_ns, pim, features_for_backend(out));
  ++result_.be_keyframes;
  result_.vision_factors += static_cast<std::size_t>(rep.vision_factors);
  result_.h_nonzero_blocks += static_cast<std::size_t>(rep.h_nonzero_blocks);
  for (std::size_t k = 0; k < rep.landmark_status.size(); ++k)
    result_.landmark_status[k] += static_cast<std::size_t>(rep.landmark_status[k]);
  result_.resets += rep.reset;
  result_.damped_solves += rep.damping_retries > 0;
  result_.times.be_linearize_ms += rep.linearize_ms;
  result_.times.be_solve_ms += rep.solve_ms;
  result_.times.be_marginalize_ms += rep.marginalize_ms;
  result_.times.be_retract_ms += rep.retract_ms;
  for (const auto& m : rep.messages) message("t = " + eval::format_seconds(t_ns) + " s: " + m);
  if (out.status != vfe::FrameStatus::kOk || rep.vision_factors == 0) {
    std::ostringstream os;
    os << "t = " << eval::format_seconds(t_ns) << " s: keyframe with " << out.features.size() << " features ("
       << vfe::to_string(out.status) << "), " << rep.vision_factors << " vision factors: IMU-only propagation";
    message(os.str());
  }
  // States that left the window, as the smoother last estimated them.
  for (std::size_t k = 0; k < before.size(); ++k) {
    const std::uint64_t id = first_before + k;
    if (id >= backend_->first_id() || id < smoothed_next_) continue;
    result_.smoothed_keyframes.push_back(to_pose(before[k].t_ns, before[k].R_w_b, before[k].p_w_b));
    smoothed_next_ = id + 1;
  }
  if (rep.reset) smoothed_next_ = backend_->first_id();
  for (auto& p : backend_->take_finished_points()) result_.map.push_back(p);

  const be::KeyframeState& x = backend_->latest();
  result_.keyframes.push_back(to_pose(t_ns, x.R_w_b, x.p_w_b));
  result_.tracking.push_back(result_.keyframes.back());
  ife_->reset(x.bg, x.ba);
}

VioResult VioPipeline::finish() {
  if (initialized()) {
    const auto& s = backend_->states();
    for (std::size_t k = 0; k < s.size(); ++k)
      if (backend_->first_id() + k >= smoothed_next_)
        result_.smoothed_keyframes.push_back(to_pose(s[k].t_ns, s[k].R_w_b, s[k].p_w_b));
    for (auto& p : backend_->take_finished_points()) result_.map.push_back(p);
    for (auto& p : backend_->active_points()) result_.map.push_back(p);
  }
  result_.stages = vfe_->stage_stats();
  result_.ife_stage = ife_->stats();
  result_.be_stage = backend_->stats();
  result_.vfe_frame_keyframes = vfe_->keyframes();
  const StageTimes& t = result_.times;
  if (result_.be_keyframes > 0)
    result_.ms_per_keyframe = (t.vfe_keyframe_ms + t.be_ms()) / static_cast<double>(result_.be_keyframes);
  if (t.total_ms > 0) result_.fps_tracking = 1000.0 * static_cast<double>(result_.frames) / t.total_ms;
  VioResult out = std::move(result_);
  result_ = VioResult{};
  return out;
}

VioResult run_vio(const dataset::Sequence& seq, const VioConfig& config, const ProgressCallback& progress,
                  const PipelineStages& stages) {
  const auto t0 = Clock::now();
  const CpuTimer cpu;
  VioPipeline vio(config, seq.calibration, stages);
  std::vector<ife::ImuSample> imu;
  imu.reserve(seq.imu.size());
  for (const auto& s : seq.imu) imu.push_back({s.timestamp_ns, s.gyro, s.accel});
  double load_ms = 0;
  const std::size_t n = seq.frames.size();
  for (std::size_t i = 0; i < n; ++i) {
    const CpuTimer tl;
    cv::Mat left, right;
    try {
      left = seq.left(i);
      // The right image only matters at keyframes, but whether a frame
      // becomes one is decided inside the front end: load it in stereo mode.
      if (config.stereo()) right = seq.right(i);
    } catch (const dataset::DatasetError& e) {
      vio.result().messages.push_back(std::string("frame skipped: ") + e.what());
      continue;
    }
    load_ms += tl.ms();
    vio.process(seq.frames[i].timestamp_ns, left, right, imu);
    if (progress && ((i + 1) % static_cast<std::size_t>(config.vio.progress_every) == 0 || i + 1 == n)) {
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      progress({i + 1, n, vio.result().be_keyframes, s > 0 ? static_cast<double>(i + 1) / s : 0.0});
    }
  }
  vio.result().times.image_load_ms = load_ms;
  vio.result().times.total_ms = cpu.ms();
  vio.result().times.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return vio.finish();
}

}  // namespace navion::golden::vio
