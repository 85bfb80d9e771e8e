// Reading a kernel's report <n>.qor.json in the co-simulation tests: the whole
// report, and the figures of one labelled loop.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace rtlgen_test {

inline nlohmann::json stats(const char* path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  nlohmann::json j;
  if (in) in >> j;
  return j;
}

struct LoopFigures {
  bool found = false;
  bool pipelined = false;
  int ii = 0;
  int depth = 0;
  std::string reason;
};

inline LoopFigures loop(const nlohmann::json& s, const std::string& name) {
  LoopFigures f;
  for (const auto& l : s.value("pipelines", nlohmann::json::array())) {
    if (l.value("name", "") != name) continue;
    f.found = true;
    f.pipelined = l.value("pipelined", false);
    f.ii = l.value("ii_achieved", 0);
    f.depth = l.value("depth", 0);
    f.reason = l.value("reason", "");
  }
  return f;
}

}  // namespace rtlgen_test
