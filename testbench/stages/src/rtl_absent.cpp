// Built when the full-size RTL models are not linked in (NAVION_RTL_STAGES
// off, a sanitizer build or a compiler other than clang): asking for an RTL
// stage is an error that says how to get one. The registry refuses such a
// selection before these are reached.
#include "backend_stages.h"
#include "kernel_stages.h"

namespace navion::stages {

namespace {
[[noreturn, maybe_unused]] void absent(const char* stage) {
  throw StageError(std::string("stage ") + stage +
                   "=rtl: this navion was built without RTL stages; reconfigure with "
                   "-DNAVION_RTL_STAGES=ON (clang, without NAVION_SANITIZE)");
}
}  // namespace

#if !defined(NAVION_STAGES_RTL_FULL)
std::shared_ptr<FrameCompressor> make_fc_rtl() { absent("fc"); }
std::unique_ptr<golden::vfe::TrackStage> make_ft_rtl(const StageContext&) { absent("ft"); }
std::unique_ptr<golden::vfe::DetectStage> make_fd_rtl(const StageContext&) { absent("fd"); }
std::unique_ptr<golden::vfe::RectifyStage> make_ur_rtl(const StageContext&,
                                                       std::shared_ptr<FrameCompressor>) {
  absent("ur");
}
std::unique_ptr<golden::vfe::MatchStage> make_sm_rtl(const StageContext&,
                                                     std::shared_ptr<FrameCompressor>) {
  absent("sm");
}
#endif
#if !defined(NAVION_STAGES_RTL_BE)
std::unique_ptr<golden::be::BackEnd> make_be_rtl(const golden::be::BeParams&,
                                                 const golden::be::VisionCamera&, bool) {
  throw StageError(
      "stage be=rtl: this navion was built without the BE tops' RTL models; reconfigure with "
      "-DNAVION_BE_WINDOW_RTL=ON (clang, without NAVION_SANITIZE)");
}
#endif
#if !defined(NAVION_STAGES_RTL_GV)
std::unique_ptr<golden::vfe::VerifyStage> make_gv_rtl(const StageContext&) { absent("gv"); }
#endif

}  // namespace navion::stages
