// The probe cases by family. Expected outcomes: a refused input exits 1 with
// "navion <command>: error: <file>:<line>: ..." naming the key; usage errors
// exit 105 (CLI11 validation) or 2 (unknown subcommand); accepted input
// exits 0 and what it says it wrote is there and valid.

#include <nlohmann/json.hpp>

#include "navion/test/config_text.h"
#include "navion/golden/vio/config_reference.h"
#include "probe.h"
#include "probe_files.h"

namespace navion::probe {
namespace {

namespace fs = std::filesystem;

using test::beyond;
using test::number_text;
using test::yaml_of;

// A `navion config --config <file>` case on `text`.
Case config_case(const fs::path& dir, const std::string& name, const std::string& text,
                 int exit_code, const std::string& expect) {
  static int n = 0;
  const fs::path f = dir / ("config_" + std::to_string(n++) + ".yaml");
  write_text(f, text);
  Case c{"config", name, {"config", "--config", f.string()}, exit_code, expect};
  if (exit_code == 0) c.max_output = 20000;  // every key is printed
  return c;
}

// After `navion eval --out`: the three files are there, metrics.json parses,
// no temporary file is left.
std::function<std::string()> eval_outputs(
    const fs::path& out, std::function<std::string(const nlohmann::json&)> more = {}) {
  return [out, more]() -> std::string {
    for (const char* f : {"metrics.json", "aligned_est.tum", "plot.png"})
      if (!fs::exists(out / f)) return std::string("said wrote, but ") + f + " is missing";
    for (const auto& e : fs::directory_iterator(out))
      if (e.path().filename().string().front() == '.') return "temporary file left";
    const auto j = nlohmann::json::parse(read_text(out / "metrics.json"), nullptr, false);
    if (j.is_discarded()) return "metrics.json is not valid JSON";
    return more ? more(j) : "";
  };
}

}  // namespace

std::vector<Case> config_key_cases(const fs::path& dir) {
  std::vector<Case> cases;
  int index = 0;
  for (const golden::FieldInfo& f : golden::vio::config_fields()) {
    const std::string at = ":2: field '" + f.key + "'";
    if (!f.has_range) {
      if (f.type == "bool")
        cases.push_back(config_case(dir, f.key + " = maybe", yaml_of(f.key, "maybe"), 1,
                                    at + ": expected true or false"));
      else
        cases.push_back(config_case(dir, f.key + " = [list]", yaml_of(f.key, "[a, b]"), 1,
                                    at + ": expected a scalar"));
      continue;
    }
    // One bound per key, alternating (config_reference_test checks both bounds
    // of every key in process; here the whole program runs).
    const bool integer = f.type == "integer";
    const bool above = (index++ % 2) == 0;
    const double bound = above ? f.range.max : f.range.min;
    cases.push_back(config_case(
        dir, f.key + (above ? " above max" : " below min"),
        yaml_of(f.key, number_text(beyond(bound, above ? +1 : -1, integer), integer)), 1, at));
  }
  return cases;
}

std::vector<Case> config_file_cases(const fs::path& dir) {
  std::vector<Case> cases;
  const std::string big(1 << 20, '9');
  const struct {
    const char* name;
    std::string text;
    int exit_code;
    const char* expect;
  } fixed[] = {
      {"grid 65536 x 65536", "fd:\n  grid_cols: 65536\n  grid_rows: 65536\n", 1, "fd.grid_cols"},
      {"grid 46341 x 46341", "fd:\n  grid_cols: 46341\n  grid_rows: 46341\n", 1, "fd.grid_cols"},
      {"max_features 2^31-1", "keyframe:\n  max_features: 2147483647\n", 1,
       "'2147483647' is out of range [1, 100000]"},
      {"grid 64 x 64, candidates 100",
       "fd:\n  grid_cols: 64\n  grid_rows: 64\n  max_candidates: 100\n", 1,
       "must be at least one per grid cell"},
      {"duplicate key", "be:\n  horizon: 3\n  horizon: 4\n", 1, ":3: duplicate key 'be.horizon'"},
      {"duplicate section", "be: {}\nft: {}\nbe: {}\n", 1, "duplicate key 'be'"},
      {"unknown key", "ft:\n  windw: 15\n", 1, "unknown field 'ft.windw'"},
      {"unknown section", "tracker:\n  levels: 3\n", 1, "unknown field 'tracker'"},
      {"section not a map", "ft: 3\n", 1, "'ft' must be a map"},
      {"root a list", "- 1\n- 2\n", 1, "expected a map of sections"},
      {"root a scalar", "hello\n", 1, "expected a map of sections"},
      {"empty file", "", 0, ""},
      {"comments only", "# nothing\n", 0, ""},
      {"CRLF", "ft:\r\n  levels: 2\r\n", 0, "ft.levels: 2"},
      {"OpenCV header", "%YAML:1.0\nft:\n  levels: 2\n", 0, "ft.levels: 2"},
      {"YAML syntax error", "ft: [1, 2\n", 1, "YAML syntax error"},
      {"1 MiB value", "ft:\n  levels: " + big + "\n", 1, "(1048576 characters)"},
      {"1 MiB key", "ft:\n  " + big + ": 1\n", 1, "YAML syntax error"},
      {"ft.levels 1e300", "ft:\n  levels: 1e300\n", 1, "expected an integer"},
      {"keyframe.interval 1e300", "keyframe:\n  interval: 1e300\n", 1,
       "field 'keyframe.interval': '1e300' is out of range"},
      {"vio.rest_window 1e300", "vio:\n  rest_window: 1e300\n", 1, "field 'vio.rest_window'"},
      {"ur.focal 1e-300", "ur:\n  focal: -1e-300\n", 1, "field 'ur.focal'"},
      {"ft.epsilon .nan", "ft:\n  epsilon: .nan\n", 1, "expected a number"},
      {"sm.max_depth .inf", "sm:\n  max_depth: .inf\n", 1, "expected a number"},
      {"be.horizon 20 digits", "be:\n  horizon: 99999999999999999999\n", 1, "expected an integer"},
      {"gv.seed -1", "gv:\n  seed: -1\n", 1, "integer out of range"},
      {"gv.seed 2^32", "gv:\n  seed: 4294967296\n", 1, "integer out of range"},
      {"ft.max_iterations 2e9", "ft:\n  max_iterations: 2000000000\n", 1, "ft.max_iterations"},
      {"1 MiB string value", "vio:\n  init: " + big + "\n", 1, "must be auto, rest or motion"},
      {"1 MiB stage value", "stages:\n  ft: " + big + "\n", 1, "(1048576 characters)"},
      {"deep flow nesting", std::string(100000, '[') + std::string(100000, ']') + "\n", 1,
       "nesting deeper than"},
      {"deep block nesting",
       [] {
         std::string s;
         for (int i = 0; i < 1000; ++i) s += std::string(static_cast<std::size_t>(i), ' ') + "a:\n";
         return s;
       }(),
       1, "indented deeper than"},
      {"alias of a section", "ft: &a\n  levels: 2\nfd: *a\n", 1, "unknown field 'fd.levels'"},
      {"binary garbage",
       std::string("\x00\xff\xfe\x01"
                   "ft:\x00",
                   9),
       1, ""},
      {"stage verilog", "stages:\n  ft: verilog\n", 1, "must be golden, csim, rtl or oracle"},
      {"init sideways", "vio:\n  init: sideways\n", 1, "must be auto, rest or motion"},
      {"even window", "ft:\n  window: 14\n", 1, "must be odd"},
      {"max_depth below min_depth", "sm:\n  min_depth: 5\n  max_depth: 1\n", 1,
       "must exceed min_depth"},
      {"hex integer", "ft:\n  levels: 0x3\n", 1, "expected an integer"},
      {"integer with spaces", "ft:\n  levels: 3 4\n", 1, "expected an integer"},
  };
  for (const auto& f : fixed)
    cases.push_back(config_case(dir, f.name, f.text, f.exit_code, f.expect));
  cases.push_back(
      {"config", "config is a folder", {"config", "--config", dir.string()}, 105, "--config"});
  cases.push_back({"config",
                   "config missing",
                   {"config", "--config", (dir / "none.yaml").string()},
                   105,
                   "--config"});
  return cases;
}

std::vector<Case> eval_cases(const fs::path& dir) {
  std::vector<Case> cases;
  const auto curve = [](int i) -> std::array<double, 3> {
    return {2 * std::sin(0.015 * i), 1.5 * std::cos(0.01 * i), 1.0};
  };
  int n = 0;
  const auto add = [&](const std::string& name, const std::string& est, const std::string& gt,
                       int exit_code, const std::string& expect,
                       std::function<std::string(const nlohmann::json&)> more = {},
                       std::vector<std::string> extra = {}) {
    const fs::path e = dir / ("est_" + std::to_string(n) + ".tum");
    const fs::path g = dir / ("gt_" + std::to_string(n) + ".tum");
    const fs::path out = dir / ("eval_" + std::to_string(n++));
    write_text(e, est);
    write_text(g, gt);
    Case c{"eval",
           name,
           {"eval", "--est", e.string(), "--gt", g.string(), "--out", out.string()},
           exit_code,
           expect};
    for (auto& x : extra) c.args.push_back(x);
    if (exit_code == 0)
      c.check = eval_outputs(out, std::move(more));
    else
      c.check = [out]() -> std::string {
        return fs::exists(out / "metrics.json") ? "a refused evaluation wrote metrics.json" : "";
      };
    cases.push_back(std::move(c));
  };
  const std::string good = tum(60, curve);
  add("identical", good, good, 0, "ATE RMSE 0 m");
  add("stationary ground truth", good,
      tum(60,
          [](int) {
            return std::array<double, 3>{1, 2, 3};
          }),
      0, "stationary_ground_truth", [](const nlohmann::json& j) -> std::string {
        if (!j.at("normalized_error_pct").is_null()) return "normalized error is not null";
        if (j.at("warnings").empty()) return "metrics.json has no warning";
        return "";
      });
  add("one ground-truth pose", good, tum(1, curve), 1, "too_few_ground_truth_poses");
  add("two ground-truth rows 3 s apart", good, tum(2, curve, 1403636579.0, 3.0), 1, "no_overlap");
  add("no overlap", tum(60, curve, 1403636700.0), good, 1, "no_overlap: only 0 of 60");
  add("0.75 s of ground truth", tum(400, curve), tum(15, curve, 1403636579.0 + 5), 0,
      "short_overlap", [](const nlohmann::json& j) -> std::string {
        return j.at("warnings").dump().find("short_overlap") == std::string::npos
                   ? "metrics.json lacks short_overlap"
                   : "";
      });
  add("estimate x 1e300",
      tum(60,
          [&](int i) {
            auto p = curve(i);
            return std::array<double, 3>{p[0] * 1e300, p[1] * 1e300, 1e300};
          }),
      good, 1, "estimate_diverged", {}, {"--align", "none"});
  const auto far = [&](int i) {
    auto p = curve(i);
    return std::array<double, 3>{p[0] + 1e16, p[1], p[2]};
  };
  add("coordinates near 1e16", tum(60, far), tum(60, far), 0, "matched 60 of 60");
  add("coordinates near 1e15",
      tum(60,
          [&](int i) {
            auto p = curve(i);
            return std::array<double, 3>{p[0] + 1e15, p[1] - 1e15, p[2]};
          }),
      good, 0, "matched 60");
  add("NaN position", good + "1403636590.0 nan 0 0 0 0 0 1\n", good, 1, "not finite");
  add("inf position", good, "1403636578.0 inf 0 0 0 0 0 1\n" + good, 1, "not finite");
  add("empty estimate", "", good, 1, "no poses");
  add("comments only", "# t x y z\n", good, 1, "no poses");
  add("binary garbage",
      std::string("\x7f"
                  "ELF\x02\x01\x01\x00\x00",
                  9),
      good, 1, "");
  add("duplicated stamp", good + tum(1, curve, 1403636579.0 + 59 * 0.05), good, 1, "timestamp");
  add("decreasing stamps", tum(5, curve, 1403636590.0) + tum(5, curve), good, 1, "timestamp");
  add("too few fields", "1403636579.0 1 2\n", good, 1, "fields");
  add("1 MiB line", std::string(1 << 20, '1') + "\n", good, 1, "", {});
  add("stamp 1e30 s", "1e30 0 0 0 0 0 0 1\n", good, 1, "");
  add("quaternion zero", good + "1403636590.0 0 0 0 0 0 0 0\n", good, 1, "");
  for (const char* v : {"-1", "nan", "inf", "1e10", "abc"}) {
    cases.push_back({"eval",
                     std::string("--max-dt ") + v,
                     {"eval", "--est", (dir / "est_0.tum").string(), "--gt",
                      (dir / "gt_0.tum").string(), "--nearest", "--max-dt", v},
                     105,
                     "--max-dt"});
    cases.push_back({"eval",
                     std::string("--max-gap ") + v,
                     {"eval", "--est", (dir / "est_0.tum").string(), "--gt",
                      (dir / "gt_0.tum").string(), "--max-gap", v},
                     105,
                     "--max-gap"});
  }
  cases.push_back({"eval",
                   "--align bogus",
                   {"eval", "--est", (dir / "est_0.tum").string(), "--gt",
                    (dir / "gt_0.tum").string(), "--align", "bogus"},
                   105,
                   "--align"});
  cases.push_back({"eval",
                   "estimate is a folder",
                   {"eval", "--est", dir.string(), "--gt", (dir / "gt_0.tum").string()},
                   105,
                   "--est"});
  return cases;
}

std::vector<Case> dataset_cases(const fs::path& dir) {
  std::vector<Case> cases;
  int n = 0;
  const auto add = [&](const std::string& name, const std::function<void(SmallSequence&)>& edit,
                       const std::string& expect, int exit_code = 1,
                       const std::function<void(const fs::path&)>& after = {}) {
    SmallSequence s;
    if (edit) edit(s);
    const fs::path d = dir / ("seq_" + std::to_string(n++));
    s.write(d);
    if (after) after(d / "mav0");
    cases.push_back({"dataset", name, {"info", d.string()}, exit_code, expect});
  };
  using S = SmallSequence;
  add("valid", {}, "stereo frames 6", 0);
  add(
      "zero baseline",
      [](S& s) { s.calibration.cameras[1].T_B_S = s.calibration.cameras[0].T_B_S; },
      "stereo baseline 0 m");
  add(
      "focal 1e-300", [](S& s) { s.calibration.cameras[0].intrinsics[0] = 1e-300; },
      "focal length fu");
  add(
      "focal 1e300", [](S& s) { s.calibration.cameras[1].intrinsics[1] = 1e300; },
      "focal length fv");
  add(
      "focal 0.5", [](S& s) { s.calibration.cameras[0].intrinsics[0] = 0.5; }, "focal length fu");
  add(
      "principal point 1e7", [](S& s) { s.calibration.cameras[0].intrinsics[2] = 1e7; },
      "principal point cu");
  add(
      "principal point -1e7", [](S& s) { s.calibration.cameras[1].intrinsics[3] = -1e7; },
      "principal point cv");
  add(
      "camera rate 1e-300", [](S& s) { s.calibration.cameras[0].rate_hz = 1e-300; }, "'rate_hz'");
  add(
      "camera rate 1e300", [](S& s) { s.calibration.cameras[1].rate_hz = 1e300; }, "'rate_hz'");
  add(
      "IMU rate 1e-300", [](S& s) { s.calibration.imu.rate_hz = 1e-300; }, "'rate_hz'");
  add(
      "IMU noise 1e300", [](S& s) { s.calibration.imu.accelerometer_noise_density = 1e300; },
      "'accelerometer_noise_density'");
  add(
      "IMU noise 0", [](S& s) { s.calibration.imu.gyroscope_random_walk = 0; },
      "'gyroscope_random_walk' must be positive");
  add(
      "distortion 1e6", [](S& s) { s.calibration.cameras[0].distortion[1] = 1e6; },
      "'distortion_coefficients[1]'");
  add(
      "translation 1e9 m", [](S& s) { s.calibration.cameras[1].T_B_S(2, 3) = 1e9; }, "translation");
  add(
      "rotation scaled x2", [](S& s) { s.calibration.cameras[0].T_B_S.topLeftCorner<3, 3>() *= 2; },
      "not orthonormal");
  add(
      "a_z 1e300", [](S& s) { s.imu[7].accel.z() = 1e300; }, "beyond the IMU full scale");
  add(
      "gyro 100 rad/s", [](S& s) { s.imu[3].gyro.y() = 100; }, "beyond the IMU full scale");
  add(
      "accel -200 m/s^2", [](S& s) { s.imu[9].accel.x() = -200; }, "beyond the IMU full scale");
  add(
      "IMU NaN", [](S& s) { s.imu[5].gyro.x() = std::nan(""); }, "not finite");
  add(
      "ground truth NaN", [](S& s) { s.ground_truth[2].p_w_b.y() = std::nan(""); }, "not finite");
  const auto edit_file = [](const char* rel, std::function<std::string(std::string)> f) {
    return [rel, f](const fs::path& mav0) { write_text(mav0 / rel, f(read_text(mav0 / rel))); };
  };
  add("sensor.yaml garbage", {}, "cam0/sensor.yaml", 1,
      edit_file("cam0/sensor.yaml", [](std::string) { return std::string("\x01\x02: [\n", 6); }));
  add("sensor.yaml 2 MiB", {}, "larger than 1 MiB", 1,
      edit_file("cam1/sensor.yaml",
                [](std::string s) { return s + "comment2: " + std::string(2 << 20, 'x') + "\n"; }));
  add("sensor.yaml deep nesting", {}, "nesting deeper than", 1,
      edit_file("imu0/sensor.yaml",
                [](std::string s) { return s + "x: " + std::string(10000, '[') + "\n"; }));
  add("resolution 0", {}, "'resolution'", 1, edit_file("cam0/sensor.yaml", [](std::string s) {
        const auto p = s.find("resolution: [");
        return s.substr(0, p) + "resolution: [0, 24]" + s.substr(s.find(']', p) + 1);
      }));
  add("camera model fisheye", {}, "only 'pinhole'", 1,
      edit_file("cam1/sensor.yaml", [](std::string s) {
        const auto p = s.find("camera_model: ");
        return s.substr(0, p) + "camera_model: fisheye" + s.substr(s.find('\n', p));
      }));
  add("IMU row with 6 fields", {}, "expected 7 comma-separated fields", 1,
      edit_file("imu0/data.csv",
                [](std::string s) { return s + "1403636579999999999,1,2,3,4,5\n"; }));
  add("missing cam1", {}, "cam1", 1, [](const fs::path& mav0) { fs::remove_all(mav0 / "cam1"); });
  add("missing imu0/sensor.yaml", {}, "sensor.yaml", 1,
      [](const fs::path& mav0) { fs::remove(mav0 / "imu0" / "sensor.yaml"); });
  // Two ground-truth rows: refused before the VIO runs.
  {
    SmallSequence s;
    s.ground_truth.resize(2);
    const fs::path d = dir / ("seq_" + std::to_string(n++));
    s.write(d);
    cases.push_back({"dataset",
                     "run with 2 ground-truth rows",
                     {"run", "--dataset", d.string(), "--out", (d / "out").string()},
                     1,
                     "too_few_ground_truth_poses"});
  }
  return cases;
}

std::vector<Case> cli_cases(const fs::path& dir) {
  const std::string out = (dir / "cli_out").string();
  const fs::path file = dir / "a_file";
  write_text(file, "x\n");
  const fs::path foreign = dir / "foreign";
  fs::create_directories(foreign);
  write_text(foreign / "notes.txt", "mine\n");
  const fs::path bad = dir / "grid.yaml";
  write_text(bad, "fd:\n  grid_cols: 65536\n  grid_rows: 65536\n");
  std::vector<Case> c = {
      {"cli", "unknown subcommand", {"frobnicate"}, 2, "unknown subcommand 'frobnicate'"},
      {"cli", "unknown subcommand of 100 kB", {std::string(100000, 'z')}, 2, "unknown subcommand"},
      {"cli", "no subcommand", {}, 106, "subcommand"},
      {"cli", "unknown option", {"run", "--frobnicate"}, 109, "--frobnicate"},
      {"cli", "--seed -1", {"run", "--seed", "-1", "--out", out}, 105, "--seed: '-1' is not"},
      {"cli", "--seed 1e23", {"run", "--seed", "1e23", "--out", out}, 105, "--seed: '1e23'"},
      {"cli",
       "--seed 2^64",
       {"run", "--seed", "18446744073709551616", "--out", out},
       105,
       "--seed"},
      {"cli",
       "--duration -1",
       {"run", "--duration", "-1", "--out", out},
       105,
       "--duration: '-1' is outside [0.05, 86400] s"},
      {"cli", "--duration nan", {"run", "--duration", "nan", "--out", out}, 105, "--duration"},
      {"cli", "--duration 1e309", {"run", "--duration", "1e309", "--out", out}, 105, "--duration"},
      {"cli", "synth --duration 0", {"synth", "--duration", "0", "--out", out}, 105, "--duration"},
      {"cli", "--vfe bogus", {"run", "--vfe", "bogus", "--out", out}, 105, "--vfe"},
      {"cli", "--stage ft=bogus", {"run", "--stage", "ft=bogus", "--out", out}, 1, "ft"},
      {"cli",
       "--stage nonsense",
       {"run", "--stage", "nonsense", "--out", out},
       1,
       "STAGE=IMPLEMENTATION"},
      {"cli",
       "--config missing",
       {"run", "--config", (dir / "none.yaml").string(), "--out", out},
       105,
       "--config"},
      {"cli",
       "--config grid overflow",
       {"run", "--config", bad.string(), "--out", out},
       1,
       "fd.grid_cols"},
      {"cli", "--out is a file", {"run", "--out", file.string()}, 1, "not a folder"},
      {"cli", "--out foreign folder", {"run", "--out", foreign.string()}, 1, "holds no run.json"},
      {"cli",
       "--dataset missing",
       {"run", "--dataset", (dir / "nope").string(), "--out", out},
       105,
       "--dataset"},
      {"cli", "info of a file", {"info", file.string()}, 1, "dataset folder does not exist"},
  };
  c.back().check = [out]() -> std::string {
    return fs::exists(out) ? "a refused command created " + out : "";
  };
  return c;
}

}  // namespace navion::probe
