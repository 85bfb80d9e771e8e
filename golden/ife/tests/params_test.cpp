// IFE parameters: defaults are the EuRoC IMU figures, the shipped YAML equals
// them, and bad files fail naming the file and the field.
#include "navion/golden/ife/params.h"

#include <gtest/gtest.h>

#include <sstream>

#include "navion/test/temp_file.h"

namespace {

using navion::golden::ParamError;
using navion::golden::ife::ImuParams;
using navion::golden::ife::load_ife_params;

std::string write_temp(const std::string& text) {
  return navion::test::write_temp("navion_ife_params", text);
}

std::string error_of(const std::string& text) {
  const std::string path = write_temp(text);
  try {
    load_ife_params(path);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(IfeParams, DefaultsAreEurocAdis16448) {
  const ImuParams p;
  EXPECT_EQ(p.gyro_noise_density, 1.6968e-4);
  EXPECT_EQ(p.gyro_random_walk, 1.9393e-5);
  EXPECT_EQ(p.accel_noise_density, 2.0e-3);
  EXPECT_EQ(p.accel_random_walk, 3.0e-3);
  EXPECT_EQ(p.rate_hz, 200.0);
}

TEST(IfeParams, ShippedFileEqualsDefaults) {
  EXPECT_EQ(load_ife_params(NAVION_IFE_YAML), ImuParams());
}

TEST(IfeParams, ReadsValuesAndPrints) {
  const ImuParams p =
      load_ife_params(write_temp("imu:\n  rate_hz: 400\n  bias_random_walk: false\n"));
  ImuParams expect;
  expect.rate_hz = 400;
  expect.bias_random_walk = false;
  EXPECT_EQ(p, expect);
  std::ostringstream os;
  os << p;
  EXPECT_NE(os.str().find("imu.rate_hz: 400"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("imu.gyro_noise_density: 0.00016968"), std::string::npos) << os.str();
}

TEST(IfeParams, BadFieldsNameFileAndField) {
  const std::string path = write_temp("");
  std::string e = error_of("imu:\n  gyro_noise_density: fast\n");
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("imu.gyro_noise_density"), std::string::npos) << e;
  EXPECT_NE(e.find(":2"), std::string::npos) << e;

  e = error_of("imu:\n  accel_random_walk: -1\n");
  EXPECT_NE(e.find("imu.accel_random_walk"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range [1e-12, 1000]"), std::string::npos) << e;

  e = error_of("imu:\n  gyro_noise: 1e-4\n");
  EXPECT_NE(e.find("unknown field 'imu.gyro_noise'"), std::string::npos) << e;

  e = error_of("imu:\n  max_gap: 0.001\n");
  EXPECT_NE(e.find("imu.max_gap"), std::string::npos) << e;

  e = error_of("camera:\n  fx: 1\n");
  EXPECT_NE(e.find("unknown field 'camera'"), std::string::npos) << e;

  e = error_of("imu: [1, 2]\n");
  EXPECT_NE(e.find("must be a map"), std::string::npos) << e;

  try {
    load_ife_params("/nonexistent/ife.yaml");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const ParamError& err) {
    EXPECT_NE(std::string(err.what()).find("/nonexistent/ife.yaml"), std::string::npos)
        << err.what();
  }
}

}  // namespace
