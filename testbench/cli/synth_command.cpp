// navion synth: writes a synthetic stereo-inertial sequence in EuRoC ASL format.
#include <iostream>
#include <limits>
#include <memory>

#include "command.h"
#include "navion/synth/generator.h"

namespace {

navion::cli::Action setup(CLI::App& app) {
  auto opt = std::make_shared<navion::synth::GeneratorOptions>();
  auto out = std::make_shared<std::string>();
  app.add_option("--preset", opt->preset, "Motion, texture, lighting, blur and noise level")
      ->check(CLI::IsMember(navion::synth::preset_names()))
      ->capture_default_str();
  app.add_option("--duration", opt->duration_s, "Sequence length [s]")
      ->check(navion::cli::number_in(0.05, 86400.0, "s"))
      ->capture_default_str();
  app.add_option("--seed", opt->seed, "Seed of scene, trajectory and noise")
      ->check(navion::cli::unsigned_integer(std::numeric_limits<decltype(opt->seed)>::max()))
      ->capture_default_str();
  app.add_option("--png-compression", opt->png_compression, "zlib level of the PNGs (0-9)")
      ->check(CLI::Range(0, 9))
      ->capture_default_str();
  app.add_option("--out", *out, "Output folder (mav0/ is written inside)")->required();
  return [opt, out] {
    navion::synth::Generator gen(*opt);
    std::cout << "navion synth: preset " << opt->preset << ", " << opt->duration_s << " s, seed "
              << opt->seed << " -> " << *out << "\n";
    const navion::synth::GeneratorStats st = gen.write(*out);
    std::cout << "  stereo frames " << st.frames << ", IMU samples " << st.imu_samples
              << ", ground truth " << st.ground_truth << "\n"
              << "  rendering " << st.frames / st.render_cpu_s
              << " stereo frames/s of processor time (" << st.frames / st.render_s
              << " wall), with PNG writing " << st.frames / (st.render_cpu_s + st.write_cpu_s)
              << " (" << st.frames / (st.render_s + st.write_s) << " wall)\n";
    return 0;
  };
}

}  // namespace

NAVION_REGISTER_COMMAND(synth, "synth",
                        "Generate a synthetic stereo-inertial sequence (EuRoC ASL format)", setup);
