// Stage fd through the FD tops (C-sim or RTL): navion_fd_detect_top (the
// candidate list of a 752 x 480 frame, 7 x 5 cells of 52) and
// navion_fd_select_top (up to 200 features around up to 200 existing ones).
//   raw  quality_raw = round(fd.quality_level 2^20); min_score =
//        ceil(2 fd.min_score 3060^2) (the score kernel's raw 2 lambda_min:
//        Sobel sums up to 4 x 255 x 3, golden's scale 1 / (4 block 255));
//        min_dist2 = round(fd.min_distance^2 2^16) (16 fraction bits)
//   in   existing features -> fd::coord (fixed<20,12> SAT, TRN)
//   out  with fd.subpixel, the corners refined by navion_fd_refine_top
//        (fd.subpixel_half_window must be 5, fd.subpixel_iterations <= 64,
//        eps2_raw = round(fd.subpixel_epsilon^2 2^24)), at 8 fraction bits;
//        integer corners otherwise
#pragma once

#include <cmath>

#include "kernel_stages.h"
#include "navion/fd/fd_tops.h"

namespace navion::stages {

template <class Top>
class KernelFd final : public golden::vfe::DetectStage {
 public:
  KernelFd(const StageContext& c, const char* impl) : DetectStage("fd", impl) {
    require_frame(c.left, "fd", impl);
    const auto& p = c.params.fd;
    require(p.grid_cols == tops::kFdGridCols && p.grid_rows == tops::kFdGridRows, "fd", impl,
            "fd.grid_cols / fd.grid_rows must be 7 / 5");
    require(p.max_candidates / (p.grid_cols * p.grid_rows) == tops::kFdPerCell, "fd", impl,
            "fd.max_candidates must give 52 per cell (1820..1854)");
    require(p.block_size == 3, "fd", impl, "fd.block_size must be 3");
    require(c.params.keyframe.max_features <= tops::kFdFeatures, "fd", impl,
            "keyframe.max_features must be <= 200");
    subpixel_ = p.subpixel;
    if (subpixel_) {
      require(p.subpixel_half_window == tops::kFdRefineHalfWindow, "fd", impl,
              "fd.subpixel_half_window must be 5");
      require(
          p.subpixel_iterations >= 0 && p.subpixel_iterations <= kernels::fd::kMaxRefineIterations,
          "fd", impl, "fd.subpixel_iterations must be in [0, 64]");
      iterations_ = p.subpixel_iterations;
      eps2_raw_ =
          static_cast<int>(std::lround(p.subpixel_epsilon * p.subpixel_epsilon * double(1 << 24)));
    }
    border_ = p.border;
    quality_raw_ =
        static_cast<int>(std::lround(p.quality_level * (1 << kernels::fd::kQualityFrac)));
    min_score_ = static_cast<int>(std::ceil(2 * p.min_score * 3060.0 * 3060.0));
    min_dist2_ = static_cast<int>(std::lround(p.min_distance * p.min_distance * 65536.0));
    cx_.resize(tops::kFdCandidates);
    cy_.resize(tops::kFdCandidates);
    cs_.resize(tops::kFdCandidates);
    cc_.resize(tops::kFdGridCols * tops::kFdGridRows);
    ex_.resize(tops::kFdFeatures);
    ey_.resize(tops::kFdFeatures);
    ox_.resize(tops::kFdFeatures);
    oy_.resize(tops::kFdFeatures);
  }

  golden::vfe::DetectStatus detect(const cv::Mat& left8) override {
    ++stats_.calls;
    const int n = Top::detect(raster(left8, scratch_), cx_.data(), cy_.data(), cs_.data(),
                              cc_.data(), border_, quality_raw_, min_score_);
    add_cycles(Top::detect_cycles());
    return n > 0 ? golden::vfe::DetectStatus::kOk : golden::vfe::DetectStatus::kNoCandidates;
  }

  std::vector<cv::Point2f> select(const cv::Mat& grey8, std::span<const cv::Point2f> existing,
                                  int needed) override {
    // The kernel takes at most 200 existing features (the front end keeps
    // at most max_features <= 200).
    const int ne = static_cast<int>(std::min<std::size_t>(existing.size(), tops::kFdFeatures));
    for (int i = 0; i < ne; ++i) {
      ex_[i] = tops::fd_coord(existing[i].x);
      ey_[i] = tops::fd_coord(existing[i].y);
    }
    const int want = std::min(needed, tops::kFdFeatures);
    const int n = Top::select(cx_.data(), cy_.data(), cc_.data(), ex_.data(), ey_.data(), ne, want,
                              ox_.data(), oy_.data(), min_dist2_);
    add_cycles(Top::select_cycles());
    std::vector<cv::Point2f> out;
    if (subpixel_ && n > 0) {
      Top::refine(raster(grey8, scratch_), ox_.data(), oy_.data(), n, rx_.data(), ry_.data(),
                  iterations_, eps2_raw_);
      add_cycles(Top::refine_cycles());
      for (int i = 0; i < n; ++i)
        out.emplace_back(static_cast<float>(rx_[i].to_double()),
                         static_cast<float>(ry_[i].to_double()));
      return out;
    }
    for (int i = 0; i < n; ++i)
      out.emplace_back(static_cast<float>(ox_[i]), static_cast<float>(oy_[i]));
    return out;
  }

 private:
  int border_ = 0, quality_raw_ = 0, min_score_ = 0, min_dist2_ = 0;
  bool subpixel_ = false;
  int iterations_ = 0, eps2_raw_ = 0;
  cv::Mat scratch_;
  std::vector<std::uint16_t> cx_, cy_, ox_, oy_;
  std::vector<tops::fd_score> cs_;
  std::vector<std::uint8_t> cc_;
  std::vector<tops::fd_coord> ex_, ey_;
  std::vector<tops::fd_coord> rx_ = std::vector<tops::fd_coord>(tops::kFdFeatures),
                              ry_ = std::vector<tops::fd_coord>(tops::kFdFeatures);
};

}  // namespace navion::stages
