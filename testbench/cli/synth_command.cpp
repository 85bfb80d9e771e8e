// navion synth: writes a synthetic stereo-inertial sequence in EuRoC ASL format,
// along the preset's flight or along a given trajectory (--trajectory).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "command.h"
#include "navion/dataset/csv.h"
#include "navion/dataset/sensor_yaml.h"
#include "navion/eval/trajectory.h"
#include "navion/synth/generator.h"

namespace {

namespace fs = std::filesystem;

struct SynthArgs {
  navion::synth::GeneratorOptions gen;
  std::string out, trajectory, imu_yaml;
  bool duration_given = false;
};

// The sequence is written into a sibling folder and renamed onto `out` once
// complete, so `out` holds either the whole new sequence or what it held before.
// An existing `out` is replaced only if it is empty or a sequence folder (mav0/).
void check_replaceable(const fs::path& out) {
  if (!fs::exists(out)) return;
  if (!fs::is_directory(out))
    throw std::runtime_error(out.string() + " exists and is not a folder");
  if (!fs::is_empty(out) && !fs::exists(out / "mav0"))
    throw std::runtime_error(out.string() +
                             " exists and is not a sequence folder (no mav0/); not replaced");
}

void replace_folder(const fs::path& tmp, const fs::path& out) {
  const fs::path old = out.string() + ".old-" + std::to_string(::getpid());
  const bool had = fs::exists(out);
  if (had) fs::rename(out, old);
  fs::rename(tmp, out);
  if (had) fs::remove_all(old);
}

int run_synth(SynthArgs& a) {
  if (!a.trajectory.empty() && a.gen.rest_s >= 0)
    throw std::runtime_error("--rest applies to the preset's flight, not to --trajectory");
  if (!a.trajectory.empty()) {
    a.gen.path = navion::eval::read_trajectory(a.trajectory);
    a.gen.path_source = a.trajectory;
    if (!a.duration_given) a.gen.duration_s = std::numeric_limits<double>::max();
  }
  if (!a.imu_yaml.empty())
    a.gen.imu_densities =
        navion::dataset::parse_imu_yaml(navion::dataset::read_text_file(a.imu_yaml), a.imu_yaml);
  const fs::path out = fs::path(a.out).lexically_normal();
  check_replaceable(out);
  navion::synth::Generator gen(a.gen);
  std::cout << "navion synth: preset " << a.gen.preset << ", " << gen.duration() << " s, seed "
            << a.gen.seed;
  if (a.gen.rest_s >= 0) std::cout << ", " << a.gen.rest_s << " s at rest";
  if (a.gen.vibration_accel > 0 || a.gen.vibration_gyro > 0)
    std::cout << ", vibration " << a.gen.vibration_accel << " m/s^2 " << a.gen.vibration_gyro
              << " rad/s RMS";
  if (!a.trajectory.empty()) std::cout << ", along " << a.trajectory;
  std::cout << " -> " << out.string() << "\n";
  if (!a.trajectory.empty()) {
    const navion::synth::SceneBounds b = navion::synth::SceneBounds{};
    const auto& room = gen.scene().room;
    std::cout << "  room [" << room.lo.x() << ", " << room.hi.x() << "] x [" << room.lo.y() << ", "
              << room.hi.y() << "] x [" << room.lo.z() << ", " << room.hi.z()
              << "] m around the path"
              << (room.lo == b.room_lo && room.hi == b.room_hi ? " (the standard room)" : "")
              << "\n";
  }
  const fs::path tmp = out.string() + ".partial-" + std::to_string(::getpid());
  fs::remove_all(tmp);
  navion::synth::GeneratorStats st;
  try {
    st = gen.write(tmp);
    replace_folder(tmp, out);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  std::cout << "  stereo frames " << st.frames << ", IMU samples " << st.imu_samples
            << ", ground truth " << st.ground_truth << "\n"
            << "  rendering " << st.frames / st.render_cpu_s
            << " stereo frames/s of processor time (" << st.frames / st.render_s
            << " wall), with PNG writing " << st.frames / (st.render_cpu_s + st.write_cpu_s) << " ("
            << st.frames / (st.render_s + st.write_s) << " wall)\n";
  return 0;
}

navion::cli::Action setup(CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  app.add_option("--preset", a->gen.preset, "Motion, texture, lighting, blur and noise level")
      ->check(CLI::IsMember(navion::synth::preset_names()))
      ->capture_default_str();
  app.add_option("--duration", a->gen.duration_s,
                 "Sequence length [s] (with --trajectory: at most the poses' span, the default)")
      ->check(navion::cli::number_in(0.05, 86400.0, "s"))
      ->capture_default_str()
      ->each([a](const std::string&) { a->duration_given = true; });
  app.add_option("--seed", a->gen.seed, "Seed of scene, trajectory and noise")
      ->check(navion::cli::unsigned_integer(std::numeric_limits<decltype(a->gen.seed)>::max()))
      ->capture_default_str();
  app.add_option("--rest", a->gen.rest_s,
                 "Time at rest on the ground before the take-off [s] (default: the preset's "
                 "0.5 s; not with --trajectory)")
      ->check(navion::cli::number_in(0.0, 3600.0, "s"));
  app.add_option("--vibration-accel", a->gen.vibration_accel,
                 "IMU vibration, accelerometer RMS per axis [m/s^2] (25-90 Hz tones)")
      ->check(navion::cli::number_in(0.0, 100.0, "m/s^2"))
      ->capture_default_str();
  app.add_option("--vibration-gyro", a->gen.vibration_gyro,
                 "IMU vibration, gyroscope RMS per axis [rad/s] (25-90 Hz tones)")
      ->check(navion::cli::number_in(0.0, 10.0, "rad/s"))
      ->capture_default_str();
  app.add_option("--png-compression", a->gen.png_compression, "zlib level of the PNGs (0-9)")
      ->check(CLI::Range(0, 9))
      ->capture_default_str();
  app.add_option("--trajectory", a->trajectory,
                 "Fly along this ground truth (TUM or EuRoC CSV) instead of the preset's flight");
  app.add_option("--smoothing", a->gen.spline.smoothing_s,
                 "With --trajectory: Gaussian smoothing of the poses [s], 0 = interpolate")
      ->check(navion::cli::number_in(0.0, 10.0, "s"))
      ->capture_default_str();
  app.add_option("--knot", a->gen.spline.knot_s, "With --trajectory: spline knot spacing [s]")
      ->check(navion::cli::number_in(0.005, 10.0, "s"))
      ->capture_default_str();
  app.add_option("--imu-yaml", a->imu_yaml,
                 "Take the IMU noise densities and random walks from this imu0/sensor.yaml");
  app.add_option("--out", a->out, "Output folder (mav0/ is written inside)")->required();
  return [a] { return run_synth(*a); };
}

}  // namespace

NAVION_REGISTER_COMMAND(synth, "synth",
                        "Generate a synthetic stereo-inertial sequence (EuRoC ASL format)", setup);
