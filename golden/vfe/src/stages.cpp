// The golden (floating-point) implementation of every VFE stage: the
// modules of this library behind the stage interfaces.
#include "navion/golden/vfe/stages.h"

#include "navion/golden/vfe/pyramid.h"

namespace navion::golden::vfe {

namespace {

class GoldenFt final : public TrackStage {
 public:
  explicit GoldenFt(const StageContext& c)
      : TrackStage("ft", "golden"), lk_(c.params.ft), levels_(c.params.ft.levels) {}
  void new_frame(const cv::Mat& left8) override {
    cur_ ^= 1;
    pyr_[cur_].build(left8, levels_);
    ++stats_.calls;
  }
  void track(std::span<const cv::Point2f> prev, std::span<cv::Point2f> next,
             std::span<TrackInfo> info) override {
    lk_.track(pyr_[cur_ ^ 1], pyr_[cur_], prev, next, info);
  }

 private:
  LkTracker lk_;
  int levels_;
  ImagePyramid pyr_[2];
  int cur_ = 0;
};

class GoldenFd final : public DetectStage {
 public:
  explicit GoldenFd(const StageContext& c) : DetectStage("fd", "golden"), fd_(c.params.fd) {}
  DetectStatus detect(const cv::Mat& left8) override {
    ++stats_.calls;
    return fd_.detect(left8, candidates_);
  }
  std::vector<cv::Point2f> select(const cv::Mat& left8, std::span<const cv::Point2f> existing,
                                  int needed) override {
    return fd_.select(left8, candidates_, existing, needed);
  }

 private:
  ShiTomasiDetector fd_;
  std::vector<Candidate> candidates_;
};

class GoldenUr final : public RectifyStage {
 public:
  explicit GoldenUr(const StageContext& c) : RectifyStage("ur", "golden"), rect_(*c.rectifier) {}
  void rectify(const cv::Mat& left8, const cv::Mat& right8, cv::Mat& left_rect,
               cv::Mat& right_rect) override {
    ++stats_.calls;
    if (right8.empty()) {
      remap_bilinear(left8, rect_.left_table(), left_rect);
      right_rect.release();
    } else {
      rect_.rectify(left8, right8, left_rect, right_rect);
    }
  }

 private:
  const StereoRectifier& rect_;
};

class GoldenSm final : public MatchStage {
 public:
  explicit GoldenSm(const StageContext& c)
      : MatchStage("sm", "golden"), sm_(c.params.sm, c.rectifier->rectification()) {}
  void set_pair(const cv::Mat& left_rect, const cv::Mat& right_rect) override {
    left_ = left_rect;
    right_ = right_rect;
  }
  void match(std::span<const Eigen::Vector2d> left_px, std::span<StereoPoint> out) override {
    ++stats_.calls;
    for (std::size_t i = 0; i < left_px.size(); ++i) out[i] = sm_.match(left_, right_, left_px[i]);
  }

 private:
  StereoMatcher sm_;
  cv::Mat left_, right_;  // headers sharing the front end's frames
};

class GoldenGv final : public VerifyStage {
 public:
  explicit GoldenGv(const StageContext& c) : VerifyStage("gv", "golden"), params_(c.params.gv) {}
  RansacResult mono(std::span<const Eigen::Vector3d> f_prev,
                    std::span<const Eigen::Vector3d> f_curr,
                    const Eigen::Matrix3d& R_curr_prev) override {
    ++stats_.calls;
    return mono_ransac(f_prev, f_curr, R_curr_prev, params_);
  }
  RansacResult stereo(std::span<const Eigen::Vector3d> p_prev,
                      std::span<const Eigen::Vector3d> p_curr,
                      const Eigen::Matrix3d& R_curr_prev) override {
    ++stats_.calls;
    return stereo_ransac(p_prev, p_curr, R_curr_prev, params_);
  }

 private:
  GvParams params_;
};

}  // namespace

std::unique_ptr<TrackStage> golden_ft(const StageContext& c) {
  return std::make_unique<GoldenFt>(c);
}
std::unique_ptr<DetectStage> golden_fd(const StageContext& c) {
  return std::make_unique<GoldenFd>(c);
}
std::unique_ptr<RectifyStage> golden_ur(const StageContext& c) {
  return std::make_unique<GoldenUr>(c);
}
std::unique_ptr<MatchStage> golden_sm(const StageContext& c) {
  return std::make_unique<GoldenSm>(c);
}
std::unique_ptr<VerifyStage> golden_gv(const StageContext& c) {
  return std::make_unique<GoldenGv>(c);
}

}  // namespace navion::golden::vfe
