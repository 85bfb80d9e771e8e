// Synthesizable entry point of the chip's configuration port
// (tops/chip_config_top.cpp): the register file of the register map
// (chip_regmap.h), held by the top across calls, one access per call
// (chip_config.h). The RTL wrapper generated for it has the same signature.
#pragma once

#include <cstdint>

#include "navion/chip/chip_config.h"

// write != 0: write `data` at word address `addr`; else read it. *rdata: the
// register after the access. Returns a navion::chip::cfg_response.
extern "C" int navion_chip_config_top(int write, std::uint32_t addr, std::uint32_t data,
                                      std::uint32_t* rdata);
