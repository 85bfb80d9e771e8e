// Stage fd, RTL: the Verilated models of the full-size FD tops (detection,
// selection and the subpixel refinement), their cycles counted.
#include "fd_adapter.h"
#include "fd_detect_rtl.h"
#include "fd_refine_rtl.h"
#include "fd_select_rtl.h"

namespace navion::stages {

namespace {
struct FdRtl {
  template <class... A>
  static int detect(A... a) {
    return ::rtl::navion_fd_detect_top(a...);
  }
  template <class... A>
  static int select(A... a) {
    return ::rtl::navion_fd_select_top(a...);
  }
  template <class... A>
  static void refine(A... a) {
    ::rtl::navion_fd_refine_top(a...);
  }
  static std::uint64_t refine_cycles() { return ::rtl::navion_fd_refine_top_cycles(); }
  static std::uint64_t detect_cycles() { return ::rtl::navion_fd_detect_top_cycles(); }
  static std::uint64_t select_cycles() { return ::rtl::navion_fd_select_top_cycles(); }
};
}  // namespace

std::unique_ptr<golden::vfe::DetectStage> make_fd_rtl(const StageContext& c) {
  return std::make_unique<KernelFd<FdRtl>>(c, "rtl");
}

}  // namespace navion::stages
