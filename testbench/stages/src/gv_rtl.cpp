// Stage gv, RTL: the Verilated models of the GV tops (full size: 200
// matches, 100 iterations; the same models the cosim tests use).
#include "gv_adapter.h"
#include "gv_mono_rtl.h"
#include "gv_stereo_rtl.h"

namespace navion::stages {

namespace {
struct GvRtl {
  template <class... A>
  static void mono(A... a) {
    ::rtl::navion_gv_mono_top(a...);
  }
  template <class... A>
  static void stereo(A... a) {
    ::rtl::navion_gv_stereo_top(a...);
  }
  static std::uint64_t mono_cycles() { return ::rtl::navion_gv_mono_top_cycles(); }
  static std::uint64_t stereo_cycles() { return ::rtl::navion_gv_stereo_top_cycles(); }
};
}  // namespace

std::unique_ptr<golden::vfe::VerifyStage> make_gv_rtl(const StageContext& c) {
  return std::make_unique<KernelGv<GvRtl>>(c, "rtl");
}

}  // namespace navion::stages
