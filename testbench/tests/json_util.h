// Reading a JSON file in the testbench tests: the parsed document, or a
// test failure naming the file when it is missing or does not parse.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace navion::test {

inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot open");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw std::runtime_error(p.string() + ": not valid JSON");
  return j;
}

}  // namespace navion::test
