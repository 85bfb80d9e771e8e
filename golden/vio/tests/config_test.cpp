// VIO configuration: config/vio.yaml, config/be.yaml and config/vfe.yaml
// each load as one configuration equal to the defaults; a combined file
// sets every module; bad input names the file and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "navion/golden/vio/config.h"
#include "navion/test/temp_file.h"

namespace {

using namespace navion::golden;

TEST(VioConfig, ConfigFilesEqualDefaults) {
  for (const char* f : {"vio.yaml", "be.yaml", "vfe.yaml"}) {
    SCOPED_TRACE(f);
    const vio::VioConfig c = vio::load_vio_config(std::string(NAVION_CONFIG_DIR) + "/" + f);
    EXPECT_EQ(c, vio::VioConfig{});
  }
  EXPECT_TRUE(vio::VioConfig{}.stereo());
}

TEST(VioConfig, CombinedFileSetsEveryModule) {
  const auto file = navion::test::temp_path("navion_vio_config");
  std::ofstream(file) << "vio:\n  init: motion\nbe:\n  horizon: 10\nimu:\n  gravity: 9.8\n"
                         "keyframe:\n  stereo: false\nft:\n  levels: 2\n";
  const vio::VioConfig c = vio::load_vio_config(file.string());
  EXPECT_EQ(c.vio.init, "motion");
  EXPECT_EQ(c.be.horizon, 10);
  EXPECT_DOUBLE_EQ(c.imu.gravity, 9.8);
  EXPECT_FALSE(c.stereo());
  EXPECT_EQ(c.vfe.ft.levels, 2);
  const auto expect_error = [&](const std::string& text, const std::string& needle) {
    std::ofstream(file) << text;
    try {
      vio::load_vio_config(file.string());
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const ParamError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("vio:\n  init: sideways\n", "vio.init");
  expect_error("be:\n  iterations: 0\n", "be.iterations");
  expect_error("vioo:\n  init: auto\n", "vioo");
  std::filesystem::remove(file);
}

}  // namespace
