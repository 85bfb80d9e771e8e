// Stage ife, RTL: the Verilated model of the IFE top (ife_preintegrate_rtl, the
// model hls/ife's cosim test builds, bit-exact with the C-sim there)
// computes the keyframe interval the back end takes, with its clock cycles.
// The tracking-rate prediction of the frames between keyframes reads the
// interval so far from the C-sim of the same top (the same bits; a full RTL
// call per frame would multiply the simulation time).
#include "ife_adapter.h"
#include "ife_preintegrate_rtl.h"

namespace navion::stages {

namespace {
struct IfeRtl {
  template <class... A>
  static void call(A... a) {
    ::rtl::navion_ife_preintegrate_top(a...);
  }
  static std::uint64_t cycles() { return ::rtl::navion_ife_preintegrate_top_cycles(); }
};
}  // namespace

std::unique_ptr<golden::ife::PreintegrationStage> make_ife_rtl(const golden::ife::ImuParams& p) {
  return std::make_unique<KernelIfe<IfeRtl, IfeCsim>>(p, "rtl");
}

}  // namespace navion::stages
