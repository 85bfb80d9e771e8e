// YAML parameter loading: defaults kept, values read, every kind of bad field
// reported with the file, the dotted field name and the line.
#include "navion/golden/common/yaml_params.h"

#include <gtest/gtest.h>

#include <sstream>

#include "navion/test/temp_file.h"

namespace {

struct Demo {
  int count = 3;                       // a count
  double gain = 0.5;                   // a gain
  bool enabled = true;                 // a switch
  std::string mode = "stereo";         // a name
  std::vector<double> v = {1.0, 2.0};  // a list

  template <class S, class V>
  static void fields(S& s, V&& f) {
    f("count", s.count);
    f("gain", s.gain);
    f("enabled", s.enabled);
    f("mode", s.mode);
    f("v", s.v);
  }
  void check(const navion::golden::YamlReader& r) const {
    r.require(count > 0, "count", "must be positive");
  }
  bool operator==(const Demo&) const = default;
};

using navion::test::write_temp;

std::string error_of(const std::string& text) {
  const auto path = write_temp("navion_yaml_params_test", text);
  try {
    Demo d;
    navion::golden::load_fields(d, navion::golden::load_yaml_file(path)["demo"], path, "demo");
  } catch (const navion::golden::ParamError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(YamlParams, ReadsFieldsAndKeepsDefaults) {
  const auto path =
      write_temp("navion_yaml_ok", "demo:\n  count: 7\n  mode: mono\n  v: [3, 4.5]\n");
  Demo d;
  navion::golden::load_fields(d, navion::golden::load_yaml_file(path)["demo"], path, "demo");
  Demo expect;
  expect.count = 7;
  expect.mode = "mono";
  expect.v = {3.0, 4.5};
  EXPECT_EQ(d, expect);
  std::ostringstream os;
  navion::golden::print_fields(os, d, "demo");
  EXPECT_EQ(
      os.str(),
      "demo.count: 7\ndemo.gain: 0.5\ndemo.enabled: true\ndemo.mode: mono\ndemo.v: [3, 4.5]\n");
}

TEST(YamlParams, BadFieldsNameFileFieldAndLine) {
  const std::string file = navion::test::temp_path("navion_yaml_params_test").string();
  struct Case {
    const char* text;
    const char* expect;
  } cases[] = {
      {"demo:\n  count: abc\n", ":2: field 'demo.count': expected an integer, got 'abc'"},
      {"demo:\n  count: 2.5\n", "field 'demo.count': expected an integer"},
      {"demo:\n  gain: fast\n", "field 'demo.gain': expected a number"},
      {"demo:\n  enabled: maybe\n", "field 'demo.enabled': expected true or false"},
      {"demo:\n  v: 3\n", "field 'demo.v': expected a sequence"},
      {"demo:\n  count: 1\n  gian: 2\n", ":3: unknown field 'demo.gian'"},
      {"demo:\n  count: -1\n", ":2: field 'demo.count' must be positive"},
      {"demo: [1, 2]\n", "'demo' must be a map"},
      {"demo:\n  count: [1\n", "YAML syntax error"},
  };
  for (const auto& c : cases) {
    const std::string what = error_of(c.text);
    EXPECT_NE(what.find(file), std::string::npos) << "input:\n" << c.text << "error: " << what;
    EXPECT_NE(what.find(c.expect), std::string::npos)
        << "input:\n"
        << c.text << "error: " << what << "\nexpected to contain: " << c.expect;
  }
}

TEST(YamlParams, MissingFileIsAnError) {
  EXPECT_THROW(navion::golden::load_yaml_file("/nonexistent/params.yaml"),
               navion::golden::ParamError);
}
