#include "navion/fc/fc_decompress.h"
#include "navion/fc/fc_tops.h"

using namespace navion::tops;

extern "C" void navion_frame_decompress_top(const navion::kernels::fc::word blocks[kFrameBlocks],
                                            std::uint8_t pixels[kFrameRows * kFrameCols]) {
  navion::kernels::decompress_frame<kFrameRows, kFrameCols>(blocks, pixels);
}
