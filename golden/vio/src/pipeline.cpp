#include "navion/golden/vio/pipeline.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include <Eigen/Dense>

#include "navion/common/time.h"
#include "navion/golden/be/cpu_timer.h"

namespace navion::golden::vio {

namespace {

using be::CpuTimer;

Eigen::Isometry3d iso(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m.block<3, 3>(0, 0);
  T.translation() = m.block<3, 1>(0, 3);
  return T;
}

// The samples needed to integrate [t0, t1]: from the last one at or before t0
// to the first one at or after t1.
std::span<const ImuSample> samples_for(std::span<const ImuSample> imu, std::int64_t t0,
                                       std::int64_t t1) {
  const auto by_time = [](const ImuSample& s, std::int64_t t) { return s.t_ns < t; };
  auto lo = std::lower_bound(imu.begin(), imu.end(), t0, by_time);
  if (lo != imu.begin() && (lo == imu.end() || lo->t_ns > t0)) --lo;
  auto hi = std::lower_bound(lo, imu.end(), t1, by_time);
  if (hi != imu.end()) ++hi;
  return {lo, hi};
}

}  // namespace

PinholeRadtan camera_from_calibration(const CameraCalibration& cam, const ImuCalibration& imu) {
  PinholeRadtan c = pinhole_radtan(cam);
  c.T_b_c = iso(imu.T_B_S).inverse() * iso(cam.T_B_S);
  return c;
}

VioPipeline::VioPipeline(const VioConfig& config, const Calibration& calibration,
                         const PipelineStages& stages)
    : config_(config),
      imu_params_(config.imu),
      left_(camera_from_calibration(calibration.cameras[0], calibration.imu)),
      right_(camera_from_calibration(calibration.cameras[1], calibration.imu)),
      T_B_imu_(iso(calibration.imu.T_B_S)),
      initializer_(config.vio, config.imu.gravity, left_.T_b_c, config.rest),
      initial_state_(stages.initial_state),
      rest_(config.vio, config.rest, config.imu.gravity, 0.5 * (left_.fu + left_.fv)) {
  if (config.vio.imu_noise_from_dataset) {
    imu_params_.gyro_noise_density = calibration.imu.gyroscope_noise_density;
    imu_params_.gyro_random_walk = calibration.imu.gyroscope_random_walk;
    imu_params_.accel_noise_density = calibration.imu.accelerometer_noise_density;
    imu_params_.accel_random_walk = calibration.imu.accelerometer_random_walk;
    imu_params_.rate_hz = calibration.imu.rate_hz;
  }
  ife_ = stages.ife ? stages.ife(imu_params_) : ife::golden_preintegration(imu_params_);
  if (stages.frontend) {
    vfe_ = stages.frontend(config.vfe, left_, right_);
  } else {
    vfe_ = std::make_unique<vfe::VisionFrontEnd>(config.vfe, left_, right_, stages.vfe);
  }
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
  backend_->set_zupt_params(config.zupt);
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

Pose VioPipeline::to_pose(std::int64_t t_ns, const Eigen::Matrix3d& R_w_b,
                          const Eigen::Vector3d& p_w_b) const {
  Eigen::Isometry3d T_w_imu = Eigen::Isometry3d::Identity();
  T_w_imu.linear() = R_w_b;
  T_w_imu.translation() = p_w_b;
  const Eigen::Isometry3d T_w_B = T_w_imu * T_B_imu_.inverse();
  Pose p;
  p.t_ns = t_ns;
  p.p = T_w_B.translation();
  p.q = Eigen::Quaterniond(T_w_B.linear()).normalized();
  return p;
}

std::vector<be::FeatureObservation> VioPipeline::features_for_backend(
    const std::vector<vfe::Observation>& features) const {
  std::vector<be::FeatureObservation> f;
  f.reserve(features.size());
  for (const vfe::Observation& o : features) {
    be::FeatureObservation b;
    b.id = o.id;
    if (config_.stereo()) {
      b.z =
          Eigen::Vector3d(o.stereo.left_rect.x(), o.stereo.left_rect.y(), o.stereo.right_rect.x());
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
  rest_since_keyframe_ = true;
  last_keyframe_t_ns_ = t_ns;
  smoothed_next_ = 0;
  pending_.clear();
  ife_->reset(x.bg, x.ba);
  result_.init_t_ns = t_ns;
  result_.keyframes.push_back(to_pose(t_ns, x.R_w_b, x.p_w_b));
  result_.tracking.push_back(result_.keyframes.back());
  std::ostringstream os;
  os << "initialized (" << result_.init_mode << ") at t = " << format_seconds(t_ns) << " s with "
     << features.size() << " features";
  if (last_keyframe_rest_) os << ", at rest";
  if (vision_deferred_) os << ", vision waiting for parallax";
  message(os.str());
}

bool VioPipeline::try_initialize(const vfe::FrameOutput& out, std::span<const ImuSample> imu) {
  const std::string& mode = config_.vio.init;
  if (out.timestamp_ns - first_t_ns_ < initializer_.rest_window_ns() - 1'000'000) {
    // Not enough IMU yet for the rest check; keep the keyframe for motion.
    pending_.clear();
    pending_.push_back({out.timestamp_ns, out.features, ife::Preintegration(imu_params_)});
    ife_->reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    return false;
  }
  if (initial_state_) {
    const std::optional<be::KeyframeState> x = initial_state_(out.timestamp_ns);
    if (!x) return false;
    be::BeParams p = config_.be;
    p.prior_velocity_sigma = std::min(p.prior_velocity_sigma, 0.01);  // the true velocity
    result_.init_mode = "oracle";
    start(out.timestamp_ns, *x, be::Smoother::prior_information(p, x->R_w_b),
          features_for_backend(out));
    return true;
  }
  if (mode != "motion") {
    if (const std::optional<be::KeyframeState> x = initializer_.from_rest(imu, out.timestamp_ns)) {
      be::BeParams p = config_.be;
      p.prior_velocity_sigma = std::min(p.prior_velocity_sigma, 0.01);  // standing still
      result_.init_mode = "rest";
      // At rest for the zero-velocity updates when the images agree (a
      // constant velocity looks like rest to the IMU).
      last_keyframe_rest_ = config_.rest.detect && rest_.last().at_rest();
      backend_->set_stationary(last_keyframe_rest_);
      if (last_keyframe_rest_) ++result_.rest_keyframes;
      // Mono: no vision factor without parallax; the IMU and the zero-velocity
      // updates hold the state until the tracks have moved (deferred_features).
      vision_deferred_ = !config_.stereo() && last_keyframe_rest_;
      if (vision_deferred_) {
        anchor_features_ = out.features;
        anchor_id_ = 0;
        R_anchor_b_.setIdentity();
      }
      start(out.timestamp_ns, *x, be::Smoother::prior_information(p, x->R_w_b),
            vision_deferred_ ? std::vector<be::FeatureObservation>{} : features_for_backend(out));
      return true;
    }
  }
  if (mode == "rest") {
    if (!waiting_reported_)
      message("initialization from rest: the IMU is not at rest yet, waiting");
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
    const MotionInit m = initializer_.from_motion(pending_);
    if (!m.state) {
      message(m.message);
      pending_.erase(pending_.begin());
      return false;
    }
    const be::KeyframeState& x = *m.state;
    be::BeParams p = config_.be;
    p.prior_velocity_sigma = config_.vio.motion_velocity_sigma;
    p.prior_roll_pitch_sigma = std::max(p.prior_roll_pitch_sigma, 0.05);
    result_.init_mode = "motion";
    vfe::FrameOutput last;
    last.features = pending_.back().features;
    start(x.t_ns, x, be::Smoother::prior_information(p, x.R_w_b), features_for_backend(last));
    return true;
  }
  // Mono: gravity from the mean specific force over the window, velocity unknown.
  const std::optional<be::KeyframeState> x = initializer_.from_gravity(imu, out.timestamp_ns);
  if (!x) return false;
  be::BeParams p = config_.be;
  p.prior_velocity_sigma = 1.0;
  p.prior_roll_pitch_sigma = std::max(p.prior_roll_pitch_sigma, 0.1);
  result_.init_mode = "gravity";
  start(out.timestamp_ns, *x, be::Smoother::prior_information(p, x->R_w_b),
        features_for_backend(out));
  return true;
}

void VioPipeline::process(std::int64_t t_ns, const cv::Mat& left, const cv::Mat& right,
                          std::span<const ImuSample> imu) {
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
    if (!rep.ok())
      message("IMU between frames at t = " + format_seconds(t_ns) + " s: " + rep.describe());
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
  const RestCheck rest = rest_.update(imu, t_ns, out.features, initialized() ? &bg : nullptr);
  if (!rest.at_rest()) rest_since_keyframe_ = false;
  if (config_.rest.detect && rest.at_rest()) ++result_.rest_frames;
  R_anchor_b_ = R_anchor_b_ * R_prev_curr;
  // Mono's anchor: the newest frame at rest whose pose is that of the last
  // back-end keyframe (at rest, every frame since at rest), with the newest
  // tracks (the front end replaces them as they age, also at rest).
  if (vision_deferred_ && initialized() && last_keyframe_rest_ && rest_since_keyframe_) {
    anchor_features_ = out.features;
    anchor_id_ = backend_->first_id() + backend_->states().size() - 1;
    R_anchor_b_.setIdentity();
  }

  if (out.keyframe) {
    ++result_.vfe_keyframes;
    result_.times.vfe_keyframe_ms += vfe_ms;
  }
  if (!initialized()) {
    if (out.keyframe && try_initialize(out, imu)) record(out, nullptr);
    return;
  }
  // At rest the back end takes a keyframe at most every rest_keyframe_interval:
  // the others would pile up identical states (tracked only, like frames).
  const bool at_rest = config_.rest.detect && rest_since_keyframe_;
  const bool rest_skip =
      out.keyframe && at_rest && last_keyframe_rest_ &&
      static_cast<double>(t_ns - last_keyframe_t_ns_) < 1e9 * config_.rest.keyframe_interval;
  if (rest_skip) ++result_.rest_tracked_keyframes;
  if (!out.keyframe || rest_skip) {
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
  if (at_rest && !backend_->supports_zupt() && !zupt_reported_) {
    message("t = " + format_seconds(t_ns) + " s: at rest, but the back end (" +
            backend_->stats().implementation + ") has no zero-velocity updates");
    zupt_reported_ = true;
  }
  if (at_rest != last_keyframe_rest_)
    message("t = " + format_seconds(t_ns) +
            " s: " + (at_rest ? "at rest (zero-velocity updates)" : "moving"));
  backend_->set_stationary(at_rest);
  const std::vector<be::FeatureObservation> features =
      vision_deferred_ ? deferred_features(out, at_rest) : features_for_backend(out);
  const be::KeyframeReport& rep = backend_->add_keyframe(t_ns, pim, features);
  result_.rest_keyframes += at_rest;
  last_keyframe_rest_ = at_rest;
  last_keyframe_t_ns_ = t_ns;
  rest_since_keyframe_ = true;
  if (vision_deferred_ && at_rest) {
    anchor_features_ = out.features;
    anchor_id_ = backend_->first_id() + backend_->states().size() - 1;
  }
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
  for (const auto& m : rep.messages) message("t = " + format_seconds(t_ns) + " s: " + m);
  if (!vision_deferred_ && (out.status != vfe::FrameStatus::kOk || rep.vision_factors == 0)) {
    std::ostringstream os;
    os << "t = " << format_seconds(t_ns) << " s: keyframe with " << out.features.size()
       << " features (" << vfe::to_string(out.status) << "), " << rep.vision_factors
       << " vision factors: IMU-only propagation";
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
  record(out, &rep);
}

std::vector<be::FeatureObservation> VioPipeline::deferred_features(const vfe::FrameOutput& out,
                                                                   bool at_rest) {
  if (at_rest) return {};
  // Rotation of the current left camera in the anchor's, from the gyro.
  const Eigen::Matrix3d R_b_c = left_.T_b_c.linear();
  const Eigen::Matrix3d R_canchor_c = R_b_c.transpose() * R_anchor_b_ * R_b_c;
  int common = 0;
  const double parallax =
      parallax_px(anchor_features_, out.features, R_canchor_c, 0.5 * (left_.fu + left_.fv), common);
  // The anchor's tracks lost (the front end replaced them): vision starts
  // now, its landmarks from this keyframe on.
  const bool lost = common < config_.rest.mono_min_tracks;
  if (!lost && !(parallax >= config_.rest.mono_parallax_px)) return {};
  vision_deferred_ = false;
  result_.vision_t_ns = out.timestamp_ns;
  // The anchor's tracks join its keyframe, so the landmarks span the motion
  // since rest, which the IMU measured from zero velocity: the scale.
  const bool anchored =
      !lost && backend_->add_observations(anchor_id_, features_for_backend(anchor_features_));
  std::ostringstream os;
  os << "t = " << format_seconds(out.timestamp_ns) << " s: mono vision starts, ";
  if (lost)
    os << "only " << common << " tracks left since the last frame at rest";
  else
    os << "parallax " << parallax << " px over " << common << " tracks since the last frame at rest"
       << (anchored ? "" : " (its keyframe left the window: the landmarks start here)");
  message(os.str());
  return features_for_backend(out);
}

void VioPipeline::record(const vfe::FrameOutput& out, const be::KeyframeReport* report) {
  KeyframeDiagnostics d;
  d.t_ns = out.timestamp_ns;
  d.initialization = report == nullptr || report->reset;
  d.reset = report != nullptr && report->reset;
  d.features = static_cast<int>(out.features.size());
  if (!out.features.empty()) {
    double sum = 0;
    d.track_length_min = out.features.front().age;
    for (const vfe::Observation& o : out.features) {
      sum += o.age;
      d.track_length_min = std::min(d.track_length_min, o.age);
    }
    d.track_length_mean = sum / static_cast<double>(out.features.size());
  }
  if (out.mono.status != vfe::RansacStatus::kTooFewPoints) d.mono_inliers = out.mono.inlier_count;
  if (out.stereo.status != vfe::RansacStatus::kTooFewPoints)
    d.stereo_inliers = out.stereo.inlier_count;
  d.vision_factors = report != nullptr ? report->vision_factors : 0;
  if (report != nullptr)
    d.parallax_px = parallax_px(previous_keyframe_, out.features, out.R_ckf_c,
                                0.5 * (left_.fu + left_.fv), d.continued);
  const be::KeyframeState& x = backend_->latest();
  d.R_w_b = x.R_w_b;
  d.p_w_b = x.p_w_b;
  d.v_w_b = x.v_w_b;
  d.bg = x.bg;
  d.ba = x.ba;
  d.has_covariance = backend_->latest_pose_covariance(d.pose_covariance);
  result_.keyframe_log.push_back(d);
  previous_keyframe_ = out.features;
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
    result_.ms_per_keyframe =
        (t.vfe_keyframe_ms + t.be_ms()) / static_cast<double>(result_.be_keyframes);
  if (t.total_ms > 0)
    result_.fps_tracking = 1000.0 * static_cast<double>(result_.frames) / t.total_ms;
  VioResult out = std::move(result_);
  result_ = VioResult{};
  return out;
}

}  // namespace navion::golden::vio
