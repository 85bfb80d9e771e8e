// Stage sm, C simulation: the SM top compiled natively.
#include "sm_adapter.h"

namespace navion::stages {

namespace {
struct SmCsim {
  template <class... A>
  static void match(A... a) {
    navion_sm_top(a...);
  }
  static std::uint64_t cycles() { return 0; }
};
}  // namespace

std::unique_ptr<golden::vfe::MatchStage> make_sm_csim(const StageContext& c,
                                                      std::shared_ptr<FrameCompressor> fc) {
  return std::make_unique<KernelSm<SmCsim>>(c, "csim", std::move(fc));
}

}  // namespace navion::stages
