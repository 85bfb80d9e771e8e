// Stage fc, C simulation: the frame-compression top compiled natively.
#include "fc_adapter.h"

namespace navion::stages {

namespace {
struct FcCsim {
  static void compress(const std::uint8_t* px, word* out) { navion_frame_compress_top(px, out); }
  static std::uint64_t cycles() { return 0; }
};
}  // namespace

std::shared_ptr<FrameCompressor> make_fc_csim() {
  return std::make_shared<KernelFc<FcCsim>>("csim");
}

}  // namespace navion::stages
