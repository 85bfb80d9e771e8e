// Stage sm through the SM top (C-sim or RTL): navion_sm_top matches up to
// 200 features per call on the compressed rectified pair (stage fc
// compresses the 8-bit rectified frames, as the chip stores them).
//   in   rectified left positions -> sm::coord (fixed<20,12> SAT, TRN)
//   raw  sm::params_from(sm.max_mean_ssd, sm.min_template_std, sm.min_depth,
//        sm.max_depth, sm.subpixel, f, b, 51 x 5) (stereo_match.h)
//   out  disparity (8 fraction bits) to_double(), row offset 0..search_rows -
//        template_rows (golden's row shift + 2), status in golden's
//        StereoStatus order; depth and 3D point in double on the host, as
//        golden (StereoMatcher::point_from_disparity).
#pragma once

#include "kernel_stages.h"
#include "navion/sm/sm_tops.h"

namespace navion::stages {

template <class Top>
class KernelSm final : public golden::vfe::MatchStage {
 public:
  KernelSm(const StageContext& c, const char* impl, std::shared_ptr<FrameCompressor> fc)
      : MatchStage("sm", impl),
        fc_(std::move(fc)),
        golden_(c.params.sm, c.rectifier->rectification()) {
    require_frame(c.left, "sm", impl);
    const auto& p = c.params.sm;
    require(p.template_cols == tops::kSmTemplateCols && p.template_rows == tops::kSmTemplateRows,
            "sm", impl, "sm.template_cols / template_rows must be 51 / 5");
    require(p.search_cols == tops::kSmSearchCols && p.search_rows == tops::kSmSearchRows, "sm",
            impl, "sm.search_cols / search_rows must be 421 / 5");
    const auto& r = c.rectifier->rectification();
    prm_ = kernels::sm::params_from(p.max_mean_ssd, p.min_template_std, p.min_depth, p.max_depth,
                                    p.subpixel, r.focal(), r.baseline,
                                    tops::kSmTemplateCols * tops::kSmTemplateRows);
    extra_ = (p.search_rows - p.template_rows) / 2;
    x_.resize(tops::kSmFeatures);
    y_.resize(tops::kSmFeatures);
    d_.resize(tops::kSmFeatures);
    ro_.resize(tops::kSmFeatures);
    st_.resize(tops::kSmFeatures);
  }

  void set_pair(const cv::Mat& left_rect, const cv::Mat& right_rect) override {
    have_right_ = !right_rect.empty();
    if (!have_right_) return;
    fc_->compress(left_rect, lw_);
    fc_->compress(right_rect, rw_);
  }

  void match(std::span<const Eigen::Vector2d> left_px,
             std::span<golden::vfe::StereoPoint> out) override {
    ++stats_.calls;
    if (!have_right_) {
      for (std::size_t i = 0; i < left_px.size(); ++i) {
        out[i] = golden::vfe::StereoPoint{};
        out[i].left_rect = left_px[i];
      }
      return;
    }
    for (std::size_t first = 0; first < left_px.size(); first += tops::kSmFeatures) {
      const int n =
          static_cast<int>(std::min<std::size_t>(tops::kSmFeatures, left_px.size() - first));
      for (int i = 0; i < n; ++i) {
        x_[i] = tops::sm_coord(left_px[first + i].x());
        y_[i] = tops::sm_coord(left_px[first + i].y());
      }
      Top::match(lw_.data(), rw_.data(), x_.data(), y_.data(), d_.data(), ro_.data(), st_.data(), n,
                 prm_.max_ssd, prm_.min_contrast, prm_.min_disp, prm_.max_disp, prm_.subpixel);
      add_cycles(Top::cycles());
      for (int i = 0; i < n; ++i)
        out[first + i] = golden_.point_from_disparity(
            left_px[first + i], d_[i].to_double(), static_cast<int>(ro_[i]) - extra_,
            static_cast<golden::vfe::StereoStatus>(st_[i]));
    }
  }

 private:
  std::shared_ptr<FrameCompressor> fc_;
  golden::vfe::StereoMatcher golden_;
  kernels::sm::params prm_{};
  int extra_ = 0;
  bool have_right_ = false;
  std::vector<word> lw_, rw_;  // the compressed rectified pair (the chip's frame buffers)
  std::vector<tops::sm_coord> x_, y_;
  std::vector<tops::sm_disp> d_;
  std::vector<std::uint8_t> ro_, st_;
};

}  // namespace navion::stages
