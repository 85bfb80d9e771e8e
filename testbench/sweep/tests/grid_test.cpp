// The sweep's grid against the configuration loader: cross products and
// lists, errors naming the grid file's line and key, every configuration key
// accepted, and the runs' configuration files reading back as the point.
#include <gtest/gtest.h>

#include "navion/golden/common/yaml_params.h"
#include "navion/golden/vio/config_reference.h"
#include "navion/sweep/grid.h"
#include "navion/test/temp_file.h"

namespace {

using navion::golden::ParamError;
namespace sw = navion::sweep;
namespace vio = navion::golden::vio;

std::string error_of(const std::string& text) {
  const std::string path = navion::test::write_temp("grid", text);
  try {
    sw::load_grid(path, "");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepGrid, CrossProductInKeyOrder) {
  const std::string path = navion::test::write_temp(
      "grid", "grid:\n  keyframe.max_features: [50, 100, 200]\n  be.horizon: [10, 20]\n");
  const sw::Grid g = sw::load_grid(path, "");
  ASSERT_EQ(g.points.size(), 6u);
  EXPECT_EQ(g.keys, (std::vector<std::string>{"keyframe.max_features", "be.horizon"}));
  EXPECT_EQ(g.points[0].label(), "keyframe.max_features=50 be.horizon=10");
  EXPECT_EQ(g.points[5].label(), "keyframe.max_features=200 be.horizon=20");
  const vio::VioConfig c = sw::apply_point("", g.points[3], path);
  EXPECT_EQ(c.vfe.keyframe.max_features, 100);
  EXPECT_EQ(c.be.horizon, 20);
  // Every point has its own id.
  for (std::size_t i = 0; i < g.points.size(); ++i)
    for (std::size_t j = i + 1; j < g.points.size(); ++j)
      EXPECT_NE(g.points[i].id(), g.points[j].id()) << i << " " << j;
}

TEST(SweepGrid, ExplicitList) {
  const std::string path = navion::test::write_temp(
      "grid", "runs:\n  - {be.horizon: 10}\n  - {be.horizon: 15, ft.max_iterations: 20}\n");
  const sw::Grid g = sw::load_grid(path, "");
  ASSERT_EQ(g.points.size(), 2u);
  EXPECT_EQ(g.keys, (std::vector<std::string>{"be.horizon", "ft.max_iterations"}));
  EXPECT_EQ(g.points[0].find("ft.max_iterations"), nullptr);
  EXPECT_EQ(*g.points[1].find("ft.max_iterations"), "20");
}

TEST(SweepGrid, BadKeyNamesFileLineAndKey) {
  const std::string e = error_of("grid:\n  be.horizon: [10]\n  be.horizn: [3]\n");
  EXPECT_NE(e.find(":3: unknown field 'be.horizn'"), std::string::npos) << e;
}

TEST(SweepGrid, OutOfRangeValueNamesLineKeyAndRange) {
  // be.horizon is in [2, 200] keyframes (the range table of BeParams).
  const std::string e = error_of("grid:\n  be.horizon:\n    - 10\n    - 500\n");
  EXPECT_NE(e.find(":4: field 'be.horizon': '500' is out of range [2, 200]"), std::string::npos)
      << e;
}

TEST(SweepGrid, WrongTypeAndCrossFieldRules) {
  std::string e = error_of("runs:\n  - {fd.subpixel: maybe}\n");
  EXPECT_NE(e.find(":2: field 'fd.subpixel': expected true or false"), std::string::npos) << e;
  // max_depth must stay above min_depth (BeParams::check).
  e = error_of("runs:\n  - {be.max_depth: 0.05}\n");
  EXPECT_NE(e.find("be.max_depth"), std::string::npos) << e;
  e = error_of("runs:\n  - {be.horizon: 10, be.horizon: 11}\n");
  EXPECT_NE(e.find(":2: field 'be.horizon' given twice"), std::string::npos) << e;
  e = error_of("grid:\n  be.horizon: [10, 10]\n");
  EXPECT_NE(e.find("listed twice"), std::string::npos) << e;
  e = error_of("points:\n  be.horizon: [10]\n");
  EXPECT_NE(e.find(":1: unknown section 'points'"), std::string::npos) << e;
}

// Every key of the configuration reference reaches its field: the grid's
// section list is load_vio_config's.
TEST(SweepGrid, EveryConfigurationKeyIsAccepted) {
  const std::string file = "every-key";
  for (const navion::golden::FieldInfo& f : vio::config_fields()) {
    sw::Point p = sw::point_from_assignments({{f.key, f.value}}, "", file);
    EXPECT_NO_THROW(sw::apply_point("", p, file)) << f.key;
  }
  // And a changed value lands in the configuration.
  const sw::Point p = sw::point_from_assignments({{"gv.seed", "77"}}, "", file);
  EXPECT_EQ(sw::apply_point("", p, file).vfe.gv.seed, 77u);
}

// The configuration file of a run is the base file with the overrides set.
TEST(SweepGrid, RunConfigFileReadsBackAsThePoint) {
  const std::string base =
      navion::test::write_temp("base", "be:\n  iterations: 3\nft:\n  max_iterations: 20\n");
  const std::string path = navion::test::write_temp(
      "grid", "grid:\n  ft.max_iterations: [10]\n  keyframe.interval: [0.5]\n");
  const sw::Grid g = sw::load_grid(path, base);
  const std::string run_cfg =
      navion::test::write_temp("run", sw::point_config_yaml(base, g.points[0]));
  const vio::VioConfig c = vio::load_vio_config(run_cfg);
  EXPECT_EQ(c, sw::apply_point(base, g.points[0], path));
  EXPECT_EQ(c.be.iterations, 3);
  EXPECT_EQ(c.vfe.ft.max_iterations, 10);
  EXPECT_DOUBLE_EQ(c.vfe.keyframe.interval, 0.5);
}

}  // namespace
