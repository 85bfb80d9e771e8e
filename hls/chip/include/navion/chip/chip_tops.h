// Synthesizable entry points of the chip level. The configuration port
// (tops/chip_config_top.cpp): the register file of the register map
// (chip_regmap.h), held by the top across calls, one access per call
// (chip_config.h). The point geometry (tops/chip_geometry_top.cpp,
// chip_geometry.h). The RTL wrappers generated for them have the same
// signatures.
#pragma once

#include <cstdint>

#include "navion/chip/chip_config.h"
#include "navion/chip/chip_geometry.h"

// write != 0: write `data` at word address `addr`; else read it. *rdata: the
// register after the access. Returns a navion::chip::cfg_response.
extern "C" int navion_chip_config_top(int write, std::uint32_t addr, std::uint32_t data,
                                      std::uint32_t* rdata);

// One navion::kernels::chip::geom_op on the first n points of in[]: out[3 k
// .. 3 k + 2] and flag[k] (normalize: xn, yn, 0; bearing: the unit vector;
// predict: the pixel, 0, flag 1 or 0 kept; rectify: the rectified pixel, 0;
// flag 1), stereo: sp[k] and flag[k] = its status. Returns n; 0 (nothing
// written) for an unknown op or n outside 0 .. kGeomMaxPoints.
extern "C" int navion_chip_geometry_top(
    int op, int n, const navion::kernels::chip::geom_params* prm,
    const navion::kernels::chip::geom_point in[navion::kernels::chip::kGeomMaxPoints],
    double out[3 * navion::kernels::chip::kGeomMaxPoints],
    int flag[navion::kernels::chip::kGeomMaxPoints],
    navion::kernels::chip::geom_stereo_point sp[navion::kernels::chip::kGeomMaxPoints]);
