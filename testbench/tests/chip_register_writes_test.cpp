// The host side of the register map (testbench/chip): the default
// configuration and EuRoC calibration encode to the registers' reset words
// bit for bit; the default and a non-default configuration file (with a
// changed calibration) decode back to the golden values within half the
// register's quantization step (fixed point: 2^-fraction bits; F32: the
// binary32 spacing at the value; integers, flags and enumerations exactly);
// a value that does not fit is an error naming the field, its value and
// the range; every configuration field is in the map or listed as one the
// chip does not take.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "navion/chip/register_writes.h"
#include "navion/test/temp_file.h"

using namespace navion;
using namespace navion::chip;
using golden::vio::VioConfig;

namespace {

// Every register field of `got` against `want`; returns the number outside
// the tolerance, printing them.
int compare_fields(const ChipSettings& got, const ChipSettings& want) {
  int bad = 0;
  for (const reg_info& r : kRegs) {
    if (r.field[0] == '\0') continue;
    const double w = field_value(want, r.field), g = field_value(got, r.field);
    const double tol = 0.5 * quantization_step(r, w);
    if (!(std::fabs(g - w) <= tol)) {
      ++bad;
      ADD_FAILURE() << r.name << " (" << r.field << "): decoded " << shortest(g) << ", golden "
                    << shortest(w) << ", tolerance " << tol;
    }
  }
  return bad;
}

// Settings far from both configurations, so that decoding must set every
// covered field.
ChipSettings scrambled() {
  ChipSettings s = chip_settings(VioConfig{}, euroc_calibration());
  s.config.vfe.ft.levels = 6;
  s.config.be.horizon = 99;
  s.config.vio.init = "rest";
  s.calibration.cameras[0].intrinsics = {1, 2, 3, 4};
  s.calibration.cameras[1].width = 1;
  s.rect.baseline = -1;
  s.rect.K_left.setZero();
  return s;
}

TEST(ChipRegisterWrites, DefaultConfigEncodesToTheResetWords) {
  const std::vector<RegisterWrite> w = register_writes(VioConfig{}, euroc_calibration());
  int rw = 0;
  for (const reg_info& r : kRegs) rw += r.access == reg_access::kRW;
  ASSERT_EQ(static_cast<int>(w.size()), rw);
  for (const RegisterWrite& x : w) {
    EXPECT_EQ(x.addr, kRegs[x.index].addr);
    EXPECT_EQ(x.data, kRegReset[x.index])
        << kRegs[x.index].name << " (" << kRegs[x.index].field << " = " << shortest(x.value)
        << "): the table's reset is not the golden default";
  }
  EXPECT_EQ(apply_writes(w), kRegReset);
}

TEST(ChipRegisterWrites, DefaultConfigRoundTrip) {
  const ChipSettings want = chip_settings(VioConfig{}, euroc_calibration());
  ChipSettings got = scrambled();
  decode_registers(apply_writes(register_writes(want)), got);
  EXPECT_EQ(compare_fields(got, want), 0);
  EXPECT_EQ(got.config.vfe.ft.levels, 3);
  EXPECT_EQ(got.config.be.horizon, 20);
  EXPECT_EQ(got.config.vio.init, "auto");
  EXPECT_EQ(got.calibration.cameras[1].width, 752);
  EXPECT_NEAR(got.rect.K_right(1, 1), want.rect.K_right(1, 1), 1e-4);
  EXPECT_EQ(got.rect.K_left(2, 2), 1.0);
}

// A configuration file changing every section, and a calibration with other
// intrinsics, distortion and extrinsics.
TEST(ChipRegisterWrites, ConfigFileRoundTrip) {
  const auto path = test::temp_path("chip_config");
  std::ofstream(path) << R"(vio:
  init: motion
  rest_window: 0.35
  motion_keyframes: 6
  motion_velocity_sigma: 0.2
  imu_noise_from_dataset: false
be:
  horizon: 12
  iterations: 3
  max_track_age: 8
  pixel_sigma: 0.35
  huber_pixels: 0
  prior_yaw_sigma: 2.0e-4
  condition_limit: 1.0e12
  stereo_right_rows: false
imu:
  gyro_noise_density: 2.5e-4
  accel_random_walk: 4.0e-3
  rate_hz: 400
  max_gap: 0.01
  bias_random_walk: false
ft:
  levels: 2
  window: 11
  max_iterations: 20
  epsilon: 0.05
  min_eigen: 3.0e-4
  gyro_prediction: false
  max_residual: 12.5
fd:
  grid_cols: 6
  grid_rows: 4
  max_candidates: 960
  quality_level: 0.01
  min_score: 2.0e-6
  min_distance: 15.5
  border: 12
  subpixel: false
  subpixel_epsilon: 0.002
ur:
  undistort_iterations: 10
  zero_disparity: false
sm:
  template_cols: 31
  template_rows: 3
  search_cols: 201
  search_rows: 3
  min_depth: 0.25
  max_depth: 12.0
  max_mean_ssd: 600.5
gv:
  mono: false
  max_iterations: 50
  probability: 0.99
  mono_threshold: 2.0e-3
  stereo_threshold: 0.5
  min_inliers_stereo: 7
  seed: 4000000000
keyframe:
  interval: 0.1
  min_tracked: 30
  max_features: 120
  max_track_age: 8
)";
  const VioConfig config = golden::vio::load_vio_config(path.string());
  Calibration calib = euroc_calibration();
  calib.cameras[0].intrinsics = {440.5, 441.25, 370.0, 240.5};
  calib.cameras[1].distortion = {-0.3, 0.09, 1e-4, -2e-5};
  calib.cameras[1].T_B_S(0, 3) = -0.02;
  calib.imu.T_B_S(2, 3) = 0.01;
  const ChipSettings want = chip_settings(config, calib);
  const std::vector<RegisterWrite> writes = register_writes(want);
  int changed = 0;
  for (const RegisterWrite& x : writes) changed += x.data != kRegReset[x.index];
  EXPECT_GE(changed, 60) << "registers away from their reset value";
  ChipSettings got = scrambled();
  decode_registers(apply_writes(writes), got);
  EXPECT_EQ(compare_fields(got, want), 0);
  EXPECT_EQ(got.config.vio.init, "motion");
  EXPECT_EQ(got.config.vfe.gv.seed, 4000000000u);
  EXPECT_FALSE(got.config.imu.bias_random_walk);
  EXPECT_EQ(got.config.vfe.ft.window, 11);
  EXPECT_NEAR(got.config.vfe.fd.min_distance, 15.5, 0.0);  // exact at 8 fraction bits
  EXPECT_NEAR(got.config.imu.rate_hz, 400.0, 0.0);
  EXPECT_NEAR(got.calibration.cameras[0].intrinsics[1], 441.25, 0.0);
}

// The message names the field, its value, the register and its range.
void expect_rejected(const VioConfig& c, const Calibration& calib, const std::string& what) {
  try {
    register_writes(c, calib);
    ADD_FAILURE() << "accepted: " << what;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ChipRegisterWrites, ValueThatDoesNotFitNamesTheField) {
  const Calibration euroc = euroc_calibration();
  VioConfig c;
  c.vfe.ft.levels = 4;
  expect_rejected(c, euroc,
                  "vfe.ft.levels = 4 is outside the range of register FT_LEVELS (0x010, uint2): "
                  "allowed range 1 .. 3");
  c = VioConfig{};
  c.vfe.sm.max_depth = 300;
  expect_rejected(c, euroc, "vfe.sm.max_depth = 300 is outside the range of register SM_MAX_DEPTH");
  c = VioConfig{};
  c.be.condition_limit = 1e40;  // beyond binary32
  expect_rejected(c, euroc, "be.condition_limit = 1e+40 is outside the range");
  c = VioConfig{};
  c.be.pixel_sigma = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(c, euroc, "be.pixel_sigma = nan is not a finite number");
  c = VioConfig{};
  c.vfe.gv.probability = 1.0;  // rounds above 1 - 2^-16
  expect_rejected(c, euroc,
                  "vfe.gv.probability = 1 is outside the range of register GV_PROBABILITY");
  c = VioConfig{};
  c.vio.init = "sideways";
  expect_rejected(c, euroc, "vio.init = 'sideways' has no value in register VIO_INIT");
  Calibration bad = euroc;
  bad.cameras[0].intrinsics[0] = 0.5;
  expect_rejected(VioConfig{}, bad, "calib.cam0.intrinsics[0] = 0.5 is outside the range");
  bad = euroc;
  bad.cameras[1].width = 640;
  expect_rejected(VioConfig{}, bad, "calib.cam1 frame 640x480 differs from calib.cam0's 752x480");
}

TEST(ChipRegisterWrites, OutOfRangeValueFromAConfigFile) {
  const auto path = test::temp_path("chip_levels");
  std::ofstream(path) << "ft:\n  levels: 5\n";  // golden takes 1..6, the chip 1..3
  const VioConfig c = golden::vio::load_vio_config(path.string());
  expect_rejected(c, euroc_calibration(), "vfe.ft.levels = 5 is outside");
}

TEST(ChipRegisterWrites, EveryFieldIsInTheMapOrHostOnly) {
  std::set<std::string> in_map;
  for (const reg_info& r : kRegs)
    if (r.field[0] != '\0') EXPECT_TRUE(in_map.insert(r.field).second) << "twice: " << r.field;
  const std::vector<std::string> names = settings_field_names();
  const std::set<std::string> all(names.begin(), names.end());
  for (const std::string& f : in_map) {
    EXPECT_TRUE(all.count(f) == 1) << "register field " << f << " is no settings field";
    EXPECT_FALSE(host_only_field(f)) << f << " is in the map and listed as host-only";
  }
  for (const std::string& f : names)
    EXPECT_TRUE(in_map.count(f) == 1 || host_only_field(f))
        << f << ": neither a register nor a NAVION_HOST_FIELD of chip_registers.def";
}

TEST(ChipRegisterWrites, CsvLines) {
  const std::string csv = register_writes_csv(register_writes(VioConfig{}, euroc_calibration()));
  EXPECT_EQ(csv.rfind("address,register,data,value,chip_value,field\n", 0), 0u);
  EXPECT_NE(csv.find("\n0x010,FT_LEVELS,0x00000003,3,3,vfe.ft.levels\n"), std::string::npos);
  EXPECT_NE(csv.find("\n0x013,FT_EPSILON,0x0000019A,0.1,0.10009765625,vfe.ft.epsilon\n"),
            std::string::npos)
      << csv.substr(0, 600);
}

}  // namespace
