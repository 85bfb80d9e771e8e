// Stage be, RTL: the Verilated models of the BE tops (be_linearize_rtl,
// be_step_rtl, be_retract_rtl, be_marginalize_rtl, be_predict_rtl of
// hls/be, bit-exact with their C simulation in the cosim tests) run
// the back end of be_adapter.h, each call adding its clock cycles. The
// triangulation of the map points (the landmarks marginalization removes
// and the window's at the end: output only, no state of the back end reads
// them) stays on the C simulation of the vision factor top, the same bits;
// its model is large and it would run once per map point. With
// -DNAVION_BE_RTL_MODULE=ON the back end as one module (be_module_rtl, the
// design the gate count is of) runs every phase instead of the five tops.
#include "be_adapter.h"
#if defined(NAVION_STAGES_RTL_BE_MODULE)
#include "be_module_rtl.h"
#else
#include "be_linearize_rtl.h"
#include "be_marginalize_rtl.h"
#include "be_predict_rtl.h"
#include "be_retract_rtl.h"
#include "be_step_rtl.h"
#endif

namespace navion::stages {

namespace {
#if defined(NAVION_STAGES_RTL_BE_MODULE)
// -DNAVION_BE_RTL_MODULE=ON: every call is one phase of the back end as one
// module (hls/be/tops/be_module_top.cpp), with the arguments of its top; the
// ports a phase does not use get null pointers (its FSM never reads them).
// A phase's cycles are the module's for that call.
struct BeRtl {
  static constexpr const char* kName = "rtl";
  using W = tops::be_window;
  static int run(int phase, const W* w, const tops::be_track_store* t, const tops::be_camera* cam,
                 const tops::be_params* prm, const tops::be_step_params* sprm,
                 const tops::be_preint* pim, int n, int only_oldest, const tops::be_system* sys,
                 tops::be_system* work, const double* dx, int* rep, double* val) {
    return ::rtl::navion_be_module_top(
        phase, const_cast<W*>(w), const_cast<tops::be_track_store*>(t), cam, prm, sprm, pim, n,
        only_oldest, const_cast<tops::be_system*>(sys), work, const_cast<double*>(dx), rep, val);
  }
  static void linearize(const W* w, const tops::be_track_store* t, const tops::be_camera* cam,
                        const tops::be_params* prm, int only_oldest, tops::be_system* sys, int* rep,
                        double* cost) {
    run(tops::kBePhaseLinearize, w, t, cam, prm, nullptr, nullptr, 0, only_oldest, sys, nullptr,
        nullptr, rep, cost);
  }
  static void step(const tops::be_system* sys, tops::be_system* work, int n,
                   const tops::be_step_params* sprm, double* dx, int* rep, double* val) {
    run(tops::kBePhaseStep, nullptr, nullptr, nullptr, nullptr, sprm, nullptr, n, 0, sys, work, dx,
        rep, val);
  }
  static void retract(W* w, const double* dx) {
    run(tops::kBePhaseRetract, w, nullptr, nullptr, nullptr, nullptr, nullptr, 0, 0, nullptr,
        nullptr, dx, nullptr, nullptr);
  }
  static void marginalize(W* w, tops::be_track_store* t, tops::be_system* sys, int* rep) {
    run(tops::kBePhaseMarginalize, w, t, nullptr, nullptr, nullptr, nullptr, 0, 0, sys, nullptr,
        nullptr, rep, nullptr);
  }
  static int predict(W* w, const tops::be_preint* pim, const tops::be_params* prm) {
    return run(tops::kBePhasePredict, w, nullptr, nullptr, prm, nullptr, pim, 0, 0, nullptr,
               nullptr, nullptr, nullptr, nullptr);
  }
  template <class... A>
  static void vision(A... a) {
    navion_be_vision_factor_top(a...);
  }
  static std::uint64_t linearize_cycles() { return ::rtl::navion_be_module_top_cycles(); }
  static std::uint64_t step_cycles() { return ::rtl::navion_be_module_top_cycles(); }
  static std::uint64_t retract_cycles() { return ::rtl::navion_be_module_top_cycles(); }
  static std::uint64_t marginalize_cycles() { return ::rtl::navion_be_module_top_cycles(); }
  static std::uint64_t predict_cycles() { return ::rtl::navion_be_module_top_cycles(); }
};
#else
struct BeRtl {
  static constexpr const char* kName = "rtl";
  template <class... A>
  static void linearize(A... a) {
    ::rtl::navion_be_linearize_top(a...);
  }
  template <class... A>
  static void step(A... a) {
    ::rtl::navion_be_step_top(a...);
  }
  template <class... A>
  static void retract(A... a) {
    ::rtl::navion_be_retract_top(a...);
  }
  template <class... A>
  static void marginalize(A... a) {
    ::rtl::navion_be_marginalize_top(a...);
  }
  template <class... A>
  static int predict(A... a) {
    return ::rtl::navion_be_predict_top(a...);
  }
  template <class... A>
  static void vision(A... a) {
    navion_be_vision_factor_top(a...);
  }
  static std::uint64_t linearize_cycles() { return ::rtl::navion_be_linearize_top_cycles(); }
  static std::uint64_t step_cycles() { return ::rtl::navion_be_step_top_cycles(); }
  static std::uint64_t retract_cycles() { return ::rtl::navion_be_retract_top_cycles(); }
  static std::uint64_t marginalize_cycles() { return ::rtl::navion_be_marginalize_top_cycles(); }
  static std::uint64_t predict_cycles() { return ::rtl::navion_be_predict_top_cycles(); }
};
#endif
}  // namespace

std::unique_ptr<golden::be::BackEnd> make_be_rtl(const golden::be::BeParams& p,
                                                 const golden::be::VisionCamera& c, bool stereo) {
  return std::make_unique<be_adapter::KernelBackEnd<BeRtl>>(p, c, stereo);
}

}  // namespace navion::stages
