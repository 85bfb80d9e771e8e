#include "navion/fc/fc_compress.h"
#include "navion/fc/fc_tops.h"

using namespace navion::tops;

extern "C" void navion_frame_compress_top(const std::uint8_t pixels[kFrameRows * kFrameCols],
                                          navion::kernels::fc::word blocks[kFrameBlocks]) {
  navion::kernels::compress_frame<kFrameRows, kFrameCols>(pixels, blocks);
}
