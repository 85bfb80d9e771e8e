// Stage sm, RTL: the Verilated model of the full-size SM top.
#include "sm_adapter.h"
#include "sm_match_rtl.h"

namespace navion::stages {

namespace {
struct SmRtl {
  template <class... A>
  static void match(A... a) {
    ::rtl::navion_sm_top(a...);
  }
  static std::uint64_t cycles() { return ::rtl::navion_sm_top_cycles(); }
};
}  // namespace

std::unique_ptr<golden::vfe::MatchStage> make_sm_rtl(const StageContext& c,
                                                     std::shared_ptr<FrameCompressor> fc) {
  return std::make_unique<KernelSm<SmRtl>>(c, "rtl", std::move(fc));
}

}  // namespace navion::stages
