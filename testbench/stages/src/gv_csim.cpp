// Stage gv, C simulation: the GV tops compiled natively.
#include "gv_adapter.h"

namespace navion::stages {

namespace {
struct GvCsim {
  template <class... A>
  static void mono(A... a) {
    navion_gv_mono_top(a...);
  }
  template <class... A>
  static void stereo(A... a) {
    navion_gv_stereo_top(a...);
  }
  static std::uint64_t mono_cycles() { return 0; }
  static std::uint64_t stereo_cycles() { return 0; }
};
}  // namespace

std::unique_ptr<golden::vfe::VerifyStage> make_gv_csim(const StageContext& c) {
  return std::make_unique<KernelGv<GvCsim>>(c, "csim");
}

}  // namespace navion::stages
