// Stage fc, RTL: the frame-compression top's Verilated model.
#include "fc_adapter.h"
#include "fc_compress_rtl.h"

namespace navion::stages {

namespace {
struct FcRtl {
  static void compress(const std::uint8_t* px, word* out) {
    ::rtl::navion_frame_compress_top(px, out);
  }
  static std::uint64_t cycles() { return ::rtl::navion_frame_compress_top_cycles(); }
};
}  // namespace

std::shared_ptr<FrameCompressor> make_fc_rtl() { return std::make_shared<KernelFc<FcRtl>>("rtl"); }

}  // namespace navion::stages
