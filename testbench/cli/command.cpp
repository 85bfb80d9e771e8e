#include "command.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace navion::cli {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}

}  // namespace

bool register_command(Command command) {
  registry().push_back(std::move(command));
  std::sort(registry().begin(), registry().end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  return true;
}

const std::vector<Command>& commands() { return registry(); }

namespace {
std::vector<std::string>& argv_store() {
  static std::vector<std::string> v;
  return v;
}
}  // namespace

namespace {
std::string shown(const std::string& s) {
  return s.size() <= 40 ? s : s.substr(0, 32) + "... (" + std::to_string(s.size()) + " characters)";
}
std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

CLI::Validator number_in(double lo, double hi, const std::string& unit) {
  const std::string range = "[" + num(lo) + ", " + num(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
          return "'" + shown(s) + "' is not a number in " + range;
        if (!(v >= lo && v <= hi)) return "'" + shown(s) + "' is outside " + range;
        return "";
      },
      "in " + range);
}

CLI::Validator unsigned_integer(std::uint64_t max) {
  const std::string range = "an integer in [0, " + std::to_string(max) + "]";
  return CLI::Validator(
      [max, range](std::string& s) -> std::string {
        const bool digits =
            !s.empty() && s.size() <= 20 &&
            std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits) return "'" + shown(s) + "' is not " + range;
        errno = 0;
        const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
        if (errno == ERANGE || v > max) return "'" + shown(s) + "' is not " + range;
        return "";
      },
      range);
}

void set_command_line(int argc, char** argv) { argv_store().assign(argv, argv + argc); }
const std::vector<std::string>& command_line() { return argv_store(); }

}  // namespace navion::cli
