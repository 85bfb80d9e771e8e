// Synthesizable entry points of frame compression for one 752 x 480 frame
// (tops/fc_compress_top.cpp, tops/fc_decompress_top.cpp). The RTL wrapper
// generated for these tops has the same signatures.
#pragma once

#include <cstdint>

#include "navion/fc/fc_config.h"
#include "navion/fc/fc_format.h"

// pixels: raster order, 8 bits; blocks: one packed word per 4x4 block, block
// rows in raster order (format in navion/fc/fc_format.h).
extern "C" void navion_frame_compress_top(
    const std::uint8_t pixels[navion::tops::kFrameRows * navion::tops::kFrameCols],
    navion::kernels::fc::word blocks[navion::tops::kFrameBlocks]);
extern "C" void navion_frame_decompress_top(
    const navion::kernels::fc::word blocks[navion::tops::kFrameBlocks],
    std::uint8_t pixels[navion::tops::kFrameRows * navion::tops::kFrameCols]);
