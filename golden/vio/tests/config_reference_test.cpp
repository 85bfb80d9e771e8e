// The range table (the Range of every numeric field): each default lies in
// its range, the loader rejects a value just outside either bound naming the
// file, line and key, duplicate keys and huge values give short clear errors,
// and docs/config.md is the page the table gives today.
#include "navion/golden/vio/config_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "navion/test/config_text.h"
#include "navion/test/temp_file.h"

namespace {

using namespace navion::golden;

std::string load_error(const std::string& text) {
  const std::string path = navion::test::write_temp("navion_config_ref", text);
  try {
    vio::load_vio_config(path);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

using navion::test::beyond;
using navion::test::number_text;
using navion::test::yaml_of;

TEST(ConfigReference, EveryNumericKeyHasARangeHoldingItsDefault) {
  const auto rows = vio::config_fields();
  EXPECT_GT(rows.size(), 90u);
  for (const FieldInfo& f : rows) {
    const bool numeric = f.type == "integer" || f.type == "number";
    EXPECT_EQ(f.has_range, numeric) << f.key << " (" << f.type << ")";
    if (!f.has_range) continue;
    EXPECT_TRUE(std::isfinite(f.range.min) && std::isfinite(f.range.max)) << f.key;
    EXPECT_LT(f.range.min, f.range.max) << f.key;
    const double v = std::stod(f.value);
    EXPECT_TRUE(v >= f.range.min && v <= f.range.max)
        << f.key << " default " << f.value << " outside [" << f.range.min << ", " << f.range.max
        << "]";
  }
}

TEST(ConfigReference, ValuesJustOutsideEitherBoundAreNamedRangeErrors) {
  int tried = 0;
  for (const FieldInfo& f : vio::config_fields()) {
    if (!f.has_range) continue;
    const bool integer = f.type == "integer";
    for (const double v : {beyond(f.range.min, -1, integer), beyond(f.range.max, +1, integer)}) {
      const std::string value = number_text(v, integer);
      const std::string what = load_error(yaml_of(f.key, value));
      ++tried;
      EXPECT_NE(what.find(":2: field '" + f.key + "'"), std::string::npos)
          << f.key << ": " << value << " -> '" << what << "'";
      EXPECT_TRUE(what.find("out of range") != std::string::npos)
          << f.key << ": " << value << " -> '" << what << "'";
    }
  }
  EXPECT_GT(tried, 150);  // 78 numeric keys today
}

TEST(ConfigReference, HostileValuesGiveShortRangeErrors) {
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"keyframe:\n  max_features: 2147483647\n",
       "field 'keyframe.max_features': '2147483647' is out of range [1, 100000]"},
      {"fd:\n  grid_cols: 65536\n  grid_rows: 65536\n", "field 'fd.grid_cols'"},
      {"ft:\n  max_iterations: 2000000000\n", "field 'ft.max_iterations'"},
      {"vio:\n  rest_window: 1e300\n", "field 'vio.rest_window'"},
      {"keyframe:\n  interval: 1e300\n", "field 'keyframe.interval'"},
      {"keyframe:\n  interval: 1e999\n", "field 'keyframe.interval': expected a number"},
      {"ft:\n  epsilon: .nan\n", "field 'ft.epsilon': expected a number"},
      {"ft:\n  levels: 99999999999999999999\n", "field 'ft.levels': expected an integer"},
      {"be:\n  horizon: 3\n  horizon: 4\n", ":3: duplicate key 'be.horizon' (first at line 2)"},
      {"be:\n  horizon: 3\nft: {}\nbe:\n  horizon: 4\n",
       ":4: duplicate key 'be' (first at line 1)"},
  };
  for (const Case& c : cases) {
    const std::string what = load_error(c.text);
    EXPECT_NE(what.find(c.expect), std::string::npos)
        << c.text << " -> '" << what << "', expected '" << c.expect << "'";
  }
  // A 1 MB value or key is not echoed in full.
  const std::string big(1 << 20, '7');
  for (const std::string& t : {"ft:\n  levels: " + big + "\n", "ft:\n  x" + big + ": 1\n",
                               "vio:\n  init: " + big + "\n"}) {
    const std::string what = load_error(t);
    EXPECT_FALSE(what.empty());
    EXPECT_LT(what.size(), 400u) << what.substr(0, 400);
  }
}

TEST(ConfigReference, CommittedPageIsCurrent) {
  const std::string path = std::string(NAVION_SOURCE_DIR) + "/docs/config.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  std::stringstream committed;
  committed << in.rdbuf();
  const std::string generated = vio::config_reference_markdown();
  std::istringstream a(committed.str()), b(generated);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(a, la));
    const bool gb = static_cast<bool>(std::getline(b, lb));
    if (!ga && !gb) break;
    if (!ga || !gb || la != lb) {
      ADD_FAILURE() << path << " is not current (cmake --build <build> --target config_doc)"
                    << "; first difference at line " << line << ":\n  committed: " << la
                    << "\n  generated: " << lb;
      return;
    }
  }
}

}  // namespace
