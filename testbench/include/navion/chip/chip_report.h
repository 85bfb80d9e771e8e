// The chip's figures measured in the chip top (navion chip-report): from a
// `navion run --chip rtl` (its metrics.json: the RTL's clock cycles per
// frame call, chip_cycles.h) and rtl_gen's QoR of navion_chip_top
// (chip_top.qor.json: memories, registers, critical path), next to the
// paper's figures (Suleiman et al., JSSC 2019: about 880 k cycles per
// frame on average, 71 fps at 62.5 MHz, non-keyframes 3.8x faster than
// keyframes, the back end at 32 keyframes/s at 83.3 MHz, 854 kB of SRAM:
// 439.4 kB front end, 412.6 kB back end, Table IV).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace navion::chip {

// `metrics`: a run's metrics.json with "chip_cycles"; `qor`: the top's QoR.
// Throws std::invalid_argument naming what is missing.
nlohmann::json chip_report(const nlohmann::json& metrics, const nlohmann::json& qor);

// The report as a Markdown table.
std::string chip_report_markdown(const nlohmann::json& report);

}  // namespace navion::chip
