// The SM oracle (oracle.h): true depths along the left rectified rays.
#include <stdexcept>

#include "navion/oracle/oracle.h"

namespace navion::oracle {

namespace {

using golden::vfe::StereoPoint;
using golden::vfe::StereoStatus;

class OracleMatch final : public golden::vfe::MatchStage {
 public:
  OracleMatch(std::shared_ptr<const SyntheticTruth> truth, const golden::vfe::StageContext& c)
      : MatchStage("sm", "oracle"),
        truth_(std::move(truth)),
        rect_(c.rectifier->rectification()),
        min_depth_(c.params.sm.min_depth),
        max_depth_(c.params.sm.max_depth) {}

  void set_frame_time(std::int64_t t_ns) override { t_ns_ = t_ns; }
  void set_pair(const cv::Mat& /*left_rect*/, const cv::Mat& right_rect) override {
    have_right_ = !right_rect.empty();
  }

  void match(std::span<const Eigen::Vector2d> left_px, std::span<StereoPoint> out) override {
    ++stats_.calls;
    const double f = rect_.focal(), cx = rect_.K_left(0, 2), cy = rect_.K_left(1, 2);
    for (std::size_t i = 0; i < left_px.size(); ++i) {
      StereoPoint& s = out[i];
      s = StereoPoint{};
      s.left_rect = left_px[i];
      if (!have_right_) continue;  // kNoRightImage
      const Eigen::Vector3d ray_rect((left_px[i].x() - cx) / f, (left_px[i].y() - cy) / f, 1.0);
      const std::optional<Eigen::Vector3d> p_w =
          truth_->ray_cast(0, t_ns_, rect_.R_rl_c0.transpose() * ray_rect);
      Eigen::Vector2d right_raw;
      if (!p_w ||
          truth_->visible(1, t_ns_, *p_w, 0.0, right_raw) != SyntheticTruth::Visibility::kVisible) {
        s.status = StereoStatus::kOutOfImage;
        continue;
      }
      const Eigen::Vector3d p_rect = rect_.R_rl_c0 * (truth_->T_w_c(0, t_ns_).inverse() * *p_w);
      s.depth = p_rect.z();
      s.disparity = f * rect_.baseline / s.depth;
      s.right_rect = Eigen::Vector2d(left_px[i].x() - s.disparity, left_px[i].y());
      if (s.depth > max_depth_) {
        s.status = StereoStatus::kTooFar;
        continue;
      }
      if (s.depth < min_depth_) {
        s.status = StereoStatus::kTooNear;
        continue;
      }
      s.p_c0 = rect_.R_rl_c0.transpose() * (ray_rect * s.depth);
      s.status = StereoStatus::kValid;
    }
  }

 private:
  std::shared_ptr<const SyntheticTruth> truth_;
  golden::vfe::StereoRectification rect_;
  double min_depth_, max_depth_;
  std::int64_t t_ns_ = 0;
  bool have_right_ = false;
};

}  // namespace

std::unique_ptr<golden::vfe::MatchStage> make_sm_oracle(std::shared_ptr<const SyntheticTruth> truth,
                                                        const golden::vfe::StageContext& context) {
  if (!context.rectifier)
    throw std::invalid_argument("stage sm=oracle: stereo matching needs stereo mode");
  return std::make_unique<OracleMatch>(std::move(truth), context);
}

}  // namespace navion::oracle
