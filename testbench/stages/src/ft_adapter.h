// Stage ft through the FT tops (C-sim or RTL): navion_ft_pyramid_top builds
// the pyramid of every new frame (level 0 compressed, levels 1-2 8-bit),
// navion_ft_track_top tracks up to 200 features from the previous pyramid.
//   in   positions and gyro predictions -> lk::coord (fixed<20,12> SAT, TRN)
//   raw  lk::params_from(ft.max_iterations, ft.epsilon, ft.min_eigen,
//        ft.max_residual, ft.window) (lk_track.h gives the units)
//   out  positions to_double(); status 0..3 = golden's TrackStatus order.
//        TrackInfo's iterations / min_eigen / residual are not outputs of
//        the top and stay 0.
#pragma once

#include "kernel_stages.h"
#include "navion/ft/ft_tops.h"

namespace navion::stages {

template <class Top>
class KernelFt final : public golden::vfe::TrackStage {
 public:
  KernelFt(const StageContext& c, const char* impl)
      : TrackStage("ft", impl),
        prm_(kernels::lk::params_from(c.params.ft.max_iterations, c.params.ft.epsilon,
                                      c.params.ft.min_eigen, c.params.ft.max_residual,
                                      c.params.ft.window)) {
    require_frame(c.left, "ft", impl);
    const auto& p = c.params.ft;
    require(p.levels == tops::kFtLevels, "ft", impl, "ft.levels must be 3");
    require(p.window == tops::kFtWindow, "ft", impl, "ft.window must be 15");
    require(p.max_iterations <= tops::kFtIterations, "ft", impl, "ft.max_iterations must be <= 30");
    require(c.params.keyframe.max_features <= tops::kFtFeatures, "ft", impl,
            "keyframe.max_features must be <= 200");
    for (auto& p2 : pyr_) {
      p2.l0.resize(tops::kFtWords0);
      p2.l1.resize(tops::kFtPixels1);
      p2.l2.resize(tops::kFtPixels2);
    }
    px_.resize(tops::kFtFeatures);
    py_.resize(tops::kFtFeatures);
    qx_.resize(tops::kFtFeatures);
    qy_.resize(tops::kFtFeatures);
    st_.resize(tops::kFtFeatures);
  }

  void new_frame(const cv::Mat& left8) override {
    cur_ ^= 1;
    Pyramid& p = pyr_[cur_];
    Top::pyramid(raster(left8, scratch_), p.l0.data(), p.l1.data(), p.l2.data());
    add_cycles(Top::pyramid_cycles());
    ++stats_.calls;
  }

  void track(std::span<const cv::Point2f> prev, std::span<cv::Point2f> next,
             std::span<golden::vfe::TrackInfo> info) override {
    const Pyramid& a = pyr_[cur_ ^ 1];
    const Pyramid& b = pyr_[cur_];
    for (std::size_t first = 0; first < prev.size(); first += tops::kFtFeatures) {
      const int n = static_cast<int>(std::min<std::size_t>(tops::kFtFeatures, prev.size() - first));
      for (int i = 0; i < n; ++i) {
        px_[i] = tops::ft_coord(prev[first + i].x);
        py_[i] = tops::ft_coord(prev[first + i].y);
        qx_[i] = tops::ft_coord(next[first + i].x);
        qy_[i] = tops::ft_coord(next[first + i].y);
      }
      Top::track(a.l0.data(), a.l1.data(), a.l2.data(), b.l0.data(), b.l1.data(), b.l2.data(),
                 px_.data(), py_.data(), qx_.data(), qy_.data(), st_.data(), n, prm_.max_iterations,
                 prm_.eps2, prm_.min_eig2, prm_.max_sad);
      add_cycles(Top::track_cycles());
      for (int i = 0; i < n; ++i) {
        next[first + i] = cv::Point2f(static_cast<float>(qx_[i].to_double()),
                                      static_cast<float>(qy_[i].to_double()));
        info[first + i] = golden::vfe::TrackInfo{};
        info[first + i].status = static_cast<golden::vfe::TrackStatus>(st_[i]);
      }
    }
  }

 private:
  struct Pyramid {
    std::vector<word> l0;
    std::vector<std::uint8_t> l1, l2;
  };
  kernels::lk::params prm_;
  Pyramid pyr_[2];
  int cur_ = 0;
  cv::Mat scratch_;
  std::vector<tops::ft_coord> px_, py_, qx_, qy_;
  std::vector<std::uint8_t> st_;
};

}  // namespace navion::stages
