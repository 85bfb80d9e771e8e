// Timestamps are integer nanoseconds everywhere; this prints them.
#pragma once

#include <cstdint>
#include <string>

namespace navion {

// Seconds with all nine decimals, exactly: 1403636579763555584 ns gives
// "1403636579.763555584".
std::string format_seconds(std::int64_t t_ns);

}  // namespace navion
