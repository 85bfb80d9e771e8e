#include "navion/dataset/sensor_yaml.h"

#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "navion/dataset/csv.h"

namespace navion::dataset {
namespace {

constexpr std::size_t kMaxYamlBytes = 1 << 20;
constexpr int kMaxFlowDepth = 64;

// Plausible calibration ranges (sensor.yaml values outside them are errors).
constexpr double kMinRateHz = 0.1, kMaxRateHz = 100000;  // camera and IMU rates
constexpr double kMinFocalPx = 1, kMaxFocalPx = 1e6;
constexpr double kMaxDistortion = 10;     // |k1|, |k2|, |p1|, |p2|
constexpr double kMaxTranslationM = 100;  // sensor frame origin from the body frame
constexpr double kMaxNoiseDensity = 10;   // IMU noise densities and random walks, SI units

std::size_t line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0;
}

// yaml-cpp recurses on nesting; bound it before handing the text over.
void check_structure(std::string_view content, const std::string& file) {
  if (content.size() > kMaxYamlBytes) throw DatasetError(file, 0, "file larger than 1 MiB");
  int depth = 0;
  std::size_t line = 1;
  for (char c : content) {
    if (c == '\n') ++line;
    if (c == '[' || c == '{') {
      if (++depth > kMaxFlowDepth) throw DatasetError(file, line, "nesting deeper than 64 levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

YAML::Node load(std::string_view content, const std::string& file) {
  check_structure(content, file);
  try {
    YAML::Node root = YAML::Load(std::string(content));
    if (!root.IsMap()) throw DatasetError(file, line_of(root), "top level is not a mapping");
    return root;
  } catch (const YAML::Exception& e) {
    throw DatasetError(file, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0,
                       "YAML syntax: " + e.msg);
  }
}

YAML::Node require(const YAML::Node& parent, const char* key, const std::string& file) {
  YAML::Node n = parent[key];
  if (!n) throw DatasetError(file, line_of(parent), std::string("missing key '") + key + "'");
  return n;
}

double scalar(const YAML::Node& n, const std::string& what, const std::string& file) {
  if (!n.IsScalar()) throw DatasetError(file, line_of(n), "'" + what + "' is not a number");
  return parse_double_field(n.Scalar(), file, line_of(n), what);
}

std::vector<double> numbers(const YAML::Node& n, std::size_t count, const std::string& what,
                            const std::string& file) {
  if (!n.IsSequence() || n.size() != count) {
    throw DatasetError(file, line_of(n),
                       "'" + what + "' must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i)
    v.push_back(scalar(n[i], what + "[" + std::to_string(i) + "]", file));
  return v;
}

Eigen::Matrix4d transform(const YAML::Node& root, const std::string& file) {
  const YAML::Node t = require(root, "T_BS", file);
  if (!t.IsMap()) throw DatasetError(file, line_of(t), "'T_BS' is not a mapping");
  if (t["rows"] && scalar(t["rows"], "T_BS.rows", file) != 4.0) {
    throw DatasetError(file, line_of(t["rows"]), "'T_BS.rows' must be 4");
  }
  if (t["cols"] && scalar(t["cols"], "T_BS.cols", file) != 4.0) {
    throw DatasetError(file, line_of(t["cols"]), "'T_BS.cols' must be 4");
  }
  const YAML::Node data = require(t, "data", file);
  const std::vector<double> d = numbers(data, 16, "T_BS.data", file);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = d[4 * r + c];
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  const double ortho = (R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (ortho > 1e-3 || R.determinant() < 0) {
    throw DatasetError(
        file, line_of(data),
        "'T_BS.data' rotation is not orthonormal (max |R R^T - I| = " + format_double(ortho) + ")");
  }
  if (std::abs(m(3, 0)) + std::abs(m(3, 1)) + std::abs(m(3, 2)) > 1e-9 ||
      std::abs(m(3, 3) - 1.0) > 1e-9) {
    throw DatasetError(file, line_of(data), "'T_BS.data' last row must be 0 0 0 1");
  }
  const double dist = m.topRightCorner<3, 1>().norm();
  if (!(dist <= kMaxTranslationM))
    throw DatasetError(file, line_of(data),
                       "'T_BS.data' translation " + format_double(dist) + " m is beyond " +
                           format_double(kMaxTranslationM) + " m");
  return m;
}

std::string text(const YAML::Node& root, const char* key, const std::string& file) {
  const YAML::Node n = require(root, key, file);
  if (!n.IsScalar())
    throw DatasetError(file, line_of(n), std::string("'") + key + "' is not a string");
  return n.Scalar();
}

double positive(const YAML::Node& root, const char* key, const std::string& file) {
  const YAML::Node n = require(root, key, file);
  const double v = scalar(n, key, file);
  if (!(v > 0)) throw DatasetError(file, line_of(n), std::string("'") + key + "' must be positive");
  return v;
}

// A value of `key` in [lo, hi] (physically plausible), else an error naming
// the key, the value and the range.
double plausible(const YAML::Node& root, const char* key, double lo, double hi, const char* unit,
                 const std::string& file) {
  const YAML::Node n = require(root, key, file);
  const double v = scalar(n, key, file);
  if (!(v >= lo && v <= hi))
    throw DatasetError(file, line_of(n),
                       std::string("'") + key + "' " + format_double(v) + " " + unit +
                           " is outside the plausible range [" + format_double(lo) + ", " +
                           format_double(hi) + "]");
  return v;
}

std::string comment_of(const YAML::Node& root) {
  const YAML::Node c = root["comment"];
  return c && c.IsScalar() ? c.Scalar() : std::string();
}

std::string quoted(const std::string& s) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  return e.c_str();
}

void emit_transform(std::ostringstream& out, const Eigen::Matrix4d& m) {
  out << "T_BS:\n  cols: 4\n  rows: 4\n  data: [";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      out << format_double(m(r, c));
      if (r * 4 + c < 15) out << ", ";
    }
    if (r < 3) out << "\n         ";
  }
  out << "]\n";
}

}  // namespace

CameraCalibration parse_camera_yaml(std::string_view content, const std::string& file) {
  const YAML::Node root = load(content, file);
  CameraCalibration cam;
  cam.comment = comment_of(root);
  if (root["sensor_type"] && root["sensor_type"].IsScalar() &&
      root["sensor_type"].Scalar() != "camera") {
    throw DatasetError(
        file, line_of(root["sensor_type"]),
        "'sensor_type' is '" + root["sensor_type"].Scalar() + "', expected 'camera'");
  }
  cam.T_B_S = transform(root, file);
  cam.rate_hz = plausible(root, "rate_hz", kMinRateHz, kMaxRateHz, "Hz", file);
  const YAML::Node res = require(root, "resolution", file);
  const std::vector<double> wh = numbers(res, 2, "resolution", file);
  if (wh[0] < 1 || wh[1] < 1 || wh[0] > 65535 || wh[1] > 65535 || wh[0] != std::floor(wh[0]) ||
      wh[1] != std::floor(wh[1])) {
    throw DatasetError(file, line_of(res), "'resolution' must be two positive integers");
  }
  cam.width = static_cast<int>(wh[0]);
  cam.height = static_cast<int>(wh[1]);
  cam.camera_model = text(root, "camera_model", file);
  if (cam.camera_model != "pinhole") {
    throw DatasetError(file, line_of(root["camera_model"]),
                       "'camera_model' is '" + cam.camera_model + "', only 'pinhole' is supported");
  }
  const YAML::Node intr = require(root, "intrinsics", file);
  const std::vector<double> k = numbers(intr, 4, "intrinsics", file);
  if (!(k[0] > 0 && k[1] > 0))
    throw DatasetError(file, line_of(intr), "'intrinsics' focal lengths must be positive");
  for (int i = 0; i < 2; ++i)
    if (!(k[i] >= kMinFocalPx && k[i] <= kMaxFocalPx))
      throw DatasetError(file, line_of(intr),
                         std::string("'intrinsics' focal length ") + (i ? "fv " : "fu ") +
                             format_double(k[i]) + " px is outside the plausible range [" +
                             format_double(kMinFocalPx) + ", " + format_double(kMaxFocalPx) + "]");
  // The principal point lies within the image, give or take half its size.
  for (int i = 0; i < 2; ++i) {
    const double size = i ? wh[1] : wh[0];
    if (!(k[2 + i] >= -0.5 * size && k[2 + i] <= 1.5 * size))
      throw DatasetError(file, line_of(intr),
                         std::string("'intrinsics' principal point ") + (i ? "cv " : "cu ") +
                             format_double(k[2 + i]) + " px is far outside the " +
                             std::to_string(static_cast<int>(size)) + "-pixel image");
  }
  std::copy(k.begin(), k.end(), cam.intrinsics.begin());
  cam.distortion_model = text(root, "distortion_model", file);
  if (cam.distortion_model != "radial-tangential" && cam.distortion_model != "radtan") {
    throw DatasetError(file, line_of(root["distortion_model"]),
                       "'distortion_model' is '" + cam.distortion_model +
                           "', only 'radial-tangential' is supported");
  }
  const std::vector<double> d =
      numbers(require(root, "distortion_coefficients", file), 4, "distortion_coefficients", file);
  for (std::size_t i = 0; i < 4; ++i)
    if (!(std::abs(d[i]) <= kMaxDistortion))
      throw DatasetError(file, line_of(root["distortion_coefficients"]),
                         "'distortion_coefficients[" + std::to_string(i) + "]' " +
                             format_double(d[i]) + " is beyond +-" + format_double(kMaxDistortion));
  std::copy(d.begin(), d.end(), cam.distortion.begin());
  return cam;
}

ImuCalibration parse_imu_yaml(std::string_view content, const std::string& file) {
  const YAML::Node root = load(content, file);
  ImuCalibration imu;
  imu.comment = comment_of(root);
  if (root["sensor_type"] && root["sensor_type"].IsScalar() &&
      root["sensor_type"].Scalar() != "imu") {
    throw DatasetError(file, line_of(root["sensor_type"]),
                       "'sensor_type' is '" + root["sensor_type"].Scalar() + "', expected 'imu'");
  }
  imu.T_B_S = transform(root, file);
  imu.rate_hz = plausible(root, "rate_hz", kMinRateHz, kMaxRateHz, "Hz", file);
  const auto noise = [&](const char* key, const char* unit) {
    positive(root, key, file);
    return plausible(root, key, 0, kMaxNoiseDensity, unit, file);
  };
  imu.gyroscope_noise_density = noise("gyroscope_noise_density", "rad/s/sqrt(Hz)");
  imu.gyroscope_random_walk = noise("gyroscope_random_walk", "rad/s^2/sqrt(Hz)");
  imu.accelerometer_noise_density = noise("accelerometer_noise_density", "m/s^2/sqrt(Hz)");
  imu.accelerometer_random_walk = noise("accelerometer_random_walk", "m/s^3/sqrt(Hz)");
  return imu;
}

std::string camera_yaml(const CameraCalibration& cam) {
  std::ostringstream out;
  out << "# General sensor definitions.\nsensor_type: camera\ncomment: " << quoted(cam.comment)
      << "\n\n";
  out << "# Sensor extrinsics wrt. the body-frame.\n";
  emit_transform(out, cam.T_B_S);
  out << "\n# Camera specific definitions.\n";
  out << "rate_hz: " << format_double(cam.rate_hz) << "\n";
  out << "resolution: [" << cam.width << ", " << cam.height << "]\n";
  out << "camera_model: " << cam.camera_model << "\n";
  out << "intrinsics: [" << format_double(cam.intrinsics[0]) << ", "
      << format_double(cam.intrinsics[1]) << ", " << format_double(cam.intrinsics[2]) << ", "
      << format_double(cam.intrinsics[3]) << "] #fu, fv, cu, cv\n";
  out << "distortion_model: " << cam.distortion_model << "\n";
  out << "distortion_coefficients: [" << format_double(cam.distortion[0]) << ", "
      << format_double(cam.distortion[1]) << ", " << format_double(cam.distortion[2]) << ", "
      << format_double(cam.distortion[3]) << "]\n";
  return out.str();
}

std::string imu_yaml(const ImuCalibration& imu) {
  std::ostringstream out;
  out << "#Default imu sensor yaml file\nsensor_type: imu\ncomment: " << quoted(imu.comment)
      << "\n\n";
  out << "# Sensor extrinsics wrt. the body-frame.\n";
  emit_transform(out, imu.T_B_S);
  out << "rate_hz: " << format_double(imu.rate_hz) << "\n\n";
  out << "# inertial sensor noise model parameters (static)\n";
  out << "gyroscope_noise_density: " << format_double(imu.gyroscope_noise_density)
      << "     # [ rad / s / sqrt(Hz) ]   ( gyro \"white noise\" )\n";
  out << "gyroscope_random_walk: " << format_double(imu.gyroscope_random_walk)
      << "       # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )\n";
  out << "accelerometer_noise_density: " << format_double(imu.accelerometer_noise_density)
      << "  # [ m / s^2 / sqrt(Hz) ]   ( accel \"white noise\" )\n";
  out << "accelerometer_random_walk: " << format_double(imu.accelerometer_random_walk)
      << "    # [ m / s^3 / sqrt(Hz) ]   ( accel bias diffusion )\n";
  return out.str();
}

}  // namespace navion::dataset
