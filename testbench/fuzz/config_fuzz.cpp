// libFuzzer target: the configuration loader (load_vio_config). Any input
// either loads, with every numeric key inside its range and the cross-field
// rules holding, or is refused with a ParamError; nothing else may escape.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

#include "navion/golden/vio/config.h"
#include "navion/golden/vio/config_reference.h"

namespace {

const std::string& scratch() {
  static const std::string path = "/tmp/navion_config_fuzz_" + std::to_string(::getpid()) + ".yaml";
  return path;
}

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "config_fuzz: %s\n", why.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  navion::golden::vio::VioConfig c;
  try {
    c = navion::golden::vio::load_vio_config(scratch());
  } catch (const navion::golden::ParamError&) {
    return 0;
  }
  for (const navion::golden::FieldInfo& f : navion::golden::vio::config_fields(c)) {
    if (!f.has_range) continue;
    const double v = std::strtod(f.value.c_str(), nullptr);
    if (!(v >= f.range.min && v <= f.range.max))
      fail("loaded " + f.key + " = " + f.value + " outside its range");
  }
  const auto& fd = c.vfe.fd;
  if (static_cast<long long>(fd.max_candidates) <
      static_cast<long long>(fd.grid_cols) * fd.grid_rows)
    fail("loaded fd.max_candidates below one per grid cell");
  if (c.vfe.ft.window % 2 != 1) fail("loaded an even ft.window");
  return 0;
}
