// The host side of the chip's register map (hls/chip, chip_registers.def):
// a configuration (VioConfig, the rig's Calibration and the stereo
// rectification derived from both) turned into the writes of the chip's
// configuration port, each value encoded in its register's format, and
// register words decoded back into the fields they cover. Also the
// Markdown page of the map (docs/chip/register_map.md) and the CSV of a
// list of writes (`navion regmap`).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "navion/chip/chip_regmap.h"
#include "navion/common/calibration.h"
#include "navion/golden/vfe/rectify.h"
#include "navion/golden/vio/config.h"

namespace navion::chip {

// One port word per register, indexed like kRegs.
using RegisterWords = std::array<std::uint32_t, kRegCount>;

struct RegisterWrite {
  int index = 0;           // register (kRegs[index])
  std::uint32_t addr = 0;  // its word address
  std::uint32_t data = 0;  // the port word
  double value = 0;        // the field's value the word encodes (before rounding)
};

// Everything the registers describe.
struct ChipSettings {
  golden::vio::VioConfig config;
  Calibration calibration;
  golden::vfe::StereoRectification rect;
};

// The settings the chip runs with, as the golden pipeline derives them: the
// configuration with the calibration's IMU noise and rate when
// vio.imu_noise_from_dataset, and stereo_rectify of the calibration's
// cameras (in the IMU frame) with vfe.ur.
ChipSettings chip_settings(const golden::vio::VioConfig& config, const Calibration& calibration);

// One write per RW register, in address order. A value that does not fit
// its register is a std::invalid_argument naming the field, the value, the
// register and its range.
std::vector<RegisterWrite> register_writes(const ChipSettings& settings);
std::vector<RegisterWrite> register_writes(const golden::vio::VioConfig& config,
                                           const Calibration& calibration);

// The register file after the writes, from `start` (the reset values).
RegisterWords apply_writes(const std::vector<RegisterWrite>& writes,
                           const RegisterWords& start = kRegReset);

// Sets every field a register covers from its word (cam1's frame size from
// FRAME_COLS/FRAME_ROWS, the rectified camera matrices from the RECT
// registers); the other fields keep their values.
void decode_registers(const RegisterWords& words, ChipSettings& settings);

// A field's value by name (an enumeration's index, bools 0 or 1); a
// std::invalid_argument for a name the settings do not have.
double field_value(const ChipSettings& settings, const std::string& field);

// Every field of a configuration and calibration by name (the VioConfig
// paths and calib.* / rect.* of chip_registers.def).
std::vector<std::string> settings_field_names();

// Whether chip_registers.def lists the field as one the chip does not take
// (its NAVION_HOST_FIELD patterns, '*' any run of characters).
bool host_only_field(const std::string& field);

// The writes as CSV: address,register,data,value,chip_value,field (one line
// per write after a header; chip_value is the value the word stands for).
std::string register_writes_csv(const std::vector<RegisterWrite>& writes);

// docs/chip/register_map.md.
std::string register_map_markdown();

// Register name, format and number texts of the page and the CSV.
std::string format_name(const reg_info& r);  // uint2, sint8, ufix<16,4>, f32
std::string shortest(double v);              // shortest text that reads back as v

}  // namespace navion::chip
