#include "navion/dataset/reader.h"

#include <fstream>
#include <utility>
#include <vector>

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

  Lenient lenient{&seq.warnings};
  std::vector<CameraRow> rows[2];
  std::string csv_name[2];
  for (int c = 0; c < 2; ++c) {
    const fs::path f = cam_dir[c] / "data.csv";
    csv_name[c] = f.string();
    rows[c] = parse_camera_csv(require_file(f), csv_name[c], &lenient);
    require_dir(cam_dir[c] / "data");
  }
  if (rows[0].empty()) throw DatasetError(csv_name[0], 0, "no images listed");
  if (rows[1].empty()) throw DatasetError(csv_name[1], 0, "no images listed");
  // Stereo pairs: rows of cam0 and cam1 with the same timestamp (both lists
  // are strictly increasing: a merge). A row whose timestamp the other
  // camera lacks is skipped with a warning (real downloads list a few more
  // rows in one camera); the first ten of each camera are named.
  constexpr std::size_t kNamedUnpaired = 10;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  {
    std::size_t i = 0, j = 0;
    const auto unpaired = [&](int c, const CameraRow& r) {
      if (++seq.skipped.unpaired[c] <= kNamedUnpaired)
        seq.warnings.push_back({csv_name[c], r.line,
                                "stereo timestamp " + std::to_string(r.timestamp_ns) +
                                    " has no partner in " + csv_name[1 - c] + "; row skipped"});
    };
    while (i < rows[0].size() || j < rows[1].size()) {
      if (j == rows[1].size() ||
          (i < rows[0].size() && rows[0][i].timestamp_ns < rows[1][j].timestamp_ns)) {
        unpaired(0, rows[0][i++]);
      } else if (i == rows[0].size() || rows[1][j].timestamp_ns < rows[0][i].timestamp_ns) {
        unpaired(1, rows[1][j++]);
      } else {
        pairs.emplace_back(i++, j++);
      }
    }
    for (int c = 0; c < 2; ++c)
      if (seq.skipped.unpaired[c] > kNamedUnpaired)
        seq.warnings.push_back({csv_name[c], 0,
                                std::to_string(seq.skipped.unpaired[c]) +
                                    " rows without a partner in " + csv_name[1 - c] +
                                    " skipped in all (the first " + std::to_string(kNamedUnpaired) +
                                    " are named above)"});
  }
  if (pairs.empty())
    throw DatasetError(csv_name[1], rows[1].front().line,
                       "no stereo pair: no timestamp of " + csv_name[1] + " is in " + csv_name[0] +
                           " (first " + std::to_string(rows[1].front().timestamp_ns) + " against " +
                           std::to_string(rows[0].front().timestamp_ns) + ")");

  for (const auto& [i0, i1] : pairs) {
    const CameraRow* row[2] = {&rows[0][i0], &rows[1][i1]};
    StereoFrame f;
    f.timestamp_ns = row[0]->timestamp_ns;
    bool missing = false;
    for (int c = 0; c < 2; ++c) {
      const fs::path img = cam_dir[c] / "data" / row[c]->filename;
      f.image_paths[c] = img;
      if (!fs::is_regular_file(img)) {
        seq.warnings.push_back({csv_name[c], row[c]->line,
                                "listed image " + img.string() + " is missing; stereo frame " +
                                    std::to_string(f.timestamp_ns) + " skipped"});
        ++seq.skipped.missing_images;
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
                                 " (listed at " + csv_name[c] + ":" + std::to_string(row[c]->line) +
                                 ")");
        }
      }
    }
    if (!missing) seq.frames.push_back(std::move(f));
  }
  if (seq.frames.empty()) throw DatasetError(csv_name[0], 0, "none of the listed images exists");

  {
    const fs::path f = imu_dir / "data.csv";
    seq.imu = parse_imu_csv(require_file(f), f.string(), &lenient);
    if (seq.imu.empty()) throw DatasetError(f.string(), 0, "no IMU samples");
  }

  const fs::path gt_dir = seq.root / "state_groundtruth_estimate0";
  const fs::path gt_file = gt_dir / "data.csv";
  if (fs::is_regular_file(gt_file)) {
    seq.ground_truth =
        parse_groundtruth_csv(read_text_file(gt_file.string()), gt_file.string(), &lenient);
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
  seq.skipped.truncated_rows = lenient.truncated_rows;
  seq.skipped.header_rows = lenient.header_rows;
  return seq;
}

}  // namespace navion::dataset
