// Stage ur through the UR top (C-sim or RTL): navion_ur_top rectifies one
// 752 x 480 frame from its compressed frame buffer (stage fc) through a
// remap grid of 8-pixel cells (61 x 95 nodes of ur::node, 8 fraction bits),
// built once from golden's remap tables (navion/ur/ur_grid.h; the
// interpolated map stays within 0.02 px of golden's). Output: 8-bit frames.
#pragma once

#include "kernel_stages.h"
#include "navion/ur/ur_tops.h"
#include "navion/ur/ur_grid.h"

namespace navion::stages {

template <class Top>
class KernelUr final : public golden::vfe::RectifyStage {
 public:
  KernelUr(const StageContext& c, const char* impl, std::shared_ptr<FrameCompressor> fc)
      : RectifyStage("ur", impl), fc_(std::move(fc)) {
    require_frame(c.left, "ur", impl);
    require_frame(c.right, "ur", impl);
    const auto& r = c.rectifier->rectification();
    left_ = test::ur_grid(c.left, r.R_rl_c0, r.K_left, tops::kUrGrid);
    right_ = test::ur_grid(c.right, r.R_rr_c1, r.K_right, tops::kUrGrid);
  }

  void rectify(const cv::Mat& left8, const cv::Mat& right8, cv::Mat& left_rect,
               cv::Mat& right_rect) override {
    ++stats_.calls;
    one(left8, left_, left_rect);
    if (right8.empty()) {
      right_rect.release();
    } else {
      one(right8, right_, right_rect);
    }
  }

 private:
  void one(const cv::Mat& src8, const test::UrGrid& g, cv::Mat& out) {
    fc_->compress(src8, words_);
    out.create(kRows, kCols, CV_8UC1);
    Top::rectify(words_.data(), g.x.data(), g.y.data(), out.ptr<std::uint8_t>());
    add_cycles(Top::cycles());
  }
  std::shared_ptr<FrameCompressor> fc_;
  test::UrGrid left_, right_;
  std::vector<word> words_;
};

}  // namespace navion::stages
