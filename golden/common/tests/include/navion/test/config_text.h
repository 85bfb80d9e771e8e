// Configuration texts for the tests that probe the configuration's ranges
// (golden/vio/tests/config_reference_test.cpp in process,
// testbench/tests/hostile/probe_cases.cpp through the `navion` program).
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace navion::test {

// "ft.levels", "7" -> "ft:\n  levels: 7\n".
inline std::string yaml_of(const std::string& key, const std::string& value) {
  const auto dot = key.find('.');
  return key.substr(0, dot) + ":\n  " + key.substr(dot + 1) + ": " + value + "\n";
}

// v as the text of an integer or a number key (17 significant digits).
inline std::string number_text(double v, bool integer) {
  std::ostringstream os;
  os.precision(17);
  if (integer)
    os << static_cast<long long>(v);
  else
    os << v;
  return os.str();
}

// One integer step, or one part in a million, beyond `bound` (dir -1 below,
// +1 above).
inline double beyond(double bound, double dir, bool integer) {
  if (integer) return bound + dir;
  return bound + dir * std::max(std::abs(bound) * 1e-6, 1e-300);
}

}  // namespace navion::test
