// Stage be, RTL: the Verilated models of the BE tops (be_linearize_rtl,
// be_step_rtl, be_retract_rtl, be_marginalize_rtl, be_predict_rtl of
// hls/tests/be, bit-exact with their C simulation in the cosim tests) run
// the back end of be_adapter.h, each call adding its clock cycles. The
// triangulation of the map points (the landmarks marginalization removes
// and the window's at the end: output only, no state of the back end reads
// them) stays on the C simulation of the vision factor top, the same bits;
// its model is large and it would run once per map point.
#include "be_adapter.h"
#include "be_linearize_rtl.h"
#include "be_marginalize_rtl.h"
#include "be_predict_rtl.h"
#include "be_retract_rtl.h"
#include "be_step_rtl.h"

namespace navion::stages {

namespace {
struct BeRtl {
  static constexpr const char* kName = "rtl";
  template <class... A>
  static void linearize(A... a) { ::rtl::navion_be_linearize_top(a...); }
  template <class... A>
  static void step(A... a) { ::rtl::navion_be_step_top(a...); }
  template <class... A>
  static void retract(A... a) { ::rtl::navion_be_retract_top(a...); }
  template <class... A>
  static void marginalize(A... a) { ::rtl::navion_be_marginalize_top(a...); }
  template <class... A>
  static int predict(A... a) { return ::rtl::navion_be_predict_top(a...); }
  template <class... A>
  static void vision(A... a) { navion_be_vision_factor_top(a...); }
  static std::uint64_t linearize_cycles() { return ::rtl::navion_be_linearize_top_cycles(); }
  static std::uint64_t step_cycles() { return ::rtl::navion_be_step_top_cycles(); }
  static std::uint64_t retract_cycles() { return ::rtl::navion_be_retract_top_cycles(); }
  static std::uint64_t marginalize_cycles() { return ::rtl::navion_be_marginalize_top_cycles(); }
  static std::uint64_t predict_cycles() { return ::rtl::navion_be_predict_top_cycles(); }
};
}  // namespace

std::unique_ptr<golden::be::BackEnd> make_be_rtl(const golden::be::BeParams& p, const golden::be::VisionCamera& c,
                                                 bool stereo) {
  return std::make_unique<be_adapter::KernelBackEnd<BeRtl>>(p, c, stereo);
}

}  // namespace navion::stages
