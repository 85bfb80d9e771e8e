// Reading the figures rtl_gen writes next to each generated module.
#pragma once

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace navion::cosim {

struct ModuleFigures {
  int states = 0;
  std::uint64_t register_bits = 0;
  std::uint64_t memory_bits = 0;
};

inline ModuleFigures read_stats(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the rtl_gen statistics");
  const nlohmann::json j = nlohmann::json::parse(in);
  return {j.at("states").get<int>(), j.at("register_bits").get<std::uint64_t>(),
          j.at("memory_bits").get<std::uint64_t>()};
}

}  // namespace navion::cosim
