// navion info: reads a EuRoC ASL folder and summarises it (optionally decoding every image).
#include <iostream>
#include <memory>

#include "command.h"
#include "navion/dataset/reader.h"

namespace {

navion::cli::Action setup(CLI::App& app) {
  auto folder = std::make_shared<std::string>();
  auto check = std::make_shared<bool>(false);
  app.add_option("folder", *folder, "Sequence folder (holding mav0/) or mav0 itself")->required();
  app.add_flag("--check-images", *check, "Decode every image and check its size");
  return [folder, check] {
    const navion::dataset::Sequence seq = navion::dataset::read_sequence(*folder);
    auto span_s = [](std::int64_t a, std::int64_t b) { return 1e-9 * static_cast<double>(b - a); };
    std::cout << seq.root.string() << "\n"
              << "  stereo frames " << seq.frames.size() << " over "
              << span_s(seq.frames.front().timestamp_ns, seq.frames.back().timestamp_ns) << " s\n"
              << "  IMU samples " << seq.imu.size() << " over "
              << span_s(seq.imu.front().t_ns, seq.imu.back().t_ns) << " s\n"
              << "  ground truth " << seq.ground_truth.size() << " states\n";
    for (int c = 0; c < 2; ++c) {
      const auto& cam = seq.calibration.cameras[static_cast<std::size_t>(c)];
      std::cout << "  cam" << c << " " << cam.width << "x" << cam.height << " @ " << cam.rate_hz
                << " Hz, fu " << cam.intrinsics[0] << "\n";
    }
    if (*check) {
      for (std::size_t i = 0; i < seq.frames.size(); ++i) {
        seq.left(i);
        seq.right(i);
      }
      std::cout << "  all " << 2 * seq.frames.size() << " images decoded\n";
    }
    const auto& k = seq.skipped;
    std::cout << "  skipped " << k.total() << " rows: " << k.unpaired[0] << " cam0 and "
              << k.unpaired[1] << " cam1 without a stereo partner, " << k.missing_images
              << " frames with a missing image, " << k.truncated_rows << " cut last rows, "
              << k.header_rows << " headers without '#'\n";
    for (const auto& w : seq.warnings)
      std::cout << "  warning: " << navion::dataset::to_string(w) << "\n";
    return 0;
  };
}

}  // namespace

NAVION_REGISTER_COMMAND(info, "info", "Read a EuRoC ASL folder and print a summary", setup);
