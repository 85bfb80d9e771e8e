// Stage ft, C simulation: the FT tops compiled natively.
#include "ft_adapter.h"

namespace navion::stages {

namespace {
struct FtCsim {
  template <class... A>
  static void pyramid(A... a) {
    navion_ft_pyramid_top(a...);
  }
  template <class... A>
  static void track(A... a) {
    navion_ft_track_top(a...);
  }
  static std::uint64_t pyramid_cycles() { return 0; }
  static std::uint64_t track_cycles() { return 0; }
};
}  // namespace

std::unique_ptr<golden::vfe::TrackStage> make_ft_csim(const StageContext& c) {
  return std::make_unique<KernelFt<FtCsim>>(c, "csim");
}

}  // namespace navion::stages
