// Stage ur, RTL: the Verilated model of the full-size UR top.
#include "ur_adapter.h"
#include "ur_remap_rtl.h"

namespace navion::stages {

namespace {
struct UrRtl {
  template <class... A>
  static void rectify(A... a) {
    ::rtl::navion_ur_top(a...);
  }
  static std::uint64_t cycles() { return ::rtl::navion_ur_top_cycles(); }
};
}  // namespace

std::unique_ptr<golden::vfe::RectifyStage> make_ur_rtl(const StageContext& c,
                                                       std::shared_ptr<FrameCompressor> fc) {
  return std::make_unique<KernelUr<UrRtl>>(c, "rtl", std::move(fc));
}

}  // namespace navion::stages
