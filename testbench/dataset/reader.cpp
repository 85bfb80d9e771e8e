#include "navion/dataset/reader.h"

#include <fstream>

#include "navion/dataset/csv.h"
#include "navion/dataset/sensor_yaml.h"

namespace navion::dataset {
namespace fs = std::filesystem;
namespace {

fs::path find_mav0(const fs::path& folder) {
  if (!fs::is_directory(folder))
    throw DatasetError(folder.string(), 0, "dataset folder does not exist");
  if (fs::is_directory(folder / "mav0")) return folder / "mav0";
  if (fs::is_directory(folder / "cam0")) return folder;
  throw DatasetError(folder.string(), 0,
                     "no mav0 folder (expected <folder>/mav0/cam0, cam1, imu0)");
}

fs::path require_dir(const fs::path& p) {
  if (!fs::is_directory(p)) throw DatasetError(p.string(), 0, "missing folder");
  return p;
}

std::string require_file(const fs::path& p) {
  if (!fs::is_regular_file(p)) throw DatasetError(p.string(), 0, "missing file");
  return read_text_file(p.string());
}

// Width and height from a PNG's IHDR chunk; nullopt when the file is not a PNG.
std::optional<std::pair<int, int>> png_size(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char h[24];
  if (!in.read(reinterpret_cast<char*>(h), sizeof(h))) return std::nullopt;
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(sig, sig + 8, h) || h[12] != 'I' || h[13] != 'H' || h[14] != 'D' ||
      h[15] != 'R') {
    return std::nullopt;
  }
  auto be32 = [&](int o) {
    return static_cast<int>((std::uint32_t(h[o]) << 24) | (std::uint32_t(h[o + 1]) << 16) |
                            (std::uint32_t(h[o + 2]) << 8) | std::uint32_t(h[o + 3]));
  };
  return std::make_pair(be32(16), be32(20));
}

}  // namespace

Sequence read_sequence(const fs::path& folder, const ReadOptions& options) {
  Sequence seq;
  seq.root = find_mav0(folder);
  const fs::path cam_dir[2] = {require_dir(seq.root / "cam0"), require_dir(seq.root / "cam1")};
  const fs::path imu_dir = require_dir(seq.root / "imu0");

  for (int c = 0; c < 2; ++c) {
    const fs::path y = cam_dir[c] / "sensor.yaml";
    seq.calibration.cameras[c] = parse_camera_yaml(require_file(y), y.string());
  }
  {
    // A stereo rig needs a baseline; without one every stereo match fails
    // and the run silently degrades to IMU only.
    constexpr double kMinBaselineM = 1e-3;
    const auto& cams = seq.calibration.cameras;
    const double baseline =
        (cams[1].T_B_S.topRightCorner<3, 1>() - cams[0].T_B_S.topRightCorner<3, 1>()).norm();
    if (!(baseline >= kMinBaselineM))
      throw DatasetError((cam_dir[1] / "sensor.yaml").string(), 0,
                         "stereo baseline " + format_double(baseline) +
                             " m between cam0 and cam1 is under 1 mm (T_BS translations)");
  }
  {
    const fs::path y = imu_dir / "sensor.yaml";
    seq.calibration.imu = parse_imu_yaml(require_file(y), y.string());
  }

  std::vector<CameraRow> rows[2];
  std::string csv_name[2];
  for (int c = 0; c < 2; ++c) {
    const fs::path f = cam_dir[c] / "data.csv";
    csv_name[c] = f.string();
    rows[c] = parse_camera_csv(require_file(f), csv_name[c]);
    require_dir(cam_dir[c] / "data");
  }
  // Stereo pairs: both lists must carry the same timestamps, row by row.
  const std::size_t n = std::min(rows[0].size(), rows[1].size());
  for (std::size_t i = 0; i < n; ++i) {
    if (rows[0][i].timestamp_ns != rows[1][i].timestamp_ns) {
      throw DatasetError(csv_name[1], rows[1][i].line,
                         "stereo timestamp " + std::to_string(rows[1][i].timestamp_ns) +
                             " does not match " + csv_name[0] + ":" +
                             std::to_string(rows[0][i].line) + " (" +
                             std::to_string(rows[0][i].timestamp_ns) + ")");
    }
  }
  if (rows[0].size() != rows[1].size()) {
    const int longer = rows[0].size() > rows[1].size() ? 0 : 1;
    const CameraRow& extra = rows[longer][n];
    throw DatasetError(csv_name[longer], extra.line,
                       "stereo timestamp " + std::to_string(extra.timestamp_ns) +
                           " has no partner in " + csv_name[1 - longer]);
  }
  if (rows[0].empty()) throw DatasetError(csv_name[0], 0, "no images listed");

  for (std::size_t i = 0; i < n; ++i) {
    StereoFrame f;
    f.timestamp_ns = rows[0][i].timestamp_ns;
    bool missing = false;
    for (int c = 0; c < 2; ++c) {
      const fs::path img = cam_dir[c] / "data" / rows[c][i].filename;
      f.image_paths[c] = img;
      if (!fs::is_regular_file(img)) {
        seq.warnings.push_back({csv_name[c], rows[c][i].line,
                                "listed image " + img.string() + " is missing; stereo frame " +
                                    std::to_string(f.timestamp_ns) + " skipped"});
        missing = true;
        break;
      }
      if (options.check_image_headers) {
        const CameraCalibration& cal = seq.calibration.cameras[c];
        if (auto wh = png_size(img); wh && (wh->first != cal.width || wh->second != cal.height)) {
          throw DatasetError(img.string(), 0,
                             "image is " + std::to_string(wh->first) + "x" +
                                 std::to_string(wh->second) + ", sensor.yaml says " +
                                 std::to_string(cal.width) + "x" + std::to_string(cal.height) +
                                 " (listed at " + csv_name[c] + ":" +
                                 std::to_string(rows[c][i].line) + ")");
        }
      }
    }
    if (!missing) seq.frames.push_back(std::move(f));
  }
  if (seq.frames.empty()) throw DatasetError(csv_name[0], 0, "none of the listed images exists");

  {
    const fs::path f = imu_dir / "data.csv";
    seq.imu = parse_imu_csv(require_file(f), f.string());
    if (seq.imu.empty()) throw DatasetError(f.string(), 0, "no IMU samples");
  }

  const fs::path gt_dir = seq.root / "state_groundtruth_estimate0";
  const fs::path gt_file = gt_dir / "data.csv";
  if (fs::is_regular_file(gt_file)) {
    seq.ground_truth = parse_groundtruth_csv(read_text_file(gt_file.string()), gt_file.string());
    if (!seq.ground_truth.empty() &&
        seq.ground_truth.front().timestamp_ns > seq.frames.front().timestamp_ns) {
      seq.warnings.push_back(
          {gt_file.string(), 0,
           "ground truth starts " +
               format_double(1e-9 * static_cast<double>(seq.ground_truth.front().timestamp_ns -
                                                        seq.frames.front().timestamp_ns)) +
               " s after the first image"});
    }
  } else if (options.require_ground_truth) {
    throw DatasetError(gt_file.string(), 0, "missing file");
  } else {
    seq.warnings.push_back({gt_file.string(), 0, "no ground truth"});
  }
  return seq;
}

}  // namespace navion::dataset
