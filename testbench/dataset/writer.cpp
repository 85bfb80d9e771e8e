#include "navion/dataset/writer.h"

#include <opencv2/imgcodecs.hpp>

#include "navion/dataset/csv.h"
#include "navion/dataset/sensor_yaml.h"

namespace navion::dataset {
namespace fs = std::filesystem;
namespace {

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::ofstream open_csv(const fs::path& p, const char* header) {
  std::ofstream out(p, std::ios::binary);
  if (!out) throw std::runtime_error("cannot create " + p.string());
  out << header << '\n';
  return out;
}

void put3(std::ofstream& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) out << ',' << format_double(v[i]);
}

}  // namespace

SequenceWriter::SequenceWriter(const fs::path& folder, const Calibration& calibration,
                               int png_compression)
    : mav0_(folder / "mav0"), calibration_(calibration), png_compression_(png_compression) {
  for (int c = 0; c < 2; ++c) {
    const fs::path dir = mav0_ / ("cam" + std::to_string(c));
    fs::create_directories(dir / "data");
    write_text(dir / "sensor.yaml", camera_yaml(calibration.cameras[c]));
    cam_csv_[c] = open_csv(dir / "data.csv", "#timestamp [ns],filename");
  }
  fs::create_directories(mav0_ / "imu0");
  write_text(mav0_ / "imu0" / "sensor.yaml", imu_yaml(calibration.imu));
  imu_csv_ = open_csv(mav0_ / "imu0" / "data.csv",
                      "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
                      "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]");
  fs::create_directories(mav0_ / "state_groundtruth_estimate0");
  gt_csv_ = open_csv(
      mav0_ / "state_groundtruth_estimate0" / "data.csv",
      "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
      "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], "
      "b_w_RS_S_x [rad s^-1], b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], "
      "b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], b_a_RS_S_z [m s^-2]");
}

SequenceWriter::~SequenceWriter() {
  try {
    close();
  } catch (...) {
  }
}

void SequenceWriter::write_image(int cam, std::int64_t t, const cv::Mat& img) {
  const CameraCalibration& cal = calibration_.cameras[cam];
  if (img.type() != CV_8UC1 || img.cols != cal.width || img.rows != cal.height) {
    throw std::invalid_argument("SequenceWriter: cam" + std::to_string(cam) +
                                " image must be 8-bit grey " + std::to_string(cal.width) + "x" +
                                std::to_string(cal.height));
  }
  const std::string name = std::to_string(t) + ".png";
  const fs::path p = mav0_ / ("cam" + std::to_string(cam)) / "data" / name;
  if (!cv::imwrite(p.string(), img, png_params(png_compression_))) {
    throw std::runtime_error("cannot write " + p.string());
  }
  cam_csv_[cam] << t << ',' << name << '\n';
}

void SequenceWriter::add_frame(std::int64_t t, const cv::Mat& left, const cv::Mat& right) {
  write_image(0, t, left);
  write_image(1, t, right);
}

void SequenceWriter::add_imu(const ImuSample& s) {
  imu_csv_ << s.t_ns;
  put3(imu_csv_, s.gyro);
  put3(imu_csv_, s.accel);
  imu_csv_ << '\n';
}

void SequenceWriter::add_ground_truth(const GroundTruthState& s) {
  gt_csv_ << s.timestamp_ns;
  put3(gt_csv_, s.p_w_b);
  gt_csv_ << ',' << format_double(s.q_w_b.w()) << ',' << format_double(s.q_w_b.x()) << ','
          << format_double(s.q_w_b.y()) << ',' << format_double(s.q_w_b.z());
  put3(gt_csv_, s.v_w_b);
  put3(gt_csv_, s.gyro_bias);
  put3(gt_csv_, s.accel_bias);
  gt_csv_ << '\n';
}

void SequenceWriter::close() {
  std::ofstream* files[] = {&cam_csv_[0], &cam_csv_[1], &imu_csv_, &gt_csv_};
  for (std::ofstream* f : files) {
    if (f->is_open()) {
      f->flush();
      const bool ok = static_cast<bool>(*f);
      f->close();
      if (!ok) throw std::runtime_error("write error in " + mav0_.string());
    }
  }
}

std::vector<int> png_params(int compression) {
  return {cv::IMWRITE_PNG_COMPRESSION, compression, cv::IMWRITE_PNG_STRATEGY,
          cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY};
}

void write_sequence(const Sequence& seq, const fs::path& folder) {
  SequenceWriter w(folder, seq.calibration);
  for (std::size_t i = 0; i < seq.frames.size(); ++i)
    w.add_frame(seq.frames[i].timestamp_ns, seq.left(i), seq.right(i));
  for (const ImuSample& s : seq.imu) w.add_imu(s);
  for (const GroundTruthState& s : seq.ground_truth) w.add_ground_truth(s);
  w.close();
}

}  // namespace navion::dataset
