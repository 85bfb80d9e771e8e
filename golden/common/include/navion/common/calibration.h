// Calibration of the stereo-inertial rig in the EuRoC sensor.yaml convention:
// two pinhole radial-tangential cameras (cam0 left, cam1 right) and one IMU,
// each with its sensor frame S given in the body frame B (T_B_S).
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

namespace navion {

// One camera of cam0/cam1 sensor.yaml (pinhole, radial-tangential).
struct CameraCalibration {
  Eigen::Matrix4d T_B_S = Eigen::Matrix4d::Identity();  // sensor (camera) frame in body frame
  double rate_hz = 20.0;                                // frame rate
  int width = 752;                                      // resolution [px]
  int height = 480;
  std::array<double, 4> intrinsics{};  // fu, fv, cu, cv [px]
  std::array<double, 4> distortion{};  // k1, k2, p1, p2 (radial-tangential)
  std::string camera_model = "pinhole";
  std::string distortion_model = "radial-tangential";
  std::string comment;

  bool operator==(const CameraCalibration&) const = default;
};

// imu0/sensor.yaml: extrinsics, rate and the continuous-time noise model.
struct ImuCalibration {
  Eigen::Matrix4d T_B_S = Eigen::Matrix4d::Identity();  // IMU frame in body frame
  double rate_hz = 200.0;
  double gyroscope_noise_density = 1.6968e-4;   // rad/s/sqrt(Hz)
  double gyroscope_random_walk = 1.9393e-5;     // rad/s^2/sqrt(Hz)
  double accelerometer_noise_density = 2.0e-3;  // m/s^2/sqrt(Hz)
  double accelerometer_random_walk = 3.0e-3;    // m/s^3/sqrt(Hz)
  std::string comment;

  bool operator==(const ImuCalibration&) const = default;
};

struct Calibration {
  std::array<CameraCalibration, 2> cameras;  // cam0 (left), cam1 (right)
  ImuCalibration imu;

  bool operator==(const Calibration&) const = default;
};

// EuRoC calibration of PARAMETERS.md (VI-Sensor, MT9M034 + ADIS16448).
Calibration euroc_calibration();

}  // namespace navion
