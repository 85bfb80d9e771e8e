// Writes the fuzzers' seed corpus: real-format files produced by the project's writer.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "navion/dataset/csv.h"
#include "navion/dataset/sensor_yaml.h"

namespace {

void put(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string crlf(const std::string& s) {
  std::string r;
  for (char c : s) r += c == '\n' ? std::string("\r\n") : std::string(1, c);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make_seeds <csv-seed-dir> <yaml-seed-dir>\n";
    return 2;
  }
  const std::filesystem::path csv(argv[1]), yaml(argv[2]);
  std::filesystem::create_directories(csv);
  std::filesystem::create_directories(yaml);
  using navion::dataset::format_double;
  std::string cam = "#timestamp [ns],filename\n", imu = "#timestamp [ns],w_RS_S_x [rad s^-1],...\n",
              gt = "#timestamp, p_RS_R_x [m], ...\n", tum = "# t x y z qx qy qz qw\n";
  for (int k = 0; k < 4; ++k) {
    const long long t = 1403636579763555584LL + k * 5000000LL;
    cam += std::to_string(t) + "," + std::to_string(t) + ".png\n";
    imu += std::to_string(t) + ",-0.0991,0.1313," + format_double(0.0216 + 1e-3 * k) +
           ",8.13,-0.77,-2.45\n";
    gt += std::to_string(t) +
          ",4.688,-1.786,0.783,0.534,-0.153,-0.827,-0.0821,-0.0277,0.0331,0.0123," +
          "-0.0022,0.0208,0.0758,-0.0135,0.1050,0.0939\n";
    tum += "1403636579." + std::to_string(763555584 + k * 5000000) +
           " 4.688 -1.786 0.783 -0.153 -0.827 -0.0821 0.534\n";
  }
  put(csv / "cam.csv", cam);
  put(csv / "imu.csv", imu);
  put(csv / "imu_crlf.csv", crlf(imu));
  put(csv / "gt.csv", gt);
  put(csv / "tum.txt", tum);
  const navion::Calibration c = navion::euroc_calibration();
  put(yaml / "cam0.yaml", navion::dataset::camera_yaml(c.cameras[0]));
  put(yaml / "cam1.yaml", crlf(navion::dataset::camera_yaml(c.cameras[1])));
  put(yaml / "imu0.yaml", navion::dataset::imu_yaml(c.imu));
  return 0;
}
