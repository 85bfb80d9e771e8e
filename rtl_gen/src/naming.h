// Verilog identifiers from C++ names: legal characters, no keywords, unique.
#pragma once

#include <initializer_list>
#include <set>
#include <string>

namespace rtlgen {

// A legal Verilog-2005 identifier for a C++ or LLVM name ("x.y" -> "x_y",
// "reg" -> "reg_", "" -> fallback).
std::string verilogIdentifier(const std::string& name, const std::string& fallback = "v");

// The signals of a stream port <s>: <s>_data, <s>_valid, <s>_ready.
inline constexpr std::initializer_list<const char*> kStreamSuffixes = {"", "_data", "_valid",
                                                                       "_ready"};

// Hands out identifiers that are unique within one module.
class NameTable {
 public:
  std::string unique(const std::string& wanted);
  // The first of base, base_1, base_2, ... for which no base + suffix is
  // taken (include "" for the base itself); reserves them all.
  std::string uniqueFamily(const std::string& base, std::initializer_list<const char*> suffixes);
  void reserve(const std::string& name) { used_.insert(name); }
  bool has(const std::string& name) const { return used_.count(name) != 0; }

 private:
  std::set<std::string> used_;
};

}  // namespace rtlgen
