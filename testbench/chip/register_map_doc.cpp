// docs/chip/register_map.md from chip_registers.def (through chip_regmap.h).
#include <cstdio>
#include <sstream>

#include "navion/chip/register_writes.h"

namespace navion::chip {

namespace {

const char* access_name(reg_access a) {
  switch (a) {
    case reg_access::kRW:
      return "RW";
    case reg_access::kRO:
      return "RO";
    case reg_access::kW1C:
      return "W1C";
    case reg_access::kWO:
      return "WO";
  }
  return "?";
}

std::string hex(std::uint32_t v, int digits) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*X", digits, static_cast<unsigned>(v));
  return b;
}

// Integers in hex when they are bit patterns (32-bit chip registers).
std::string value_text(const reg_info& r, double v) {
  if (r.kind == reg_kind::kUINT && r.width == 32 && r.field[0] == '\0')
    return hex(static_cast<std::uint32_t>(v), 8);
  return shortest(v);
}

// A table cell: '|' escaped.
std::string cell(const char* s) {
  std::string out;
  for (; *s != 0; ++s) {
    if (*s == '|') out += '\\';
    out += *s;
  }
  return out;
}

}  // namespace

std::string register_map_markdown() {
  std::ostringstream os;
  os << "# Chip register map\n\n"
     << "<!-- Generated from hls/chip/include/navion/chip/chip_registers.def by\n"
     << "     `navion regmap --markdown docs/chip/register_map.md` (CMake target\n"
     << "     chip_regmap_doc); navion_chip_regmap_doc_test fails when it is not current. -->\n\n"
     << "The chip's programmable parameters on its 32-bit configuration port: " << kRegCount
     << " registers holding " << kRegBits << " bits, at word addresses 0x000-"
     << hex(kAddrWords - 1, 3).substr(2) << " (" << kAddrBits
     << " address bits; the others and the holes are unknown addresses). "
     << "One table, `hls/chip/include/navion/chip/chip_registers.def`, gives this page, "
     << "the constants of `chip_regmap.h`, the configuration-port kernel "
     << "`navion_chip_config_top` ([hls/chip](../../hls/chip/README.md)) and the host's "
     << "encoder (`testbench/chip`, `navion regmap`). REGMAP_HASH reads " << hex(kRegmapHash, 8)
     << " for this table.\n\n"
     << "Formats: `uintN` unsigned integer of N bits; `sintN` signed; `ufix<W,I>` / "
     << "`sfix<W,I>` fixed point of W bits, I of them integer bits (value = raw x 2^(I-W), "
     << "as `navion::fixed`; the host rounds to nearest, halves away from zero); `f32` IEEE "
     << "binary32 (rounded to nearest even; -0 is written as +0). On the port, unsigned "
     << "words are zero-extended, signed ones sign-extended.\n\n"
     << "Access: RW read and write; RO read only (a write is rejected); W1C written ones "
     << "clear bits; WO a strobe that reads 0. A write to an unknown address, to a RO "
     << "register or of a value outside the range is rejected: the register keeps its "
     << "value, the response says why, ERR_STATUS records it (sticky) and ERR_ADDR / "
     << "ERR_DATA hold the first rejected access since ERR_STATUS was clear. "
     << "Reset: the golden defaults (the chip's maximum configuration, paper Table III) "
     << "and the EuRoC calibration; `reset word` is the port word.\n\n"
     << "Fields: the `navion run --config` paths of `VioConfig`; `calib.*` the rig's "
     << "`Calibration` (sensor.yaml); `rect.*` the stereo rectification the host derives "
     << "from both (`stereo_rectify`).\n";
  for (const block_info& b : kBlocks) {
    os << "\n## " << b.title << "\n\n"
       << "Block " << b.id << ", from " << hex(b.base, 3) << ".\n\n"
       << "| address | name | access | width | format | reset | reset word | range | field | "
          "description |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < kRegCount; ++i) {
      const reg_info& r = kRegs[i];
      if (r.block != b.block) continue;
      const std::uint32_t word = kRegReset[static_cast<std::size_t>(i)];
      const std::string reset = i == reg::REGMAP_HASH ? hex(word, 8) : value_text(r, r.reset);
      os << "| " << hex(r.addr, 3) << " | " << r.name << " | " << access_name(r.access) << " | "
         << r.width << " | " << format_name(r) << " | " << reset << " | " << hex(word, 8) << " | "
         << value_text(r, r.min) << " .. " << value_text(r, r.max) << " | "
         << (r.field[0] != '\0' ? "`" + std::string(r.field) + "`" : std::string("-")) << " | "
         << cell(r.desc) << " |\n";
    }
  }
  os << "\n## Configuration fields the chip does not take\n\n"
     << "| field | why |\n|---|---|\n";
  for (const host_field_info& h : kHostFields)
    os << "| `" << h.field << "` | " << cell(h.why) << " |\n";
  return os.str();
}

}  // namespace navion::chip
