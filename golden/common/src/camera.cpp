#include "navion/golden/common/camera.h"

#include "navion/golden/common/yaml_params.h"

namespace navion::golden {

Eigen::Matrix3d PinholeRadtan::K() const {
  Eigen::Matrix3d k;
  k << fu, 0, cu, 0, fv, cv, 0, 0, 1;
  return k;
}

Eigen::Vector2d PinholeRadtan::distort(const Eigen::Vector2d& xn) const {
  const double x = xn.x(), y = xn.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * k2);
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Matrix2d PinholeRadtan::distort_jacobian(const Eigen::Vector2d& xn) const {
  const double x = xn.x(), y = xn.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * k2);
  const double dradial_dr2 = k1 + 2.0 * k2 * r2;
  Eigen::Matrix2d j;
  j(0, 0) = radial + x * dradial_dr2 * 2.0 * x + 2.0 * p1 * y + p2 * 6.0 * x;
  j(0, 1) = x * dradial_dr2 * 2.0 * y + 2.0 * p1 * x + p2 * 2.0 * y;
  j(1, 0) = y * dradial_dr2 * 2.0 * x + p1 * 2.0 * x + 2.0 * p2 * y;
  j(1, 1) = radial + y * dradial_dr2 * 2.0 * y + p1 * 6.0 * y + 2.0 * p2 * x;
  return j;
}

Eigen::Vector2d PinholeRadtan::normalized_to_pixel(const Eigen::Vector2d& xn) const {
  const Eigen::Vector2d xd = distort(xn);
  return {fu * xd.x() + cu, fv * xd.y() + cv};
}

Eigen::Vector2d PinholeRadtan::project(const Eigen::Vector3d& p_c) const {
  return normalized_to_pixel(p_c.head<2>() / p_c.z());
}

Eigen::Vector2d PinholeRadtan::pixel_to_normalized(const Eigen::Vector2d& px, int max_iterations,
                                                   double tolerance) const {
  const Eigen::Vector2d xd((px.x() - cu) / fu, (px.y() - cv) / fv);
  Eigen::Vector2d xn = xd;
  for (int i = 0; i < max_iterations; ++i) {
    const Eigen::Vector2d r = distort(xn) - xd;
    const Eigen::Vector2d step = distort_jacobian(xn).lu().solve(r);
    xn -= step;
    if (step.squaredNorm() < tolerance * tolerance) break;
  }
  return xn;
}

Eigen::Vector3d PinholeRadtan::bearing(const Eigen::Vector2d& px) const {
  return pixel_to_normalized(px).homogeneous().normalized();
}

bool PinholeRadtan::operator==(const PinholeRadtan& o) const {
  return width == o.width && height == o.height && fu == o.fu && fv == o.fv && cu == o.cu &&
         cv == o.cv && k1 == o.k1 && k2 == o.k2 && p1 == o.p1 && p2 == o.p2 &&
         T_b_c.matrix() == o.T_b_c.matrix();
}

namespace {

std::vector<double> numbers(const YAML::Node& node, const std::string& file,
                            const std::string& prefix, const char* name, std::size_t n) {
  std::vector<double> v;
  YamlReader reader(node, file, prefix);
  reader(name, v);
  reader.require(v.size() == n, name, "must have " + std::to_string(n) + " numbers");
  return v;
}

}  // namespace

PinholeRadtan load_euroc_camera(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw ParamError(path + ": not a camera sensor file (expected a map)");
  PinholeRadtan cam;
  std::string model = "pinhole", distortion = "radial-tangential";
  YamlReader top(root, path, "");
  top("camera_model", model);
  top("distortion_model", distortion);
  top.require(model == "pinhole", "camera_model", "must be 'pinhole', got '" + model + "'");
  top.require(distortion == "radial-tangential" || distortion == "radtan", "distortion_model",
              "must be 'radial-tangential', got '" + distortion + "'");

  const auto in = numbers(root, path, "", "intrinsics", 4);
  cam.fu = in[0];
  cam.fv = in[1];
  cam.cu = in[2];
  cam.cv = in[3];
  const auto d = numbers(root, path, "", "distortion_coefficients", 4);
  cam.k1 = d[0];
  cam.k2 = d[1];
  cam.p1 = d[2];
  cam.p2 = d[3];
  const auto res = numbers(root, path, "", "resolution", 2);
  cam.width = static_cast<int>(res[0]);
  cam.height = static_cast<int>(res[1]);
  top.require(cam.fu > 0 && cam.fv > 0, "intrinsics", "must have positive focal lengths");
  top.require(cam.width > 0 && cam.height > 0, "resolution", "must be positive");

  const YAML::Node tbs = root["T_BS"];
  if (tbs) {
    if (!tbs.IsMap()) throw ParamError(path + ": field 'T_BS' must be a map with 'data'");
    const auto m = numbers(tbs, path, "T_BS", "data", 16);
    Eigen::Matrix4d t;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) t(r, c) = m[4 * r + c];
    cam.T_b_c.matrix() = t;
  }
  return cam;
}

PinholeRadtan pinhole_radtan(const CameraCalibration& cal) {
  PinholeRadtan c;
  c.width = cal.width;
  c.height = cal.height;
  c.fu = cal.intrinsics[0];
  c.fv = cal.intrinsics[1];
  c.cu = cal.intrinsics[2];
  c.cv = cal.intrinsics[3];
  c.k1 = cal.distortion[0];
  c.k2 = cal.distortion[1];
  c.p1 = cal.distortion[2];
  c.p2 = cal.distortion[3];
  c.T_b_c.matrix() = cal.T_B_S;
  return c;
}

}  // namespace navion::golden
