#include "navion/chip/chip_pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "navion/chip/chip_binding.h"
#include "navion/chip/chip_top.h"
#include "navion/common/time.h"
#include "navion/dataset/error.h"
#include "navion/golden/be/cpu_timer.h"
#include "navion/run/interrupt.h"

namespace navion::chip {

namespace {

namespace kc = kernels::chip;
namespace gb = golden::be;
namespace gv = golden::vio;
using golden::be::CpuTimer;

std::atomic<bool> g_chip_in_use{false};

Eigen::Isometry3d iso(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m.block<3, 3>(0, 0);
  T.translation() = m.block<3, 1>(0, 3);
  return T;
}

std::uint32_t float_word(double v) {
  const float f = static_cast<float>(v);
  std::uint32_t w;
  std::memcpy(&w, &f, sizeof w);
  return w;
}

Eigen::Matrix3d mat3(const double* d) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d);
}

gb::KeyframeState state(const kc::be_state& k, std::int64_t t_ns) {
  gb::KeyframeState s;
  s.t_ns = t_ns;
  s.R_w_b = mat3(k.R);
  for (int r = 0; r < 3; ++r)
    s.p_w_b[r] = k.p[r], s.v_w_b[r] = k.v[r], s.bg[r] = k.bg[r], s.ba[r] = k.ba[r];
  return s;
}

kc::be_state chip_state(const gb::KeyframeState& s) {
  kc::be_state k;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(k.R) = s.R_w_b;
  for (int r = 0; r < 3; ++r)
    k.p[r] = s.p_w_b[r], k.v[r] = s.v_w_b[r], k.bg[r] = s.bg[r], k.ba[r] = s.ba[r];
  return k;
}

void assign(const kc::chip_preint& k, golden::ife::Preintegration& p) {
  const auto v3 = [](const double* d) { return Eigen::Vector3d(d[0], d[1], d[2]); };
  p.assign(v3(k.bg), v3(k.ba), mat3(k.dR), v3(k.dv), v3(k.dp), k.dt_sum, k.steps, mat3(k.dR_dbg),
           mat3(k.dv_dbg), mat3(k.dv_dba), mat3(k.dp_dbg), mat3(k.dp_dba),
           Eigen::Map<const Eigen::Matrix<double, 9, 9, Eigen::RowMajor>>(k.cov9),
           Eigen::Map<const Eigen::Matrix<double, 15, 15, Eigen::RowMajor>>(k.cov15));
}

golden::ife::IntegrationReport imu_report(const kernels::ife::interval_report& r) {
  golden::ife::IntegrationReport g;
  g.issues = r.issues;
  g.used = r.used;
  g.out_of_order = r.out_of_order;
  g.duplicates = r.duplicates;
  g.non_finite = r.non_finite;
  g.largest_hold = static_cast<double>(r.largest_hold_ns) * 1e-9;
  g.end_holds = r.end_holds;
  return g;
}

// The chip's step report of one iteration as golden solve_step's report
// fields and messages (be_adapter.h's words); returns its outcome.
bool decode_step(const kc::be_iteration& it, int damping_retries, gb::KeyframeReport& rep) {
  namespace bk = kernels::be;
  const int* srep = it.step_rep;
  const double* sval = it.step_val;
  const int attempts = std::min(srep[bk::kStepAttempts], bk::kStepMaxAttempts);
  rep.damping_retries += attempts - 1;
  for (int a = 0; a < attempts; ++a) {
    const int reason = srep[bk::kStepReason + 2 * a];
    const double* v = &sval[bk::kStepAttempt + 4 * a];
    rep.cholesky = gb::CholeskyReport{};
    rep.cholesky.status = reason == bk::kStepNotPositive      ? gb::CholeskyStatus::kNotPositive
                          : reason == bk::kStepIllConditioned ? gb::CholeskyStatus::kIllConditioned
                                                              : gb::CholeskyStatus::kOk;
    rep.cholesky.failed_row = srep[bk::kStepReason + 2 * a + 1];
    rep.cholesky.min_pivot = v[0];
    rep.cholesky.max_pivot = v[1];
    std::ostringstream why;
    if (reason == bk::kStepGood) {
      if (a > 0) {
        std::ostringstream os;
        os << "back end: solved with damping " << sval[bk::kStepLambda] << " after " << a << " retr"
           << (a == 1 ? "y" : "ies");
        rep.messages.push_back(os.str());
      }
      return srep[bk::kStepOk] == 1;
    }
    if (reason == bk::kStepImplausible) {
      why << "implausible step (rotation " << v[2] << " rad, position " << v[3] << " m)";
    } else if (reason == bk::kStepNotPositive) {
      why << "H not positive definite (pivot at row " << rep.cholesky.failed_row << ")";
    } else {
      why << "H ill-conditioned (pivot ratio " << rep.cholesky.condition() << ")";
    }
    rep.messages.push_back("back end: " + why.str() + (a < damping_retries ? ", damping" : ""));
  }
  return false;
}

// The chip's keyframe report as golden's KeyframeReport (be_adapter.h's
// fields and messages, in its order).
gb::KeyframeReport decode_report(const kc::be_report& r, std::int64_t t_ns, int damping_retries) {
  if (r.errors != 0) {
    std::string what;
    if (r.errors & kc::kLmErrFull) what += " the landmark table is full (4,000 rows);";
    if (r.errors & kc::kLmErrUnsorted) what += " feature ids not increasing;";
    if (r.errors & kc::kLmErrRowFull)
      what += " more than 200 tracks start in one keyframe (the track memory's row);";
    if (r.errors & kc::kLmErrTrackStore) what += " the track memory refused an insert;";
    throw std::runtime_error("chip back end at t = " + format_seconds(t_ns) + " s:" + what);
  }
  if (!r.predicted)
    throw std::runtime_error("chip back end at t = " + format_seconds(t_ns) +
                             " s: the window is full before the prediction");
  gb::KeyframeReport rep;
  rep.t_ns = t_ns;
  rep.marginalized = r.marginalized != 0;
  if (r.marg_regularized)
    rep.messages.push_back(
        "back end: oldest keyframe's block not positive definite, marginalized on its positive "
        "eigenvalues");
  for (int i = 0; i < r.iterations && i < kc::kMaxIterations; ++i) {
    const kc::be_iteration& it = r.it[i];
    for (int s = 0; s < gb::kLandmarkStatusCount; ++s)
      rep.landmark_status[static_cast<std::size_t>(s)] = it.lin[s];
    rep.vision_factors = it.lin[7];
    if (it.lin[6] > 0)
      rep.messages.push_back("back end: " + std::to_string(it.lin[6]) +
                             " landmarks outside the fixed pattern of H, not used");
    if (it.lin[8] > 0)
      rep.messages.push_back(
          "back end: " + std::to_string(it.lin[8]) +
          " IMU factors with a covariance that is not positive definite, not used");
    if (i == 0) rep.initial_cost = it.cost;
    rep.h_nonzero_blocks = it.h_nonzero_blocks;
    rep.final_cost = it.cost;
    const bool ok = decode_step(it, damping_retries, rep);
    ++rep.iterations;
    if (!ok) {
      rep.reset = true;
      rep.messages.push_back(
          "back end: reset to the newest keyframe (the linear system could not be solved)");
      break;
    }
    rep.step_norm = it.step_val[kernels::be::kStepNorm];
  }
  rep.window = r.window;
  rep.landmarks = r.landmarks;
  return rep;
}

class ChipPipeline {
 public:
  ChipPipeline(const gv::VioConfig& config, const Calibration& calibration,
               const RegisterWords& words, const ChipRunOptions& options, ChipCycles* cycles)
      : config_(config),
        b_(options.binding ? *options.binding : chip_csim_binding()),
        options_(options),
        cycles_(cycles),
        imu_params_(config.imu),
        left_(gv::camera_from_calibration(calibration.cameras[0], calibration.imu)),
        right_(gv::camera_from_calibration(calibration.cameras[1], calibration.imu)),
        T_B_imu_(iso(calibration.imu.T_B_S)),
        initializer_(config.vio, config.imu.gravity, left_.T_b_c) {
    if (config.vio.imu_noise_from_dataset) {
      imu_params_.gyro_noise_density = calibration.imu.gyroscope_noise_density;
      imu_params_.gyro_random_walk = calibration.imu.gyroscope_random_walk;
      imu_params_.accel_noise_density = calibration.imu.accelerometer_noise_density;
      imu_params_.accel_random_walk = calibration.imu.accelerometer_random_walk;
      imu_params_.rate_hz = calibration.imu.rate_hz;
    }
    if (!options_.trace_path.empty() && !b_.trace_open)
      throw std::invalid_argument("chip: --trace needs the RTL (--chip rtl)");
    check_chip_vfe(config.vfe, left_, right_);
    if (config.be.damping_retries >= kernels::be::kStepMaxAttempts)
      throw std::invalid_argument("chip back end: be.damping_retries must be <= " +
                                  std::to_string(kernels::be::kStepMaxAttempts - 1) +
                                  " (the chip's fixed size)");
    if (g_chip_in_use.exchange(true))
      throw std::logic_error("chip: one run at a time (the top holds the chip)");
    std::unique_ptr<golden::vfe::StereoRectifier> rectifier;
    const std::vector<kernels::ur::node> maps = chip_ur_maps(config.vfe, left_, right_, rectifier);
    // The back end's camera (golden VioPipeline's).
    const Eigen::Isometry3d T_c0_b = left_.T_b_c.inverse();
    gb::VisionCamera c;
    if (config.stereo()) {
      const golden::vfe::StereoRectification& r = rectifier->rectification();
      c.R_c_b = r.R_rl_c0 * T_c0_b.linear();
      c.t_c_b = r.R_rl_c0 * T_c0_b.translation();
      c.f = r.K_left(0, 0);
      c.cx = r.K_left(0, 2);
      c.cy = r.K_left(1, 2);
      c.cx_right = r.K_right(0, 2);
      c.baseline = r.baseline;
    } else {
      c.R_c_b = T_c0_b.linear();
      c.t_c_b = T_c0_b.translation();
      c.f = 0.5 * (left_.fu + left_.fv);
    }
    kernels::be::vision_camera cam;
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(cam.R_c_b) = c.R_c_b;
    for (int k = 0; k < 3; ++k) cam.t_c_b[k] = c.t_c_b[k];
    cam.f = c.f, cam.cx = c.cx, cam.cy = c.cy, cam.cx_right = c.cx_right, cam.baseline = c.baseline;
    out_ = std::make_unique<kc::chip_frame_out>();
    points_ = std::make_unique<kc::chip_points_out>();
    init_ = std::make_unique<kc::chip_init_in>();
    b_.top(kc::kChipOpConfigure, words.data(), maps.data(), &cam, 0, nullptr, nullptr, 0, nullptr,
           nullptr, nullptr, nullptr, nullptr);
    if (cycles_ && b_.cycles) cycles_->configure = b_.cycles();
    if (cycles_ && b_.busy_names)
      cycles_->blocks.assign(b_.busy_names(), b_.busy_names() + b_.busy_blocks);
    result_.init_mode = "none";
    stats_.stage = "chip";
    stats_.implementation = b_.implementation;
    ife_stats_.stage = "ife";
    ife_stats_.implementation = b_.implementation;
    be_stats_.stage = "be";
    be_stats_.implementation = b_.implementation;
  }
  ~ChipPipeline() {
    if (tracing_) {  // an interrupted run: no half waveform under the name asked for
      b_.trace_close();
      std::error_code ec;
      std::filesystem::remove(partial_trace(), ec);
    }
    g_chip_in_use = false;
  }
  ChipPipeline(const ChipPipeline&) = delete;
  ChipPipeline& operator=(const ChipPipeline&) = delete;

  gv::VioResult& result() { return result_; }

  void process(std::int64_t t_ns, const cv::Mat& left, const cv::Mat& right,
               std::span<const ImuSample> imu) {
    check(left, "left");
    const bool stereo = config_.stereo();
    if (stereo) {
      if (right.empty())
        throw std::invalid_argument("chip: the frame at " + std::to_string(t_ns) +
                                    " ns has no right image (stereo mode stores every pair)");
      check(right, "right");
    }
    if (have_prev_ && t_ns <= prev_t_ns_)
      throw std::invalid_argument("chip: time stamp " + std::to_string(t_ns) +
                                  " ns does not follow the previous frame's " +
                                  std::to_string(prev_t_ns_) + " ns");
    const CpuTimer t_ife;
    send_imu(imu, t_ns);
    result_.times.ife_ms += t_ife.ms();
    const cv::Mat l = left.isContinuous() ? left : left.clone();
    const cv::Mat r = stereo ? (right.isContinuous() ? right : right.clone()) : cv::Mat();
    const std::uint64_t index = result_.frames;
    if (!options_.trace_path.empty() && !tracing_ && index >= options_.trace_first &&
        index <= options_.trace_last) {
      if (!b_.trace_open(partial_trace().c_str()))
        throw std::runtime_error("chip: cannot write the waveform " + options_.trace_path +
                                 " (a model built without waveforms)");
      tracing_ = true;
    }
    const CpuTimer t_chip;
    b_.top(kc::kChipOpFrame, nullptr, nullptr, nullptr, 0, nullptr, nullptr, t_ns,
           l.ptr<std::uint8_t>(), stereo ? r.ptr<std::uint8_t>() : nullptr, nullptr, out_.get(),
           nullptr);
    const double chip_ms = t_chip.ms();
    if (tracing_ && index >= options_.trace_last) {
      b_.trace_close();
      tracing_ = false;
      std::filesystem::rename(partial_trace(), options_.trace_path);  // whole, or not at all
    }
    const kc::chip_frame_out& o = *out_;
    if (b_.cycles) {
      const std::uint64_t c = b_.cycles();
      stats_.cycles += c;
      stats_.max_cycles = std::max(stats_.max_cycles, c);
      if (cycles_) {
        std::vector<std::uint64_t> busy;
        if (b_.busy_cycles) busy.assign(b_.busy_cycles(), b_.busy_cycles() + b_.busy_blocks);
        cycles_->frames.push_back(
            {t_ns, o.vfe.keyframe != 0, o.be_keyframe != 0, c, std::move(busy)});
      }
    }
    if (o.status & kc::kChipTimeOrder)
      throw std::logic_error("chip: refused the frame at " + std::to_string(t_ns) + " ns");
    result_.times.vfe_ms += chip_ms;
    ++result_.frames;
    ++stats_.calls;
    if (have_prev_) {
      const golden::ife::IntegrationReport rep = imu_report(o.imu);
      if (!rep.ok())
        message("IMU between frames at t = " + format_seconds(t_ns) + " s: " + rep.describe());
    }
    if (!have_prev_) first_t_ns_ = t_ns;
    have_prev_ = true;
    prev_t_ns_ = t_ns;
    to_frame_output(t_ns, o.vfe, o.tracks, frame_);
    if (o.vfe.keyframe) {
      ++result_.vfe_keyframes;
      ++vfe_keyframes_;
      result_.times.vfe_keyframe_ms += chip_ms;
      ++ife_stats_.calls;
    }
    if (!initialized_) {
      if (o.vfe.keyframe) try_initialize(imu);
      return;
    }
    if (!o.vfe.keyframe) {
      result_.tracking.push_back(to_pose(t_ns, mat3(o.R), Eigen::Vector3d(o.p[0], o.p[1], o.p[2])));
      return;
    }
    // A keyframe through the back end.
    const gb::KeyframeReport rep = decode_report(o.be, t_ns, config_.be.damping_retries);
    ++result_.be_keyframes;
    ++be_stats_.calls;
    result_.vision_factors += static_cast<std::size_t>(rep.vision_factors);
    result_.h_nonzero_blocks += static_cast<std::size_t>(rep.h_nonzero_blocks);
    for (std::size_t k = 0; k < rep.landmark_status.size(); ++k)
      result_.landmark_status[k] += static_cast<std::size_t>(rep.landmark_status[k]);
    result_.resets += rep.reset;
    result_.damped_solves += rep.damping_retries > 0;
    for (const auto& m : rep.messages) message("t = " + format_seconds(t_ns) + " s: " + m);
    if (frame_.status != golden::vfe::FrameStatus::kOk || rep.vision_factors == 0) {
      std::ostringstream os;
      os << "t = " << format_seconds(t_ns) << " s: keyframe with " << frame_.features.size()
         << " features (" << golden::vfe::to_string(frame_.status) << "), " << rep.vision_factors
         << " vision factors: IMU-only propagation";
      message(os.str());
    }
    // States that left the window, as the smoother last estimated them.
    for (std::size_t k = 0; k < window_.size(); ++k) {
      const std::uint64_t id = first_id_ + k;
      if (id >= o.first_id || id < smoothed_next_) continue;
      result_.smoothed_keyframes.push_back(
          to_pose(window_[k].t_ns, window_[k].R_w_b, window_[k].p_w_b));
      smoothed_next_ = id + 1;
    }
    take_window(o);
    if (rep.reset) smoothed_next_ = first_id_;
    for (int k = 0; k < o.finished; ++k) result_.map.push_back(point(o.points[k]));
    const gb::KeyframeState& x = window_.back();
    result_.keyframes.push_back(to_pose(t_ns, x.R_w_b, x.p_w_b));
    result_.tracking.push_back(result_.keyframes.back());
  }

  gv::VioResult finish() {
    if (initialized_) {
      for (std::size_t k = 0; k < window_.size(); ++k)
        if (first_id_ + k >= smoothed_next_)
          result_.smoothed_keyframes.push_back(
              to_pose(window_[k].t_ns, window_[k].R_w_b, window_[k].p_w_b));
      b_.top(kc::kChipOpFinish, nullptr, nullptr, nullptr, 0, nullptr, nullptr, 0, nullptr, nullptr,
             nullptr, nullptr, points_.get());
      if (cycles_ && b_.cycles) cycles_->finish = b_.cycles();
      for (int k = 0; k < points_->count; ++k) result_.map.push_back(point(points_->p[k]));
    }
    result_.stages = {stats_};
    result_.ife_stage = ife_stats_;
    result_.be_stage = be_stats_;
    result_.vfe_frame_keyframes = vfe_keyframes_;
    const gv::StageTimes& t = result_.times;
    if (result_.be_keyframes > 0)
      result_.ms_per_keyframe =
          (t.vfe_keyframe_ms + t.be_ms()) / static_cast<double>(result_.be_keyframes);
    if (t.total_ms > 0)
      result_.fps_tracking = 1000.0 * static_cast<double>(result_.frames) / t.total_ms;
    gv::VioResult out = std::move(result_);
    result_ = gv::VioResult{};
    return out;
  }

 private:
  void check(const cv::Mat& img, const char* which) const {
    if (img.type() != CV_8UC1 || img.cols != kc::kCols || img.rows != kc::kRows)
      throw std::invalid_argument(std::string("chip: the ") + which + " frame is " +
                                  std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                  " of type " + std::to_string(img.type()) +
                                  "; expected 8-bit grey 752x480");
  }

  std::string partial_trace() const { return options_.trace_path + ".partial"; }

  // The samples not sent yet up to the first one at or after t_ns, in
  // blocks: the IFE interpolates the rates at the frame's time between the
  // samples around it (golden integrate_interval), so the chip needs that
  // sample before the frame; a real system waits at most one IMU period for
  // it. The FIFO keeps it for the next interval.
  void send_imu(std::span<const ImuSample> imu, std::int64_t t_ns) {
    std::int64_t t[kc::kImuBlock];
    std::uint32_t w[kc::kImuWords * kc::kImuBlock];
    const auto wanted = [&] {
      return next_imu_ < imu.size() && (next_imu_ == 0 || imu[next_imu_ - 1].t_ns < t_ns);
    };
    while (wanted()) {
      int n = 0;
      while (n < kc::kImuBlock && wanted()) {
        const ImuSample& s = imu[next_imu_++];
        t[n] = s.t_ns;
        for (int c = 0; c < 3; ++c) {
          w[kc::kImuWords * n + c] = float_word(s.gyro[c]);
          w[kc::kImuWords * n + 3 + c] = float_word(s.accel[c]);
        }
        ++n;
      }
      const int taken = b_.top(kc::kChipOpImu, nullptr, nullptr, nullptr, n, t, w, 0, nullptr,
                               nullptr, nullptr, nullptr, nullptr);
      if (cycles_ && b_.cycles) cycles_->imu += b_.cycles();
      if (taken != n)
        throw std::runtime_error(
            "chip: the IMU FIFO (" + std::to_string(kc::kImuFifo) +
            " samples) is full before the frame at t = " + format_seconds(t_ns) + " s");
    }
  }

  void message(const std::string& m) {
    if (static_cast<int>(result_.messages.size()) < config_.vio.max_messages) {
      result_.messages.push_back(m);
    } else {
      ++result_.dropped_messages;
    }
  }

  Pose to_pose(std::int64_t t_ns, const Eigen::Matrix3d& R_w_b,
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

  static gb::MapPoint point(const kc::map_point& m) {
    return {m.id, gb::Vec3(m.p[0], m.p[1], m.p[2]), m.total};
  }

  void take_window(const kc::chip_frame_out& o) {
    window_.clear();
    for (int k = 0; k < o.window; ++k) window_.push_back(state(o.x[k], o.t[k]));
    first_id_ = o.first_id;
  }

  // golden VioPipeline::start: the chip's back end from x with `prior`.
  void start(std::int64_t t_ns, const gb::KeyframeState& x, const gb::Mat15& prior,
             std::size_t features) {
    init_->t_ns = t_ns;
    init_->x0 = chip_state(x);
    Eigen::Map<Eigen::Matrix<double, 15, 15, Eigen::RowMajor>>(init_->info) = prior;
    const int st = b_.top(kc::kChipOpInitialize, nullptr, nullptr, nullptr, 0, nullptr, nullptr, 0,
                          nullptr, nullptr, init_.get(), out_.get(), nullptr);
    if (cycles_ && b_.cycles) cycles_->initialize = b_.cycles();
    if (st != 0) throw std::logic_error("chip: refused the initialization");
    decode_report(out_->be, t_ns, config_.be.damping_retries);  // its errors
    initialized_ = true;
    take_window(*out_);
    smoothed_next_ = 0;
    pending_.clear();
    result_.init_t_ns = t_ns;
    result_.keyframes.push_back(to_pose(t_ns, x.R_w_b, x.p_w_b));
    result_.tracking.push_back(result_.keyframes.back());
    std::ostringstream os;
    os << "initialized (" << result_.init_mode << ") at t = " << format_seconds(t_ns) << " s with "
       << features << " features";
    message(os.str());
  }

  // golden VioPipeline::try_initialize on the chip's keyframe (frame_, and
  // its IMU interval in out_); the chip restarts its interval itself.
  void try_initialize(std::span<const ImuSample> imu) {
    const golden::vfe::FrameOutput& out = frame_;
    const std::string& mode = config_.vio.init;
    if (out.timestamp_ns - first_t_ns_ < initializer_.rest_window_ns() - 1'000'000) {
      pending_.clear();
      pending_.push_back(
          {out.timestamp_ns, out.features, golden::ife::Preintegration(imu_params_)});
      return;
    }
    if (mode != "motion") {
      if (const std::optional<gb::KeyframeState> x =
              initializer_.from_rest(imu, out.timestamp_ns)) {
        gb::BeParams p = config_.be;
        p.prior_velocity_sigma = std::min(p.prior_velocity_sigma, 0.01);  // standing still
        result_.init_mode = "rest";
        start(out.timestamp_ns, *x, gb::Smoother::prior_information(p, x->R_w_b),
              out.features.size());
        return;
      }
    }
    if (mode == "rest") {
      if (!waiting_reported_)
        message("initialization from rest: the IMU is not at rest yet, waiting");
      waiting_reported_ = true;
      return;
    }
    golden::ife::Preintegration pim(imu_params_);
    assign(out_->keyframe_imu, pim);
    pending_.push_back({out.timestamp_ns, out.features, pim});
    if (static_cast<int>(pending_.size()) <= config_.vio.motion_keyframes) return;
    if (config_.stereo()) {
      const gv::MotionInit m = initializer_.from_motion(pending_);
      if (!m.state) {
        message(m.message);
        pending_.erase(pending_.begin());
        return;
      }
      const gb::KeyframeState& x = *m.state;
      gb::BeParams p = config_.be;
      p.prior_velocity_sigma = config_.vio.motion_velocity_sigma;
      p.prior_roll_pitch_sigma = std::max(p.prior_roll_pitch_sigma, 0.05);
      result_.init_mode = "motion";
      start(x.t_ns, x, gb::Smoother::prior_information(p, x.R_w_b),
            pending_.back().features.size());
      return;
    }
    const std::optional<gb::KeyframeState> x = initializer_.from_gravity(imu, out.timestamp_ns);
    if (!x) return;
    gb::BeParams p = config_.be;
    p.prior_velocity_sigma = 1.0;
    p.prior_roll_pitch_sigma = std::max(p.prior_roll_pitch_sigma, 0.1);
    result_.init_mode = "gravity";
    start(out.timestamp_ns, *x, gb::Smoother::prior_information(p, x->R_w_b), out.features.size());
  }

  gv::VioConfig config_;
  const ChipBinding& b_;
  ChipRunOptions options_;
  ChipCycles* cycles_;
  bool tracing_ = false;
  golden::ife::ImuParams imu_params_;
  golden::PinholeRadtan left_, right_;
  Eigen::Isometry3d T_B_imu_;
  gv::Initializer initializer_;
  std::unique_ptr<kc::chip_frame_out> out_;
  std::unique_ptr<kc::chip_points_out> points_;
  std::unique_ptr<kc::chip_init_in> init_;
  golden::vfe::FrameOutput frame_;
  std::size_t next_imu_ = 0;
  bool have_prev_ = false, initialized_ = false, waiting_reported_ = false;
  std::int64_t prev_t_ns_ = 0, first_t_ns_ = 0;
  std::vector<gv::MotionKeyframe> pending_;
  std::vector<gb::KeyframeState> window_;  // the chip's window after its last keyframe
  std::uint64_t first_id_ = 0, smoothed_next_ = 0;
  std::size_t vfe_keyframes_ = 0;
  golden::vfe::StageStats stats_;
  golden::ife::StageStats ife_stats_, be_stats_;
  gv::VioResult result_;
};

}  // namespace

gv::VioResult run_chip(const dataset::Sequence& seq, const gv::VioConfig& config,
                       const RegisterWords& words, const run::ProgressCallback& progress,
                       const ChipRunOptions& options, ChipCycles* cycles) {
  if (cycles) *cycles = ChipCycles{};
  ChipPipeline chip(config, seq.calibration, words, options, cycles);
  return run::drive(chip, seq, config, progress);
}

}  // namespace navion::chip
