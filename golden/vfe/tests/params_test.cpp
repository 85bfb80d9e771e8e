// VFE parameters: defaults are the chip's maximum configuration, the shipped
// config/vfe.yaml loads to exactly the defaults, bad files name the field.
#include "navion/golden/vfe/params.h"

#include <gtest/gtest.h>

#include <sstream>

#include "navion/test/temp_file.h"

using namespace navion::golden::vfe;

namespace {

std::string write_temp(const std::string& text) {
  return navion::test::write_temp("navion_vfe_params", text);
}

}  // namespace

TEST(VfeParams, DefaultsAreTheMaximumConfiguration) {
  const VfeParams p;
  // Navion Table III and the matching public parameter set (PARAMETERS.md).
  EXPECT_EQ(p.ft.levels, 3);
  EXPECT_EQ(p.ft.window, 15);
  EXPECT_EQ(p.ft.max_iterations, 30);
  EXPECT_DOUBLE_EQ(p.ft.epsilon, 0.1);
  EXPECT_EQ(p.fd.max_candidates, 1824);
  EXPECT_DOUBLE_EQ(p.fd.min_distance, 10.0);
  EXPECT_EQ(p.sm.template_cols, 51);
  EXPECT_EQ(p.sm.template_rows, 5);
  EXPECT_EQ(p.sm.search_cols, 421);
  EXPECT_EQ(p.sm.search_rows, 5);
  EXPECT_DOUBLE_EQ(p.sm.min_depth, 0.1);
  EXPECT_DOUBLE_EQ(p.sm.max_depth, 15.0);
  EXPECT_EQ(p.gv.max_iterations, 100);
  EXPECT_DOUBLE_EQ(p.gv.probability, 0.995);
  EXPECT_DOUBLE_EQ(p.keyframe.interval, 0.2);
  EXPECT_EQ(p.keyframe.max_features, 200);
  EXPECT_EQ(p.keyframe.max_track_age, 10);
}

TEST(VfeParams, ShippedConfigEqualsDefaults) {
  const std::string path = std::string(NAVION_CONFIG_DIR) + "/vfe.yaml";
  const VfeParams loaded = load_vfe_params(path);
  std::ostringstream a, b;
  a << loaded;
  b << VfeParams{};
  EXPECT_EQ(loaded, VfeParams{}) << "loaded:\n" << a.str() << "defaults:\n" << b.str();
}

TEST(VfeParams, LoadsOverridesAndCompares) {
  const VfeParams p = load_vfe_params(write_temp("ft:\n  levels: 2\nkeyframe:\n  stereo: false\n"));
  VfeParams expect;
  expect.ft.levels = 2;
  expect.keyframe.stereo = false;
  EXPECT_EQ(p, expect);
  EXPECT_FALSE(p == VfeParams{});
}

TEST(VfeParams, PrintsEveryField) {
  std::ostringstream os;
  os << VfeParams{};
  const std::string s = os.str();
  for (const char* f : {"ft.levels: 3\n", "ft.window: 15\n", "fd.max_candidates: 1824\n",
                        "ur.zero_disparity: true\n", "sm.search_cols: 421\n", "gv.seed: 12345\n",
                        "keyframe.max_track_age: 10\n"})
    EXPECT_NE(s.find(f), std::string::npos) << "missing '" << f << "' in\n" << s;
}

TEST(VfeParams, BadFieldsNameFileAndField) {
  struct Case {
    const char* text;
    const char* expect;
  } cases[] = {
      {"ft:\n  window: 14\n", "field 'ft.window' must be odd"},
      {"ft:\n  levels: three\n", "field 'ft.levels': expected an integer"},
      {"fd:\n  grid_cols: 0\n", "field 'fd.grid_cols'"},
      {"sm:\n  search_cols: 51\n", "field 'sm.search_cols' must be wider"},
      {"sm:\n  max_depth: 0.05\n", "field 'sm.max_depth' must exceed min_depth"},
      {"gv:\n  probability: 1.5\n", "field 'gv.probability'"},
      {"gv:\n  seed: -3\n", "field 'gv.seed': integer out of range"},
      {"keyframe:\n  min_tracked: 500\n", "field 'keyframe.min_tracked'"},
      {"ft:\n  windw: 15\n", "unknown field 'ft.windw'"},
      {"tracker:\n  levels: 3\n", "unknown field 'tracker'"},
      // 65536 x 65536 cells wrap int to 0; the product is taken in 64 bits.
      {"fd:\n  grid_cols: 65536\n  grid_rows: 65536\n", "field 'fd.grid_cols'"},
      {"fd:\n  grid_cols: 46341\n  grid_rows: 46341\n", "field 'fd.grid_cols'"},
      {"ft:\n  max_iterations: 2000000000\n", "field 'ft.max_iterations'"},
      {"fd:\n  subpixel_iterations: 2000000000\n", "field 'fd.subpixel_iterations'"},
      {"ur:\n  undistort_iterations: 2000000000\n", "field 'ur.undistort_iterations'"},
      {"gv:\n  max_iterations: 2000000000\n", "field 'gv.max_iterations'"},
      {"keyframe:\n  max_features: 2147483647\n", "field 'keyframe.max_features'"},
      {"keyframe:\n  interval: 1e300\n", "field 'keyframe.interval'"},
  };
  for (const auto& c : cases) {
    const std::string path = write_temp(c.text);
    std::string what;
    try {
      load_vfe_params(path);
    } catch (const navion::golden::ParamError& e) {
      what = e.what();
    }
    EXPECT_NE(what.find(path), std::string::npos) << c.text << " -> '" << what << "'";
    EXPECT_NE(what.find(c.expect), std::string::npos)
        << c.text << " -> '" << what << "', expected '" << c.expect << "'";
  }
}
