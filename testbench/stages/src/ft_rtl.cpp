// Stage ft, RTL: the Verilated models of the full-size FT tops.
#include "ft_adapter.h"
#include "ft_pyramid_rtl.h"
#include "ft_track_rtl.h"

namespace navion::stages {

namespace {
struct FtRtl {
  template <class... A>
  static void pyramid(A... a) {
    ::rtl::navion_ft_pyramid_top(a...);
  }
  template <class... A>
  static void track(A... a) {
    ::rtl::navion_ft_track_top(a...);
  }
  static std::uint64_t pyramid_cycles() { return ::rtl::navion_ft_pyramid_top_cycles(); }
  static std::uint64_t track_cycles() { return ::rtl::navion_ft_track_top_cycles(); }
};
}  // namespace

std::unique_ptr<golden::vfe::TrackStage> make_ft_rtl(const StageContext& c) {
  return std::make_unique<KernelFt<FtRtl>>(c, "rtl");
}

}  // namespace navion::stages
