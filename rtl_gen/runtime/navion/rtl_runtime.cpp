#include "navion/rtl_runtime.h"

#include <cstdio>
#include <cstdlib>

namespace navion::rtl {

std::uint64_t max_cycles() {
  static const std::uint64_t limit = [] {
    const char* env = std::getenv("NAVION_RTL_MAX_CYCLES");
    return env ? std::strtoull(env, nullptr, 10) : (std::uint64_t(1) << 40);
  }();
  return limit;
}

std::uint64_t deadlock_cycles() {
  static const std::uint64_t limit = [] {
    const char* env = std::getenv("NAVION_RTL_DEADLOCK_CYCLES");
    const std::uint64_t v = env ? std::strtoull(env, nullptr, 10) : 64;
    return v < 2 ? std::uint64_t(2) : v;
  }();
  return limit;
}

void cycle_limit_exceeded(const char* top, std::uint64_t cycles) {
  std::fprintf(
      stderr,
      "rtl::%s: no done after %llu cycles (NAVION_RTL_MAX_CYCLES); the kernel does not terminate\n",
      top, static_cast<unsigned long long>(cycles));
  std::abort();
}

}  // namespace navion::rtl
