#include "navion/sweep/results.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "navion/common/atomic_file.h"

namespace navion::sweep {

namespace fs = std::filesystem;

namespace {

double number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

}  // namespace

RunRow read_row(const RunSpec& r, const Grid& grid, const std::vector<DatasetSpec>& datasets) {
  RunRow row;
  row.sequence = datasets[r.dataset].name;
  const Point& p = grid.points[r.point];
  row.point = p.id();
  for (const std::string& k : grid.keys) {
    const std::string* v = p.find(k);
    row.values.push_back(v ? *v : "");
  }
  row.run_dir = r.run_dir().string();
  row.status = run_status(r);
  if (row.status == "pending") return row;
  {
    std::ifstream in(r.run_dir() / "run.json");
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      row.error = j.value("error", std::string());
    } catch (const std::exception& e) {
      row.error = std::string("run.json: ") + e.what();
    }
  }
  if (row.status != "complete") return row;
  std::ifstream in(r.run_dir() / "metrics.json");
  try {
    const nlohmann::json m = nlohmann::json::parse(in);
    row.normalized_error_pct = number(m, "normalized_error_pct");
    row.ate_rmse_m = number(m, "ate_rmse_m");
    row.rpe_trans_mean_pct = number(m, "rpe_trans_mean_pct");
    row.rpe_rot_mean_deg = number(m, "rpe_rot_mean_deg");
    row.keyframes = number(m, "keyframes");
    row.frames = number(m, "frames");
    if (m.contains("cycle_model")) {
      row.cycles_per_frame = number(m["cycle_model"], "per_frame");
      row.cycles_per_keyframe = number(m["cycle_model"], "per_keyframe");
    }
  } catch (const std::exception& e) {
    row.status = "failed";
    row.error = (r.run_dir() / "metrics.json").string() + ": " + e.what();
  }
  return row;
}

nlohmann::json row_json(const RunRow& row, const Grid& grid) {
  nlohmann::json j;
  j["sequence"] = row.sequence;
  j["point"] = row.point;
  for (std::size_t i = 0; i < grid.keys.size(); ++i)
    j["parameters"][grid.keys[i]] =
        row.values[i].empty() ? nlohmann::json(nullptr) : nlohmann::json(row.values[i]);
  j["status"] = row.status;
  if (!row.error.empty()) j["error"] = row.error;
  j["normalized_error_pct"] = json_number(row.normalized_error_pct);
  j["ate_rmse_m"] = json_number(row.ate_rmse_m);
  j["rpe_trans_mean_pct"] = json_number(row.rpe_trans_mean_pct);
  j["rpe_rot_mean_deg"] = json_number(row.rpe_rot_mean_deg);
  j["keyframes"] = json_number(row.keyframes);
  j["frames"] = json_number(row.frames);
  j["cycles_per_frame"] = json_number(row.cycles_per_frame);
  j["cycles_per_keyframe"] = json_number(row.cycles_per_keyframe);
  j["run_dir"] = row.run_dir;
  return j;
}

void write_results(const fs::path& out, const Grid& grid, const std::vector<RunRow>& rows) {
  std::ostringstream csv;
  csv << "sequence,point";
  for (const std::string& k : grid.keys) csv << ',' << csv_field(k);
  csv << ",status,normalized_error_pct,ate_rmse_m,rpe_trans_mean_pct,rpe_rot_mean_deg,keyframes,"
         "frames,cycles_per_frame,cycles_per_keyframe,error\n";
  nlohmann::json j;
  j["grid"] = grid.file;
  j["keys"] = grid.keys;
  j["runs"] = nlohmann::json::array();
  for (const RunRow& r : rows) {
    csv << csv_field(r.sequence) << ',' << r.point;
    for (const std::string& v : r.values) csv << ',' << csv_field(v);
    csv << ',' << r.status << ',' << csv_number(r.normalized_error_pct) << ','
        << csv_number(r.ate_rmse_m) << ',' << csv_number(r.rpe_trans_mean_pct) << ','
        << csv_number(r.rpe_rot_mean_deg) << ',' << csv_number(r.keyframes) << ','
        << csv_number(r.frames) << ',' << csv_number(r.cycles_per_frame) << ','
        << csv_number(r.cycles_per_keyframe) << ',' << csv_field(r.error) << '\n';
    j["runs"].push_back(row_json(r, grid));
  }
  write_file_atomic(out / "results.csv", csv.str());
  write_file_atomic(out / "results.json", j.dump(2) + "\n");
}

}  // namespace navion::sweep
