#include "navion/synth/generator.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <stdexcept>

#include "navion/dataset/writer.h"
#include "navion/synth/random.h"

namespace navion::synth {
namespace {

Eigen::Isometry3d iso(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m.topLeftCorner<3, 3>();
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

Calibration synthetic_calibration(const GeneratorOptions& o, const Preset& p) {
  Calibration c = euroc_calibration();
  for (CameraCalibration& cam : c.cameras)
    for (double& d : cam.distortion) d *= p.distortion_scale;
  if (o.imu_densities) {
    c.imu.gyroscope_noise_density = o.imu_densities->gyroscope_noise_density;
    c.imu.gyroscope_random_walk = o.imu_densities->gyroscope_random_walk;
    c.imu.accelerometer_noise_density = o.imu_densities->accelerometer_noise_density;
    c.imu.accelerometer_random_walk = o.imu_densities->accelerometer_random_walk;
  }
  return c;
}

std::unique_ptr<Motion> make_motion(const GeneratorOptions& o, const Preset& p) {
  if (o.path.empty())
    return std::make_unique<Trajectory>(o.seed, p, o.rest_s < 0 ? Trajectory::kRestEnd : o.rest_s);
  return std::make_unique<SplineTrajectory>(
      o.path, o.path_source.empty() ? "trajectory" : o.path_source, o.spline);
}

}  // namespace

Generator::Generator(const GeneratorOptions& options)
    : options_(options),
      preset_(preset_by_name(options.preset)),
      calibration_(synthetic_calibration(options, preset_)),
      motion_(make_motion(options, preset_)),
      duration_(options.path.empty()
                    ? options.duration_s
                    : std::min(options.duration_s,
                               static_cast<const SplineTrajectory&>(*motion_).duration())),
      start_ns_(options.path.empty() ? options.start_ns
                                     : static_cast<const SplineTrajectory&>(*motion_).start_ns()),
      scene_(std::make_unique<Scene>(Scene::generate(
          options.seed, preset_,
          options.path.empty()
              ? SceneBounds{}
              : SceneBounds::around(static_cast<const SplineTrajectory&>(*motion_).lo(),
                                    static_cast<const SplineTrajectory&>(*motion_).hi())))),
      exposure_(options.seed, preset_, std::max(0.0, duration_)) {
  if (!(options.duration_s > 0)) throw std::invalid_argument("duration must be positive");
  if (!(preset_.distortion_scale >= 0))
    throw std::invalid_argument("distortion_scale must be >= 0");
  if (!(preset_.illumination > 0)) throw std::invalid_argument("illumination must be > 0");
  for (int c = 0; c < 2; ++c) {
    const CameraCalibration& cam = calibration_.cameras[static_cast<std::size_t>(c)];
    renderers_[static_cast<std::size_t>(c)] =
        std::make_unique<Renderer>(*scene_, PinholeRadTan::from(cam), preset_.vignetting);
    patterns_[static_cast<std::size_t>(c)] =
        FixedPattern::generate(options.seed, c, cam.width, cam.height, preset_.fixed_pattern_gain,
                               preset_.fixed_pattern_offset);
  }
  imu_options_ = synth::imu_options(options.seed, preset_);
  imu_options_.vibration_accel = options.vibration_accel;
  imu_options_.vibration_gyro = options.vibration_gyro;
}

Eigen::Isometry3d Generator::T_w_c(int cam, double t) const {
  const BodyState s = motion_->at(t);
  Eigen::Isometry3d T_w_b = Eigen::Isometry3d::Identity();
  T_w_b.linear() = s.R_w_b;
  T_w_b.translation() = s.p_w_b;
  return T_w_b * iso(calibration_.cameras[static_cast<std::size_t>(cam)].T_B_S);
}

RenderSettings Generator::settings(int cam, double t, std::uint64_t frame_index) const {
  RenderSettings r;
  const double slow = 1.0 + preset_.light_change * std::sin(2 * M_PI * t / 17.0 + 0.7);
  const double flick = 1.0 + preset_.flicker * std::sin(2 * M_PI * 4.3 * t);
  const double exposure = exposure_.factor(t);
  r.gain =
      preset_.illumination * slow * flick * exposure * (cam == 1 ? preset_.stereo_gain_ratio : 1.0);
  r.exposure_s = preset_.exposure_s * exposure;
  r.noise_sigma = preset_.noise_sigma;
  r.shot_noise = preset_.shot_noise;
  r.noise_seed = hash_combine(options_.seed, 2 * frame_index + static_cast<std::uint64_t>(cam));
  r.fixed_pattern = &patterns_[static_cast<std::size_t>(cam)];
  return r;
}

std::pair<cv::Mat, cv::Mat> Generator::render_stereo(double t, std::uint64_t frame_index) {
  const BodyState s = motion_->at(t);
  cv::Mat img[2];
  for (int c = 0; c < 2; ++c) {
    const Eigen::Isometry3d T_b_c = iso(calibration_.cameras[static_cast<std::size_t>(c)].T_B_S);
    const Eigen::Isometry3d T = T_w_c(c, t);
    CameraVelocity vel;
    vel.omega_c = T_b_c.linear().transpose() * s.omega_b;
    vel.v_c = T.linear().transpose() * (s.v_w_b + s.R_w_b * s.omega_b.cross(T_b_c.translation()));
    img[c] = renderers_[static_cast<std::size_t>(c)]->render(T, vel, settings(c, t, frame_index));
  }
  return {img[0], img[1]};
}

std::size_t Generator::frame_count() const {
  const double rate = calibration_.cameras[0].rate_hz;
  // Frames at k / rate for k / rate < duration (a path's last pose ends it inclusive).
  const double n = duration_ * rate;
  return options_.path.empty() ? static_cast<std::size_t>(std::ceil(n - 1e-9))
                               : static_cast<std::size_t>(std::floor(n + 1e-9)) + 1;
}

GeneratorStats Generator::write(const std::filesystem::path& out) {
  GeneratorStats st;
  dataset::SequenceWriter writer(out, calibration_, options_.png_compression);
  const InertialStreams inertial = synthesize_inertial(*motion_, calibration_.imu, start_ns_,
                                                       duration_, options_.seed, imu_options_);
  for (const ImuSample& m : inertial.imu) writer.add_imu(m);
  for (const dataset::GroundTruthState& g : inertial.ground_truth) writer.add_ground_truth(g);
  st.imu_samples = inertial.imu.size();
  st.ground_truth = inertial.ground_truth.size();

  const std::int64_t frame_ns = std::llround(1e9 / calibration_.cameras[0].rate_hz);
  const std::size_t n = frame_count();
  for (std::size_t k = 0; k < n; ++k) {
    if (options_.stop && options_.stop()) {
      st.stopped = true;
      return st;
    }
    const std::int64_t rel_ns = static_cast<std::int64_t>(k) * frame_ns;
    auto t0 = std::chrono::steady_clock::now();
    double c0 = cpu_seconds();
    auto [left, right] = render_stereo(static_cast<double>(rel_ns) * 1e-9, k);
    st.render_s += seconds_since(t0);
    st.render_cpu_s += cpu_seconds() - c0;
    t0 = std::chrono::steady_clock::now();
    c0 = cpu_seconds();
    writer.add_frame(start_ns_ + rel_ns, left, right);
    st.write_s += seconds_since(t0);
    st.write_cpu_s += cpu_seconds() - c0;
    ++st.frames;
  }
  writer.close();
  return st;
}

}  // namespace navion::synth
