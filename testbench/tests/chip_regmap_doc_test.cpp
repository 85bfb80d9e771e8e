// docs/chip/register_map.md is the page the register map's table gives
// today (navion::chip::register_map_markdown); regenerate it with
// `cmake --build <build> --target chip_regmap_doc`.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "navion/chip/register_writes.h"

namespace {

TEST(ChipRegmapDoc, CommittedPageIsCurrent) {
  const std::string path = std::string(NAVION_SOURCE_DIR) + "/docs/chip/register_map.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  std::stringstream committed;
  committed << in.rdbuf();
  const std::string generated = navion::chip::register_map_markdown();
  if (committed.str() == generated) return;
  std::istringstream a(committed.str()), b(generated);
  std::string la, lb;
  int line = 0;
  while (true) {
    ++line;
    const bool ga = static_cast<bool>(std::getline(a, la));
    const bool gb = static_cast<bool>(std::getline(b, lb));
    if (!ga && !gb) break;
    if (!ga || !gb || la != lb) {
      ADD_FAILURE() << path << " is not current (cmake --build <build> --target chip_regmap_doc)"
                    << "; first difference at line " << line << ":\n  committed: " << la
                    << "\n  generated: " << lb;
      return;
    }
  }
}

}  // namespace
