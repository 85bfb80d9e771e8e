// Stage ur, C simulation: the UR top compiled natively.
#include "ur_adapter.h"

namespace navion::stages {

namespace {
struct UrCsim {
  template <class... A>
  static void rectify(A... a) {
    navion_ur_top(a...);
  }
  static std::uint64_t cycles() { return 0; }
};
}  // namespace

std::unique_ptr<golden::vfe::RectifyStage> make_ur_csim(const StageContext& c,
                                                        std::shared_ptr<FrameCompressor> fc) {
  return std::make_unique<KernelUr<UrCsim>>(c, "csim", std::move(fc));
}

}  // namespace navion::stages
