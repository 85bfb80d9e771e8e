#include "navion/common/time.h"

#include <cstdio>

namespace navion {

std::string format_seconds(std::int64_t t_ns) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%lld.%09lld", static_cast<long long>(t_ns / 1000000000LL),
                static_cast<long long>(t_ns % 1000000000LL));
  return buf;
}

}  // namespace navion
