// Stage ife, C simulation: the IFE top compiled natively.
#include "ife_adapter.h"

namespace navion::stages {

std::unique_ptr<golden::ife::PreintegrationStage> make_ife_csim(const golden::ife::ImuParams& p) {
  return std::make_unique<KernelIfe<IfeCsim, IfeCsim>>(p, "csim");
}

}  // namespace navion::stages

#if !defined(NAVION_STAGES_RTL_IFE)
namespace navion::stages {
// Without the IFE's Verilated model (NAVION_RTL_STAGES off, a sanitizer
// build or a compiler other than clang); the registry refuses ife=rtl first.
std::unique_ptr<golden::ife::PreintegrationStage> make_ife_rtl(const golden::ife::ImuParams&) {
  throw StageError(
      "stage ife=rtl: this navion was built without the IFE's RTL model; reconfigure with "
      "-DNAVION_RTL_STAGES=ON (clang, without NAVION_SANITIZE)");
}
}  // namespace navion::stages
#endif
