#include "navion/run/outputs.h"

#include <sstream>

#include "navion/common/atomic_file.h"

#include "navion/eval/trajectory.h"

namespace navion::run {

void write_ply(const std::filesystem::path& file, const std::vector<golden::be::MapPoint>& points) {
  std::ostringstream os;
  os << "ply\nformat ascii 1.0\ncomment navion golden VIO sparse map (world frame, metres)\n"
     << "element vertex " << points.size()
     << "\nproperty float x\nproperty float y\nproperty float z\n"
     << "property int observations\nproperty float reprojection_px\n"
     << "property float depth_m\nproperty float depth_sigma_m\nend_header\n";
  for (const auto& p : points)
    os << static_cast<float>(p.p_w.x()) << ' ' << static_cast<float>(p.p_w.y()) << ' '
       << static_cast<float>(p.p_w.z()) << ' ' << p.observations << ' '
       << static_cast<float>(p.reprojection_rms_px) << ' ' << static_cast<float>(p.depth_m) << ' '
       << static_cast<float>(p.depth_sigma_m) << '\n';
  write_file_atomic(file, os.str());
}

MapFilterStats write_outputs(const std::filesystem::path& dir, const golden::vio::VioResult& result,
                             const MapFilter& filter) {
  std::filesystem::create_directories(dir);
  eval::write_tum(dir / "keyframes.tum", result.keyframes);
  eval::write_tum(dir / "smoothed_keyframes.tum", result.smoothed_keyframes);
  eval::write_tum(dir / "tracking.tum", result.tracking);
  MapFilterStats stats;
  write_ply(dir / "map.ply", filter_map(result.map, filter, stats));
  return stats;
}

}  // namespace navion::run
