// Stage fd, C simulation: the FD tops compiled natively.
#include "fd_adapter.h"

namespace navion::stages {

namespace {
struct FdCsim {
  template <class... A>
  static int detect(A... a) {
    return navion_fd_detect_top(a...);
  }
  template <class... A>
  static int select(A... a) {
    return navion_fd_select_top(a...);
  }
  template <class... A>
  static void refine(A... a) {
    navion_fd_refine_top(a...);
  }
  static std::uint64_t detect_cycles() { return 0; }
  static std::uint64_t refine_cycles() { return 0; }
  static std::uint64_t select_cycles() { return 0; }
};
}  // namespace

std::unique_ptr<golden::vfe::DetectStage> make_fd_csim(const StageContext& c) {
  return std::make_unique<KernelFd<FdCsim>>(c, "csim");
}

}  // namespace navion::stages
