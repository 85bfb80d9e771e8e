// Back-end parameters: config/be.yaml equals the in-class defaults, and bad
// input names the file and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "navion/golden/be/params.h"
#include "navion/test/temp_file.h"

namespace {

using namespace navion::golden;

TEST(BeParams, ConfigFileEqualsDefaults) {
  const be::BeParams p = be::load_be_params(NAVION_CONFIG_DIR "/be.yaml");
  std::ostringstream a, b;
  a << p;
  b << be::BeParams{};
  EXPECT_EQ(p, be::BeParams{}) << "config/be.yaml:\n" << a.str() << "defaults:\n" << b.str();
  EXPECT_EQ(p.horizon, 20);
  EXPECT_EQ(p.iterations, 1);
  EXPECT_EQ(p.max_track_age, 10);
}

TEST(BeParams, BadFieldsAreNamed) {
  const auto file = navion::test::temp_path("navion_be_params");
  const auto expect_error = [&](const std::string& text, const std::string& needle) {
    std::ofstream(file) << text;
    try {
      be::load_be_params(file.string());
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const ParamError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("be:\n  horizon: 1\n", "be.horizon");
  expect_error("be:\n  horizon: twenty\n", "be.horizon");
  expect_error("be:\n  pixel_sigma: -1\n", "be.pixel_sigma");
  expect_error("be:\n  horizonn: 20\n", "horizonn");
  expect_error("bee:\n  horizon: 20\n", "bee");
  std::filesystem::remove(file);
}

}  // namespace
