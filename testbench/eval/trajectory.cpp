#include "navion/eval/trajectory.h"

#include "navion/common/atomic_file.h"

#include <fstream>
#include <sstream>

#include "navion/dataset/csv.h"

namespace navion::eval {
namespace {

using dataset::DatasetError;

Eigen::Quaterniond unit_quaternion(double w, double x, double y, double z, const std::string& file,
                                   std::size_t line) {
  Eigen::Quaterniond q(w, x, y, z);
  const double n = q.norm();
  if (std::abs(n - 1.0) > 1e-3) {
    throw DatasetError(file, line,
                       "quaternion is not unit (norm " + dataset::format_double(n) + ")");
  }
  return q.normalized();
}

void check_order(const Trajectory& t, const std::string& file, std::size_t line) {
  if (t.size() < 2) return;
  const std::int64_t a = t[t.size() - 2].t_ns, b = t.back().t_ns;
  if (b == a) throw DatasetError(file, line, "duplicated timestamp " + format_seconds(b));
  if (b < a) throw DatasetError(file, line, "non-monotonic timestamp " + format_seconds(b));
}

}  // namespace

std::int64_t parse_seconds_ns(const std::string& text, const std::string& file, std::size_t line) {
  if (text.find_first_of("eE") != std::string::npos) {
    const double s = dataset::parse_double_field(text, file, line, "timestamp");
    if (s < 0 || s > 9.2e9)
      throw DatasetError(file, line, "timestamp out of range: '" + text + "'");
    return std::llround(s * 1e9);
  }
  const std::size_t dot = text.find('.');
  const std::string whole = text.substr(0, dot);
  std::string frac = dot == std::string::npos ? "" : text.substr(dot + 1);
  if (whole.empty() && frac.empty()) throw DatasetError(file, line, "field 'timestamp' is empty");
  for (char c : whole + frac)
    if (c < '0' || c > '9')
      throw DatasetError(file, line, "field 'timestamp' is not a time in seconds: '" + text + "'");
  // Whole seconds up to 9223372035 keep the nanosecond count inside int64.
  if (whole.size() > 10 || (!whole.empty() && std::stoll(whole) > 9223372035LL)) {
    throw DatasetError(file, line, "timestamp out of range: '" + text + "'");
  }
  std::int64_t ns = whole.empty() ? 0 : std::stoll(whole) * 1000000000LL;
  // Nanoseconds from the first nine fraction digits, rounded by the tenth.
  std::string digits = frac.substr(0, std::min<std::size_t>(9, frac.size()));
  digits.resize(9, '0');
  ns += std::stoll(digits);
  if (frac.size() > 9 && frac[9] >= '5') ++ns;
  return ns;
}

Trajectory parse_tum(const std::string& content, const std::string& file) {
  Trajectory out;
  std::istringstream in(content);
  std::string line;
  std::size_t no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ls(line);
    std::vector<std::string> f;
    for (std::string w; ls >> w;) f.push_back(w);
    if (f.size() != 8) {
      throw DatasetError(file, no,
                         "malformed TUM row: expected 8 fields (t x y z qx qy qz qw), found " +
                             std::to_string(f.size()));
    }
    Pose p;
    p.t_ns = parse_seconds_ns(f[0], file, no);
    static const char* kNames[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = dataset::parse_double_field(f[i + 1], file, no, kNames[i]);
    p.p = Eigen::Vector3d(v[0], v[1], v[2]);
    p.q = unit_quaternion(v[6], v[3], v[4], v[5], file, no);
    out.push_back(p);
    check_order(out, file, no);
  }
  return out;
}

Trajectory parse_euroc_csv(const std::string& content, const std::string& file) {
  Trajectory out;
  for (const dataset::CsvRow& row : dataset::parse_csv(content, file)) {
    if (row.fields.size() < 8) {
      throw DatasetError(file, row.line,
                         "malformed row: expected at least 8 fields (t, p xyz, q wxyz), found " +
                             std::to_string(row.fields.size()));
    }
    Pose p;
    const std::string& t = row.fields[0];
    p.t_ns = t.find('.') != std::string::npos
                 ? parse_seconds_ns(t, file, row.line)
                 : dataset::parse_int64_field(t, file, row.line, "timestamp");
    static const char* kNames[] = {"p_x", "p_y", "p_z", "q_w", "q_x", "q_y", "q_z"};
    double v[7];
    for (int i = 0; i < 7; ++i)
      v[i] = dataset::parse_double_field(row.fields[1 + i], file, row.line, kNames[i]);
    p.p = Eigen::Vector3d(v[0], v[1], v[2]);
    p.q = unit_quaternion(v[3], v[4], v[5], v[6], file, row.line);
    out.push_back(p);
    check_order(out, file, row.line);
  }
  return out;
}

Trajectory read_trajectory(const std::filesystem::path& file) {
  const std::string content = dataset::read_text_file(file.string());
  std::istringstream in(content);
  for (std::string line; std::getline(in, line);) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    Trajectory t = line.find(',') != std::string::npos ? parse_euroc_csv(content, file.string())
                                                       : parse_tum(content, file.string());
    return t;
  }
  throw DatasetError(file.string(), 0, "no poses in file");
}

void write_tum(const std::filesystem::path& file, const Trajectory& traj) {
  std::ostringstream out;
  out << "# t x y z qx qy qz qw\n";
  for (const Pose& p : traj) {
    out << format_seconds(p.t_ns);
    for (double v : {p.p.x(), p.p.y(), p.p.z(), p.q.x(), p.q.y(), p.q.z(), p.q.w()}) {
      out << ' ' << dataset::format_double(v);
    }
    out << '\n';
  }
  write_file_atomic(file, out.str());
}

Trajectory from_ground_truth(const std::vector<dataset::GroundTruthState>& gt) {
  Trajectory t;
  t.reserve(gt.size());
  for (const dataset::GroundTruthState& s : gt)
    t.push_back({s.timestamp_ns, s.p_w_b, s.q_w_b.normalized()});
  return t;
}

double path_length(const Trajectory& traj) {
  double len = 0;
  for (std::size_t i = 1; i < traj.size(); ++i) len += (traj[i].p - traj[i - 1].p).norm();
  return len;
}

}  // namespace navion::eval
